//! Playback of a found or loaded plan: a time on the plan's animation, play / pause, speed.

use crate::plan::Plan;
use crate::plan::timeline::{self, Frame};
use crate::puzzle::Puzzle;
use crate::state::Pose;

/// Frame spacing of the animation, seconds at 1 m/s.
const DT: f64 = 1.0 / 60.0;

/// A plan being played back.
#[derive(Debug, Clone)]
pub struct Playback {
    pub plan: Plan,
    frames: Vec<Frame>,
    /// Seconds from the start (the agent moves at 1 m/s).
    pub time: f64,
    pub playing: bool,
    /// Playback speed factor.
    pub speed: f64,
    /// Whether the canvas shows the plan (else the puzzle under edit).
    pub active: bool,
}

impl Playback {
    /// A playback of a validated plan, shown at once and paused at the start.
    pub fn new(p: &Puzzle, plan: Plan) -> Self {
        let frames = timeline::frames(p, &plan, DT);
        Self {
            plan,
            frames,
            time: 0.0,
            playing: false,
            speed: 1.0,
            active: true,
        }
    }

    /// The animation's length, seconds.
    pub fn duration(&self) -> f64 {
        self.frames.last().map_or(0.0, |f| f.time)
    }

    /// Moves the time on by `dt` seconds of wall time; stops at the end.
    pub fn advance(&mut self, dt: f64) {
        self.time += dt * self.speed;
        if self.time >= self.duration() {
            self.time = self.duration();
            self.playing = false;
        }
    }

    /// Where everything is at the current time, and the agent's path so far.
    pub fn pose(&self) -> (Pose, Vec<[f64; 2]>) {
        let k = self
            .frames
            .partition_point(|f| f.time <= self.time)
            .saturating_sub(1);
        let trace: Vec<[f64; 2]> = self.frames[..=k.min(self.frames.len().saturating_sub(1))]
            .iter()
            .map(|f| f.agent())
            .collect();
        // The frames are never empty (the first is the plan's start).
        let pose = self.frames.get(k).map_or_else(
            || {
                Pose::from(crate::state::State {
                    agent: crate::geometry::Vec2::ZERO,
                    objects: Vec::new(),
                })
            },
            |f| f.pose.clone(),
        );
        (pose, trace)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn playback_moves_the_carried_object_and_stops_at_the_end() {
        let p = crate::puzzle::load("puzzles/free-cube.toml".as_ref())
            .unwrap()
            .puzzle;
        let plan = Plan::load("tests/data/free-cube-plan.json".as_ref()).unwrap();
        let mut pb = Playback::new(&p, plan);
        let (start, _) = pb.pose();
        assert_eq!(start.object(0), Some(p.objects[0].shape.center));
        pb.advance(pb.duration() + 1.0);
        assert!((pb.time - pb.duration()).abs() < 1e-12);
        assert!(!pb.playing);
        let (end, trace) = pb.pose();
        assert!(
            end.object(0).is_some_and(|c| p.goal.contains(c)),
            "the cube ends in the goal"
        );
        assert!(trace.len() > 2);
    }
}
