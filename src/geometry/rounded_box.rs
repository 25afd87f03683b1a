//! The rounded box: the shape of every wall and movable object.

use serde::{Deserialize, Serialize};

/// A rectangle with rounded corners, the shape of every wall and movable object.
///
/// Invariants (checked by the puzzle's validation): `size` components are finite
/// and positive, `0 <= radius <= min(size) / 2`, `center` and `angle` are finite.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RoundedBox {
    /// Center in world coordinates, meters.
    pub center: [f64; 2],
    /// Outer extents along the box's own x and y axes, including the corner rounding, meters.
    pub size: [f64; 2],
    /// Corner radius, meters.
    pub radius: f64,
    /// Orientation: counter-clockwise rotation of the box's x axis from the world x axis, radians.
    pub angle: f64,
}

impl RoundedBox {
    /// An axis-aligned rounded box.
    pub fn axis_aligned(center: [f64; 2], size: [f64; 2], radius: f64) -> Self {
        Self {
            center,
            size,
            radius,
            angle: 0.0,
        }
    }

    /// The axis-aligned box that bounds it: `[x_min, x_max, y_min, y_max]`, meters (the
    /// rotated rectangle's corners, ignoring the rounding).
    pub fn aabb(&self) -> [f64; 4] {
        rotated_aabb(self.center, self.size, self.angle)
    }
}

/// The axis-aligned bounds `[x_min, x_max, y_min, y_max]` of a `size` rectangle centred at
/// `center` and turned by `angle` radians.
pub fn rotated_aabb(center: [f64; 2], size: [f64; 2], angle: f64) -> [f64; 4] {
    let (s, c) = angle.sin_cos();
    let rx = (c.abs() * size[0] + s.abs() * size[1]) / 2.0;
    let ry = (s.abs() * size[0] + c.abs() * size[1]) / 2.0;
    [
        center[0] - rx,
        center[0] + rx,
        center[1] - ry,
        center[1] + ry,
    ]
}
