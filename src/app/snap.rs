//! Snapping to other shapes' edges, and the free width between two shapes.
//!
//! A guide is a line `{q : q . u = at}` along an edge of a wall, an object or the goal region,
//! for any angle. Besides each edge itself, the line one agent diameter outside it is a guide
//! too: a wall snapped there leaves a gap exactly as wide as the agent, which is how an
//! exact-width corridor is drawn. A moving box snaps to guides parallel to its own edges, a
//! moving point (a corner being drawn or dragged) to any guide; in both cases along at most two
//! perpendicular directions, each by the nearest guide within the tolerance.

use parry2d_f64::math::Vec2;

use super::selection::Selected;
use super::tools::{self, Selection};
use crate::geometry::Convex;
use crate::puzzle::{Puzzle, RoundedBox};

/// Two directions are taken as parallel (or perpendicular) within this, radians.
const PARALLEL: f64 = 1e-6;

/// A snapping line: the points `q` with `q . u == at` (`u` a unit vector, meters).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Guide {
    pub u: [f64; 2],
    pub at: f64,
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

/// The two edge normals of a box with this angle (its local x and y axes).
fn axes(angle: f64) -> [[f64; 2]; 2] {
    let (s, c) = angle.sin_cos();
    [[c, s], [-s, c]]
}

/// The boxes of every wall, object and the goal region not in `exclude`.
fn others(p: &Puzzle, exclude: &Selected) -> Vec<RoundedBox> {
    let walls = (0..p.walls.len()).map(Selection::Wall);
    let objects = (0..p.objects.len()).map(Selection::Object);
    walls
        .chain(objects)
        .chain(std::iter::once(Selection::Goal))
        .filter(|s| !exclude.contains(*s))
        .filter_map(|s| tools::selected_box(p, s))
        .collect()
}

/// The guides of the shapes not in `exclude`: their edges, and the lines `gap` meters outside
/// them (no such lines when `gap` is zero).
pub fn guides(p: &Puzzle, exclude: &Selected, gap: f64) -> Vec<Guide> {
    let mut out = Vec::new();
    for b in others(p, exclude) {
        for (k, u) in axes(b.angle).into_iter().enumerate() {
            let c = dot(b.center, u);
            let h = b.size[k] / 2.0;
            out.push(Guide { u, at: c + h });
            out.push(Guide { u, at: c - h });
            if gap > 0.0 {
                out.push(Guide { u, at: c + h + gap });
                out.push(Guide { u, at: c - h - gap });
            }
        }
    }
    out
}

/// The correction (meters) that snaps features to guides: `features(u)` gives the positions
/// along `u` of the moving features that may snap to a guide with normal `u` (none when the
/// moving thing has no edge parallel to it). The nearest guide within `tol` wins, then the
/// nearest in the perpendicular direction.
fn correction(guides: &[Guide], tol: f64, features: impl Fn([f64; 2]) -> Vec<f64>) -> [f64; 2] {
    let best = |allowed: &dyn Fn([f64; 2]) -> bool| {
        let mut found: Option<([f64; 2], f64)> = None;
        for g in guides.iter().filter(|g| allowed(g.u)) {
            for f in features(g.u) {
                let d = g.at - f;
                if d.abs() <= tol && found.is_none_or(|(_, e)| d.abs() < e.abs()) {
                    found = Some((g.u, d));
                }
            }
        }
        found
    };
    let Some((u1, d1)) = best(&|_| true) else {
        return [0.0, 0.0];
    };
    let mut out = [u1[0] * d1, u1[1] * d1];
    if let Some((u2, d2)) = best(&|u| dot(u, u1).abs() < PARALLEL) {
        out = [out[0] + u2[0] * d2, out[1] + u2[1] * d2];
    }
    out
}

/// The correction that snaps the edges of box `b` (moving) to guides parallel to them.
pub fn snap_box(guides: &[Guide], b: &RoundedBox, tol: f64) -> [f64; 2] {
    let mine = axes(b.angle);
    correction(guides, tol, |u| {
        let Some(k) = (0..2).find(|&k| (1.0 - dot(mine[k], u).abs()) < PARALLEL) else {
            return Vec::new();
        };
        let c = dot(b.center, u);
        let h = b.size[k] / 2.0;
        vec![c - h, c + h]
    })
}

/// Point `q` snapped to the guides within `tol` (meters).
pub fn snap_point(guides: &[Guide], q: [f64; 2], tol: f64) -> [f64; 2] {
    let d = correction(guides, tol, |u| vec![dot(q, u)]);
    [q[0] + d[0], q[1] + d[1]]
}

/// The free width between two selected walls or objects: the distance between their shapes,
/// meters (negative when they overlap). `None` unless both are walls or objects.
pub fn free_width(p: &Puzzle, a: Selection, b: Selection) -> Option<f64> {
    let shape = |s: Selection| match s {
        Selection::Wall(_) | Selection::Object(_) => tools::selected_box(p, s),
        _ => None,
    };
    let (ba, bb) = (shape(a)?, shape(b)?);
    let at = |c: [f64; 2]| Vec2::new(c[0], c[1]);
    let d =
        Convex::rounded_box(&ba).distance(at(ba.center), &Convex::rounded_box(&bb), at(bb.center));
    Some(d.distance)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_walls() -> Puzzle {
        let mut p = crate::app::blank_puzzle();
        p.walls.truncate(1);
        p.walls[0].shape = RoundedBox::axis_aligned([0.0, 0.0], [1.0, 0.2], 0.0);
        p.walls.push(p.walls[0].clone());
        p.walls[1].name = "other".into();
        p
    }

    #[test]
    fn a_box_moved_near_the_agent_gap_snaps_to_exactly_the_agent_width() {
        let mut p = two_walls();
        let gap = 2.0 * p.agent.radius;
        p.walls[1].shape.center = [0.006, 0.2 + gap + 0.004];
        let moving = Selected::only(Some(Selection::Wall(1)));
        let g = guides(&p, &moving, gap);
        let d = snap_box(&g, &p.walls[1].shape, 0.01);
        p.walls[1].shape.center[0] += d[0];
        p.walls[1].shape.center[1] += d[1];
        let w = free_width(&p, Selection::Wall(0), Selection::Wall(1)).unwrap();
        assert!((w - gap).abs() < 1e-9, "free width {w}");
        // Its ends also line up with the other wall's ends.
        assert!(p.walls[1].shape.center[0].abs() < 1e-9);
    }

    #[test]
    fn rotated_edges_snap_along_their_own_normal() {
        let mut p = two_walls();
        let a = 17f64.to_radians();
        p.walls[0].shape.angle = a;
        p.walls[1].shape.angle = a + std::f64::consts::FRAC_PI_2;
        let n = axes(a)[1];
        // The second wall is 1 m long across its own x, so along n its half extent is 0.5.
        let want = 0.1 + 0.5;
        let off = want + 0.003;
        p.walls[1].shape.center = [n[0] * off, n[1] * off];
        let g = guides(&p, &Selected::only(Some(Selection::Wall(1))), 0.0);
        let d = snap_box(&g, &p.walls[1].shape, 0.01);
        let c = [
            p.walls[1].shape.center[0] + d[0],
            p.walls[1].shape.center[1] + d[1],
        ];
        assert!((dot(c, n) - want).abs() < 1e-9, "{c:?}");
        let w = {
            p.walls[1].shape.center = c;
            free_width(&p, Selection::Wall(0), Selection::Wall(1)).unwrap()
        };
        assert!(w.abs() < 1e-9, "touching: {w}");
    }

    #[test]
    fn a_point_far_from_every_guide_does_not_move() {
        let p = two_walls();
        let g = guides(&p, &Selected::none(), 0.4);
        assert_eq!(snap_point(&g, [0.3, 0.25], 0.01), [0.3, 0.25]);
        let s = snap_point(&g, [0.504, 0.3], 0.01);
        assert!(
            (s[0] - 0.5).abs() < 1e-12 && (s[1] - 0.3).abs() < 1e-12,
            "{s:?}"
        );
    }
}
