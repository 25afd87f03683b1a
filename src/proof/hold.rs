//! The goal object cannot be held in the goal region: a certified branch and bound.
//!
//! A carry ends with the object's center z in the region R, the object clear of the walls, and
//! the agent at p touching it (p on the curve C(z) = z + boundary of object (+) agent disk) and
//! clear too. With h(z) the object's signed distance to the walls and a(p) the agent's, both
//! 1-Lipschitz, the search splits R into cells and C into pieces; a cell of half-diagonal dz
//! and a curve piece of half-length ds around its middle q are ruled out when
//! h(center) < -tol - dz, or a(center + q) < -tol - (dz + ds + tol) (the last tol is the
//! touch tolerance), or center + q is farther than that outside the limits. When every pair is
//! ruled out, no carry can end in R. A pair whose centers are feasible outright is a witness
//! that ends the search at once.

use std::f64::consts::TAU;

use crate::geometry::{COLLISION_TOLERANCE, Convex, Vec2};
use crate::task::Task;

/// Distance evaluations allowed before the search gives up undecided.
const BUDGET: usize = 40_000;
/// Cells and pieces smaller than this (meters) are not split further: undecided.
const FINEST: f64 = 1e-7;

/// A piece of the curve, parametrised on [0, 1].
#[derive(Debug, Clone, Copy)]
enum Piece {
    Segment(Vec2, Vec2),
    /// Counter-clockwise from angle `from` through `sweep` radians.
    Arc {
        center: Vec2,
        radius: f64,
        from: f64,
        sweep: f64,
    },
}

impl Piece {
    fn at(&self, t: f64) -> Vec2 {
        match *self {
            Piece::Segment(a, b) => a + (b - a) * t,
            Piece::Arc {
                center,
                radius,
                from,
                sweep,
            } => {
                let (s, c) = (from + sweep * t).sin_cos();
                center + Vec2::new(c, s) * radius
            }
        }
    }

    /// A bound on |at(t) - at(t')| / |t - t'|.
    fn lipschitz(&self) -> f64 {
        match *self {
            Piece::Segment(a, b) => (b - a).length(),
            Piece::Arc { radius, sweep, .. } => radius * sweep,
        }
    }
}

/// The boundary of the convex core `core` (counter-clockwise vertices) inflated by `r`: the
/// agent centers touching the object, relative to the object's center.
fn touch_curve(core: &[Vec2], r: f64) -> Vec<Piece> {
    let mut normals = Vec::new();
    for i in 0..core.len() {
        let e = core[(i + 1) % core.len()] - core[i];
        if e.length() > 1e-12 {
            normals.push((i, Vec2::new(e.y, -e.x) / e.length()));
        }
    }
    if normals.is_empty() {
        let center = core.first().copied().unwrap_or(Vec2::ZERO);
        return vec![Piece::Arc {
            center,
            radius: r,
            from: 0.0,
            sweep: TAU,
        }];
    }
    let mut out = Vec::new();
    for k in 0..normals.len() {
        let (i, n) = normals[k];
        let (a, b) = (core[i], core[(i + 1) % core.len()]);
        out.push(Piece::Segment(a + n * r, b + n * r));
        let next = normals[(k + 1) % normals.len()].1;
        let mut sweep = n.perp_dot(next).atan2(n.dot(next));
        if sweep < 0.0 {
            sweep += TAU;
        }
        out.push(Piece::Arc {
            center: b,
            radius: r,
            from: n.y.atan2(n.x),
            sweep,
        });
    }
    out
}

/// A cell of the region in its own frame, and the curve intervals still alive in it.
struct Cell {
    /// Center and half sizes along the region's axes, meters.
    u: f64,
    v: f64,
    hu: f64,
    hv: f64,
    /// (piece, t0, t1).
    alive: Vec<(usize, f64, f64)>,
}

/// Whether no carry can end with the goal object's center in the goal region (see the module
/// doc). `false` also when undecided within the budget.
pub fn goal_unholdable(task: &Task) -> bool {
    let world = task.world();
    let g = task.goal();
    let o = task.goal_object();
    let object = world.object_shape(o);
    let agent = world.agent_shape();
    let tol = COLLISION_TOLERANCE;
    let center = Vec2::from(g.center);
    let (sn, cs) = g.angle.sin_cos();
    let (ax_u, ax_v) = (Vec2::new(cs, sn), Vec2::new(-sn, cs));
    let half_diag = Vec2::from(g.size).length() / 2.0;
    // Walls beyond every point this search evaluates are positive there and never decide.
    let reach = half_diag + object.bounding_radius() + 2.0 * agent.radius() + 2.0 * tol;
    let walls: Vec<(&Convex, Vec2)> = world
        .walls()
        .filter(|(w, c)| (*c - center).length() - w.bounding_radius() <= reach)
        .collect();
    let h = |z: Vec2| {
        walls
            .iter()
            .map(|(w, c)| object.distance(z, w, *c).distance)
            .fold(f64::INFINITY, f64::min)
    };
    let a = |p: Vec2| {
        walls
            .iter()
            .map(|(w, c)| agent.distance(p, w, *c).distance)
            .fold(f64::INFINITY, f64::min)
    };
    let [x0, x1, y0, y1] = world.limits();
    let outside = |p: Vec2| (x0 - p.x).max(p.x - x1).max(y0 - p.y).max(p.y - y1);
    let curve = touch_curve(&object.core_vertices(), object.radius() + agent.radius());
    let mut stack = vec![Cell {
        u: 0.0,
        v: 0.0,
        hu: g.size[0] / 2.0,
        hv: g.size[1] / 2.0,
        alive: (0..curve.len())
            .flat_map(|i| (0..4).map(move |k| (i, k as f64 / 4.0, (k + 1) as f64 / 4.0)))
            .collect(),
    }];
    let mut evals = 0usize;
    while let Some(cell) = stack.pop() {
        let z = center + ax_u * cell.u + ax_v * cell.v;
        let dz = cell.hu.hypot(cell.hv);
        let hz = h(z);
        evals += 1;
        if hz < -tol - dz {
            continue;
        }
        let mut alive = Vec::new();
        let mut widest: f64 = 0.0;
        for &(i, t0, t1) in &cell.alive {
            let piece = &curve[i];
            let p = z + piece.at((t0 + t1) / 2.0);
            let ds = piece.lipschitz() * (t1 - t0) / 2.0;
            let slack = dz + ds + tol;
            if outside(p) > slack {
                continue;
            }
            let ap = a(p);
            evals += 1;
            if ap < -tol - slack {
                continue;
            }
            if hz >= 0.0 && ap >= 0.0 && outside(p) <= 0.0 {
                return false;
            }
            widest = widest.max(ds);
            alive.push((i, t0, t1));
        }
        if alive.is_empty() {
            continue;
        }
        if evals > BUDGET || (dz < FINEST && widest < FINEST) {
            return false;
        }
        if dz >= widest {
            let (hu, hv) = (cell.hu / 2.0, cell.hv / 2.0);
            for (su, sv) in [(-1.0, -1.0), (1.0, -1.0), (-1.0, 1.0), (1.0, 1.0)] {
                stack.push(Cell {
                    u: cell.u + su * hu,
                    v: cell.v + sv * hv,
                    hu,
                    hv,
                    alive: alive.clone(),
                });
            }
        } else {
            let split = alive
                .iter()
                .flat_map(|&(i, t0, t1)| {
                    let m = (t0 + t1) / 2.0;
                    [(i, t0, m), (i, m, t1)]
                })
                .collect();
            stack.push(Cell {
                alive: split,
                ..cell
            });
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_touch_curve_of_a_box_is_its_rounded_outline() {
        let core = [
            Vec2::new(-0.1, -0.1),
            Vec2::new(0.1, -0.1),
            Vec2::new(0.1, 0.1),
            Vec2::new(-0.1, 0.1),
        ];
        let curve = touch_curve(&core, 0.2);
        assert_eq!(curve.len(), 8);
        let total: f64 = curve.iter().map(Piece::lipschitz).sum();
        // Four sides of 0.2 and a full circle of radius 0.2.
        assert!((total - (0.8 + TAU * 0.2)).abs() < 1e-12, "{total}");
        // Every point is at distance 0.2 from the square.
        for piece in &curve {
            for k in 0..=10 {
                let p = piece.at(k as f64 / 10.0);
                let d = Vec2::new((p.x.abs() - 0.1).max(0.0), (p.y.abs() - 0.1).max(0.0));
                assert!((d.length() - 0.2).abs() < 1e-12, "{p:?}");
            }
        }
        assert_eq!(touch_curve(&[Vec2::ZERO], 0.3).len(), 1);
    }
}
