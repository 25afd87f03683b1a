//! The task: one puzzle prepared for planning, built once and passed by reference to every
//! planner layer ([`crate::subproblem`], [`crate::subgoals`], [`crate::lgp`], [`crate::search`]).
//!
//! It holds what every layer otherwise rebuilt from the puzzle: the collision [`World`], the
//! goal region, the goal object's index, the bounds objects may be put in, and the feasibility
//! score s(x) of the paper ([`Task::score`]).

mod score;

use crate::geometry::World;
use crate::puzzle::{GoalRegion, Puzzle};
use crate::state::State;

/// One puzzle prepared for planning.
///
/// Invariants: `world` is built from `puzzle` and never changes; `goal_object` is the puzzle's
/// goal object, or 0 when it has none ([`Task::has_goal_object`] tells; a search on such a task
/// ends at once and never scores a configuration).
#[derive(Debug, Clone)]
pub struct Task {
    puzzle: Puzzle,
    world: World,
    goal_object: Option<usize>,
    bounds: [f64; 4],
}

impl Task {
    /// Prepares `puzzle`, which should be valid (see [`Puzzle::validate`]).
    pub fn new(puzzle: Puzzle) -> Self {
        Self {
            world: World::new(&puzzle),
            goal_object: puzzle.goal_object(),
            bounds: puzzle.bounds(),
            puzzle,
        }
    }

    /// The puzzle this task was built from.
    pub fn puzzle(&self) -> &Puzzle {
        &self.puzzle
    }

    /// The collision world of the puzzle.
    pub fn world(&self) -> &World {
        &self.world
    }

    /// The goal region.
    pub fn goal(&self) -> &GoalRegion {
        &self.puzzle.goal
    }

    /// Whether the puzzle has exactly one goal object.
    pub fn has_goal_object(&self) -> bool {
        self.goal_object.is_some()
    }

    /// The goal object's index (0 when the puzzle has none, see [`Task::has_goal_object`]).
    pub fn goal_object(&self) -> usize {
        self.goal_object.unwrap_or(0)
    }

    /// Where objects may be put out of the way: `[x_min, x_max, y_min, y_max]`, meters (see
    /// [`Puzzle::bounds`]).
    pub fn bounds(&self) -> [f64; 4] {
        self.bounds
    }

    /// The start configuration x0.
    pub fn start(&self) -> State {
        State::start(&self.puzzle)
    }
}
