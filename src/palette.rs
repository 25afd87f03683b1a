//! The colours of the project: the editor, rendered images and Rerun recordings draw with
//! these, so that a search looks the same wherever it is reviewed.
//!
//! Colours are in gamma space (sRGB values, as the puzzle files store them), with straight
//! alpha.

/// An RGBA colour in gamma space, straight alpha, components in `[0, 1]`.
pub type Rgba = [f32; 4];

/// Background of the canvas and of rendered images.
pub const BACKGROUND: Rgba = [0.965, 0.961, 0.945, 1.0];
/// Goal region fill and outline.
pub const GOAL_FILL: Rgba = [0.30, 0.75, 0.35, 0.28];
pub const GOAL_EDGE: Rgba = [0.16, 0.55, 0.22, 1.0];
/// The agent disk.
pub const AGENT: Rgba = [0.10, 0.62, 0.66, 1.0];
/// Outlines of objects and the agent.
pub const EDGE: Rgba = [0.12, 0.12, 0.14, 1.0];
/// The carried object's outline.
pub const CARRIED: Rgba = [1.0, 0.80, 0.0, 1.0];
/// Hum subgoal markers.
pub const HUM: Rgba = [0.93, 0.45, 0.10, 1.0];
/// A found plan's agent path.
pub const PLAN_PATH: Rgba = [0.55, 0.70, 0.95, 1.0];
/// Solved subproblems' carry paths and approach paths.
pub const CARRY_PATH: Rgba = [0.90, 0.45, 0.25, 1.0];
pub const APPROACH_PATH: Rgba = [0.62, 0.62, 0.66, 1.0];
/// Every edge of the search tree (its carry paths), faint.
pub const TREE_EDGE: Rgba = [0.96, 0.84, 0.78, 1.0];
/// Raw and kept subgoal candidates, failed subproblems' targets.
pub const RAW_CANDIDATE: Rgba = [0.45, 0.45, 0.80, 0.8];
pub const KEPT_CANDIDATE: Rgba = [0.0, 0.70, 0.45, 1.0];
pub const FAILED: Rgba = [0.85, 0.10, 0.10, 1.0];
/// Validation problems marked on the canvas.
pub const PROBLEM: Rgba = [0.90, 0.05, 0.05, 0.9];
/// The agent's start position.
pub const AGENT_START: Rgba = [0.94, 0.71, 0.31, 1.0];
/// Search tree nodes: on the solution's path, expanded twice (done), once, not yet.
pub const NODE_SOLUTION: Rgba = [0.90, 0.71, 0.0, 1.0];
pub const NODE_DONE: Rgba = [0.55, 0.55, 0.55, 1.0];
pub const NODE_VISITED: Rgba = [0.94, 0.51, 0.16, 1.0];
pub const NODE_OPEN: Rgba = [0.24, 0.63, 0.35, 1.0];

/// The Btl paths density colour of a cell whose density is the fraction `f` (in `[0, 1]`,
/// after a square root) of the largest: from faint blue (low) to strong red (high), so that the
/// scene stays visible under the low cells.
pub fn density(f: f32) -> Rgba {
    [f, 0.3 * (1.0 - f), 1.0 - f, 0.06 + 0.64 * f]
}

/// A colour as 8-bit sRGB components with alpha.
pub fn to_u8(c: Rgba) -> [u8; 4] {
    c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8)
}
