//! Distances between points and segments in the plane.

use super::Vec2;

/// Squared distance from `p` to the segment `a`-`b` (square meters); a degenerate segment is its
/// point.
pub fn point_segment_distance_sq(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    let ab = b - a;
    let len2 = ab.length_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + ab * t - p).length_squared()
}

/// Distance from `p` to the segment `a`-`b`, meters.
pub fn point_segment_distance(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    point_segment_distance_sq(p, a, b).sqrt()
}
