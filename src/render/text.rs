//! Labels on rendered pictures: text drawn onto the finished image on the CPU in the editor's
//! own proportional font (Ubuntu Light, as embedded by egui), dark on a light halo so that it
//! reads over walls, objects and paths alike.

use ab_glyph::{Font, FontRef, PxScale, ScaleFont, point};
use image::RgbaImage;

use super::view::View;

/// Text height of a label, pixels.
pub const LABEL_PX: f32 = 13.0;

/// Colour of a label's letters and of the halo around them (RGBA, 0..=255).
const INK: [u8; 3] = [20, 20, 24];
const HALO: [u8; 3] = [250, 250, 246];

/// The font, parsed once for the process (a GIF writes its labels on every frame).
fn font() -> Option<&'static FontRef<'static>> {
    static FONT: std::sync::OnceLock<Option<FontRef<'static>>> = std::sync::OnceLock::new();
    FONT.get_or_init(|| FontRef::try_from_slice(epaint_default_fonts::UBUNTU_LIGHT).ok())
        .as_ref()
}

/// Blends `color` over the pixel at (x, y) with coverage `a` (0..=1); outside the image nothing.
fn blend(img: &mut RgbaImage, x: i64, y: i64, color: [u8; 3], a: f32) {
    if a <= 0.0 || x < 0 || y < 0 || x >= i64::from(img.width()) || y >= i64::from(img.height()) {
        return;
    }
    let p = img.get_pixel_mut(x as u32, y as u32);
    let a = a.min(1.0);
    for (v, c) in p.0.iter_mut().zip(color) {
        *v = (f32::from(*v) * (1.0 - a) + f32::from(c) * a).round() as u8;
    }
}

/// The coverage of `text` at `px` pixels high, as a `w x h` grid with its top-left corner at
/// `origin` (image pixels), for `text` centered on `center`. `None` for empty text.
fn coverage(
    f: &FontRef<'static>,
    text: &str,
    px: f32,
    center: [f32; 2],
) -> Option<(Vec<f32>, usize, usize, [i64; 2])> {
    let sf = f.as_scaled(PxScale::from(px));
    let mut glyphs = Vec::new();
    let mut x = 0.0f32;
    let mut last = None;
    for c in text.chars() {
        let id = sf.glyph_id(c);
        if let Some(prev) = last {
            x += sf.kern(prev, id);
        }
        glyphs.push(id.with_scale_and_position(px, point(x, sf.ascent())));
        x += sf.h_advance(id);
        last = Some(id);
    }
    let (w, h) = (x.ceil() as usize + 2, sf.height().ceil() as usize + 2);
    if glyphs.is_empty() || w > 4096 || h > 4096 {
        return None;
    }
    let mut cov = vec![0.0f32; w * h];
    for g in glyphs {
        if let Some(o) = f.outline_glyph(g) {
            let b = o.px_bounds();
            o.draw(|gx, gy, a| {
                let (cx, cy) = (
                    b.min.x as i64 + i64::from(gx) + 1,
                    b.min.y as i64 + i64::from(gy) + 1,
                );
                if cx >= 0 && cy >= 0 && (cx as usize) < w && (cy as usize) < h {
                    let c = &mut cov[cy as usize * w + cx as usize];
                    *c = (*c + a).min(1.0);
                }
            });
        }
    }
    let origin = [
        (center[0] - w as f32 / 2.0).round() as i64,
        (center[1] - h as f32 / 2.0).round() as i64,
    ];
    Some((cov, w, h, origin))
}

/// Writes `text` centered on `center` (image pixels), `px` pixels high.
pub fn draw_text(img: &mut RgbaImage, text: &str, center: [f32; 2], px: f32) {
    let Some(f) = font() else { return };
    let Some((cov, w, h, [ox, oy])) = coverage(f, text, px, center) else {
        return;
    };
    // The halo: the letters grown by a pixel and a half.
    for y in -2..h as i64 + 2 {
        for x in -2..w as i64 + 2 {
            let mut a = 0.0f32;
            for dy in -2i64..=2 {
                for dx in -2i64..=2 {
                    let (sx, sy) = (x + dx, y + dy);
                    if sx >= 0 && sy >= 0 && (sx as usize) < w && (sy as usize) < h {
                        let fall = if dx.abs() + dy.abs() > 2 { 0.5 } else { 1.0 };
                        a = a.max(cov[sy as usize * w + sx as usize] * fall);
                    }
                }
            }
            blend(img, ox + x, oy + y, HALO, a * 0.85);
        }
    }
    for y in 0..h {
        for x in 0..w {
            blend(img, ox + x as i64, oy + y as i64, INK, cov[y * w + x]);
        }
    }
}

/// Writes each label (a world point in meters, and its text) at its point as `view` shows it in
/// an image of `img`'s size.
pub fn draw_labels(img: &mut RgbaImage, view: &View, labels: &[([f64; 2], String)]) {
    let size = [f64::from(img.width()), f64::from(img.height())];
    for (at, text) in labels {
        let s = view.to_screen(*at, size);
        if s[0].is_finite() && s[1].is_finite() {
            draw_text(img, text, [s[0] as f32, s[1] as f32], LABEL_PX);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_label_darkens_pixels_around_its_point_only() {
        let mut img = RgbaImage::from_pixel(80, 40, image::Rgba([200, 200, 200, 255]));
        draw_text(&mut img, "H1", [20.0, 20.0], LABEL_PX);
        let dark = |x0: u32, x1: u32| {
            (x0..x1)
                .flat_map(|x| (0..40).map(move |y| (x, y)))
                .filter(|&(x, y)| img.get_pixel(x, y).0[0] < 100)
                .count()
        };
        assert!(dark(0, 40) > 10, "ink near the label's point");
        assert_eq!(dark(40, 80), 0, "no ink far from it");
    }

    #[test]
    fn labels_off_the_image_or_empty_are_skipped() {
        let mut img = RgbaImage::from_pixel(10, 10, image::Rgba([200, 200, 200, 255]));
        let before = img.clone();
        draw_text(&mut img, "", [5.0, 5.0], LABEL_PX);
        draw_text(&mut img, "far", [-500.0, 5.0], LABEL_PX);
        assert_eq!(img, before);
    }
}
