//! What a puzzle looks like: the palette and the shapes of a scene, a configuration of it, and
//! the search overlays (paths, candidate points, the Btl paths density).

use super::instance::{Instance, Rgba, polyline, rgba};
use crate::puzzle::Puzzle;
use crate::subgoals::DensityGrid;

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

/// Radius of a Hum subgoal marker, meters.
pub const HUM_RADIUS: f64 = 0.045;

/// Where things are: the agent, every object (puzzle order), and the object being carried.
#[derive(Debug, Clone, PartialEq)]
pub struct Pose {
    /// The agent's center, meters.
    pub agent: [f64; 2],
    /// Every object's center, meters.
    pub objects: Vec<[f64; 2]>,
    pub carried: Option<usize>,
}

impl Pose {
    /// The puzzle's start.
    pub fn start(p: &Puzzle) -> Self {
        Self {
            agent: p.agent.start,
            objects: p.objects.iter().map(|o| o.shape.center).collect(),
            carried: None,
        }
    }

    /// A frame of a plan's animation.
    pub fn of_frame(f: &crate::plan::timeline::Frame) -> Self {
        Self {
            agent: f.agent,
            objects: f.objects.clone(),
            carried: f.carried,
        }
    }

    /// A search configuration.
    pub fn of_state(s: &crate::state::State) -> Self {
        Self {
            agent: [s.agent.x, s.agent.y],
            objects: s.objects.iter().map(|v| [v.x, v.y]).collect(),
            carried: None,
        }
    }
}

/// The shapes of a puzzle in pose `pose` (the start if `None`), bottom to top: goal region,
/// walls, objects, Hum markers, agent. `m_per_px` is the size of one pixel in meters, so that
/// outlines stay about a pixel and a half wide at every zoom.
pub fn puzzle(p: &Puzzle, pose: Option<&Pose>, m_per_px: f64) -> Vec<Instance> {
    let line = 1.5 * m_per_px;
    let mut out = Vec::with_capacity(p.walls.len() + p.objects.len() + p.hum_subgoals.len() + 2);
    out.push(
        Instance::rounded_box(p.goal.center, p.goal.size, 0.0, p.goal.angle)
            .filled(GOAL_FILL)
            .outlined(GOAL_EDGE, line),
    );
    for w in &p.walls {
        let s = &w.shape;
        out.push(
            Instance::rounded_box(s.center, s.size, s.radius, s.angle).filled(rgba(w.color, 1.0)),
        );
    }
    for (i, o) in p.objects.iter().enumerate() {
        let s = &o.shape;
        let center = pose
            .and_then(|q| q.objects.get(i).copied())
            .unwrap_or(s.center);
        let carried = pose.and_then(|q| q.carried) == Some(i);
        let (edge, width) = if carried {
            (CARRIED, 4.0 * line)
        } else if o.goal {
            (EDGE, 2.0 * line)
        } else {
            (EDGE, line)
        };
        out.push(
            Instance::rounded_box(center, s.size, s.radius, s.angle)
                .filled(rgba(o.color, 1.0))
                .outlined(edge, width),
        );
    }
    for h in &p.hum_subgoals {
        out.push(
            Instance::disk(h.position, HUM_RADIUS)
                .filled(HUM)
                .outlined(EDGE, line),
        );
    }
    let agent = pose.map_or(p.agent.start, |q| q.agent);
    out.push(
        Instance::disk(agent, p.agent.radius)
            .filled(AGENT)
            .outlined(EDGE, line),
    );
    out
}

/// [`puzzle`] with `under` drawn above the goal region and below the walls, objects and agent
/// (paths, the density, the tree's edges).
pub fn puzzle_over(
    p: &Puzzle,
    pose: Option<&Pose>,
    m_per_px: f64,
    under: Vec<Instance>,
) -> Vec<Instance> {
    let mut s = puzzle(p, pose, m_per_px);
    // The goal region is the first shape.
    s.splice(1..1, under);
    s
}

/// Points as `[x, y]` pairs, meters.
pub fn points(v: &[crate::geometry::Vec2]) -> Vec<[f64; 2]> {
    v.iter().map(|z| [z.x, z.y]).collect()
}

/// A path `width_px` pixels wide.
pub fn path(points: &[[f64; 2]], color: Rgba, width_px: f64, m_per_px: f64) -> Vec<Instance> {
    polyline(points, width_px * m_per_px, color)
}

/// Dots of `radius_px` pixels at `points`.
pub fn dots(points: &[[f64; 2]], color: Rgba, radius_px: f64, m_per_px: f64) -> Vec<Instance> {
    points
        .iter()
        .map(|p| Instance::disk(*p, radius_px * m_per_px).filled(color))
        .collect()
}

/// The Btl paths density as square cells, from faint blue (low) to strong red (high), so that
/// the scene stays visible under the low cells; cells of density 0 are left out.
pub fn density(d: &DensityGrid) -> Vec<Instance> {
    let max = d.density.iter().copied().fold(0.0, f64::max);
    if max <= 0.0 {
        return Vec::new();
    }
    let mut out = Vec::new();
    for j in 0..d.height {
        for i in 0..d.width {
            let v = d.density[j * d.width + i];
            if v > 0.0 {
                let c = d.center(i, j);
                let f = (v / max).sqrt() as f32;
                out.push(
                    Instance::rounded_box([c.x, c.y], [d.cell, d.cell], 0.0, 0.0).filled([
                        f,
                        0.3 * (1.0 - f),
                        1.0 - f,
                        0.06 + 0.64 * f,
                    ]),
                );
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scene_has_one_shape_per_thing() {
        let p = crate::puzzle::load("puzzles/free-cube.toml".as_ref())
            .unwrap()
            .puzzle;
        let shapes = puzzle(&p, None, 0.01);
        assert_eq!(
            shapes.len(),
            2 + p.walls.len() + p.objects.len() + p.hum_subgoals.len()
        );
        let agent = shapes.last().unwrap();
        assert_eq!(
            agent.center,
            [p.agent.start[0] as f32, p.agent.start[1] as f32]
        );
    }
}
