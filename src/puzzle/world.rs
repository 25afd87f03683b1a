//! A puzzle's collision world: the geometry layer knows shapes, not puzzles, so the bridge from
//! the model to [`World`] lives here.

use super::model::Puzzle;
use crate::geometry::World;

impl World {
    /// The collision world of `puzzle`: its walls, its objects at their start and its agent.
    /// The puzzle need not be valid (see [`World::build`]).
    pub fn new(puzzle: &Puzzle) -> Self {
        World::build(
            puzzle.walls.iter().map(|w| &w.shape),
            puzzle.objects.iter().map(|o| &o.shape),
            puzzle.agent.radius,
            puzzle.agent.limits,
        )
    }
}
