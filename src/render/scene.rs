//! What a puzzle looks like: the shapes of a scene (in the colours of [`crate::palette`]), a configuration of it, and
//! the search overlays (paths, candidate points, the Btl paths density).

use super::instance::{Instance, polyline, rgba};
use crate::puzzle::Puzzle;
use crate::state::Pose;
use crate::subgoals::DensityGrid;

pub use crate::palette::*;

/// Radius of a Hum subgoal marker, meters.
pub const HUM_RADIUS: f64 = 0.045;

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
        let center = pose.and_then(|q| q.object(i)).unwrap_or(s.center);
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
    let agent = pose.map_or(p.agent.start, Pose::agent);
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

/// The labels written over a puzzle in pose `pose` (the start if `None`), as the editor shows
/// them: each object's name at its center, each Hum subgoal's number (from 1) on its marker.
/// Points in meters.
pub fn labels(p: &Puzzle, pose: Option<&Pose>) -> Vec<([f64; 2], String)> {
    let objects = p.objects.iter().enumerate().map(|(i, o)| {
        let at = pose.and_then(|q| q.object(i)).unwrap_or(o.shape.center);
        (at, o.name.clone())
    });
    let hum = p
        .hum_subgoals
        .iter()
        .enumerate()
        .map(|(i, h)| (h.position, format!("{}", i + 1)));
    objects.chain(hum).collect()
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
                    Instance::rounded_box([c.x, c.y], [d.cell, d.cell], 0.0, 0.0)
                        .filled(crate::palette::density(f)),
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
