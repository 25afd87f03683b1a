//! Keyframes from explicit free sets, for when the program's random initialisations find none.
//!
//! A pick-place's keyframes are an agent position `p` touching the object at `c` (on the curve
//! `c` + outline of the object grown by the agent's radius), free at the pick, and the object's
//! place `z`, with the object free there and the agent free at `z - (c - p)`. For a place in a
//! region, each candidate grasp fixes the offset `c - p`:
//! - the candidates are the ends of the free arcs of that curve (where it crosses the outlines
//!   of the agent's C-obstacles, computed exactly: a grasp from a corner of the free arcs, the
//!   agent touching a wall, is found), the middles of the object's faces, and points 5 cm apart
//!   round the curve;
//! - for each, the places that work are the region minus the object's C-obstacles and minus the
//!   agent's shifted by the offset: an explicit set, whose vertices ([`free_vertices`]) include a
//!   point of it whenever it is not empty, however thin (a pocket exactly the object's size, or a
//!   place where the agent must touch a wall, is one point).
//!
//! Every candidate is then checked exactly ([`Problem::feasible`]), as the program's results are.

use crate::geometry::{Grasp, Mover, Vec2, rounded_outline};
use crate::motion::{CObstacle, Shifted, free_curve_points, free_vertices};

use super::{Keyframes, Place, Problem, STRICT, face_grasps};

/// How far the C-obstacles are shrunk before their outlines are crossed, meters: a tenth of
/// [`STRICT`], so that the vertices pass the exact check.
const SHRINK: f64 = STRICT / 10.0;
/// Spacing of the grasps sampled round the object for a place in a region, meters.
const GRASP_SPACING: f64 = 0.05;
/// The most grasps tried for a place in a region.
const MOST_GRASPS: usize = 96;

/// Feasible keyframes for `prob` from the explicit free sets (see the module doc), at most
/// `limit`, in the order of the grasps above (or only from the agent positions `picks`, where
/// given), and for each grasp the first `per_grasp` vertices of its free places that pass; none
/// for a point place. Regions larger than `max_extent` meters across (half-diagonal) are left
/// to the program: their free sets are seldom thin.
pub(super) fn exact_keyframes(
    prob: &Problem,
    limit: usize,
    per_grasp: usize,
    max_extent: f64,
    picks: Option<&[Vec2]>,
) -> Vec<Keyframes> {
    let region = match prob.place {
        // A point place is the program's alone: its grasps are seldom a thin set, and the
        // search asks for many that fail.
        Place::At(_) => return Vec::new(),
        // Inset by rounding, so that the corners pass the region's own test.
        Place::InRegion(g) => g.corners(1e-9).map(Vec2::from).to_vec(),
        Place::Anywhere([x0, x1, y0, y1]) => {
            vec![
                Vec2::new(x0, y0),
                Vec2::new(x1, y0),
                Vec2::new(x1, y1),
                Vec2::new(x0, y1),
            ]
        }
    };
    let (lo, hi) = region.iter().fold(
        (Vec2::splat(f64::INFINITY), Vec2::splat(f64::NEG_INFINITY)),
        |(lo, hi), &p| (lo.min(p), hi.max(p)),
    );
    let extent = (hi - lo).length() / 2.0;
    if extent.is_nan() || extent > max_extent {
        return Vec::new();
    }
    let w = prob.world;
    let state = prob.state;
    let object = prob.object;
    let c = state.objects[object];
    let shape = w.object_shape(object);
    let agent = w.agent_shape();
    let (agent_obs, object_obs) = near_obstacles(prob, (lo + hi) / 2.0, extent);
    let grasps = match picks {
        Some(picks) => picks.to_vec(),
        None => {
            let core: Vec<Vec2> = shape.core_vertices().into_iter().map(|v| v + c).collect();
            let curve = rounded_outline(&core, shape.radius() + agent.radius());
            let agent_here = Shifted::each(&agent_obs, Vec2::ZERO);
            let (mut grasps, samples) =
                free_curve_points(&curve, &agent_here, SHRINK, GRASP_SPACING);
            grasps.extend(face_grasps(w, object, c));
            grasps.extend(samples);
            grasps
        }
    };
    let object_here = Shifted::each(&object_obs, Vec2::ZERO);
    let mut out = Vec::new();
    for p in grasps.into_iter().take(MOST_GRASPS) {
        if out.len() >= limit {
            break;
        }
        let offset = c - p;
        let mut obs = object_here.clone();
        obs.extend(Shifted::each(&agent_obs, offset));
        let mut taken = 0;
        for z in free_vertices(&region, &obs, SHRINK) {
            if taken >= per_grasp || out.len() >= limit {
                break;
            }
            if let Some(k) = prob.feasible(p, z) {
                taken += 1;
                push_distinct(&mut out, k);
            }
        }
    }
    out
}

/// The C-obstacles that can matter for `prob` (see [`exact_keyframes`]): of the agent, those
/// within a reach of the object at the pick or of the place region (center `middle`,
/// half-diagonal `extent`, meters) at the place; of the object, those that can meet it in the
/// region.
fn near_obstacles(prob: &Problem, middle: Vec2, extent: f64) -> (Vec<CObstacle>, Vec<CObstacle>) {
    let w = prob.world;
    let c = prob.state.objects[prob.object];
    let (shape, agent) = (w.object_shape(prob.object), w.agent_shape());
    let mover = Mover::Carry(Grasp {
        object: prob.object,
        offset: Vec2::ZERO,
    });
    let reach = w.reach(prob.object);
    let mut agent_obs = Vec::new();
    let mut object_obs = Vec::new();
    for (id, o, at) in w.obstacles(&prob.state.objects, mover) {
        let r = o.bounding_radius() + 1e-6;
        let (to_pick, to_region) = ((at - c).length(), (at - middle).length());
        if to_pick <= r + agent.radius() + reach || to_region <= r + agent.radius() + reach + extent
        {
            agent_obs.push(CObstacle::of(agent, Vec2::ZERO, o, at, id));
        }
        if to_region <= r + shape.bounding_radius() + extent {
            object_obs.push(CObstacle::of(shape, Vec2::ZERO, o, at, id));
        }
    }
    (agent_obs, object_obs)
}

/// Feasible keyframes for putting the object of `prob` down at the point `z`, from the
/// explicit free set of its grasps, at most `limit`: the agent positions touching the object
/// where the agent is free at the pick and, shifted by the carry `z - c`, at the place. Their
/// free arcs' ends (where the agent touches something at the pick or at the place) come first,
/// then points 5 cm apart round the object. A grasp is found whenever the set is not empty,
/// however thin.
pub(super) fn exact_point_keyframes(prob: &Problem, z: Vec2, limit: usize) -> Vec<Keyframes> {
    let w = prob.world;
    let c = prob.state.objects[prob.object];
    let (shape, agent) = (w.object_shape(prob.object), w.agent_shape());
    let (agent_obs, _) = near_obstacles(prob, z, 0.0);
    let core: Vec<Vec2> = shape.core_vertices().into_iter().map(|v| v + c).collect();
    let curve = rounded_outline(&core, shape.radius() + agent.radius());
    // The agent at p + (z - c) hits an obstacle exactly where p hits it shifted by c - z.
    let mut obs = Shifted::each(&agent_obs, Vec2::ZERO);
    obs.extend(Shifted::each(&agent_obs, c - z));
    let (mut grasps, samples) = free_curve_points(&curve, &obs, SHRINK, GRASP_SPACING);
    grasps.extend(samples);
    let mut out = Vec::new();
    for p in grasps.into_iter().take(MOST_GRASPS) {
        if out.len() >= limit {
            break;
        }
        if let Some(k) = prob.feasible(p, z) {
            push_distinct(&mut out, k);
        }
    }
    out
}

/// Appends `k` unless a result with nearly the same grasp and place is there already.
fn push_distinct(out: &mut Vec<Keyframes>, k: Keyframes) {
    if out.iter().all(|d| {
        (d.grasp.offset - k.grasp.offset).length() > 1e-3
            || (d.object_at - k.object_at).length() > 1e-3
    }) {
        out.push(k);
    }
}
