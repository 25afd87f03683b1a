//! The renderer shared by the editor and the headless `subgoal render`: the scene as
//! instanced rounded boxes with anti-aliased edges (`shaders/shapes.wgsl`), drawn by one wgpu
//! pipeline, either inside an egui paint callback or offscreen into an image.
//!
//! World units are meters with y up; [`View`] maps them to pixels with y down.

mod instance;
mod offscreen;
mod picture;
mod pipeline;
pub mod scene;
pub mod text;
mod view;

pub use crate::state::Pose;
pub use instance::{Instance, Rgba, polyline, rgba};
pub use offscreen::Offscreen;
pub use picture::{GifOptions, plan_frames, still, write_gif, write_png};
pub use pipeline::{SHAPES_WGSL, ShapeRenderer};
pub use view::{MAX_ZOOM, MIN_ZOOM, View, ViewUniform};

/// What can go wrong while rendering.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error(
        "no graphics adapter: {0} (on a machine without a GPU, install a software Vulkan driver such as Mesa's, Debian package mesa-vulkan-drivers)"
    )]
    NoAdapter(String),
    #[error("graphics device: {0}")]
    Device(String),
    #[error("image size {w}x{h} is outside 1..={max} pixels per side")]
    Size { w: u32, h: u32, max: u32 },
    #[error("{path}: {message}")]
    Write { path: String, message: String },
}
