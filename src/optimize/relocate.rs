//! The relocate pass: where a walk between carries is a detour, put the object of the carry
//! before it down somewhere near, off the path it was carried on.
//!
//! A carry's place decides where the agent stands afterwards and which gaps the object leaves
//! open. When the walk to a carry, or to the one after it, goes a long way round (the object
//! itself closes the short way, or the grasp was chosen on the far side of it), a place a few
//! centimetres off, or a grasp from the near side with a place nearby, often opens the short
//! way. The place pass ([`super::passes::place`]) only tries points the object passed; this
//! pass tries squares around where the object was put down, of sides in units of the object's
//! reach (its bounding radius plus the agent's), with any grasp.

use super::Optimizer;
use super::free_places::square;
use super::passes::{Then, carries_within, try_then};
use super::skeleton::{Realised, length_bound, walked};
use crate::geometry::Vec2;
use crate::keyframes::Place;
use crate::motion::length;
use crate::puzzle::GoalRegion;
use crate::state::State;
use crate::subproblem::PickPlace;

/// A walk counts as a detour when it is longer than this many times the straight line between
/// its ends …
const DETOUR_RATIO: f64 = 1.5;
/// … and longer than the straight line by more than this many reaches (see the module docs).
const DETOUR_EXCESS: f64 = 1.0;
/// A relocation must shorten the walks and carries it changes by this many reaches: it is
/// there to take a detour out, and each try costs a keyframe search and motion queries.
pub(super) const MIN_GAIN: f64 = 0.5;
/// Sides of the squares tiling the neighbourhoods, in reaches: each neighbourhood is a 3 x 3
/// block of squares of one side around its center.
const TILE_SIDES: [f64; 2] = [0.25, 1.0];

/// Whether `path` (an agent walk) is a detour for an object of reach `reach`, meters.
pub(super) fn is_detour(path: &[Vec2], reach: f64) -> bool {
    let (Some(a), Some(b)) = (path.first(), path.last()) else {
        return false;
    };
    let straight = (*b - *a).length();
    let walked = length(path);
    walked > DETOUR_RATIO * straight && walked - straight > DETOUR_EXCESS * reach
}

/// The squares (axis-aligned regions) tiling the neighbourhoods of `centers`, the small tiles
/// first. A place is searched inside a square rather than at a point: the keyframe program then
/// moves the place too, and a thin window of places (an object that must be put down touching a
/// wall for the agent to fit beside it) is found from the outlines of the object's C-obstacles
/// inside the square (the keyframe program's fallback).
fn tiles(centers: &[Vec2], reach: f64) -> Vec<GoalRegion> {
    let mut out = Vec::new();
    for side in TILE_SIDES.map(|s| s * reach) {
        for &c in centers {
            for i in -1..=1 {
                for j in -1..=1 {
                    let at = c + Vec2::new(i as f64, j as f64) * side;
                    out.push(square(at, side));
                }
            }
        }
    }
    out
}

/// The length of the walk to carry `k`, carry `k` itself, the walk to carry `k + 1` and carry
/// `k + 1`, meters: what relocating carry `k` changes before the rest is realised again.
pub(super) fn local(r: &Realised, k: usize) -> f64 {
    r.steps[k..=k + 1].iter().map(walked).sum()
}

/// A hash of the positions in `states` (agent and objects, by their bits).
pub(super) fn fingerprint(states: &[State]) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    for s in states {
        for p in std::iter::once(&s.agent).chain(&s.objects) {
            p.x.to_bits().hash(&mut h);
            p.y.to_bits().hash(&mut h);
        }
    }
    h.finish()
}

/// Relocates carries whose walk, or the next carry's walk, is a detour (see the module docs);
/// how many relocations were taken.
pub(super) fn relocate(opt: &mut Optimizer<'_>) -> usize {
    each_carry_with_next(opt, relocate_carry)
}

/// Calls `change` for every carry `k` of the best plan that has a carry after it, in plan order
/// (on the best plan as each call leaves it), until the deadline; how many calls changed it.
pub(super) fn each_carry_with_next(
    opt: &mut Optimizer<'_>,
    change: fn(&mut Optimizer<'_>, usize) -> bool,
) -> usize {
    let mut accepted = 0;
    let mut k = 0;
    while k + 1 < opt.best.steps.len() && !opt.late() {
        if change(opt, k) {
            accepted += 1;
        }
        k += 1;
    }
    accepted
}

/// [`relocate`] for carry `k` (which has a carry after it); whether a shorter plan was taken.
fn relocate_carry(opt: &mut Optimizer<'_>, k: usize) -> bool {
    let o = opt.best.steps[k].grasp.object;
    let reach = opt.task.world().reach(o);
    let detour = opt.best.steps[k..=k + 1]
        .iter()
        .any(|s| is_detour(&s.approach, reach));
    if !detour {
        return false;
    }
    // What the candidates depend on: the configurations before, between and after the two
    // carries. A carry tried in an earlier round from the same ones is not tried again.
    let key = fingerprint(&opt.best.states[k..=k + 2]);
    if !opt.tried.insert(key) {
        return false;
    }
    let state = opt.best.states[k].clone();
    let placed = opt.best.states[k + 1].objects[o];
    let skeleton = opt.open_skeleton();
    let next = skeleton[k + 1];
    let current = local(&opt.best, k);
    let then = Then::after(opt, k, &skeleton[k + 1..]);
    for tile in tiles(&[placed], reach) {
        for (pp, after) in carries_within(opt, &state, o, Place::InRegion(tile), then) {
            // Straight lines bound the next carry from below: plan it only if that can gain.
            let bound = walked(&pp) + length_bound(opt.task, &after, &[next]);
            if bound >= current - MIN_GAIN * reach {
                continue;
            }
            // The rest is realised only for a start that is shorter where it changed.
            let gains =
                |a: &PickPlace, b: &PickPlace| walked(a) + walked(b) < current - MIN_GAIN * reach;
            if try_then(opt, k, (pp, after), next, &skeleton[k + 2..], gains) {
                return true;
            }
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_walk_round_an_obstacle_is_a_detour_and_a_straight_one_is_not() {
        let straight = [Vec2::new(0.0, 0.0), Vec2::new(3.0, 0.0)];
        assert!(!is_detour(&straight, 0.4));
        let round = [
            Vec2::new(0.0, 0.0),
            Vec2::new(0.0, 2.0),
            Vec2::new(1.0, 2.0),
            Vec2::new(1.0, 0.0),
        ];
        assert!(is_detour(&round, 0.4));
        // Long in ratio but short in meters: a step round a corner is no detour.
        let corner = [
            Vec2::new(0.0, 0.0),
            Vec2::new(0.0, 0.1),
            Vec2::new(0.05, 0.1),
        ];
        assert!(!is_detour(&corner, 0.4));
        assert!(!is_detour(&[], 0.4));
    }

    #[test]
    fn tiles_cover_each_neighbourhood_without_gaps() {
        let c = [Vec2::new(1.0, -1.0), Vec2::new(-2.0, 0.5)];
        let reach = 0.4;
        let ts = tiles(&c, reach);
        assert_eq!(ts.len(), TILE_SIDES.len() * c.len() * 9);
        // Every point within 1.5 sides of a center lies in a tile of that side.
        for side in TILE_SIDES.map(|s| s * reach) {
            for &center in &c {
                for k in 0..100 {
                    let a = k as f64 * 0.37;
                    let p = center + Vec2::new(a.cos(), a.sin()) * side * 1.49 * (k as f64 / 100.0);
                    assert!(ts.iter().any(|t| t.size[0] == side && t.contains(p.into())));
                }
            }
        }
    }
}
