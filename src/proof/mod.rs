//! Proofs that a puzzle cannot be solved, from the exact geometry of its walls alone.
//!
//! Objects can be moved, so only the walls and the agent's limits are fixed: a reason found
//! among them holds for every plan. Each proof is sound under the model's tolerance (a mover
//! may penetrate by up to [`COLLISION_TOLERANCE`]): it refuses more only when even that slack
//! admits nothing. Where a proof cannot decide within its budget it claims nothing.
//!
//! Three reasons are proven:
//! - [`Unsolvable::GoalUnholdable`] ([`hold`]): no place of the goal object's center in the
//!   goal region is clear of the walls with the agent touching the object and clear as well,
//!   so no carry can end there;
//! - [`Unsolvable::GoalWalledOff`] ([`walled`]): the goal object, moved alone (smaller than any
//!   carry of it), cannot get from its start to any place in the region;
//! - [`Unsolvable::GoalObjectUnreachable`] ([`reach`]): the agent, alone among the walls
//!   (freer than with any object in its way), cannot get from its start to any place touching
//!   the goal object where it starts, so it can never pick it.
//!
//! [`COLLISION_TOLERANCE`]: crate::geometry::COLLISION_TOLERANCE

mod boundary;
mod hold;
mod reach;
mod walled;

pub use hold::goal_unholdable;
pub use reach::goal_object_unreachable;
pub use walled::goal_walled_off;

use crate::task::Task;

/// Why a puzzle cannot be solved.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Unsolvable {
    /// Wherever the goal object's center is in the goal region, the object, or an agent
    /// touching it, penetrates a wall (or the agent leaves its limits).
    GoalUnholdable { object: String },
    /// The goal object cannot move from its start to any place in the goal region, even alone.
    GoalWalledOff { object: String },
    /// The agent cannot get to any place touching the goal object, even with every other object
    /// out of its way.
    GoalObjectUnreachable { object: String },
}

impl std::fmt::Display for Unsolvable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Unsolvable::GoalUnholdable { object } => write!(
                f,
                "the agent cannot hold '{object}' anywhere in the goal region: wherever its \
                 center is there, the object or every agent position touching it penetrates \
                 a wall"
            ),
            Unsolvable::GoalWalledOff { object } => write!(
                f,
                "the goal region is walled off from '{object}': even alone, the object cannot \
                 move from its start to any place in the region without penetrating a wall"
            ),
            Unsolvable::GoalObjectUnreachable { object } => write!(
                f,
                "the agent cannot get to '{object}': even with every other object out of the \
                 way, the walls leave no path from its start to any place touching it"
            ),
        }
    }
}

/// The first reason found why `task` cannot be solved, or `None` when none is proven (which
/// does not mean it can be). A task whose goal object starts in the region, or that has no
/// goal object, is never called unsolvable here.
pub fn prove_unsolvable(task: &Task) -> Option<Unsolvable> {
    if !task.has_goal_object() {
        return None;
    }
    let o = task.goal_object();
    let start = task.start().objects[o];
    if task.goal().contains(start.to_array()) {
        return None;
    }
    let object = task.puzzle().objects[o].name.clone();
    if goal_unholdable(task) {
        return Some(Unsolvable::GoalUnholdable { object });
    }
    if goal_walled_off(task) {
        return Some(Unsolvable::GoalWalledOff { object });
    }
    if goal_object_unreachable(task) {
        return Some(Unsolvable::GoalObjectUnreachable { object });
    }
    None
}
