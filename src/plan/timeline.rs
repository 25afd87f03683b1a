//! A plan as an animation: where the agent and every object are at a time, seconds.

use crate::geometry::Vec2;
use crate::plan::{Plan, Segment};
use crate::puzzle::Puzzle;
use crate::state::{Pose, State};

/// Agent speed of the animation, meters per second.
pub const SPEED: f64 = 1.0;

/// One frame of a plan's animation: where everything is, `time` seconds from the start.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// Seconds from the start.
    pub time: f64,
    pub pose: Pose,
}

impl Frame {
    /// The agent's center, meters.
    pub fn agent(&self) -> [f64; 2] {
        self.pose.agent()
    }
}

/// Frames every `dt` seconds along the plan at [`SPEED`], plus one at each segment's end. The
/// last frame is the plan's end state. Objects a plan names that the puzzle lacks are ignored
/// (plans are validated before they are animated).
pub fn frames(puzzle: &Puzzle, plan: &Plan, dt: f64) -> Vec<Frame> {
    let mut state = State::start(puzzle);
    let mut t = 0.0;
    let mut out = vec![Frame {
        time: 0.0,
        pose: state.clone().into(),
    }];
    for seg in &plan.segments {
        let (path, carry) = match seg {
            Segment::Move { path } => (path, None),
            Segment::Carry {
                object,
                grasp,
                path,
            } => (path, puzzle.object_index(object).map(|i| (i, *grasp))),
        };
        for w in path.windows(2) {
            let (a, b) = (w[0], w[1]);
            let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
            let steps = ((len / SPEED / dt).ceil() as usize).max(1);
            for k in 1..=steps {
                let f = k as f64 / steps as f64;
                state.agent = Vec2::new(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]));
                if let Some((i, g)) = carry {
                    state.objects[i] = state.agent + Vec2::from(g);
                }
                t += len / SPEED / steps as f64;
                out.push(Frame {
                    time: t,
                    pose: Pose {
                        state: state.clone(),
                        carried: carry.map(|c| c.0),
                    },
                });
            }
        }
    }
    if let Some(last) = out.last_mut() {
        last.pose.carried = None;
    }
    out
}
