//! `solve` P(x, g): an MBTS-style tree search over pick-place skeletons, the baseline of the
//! paper and the inner solver of the forward subproblem search.
//!
//! A skeleton is a sequence of objects to move: any objects first (each put anywhere free, the
//! goal object included, which is a regrasp), the goal object last (into the goal region). Skeletons are tried shortest first, each
//! under bounds of increasing cost, as in multi-bound tree search: each mode switch alone
//! (every object of the skeleton can be grasped, the goal object fits in the goal region), then
//! the keyframes of the whole skeleton jointly, then the paths.

use rand::Rng;

use crate::geometry::Vec2;
use crate::keyframes::{self, Place};
use crate::state::State;
use crate::stop::Stop;
use crate::subproblem::{PickPlace, SubFailure, SubSolveConfig, SubStats, Subgoal, sub_solve};
use crate::task::Task;

/// Settings of `solve`. The subproblems it solves take their own settings
/// ([`SubSolveConfig`]), which a search holds once for all its solvers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolveConfig {
    /// Longest skeleton, in pick-places (3: up to two other objects before the goal object).
    pub max_depth: usize,
    /// Random restarts per skeleton.
    pub attempts: usize,
}

impl Default for SolveConfig {
    fn default() -> Self {
        Self {
            max_depth: 3,
            attempts: 2,
        }
    }
}

/// Why `solve` found nothing: the deepest bound any skeleton reached.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum SolveFailure {
    /// Some mode switch of every skeleton is infeasible on its own.
    ModeSwitch,
    /// The keyframes of no skeleton are jointly feasible.
    Keyframes,
    /// Keyframes were found but the paths failed (the last reason).
    Path(SubFailure),
    /// The stop fired (the deadline passed, or the run was cancelled) before an answer.
    Stopped,
}

impl std::fmt::Display for SolveFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SolveFailure::ModeSwitch => {
                f.write_str("a mode switch is infeasible in every skeleton")
            }
            SolveFailure::Keyframes => f.write_str("no skeleton has jointly feasible keyframes"),
            SolveFailure::Path(r) => write!(f, "paths failed: {r}"),
            SolveFailure::Stopped => f.write_str("stopped (out of time or cancelled)"),
        }
    }
}

/// The skeletons over `n` objects with goal object `goal`, shortest first, up to `depth`
/// pick-places: any objects first (each put anywhere free; the goal object too, which is a
/// regrasp), the goal object last. No object is moved twice in a row, except the goal object,
/// whose last move is into the goal region.
pub fn skeletons(n: usize, goal: usize, depth: usize) -> Vec<Vec<usize>> {
    let mut out = vec![vec![goal]];
    let mut frontier: Vec<Vec<usize>> = vec![vec![]];
    for _ in 1..depth.max(1) {
        let mut next = Vec::new();
        for prefix in &frontier {
            for o in 0..n {
                if prefix.last() != Some(&o) {
                    let mut s = prefix.clone();
                    s.push(o);
                    next.push(s);
                }
            }
        }
        for s in &next {
            let mut full = s.clone();
            full.push(goal);
            out.push(full);
        }
        frontier = next;
    }
    out
}

/// `solve` on one task, with the settings of its subproblems.
pub struct Solver<'a> {
    pub task: &'a Task,
    pub sub: &'a SubSolveConfig,
}

impl Solver<'_> {
    /// Where the `k`-th move of a skeleton of `len` moves puts its object: the goal region for
    /// the last move, anywhere free before.
    fn place_for(&self, k: usize, len: usize) -> Place {
        if k + 1 == len {
            Place::InRegion(*self.task.goal())
        } else {
            Place::Anywhere(self.task.bounds())
        }
    }

    /// Bound 1: every object of the skeleton can be touched somewhere free, and the goal object
    /// fits in the goal region (ignoring the agent).
    fn mode_switches_alone(
        &self,
        state: &State,
        skeleton: &[usize],
        stop: &Stop,
        rng: &mut impl Rng,
    ) -> bool {
        let (world, goal, goal_object) =
            (self.task.world(), self.task.goal(), self.task.goal_object());
        let goal_fits =
            (0..16).any(|_| {
                let z = Vec2::new(
                    goal.center[0] + rng.random_range(-0.5..=0.5) * goal.size[0],
                    goal.center[1] + rng.random_range(-0.5..=0.5) * goal.size[1],
                );
                keyframes::object_fits(world, state, goal_object, z)
            }) || keyframes::object_fits(world, state, goal_object, Vec2::from(goal.center));
        goal_fits
            && skeleton.iter().all(|&o| {
                let here = Place::At(state.objects[o]);
                keyframes::first_keyframes(world, state, o, here, 4, stop, rng).is_some()
            })
    }

    /// Bound 2: keyframes for the whole skeleton, chained without paths.
    fn keyframes_jointly(
        &self,
        state: &State,
        skeleton: &[usize],
        stop: &Stop,
        rng: &mut impl Rng,
    ) -> bool {
        let mut s = state.clone();
        for (i, &o) in skeleton.iter().enumerate() {
            let place = self.place_for(i, skeleton.len());
            let first = keyframes::first_keyframes(self.task.world(), &s, o, place, 6, stop, rng);
            let Some(k) = first else { return false };
            s = s.with_moved(o, k.object_at, k.place);
        }
        true
    }

    /// Solves P(state, g): the pick-places of the first skeleton that passes all bounds, or why
    /// none did; [`SolveFailure::Stopped`] once `stop` fires, also inside a subproblem.
    pub fn solve(
        &self,
        state: &State,
        cfg: &SolveConfig,
        stop: &Stop,
        rng: &mut impl Rng,
        stats: &mut SubStats,
    ) -> Result<Vec<PickPlace>, SolveFailure> {
        self.solve_moving(state, cfg, None, stop, rng, stats)
    }

    /// [`Solver::solve`] over the skeletons that move only objects of `moving` (all objects
    /// when `None`; the goal object is always moved).
    pub fn solve_moving(
        &self,
        state: &State,
        cfg: &SolveConfig,
        moving: Option<&[usize]>,
        stop: &Stop,
        rng: &mut impl Rng,
        stats: &mut SubStats,
    ) -> Result<Vec<PickPlace>, SolveFailure> {
        let mut deepest = SolveFailure::ModeSwitch;
        let goal = self.task.goal_object();
        let allowed =
            |s: &Vec<usize>| moving.is_none_or(|m| s.iter().all(|o| *o == goal || m.contains(o)));
        let all = skeletons(state.objects.len(), goal, cfg.max_depth);
        for skeleton in all.into_iter().filter(allowed) {
            if stop.stopped() {
                return Err(SolveFailure::Stopped);
            }
            if !self.mode_switches_alone(state, &skeleton, stop, rng) {
                continue;
            }
            deepest = deepest.max(SolveFailure::Keyframes);
            for _ in 0..cfg.attempts {
                if stop.stopped() {
                    return Err(SolveFailure::Stopped);
                }
                if !self.keyframes_jointly(state, &skeleton, stop, rng) {
                    continue;
                }
                let mut s = state.clone();
                let mut steps = Vec::new();
                let mut failed = None;
                for (i, &o) in skeleton.iter().enumerate() {
                    let g = Subgoal {
                        object: o,
                        place: self.place_for(i, skeleton.len()),
                        grasp: None,
                    };
                    match sub_solve(self.task, &s, g, self.sub, stop, rng, stats) {
                        Ok((step, next)) => {
                            steps.push(step);
                            s = next;
                        }
                        Err(SubFailure::Stopped) => return Err(SolveFailure::Stopped),
                        Err(r) => {
                            failed = Some(r);
                            break;
                        }
                    }
                }
                match failed {
                    None => return Ok(steps),
                    Some(r) => {
                        deepest = match deepest {
                            SolveFailure::Path(old) => SolveFailure::Path(old.max(r)),
                            _ => SolveFailure::Path(r),
                        }
                    }
                }
            }
        }
        Err(deepest)
    }
}
