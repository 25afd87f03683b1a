//! Shapes the motion module's tests build their rooms from.

use super::cspace::CObstacle;
use super::polygon::Polygon;
use crate::geometry::{Obstacle, RoundedBox, Vec2};

/// A rounded box at `center` of `size`, turned by `angle` radians.
pub fn turned(center: [f64; 2], size: [f64; 2], radius: f64, angle: f64) -> RoundedBox {
    RoundedBox {
        angle,
        ..RoundedBox::axis_aligned(center, size, radius)
    }
}

/// A C-obstacle: the box of center `c` and half extents `h`, rounded by `radius`, standing
/// for wall `wall`.
pub fn box_obstacle(c: Vec2, h: Vec2, radius: f64, wall: usize) -> CObstacle {
    let corners = [
        c - h,
        c + Vec2::new(h.x, -h.y),
        c + h,
        c + Vec2::new(-h.x, h.y),
    ];
    CObstacle {
        core: Polygon::hull(&corners),
        radius,
        obstacle: Obstacle::Wall(wall),
    }
}
