//! One drawable shape: a rounded box in world coordinates, the only primitive of the renderer.
//! Disks, path segments, markers and density cells are all rounded boxes.

use bytemuck::{Pod, Zeroable};

pub use crate::palette::Rgba;

/// One instance of the shape shader (`shaders/shapes.wgsl`), laid out as its vertex buffer.
///
/// Invariants: `half_size` components are positive, `0 <= radius <= min(half_size)`,
/// `outline_width >= 0` (0 draws no outline). Units are meters and radians.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct Instance {
    /// Center, meters.
    pub center: [f32; 2],
    /// Half extents along the box's own axes, rounding included, meters.
    pub half_size: [f32; 2],
    /// Corner radius, angle (radians, counter-clockwise), outline width (meters), unused.
    pub params: [f32; 4],
    /// Interior color.
    pub fill: Rgba,
    /// Color of the band of `outline_width` inside the edge.
    pub outline: Rgba,
}

impl Instance {
    /// A rounded box with center, full size and corner radius in meters, angle in radians.
    pub fn rounded_box(center: [f64; 2], size: [f64; 2], radius: f64, angle: f64) -> Self {
        let hx = (size[0] / 2.0).max(1e-6);
        let hy = (size[1] / 2.0).max(1e-6);
        Self {
            center: [center[0] as f32, center[1] as f32],
            half_size: [hx as f32, hy as f32],
            params: [radius.clamp(0.0, hx.min(hy)) as f32, angle as f32, 0.0, 0.0],
            fill: [1.0; 4],
            outline: [0.0, 0.0, 0.0, 1.0],
        }
    }

    /// A disk of radius `r` meters.
    pub fn disk(center: [f64; 2], r: f64) -> Self {
        Self::rounded_box(center, [2.0 * r, 2.0 * r], r, 0.0)
    }

    /// A straight stroke from `a` to `b` with round caps, `width` meters wide.
    pub fn segment(a: [f64; 2], b: [f64; 2], width: f64) -> Self {
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let len = (dx * dx + dy * dy).sqrt();
        Self::rounded_box(
            [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0],
            [len + width, width],
            width / 2.0,
            dy.atan2(dx),
        )
    }

    /// This shape filled with `fill`.
    pub fn filled(mut self, fill: Rgba) -> Self {
        self.fill = fill;
        self
    }

    /// This shape with an outline `width` meters wide inside its edge.
    pub fn outlined(mut self, outline: Rgba, width: f64) -> Self {
        self.outline = outline;
        self.params[2] = width.max(0.0) as f32;
        self
    }
}

/// A polyline as round-capped segments, `width` meters wide, one color.
pub fn polyline(points: &[[f64; 2]], width: f64, color: Rgba) -> Vec<Instance> {
    points
        .windows(2)
        .map(|w| Instance::segment(w[0], w[1], width).filled(color))
        .collect()
}

/// An RGB puzzle color (`[0, 1]` components) with alpha `a`.
pub fn rgba(c: [f64; 3], a: f32) -> Rgba {
    [c[0] as f32, c[1] as f32, c[2] as f32, a]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segment_spans_its_end_points() {
        let s = Instance::segment([0.0, 0.0], [0.0, 2.0], 0.1);
        assert_eq!(s.center, [0.0, 1.0]);
        assert!((s.half_size[0] - 1.05).abs() < 1e-6);
        assert!((s.params[1] - std::f32::consts::FRAC_PI_2).abs() < 1e-6);
        assert!((s.params[0] - 0.05).abs() < 1e-6);
    }

    #[test]
    fn the_radius_never_exceeds_the_half_size() {
        let b = Instance::rounded_box([0.0, 0.0], [0.2, 1.0], 0.5, 0.0);
        assert!((b.params[0] - 0.1).abs() < 1e-6);
    }
}
