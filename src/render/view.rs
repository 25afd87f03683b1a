//! The camera: which part of the world a viewport shows, and the mapping between world meters
//! (y up) and viewport pixels (y down).

/// A view of the world: the world point at the viewport's center and the zoom.
///
/// Invariant: `px_per_m` is finite and positive.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// World point shown at the viewport's center, meters.
    pub center: [f64; 2],
    /// Zoom: viewport pixels per meter.
    pub px_per_m: f64,
}

/// Zoom limits, pixels per meter.
pub const MIN_ZOOM: f64 = 2.0;
pub const MAX_ZOOM: f64 = 20_000.0;

impl Default for View {
    fn default() -> Self {
        Self {
            center: [0.0, 0.0],
            px_per_m: 100.0,
        }
    }
}

impl View {
    /// The view that shows `bounds` (`[x_min, x_max, y_min, y_max]`, meters) whole in a
    /// viewport of `size` pixels, with `margin` pixels around it.
    pub fn fit(bounds: [f64; 4], size: [f64; 2], margin: f64) -> Self {
        let w = (bounds[1] - bounds[0]).abs().max(1e-3);
        let h = (bounds[3] - bounds[2]).abs().max(1e-3);
        let sx = (size[0] - 2.0 * margin).max(1.0) / w;
        let sy = (size[1] - 2.0 * margin).max(1.0) / h;
        let z = sx.min(sy);
        Self {
            center: [(bounds[0] + bounds[1]) / 2.0, (bounds[2] + bounds[3]) / 2.0],
            px_per_m: if z.is_finite() {
                z.clamp(MIN_ZOOM, MAX_ZOOM)
            } else {
                100.0
            },
        }
    }

    /// Pixel position (from the viewport's top-left corner) of world point `p`.
    pub fn to_screen(&self, p: [f64; 2], size: [f64; 2]) -> [f64; 2] {
        [
            size[0] / 2.0 + (p[0] - self.center[0]) * self.px_per_m,
            size[1] / 2.0 - (p[1] - self.center[1]) * self.px_per_m,
        ]
    }

    /// World point under pixel `s` (from the viewport's top-left corner).
    pub fn to_world(&self, s: [f64; 2], size: [f64; 2]) -> [f64; 2] {
        [
            self.center[0] + (s[0] - size[0] / 2.0) / self.px_per_m,
            self.center[1] - (s[1] - size[1] / 2.0) / self.px_per_m,
        ]
    }

    /// Multiplies the zoom by `factor` keeping the world point under pixel `at` fixed.
    pub fn zoom_at(&mut self, factor: f64, at: [f64; 2], size: [f64; 2]) {
        let before = self.to_world(at, size);
        self.px_per_m = (self.px_per_m * factor).clamp(MIN_ZOOM, MAX_ZOOM);
        let after = self.to_world(at, size);
        self.center[0] += before[0] - after[0];
        self.center[1] += before[1] - after[1];
    }

    /// Moves the view by a drag of `delta` pixels (the world follows the pointer).
    pub fn pan(&mut self, delta: [f64; 2]) {
        self.center[0] -= delta[0] / self.px_per_m;
        self.center[1] += delta[1] / self.px_per_m;
    }

    /// The shader's uniform for a viewport of `size` physical pixels, where `pixels_per_point`
    /// physical pixels make one of this view's pixels.
    pub fn uniform(&self, size: [f64; 2], pixels_per_point: f64) -> ViewUniform {
        let ppm = self.px_per_m;
        ViewUniform {
            center_scale: [
                self.center[0] as f32,
                self.center[1] as f32,
                (2.0 * ppm * pixels_per_point / size[0].max(1.0)) as f32,
                (2.0 * ppm * pixels_per_point / size[1].max(1.0)) as f32,
            ],
            px_per_m: [(ppm * pixels_per_point) as f32, 0.0, 0.0, 0.0],
        }
    }
}

/// The shape shader's view uniform (see `shaders/shapes.wgsl`).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct ViewUniform {
    /// World center (m) and clip-space scale per meter (x, y).
    pub center_scale: [f32; 4],
    /// Physical pixels per meter, then padding.
    pub px_per_m: [f32; 4],
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn screen_and_world_are_inverse() {
        let v = View {
            center: [1.0, -2.0],
            px_per_m: 37.5,
        };
        let size = [640.0, 480.0];
        let p = [0.3, 0.7];
        let back = v.to_world(v.to_screen(p, size), size);
        assert!((back[0] - p[0]).abs() < 1e-12 && (back[1] - p[1]).abs() < 1e-12);
    }

    #[test]
    fn zoom_keeps_the_point_under_the_cursor() {
        let mut v = View::default();
        let size = [800.0, 600.0];
        let at = [100.0, 50.0];
        let before = v.to_world(at, size);
        v.zoom_at(1.7, at, size);
        let after = v.to_world(at, size);
        assert!((before[0] - after[0]).abs() < 1e-9 && (before[1] - after[1]).abs() < 1e-9);
        assert!((v.px_per_m - 170.0).abs() < 1e-9);
    }

    #[test]
    fn fit_shows_the_whole_bounds() {
        let size = [400.0, 300.0];
        let v = View::fit([-2.0, 2.0, -1.0, 1.0], size, 10.0);
        let lo = v.to_screen([-2.0, -1.0], size);
        let hi = v.to_screen([2.0, 1.0], size);
        assert!(lo[0] >= 9.99 && hi[0] <= 390.01 && hi[1] >= 9.99 && lo[1] <= 290.01);
    }
}
