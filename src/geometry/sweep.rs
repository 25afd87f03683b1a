//! Exact collision checks for a shape translating along a straight segment.
//!
//! For a convex shape translating against a convex obstacle, the signed distance is the signed
//! distance of a point moving on a line to their Minkowski difference, which is a convex
//! function of the path parameter. Its minimum over the segment is therefore found exactly (to
//! [`LOCATE`]) by golden-section search, with no sampling resolution to choose. The signed
//! distance is also 1-Lipschitz in the distance travelled, which gives a cheap lower bound that
//! skips most obstacles without searching; bounding boxes and disks apart skip them before any
//! distance is computed. Where it does not, the tangent lines of the convex
//! distance (its slope is the separating normal along the path) bound it from below; a few
//! cutting-plane steps certify most grazing passes, and only the rest are searched.

use parry2d_f64::math::Vec2;

use super::COLLISION_TOLERANCE;
use super::segment::point_segment_distance;
use super::shape::{Convex, SignedDistance};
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

/// Cutting-plane steps [`clear_by_tangents`] takes before leaving the decision to the search.
const TANGENT_STEPS: usize = 8;
/// Margin (meters) a tangent bound must clear the floor by, for rounding in the normals.
const TANGENT_SAFETY: f64 = 1e-9;

/// A point of the distance along a sweep: where (meters along the path), the distance and its
/// slope (the separating normal dotted with the direction of travel).
#[derive(Debug, Clone, Copy)]
struct Tangent {
    s: f64,
    f: f64,
    g: f64,
}

/// Whether the distance between `part` moving from `a` to `b` and `shape` at `c` stays at least
/// `floor` (meters) on the whole segment, certified by tangent lines: the distance is convex in
/// the path parameter, so each tangent is below it, and where two tangents around the minimum
/// meet bounds it from below (Kelley's cutting planes). `fa` and `fb` are the distances at the
/// ends, already computed. `false` means undecided (or below the floor), never clear.
fn clear_by_tangents(
    part: &Convex,
    (a, b): (Vec2, Vec2),
    shape: &Convex,
    c: Vec2,
    (fa, fb): (SignedDistance, SignedDistance),
    floor: f64,
) -> bool {
    let d = b - a;
    let len = d.length();
    if len <= 0.0 {
        return fa.distance >= floor;
    }
    let u = d / len;
    let mut lo = Tangent {
        s: 0.0,
        f: fa.distance,
        g: fa.normal.dot(u),
    };
    let mut hi = Tangent {
        s: len,
        f: fb.distance,
        g: fb.normal.dot(u),
    };
    for _ in 0..TANGENT_STEPS {
        if lo.f < floor || hi.f < floor {
            return false;
        }
        // Rising from the start, or falling to the end: the minimum is that end's value.
        if lo.g >= 0.0 || hi.g <= 0.0 {
            return true;
        }
        let s = ((hi.f - lo.f + lo.g * lo.s - hi.g * hi.s) / (lo.g - hi.g)).clamp(lo.s, hi.s);
        let bound = lo.f + lo.g * (s - lo.s);
        if !bound.is_finite() {
            return false;
        }
        if bound >= floor + TANGENT_SAFETY {
            return true;
        }
        let m = part.distance(a + u * s, shape, c);
        let t = Tangent {
            s,
            f: m.distance,
            g: m.normal.dot(u),
        };
        if t.g > 0.0 {
            hi = t;
        } else {
            lo = t;
        }
    }
    false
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
            let (pa, pb) = (a + off, b + off);
            let part_half = part.aabb_half_extents();
            let (lo, hi) = (pa.min(pb) - part_half, pa.max(pb) + part_half);
            for (obstacle, shape, c) in self.obstacles(objects, mover) {
                // Bounding boxes, then bounding disks, apart: the shapes are apart too.
                let half = shape.aabb_half_extents();
                let (slo, shi) = (c - half, c + half);
                if slo.x > hi.x || slo.y > hi.y || lo.x > shi.x || lo.y > shi.y {
                    continue;
                }
                let reach = part.bounding_radius() + shape.bounding_radius();
                if point_segment_distance(c, pa, pb) > reach {
                    continue;
                }
                let sa = part.distance(pa, shape, c);
                let sb = part.distance(pb, shape, c);
                // 1-Lipschitz lower bound over the segment.
                if (sa.distance + sb.distance - len) / 2.0 >= -COLLISION_TOLERANCE {
                    continue;
                }
                if clear_by_tangents(part, (pa, pb), shape, c, (sa, sb), -COLLISION_TOLERANCE) {
                    continue;
                }
                let (v, t) = part_minimum(part, pa, pb, shape, c);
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

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};

    use super::*;
    use crate::geometry::RoundedBox;

    fn random_shape(rng: &mut impl Rng) -> Convex {
        if rng.random_bool(0.3) {
            return Convex::disk(rng.random_range(0.05..0.3));
        }
        let size: [f64; 2] = [rng.random_range(0.05..1.5), rng.random_range(0.05..1.5)];
        let radius = rng.random_range(0.0..0.5) * size[0].min(size[1]) / 2.0;
        Convex::rounded_box(&RoundedBox {
            center: [0.0, 0.0],
            size,
            angle: rng.random_range(-3.2..3.2),
            radius,
        })
    }

    /// The bounds-only lower bound never exceeds the signed distance, and is often positive.
    #[test]
    fn distance_lower_bound_is_a_lower_bound() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(11);
        let mut positive = 0;
        for _ in 0..20000 {
            let (a, b) = (random_shape(&mut rng), random_shape(&mut rng));
            let pa = Vec2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0));
            let pb = Vec2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0));
            let lb = a.distance_lower_bound(pa, &b, pb);
            let d = a.distance(pa, &b, pb).distance;
            assert!(lb <= d + 1e-12, "{lb} > {d}");
            positive += usize::from(lb > 0.0);
        }
        assert!(positive > 5000, "{positive}");
    }

    /// A tangent certificate is never wrong: wherever it says clear, the exact search finds no
    /// point below the floor. Sweeps are aimed to graze, so both answers occur.
    #[test]
    fn tangent_certificates_agree_with_the_search() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        let (mut certified, mut undecided) = (0, 0);
        for _ in 0..4000 {
            let (part, shape) = (random_shape(&mut rng), random_shape(&mut rng));
            let c = Vec2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
            let a = Vec2::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0));
            let b = Vec2::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0));
            let (exact, _) = part_minimum(&part, a, b, &shape, c);
            // Floors just below, at and just above the true minimum, and far off.
            for floor in [exact - 1e-3, exact - 1e-6, exact + 1e-6, exact - 0.5] {
                let ends = (part.distance(a, &shape, c), part.distance(b, &shape, c));
                if clear_by_tangents(&part, (a, b), &shape, c, ends, floor) {
                    certified += 1;
                    assert!(exact >= floor - 1e-8, "{exact} < {floor}: {a} {b} {c}");
                } else {
                    undecided += 1;
                }
            }
        }
        assert!(
            certified > 4000 && undecided > 4000,
            "{certified} {undecided}"
        );
    }
}
