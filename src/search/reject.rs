//! `rej`: similarity of configurations from discretised object positions.

use crate::state::State;

/// The similarity key: every object's center rounded to cells of `cell` meters. Two
/// configurations are similar when their keys are equal.
pub fn similarity_key(state: &State, cell: f64) -> Vec<(i64, i64)> {
    state
        .objects
        .iter()
        .map(|p| ((p.x / cell).round() as i64, (p.y / cell).round() as i64))
        .collect()
}

/// How many similar configurations the list may hold.
pub const MAX_SIMILAR: usize = 2;
