//! A lower bound on the signed distance of two shapes from their bounding disks and axis-aligned
//! boxes, with the sums of both shapes' bounds computed once for a pair that is tested often.

use super::{Convex, Vec2};

/// The bounds of one pair of shapes: the sum of their bounding radii and of their axis-aligned
/// half extents, meters. The signed distance of the two, centers `delta` apart, is at least
/// [`PairBound::lower_bound`] of `delta`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairBound {
    disks: f64,
    boxes: Vec2,
}

impl PairBound {
    /// The bounds of `a` and `b` (either order).
    pub fn new(a: &Convex, b: &Convex) -> Self {
        Self {
            disks: a.bounding_radius() + b.bounding_radius(),
            boxes: a.aabb_half_extents() + b.aabb_half_extents(),
        }
    }

    /// A lower bound on the signed distance, meters, of the two shapes with centers `delta`
    /// apart: the gap of the bounding disks and, when the boxes are apart, the larger of that
    /// and the gap of the boxes.
    pub fn lower_bound(&self, delta: Vec2) -> f64 {
        let disks = delta.length() - self.disks;
        let gap = delta.abs() - self.boxes;
        let boxes = gap.x.max(gap.y);
        if boxes > 0.0 { disks.max(boxes) } else { disks }
    }

    /// Whether [`PairBound::lower_bound`] of `delta` is below `margin` (meters, `>= 0`), without
    /// a square root.
    pub fn below(&self, delta: Vec2, margin: f64) -> bool {
        let gap = delta.abs() - self.boxes;
        if gap.x.max(gap.y) >= margin {
            return false;
        }
        let r = self.disks + margin;
        delta.length_squared() < r * r
    }
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};

    use super::*;
    use crate::geometry::RoundedBox;

    /// The bound holds for random turned, rounded boxes and disks, and `below` answers as the
    /// bound does (away from rounding at the margin itself).
    #[test]
    fn the_bound_holds_and_below_agrees_with_it() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let shape = |rng: &mut rand_chacha::ChaCha8Rng| {
            let radius = rng.random_range(0.0..0.1);
            if rng.random_bool(0.2) {
                return Convex::disk(radius + 0.05);
            }
            let size = [rng.random_range(0.2..1.0), rng.random_range(0.2..1.0)];
            Convex::rounded_box(&RoundedBox {
                center: [0.0, 0.0],
                size,
                angle: rng.random_range(-3.2..3.2),
                radius,
            })
        };
        let mut below = 0;
        for _ in 0..4000 {
            let (a, b) = (shape(&mut rng), shape(&mut rng));
            let bound = PairBound::new(&a, &b);
            let at = Vec2::new(rng.random_range(-1.5..1.5), rng.random_range(-1.5..1.5));
            let lb = bound.lower_bound(at);
            assert!(lb <= a.distance(at, &b, Vec2::ZERO).distance + 1e-12);
            for margin in [0.0, 1e-3, 0.2] {
                if (lb - margin).abs() > 1e-9 {
                    assert_eq!(bound.below(at, margin), lb < margin, "{at} {margin}");
                    below += usize::from(lb < margin);
                }
            }
        }
        assert!(below > 1000, "{below}");
    }
}
