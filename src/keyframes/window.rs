//! Places in a thin window. Where the places an object fits at inside a region form a thin set
//! (a strip between two walls as wide as the object, or 1 cm wider), random initialisations of
//! the keyframe program rarely start near it. The set is bounded by the outlines of the
//! object's C-obstacles (each obstacle's core summed with the reflected object's core, inflated
//! by both radii), so points on those outlines that lie in the region and where the object fits
//! lie in every such window, however thin: a strip of width 0 is itself on two outlines.

use crate::geometry::{Grasp, Mover, Vec2, World, rounded_outline};
use crate::motion::CObstacle;
use crate::puzzle::GoalRegion;
use crate::state::State;

use super::object_fits;

/// Spacing of the samples along each outline, meters.
pub const WINDOW_SPACING: f64 = 0.01;
/// The most samples kept (spread evenly over those found).
const MOST: usize = 256;

/// Points on the outlines of `object`'s C-obstacles (walls and the other objects of `state`)
/// inside `region` where the object fits, about [`WINDOW_SPACING`] apart along each outline.
pub fn window_places(
    world: &World,
    state: &State,
    object: usize,
    region: &GoalRegion,
) -> Vec<Vec2> {
    let shape = world.object_shape(object);
    let center = Vec2::from(region.center);
    let half_diag = Vec2::from(region.size).length() / 2.0;
    let mover = Mover::Carry(Grasp {
        object,
        offset: Vec2::ZERO,
    });
    let mut out = Vec::new();
    for (id, obstacle, at) in world.obstacles(&state.objects, mover) {
        // Its C-obstacle lies within both bounding radii of `at`.
        if (at - center).length() > obstacle.bounding_radius() + shape.bounding_radius() + half_diag
        {
            continue;
        }
        let c = CObstacle::of(shape, Vec2::ZERO, obstacle, at, id);
        for piece in rounded_outline(c.core.vertices(), c.radius) {
            let n = (piece.lipschitz() / WINDOW_SPACING).ceil().max(1.0) as usize;
            for k in 0..=n {
                let z = piece.at(k as f64 / n as f64);
                if region.contains(z.to_array()) && object_fits(world, state, object, z) {
                    out.push(z);
                }
            }
        }
    }
    if out.len() > MOST {
        let step = out.len() as f64 / MOST as f64;
        out = (0..MOST).map(|i| out[(i as f64 * step) as usize]).collect();
    }
    out
}
