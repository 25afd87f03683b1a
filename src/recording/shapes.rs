//! Outlines for drawing: rounded boxes and disks as closed polylines, in display coordinates.

use crate::puzzle::RoundedBox;

/// Rerun's 2D views have y pointing down; the recorder draws world y up by negating it.
pub fn to_screen(x: f64, y: f64) -> [f32; 2] {
    [x as f32, -y as f32]
}

/// The closed outline of a rounded box, with `arc` segments per corner.
pub fn rounded_box(b: &RoundedBox, arc: usize) -> Vec<[f32; 2]> {
    let (s, c) = b.angle.sin_cos();
    let hx = (b.size[0] / 2.0 - b.radius).max(0.0);
    let hy = (b.size[1] / 2.0 - b.radius).max(0.0);
    let mut out = Vec::new();
    for (k, (cx, cy)) in [(hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy)]
        .into_iter()
        .enumerate()
    {
        for a in 0..=arc {
            let t = (k as f64 + a as f64 / arc.max(1) as f64) * std::f64::consts::FRAC_PI_2;
            let lx = cx + b.radius * t.cos();
            let ly = cy + b.radius * t.sin();
            out.push(to_screen(
                b.center[0] + c * lx - s * ly,
                b.center[1] + s * lx + c * ly,
            ));
        }
    }
    if let Some(&first) = out.first() {
        out.push(first);
    }
    out
}

/// A rounded box moved so that its center is at `at`.
pub fn rounded_box_at(b: &RoundedBox, at: [f64; 2], arc: usize) -> Vec<[f32; 2]> {
    let moved = RoundedBox { center: at, ..*b };
    rounded_box(&moved, arc)
}

/// The closed outline of a disk.
pub fn disk(center: [f64; 2], radius: f64, segments: usize) -> Vec<[f32; 2]> {
    (0..=segments)
        .map(|k| {
            let t = k as f64 / segments as f64 * std::f64::consts::TAU;
            to_screen(center[0] + radius * t.cos(), center[1] + radius * t.sin())
        })
        .collect()
}
