//! Rnd: random positions where the object fits.
//!
//! Half of the draws are uniform over the scene, half are normal around the object's current
//! position (standard deviation [`LOCAL_SIGMA`]): a single pick-place can only carry an object
//! as far as its free space reaches, so places near it succeed far more often in cluttered
//! scenes, while the uniform half keeps far places in play.

use rand::Rng;

use crate::geometry::Vec2;
use crate::keyframes::object_fits;
use crate::state::State;
use crate::task::Task;

/// Standard deviation of the local draws, meters.
pub const LOCAL_SIGMA: f64 = 0.6;

/// A standard normal pair by the Box-Muller transform.
fn normal2(rng: &mut impl Rng) -> Vec2 {
    let u: f64 = rng.random_range(f64::EPSILON..1.0);
    let v: f64 = rng.random_range(0.0..std::f64::consts::TAU);
    let r = (-2.0 * u.ln()).sqrt();
    Vec2::new(r * v.cos(), r * v.sin())
}

/// Up to `n` random positions in the task's bounds where `object` fits (clear of walls and the other
/// objects), alternating uniform and local draws, from at most `20 n` draws.
pub fn random_candidates(
    task: &Task,
    state: &State,
    object: usize,
    n: usize,
    rng: &mut impl Rng,
) -> Vec<Vec2> {
    let world = task.world();
    let [x0, x1, y0, y1] = task.bounds();
    let here = state.objects[object];
    let mut out = Vec::with_capacity(n);
    for k in 0..20 * n {
        if out.len() >= n {
            break;
        }
        let z = if k % 2 == 0 {
            Vec2::new(rng.random_range(x0..=x1), rng.random_range(y0..=y1))
        } else {
            here + normal2(rng) * LOCAL_SIGMA
        };
        if z.x >= x0 && z.x <= x1 && z.y >= y0 && z.y <= y1 && object_fits(world, state, object, z)
        {
            out.push(z);
        }
    }
    out
}
