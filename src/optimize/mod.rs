//! The plan optimizer: fewer pick-places and a shorter path for a plan the search found, keeping
//! it valid at every step.
//!
//! The search stops at its first plan, which may carry an object and put it back, inch an
//! object along a corridor in many regrasps, or move obstacles that nothing needed moved. The
//! optimizer reads the plan as its skeleton (which object ends where, [`skeleton`]) and edits
//! the skeleton, realising every candidate as motions again and accepting it only if the
//! independent validator accepts the whole plan and it is better ([`Quality::improves_on`]):
//!
//! 1. **remove** a carry (no-op carries first, those that leave their object where it was):
//!    the later carries are re-planned from the configuration without it, each with its grasp
//!    where that still works and with any grasp to the same place otherwise;
//! 2. **merge** a run of consecutive carries of one object into one carry, longest run first
//!    (a chain of regrasps becomes as few as plan; a run that sets an object aside may end
//!    anywhere near where it did), or a carry with a later carry of the same
//!    object (the first carry takes the object where the later one put it, or the carries
//!    between come first and the later one takes the object from where it stood); and **split**
//!    three consecutive carries of one object into two: the first takes the object to a place
//!    it passes on the other two, one carry with any grasp takes it on from there;
//! 3. **place**: cut a carry short, for a carry whose object is carried again later: the object
//!    is put down at a point it passes on the carry (denser near the carry's start), the carry
//!    after it is planned again, both with the grasps of shortest straight-line bound, and the
//!    rest realised as before. Where a carry ends decides where the agent stands and so which
//!    way it can walk to the next grasp: in O-Room, a cube put down a few centimetres out of its
//!    corner lets the agent step round it instead of walking round the ring; and **relocate**
//!    a carry whose next walk, or its own, is a detour: the object is put down in squares
//!    around its place (found by the keyframe program, thin windows included), so that it no
//!    longer closes the short way ([`relocate`]);
//! 4. **regrasp**: choose, for every carry, the grasp (and for the goal object's last carry,
//!    the place in the goal region) that makes the approach, the carry and the next approach
//!    shortest. Changing one carry's grasp changes only where the agent stands after it, so
//!    the three paths are all it affects.
//!
//! The first three passes repeat until a round changes nothing, at most
//! [`OptimizeConfig::rounds`] times, or until the deadline. Then the **nudge** pass: a carry
//! whose walk is a detour and whose object the next carry moves again becomes a small move to
//! an extreme place near the object, from a grasp reached directly, and one carry for the two
//! ([`nudge`]); after a nudge is taken the passes run again (at most twice as many rounds in
//! all); where no nudge is taken, likewise the split through extreme places ([`split`]), and
//! where that takes nothing either, the goal object's runs merged into one carry that ends near
//! where they did, and last a carry dropped while another run of carries goes elsewhere in one
//! carry, where that object stood in the way of the plan without the carry ([`make_way`]).
//! The fourth pass runs once, in plan order. Paths are planned by the same
//! motion planner as the search's ([`crate::motion`]). One seeded RNG drives the keyframe
//! program: the same plan and seed give the same result. The result is never worse than the
//! input: pick-places never increase, and the length never exceeds the input's.

mod free_places;
pub mod make_way;
pub mod nudge;
mod passes;
pub mod relocate;
pub mod skeleton;
pub mod split;

use std::time::{Duration, Instant};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::motion::Spaces;
use crate::plan::{Plan, validate};
use crate::state::State;
use crate::stop::Stop;
use crate::subproblem::{PickPlace, SubSolveConfig, SubStats, to_plan};
use crate::task::Task;
use skeleton::Realised;

/// Settings of the optimizer.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OptimizeConfig {
    /// How carries are re-planned: the keyframe attempts, grasps tried and motion planner.
    pub sub: SubSolveConfig,
    /// Keyframe initialisations per carry (and per kind of place) in the regrasp pass.
    pub regrasp_attempts: usize,
    /// Grasps per carry whose paths the regrasp pass plans at most, those with the shortest
    /// straight-line bound first: motion queries are most of the optimizer's time.
    pub regrasp_candidates: usize,
    /// Rounds of the remove and merge passes at most (the regrasp pass runs once, after).
    pub rounds: usize,
    /// Whether the place pass also relocates carries followed by a detour ([`relocate`]).
    pub relocate: bool,
    /// Whether settled plans get the nudge pass ([`nudge`]).
    pub nudge: bool,
    /// Whether settled plans get the split through extreme places ([`split`]).
    pub split_free: bool,
    /// Whether settled plans get runs of the goal object's carries merged into one carry that
    /// ends near where they did (the merge pass's `merge_near`).
    pub merge_near: bool,
    /// Whether settled plans get the make-way pass ([`make_way`]): a carry dropped while
    /// another run of carries becomes one carry to a new place.
    pub make_way: bool,
}

impl OptimizeConfig {
    /// The optimizer's settings re-planning carries as `sub` does, with the lattice's
    /// expansions per query capped at [`OPTIMIZE_EXPANSIONS`].
    pub fn with_sub(mut sub: SubSolveConfig) -> Self {
        sub.motion.lattice.max_expansions =
            sub.motion.lattice.max_expansions.min(OPTIMIZE_EXPANSIONS);
        Self {
            sub,
            regrasp_attempts: 8,
            regrasp_candidates: 6,
            rounds: 4,
            relocate: true,
            nudge: true,
            split_free: true,
            merge_near: true,
            make_way: true,
        }
    }
}

impl Default for OptimizeConfig {
    fn default() -> Self {
        Self::with_sub(SubSolveConfig::default())
    }
}

/// How good a plan is: pick-places first, then the agent's path length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quality {
    /// Pick-place actions.
    pub carries: usize,
    /// Total agent path, meters.
    pub length: f64,
}

/// Lattice expansions per motion query of the optimizer. A query that fails only means a
/// candidate is not taken, never that the plan gets worse, so the optimizer gives up on a query
/// much sooner than the search does (whose failures prune whole branches).
pub const OPTIMIZE_EXPANSIONS: usize = 20_000;

/// Lengths closer than this (meters) count as equal.
const LENGTH_EPS: f64 = 1e-6;
/// Room (meters) left to a length bound for the rounding of the sums it is compared with.
const BOUND_SLACK: f64 = 1e-9;

impl Quality {
    /// The quality of `plan`.
    pub fn of(plan: &Plan) -> Quality {
        Quality {
            carries: plan.carries(),
            length: plan.length(),
        }
    }

    /// Whether `self` may replace `current` in an optimization that started at `raw`: no more
    /// pick-places than `current`, no longer than `raw`, and fewer pick-places than `current`
    /// or, as many, shorter.
    pub fn improves_on(&self, current: &Quality, raw: &Quality) -> bool {
        self.carries <= current.carries
            && self.length <= raw.length + LENGTH_EPS
            && (self.carries < current.carries || self.length < current.length - LENGTH_EPS)
    }
}

/// What the optimizer did.
#[derive(Debug, Clone, PartialEq)]
pub struct Optimized {
    /// The optimized plan; it has passed the validator.
    pub plan: Plan,
    /// The input's quality.
    pub raw: Quality,
    /// The result's quality.
    pub optimized: Quality,
    /// Changes accepted, by pass: remove, merge (and split), place, regrasp.
    pub accepted: [usize; 4],
    /// Candidates realised and validated.
    pub candidates: usize,
    /// Whether the deadline cut the passes short.
    pub cut_short: bool,
    /// Wall-clock time spent.
    pub time: Duration,
    pub stats: SubStats,
}

/// The work of one optimization: the task, the best plan so far and the budget.
struct Optimizer<'a> {
    task: &'a Task,
    cfg: &'a OptimizeConfig,
    rng: ChaCha8Rng,
    raw: Quality,
    best: Realised,
    quality: Quality,
    plan: Plan,
    /// The deadline, polled also inside the optimizer's queries.
    stop: Stop,
    candidates: usize,
    stats: SubStats,
    /// Fingerprints of the carries and runs the relocate, nudge, split and merge-near passes
    /// have tried without success (each pass salts its own): a later round skips them while
    /// what they start from is unchanged.
    tried: std::collections::HashSet<u64>,
    /// The spaces of the configurations the candidates pass through, shared by all of them.
    spaces: Spaces,
}

impl Optimizer<'_> {
    fn late(&self) -> bool {
        self.stop.stopped()
    }

    /// Realises `steps` after the best plan's first `k` carries and offers the result; returns
    /// whether it was taken.
    fn try_after(&mut self, k: usize, steps: &[skeleton::Step]) -> bool {
        self.try_after_from(self.best.prefix(k), steps)
    }

    /// Realises `steps` after `prefix` (a realisation from the start) and offers the result;
    /// returns whether it was taken.
    fn try_after_from(&mut self, prefix: Realised, steps: &[skeleton::Step]) -> bool {
        if !self.may_improve(&prefix, steps) {
            return false;
        }
        let candidate = skeleton::realise(
            self.task,
            &self.spaces,
            prefix,
            steps,
            &self.cfg.sub,
            &self.stop,
            &mut self.rng,
            &mut self.stats,
        );
        candidate.is_some_and(|c| self.offer(c))
    }

    /// The best plan's skeleton, with the goal object's last carry free to end anywhere in the
    /// goal region.
    fn open_skeleton(&self) -> Vec<skeleton::Step> {
        let mut steps = self.best.skeleton();
        if let Some(last) = steps.last_mut()
            && last.object == self.task.goal_object()
        {
            last.place = crate::keyframes::Place::InRegion(*self.task.goal());
        }
        steps
    }

    /// Replaces carries `k` and `k + 1` of the best plan by `first` and `second` (each a carry
    /// and the configuration it ends in), realises `rest` after them and offers the result;
    /// returns whether it was taken.
    fn try_pair(
        &mut self,
        k: usize,
        first: (PickPlace, State),
        second: (PickPlace, State),
        rest: &[skeleton::Step],
    ) -> bool {
        let mut prefix = self.best.prefix(k);
        prefix.steps.extend([first.0, second.0]);
        prefix.states.extend([first.1, second.1]);
        self.try_after_from(prefix, rest)
    }

    /// Whether `steps` realised after `prefix` could be taken at all: with no more carries than
    /// the best plan, and, with as many, a lower bound on its length
    /// ([`skeleton::length_bound`]) below the best plan's. A candidate that cannot is not
    /// realised: its motion queries would be spent on a plan [`Self::offer`] refuses.
    fn may_improve(&self, prefix: &Realised, steps: &[skeleton::Step]) -> bool {
        let Some(from) = prefix.states.last() else {
            return true;
        };
        self.can_beat(prefix.steps.len(), skeleton::length_of(prefix), from, steps)
    }

    /// Whether a plan of `carries` carries that walked `walked` meters to reach `from`, then
    /// `steps` from there, could be taken: [`Self::may_improve`] before any of it is planned.
    fn can_beat(
        &self,
        carries: usize,
        walked: f64,
        from: &State,
        steps: &[skeleton::Step],
    ) -> bool {
        let total = carries + steps.len();
        if total != self.quality.carries {
            return total < self.quality.carries;
        }
        let bound = walked + skeleton::length_bound(self.task, from, steps);
        bound < self.quality.length - LENGTH_EPS + BOUND_SLACK
    }

    /// The length, meters, of the best plan's first `k` carries and the walks to them.
    fn walked_before(&self, k: usize) -> f64 {
        self.best.steps[..k].iter().map(skeleton::walked).sum()
    }

    /// Validates a candidate and takes it if it is better; returns whether it was taken.
    fn offer(&mut self, candidate: Realised) -> bool {
        self.candidates += 1;
        let plan = to_plan(self.task.puzzle(), &candidate.steps);
        let Ok(summary) = validate(self.task.puzzle(), &plan) else {
            return false;
        };
        let q = Quality {
            carries: summary.carries,
            length: summary.length,
        };
        if !q.improves_on(&self.quality, &self.raw) {
            return false;
        }
        self.best = candidate;
        self.quality = q;
        self.plan = plan;
        true
    }
}

/// Optimizes `plan`, a valid plan of `task`'s puzzle from its start (see the module docs).
/// Stops early at `deadline`, with the best plan so far. A plan the optimizer cannot read as
/// pick-places (it names an unknown object, or fails the validator) is returned unchanged.
pub fn optimize(
    task: &Task,
    plan: &Plan,
    cfg: &OptimizeConfig,
    seed: u64,
    deadline: Option<Instant>,
) -> Optimized {
    optimize_until(task, plan, cfg, seed, &Stop::at(deadline))
}

/// [`optimize`] until `stop` fires (a deadline, a cancel, or held while its gate is paused).
pub fn optimize_until(
    task: &Task,
    plan: &Plan,
    cfg: &OptimizeConfig,
    seed: u64,
    stop: &Stop,
) -> Optimized {
    let t0 = Instant::now();
    let raw = Quality::of(plan);
    let start = task.start();
    let unchanged = |time| Optimized {
        plan: plan.clone(),
        raw,
        optimized: raw,
        accepted: [0; 4],
        candidates: 0,
        cut_short: false,
        time,
        stats: SubStats::default(),
    };
    if validate(task.puzzle(), plan).is_err() {
        return unchanged(t0.elapsed());
    }
    let Some(best) = skeleton::from_plan(task, &start, plan) else {
        return unchanged(t0.elapsed());
    };
    let mut opt = Optimizer {
        task,
        cfg,
        rng: ChaCha8Rng::seed_from_u64(crate::seed::mix(seed ^ 0x6f70_7469_6d69_7a65)),
        raw,
        best,
        quality: raw,
        plan: plan.clone(),
        stop: stop.clone(),
        candidates: 0,
        stats: SubStats::default(),
        tried: Default::default(),
        spaces: Spaces::new(),
    };
    let mut accepted = [0usize; 4];
    let mut rounds = 0;
    loop {
        let removed = passes::remove(&mut opt);
        let merged = passes::merge(&mut opt) + split::split(&mut opt);
        let mut placed = passes::place(&mut opt);
        if cfg.relocate {
            placed += relocate::relocate(&mut opt);
        }
        accepted[0] += removed;
        accepted[1] += merged;
        accepted[2] += placed;
        rounds += 1;
        if opt.late() {
            break;
        }
        if removed + merged + placed > 0 && rounds < cfg.rounds {
            continue;
        }
        // Settled (or out of rounds): nudges change the plan's skeleton more than the passes
        // above, so they come only now, and the passes run again after one is taken.
        let more = rounds < 2 * cfg.rounds;
        let nudged = if cfg.nudge && more {
            nudge::nudge(&mut opt)
        } else {
            0
        };
        accepted[2] += nudged;
        // Then runs of regrasps through the extreme places of their free sets, or merged into
        // one carry that ends near where they did, which likewise take the plan's course away
        // from what the passes above would still find.
        let split = if cfg.split_free && nudged == 0 && more && !opt.late() {
            split::split_by_free_places(&mut opt)
        } else {
            0
        };
        let near = if cfg.merge_near && nudged + split == 0 && more && !opt.late() {
            passes::merge_near(&mut opt)
        } else {
            0
        };
        accepted[1] += split + near;
        // Last, carries dropped by setting another object aside elsewhere.
        let made_way = if cfg.make_way && nudged + split + near == 0 && more && !opt.late() {
            make_way::make_way(&mut opt)
        } else {
            0
        };
        accepted[0] += made_way;
        if nudged + split + near + made_way == 0 || opt.late() {
            break;
        }
    }
    // One sweep suffices: a carry's grasp is chosen after the one before it has settled where
    // the agent stands.
    accepted[3] = passes::regrasp(&mut opt);
    Optimized {
        cut_short: opt.late(),
        plan: opt.plan,
        raw,
        optimized: opt.quality,
        accepted,
        candidates: opt.candidates,
        time: t0.elapsed(),
        stats: opt.stats,
    }
}

/// Optimizes the plan a search found, with the search's own keyframe and motion settings and
/// a seed derived from the search's: what `subgoal solve`, the bench, the editor and the
/// Python package do after a search is solved. It stops at `deadline` or when the search's
/// own stop is cancelled, and holds while the search's pause gate is paused.
pub fn optimize_found(
    search: &crate::search::ForwardSearch,
    plan: &Plan,
    seed: u64,
    deadline: Option<Instant>,
) -> Optimized {
    let cfg = OptimizeConfig::with_sub(search.config().sub);
    let stop = search.stop().with_deadline(deadline);
    optimize_until(search.task(), plan, &cfg, seed, &stop)
}
