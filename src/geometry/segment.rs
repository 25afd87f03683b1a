//! Distances between points and segments in the plane.

use super::Vec2;

/// Squared distance from `p` to the segment `a`-`b` (square meters); a degenerate segment is its
/// point.
pub fn point_segment_distance_sq(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    (nearest_on_segment(p, a, b) - p).length_squared()
}

/// The point of the segment `a`-`b` nearest to `p`; a degenerate segment is its point.
pub fn nearest_on_segment(p: Vec2, a: Vec2, b: Vec2) -> Vec2 {
    let ab = b - a;
    let len2 = ab.length_squared();
    let t = if len2 > 0.0 {
        ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    a + ab * t
}

/// Distance from `p` to the segment `a`-`b`, meters.
pub fn point_segment_distance(p: Vec2, a: Vec2, b: Vec2) -> f64 {
    point_segment_distance_sq(p, a, b).sqrt()
}
