//! Whether a start reaches the boundary of a convex polygon, by the exact planner.
//!
//! A path from a start outside a convex polygon into it crosses the polygon's boundary at a
//! free point. The free parts of each edge are intervals (the clearance from a convex
//! C-obstacle is convex along a segment, so each obstacle blocks one interval), each connected,
//! so one point per interval decides it: the exact planner (complete) is asked for a path from
//! the start to each. The proofs shrink their C-obstacles by the model's tolerance first, so
//! that a path the tolerance allows is never missed.

use crate::geometry::Vec2;
use crate::motion::{CObstacle, CSpace, ExactConfig, ExactOutcome, Roadmap, exact_path_in};
use crate::stop::Stop;

/// Tangents the exact planner may expand per query before a proof gives up undecided.
const EXPANSIONS: usize = 100_000;

/// Whether no free point of the closed polygon `corners` (in order) is reachable from `start`
/// in `cs` (`map` built from it): `false` also when any query is undecided.
pub(super) fn boundary_unreachable(
    cs: &CSpace,
    map: &Roadmap,
    start: Vec2,
    corners: &[Vec2],
) -> bool {
    let cfg = ExactConfig {
        max_expansions: EXPANSIONS,
    };
    let stop = Stop::never();
    for k in 0..corners.len() {
        let (a, b) = (corners[k], corners[(k + 1) % corners.len()]);
        for (l, r) in free_intervals(cs, a, b) {
            let m = a + (b - a) * ((l + r) / 2.0);
            match exact_path_in(map, cs, start, m, &cfg, &stop) {
                ExactOutcome::NoPath => {}
                _ => return false,
            }
        }
    }
    true
}

/// The signed clearance of `p` from one C-obstacle: negative inside.
fn clearance(o: &CObstacle, p: Vec2) -> f64 {
    o.core.signed_distance(p) - o.radius
}

/// The open interval of t in [0, 1] where a + t (b - a) is inside `o`, if any: the clearance
/// is convex along the segment, so it is one interval around its minimum.
fn blocked(o: &CObstacle, a: Vec2, b: Vec2) -> Option<(f64, f64)> {
    let f = |t: f64| clearance(o, a + (b - a) * t);
    // Golden-section search for the minimum of a convex function.
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..80 {
        let (m1, m2) = (hi - r * (hi - lo), lo + r * (hi - lo));
        if f(m1) <= f(m2) {
            hi = m2;
        } else {
            lo = m1;
        }
    }
    let tm = (lo + hi) / 2.0;
    if f(tm) >= 0.0 {
        return None;
    }
    // The boundary crossings, by bisection (none where an end is already inside).
    let root = |mut inside: f64, mut out: f64| {
        for _ in 0..80 {
            let m = (inside + out) / 2.0;
            if f(m) < 0.0 {
                inside = m;
            } else {
                out = m;
            }
        }
        out
    };
    let l = if f(0.0) < 0.0 { -1.0 } else { root(tm, 0.0) };
    let r = if f(1.0) < 0.0 { 2.0 } else { root(tm, 1.0) };
    Some((l, r))
}

/// The free intervals of the segment a-b: [0, 1] minus the open blocked intervals, clipped to
/// the C-space's limits.
fn free_intervals(cs: &CSpace, a: Vec2, b: Vec2) -> Vec<(f64, f64)> {
    let [x0, x1, y0, y1] = cs.limits();
    // The part within the limits (a convex box): clip t to where both coordinates fit.
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, d, lo, hi) in [(a.x, b.x - a.x, x0, x1), (a.y, b.y - a.y, y0, y1)] {
        if d.abs() < 1e-15 {
            if p < lo || p > hi {
                return Vec::new();
            }
        } else {
            let (u, v) = ((lo - p) / d, (hi - p) / d);
            t0 = t0.max(u.min(v));
            t1 = t1.min(u.max(v));
        }
    }
    if t0 > t1 {
        return Vec::new();
    }
    let mut cuts: Vec<(f64, f64)> = cs
        .obstacles()
        .iter()
        .filter_map(|o| blocked(o, a, b))
        .collect();
    cuts.sort_by(|p, q| p.0.total_cmp(&q.0));
    let mut out = Vec::new();
    let mut from = t0;
    for (l, r) in cuts {
        if l > from {
            out.push((from, l.min(t1)));
        }
        from = from.max(r);
        if from > t1 {
            break;
        }
    }
    if from <= t1 {
        out.push((from, t1));
    }
    out.retain(|(l, r)| l <= r);
    out
}
