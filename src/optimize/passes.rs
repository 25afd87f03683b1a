//! The optimizer's three passes over the best plan so far (see the module docs of
//! [`crate::optimize`]); each returns how many changes it made.

use super::Optimizer;
use super::free_places::square;
use super::skeleton::{Realised, Step, with_grasp};
use crate::geometry::Vec2;
use crate::keyframes::{self, Place};
use crate::motion::length;
use crate::plan::POSITION_EPS;

/// Whether carry `k` of `r` leaves its object where it was.
fn is_noop(r: &Realised, k: usize) -> bool {
    let o = r.steps[k].grasp.object;
    (r.states[k].objects[o] - r.states[k + 1].objects[o]).length() <= POSITION_EPS
}

/// Removes carries: no-op carries first, then any carry whose removal leaves a plan.
pub(super) fn remove(opt: &mut Optimizer<'_>) -> usize {
    sweep_remove(opt, true) + sweep_remove(opt, false)
}

fn sweep_remove(opt: &mut Optimizer<'_>, noops_only: bool) -> usize {
    let mut accepted = 0;
    let mut k = 0;
    while k < opt.best.steps.len() && !opt.late() {
        if noops_only && !is_noop(&opt.best, k) {
            k += 1;
            continue;
        }
        let rest = opt.best.skeleton().split_off(k + 1);
        if opt.try_after(k, &rest) {
            // The carry that followed is now carry k: try it too.
            accepted += 1;
            continue;
        }
        k += 1;
    }
    accepted
}

/// Merges runs of consecutive carries of one object, the longest merge first; then merges a
/// carry with a later one of the same object (the farthest first), where the carries between
/// still plan: either the first carry takes the object where the later one put it, or the
/// carries between come first and the later carry takes the object from where it stood.
pub(super) fn merge(opt: &mut Optimizer<'_>) -> usize {
    let mut accepted = 0;
    let mut i = 0;
    while i < opt.best.steps.len() && !opt.late() {
        let o = opt.best.steps[i].grasp.object;
        let last = opt.best.run_end(i);
        // Then a later carry of the same object, with others between: carry i puts the
        // object where carry j would, and carry j goes.
        let later: Vec<usize> = (last + 1..opt.best.steps.len())
            .filter(|&j| opt.best.steps[j].grasp.object == o)
            .collect();
        let runs = (i + 1..=last).rev().chain(later.into_iter().rev());
        'runs: for j in runs {
            let skeleton = opt.best.skeleton();
            // The goal object's last carry may also end anywhere in the goal region.
            let mut places = vec![skeleton[j].place];
            if j + 1 == skeleton.len() && o == opt.task.goal_object() {
                places.push(Place::InRegion(*opt.task.goal()));
            } else if let Place::At(z) = skeleton[j].place
                && j <= last
                && o != opt.task.goal_object()
            {
                // A run that only sets an obstacle aside may end anywhere near where it did:
                // the exact place may take a grasp no single carry from the start reaches.
                // (The goal object's runs get this once the plan has settled: see
                // [`merge_near`].)
                let side = NEXT_SQUARE * opt.task.world().reach(o);
                places.push(Place::InRegion(square(z, side)));
            }
            for place in places {
                if opt.late() {
                    break 'runs;
                }
                let mut steps = vec![Step {
                    object: o,
                    place,
                    // The first carry's grasp is tried first: it often carries through.
                    grasp: skeleton[i].grasp,
                }];
                steps.extend_from_slice(&skeleton[i + 1..j]);
                steps.extend_from_slice(&skeleton[j + 1..]);
                if opt.try_after(i, &steps) {
                    accepted += 1;
                    break 'runs;
                }
                // Or the other way round, for a later carry: the carries between come first,
                // from where things stood before carry i, and carry j (its grasp first) takes
                // the object from where it stood to where carry j put it.
                if j > last {
                    let mut steps = skeleton[i + 1..j].to_vec();
                    steps.push(Step {
                        place,
                        ..skeleton[j]
                    });
                    steps.extend_from_slice(&skeleton[j + 1..]);
                    if opt.try_after(i, &steps) {
                        accepted += 1;
                        break 'runs;
                    }
                }
            }
        }
        i += 1;
    }
    accepted
}

/// Salt of the fingerprints [`merge_near`] records, apart from the other passes'.
const NEAR_SALT: u64 = 0x6e65_6172_2100;

/// For a settled plan: merges a run of consecutive carries of the goal object, before its last
/// carry, into one carry that ends anywhere in the square of [`NEXT_SQUARE`] reaches around
/// where the run ended, the longest run first; how many merges were taken. A chain of regrasps
/// round a corner often has no single carry to its exact end and one close by. While the other
/// passes still run this would set the plan on a course they cannot leave (O-Room's cube is
/// then walked round the ring), so it waits for them to settle. A run tried without success is
/// skipped while it is unchanged.
pub(super) fn merge_near(opt: &mut Optimizer<'_>) -> usize {
    let goal = opt.task.goal_object();
    let mut accepted = 0;
    let mut i = 0;
    while i < opt.best.steps.len() && !opt.late() {
        if opt.best.steps[i].grasp.object != goal {
            i += 1;
            continue;
        }
        let n = opt.best.steps.len();
        let last = opt.best.run_end(i);
        for j in (i + 1..=last.min(n.saturating_sub(2))).rev() {
            let skeleton = opt.best.skeleton();
            let Place::At(z) = skeleton[j].place else {
                continue;
            };
            let key = super::relocate::fingerprint(&opt.best.states[i..=j + 1]) ^ NEAR_SALT;
            if !opt.tried.insert(key) || opt.late() {
                continue;
            }
            let side = NEXT_SQUARE * opt.task.world().reach(goal);
            let mut steps = vec![Step {
                object: goal,
                place: Place::InRegion(square(z, side)),
                grasp: skeleton[i].grasp,
            }];
            steps.extend_from_slice(&skeleton[j + 1..]);
            if opt.try_after(i, &steps) {
                accepted += 1;
                break;
            }
        }
        i += 1;
    }
    accepted
}

/// The keyframe program's feasible keyframes for moving `object` from `state` to `place`, from
/// [`super::OptimizeConfig::regrasp_attempts`] initialisations (counted in the stats).
fn keyframes_for(
    opt: &mut Optimizer<'_>,
    state: &crate::state::State,
    object: usize,
    place: Place,
) -> Vec<keyframes::Keyframes> {
    let (found, ks) = keyframes::keyframes(
        opt.task.world(),
        state,
        object,
        place,
        opt.cfg.regrasp_attempts,
        &opt.stop,
        &mut opt.rng,
    );
    opt.stats.keyframes.attempts += ks.attempts;
    opt.stats.keyframes.feasible += ks.feasible;
    found
}

/// Keyframes of moving `object` from `state` to `place`, distinct by grasp and place.
fn distinct_keyframes(
    opt: &mut Optimizer<'_>,
    k: usize,
    place: Place,
    into: &mut Vec<keyframes::Keyframes>,
) {
    let state = opt.best.states[k].clone();
    let object = opt.best.steps[k].grasp.object;
    for f in keyframes_for(opt, &state, object, place) {
        if into.iter().all(|d| d.differs_from(&f)) {
            into.push(f);
        }
    }
}

/// The approach of carry `k + 1` re-planned from `agent`, if there is a carry `k + 1`:
/// `Some(None)` when there is none, `None` when it has no path.
fn next_approach(opt: &mut Optimizer<'_>, k: usize, agent: Vec2) -> Option<Option<Vec<Vec2>>> {
    let Some(next) = opt.best.steps.get(k + 1) else {
        return Some(None);
    };
    let pick = next.carry.first().copied()?;
    let from = crate::state::State {
        agent,
        objects: opt.best.states[k + 1].objects.clone(),
    };
    super::free_places::approach(opt, &from, pick).map(Some)
}

/// For every carry, the grasp (and for the goal object's last carry, the place in the goal
/// region) that makes its approach, itself and the next approach shortest.
pub(super) fn regrasp(opt: &mut Optimizer<'_>) -> usize {
    let mut accepted = 0;
    for k in 0..opt.best.steps.len() {
        if opt.late() {
            break;
        }
        let n = opt.best.steps.len();
        let object = opt.best.steps[k].grasp.object;
        let place = opt.best.states[k + 1].objects[object];
        let local = |r: &Realised| {
            length(&r.steps[k].approach)
                + length(&r.steps[k].carry)
                + r.steps.get(k + 1).map_or(0.0, |s| length(&s.approach))
        };
        let current = local(&opt.best);
        let mut found = Vec::new();
        distinct_keyframes(opt, k, Place::At(place), &mut found);
        if k + 1 == n && object == opt.task.goal_object() {
            distinct_keyframes(opt, k, Place::InRegion(*opt.task.goal()), &mut found);
        }
        // Straight lines bound each candidate's paths from below: candidates are tried in the
        // order of that bound, and none whose bound cannot beat the best so far is planned.
        let next_pick = opt
            .best
            .steps
            .get(k + 1)
            .and_then(|s| s.carry.first().copied());
        let agent = opt.best.states[k].agent;
        let bound = |f: &keyframes::Keyframes| {
            (f.pick - agent).length()
                + (f.place - f.pick).length()
                + next_pick.map_or(0.0, |p| (p - f.place).length())
        };
        found.sort_by(|a, b| bound(a).total_cmp(&bound(b)));
        let mut best: Option<(f64, Realised)> = None;
        for f in found.into_iter().take(opt.cfg.regrasp_candidates) {
            let beat = best
                .as_ref()
                .map_or(current - super::LENGTH_EPS, |(c, _)| *c);
            if bound(&f) >= beat {
                break;
            }
            let state = opt.best.states[k].clone();
            let Some((pp, after)) = with_grasp(
                opt.task,
                &opt.spaces,
                &state,
                object,
                f.object_at,
                f.grasp.offset,
                &opt.cfg.sub,
                &opt.stop,
                &mut opt.rng,
                &mut opt.stats,
            ) else {
                continue;
            };
            let Some(approach) = next_approach(opt, k, after.agent) else {
                continue;
            };
            let mut candidate = opt.best.clone();
            candidate.steps[k] = pp;
            candidate.states[k + 1] = after;
            if let Some(a) = approach {
                candidate.steps[k + 1].approach = a;
            }
            let cost = local(&candidate);
            if cost < current - super::LENGTH_EPS && best.as_ref().is_none_or(|(c, _)| cost < *c) {
                best = Some((cost, candidate));
            }
        }
        if let Some((_, candidate)) = best
            && opt.offer(candidate)
        {
            accepted += 1;
        }
    }
    accepted
}

/// Spacing, meters, of the points of an object's trail (see [`trail`]).
const TRAIL_SPACING: f64 = 0.05;

/// The object's positions along carry `k`, in path order, at most [`TRAIL_SPACING`] apart (the
/// start excluded).
fn trail(r: &Realised, k: usize) -> Vec<Vec2> {
    let mut out = Vec::new();
    if let Some(s) = r.steps.get(k) {
        for w in s.carry.windows(2) {
            let n = ((w[1] - w[0]).length() / TRAIL_SPACING).ceil().max(1.0) as usize;
            out.extend(
                (1..=n).map(|k| w[0] + (w[1] - w[0]) * (k as f64 / n as f64) + s.grasp.offset),
            );
        }
    }
    out
}

/// Places a place pass tries per carry at most: points the object passes on the carry, spread
/// evenly along it.
const PLACE_TRIES: usize = 8;
/// Grasps a place pass plans per carry it re-plans, those with the shortest straight-line bound
/// first.
const PLACE_GRASPS: usize = 2;

/// Cuts carries short: for every carry whose object is carried again later, the object is put
/// down at a point it passes on the way instead, and the carry after it is planned again, each
/// with the grasps whose straight-line bounds from where the agent stands are shortest; the rest
/// of the plan is realised again with the grasps it has. Where the agent stands after a carry
/// decides how far it walks to the next one, so a carry that ends earlier can shorten the whole
/// plan; the result is offered as a whole.
pub(super) fn place(opt: &mut Optimizer<'_>) -> usize {
    let mut accepted = 0;
    let mut k = 0;
    while k < opt.best.steps.len() && !opt.late() {
        let o = opt.best.steps[k].grasp.object;
        let again = opt.best.steps[k + 1..].iter().any(|s| s.grasp.object == o);
        if again && place_run(opt, k) {
            accepted += 1;
        }
        k += 1;
    }
    accepted
}

/// What follows a carry being chosen, for a bound on the plans it can start: `carries` carries
/// before it that walked `walked` meters, and the skeleton `steps` after it.
#[derive(Debug, Clone, Copy)]
pub(super) struct Then<'s> {
    pub carries: usize,
    pub walked: f64,
    pub steps: &'s [Step],
}

impl<'s> Then<'s> {
    /// What follows carry `k` of the best plan when the skeleton after it is `steps`.
    pub(super) fn after(opt: &Optimizer<'_>, k: usize, steps: &'s [Step]) -> Self {
        Then {
            carries: k,
            walked: opt.walked_before(k),
            steps,
        }
    }

    /// Whether carry `step` from `from`, then these steps, could still beat the best plan
    /// (straight lines, [`super::skeleton::length_bound`]): where not, nothing of it is planned.
    pub(super) fn admits(
        &self,
        opt: &Optimizer<'_>,
        from: &crate::state::State,
        step: Step,
    ) -> bool {
        let steps: Vec<Step> = std::iter::once(step)
            .chain(self.steps.iter().copied())
            .collect();
        opt.can_beat(self.carries, self.walked, from, &steps)
    }
}

/// Carries that [`shortest_carries`] planned, and whether it passed over keyframes whose
/// plans could not beat the best one.
pub(super) struct Found {
    pub carries: Vec<(crate::subproblem::PickPlace, crate::state::State)>,
    pub passed_over: bool,
}

/// Carries of `object` from `state` to `place`, at most [`PLACE_GRASPS`] of them, by the
/// grasps with the shortest straight-line bound (walk to the pick, carry) that plan. With
/// `then`, a grasp whose bound, with that of the steps after it
/// ([`super::skeleton::length_bound`]), cannot beat the best plan is not planned (it takes one
/// of the [`PLACE_GRASPS`] all the same).
pub(super) fn shortest_carries(
    opt: &mut Optimizer<'_>,
    state: &crate::state::State,
    object: usize,
    place: Place,
    then: Option<Then<'_>>,
) -> Found {
    let mut found = keyframes_for(opt, state, object, place);
    let agent = state.agent;
    let bound = |f: &keyframes::Keyframes| (f.pick - agent).length() + (f.place - f.pick).length();
    found.sort_by(|a, b| bound(a).total_cmp(&bound(b)));
    let mut out = Found {
        carries: Vec::new(),
        passed_over: false,
    };
    let mut slots = 0;
    // Where the agent and the object stand after a keyframe, rewritten for each one.
    let mut after = state.clone();
    for f in found {
        if slots == PLACE_GRASPS || opt.late() {
            break;
        }
        if let Some(then) = then {
            after.agent = f.place;
            after.objects[object] = f.object_at;
            if !opt.can_beat(
                then.carries + 1,
                then.walked + bound(&f),
                &after,
                then.steps,
            ) {
                out.passed_over = true;
                slots += 1;
                continue;
            }
        }
        if let Some(done) = with_grasp(
            opt.task,
            &opt.spaces,
            state,
            object,
            f.object_at,
            f.grasp.offset,
            &opt.cfg.sub,
            &opt.stop,
            &mut opt.rng,
            &mut opt.stats,
        ) {
            out.carries.push(done);
            slots += 1;
        }
    }
    out
}

/// [`shortest_carries`] of `object` from `state` to `place`, followed by `then`; none where
/// straight lines show that no such plan can beat the best one ([`Then::admits`]).
pub(super) fn carries_within(
    opt: &mut Optimizer<'_>,
    state: &crate::state::State,
    object: usize,
    place: Place,
    then: Then<'_>,
) -> Vec<(crate::subproblem::PickPlace, crate::state::State)> {
    let to = Step {
        object,
        place,
        grasp: None,
    };
    if !then.admits(opt, state, to) {
        return Vec::new();
    }
    shortest_carries(opt, state, object, place, Some(then)).carries
}

/// Sides, in reaches, of the square around its place where the carry after a changed one may
/// end instead, when it has no carry to the place itself (see [`next_carries`]).
pub(super) const NEXT_SQUARE: f64 = 2.0;

/// Carries for skeleton step `next` from `state` (see [`shortest_carries`], with `then`); when
/// there are none to its place, none was passed over and the place is a point, carries to
/// anywhere in the square of [`NEXT_SQUARE`] reaches around it. A changed carry often leaves
/// the object where no grasp reaches the next carry's exact place, while one a little off
/// still serves: the steps after are realised again from wherever it ends, with any grasp
/// where theirs no longer works.
pub(super) fn next_carries(
    opt: &mut Optimizer<'_>,
    state: &crate::state::State,
    next: Step,
    then: Option<Then<'_>>,
) -> Vec<(crate::subproblem::PickPlace, crate::state::State)> {
    let found = shortest_carries(opt, state, next.object, next.place, then);
    let Place::At(z) = next.place else {
        return found.carries;
    };
    if !found.carries.is_empty() || found.passed_over || opt.late() {
        return found.carries;
    }
    let side = NEXT_SQUARE * opt.task.world().reach(next.object);
    shortest_carries(
        opt,
        state,
        next.object,
        Place::InRegion(square(z, side)),
        then,
    )
    .carries
}

/// Carry `k` of the best plan replaced by `first` (a carry and the configuration it ends in),
/// then each carry for `next` from there ([`next_carries`]) that `keep` accepts (given both
/// carries), and `rest` realised after them: offers each in turn, and returns whether one was
/// taken. Nothing is planned for `next` where straight lines show that no plan can beat the
/// best one.
pub(super) fn try_then(
    opt: &mut Optimizer<'_>,
    k: usize,
    first: (crate::subproblem::PickPlace, crate::state::State),
    next: Step,
    rest: &[Step],
    keep: impl Fn(&crate::subproblem::PickPlace, &crate::subproblem::PickPlace) -> bool,
) -> bool {
    let then = Then {
        carries: k + 1,
        walked: opt.walked_before(k) + super::skeleton::walked(&first.0),
        steps: rest,
    };
    if !then.admits(opt, &first.1, next) {
        return false;
    }
    for second in next_carries(opt, &first.1, next, Some(then)) {
        if opt.late() {
            return false;
        }
        if keep(&first.0, &second.0) && opt.try_pair(k, first.clone(), second, rest) {
            return true;
        }
    }
    false
}

/// [`place`] for carry `k`; whether a shorter plan was taken.
fn place_run(opt: &mut Optimizer<'_>, k: usize) -> bool {
    let o = opt.best.steps[k].grasp.object;
    let mut trail = trail(&opt.best, k);
    trail.pop();
    if trail.is_empty() {
        return false;
    }
    let n = trail.len();
    let tries = PLACE_TRIES.min(n);
    let skeleton = opt.open_skeleton();
    let next = skeleton[k + 1];
    let state = opt.best.states[k].clone();
    // Denser near the carry's start: a carry cut short by a few centimetres often leaves the
    // agent the room it needs.
    let then = Then::after(opt, k, &skeleton[k + 1..]);
    let mut tried = Vec::new();
    for t in 0..tries {
        let i = (n * t * t) / (tries * tries);
        if tried.contains(&i) {
            continue;
        }
        tried.push(i);
        for first in carries_within(opt, &state, o, Place::At(trail[i]), then) {
            if try_then(opt, k, first, next, &skeleton[k + 2..], |_, _| true) {
                return true;
            }
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    use super::*;
    use crate::optimize::{OptimizeConfig, Quality};
    use crate::plan::{PLAN_FORMAT_VERSION, Plan};
    use crate::puzzle::GoalRegion;
    use crate::stop::Stop;
    use crate::task::Task;

    #[test]
    fn a_next_carry_whose_place_no_grasp_reaches_ends_in_the_square_around_it() {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("puzzles/free-cube.toml");
        let task = Task::new(crate::puzzle::load(&path).expect("loads").puzzle);
        let cfg = OptimizeConfig::default();
        let start = task.start();
        let none = Quality {
            carries: 0,
            length: 0.0,
        };
        let mut opt = Optimizer {
            task: &task,
            cfg: &cfg,
            rng: ChaCha8Rng::seed_from_u64(1),
            raw: none,
            best: Realised {
                steps: Vec::new(),
                states: vec![start.clone()],
            },
            quality: none,
            plan: Plan {
                format: PLAN_FORMAT_VERSION,
                puzzle: String::new(),
                segments: Vec::new(),
            },
            stop: Stop::never(),
            candidates: 0,
            stats: Default::default(),
            tried: Default::default(),
            spaces: Default::default(),
        };
        let cube = task.goal_object();
        // 0.1 m into the south wall: the cube cannot stand there at all.
        let z = Vec2::new(1.0, -1.95);
        let step = Step {
            object: cube,
            place: Place::At(z),
            grasp: None,
        };
        assert!(
            shortest_carries(&mut opt, &start, cube, Place::At(z), None)
                .carries
                .is_empty()
        );
        let found = next_carries(&mut opt, &start, step, None);
        assert!(!found.is_empty());
        let world = task.world();
        let side = NEXT_SQUARE * world.reach(cube);
        let square = GoalRegion {
            center: z.into(),
            size: [side, side],
            angle: 0.0,
        };
        for (pp, after) in found {
            let at = after.objects[cube];
            assert!(square.contains(at.into()), "{at:?}");
            assert!(crate::keyframes::object_fits(world, &after, cube, at));
            assert_eq!(pp.carry.last().copied(), Some(after.agent));
        }
        // A place that can be reached is taken as it is.
        let reachable = Vec2::new(0.5, -1.0);
        let exact = next_carries(
            &mut opt,
            &start,
            Step {
                place: Place::At(reachable),
                ..step
            },
            None,
        );
        assert!(!exact.is_empty());
        assert!(
            exact
                .iter()
                .all(|(_, after)| (after.objects[cube] - reachable).length() < 1e-9)
        );
    }
}
