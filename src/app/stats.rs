//! Frame timing: the mean interval between frames and eframe's CPU time per frame, shown in
//! the status bar and, with `SUBGOAL_FRAME_STATS=1`, printed to stderr every 2 s.

use std::io::Write as _;
use std::time::Instant;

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

impl FrameStats {
    /// Counts one frame; `nodes` is the size of the search tree, for the printed line.
    pub(super) fn record(&mut self, frame: &eframe::Frame, nodes: usize) {
        let now = Instant::now();
        if let Some(last) = self.last {
            self.interval_sum += (now - last).as_secs_f64() * 1e3;
            self.cpu_sum += f64::from(frame.info().cpu_usage.unwrap_or(0.0)) * 1e3;
            self.frames += 1;
        }
        self.last = Some(now);
        if (now - self.since).as_secs_f64() >= 2.0 && self.frames > 0 {
            let n = f64::from(self.frames);
            self.shown = (self.interval_sum / n, self.cpu_sum / n);
            if self.print {
                // A closed standard error must not end the editor (and its unsaved work).
                let _ = writeln!(
                    std::io::stderr(),
                    "frames {}: interval {:.1} ms, cpu {:.2} ms, {} configurations",
                    self.frames,
                    self.shown.0,
                    self.shown.1,
                    nodes
                );
            }
            self.frames = 0;
            self.interval_sum = 0.0;
            self.cpu_sum = 0.0;
            self.since = now;
        }
    }
}
