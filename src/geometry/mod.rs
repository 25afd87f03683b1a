//! Collision geometry on parry2d: shapes, the per-puzzle collision world and exact sweeps.
//!
//! One tolerance governs every query: shapes collide when they penetrate by more than
//! [`COLLISION_TOLERANCE`]; touching, and penetration up to it, is allowed. Several benchmark
//! scenes have gaps exactly as wide as the agent, so this number is part of the model.

mod core_distance;
mod outline;
mod pair_bound;
mod rounded_box;
mod segment;
mod shape;
mod sweep;
mod world;

pub use outline::{Piece, rounded_outline};
pub use pair_bound::PairBound;
pub use rounded_box::{RoundedBox, rotated_aabb};
pub use segment::{nearest_on_segment, point_segment_distance, point_segment_distance_sq};
pub use shape::{Convex, SignedDistance};
pub use sweep::{LOCATE, SweepMinimum, part_minimum};
pub use world::{Clearance, Grasp, Mover, Obstacle, World};

/// Shapes collide when their signed distance is below `-COLLISION_TOLERANCE` (meters); an agent
/// touches an object when their distance is within it of zero.
pub const COLLISION_TOLERANCE: f64 = 1e-4;

/// The 2-D vector type of the core (meters): parry2d's, which is glam's `DVec2`.
pub use parry2d_f64::math::Vec2;
