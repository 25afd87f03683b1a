//! Frame timing: the mean interval between frames and eframe's CPU time per frame, shown in
//! the status bar and, with `SUBGOAL_FRAME_STATS=1`, printed to stderr every 2 s.

use std::time::Instant;

use super::EditorApp;

/// Frame timing, for the status bar (and stderr with `SUBGOAL_FRAME_STATS=1`).
#[derive(Debug, Clone)]
pub(super) struct FrameStats {
    last: Option<Instant>,
    since: Instant,
    frames: u32,
    interval_sum: f64,
    cpu_sum: f64,
    /// Mean interval between frames and mean CPU time per frame of the last period, ms.
    pub(super) shown: (f64, f64),
    print: bool,
}

impl FrameStats {
    pub(super) fn new() -> Self {
        Self {
            last: None,
            since: Instant::now(),
            frames: 0,
            interval_sum: 0.0,
            cpu_sum: 0.0,
            shown: (0.0, 0.0),
            print: std::env::var_os("SUBGOAL_FRAME_STATS").is_some(),
        }
    }
}

impl EditorApp {
    pub(super) fn frame_stats(&mut self, frame: &eframe::Frame) {
        let now = Instant::now();
        if let Some(last) = self.stats.last {
            self.stats.interval_sum += (now - last).as_secs_f64() * 1e3;
            self.stats.cpu_sum += f64::from(frame.info().cpu_usage.unwrap_or(0.0)) * 1e3;
            self.stats.frames += 1;
        }
        self.stats.last = Some(now);
        if (now - self.stats.since).as_secs_f64() >= 2.0 && self.stats.frames > 0 {
            let n = f64::from(self.stats.frames);
            self.stats.shown = (self.stats.interval_sum / n, self.stats.cpu_sum / n);
            if self.stats.print {
                let nodes = self.stepper.as_ref().map_or(0, |s| s.nodes.len());
                eprintln!(
                    "frames {}: interval {:.1} ms, cpu {:.2} ms, {} configurations",
                    self.stats.frames, self.stats.shown.0, self.stats.shown.1, nodes
                );
            }
            self.stats.frames = 0;
            self.stats.interval_sum = 0.0;
            self.stats.cpu_sum = 0.0;
            self.stats.since = now;
        }
    }
}
