//! Hum: the puzzle's human-demonstrated subgoal positions.

use crate::geometry::Vec2;
use crate::task::Task;

/// The Hum subgoals meant for `object` (those tied to it and those tied to none), in order.
pub fn human_candidates(task: &Task, object: usize) -> Vec<Vec2> {
    let puzzle = task.puzzle();
    let name = &puzzle.objects[object].name;
    puzzle
        .hum_subgoals
        .iter()
        .filter(|h| h.object.as_ref().is_none_or(|o| o == name))
        .map(|h| Vec2::from(h.position))
        .collect()
}
