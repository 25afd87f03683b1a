//! The agent cannot get to the goal object.
//!
//! Objects only move when the agent carries them, so the first pick of the goal object happens
//! where it starts, with the agent at a point p touching it: within the touch tolerance of the
//! object, i.e. in the object's C-obstacle for the agent grown by that tolerance, C. Up to then
//! the agent moves among walls and objects; with the objects taken away it can only go farther,
//! so if the agent alone among the walls cannot get from its start into C, no plan exists.
//!
//! C is convex (a polygon rounded by a radius R), so it lies inside the polygon P = core (+)
//! the regular 16-gon circumscribed about the disk of radius R (with one more tolerance of
//! margin). From a start outside P, every path into C crosses the boundary of P at a free
//! point, and the free parts of P's edges are intervals, each connected: one point per interval
//! decides it ([`super::boundary`]). The walls' C-obstacles are shrunk by the model's
//! tolerance first, so that a path the tolerance allows is never missed. A start inside P (or
//! one the exact planner cannot decide from) proves nothing.

use super::boundary::boundary_unreachable;
use crate::geometry::{COLLISION_TOLERANCE, Vec2};
use crate::motion::{CSpace, Polygon, Roadmap};
use crate::task::Task;

/// Sides of the polygon circumscribed about the rounding of C.
const SIDES: usize = 16;

/// Whether the agent provably cannot touch the goal object where it starts (see the module
/// doc); `false` also when undecided.
pub fn goal_object_unreachable(task: &Task) -> bool {
    let world = task.world();
    let o = task.goal_object();
    let at = task.start().objects[o];
    let start = task.start().agent;
    let tol = COLLISION_TOLERANCE;
    let object = world.object_shape(o);
    // C: core (+) disk(R); the touch tolerance and one more of margin.
    let r = object.radius() + world.agent_shape().radius() + 2.0 * tol;
    let outer = r / (std::f64::consts::PI / SIDES as f64).cos();
    let ring: Vec<Vec2> = (0..SIDES)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / SIDES as f64;
            Vec2::new(a.cos(), a.sin()) * outer
        })
        .collect();
    let p = Polygon::minkowski(&object.core_vertices(), at, &ring, Vec2::ZERO);
    if p.signed_distance(start) <= 0.0 {
        return false;
    }
    let cs = CSpace::agent_among_walls(world, tol);
    let map = Roadmap::new(&cs);
    if !map.point_free(start) {
        return false;
    }
    boundary_unreachable(&cs, &map, start, p.vertices())
}
