//! Make way: a carry that the remove pass cannot drop because an object that another run of
//! carries set aside stands where the plan without it needs room.
//!
//! The search sets obstacles aside wherever its subgoal happened to fall, and then works round
//! them: in a room behind rows of boxes, a box pulled out of its gap and pushed into the
//! corner where the cube waits blocks the cube's grasp, and the plan moves the cube once more
//! before carrying it on. Removing that extra carry fails while the box stays in the corner,
//! and moving the box elsewhere alone saves nothing, so neither greedy pass takes a step. This
//! pass takes both at once: the run of carries that set the object aside becomes one carry to
//! a new place (anywhere in a square around each place the run left it, or anywhere in the
//! puzzle's bounds, as the keyframe program finds them), and the later carry goes. Where the
//! run moves the later carry's own object, the new place may have to be thin (the object
//! touching a wall so that the agent passes its other end), so the extreme places of the
//! object's free sets are tried too, with the carries between free to end anywhere.

use super::Optimizer;
use super::free_places::{by_pick, pick_place, square};
use super::passes::NEXT_SQUARE;
use super::relocate::fingerprint;
use super::skeleton::{Realised, Step};
use crate::keyframes::Place;

/// Other runs tried per carry, those whose object ends nearest the carry's object first.
const RUNS: usize = 2;
/// New places drawn per kind of place for one run (each a realisation of the rest of the plan).
const DRAWS: usize = 3;
/// The same, where the run moves the dropped carry's own object: the object then goes once to
/// a new place and is next picked from there, so the new place must also leave a grasp for that
/// carry (in a room behind rows of boxes: the cube set aside where the agent can still get
/// below it to push it through the gaps). Such places are a small part of the square, and the
/// carries between are realised again for each one; on the project's three-rows puzzles 3
/// draws found them in 7 and 5 of 10 seeds, 20 in 10 and 9 (docs/planner.md).
const SAME_OBJECT_DRAWS: usize = 20;
/// Carries to extreme places tried for one run, at most (see [`to_extreme_places`]).
const EXTREME_CARRIES: usize = 16;
/// Salt of the fingerprints this pass records, apart from the other passes'.
const SALT: u64 = 0x6d61_6b65_7761_7900;

/// The maximal runs of consecutive carries of one object in `r`, as inclusive index ranges.
fn runs(r: &Realised) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < r.steps.len() {
        let j = r.run_end(i);
        out.push((i, j));
        i = j + 1;
    }
    out
}

/// For each carry but the last, in plan order: drops it while another run of carries becomes
/// one carry to a new place (see the module docs); how many such changes were taken. Each carry
/// and run is tried once while what they start from is unchanged.
pub(super) fn make_way(opt: &mut Optimizer<'_>) -> usize {
    let mut accepted = 0;
    let mut k = 0;
    while k + 1 < opt.best.steps.len() && !opt.late() {
        if make_way_for(opt, k) {
            accepted += 1;
            // Another carry is now carry k: try it too.
            continue;
        }
        k += 1;
    }
    accepted
}

/// The runs whose move may make way for dropping carry `k` of `r`, nearest first (by where
/// the run leaves its object, to where carry `k`'s object now stays), at most [`RUNS`]:
/// - every run before carry `k`, and, for an obstacle, carry `k`'s own run up to it (an
///   object pulled out of a gap and then pushed aside may go aside in one carry to a place
///   nearer its start; the goal object's runs are the split's and merge's);
/// - every run after carry `k` of another object but the plan's last (it may have been put
///   where carry `k`'s object stood before carry `k` moved it).
fn candidate_runs(r: &Realised, k: usize, goal: usize) -> Vec<(usize, usize)> {
    let object = r.steps[k].grasp.object;
    let at = r.states[k].objects[object];
    let all = runs(r);
    let mut out: Vec<(usize, usize)> = all
        .iter()
        .copied()
        .filter(|&(i, j)| {
            j < k || (i > k && j + 1 < r.steps.len() && r.steps[i].grasp.object != object)
        })
        .collect();
    if let Some(&(i, _)) = all.iter().find(|&&(i, j)| i < k && k <= j)
        && object != goal
    {
        out.push((i, k - 1));
    }
    let gap =
        |&(i, j): &(usize, usize)| (r.states[j + 1].objects[r.steps[i].grasp.object] - at).length();
    out.sort_by(|a, b| gap(a).total_cmp(&gap(b)));
    out.truncate(RUNS);
    out
}

/// Tries to drop carry `k` of the best plan by moving another run elsewhere; whether a
/// candidate was taken.
fn make_way_for(opt: &mut Optimizer<'_>, k: usize) -> bool {
    for (i, j) in candidate_runs(&opt.best, k, opt.task.goal_object()) {
        let o = opt.best.steps[i].grasp.object;
        let (lo, hi) = (i.min(k), (j + 1).max(k + 1));
        let key = fingerprint(&opt.best.states[lo..=hi]) ^ SALT ^ ((i << 16) | (j << 8) | k) as u64;
        if !opt.tried.insert(key) {
            continue;
        }
        let skeleton = opt.open_skeleton();
        let side = NEXT_SQUARE * opt.task.world().reach(o);
        // Around where the run found the object and where its first and last carries left it,
        // then in a square twice as wide around where it found it, or anywhere.
        let found = opt.best.states[i].objects[o];
        let mut places: Vec<Place> = [i, j]
            .iter()
            .map(|&m| opt.best.states[m + 1].objects[o])
            .chain([found])
            .map(|z| Place::InRegion(square(z, side)))
            .collect();
        places.push(Place::InRegion(square(found, 2.0 * side)));
        places.dedup();
        places.push(Place::Anywhere(opt.task.bounds()));
        // The whole run as one carry; then, for a longer run, only its last carry moved (an
        // object pulled out of a gap may need a second carry to go anywhere at all).
        let firsts = if j > i { vec![i, j] } else { vec![i] };
        for first in firsts {
            for &place in &places {
                let moved = Step {
                    object: o,
                    place,
                    grasp: None,
                };
                // Realised after the first `from` carries of the best plan.
                let (from, steps): (usize, Vec<Step>) = if j < k {
                    let mut steps = vec![moved];
                    steps.extend_from_slice(&skeleton[j + 1..k]);
                    steps.extend_from_slice(&skeleton[k + 1..]);
                    (first, steps)
                } else {
                    let mut steps = skeleton[k + 1..first].to_vec();
                    steps.push(moved);
                    steps.extend_from_slice(&skeleton[j + 1..]);
                    (k, steps)
                };
                // Each realisation draws the new place afresh (the keyframe program).
                let draws = if o == opt.best.steps[k].grasp.object {
                    SAME_OBJECT_DRAWS
                } else {
                    DRAWS
                };
                for _ in 0..draws {
                    if opt.late() {
                        return false;
                    }
                    if opt.try_after(from, &steps) {
                        return true;
                    }
                }
            }
        }
        if o == opt.best.steps[k].grasp.object
            && j < k
            && to_extreme_places(opt, i, j, k, &skeleton, side)
        {
            return true;
        }
    }
    false
}

/// Carry `k` of the best plan dropped while the run of carries `i..=j` (`j < k`) of the same
/// object becomes one carry to an extreme place of the object's free sets in the square of
/// side `side` around where the run found it ([`by_pick`], the nearest picks first, at most
/// [`EXTREME_CARRIES`] that plan). Where the object must leave a passage exactly the agent's
/// width (a bar in Four blocks pushed against the wall so that the agent passes its end), the
/// keyframe program's draws hardly ever find the place, and the free sets have it as a vertex.
/// The carries between are realised with their places first; then, [`DRAWS`] times, those
/// of other objects than the goal object with any grasp to anywhere in the puzzle's bounds:
/// where the object now stands, the place an obstacle went to may shut the agent in. Whether
/// one was taken.
fn to_extreme_places(
    opt: &mut Optimizer<'_>,
    i: usize,
    j: usize,
    k: usize,
    skeleton: &[Step],
    side: f64,
) -> bool {
    let o = opt.best.steps[i].grasp.object;
    let state = opt.best.states[i].clone();
    let mut steps = skeleton[j + 1..k].to_vec();
    steps.extend_from_slice(&skeleton[k + 1..]);
    let goal = opt.task.goal_object();
    let mut anywhere = steps.clone();
    for s in anywhere.iter_mut().take(k - j - 1) {
        if s.object != goal {
            *s = Step {
                object: s.object,
                place: Place::Anywhere(opt.task.bounds()),
                grasp: None,
            };
        }
    }
    let mut planned = 0;
    for f in by_pick(opt, &state, o, square(state.objects[o], side)) {
        if planned == EXTREME_CARRIES || opt.late() {
            break;
        }
        let Some((carry, after)) = pick_place(opt, &state, &f) else {
            continue;
        };
        planned += 1;
        let mut prefix = opt.best.prefix(i);
        prefix.steps.push(carry);
        prefix.states.push(after);
        if opt.try_after_from(prefix.clone(), &steps) {
            return true;
        }
        if k > j + 1 {
            for _ in 0..DRAWS {
                if opt.late() {
                    return false;
                }
                if opt.try_after_from(prefix.clone(), &anywhere) {
                    return true;
                }
            }
        }
    }
    false
}
