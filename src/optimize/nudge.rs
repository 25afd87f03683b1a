//! The nudge pass: where the walk to a carry, or a later walk among the carries of the same
//! object after it, is a detour and the next carry moves the same object, first move the object
//! a little way, from a grasp the agent walks to directly, to an extreme place near where it
//! stands; then one carry takes it where the two carries took it.
//!
//! An object standing in a corridor no wider than it and the agent together closes the
//! corridor: the agent must walk round the whole scene to grasp it from the far side. Put down
//! a few centimetres off, tight against a wall, it may leave exactly the agent's width free,
//! and the agent steps past it instead. Such places are a thin set (the object touching one
//! wall while the agent touches another at the place, from a grasp where the agent touched a
//! wall at the pick), so they are taken from the explicit free sets
//! ([`super::free_places`]): the vertices of the places that work with each grasp,
//! in a square two reaches across around the object. The pass keeps the number of carries
//! (two carries become a nudge and one carry); where the detour is this carry's own walk, only
//! candidates that save half a reach between the two carries are realised to the end.
use super::Optimizer;
use super::free_places::{approach, by_pick, carry, pick_place, square};
use super::passes::{Then, next_carries};
use super::relocate::{MIN_GAIN, each_carry_with_next, fingerprint, is_detour, local};
use super::skeleton::{Step, length_bound, walked};
use crate::geometry::Vec2;
use crate::keyframes::Place;
use crate::subproblem::PickPlace;

/// Side of the square the nudged place is searched in, in reaches.
const SQUARE: f64 = 2.0;
/// Merged carries from the free sets that are tried after one nudge, at most (those the
/// keyframe program finds come first).
const MERGED_CARRIES: usize = 4;
/// Salt of the fingerprints this pass records, apart from the relocate pass's.
const SALT: u64 = 0x6e75_6467_6521;

/// Nudges before carries whose walk is a detour (see the module docs); how many were taken.
pub(super) fn nudge(opt: &mut Optimizer<'_>) -> usize {
    each_carry_with_next(opt, nudge_carry)
}

/// [`nudge`] for carry `k`, whose next carry moves the same object; whether a shorter plan was
/// taken.
fn nudge_carry(opt: &mut Optimizer<'_>, k: usize) -> bool {
    let o = opt.best.steps[k].grasp.object;
    if opt.best.steps[k + 1].grasp.object != o {
        return false;
    }
    let world = opt.task.world();
    let reach = world.reach(o);
    // The detour is this carry's walk, or a later walk among the carries of the same object
    // that follow it: a nudge at the start of the run lets all of them be planned again.
    let here = is_detour(&opt.best.steps[k].approach, reach);
    let later = opt.best.steps[k + 1..=opt.best.run_end(k)]
        .iter()
        .any(|s| is_detour(&s.approach, reach));
    if !here && !later {
        return false;
    }
    let key = fingerprint(&opt.best.states[k..=k + 2]) ^ SALT;
    if !opt.tried.insert(key) {
        return false;
    }
    let state = opt.best.states[k].clone();
    let side = SQUARE * reach;
    let around = |z: Vec2| square(z, side);
    let skeleton = opt.open_skeleton();
    // The merged carry ends where the next one did, or anywhere near (its place was only a
    // step on the way, and after a nudge the grasp that reaches it may be a thin set too).
    let merged = skeleton[k + 1];
    let near = match merged.place {
        Place::At(z) => Place::InRegion(around(z)),
        other => other,
    };
    let current = local(&opt.best, k);
    let enough = current - MIN_GAIN * reach;
    // All of them are tried, the nearest picks first: the nudge is there to spare the walk,
    // and which extreme place opens the way is not known before the carries after it plan.
    let nudges = by_pick(opt, &state, o, around(state.objects[o]));
    for f in &nudges {
        if opt.late() {
            return false;
        }
        // The nudge's walk must be direct; it is the same for every place of one grasp (the
        // space of `state` keeps it).
        let Some(walk) = approach(opt, &state, f.pick) else {
            continue;
        };
        if is_detour(&walk, reach) {
            continue;
        }
        let Some((pp, after)) = carry(opt, &state, f, &walk) else {
            continue;
        };
        // Where the detour is this carry's walk, the nudge and the merged carry must save
        // it between them; a later detour is judged on the whole plan, by the offer.
        let bound = walked(&pp) + length_bound(opt.task, &after, &[merged]);
        if here && bound >= enough {
            continue;
        }
        let gains = |second: &PickPlace| !here || walked(&pp) + walked(second) < enough;
        let then = Then {
            carries: k + 1,
            walked: opt.walked_before(k) + walked(&pp),
            steps: &skeleton[k + 2..],
        };
        let mut seconds = next_carries(
            opt,
            &after,
            Step {
                grasp: None,
                ..merged
            },
            Some(then),
        );
        seconds.retain(|s| gains(&s.0));
        let first = (pp.clone(), after.clone());
        let rest = &skeleton[k + 2..];
        for second in seconds {
            if opt.late() {
                return false;
            }
            if opt.try_pair(k, first.clone(), second, rest) {
                return true;
            }
        }
        // Then the free sets' grasps (those the program finds may not be the ones the
        // nudge left reachable), planned only where the straight-line bound gains.
        let Place::InRegion(g) = near else {
            continue;
        };
        let agent = after.agent;
        let mut found = 0;
        for e in by_pick(opt, &after, o, g) {
            if found >= MERGED_CARRIES || opt.late() {
                break;
            }
            let line = (e.pick - agent).length() + (e.place - e.pick).length();
            if here && walked(&pp) + line >= enough {
                continue;
            }
            if let Some(second) = pick_place(opt, &after, &e)
                && gains(&second.0)
            {
                found += 1;
                if opt.try_pair(k, first.clone(), second, rest) {
                    return true;
                }
            }
        }
    }
    false
}
