//! Small exact convex polygons: the cores of configuration-space obstacles.
//!
//! A polygon here may degenerate to a segment (two vertices) or a point (one). Distances are
//! computed in closed form, so a passage exactly as wide as the moving shape stays open.

use crate::geometry::{Vec2, point_segment_distance, point_segment_distance_sq};

/// A convex polygon with counter-clockwise vertices (1, 2 or at least 3 of them), in world
/// coordinates.
#[derive(Debug, Clone)]
pub struct Polygon {
    vertices: Vec<Vec2>,
    /// Axis-aligned bounds: (min, max).
    bounds: (Vec2, Vec2),
    /// A bounding circle: every vertex is within `reach` meters of `center`.
    center: Vec2,
    reach: f64,
}

fn cross(o: Vec2, a: Vec2, b: Vec2) -> f64 {
    (a - o).perp_dot(b - o)
}

/// Whether segments `a`-`b` and `c`-`d` intersect (touching counts).
fn segments_intersect(a: Vec2, b: Vec2, c: Vec2, d: Vec2) -> bool {
    let d1 = cross(c, d, a);
    let d2 = cross(c, d, b);
    let d3 = cross(a, b, c);
    let d4 = cross(a, b, d);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |p: Vec2, q: Vec2, r: Vec2, side: f64| {
        side == 0.0 && point_segment_distance(r, p, q) == 0.0
    };
    on(c, d, a, d1) || on(c, d, b, d2) || on(a, b, c, d3) || on(a, b, d, d4)
}

impl Polygon {
    /// The convex hull of `points` (Andrew's monotone chain). Empty input gives the origin.
    pub fn hull(points: &[Vec2]) -> Self {
        let mut pts: Vec<Vec2> = points.to_vec();
        pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
        pts.dedup_by(|a, b| (*a - *b).length_squared() < 1e-24);
        let vertices = if pts.len() <= 2 {
            if pts.is_empty() {
                vec![Vec2::ZERO]
            } else {
                pts
            }
        } else {
            let mut lower: Vec<Vec2> = Vec::new();
            for &p in &pts {
                while lower.len() >= 2
                    && cross(lower[lower.len() - 2], lower[lower.len() - 1], p) <= 0.0
                {
                    lower.pop();
                }
                lower.push(p);
            }
            let mut upper: Vec<Vec2> = Vec::new();
            for &p in pts.iter().rev() {
                while upper.len() >= 2
                    && cross(upper[upper.len() - 2], upper[upper.len() - 1], p) <= 0.0
                {
                    upper.pop();
                }
                upper.push(p);
            }
            lower.pop();
            upper.pop();
            lower.extend(upper);
            lower
        };
        let mut lo = Vec2::splat(f64::INFINITY);
        let mut hi = Vec2::splat(f64::NEG_INFINITY);
        for v in &vertices {
            lo = lo.min(*v);
            hi = hi.max(*v);
        }
        let center = (lo + hi) / 2.0;
        let reach = vertices
            .iter()
            .map(|v| (*v - center).length())
            .fold(0.0, f64::max);
        Self {
            vertices,
            bounds: (lo, hi),
            center,
            reach,
        }
    }

    /// The Minkowski sum of `a` placed at `at_a` and `b` placed at `at_b` (vertex lists relative
    /// to their centers).
    pub fn minkowski(a: &[Vec2], at_a: Vec2, b: &[Vec2], at_b: Vec2) -> Self {
        let mut pts = Vec::with_capacity(a.len() * b.len());
        for &u in a {
            for &v in b {
                pts.push(at_a + u + at_b + v);
            }
        }
        Self::hull(&pts)
    }

    /// The inner parallel body at distance `d` (meters, `d >= 0`): the points at least `d` inside
    /// the polygon, i.e. the polygon clipped by each edge's half-plane moved `d` inwards. `None`
    /// when nothing is left (a polygon thinner than `2 d`, a segment or a point).
    pub fn shrunk(&self, d: f64) -> Option<Self> {
        if self.vertices.len() < 3 {
            return None;
        }
        let mut pts = self.vertices.clone();
        for (a, b) in self.edges() {
            let e = b - a;
            let len = e.length();
            if len <= 0.0 {
                continue;
            }
            // Interior is to the left of a counter-clockwise edge: keep cross(e, p - a) >= d |e|.
            let side = |p: Vec2| e.perp_dot(p - a) / len - d;
            let mut kept = Vec::with_capacity(pts.len() + 1);
            for i in 0..pts.len() {
                let (p, q) = (pts[i], pts[(i + 1) % pts.len()]);
                let (sp, sq) = (side(p), side(q));
                if sp >= 0.0 {
                    kept.push(p);
                }
                if (sp >= 0.0) != (sq >= 0.0) {
                    kept.push(p + (q - p) * (sp / (sp - sq)));
                }
            }
            pts = kept;
            if pts.is_empty() {
                return None;
            }
        }
        let inner = Self::hull(&pts);
        let area: f64 = {
            let v = &inner.vertices;
            (0..v.len())
                .map(|i| v[i].perp_dot(v[(i + 1) % v.len()]))
                .sum::<f64>()
                / 2.0
        };
        (inner.vertices.len() >= 3 && area > 0.0).then_some(inner)
    }

    /// The vertices, counter-clockwise.
    pub fn vertices(&self) -> &[Vec2] {
        &self.vertices
    }

    /// Axis-aligned bounds (min, max).
    pub fn bounds(&self) -> (Vec2, Vec2) {
        self.bounds
    }

    fn edges(&self) -> impl Iterator<Item = (Vec2, Vec2)> + '_ {
        let n = self.vertices.len();
        let count = if n <= 1 {
            0
        } else if n == 2 {
            1
        } else {
            n
        };
        (0..count).map(move |i| (self.vertices[i], self.vertices[(i + 1) % n]))
    }

    /// Whether `p` is inside or on the polygon (only a polygon with three or more vertices has
    /// an inside).
    fn contains(&self, p: Vec2) -> bool {
        self.vertices.len() >= 3 && self.edges().all(|(a, b)| cross(a, b, p) >= 0.0)
    }

    /// Signed distance from `p`: negative inside.
    pub fn signed_distance(&self, p: Vec2) -> f64 {
        let d = match self.vertices.len() {
            1 => (p - self.vertices[0]).length(),
            _ => self
                .edges()
                .map(|(a, b)| point_segment_distance(p, a, b))
                .fold(f64::INFINITY, f64::min),
        };
        if self.contains(p) { -d } else { d }
    }

    /// Signed distance from the segment `a`-`b` to the polygon: the smallest signed distance of
    /// its points, so negative (minus the deepest penetration) when it passes through the inside.
    /// A polygon of fewer than three vertices has no inside: 0 when they meet.
    pub fn segment_signed_distance(&self, a: Vec2, b: Vec2) -> f64 {
        let d = self.segment_distance(a, b);
        if d > 0.0 || self.vertices.len() < 3 {
            return d;
        }
        // Inside, the depth of a point is the smallest of its distances to the edges' lines,
        // each linear along the segment: the deepest point is at an end or where two of them
        // cross.
        let lines: Vec<(f64, f64)> = self
            .edges()
            .map(|(u, v)| {
                let e = v - u;
                let len = e.length().max(f64::MIN_POSITIVE);
                let ha = e.perp_dot(a - u) / len;
                (ha, e.perp_dot(b - u) / len - ha)
            })
            .collect();
        let depth = |t: f64| {
            lines
                .iter()
                .map(|(h0, dh)| h0 + dh * t)
                .fold(f64::INFINITY, f64::min)
        };
        let mut best = depth(0.0).max(depth(1.0));
        for (i, (h0, dh)) in lines.iter().enumerate() {
            for (g0, dg) in &lines[i + 1..] {
                if dh != dg {
                    let t = (g0 - h0) / (dh - dg);
                    if (0.0..=1.0).contains(&t) {
                        best = best.max(depth(t));
                    }
                }
            }
        }
        -best.max(0.0)
    }

    /// Whether [`Polygon::segment_signed_distance`] of `a`-`b` is at least `t` meters: for a
    /// positive `t` by the cheaper [`Polygon::segment_keeps`], else by the signed distance.
    pub fn segment_at_least(&self, a: Vec2, b: Vec2, t: f64) -> bool {
        if t > 0.0 {
            self.segment_keeps(a, b, t)
        } else {
            self.segment_signed_distance(a, b) >= t
        }
    }

    /// Whether the segment `a`-`b` keeps at least `t` meters (`t > 0`) from the polygon, i.e.
    /// [`Polygon::segment_distance`] `>= t`; decided by the bounds or the bounding circle where
    /// they can, else feature by feature on squared distances, stopping at the first one nearer
    /// than `t`.
    pub fn segment_keeps(&self, a: Vec2, b: Vec2, t: f64) -> bool {
        // Apart by more than `t` along an axis: apart by more than `t`.
        let (lo, hi) = self.bounds;
        if a.x.max(b.x) < lo.x - t
            || a.y.max(b.y) < lo.y - t
            || a.x.min(b.x) > hi.x + t
            || a.y.min(b.y) > hi.y + t
        {
            return true;
        }
        let far = self.reach + t;
        if point_segment_distance_sq(self.center, a, b) >= far * far {
            return true;
        }
        if self.vertices.len() >= 3 {
            return self.segment_keeps_polygon(a, b, t);
        }
        let t2 = t * t;
        for (u, v) in self.edges() {
            if point_segment_distance_sq(u, a, b) < t2
                || point_segment_distance_sq(v, a, b) < t2
                || point_segment_distance_sq(a, u, v) < t2
                || point_segment_distance_sq(b, u, v) < t2
                || segments_intersect(a, b, u, v)
            {
                return false;
            }
        }
        // One vertex has no edges.
        self.vertices.len() != 1 || point_segment_distance_sq(self.vertices[0], a, b) >= t2
    }

    /// [`Polygon::segment_keeps`] for three or more vertices. The separating-axis test on the
    /// edge normals and the segment's normal decides whether they meet; apart, their distance is
    /// that of a vertex to the segment or of an end to an edge whose line it is outside of.
    fn segment_keeps_polygon(&self, a: Vec2, b: Vec2, t: f64) -> bool {
        let mut separated = false;
        for (u, v) in self.edges() {
            let e = v - u;
            let len = e.length();
            // Signed distances times `len`, negative outside (vertices are counter-clockwise).
            let (ha, hb) = (e.perp_dot(a - u), e.perp_dot(b - u));
            // Both ends at least `t` beyond the edge's line: the whole segment is.
            if ha <= -t * len && hb <= -t * len {
                return true;
            }
            separated |= ha < 0.0 && hb < 0.0;
        }
        if !separated {
            let d = b - a;
            let (mut left, mut right) = (false, false);
            for &v in &self.vertices {
                let c = d.perp_dot(v - a);
                left |= c >= 0.0;
                right |= c <= 0.0;
            }
            if left && right {
                return false;
            }
        }
        let t2 = t * t;
        if self
            .vertices
            .iter()
            .any(|&v| point_segment_distance_sq(v, a, b) < t2)
        {
            return false;
        }
        !self.edges().any(|(u, v)| {
            let e = v - u;
            [a, b]
                .into_iter()
                .any(|p| e.perp_dot(p - u) < 0.0 && point_segment_distance_sq(p, u, v) < t2)
        })
    }

    /// Distance from the segment `a`-`b` to the polygon: 0 when they meet.
    pub fn segment_distance(&self, a: Vec2, b: Vec2) -> f64 {
        if self.contains(a) || self.contains(b) {
            return 0.0;
        }
        let mut best = f64::INFINITY;
        for (u, v) in self.edges() {
            if segments_intersect(a, b, u, v) {
                return 0.0;
            }
            best = best
                .min(point_segment_distance(u, a, b))
                .min(point_segment_distance(v, a, b));
            best = best
                .min(point_segment_distance(a, u, v))
                .min(point_segment_distance(b, u, v));
        }
        if self.vertices.len() == 1 {
            best = point_segment_distance(self.vertices[0], a, b);
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_distances() {
        let sq = Polygon::hull(&[
            Vec2::new(0.0, 0.0),
            Vec2::new(1.0, 0.0),
            Vec2::new(1.0, 1.0),
            Vec2::new(0.0, 1.0),
            Vec2::new(0.5, 0.5),
        ]);
        assert_eq!(sq.vertices().len(), 4);
        assert!((sq.signed_distance(Vec2::new(2.0, 0.5)) - 1.0).abs() < 1e-12);
        assert!((sq.signed_distance(Vec2::new(0.5, 0.75)) + 0.25).abs() < 1e-12);
        assert!(
            (sq.segment_distance(Vec2::new(-1.0, 2.0), Vec2::new(2.0, 2.0)) - 1.0).abs() < 1e-12
        );
        assert_eq!(
            sq.segment_distance(Vec2::new(-1.0, 0.5), Vec2::new(2.0, 0.5)),
            0.0
        );
        // Through the middle, the deepest point is 0.5 inside; grazing an edge, 0.
        let through = sq.segment_signed_distance(Vec2::new(-1.0, 0.5), Vec2::new(2.0, 0.5));
        assert!((through + 0.5).abs() < 1e-12, "{through}");
        let cut = sq.segment_signed_distance(Vec2::new(-1.0, 0.1), Vec2::new(0.5, 0.1));
        assert!((cut + 0.1).abs() < 1e-12, "{cut}");
        assert_eq!(
            sq.segment_signed_distance(Vec2::new(-1.0, 1.0), Vec2::new(2.0, 1.0)),
            0.0
        );
        assert!(
            (sq.segment_signed_distance(Vec2::new(-1.0, 2.0), Vec2::new(2.0, 2.0)) - 1.0).abs()
                < 1e-12
        );
        // Passing the corner (1, 1) diagonally at distance 0.1.
        let n = Vec2::new(1.0, 1.0).normalize() * 0.1;
        let d = Vec2::new(1.0, -1.0);
        let c = Vec2::new(1.0, 1.0) + n;
        assert!((sq.segment_distance(c - d, c + d) - 0.1).abs() < 1e-12);
    }

    /// The early-exit test agrees with the distance, including near the threshold.
    #[test]
    fn segment_keeps_agrees_with_the_distance() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        let mut v =
            |r: std::ops::Range<f64>| Vec2::new(rng.random_range(r.clone()), rng.random_range(r));
        let mut polys: Vec<Polygon> = (0..8)
            .map(|_| Polygon::hull(&[v(-1.0..1.0), v(-1.0..1.0), v(-1.0..1.0), v(-1.0..1.0)]))
            .collect();
        polys.push(Polygon::hull(&[v(-1.0..1.0), v(-1.0..1.0)]));
        polys.push(Polygon::hull(&[v(-1.0..1.0)]));
        let (mut kept, mut not) = (0, 0);
        for poly in &polys {
            for _ in 0..3000 {
                let (a, b) = (v(-2.5..2.5), v(-2.5..2.5));
                let d = poly.segment_distance(a, b);
                for t in [0.05, 0.3, d * (1.0 + 1e-9), d * (1.0 - 1e-9)] {
                    if t <= 0.0 {
                        continue;
                    }
                    let keeps = poly.segment_keeps(a, b, t);
                    assert_eq!(keeps, d >= t, "{a} {b} {t} {d}");
                    if keeps { kept += 1 } else { not += 1 }
                }
            }
        }
        assert!(kept > 1000 && not > 1000, "{kept} {not}");
    }

    #[test]
    fn shrunk_square_and_sliver() {
        let sq = Polygon::hull(&[
            Vec2::new(0.0, 0.0),
            Vec2::new(1.0, 0.0),
            Vec2::new(1.0, 1.0),
            Vec2::new(0.0, 1.0),
        ]);
        let s = sq.shrunk(0.1).unwrap();
        let (lo, hi) = s.bounds();
        assert!(
            (lo - Vec2::splat(0.1)).length() < 1e-12 && (hi - Vec2::splat(0.9)).length() < 1e-12
        );
        assert!((s.signed_distance(Vec2::new(2.0, 0.5)) - 1.1).abs() < 1e-12);
        assert!(sq.shrunk(0.5).is_none());
        let sliver = Polygon::hull(&[Vec2::ZERO, Vec2::new(1.0, 0.0), Vec2::new(1.0, 1e-6)]);
        assert!(sliver.shrunk(1e-5).is_none());
    }

    #[test]
    fn minkowski_of_two_boxes_is_a_box() {
        let a = [
            Vec2::new(-0.1, -0.1),
            Vec2::new(0.1, -0.1),
            Vec2::new(0.1, 0.1),
            Vec2::new(-0.1, 0.1),
        ];
        let b = [
            Vec2::new(-0.5, -0.2),
            Vec2::new(0.5, -0.2),
            Vec2::new(0.5, 0.2),
            Vec2::new(-0.5, 0.2),
        ];
        let m = Polygon::minkowski(&a, Vec2::new(1.0, 0.0), &b, Vec2::ZERO);
        assert_eq!(m.vertices().len(), 4);
        let (lo, hi) = m.bounds();
        assert!(
            (lo - Vec2::new(0.4, -0.3)).length() < 1e-12
                && (hi - Vec2::new(1.6, 0.3)).length() < 1e-12,
            "{lo} {hi}"
        );
    }
}
