//! Pictures of a puzzle and its plan: a still PNG, or the plan as an animated GIF, labelled as
//! the editor labels its canvas (object names, Hum numbers).

use std::path::Path;

use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, RgbaImage};

use super::RenderError;
use super::instance::Instance;
use super::offscreen::Offscreen;
use super::scene::{self, PLAN_PATH};
use super::text;
use super::view::View;
use crate::plan::{Plan, timeline};
use crate::puzzle::Puzzle;
use crate::state::Pose;

/// Margin around the scene in pictures, pixels.
const MARGIN: f64 = 12.0;

/// The view that fits the puzzle (its walls, or its limits without walls) into `size`.
fn framing(p: &Puzzle, size: [u32; 2]) -> View {
    View::fit(p.bounds(), [f64::from(size[0]), f64::from(size[1])], MARGIN)
}

/// The shapes of one picture: the puzzle in `pose`, under it the agent's path so far.
fn shapes(p: &Puzzle, pose: &Pose, trace: &[[f64; 2]], view: &View) -> Vec<Instance> {
    let m = 1.0 / view.px_per_m;
    scene::puzzle_over(p, Some(pose), m, scene::path(trace, PLAN_PATH, 3.0, m))
}

/// The puzzle as a still of `size` pixels: at its start, or with a plan at the plan's end, its
/// whole agent path drawn.
pub fn still(
    r: &mut Offscreen,
    p: &Puzzle,
    plan: Option<&Plan>,
    size: [u32; 2],
) -> Result<RgbaImage, RenderError> {
    let view = framing(p, size);
    let (pose, trace) = match plan {
        None => (Pose::start(p), Vec::new()),
        Some(plan) => {
            let frames = timeline::frames(p, plan, 0.05);
            let trace: Vec<[f64; 2]> = frames.iter().map(|f| f.agent()).collect();
            let pose = frames
                .last()
                .map_or_else(|| Pose::start(p), |f| f.pose.clone());
            (pose, trace)
        }
    };
    let mut img = r.render(&view, size, &shapes(p, &pose, &trace, &view))?;
    text::draw_labels(&mut img, &view, &scene::labels(p, Some(&pose)));
    Ok(img)
}

/// How a plan is animated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GifOptions {
    /// Image size, pixels.
    pub size: [u32; 2],
    /// Frames per second of the animation.
    pub fps: f64,
    /// Meters of agent travel per second of animation.
    pub speed: f64,
    /// At most this many frames: a long plan is sped up to fit.
    pub max_frames: usize,
}

impl Default for GifOptions {
    fn default() -> Self {
        Self {
            size: [640, 480],
            fps: 20.0,
            speed: 1.0,
            max_frames: 400,
        }
    }
}

/// The poses of a plan's animation, one per frame, each with the agent's path so far.
pub fn plan_frames(p: &Puzzle, plan: &Plan, o: &GifOptions) -> Vec<(Pose, Vec<[f64; 2]>)> {
    let fps = o.fps.clamp(1.0, 100.0);
    let mut speed = o.speed.max(1e-3);
    let length = plan.length();
    let max = o.max_frames.max(2) as f64;
    if length / speed * fps > max {
        speed = length * fps / max;
    }
    // timeline::frames moves at 1 m/s: a frame every speed / fps seconds of it.
    let frames = timeline::frames(p, plan, speed / fps);
    let mut trace = Vec::with_capacity(frames.len());
    let mut out = Vec::with_capacity(frames.len());
    let mut next = 0.0;
    for (k, f) in frames.iter().enumerate() {
        trace.push(f.agent());
        if f.time + 1e-9 >= next || k + 1 == frames.len() {
            out.push((f.pose.clone(), trace.clone()));
            next = f.time + speed / fps;
        }
    }
    out
}

/// Writes `img` as a PNG file, atomically.
pub fn write_png(img: &RgbaImage, path: &Path) -> Result<(), RenderError> {
    let err = |m: String| RenderError::Write {
        path: path.display().to_string(),
        message: m,
    };
    let mut bytes = Vec::new();
    img.write_to(
        &mut std::io::Cursor::new(&mut bytes),
        image::ImageFormat::Png,
    )
    .map_err(|e| err(e.to_string()))?;
    crate::fsutil::write_atomic(path, &bytes).map_err(|e| err(e.to_string()))
}

/// Renders the plan's animation and writes it as a looping GIF file, atomically. Returns the
/// number of frames.
pub fn write_gif(
    r: &mut Offscreen,
    p: &Puzzle,
    plan: &Plan,
    o: &GifOptions,
    path: &Path,
) -> Result<usize, RenderError> {
    let err = |m: String| RenderError::Write {
        path: path.display().to_string(),
        message: m,
    };
    let view = framing(p, o.size);
    let frames = plan_frames(p, plan, o);
    let delay = Delay::from_numer_denom_ms(1000, o.fps.clamp(1.0, 100.0).round() as u32);
    let mut bytes = Vec::new();
    {
        let mut enc = GifEncoder::new_with_speed(&mut bytes, 10);
        enc.set_repeat(Repeat::Infinite)
            .map_err(|e| err(e.to_string()))?;
        for (k, (pose, trace)) in frames.iter().enumerate() {
            let mut img = r.render(&view, o.size, &shapes(p, pose, trace, &view))?;
            text::draw_labels(&mut img, &view, &scene::labels(p, Some(pose)));
            // Hold the last frame a second before the loop starts again.
            let d = if k + 1 == frames.len() {
                Delay::from_numer_denom_ms(1000, 1)
            } else {
                delay
            };
            enc.encode_frame(image::Frame::from_parts(img, 0, 0, d))
                .map_err(|e| err(e.to_string()))?;
        }
    }
    crate::fsutil::write_atomic(path, &bytes).map_err(|e| err(e.to_string()))?;
    Ok(frames.len())
}
