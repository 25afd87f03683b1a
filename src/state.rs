//! The paper's configuration x: where the agent and every movable object are.

use crate::geometry::Vec2;
use crate::puzzle::Puzzle;

/// A configuration between actions: the agent holds nothing (a grasp lives only inside a carry).
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    /// The agent disk's center, meters.
    pub agent: Vec2,
    /// Every object's center, meters, in puzzle order.
    pub objects: Vec<Vec2>,
}

impl State {
    /// The puzzle's start configuration x0.
    pub fn start(p: &Puzzle) -> Self {
        Self {
            agent: Vec2::from(p.agent.start),
            objects: p
                .objects
                .iter()
                .map(|o| Vec2::from(o.shape.center))
                .collect(),
        }
    }

    /// This configuration with object `i` moved to `to` and the agent at `agent`.
    pub fn with_moved(&self, i: usize, to: Vec2, agent: Vec2) -> Self {
        let mut s = self.clone();
        s.objects[i] = to;
        s.agent = agent;
        s
    }
}

/// A configuration at any instant, also in the middle of a carry: the [`State`] (the carried
/// object where it is now) and which object, if any, the agent carries. What the renderer
/// draws, the editor and the recorder play back.
#[derive(Debug, Clone, PartialEq)]
pub struct Pose {
    pub state: State,
    pub carried: Option<usize>,
}

impl Pose {
    /// The puzzle's start, nothing carried.
    pub fn start(p: &Puzzle) -> Self {
        State::start(p).into()
    }

    /// The agent's center, meters, as an `[x, y]` pair.
    pub fn agent(&self) -> [f64; 2] {
        self.state.agent.to_array()
    }

    /// Object `i`'s center, meters, as an `[x, y]` pair.
    pub fn object(&self, i: usize) -> Option<[f64; 2]> {
        self.state.objects.get(i).map(|v| v.to_array())
    }
}

impl From<State> for Pose {
    /// A configuration between actions: nothing carried.
    fn from(state: State) -> Self {
        Pose {
            state,
            carried: None,
        }
    }
}
