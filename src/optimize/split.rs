//! The split pass: three consecutive carries of one object become two.
//!
//! The first carry, with its grasp, takes the object to a place it passes on the other two,
//! and one carry (any grasp) takes it from there to where the third ended (for the goal
//! object's last carry, anywhere in the goal region). Once the plan has settled, the first
//! carry may instead take any grasp to an extreme place of the object's free sets near the
//! middle carry's place, or near its own ([`super::free_places`]): a chain of regrasps round a
//! corner is often a chain of such places (the object against one wall, the agent against
//! another), and the plan's own trails, which keep to the middle of the way, miss them.
use super::Optimizer;
use super::free_places::{self, square};
use super::passes::{NEXT_SQUARE, try_then};
use super::relocate::fingerprint;
use super::skeleton::Step;
use crate::geometry::Vec2;
use crate::keyframes::Place;

/// Places tried in the middle of a run of carries that is to become two: where the object passes
/// on the run's later carries (their corners and quarter points), at most this many.
const SPLIT_PLACES: usize = 12;

/// Turns three consecutive carries of one object into two: the first carry, with its grasp,
/// takes the object to a place it passes on the other two, and one carry (any grasp) takes it
/// from there to where the third ended (for the goal object's last carry, anywhere in the goal
/// region).
pub(super) fn split(opt: &mut Optimizer<'_>) -> usize {
    each_run(opt, split_run)
}

/// The split through extreme places, for a settled plan (see the module docs): the first
/// carry, with any grasp, takes the object to an extreme place of its free sets near the middle
/// carry's place or its own, and one carry takes it on from there.
pub(super) fn split_by_free_places(opt: &mut Optimizer<'_>) -> usize {
    each_run(opt, free_places_run)
}

/// Calls `change` for every run `i..=i + 2` of three carries of one object, in plan order (on
/// the best plan as each call leaves it), until the deadline; how many calls changed it.
fn each_run(
    opt: &mut Optimizer<'_>,
    change: fn(&mut Optimizer<'_>, usize, usize) -> bool,
) -> usize {
    let mut accepted = 0;
    let mut i = 0;
    while i + 2 < opt.best.steps.len() && !opt.late() {
        let o = opt.best.steps[i].grasp.object;
        let same = (i + 1..=i + 2).all(|k| opt.best.steps[k].grasp.object == o);
        if same && change(opt, i, i + 2) {
            accepted += 1;
            continue;
        }
        i += 1;
    }
    accepted
}

/// [`split`] for the run of carries `i..=last`; whether a split was taken.
fn split_run(opt: &mut Optimizer<'_>, i: usize, last: usize) -> bool {
    let o = opt.best.steps[i].grasp.object;
    let mut places: Vec<Vec2> = Vec::new();
    for s in &opt.best.steps[i + 1..=last] {
        for w in s.carry.windows(2) {
            for t in [0.0, 0.25, 0.5, 0.75] {
                places.push(w[0] + (w[1] - w[0]) * t + s.grasp.offset);
            }
        }
    }
    if places.len() > SPLIT_PLACES {
        let n = places.len();
        places = (0..SPLIT_PLACES)
            .map(|k| places[k * n / SPLIT_PLACES])
            .collect();
    }
    let skeleton = opt.best.skeleton();
    let end = opt.open_skeleton()[last].place;
    for z in places {
        if opt.late() {
            return false;
        }
        let mut steps = vec![
            Step {
                object: o,
                place: Place::At(z),
                grasp: skeleton[i].grasp,
            },
            Step {
                object: o,
                place: end,
                grasp: None,
            },
        ];
        steps.extend_from_slice(&skeleton[last + 1..]);
        if opt.try_after(i, &steps) {
            return true;
        }
    }
    false
}

/// First carries to extreme places that are realised for one run, at most.
const FREE_PLACES: usize = 16;
/// Salt of the fingerprints this pass records, apart from the other passes'.
const SALT: u64 = 0x7370_6c69_7421;

/// [`split_by_free_places`] for the run `i..=last`: the extreme places of the object's free
/// sets in a square of [`NEXT_SQUARE`] reaches around the middle carry's place, then in one
/// around the first carry's own place (a first carry that stopped short of a corner may need
/// only to end at its edge for one carry to take the object round), those nearest the run's
/// end first in each (the further the first carry takes the object, the more grasps take it
/// on); whether a split was taken. A run tried without success is skipped while it is
/// unchanged.
fn free_places_run(opt: &mut Optimizer<'_>, i: usize, last: usize) -> bool {
    let end = opt.open_skeleton()[last].place;
    let skeleton = opt.best.skeleton();
    let (Place::At(first), Place::At(mid)) = (skeleton[i].place, skeleton[i + 1].place) else {
        return false;
    };
    let target = match end {
        Place::At(z) => z,
        Place::InRegion(g) => Vec2::from(g.center),
        Place::Anywhere(_) => return false,
    };
    let key = fingerprint(&opt.best.states[i..=last + 1]) ^ SALT;
    if !opt.tried.insert(key) {
        return false;
    }
    let next = Step {
        object: skeleton[i].object,
        place: end,
        grasp: None,
    };
    [mid, first]
        .into_iter()
        .any(|centre| through_square(opt, i, centre, target, next, &skeleton[last + 1..]))
}

/// One [`free_places_run`] square: first carries from the best plan's configuration before
/// carry `i`, with any grasp, to the extreme places in the square around `centre`, those
/// nearest `target` first, each followed by `next` and `rest`; whether one was taken.
fn through_square(
    opt: &mut Optimizer<'_>,
    i: usize,
    centre: Vec2,
    target: Vec2,
    next: Step,
    rest: &[Step],
) -> bool {
    let o = next.object;
    let state = opt.best.states[i].clone();
    let side = NEXT_SQUARE * opt.task.world().reach(o);
    let mut found = free_places::by_pick(opt, &state, o, square(centre, side));
    found.sort_by(|a, b| {
        (a.object_at - target)
            .length()
            .total_cmp(&(b.object_at - target).length())
    });
    let mut realised = 0;
    for f in found {
        if realised >= FREE_PLACES || opt.late() {
            return false;
        }
        // The walk to a pick is the same for every place of its grasp: the space of `state`
        // keeps it.
        let Some(first) = free_places::pick_place(opt, &state, &f) else {
            continue;
        };
        realised += 1;
        if try_then(opt, i, first, next, rest, |_, _| true) {
            return true;
        }
    }
    false
}
