//! `rej`: similarity of configurations from discretised positions.

use crate::state::State;

/// Cell of the agent's position in the similarity key, meters.
pub const AGENT_CELL: f64 = 0.1;

/// The similarity key: every object's center rounded to cells of `cell` meters, and the agent's
/// position rounded to cells of [`AGENT_CELL`]. Two configurations are similar when their keys
/// are equal. (The paper's key holds the objects only; the agent's place is added so that an
/// object position reached with the agent on either side of it counts separately: in a corridor
/// only one side can move it on.)
pub fn similarity_key(state: &State, cell: f64) -> Vec<(i64, i64)> {
    let round = |v: f64, c: f64| (v / c).round() as i64;
    let mut key: Vec<(i64, i64)> = state
        .objects
        .iter()
        .map(|p| (round(p.x, cell), round(p.y, cell)))
        .collect();
    key.push((
        round(state.agent.x, AGENT_CELL),
        round(state.agent.y, AGENT_CELL),
    ));
    key
}

/// How many similar configurations the list may hold.
pub const MAX_SIMILAR: usize = 2;
