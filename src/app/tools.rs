//! The editing tools, what can be selected, and hit testing of the scene in world meters.

use crate::puzzle::{Puzzle, RoundedBox};
use crate::render::scene::HUM_RADIUS;

/// An editing tool of the toolbar.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Tool {
    /// Click to select, drag to move, drag a handle to resize.
    Select,
    /// Drag a rectangle to add a wall.
    Wall,
    /// Drag a rectangle to add a movable object.
    Object,
    /// Drag a rectangle to place the goal region.
    Goal,
    /// Click to put the agent's start.
    Agent,
    /// Click to add a Hum subgoal for the selected object (appended to the ordered list).
    Hum,
    /// Click on a thing to delete it.
    Delete,
    /// Drive the agent, pick and place objects: a demonstration (see [`super::demo_mode`]).
    Demonstrate,
}

impl Tool {
    pub const ALL: [Tool; 8] = [
        Tool::Select,
        Tool::Wall,
        Tool::Object,
        Tool::Goal,
        Tool::Agent,
        Tool::Hum,
        Tool::Delete,
        Tool::Demonstrate,
    ];

    /// The toolbar label.
    pub fn label(self) -> &'static str {
        match self {
            Tool::Select => "Select",
            Tool::Wall => "Wall",
            Tool::Object => "Object",
            Tool::Goal => "Goal",
            Tool::Agent => "Agent",
            Tool::Hum => "Hum",
            Tool::Delete => "Delete",
            Tool::Demonstrate => "Demonstrate",
        }
    }

    /// The keyboard shortcut.
    pub fn key(self) -> egui::Key {
        match self {
            Tool::Select => egui::Key::S,
            Tool::Wall => egui::Key::W,
            Tool::Object => egui::Key::O,
            Tool::Goal => egui::Key::G,
            Tool::Agent => egui::Key::A,
            Tool::Hum => egui::Key::H,
            Tool::Delete => egui::Key::D,
            Tool::Demonstrate => egui::Key::R,
        }
    }

    /// The tooltip.
    pub fn tip(self) -> &'static str {
        match self {
            Tool::Select => "Select (S): click to select, drag to move, drag a handle to resize",
            Tool::Wall => "Wall (W): drag a rectangle to add a wall",
            Tool::Object => "Object (O): drag a rectangle to add a movable object",
            Tool::Goal => "Goal (G): drag a rectangle to place the goal region",
            Tool::Agent => "Agent (A): click to put the agent's start",
            Tool::Hum => {
                "Hum (H): click to add a human-demonstrated subgoal for the selected object (or for any object when none is selected)"
            }
            Tool::Delete => "Delete (D): click a wall, object or Hum subgoal to delete it",
            Tool::Demonstrate => {
                "Demonstrate (R): drag the agent or use the arrow keys, click an object it touches to pick it, click again to put it down; its places become Hum subgoals"
            }
        }
    }
}

/// What is selected.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Selection {
    Wall(usize),
    Object(usize),
    Goal,
    Agent,
    Hum(usize),
}

/// Whether world point `p` lies in rounded box `b` grown by `grow` meters.
pub fn in_box(b: &RoundedBox, p: [f64; 2], grow: f64) -> bool {
    let (s, c) = b.angle.sin_cos();
    let (dx, dy) = (p[0] - b.center[0], p[1] - b.center[1]);
    let lx = (c * dx + s * dy).abs();
    let ly = (-s * dx + c * dy).abs();
    let r = b.radius;
    let qx = lx - b.size[0] / 2.0 + r;
    let qy = ly - b.size[1] / 2.0 + r;
    let outside = (qx.max(0.0).powi(2) + qy.max(0.0).powi(2)).sqrt();
    outside + qx.max(qy).min(0.0) - r <= grow
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// The topmost thing under world point `p`, `tol` meters of slack: Hum markers, the agent,
/// objects, walls, the goal region, in that order (the drawing order reversed).
pub fn hit(p: &Puzzle, at: [f64; 2], tol: f64) -> Option<Selection> {
    if let Some(i) = p
        .hum_subgoals
        .iter()
        .rposition(|h| dist(h.position, at) <= HUM_RADIUS + tol)
    {
        return Some(Selection::Hum(i));
    }
    if dist(p.agent.start, at) <= p.agent.radius + tol {
        return Some(Selection::Agent);
    }
    if let Some(i) = p.objects.iter().rposition(|o| in_box(&o.shape, at, tol)) {
        return Some(Selection::Object(i));
    }
    if let Some(i) = p.walls.iter().rposition(|w| in_box(&w.shape, at, tol)) {
        return Some(Selection::Wall(i));
    }
    let g = RoundedBox {
        center: p.goal.center,
        size: p.goal.size,
        radius: 0.0,
        angle: p.goal.angle,
    };
    in_box(&g, at, tol).then_some(Selection::Goal)
}

/// The box of a selection that has one (walls, objects, the goal region).
pub fn selected_box(p: &Puzzle, s: Selection) -> Option<RoundedBox> {
    match s {
        Selection::Wall(i) => p.walls.get(i).map(|w| w.shape),
        Selection::Object(i) => p.objects.get(i).map(|o| o.shape),
        Selection::Goal => Some(RoundedBox {
            center: p.goal.center,
            size: p.goal.size,
            radius: 0.0,
            angle: p.goal.angle,
        }),
        _ => None,
    }
}

/// The center of a selection.
pub fn selected_center(p: &Puzzle, s: Selection) -> Option<[f64; 2]> {
    match s {
        Selection::Agent => Some(p.agent.start),
        Selection::Hum(i) => p.hum_subgoals.get(i).map(|h| h.position),
        _ => selected_box(p, s).map(|b| b.center),
    }
}

/// Moves a selection's center to `c`.
pub fn set_center(p: &mut Puzzle, s: Selection, c: [f64; 2]) {
    match s {
        Selection::Wall(i) => {
            if let Some(w) = p.walls.get_mut(i) {
                w.shape.center = c;
            }
        }
        Selection::Object(i) => {
            if let Some(o) = p.objects.get_mut(i) {
                o.shape.center = c;
            }
        }
        Selection::Goal => p.goal.center = c,
        Selection::Agent => p.agent.start = c,
        Selection::Hum(i) => {
            if let Some(h) = p.hum_subgoals.get_mut(i) {
                h.position = c;
            }
        }
    }
}

/// Sets the extent of a box selection to the rectangle spanned by corners `a` and `b`, in the
/// box's own frame (its angle is kept), at least `min` meters per side; the corner radius is
/// kept within bounds.
pub fn set_extent(p: &mut Puzzle, s: Selection, a: [f64; 2], b: [f64; 2], min: f64) {
    let angle = selected_box(p, s).map_or(0.0, |bx| bx.angle);
    let (sn, cs) = angle.sin_cos();
    let local = |q: [f64; 2]| [cs * q[0] + sn * q[1], -sn * q[0] + cs * q[1]];
    let (la, lb) = (local(a), local(b));
    let lc = [(la[0] + lb[0]) / 2.0, (la[1] + lb[1]) / 2.0];
    let center = [cs * lc[0] - sn * lc[1], sn * lc[0] + cs * lc[1]];
    let size = [
        (la[0] - lb[0]).abs().max(min),
        (la[1] - lb[1]).abs().max(min),
    ];
    let fit = |r: f64| r.min(size[0].min(size[1]) / 2.0);
    let shape = |r: f64| RoundedBox {
        center,
        size,
        radius: fit(r),
        angle,
    };
    match s {
        Selection::Wall(i) => {
            if let Some(w) = p.walls.get_mut(i) {
                w.shape = shape(w.shape.radius);
            }
        }
        Selection::Object(i) => {
            if let Some(o) = p.objects.get_mut(i) {
                o.shape = shape(o.shape.radius);
            }
        }
        Selection::Goal => {
            p.goal.center = center;
            p.goal.size = size;
        }
        _ => {}
    }
}

/// Sets the angle of a box selection (radians, counter-clockwise), keeping its center.
pub fn set_angle(p: &mut Puzzle, s: Selection, angle: f64) {
    match s {
        Selection::Wall(i) => {
            if let Some(w) = p.walls.get_mut(i) {
                w.shape.angle = angle;
            }
        }
        Selection::Object(i) => {
            if let Some(o) = p.objects.get_mut(i) {
                o.shape.angle = angle;
            }
        }
        Selection::Goal => p.goal.angle = angle,
        _ => {}
    }
}

/// Every part lying wholly inside the axis-aligned rectangle with corners `a` and `b` (world
/// meters): walls, objects, the goal region, the agent, Hum subgoals, in that order.
pub fn inside(p: &Puzzle, a: [f64; 2], b: [f64; 2]) -> Vec<Selection> {
    let (lo, hi) = (
        [a[0].min(b[0]), a[1].min(b[1])],
        [a[0].max(b[0]), a[1].max(b[1])],
    );
    let within = |q: [f64; 2], r: f64| {
        q[0] - r >= lo[0] && q[0] + r <= hi[0] && q[1] - r >= lo[1] && q[1] + r <= hi[1]
    };
    let boxed = |s: Selection| {
        selected_box(p, s).is_some_and(|b| corners(&b).iter().all(|&q| within(q, 0.0)))
    };
    let walls = (0..p.walls.len()).map(Selection::Wall);
    let objects = (0..p.objects.len()).map(Selection::Object);
    let mut out: Vec<Selection> = walls
        .chain(objects)
        .chain(std::iter::once(Selection::Goal))
        .filter(|&s| boxed(s))
        .collect();
    if within(p.agent.start, p.agent.radius) {
        out.push(Selection::Agent);
    }
    out.extend(
        (0..p.hum_subgoals.len())
            .filter(|&i| within(p.hum_subgoals[i].position, 0.0))
            .map(Selection::Hum),
    );
    out
}

/// The four corners of a box, counter-clockwise from (-x, -y), world meters.
pub fn corners(b: &RoundedBox) -> [[f64; 2]; 4] {
    let (s, c) = b.angle.sin_cos();
    let (hx, hy) = (b.size[0] / 2.0, b.size[1] / 2.0);
    [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
        .map(|(x, y)| [b.center[0] + c * x - s * y, b.center[1] + s * x + c * y])
}

/// Deletes a selection (the goal region and the agent cannot be deleted); a deleted object's
/// Hum subgoals go with it.
pub fn delete(p: &mut Puzzle, s: Selection) {
    match s {
        Selection::Wall(i) if i < p.walls.len() => {
            p.walls.remove(i);
        }
        Selection::Object(i) if i < p.objects.len() => {
            let name = p.objects.remove(i).name;
            p.hum_subgoals
                .retain(|h| h.object.as_deref() != Some(name.as_str()));
        }
        Selection::Hum(i) if i < p.hum_subgoals.len() => {
            p.hum_subgoals.remove(i);
        }
        _ => {}
    }
}

/// A name with `prefix` not yet used by a wall or an object.
pub fn fresh_name(p: &Puzzle, prefix: &str) -> String {
    let used =
        |n: &str| p.walls.iter().any(|w| w.name == n) || p.objects.iter().any(|o| o.name == n);
    (1..)
        .map(|k| format!("{prefix}{k}"))
        .find(|n| !used(n))
        .unwrap_or_else(|| prefix.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn points_in_rotated_rounded_boxes() {
        let b = RoundedBox {
            center: [1.0, 1.0],
            size: [2.0, 0.4],
            radius: 0.1,
            angle: std::f64::consts::FRAC_PI_2,
        };
        assert!(in_box(&b, [1.0, 1.9], 0.0));
        assert!(!in_box(&b, [1.9, 1.0], 0.0));
        // The rounded corner is cut off.
        assert!(!in_box(&b, [1.199, 1.999], 0.0));
    }

    #[test]
    fn resizing_a_rotated_box_keeps_its_angle_and_fixed_corner() {
        let mut p = crate::puzzle::load("puzzles/free-cube.toml".as_ref())
            .unwrap()
            .puzzle;
        p.walls[0].shape = RoundedBox {
            center: [0.0, 0.0],
            size: [1.0, 0.5],
            radius: 0.05,
            angle: 0.5,
        };
        let before = corners(&p.walls[0].shape);
        let moved = [before[2][0] + 0.2, before[2][1] + 0.1];
        set_extent(&mut p, Selection::Wall(0), before[0], moved, 0.01);
        let b = p.walls[0].shape;
        assert_eq!(b.angle, 0.5);
        let after = corners(&b);
        assert!(
            (after[0][0] - before[0][0]).abs() < 1e-9 && (after[0][1] - before[0][1]).abs() < 1e-9
        );
    }

    #[test]
    fn fresh_names_skip_used_ones() {
        let p = crate::puzzle::load("puzzles/free-cube.toml".as_ref())
            .unwrap()
            .puzzle;
        let n = fresh_name(&p, "wall");
        assert!(p.walls.iter().all(|w| w.name != n));
    }
}
