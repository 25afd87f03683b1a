//! The goal object cannot be held in the goal region: a certified branch and bound.
//!
//! A carry ends with the object's center z in the region R, the object clear of the walls, and
//! the agent at p touching it (p on the curve C(z) = z + boundary of object (+) agent disk) and
//! clear too. With h(z) the object's signed distance to the walls and a(p) the agent's, both
//! 1-Lipschitz, the search splits R into cells and C into pieces; a cell of half-diagonal dz
//! and a curve piece of half-length ds around its middle q are ruled out when
//! h(center) < -tol - dz, or a(center + q) < -tol - (dz + ds + tol) (the last tol is the
//! touch tolerance), or center + q is farther than that outside the limits. When every pair is
//! ruled out, no carry can end in R. A pair whose centers are feasible (within half the
//! tolerance) is a witness that ends the search at once.

use crate::geometry::{COLLISION_TOLERANCE, Convex, Vec2, rounded_outline};
use crate::task::Task;

/// Distance evaluations allowed before the search gives up undecided.
const BUDGET: usize = 40_000;
/// Cells and pieces smaller than this (meters) are not split further: undecided.
const FINEST: f64 = 1e-7;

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
    let curve = rounded_outline(&object.core_vertices(), object.radius() + agent.radius());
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
            // Feasible within half the tolerance: a place the model accepts (a passage exactly
            // as wide as the agent has clearance 0, give or take rounding).
            if hz >= -tol / 2.0 && ap >= -tol / 2.0 && outside(p) <= 0.0 {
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
