//! Exact collision checks for a shape translating along a straight segment.
//!
//! For a convex shape translating against a convex obstacle, the signed distance is the signed
//! distance of a point moving on a line to their Minkowski difference, which is a convex
//! function of the path parameter. Its minimum over the segment is therefore found exactly (to
//! [`LOCATE`]) by golden-section search, with no sampling resolution to choose. The signed
//! distance is also 1-Lipschitz in the distance travelled, which gives a cheap lower bound that
//! skips most obstacles without searching.

use parry2d_f64::math::Vec2;

use super::COLLISION_TOLERANCE;
use super::shape::Convex;
use super::world::{Mover, Obstacle, World};

/// The resolution (meters along the path) to which the minimum's location is found; the minimum
/// value is then exact to the same amount.
pub const LOCATE: f64 = 1e-7;

/// The deepest point of a sweep.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepMinimum {
    /// The least signed distance along the segment, meters.
    pub distance: f64,
    /// The agent position where it occurs.
    pub at: Vec2,
    pub obstacle: Obstacle,
    /// Whether the carried object (rather than the agent disk) is the part nearest the obstacle.
    pub carried_part: bool,
}

/// Minimum over `s in [0, len]` of a convex function `f`, by golden-section search.
fn convex_minimum(len: f64, f: impl Fn(f64) -> f64) -> (f64, f64) {
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let (mut lo, mut hi) = (0.0, len);
    let mut x1 = hi - ratio * (hi - lo);
    let mut x2 = lo + ratio * (hi - lo);
    let (mut f1, mut f2) = (f(x1), f(x2));
    // Each step shrinks the interval by `ratio`; bounded for any finite input.
    for _ in 0..200 {
        if hi - lo <= LOCATE {
            break;
        }
        if f1 <= f2 {
            hi = x2;
            x2 = x1;
            f2 = f1;
            x1 = hi - ratio * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            x1 = x2;
            f1 = f2;
            x2 = lo + ratio * (hi - lo);
            f2 = f(x2);
        }
    }
    let (s0, v0) = (0.0, f(0.0));
    let (s1, v1) = (len, f(len));
    let (sm, vm) = if f1 <= f2 { (x1, f1) } else { (x2, f2) };
    [(s0, v0), (s1, v1), (sm, vm)]
        .into_iter()
        .fold((sm, vm), |best, c| if c.1 < best.1 { c } else { best })
}

/// The minimum signed distance between `part` moving from `a` to `b` and `shape` at `c`.
/// Returns `(distance, agent parameter along the segment in [0, 1])`.
pub fn part_minimum(part: &Convex, a: Vec2, b: Vec2, shape: &Convex, c: Vec2) -> (f64, f64) {
    let d = b - a;
    let len = d.length();
    let at = |s: f64| if len > 0.0 { a + d * (s / len) } else { a };
    let f = |s: f64| part.distance(at(s), shape, c).distance;
    let (s, v) = convex_minimum(len, f);
    (v, if len > 0.0 { s / len } else { 0.0 })
}

impl World {
    /// The deepest penetration of `mover` while the agent moves in a straight line from `a` to
    /// `b`, among the obstacles it comes within the tolerance of; `None` when the whole segment
    /// keeps every part at least `-COLLISION_TOLERANCE` from everything (i.e. is collision free,
    /// limits aside). Exact up to [`LOCATE`].
    pub fn sweep_penetration(
        &self,
        objects: &[Vec2],
        mover: Mover,
        a: Vec2,
        b: Vec2,
    ) -> Option<SweepMinimum> {
        let len = (b - a).length();
        let mut worst: Option<SweepMinimum> = None;
        for (part, off, carried_part) in self.parts(mover, Vec2::ZERO) {
            for (obstacle, shape, c) in self.obstacles(objects, mover) {
                let da = part.distance(a + off, shape, c).distance;
                let db = part.distance(b + off, shape, c).distance;
                // 1-Lipschitz lower bound over the segment.
                if (da + db - len) / 2.0 >= -COLLISION_TOLERANCE {
                    continue;
                }
                let (v, t) = part_minimum(part, a + off, b + off, shape, c);
                if v < -COLLISION_TOLERANCE && worst.is_none_or(|w| v < w.distance) {
                    worst = Some(SweepMinimum {
                        distance: v,
                        at: a + (b - a) * t,
                        obstacle,
                        carried_part,
                    });
                }
            }
        }
        worst
    }
}
