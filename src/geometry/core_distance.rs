//! The signed distance between two sharp convex cores (segments or boxes) in closed form.
//!
//! Both kinds are oriented boxes: a segment is a box of zero width along it. For two convex
//! polygons A and B the Minkowski difference A - B is a convex polygon whose edges are parallel
//! to the edges of A and of B. So when they overlap, the smallest translation that separates
//! them is along one of the boxes' axes (the separating axis test over the four is exact; the
//! extra axis of a segment only adds a lower bound), and when they are apart, the nearest
//! points are a corner of one and a point of the other. Both answers take a handful of dot
//! products, no iteration, so they are exact up to rounding.

use super::Vec2;

/// A sharp convex core placed in the world: the box of center `center`, unit axis `axis`
/// (the second axis is it turned counter-clockwise) and half extents `half` along them,
/// meters.
///
/// Invariant: `axis` has unit length; `half` is `>= 0` in both coordinates (zero in one for a
/// segment, in both for a point).
#[derive(Debug, Clone, Copy)]
pub(super) struct CorePolygon {
    center: Vec2,
    axis: Vec2,
    half: Vec2,
}

impl CorePolygon {
    /// The segment `a`-`b`.
    pub(super) fn segment(a: Vec2, b: Vec2) -> Self {
        let d = b - a;
        let len = d.length();
        let axis = if len > 0.0 { d / len } else { Vec2::X };
        Self {
            center: (a + b) / 2.0,
            axis,
            half: Vec2::new(len / 2.0, 0.0),
        }
    }

    /// The box of center `center`, turned so that its first axis is the unit `axis`, with
    /// half extents `half`.
    pub(super) fn oriented(center: Vec2, axis: Vec2, half: Vec2) -> Self {
        Self { center, axis, half }
    }

    /// The second axis.
    fn axis2(&self) -> Vec2 {
        self.axis.perp()
    }

    /// Half the extent along unit `u`.
    fn radius_along(&self, u: Vec2) -> f64 {
        self.half.x * self.axis.dot(u).abs() + self.half.y * self.axis2().dot(u).abs()
    }

    /// The four corners (repeated where the box is degenerate).
    fn corners(&self) -> [Vec2; 4] {
        let (a, b) = (self.axis * self.half.x, self.axis2() * self.half.y);
        let c = self.center;
        [c - a - b, c + a - b, c + a + b, c - a + b]
    }

    /// The point of the box nearest to `p`, and its squared distance (zero inside).
    fn nearest(&self, p: Vec2) -> (Vec2, f64) {
        let d = p - self.center;
        let (x, y) = (d.dot(self.axis), d.dot(self.axis2()));
        let (cx, cy) = (
            x.clamp(-self.half.x, self.half.x),
            y.clamp(-self.half.y, self.half.y),
        );
        let q = self.center + self.axis * cx + self.axis2() * cy;
        (q, (x - cx) * (x - cx) + (y - cy) * (y - cy))
    }
}

/// Signed distance between cores `a` and `b` (negative: the depth of their overlap) and the
/// unit normal pointing from `b` towards `a`, along which moving `a` increases it.
pub(super) fn core_distance(a: &CorePolygon, b: &CorePolygon) -> (f64, Vec2) {
    // The greatest gap over the boxes' axes. Every gap is a lower bound on the signed
    // distance, and while they overlap the greatest is equal to it.
    let d = a.center - b.center;
    let mut best = (f64::NEG_INFINITY, Vec2::X);
    for u in [a.axis, a.axis2(), b.axis, b.axis2()] {
        let along = d.dot(u);
        let gap = along.abs() - a.radius_along(u) - b.radius_along(u);
        if gap > best.0 {
            best = (gap, if along < 0.0 { -u } else { u });
        }
    }
    if best.0 < 0.0 {
        return best;
    }
    // Apart (or touching): the nearest pair is a corner of one and a point of the other.
    let mut nearest = (f64::INFINITY, Vec2::ZERO, Vec2::ZERO);
    for v in a.corners() {
        let (q, d2) = b.nearest(v);
        if d2 < nearest.0 {
            nearest = (d2, v, q);
        }
    }
    for v in b.corners() {
        let (q, d2) = a.nearest(v);
        if d2 < nearest.0 {
            nearest = (d2, q, v);
        }
    }
    let (d2, pa, pb) = nearest;
    let dist = d2.sqrt();
    if dist > 0.0 {
        (dist, (pa - pb) / dist)
    } else {
        // Touching: the separating axis found above is the normal.
        (0.0, best.1)
    }
}

#[cfg(test)]
mod tests {
    use parry2d_f64::math::Pose;
    use parry2d_f64::query;
    use parry2d_f64::shape::{ConvexPolygon, Segment, Shape};
    use rand::{Rng, SeedableRng};

    use super::*;

    /// A random box (counter-clockwise corners) or segment near the origin, and parry's shape
    /// of it in world coordinates.
    fn random_core(rng: &mut impl Rng) -> (CorePolygon, Box<dyn Shape>) {
        let c = Vec2::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
        let t: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        let (s, co) = t.sin_cos();
        let (ex, ey) = (Vec2::new(co, s), Vec2::new(-s, co));
        let hx = rng.random_range(0.01..0.6);
        if rng.random_bool(0.3) {
            let (a, b) = (c - ex * hx, c + ex * hx);
            (CorePolygon::segment(a, b), Box::new(Segment::new(a, b)))
        } else {
            let hy = rng.random_range(0.01..0.6);
            let corners = [
                c - ex * hx - ey * hy,
                c + ex * hx - ey * hy,
                c + ex * hx + ey * hy,
                c - ex * hx + ey * hy,
            ];
            let poly = ConvexPolygon::from_convex_polyline(corners.to_vec()).expect("convex");
            (
                CorePolygon::oriented(c, ex, Vec2::new(hx, hy)),
                Box::new(poly),
            )
        }
    }

    /// The closed form agrees with parry's contact query (GJK and EPA, independent code) on
    /// random pairs of boxes and segments, apart and overlapping: distance to 1e-9 m, normal
    /// to 1e-6 where the nearest points are unique.
    #[test]
    fn the_closed_form_agrees_with_parry_on_random_pairs() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(11);
        let (mut apart, mut overlapping) = (0, 0);
        for _ in 0..4000 {
            let (a, sa) = random_core(&mut rng);
            let (b, sb) = random_core(&mut rng);
            let id = Pose::identity();
            let c = query::contact(&id, &*sa, &id, &*sb, 1e6)
                .expect("supported")
                .expect("within the margin");
            let (d, n) = core_distance(&a, &b);
            assert!(
                (d - c.dist).abs() < 1e-9,
                "distance {d} against parry's {}",
                c.dist
            );
            assert!((n.length() - 1.0).abs() < 1e-12);
            if d.abs() > 1e-6 {
                assert!(
                    (n + c.normal1).length() < 1e-6,
                    "normal {n} against parry's {}",
                    -c.normal1
                );
            }
            if d > 0.0 {
                apart += 1;
            } else {
                overlapping += 1;
            }
        }
        assert!(apart > 500 && overlapping > 500, "{apart} {overlapping}");
    }

    /// Two boxes side by side at a known gap, and one sunk into the other by a known depth.
    #[test]
    fn known_gaps_and_depths() {
        let square = |c: Vec2, h: f64| CorePolygon::oriented(c, Vec2::X, Vec2::splat(h));
        let (d, n) = core_distance(&square(Vec2::new(1.3, 0.2), 0.5), &square(Vec2::ZERO, 0.5));
        assert!(
            (d - 0.3).abs() < 1e-12 && (n - Vec2::X).length() < 1e-12,
            "{d} {n}"
        );
        let (d, n) = core_distance(&square(Vec2::new(0.0, -0.9), 0.5), &square(Vec2::ZERO, 0.5));
        assert!(
            (d + 0.1).abs() < 1e-12 && (n + Vec2::Y).length() < 1e-12,
            "{d} {n}"
        );
        // Corner to corner along the diagonal.
        let (d, n) = core_distance(&square(Vec2::new(2.0, 2.0), 0.5), &square(Vec2::ZERO, 0.5));
        let r = std::f64::consts::SQRT_2;
        assert!((d - r).abs() < 1e-12 && (n - Vec2::new(1.0, 1.0) / r).length() < 1e-12);
    }
}
