//! Hum: the puzzle's human-demonstrated subgoal positions.
//!
//! The Hum subgoals are a sequence, as a demonstration records them: from a configuration that
//! was reached by placing an object at the k-th one (on the way from x0), only the ones after
//! it are proposed. From x0 every one is; a subgoal that cannot be reached is thus skipped by
//! going on from a later one.

use crate::geometry::Vec2;
use crate::puzzle::HumSubgoal;
use crate::task::Task;

/// Whether Hum subgoal `h` is meant for the object called `name` (tied to it, or to none).
fn meant_for(h: &HumSubgoal, name: &str) -> bool {
    h.object.as_deref().is_none_or(|o| o == name)
}

/// The Hum subgoals meant for `object` (those tied to it and those tied to none) from index
/// `from` of the puzzle's list on, in order.
pub fn human_candidates(task: &Task, object: usize, from: usize) -> Vec<Vec2> {
    let puzzle = task.puzzle();
    let name = &puzzle.objects[object].name;
    puzzle
        .hum_subgoals
        .iter()
        .skip(from)
        .filter(|h| meant_for(h, name))
        .map(|h| Vec2::from(h.position))
        .collect()
}

/// The index of the first Hum subgoal from `from` on that is meant for `object` and lies at
/// `z` (the place of a solved subproblem), if `z` is one.
pub fn human_index(task: &Task, object: usize, from: usize, z: Vec2) -> Option<usize> {
    let puzzle = task.puzzle();
    let name = &puzzle.objects[object].name;
    puzzle
        .hum_subgoals
        .iter()
        .enumerate()
        .skip(from)
        .find(|(_, h)| meant_for(h, name) && Vec2::from(h.position) == z)
        .map(|(k, _)| k)
}
