//! `propose_subgoals`: candidate places z for an object, by one of the paper's generators
//! (Rnd, Btl, Hum), then `Filter` and the sampled subset.

mod bottleneck;
mod filter;
mod human;
mod random;

pub use bottleneck::{DensityGrid, paths_density};
pub use filter::filter;
pub use human::{human_candidates, human_index};
pub use random::random_candidates;
