//! `Filter`: keep the candidates whose hypothetical configuration scores best.

use crate::geometry::Vec2;
use crate::state::State;
use crate::task::Task;

/// The candidates whose hypothetical configuration (object moved to z, the agent beside it,
/// approximated as at z) scores at least as well as `state` itself, best first; at least `keep`
/// of them, by score, when fewer do.
pub fn filter(
    task: &Task,
    state: &State,
    object: usize,
    candidates: &[Vec2],
    keep: usize,
) -> Vec<Vec2> {
    let floor = task.score(state);
    let mut scored: Vec<(f64, Vec2)> = candidates
        .iter()
        .map(|&z| {
            let hypo = state.with_moved(object, z, z);
            (task.score(&hypo), z)
        })
        .collect();
    scored.sort_by(|a, b| b.0.total_cmp(&a.0));
    let top = scored
        .iter()
        .take_while(|s| s.0 >= floor)
        .count()
        .max(keep.min(scored.len()));
    scored.into_iter().take(top).map(|s| s.1).collect()
}
