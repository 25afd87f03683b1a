//! Anytime improvement: after the first plan, keep looking for plans with fewer pick-places, then
//! a shorter agent path, until a budget runs out.
//!
//! The search stops at its first plan and the optimizer ([`crate::optimize`]) only edits that
//! plan's skeleton: a plan that carries the goal object around a ring the long way stays long.
//! The [`Improver`] runs rounds after it, each looking elsewhere:
//!
//! - round 1, then rounds 3, 6, 12, ... rounds apart (the gap doubling after each that finds
//!   nothing better, back to 3 after a plan with fewer pick-places), while the best plan has more
//!   than one pick-place: the skeleton search of the baseline ([`crate::lgp`]) from x0, bounded to skeletons of fewer
//!   pick-places than the best plan's (at most [`SKELETON_DEPTH`]) over the objects the best plan
//!   moves: a plan it finds has fewer;
//! - the other rounds: Alg. 1 again from x0 with the same settings and a seed of the round's own
//!   (a random restart: the first plan of a randomised search is one sample of many).
//!
//! Every plan a round finds is optimized and validated, and taken if it improves on the best
//! ([`Quality`]: fewer pick-places, or as many and shorter); each one taken is reported as a
//! [`SearchEvent::Improved`].
//!
//! **Reproducibility.** Round `r` depends only on the puzzle, the settings, the seed, `r` and the
//! rounds before it. A round that the deadline cuts short (its search, or its optimizer) is
//! thrown away whole and not counted, so the result is a function of the seed and the number of
//! rounds completed, which [`Improver::rounds`] reports; a round limit
//! ([`Improver::run`]'s `max_rounds`) makes it independent of the machine's speed.

use std::time::Instant;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::lgp::{SolveConfig, Solver};
use crate::optimize::{OptimizeConfig, Quality, optimize_until};
use crate::plan::{Plan, validate};
use crate::puzzle::Puzzle;
use crate::search::{ForwardSearch, ImproveSource, Improvement, SearchConfig, SearchEvent, Status};
use crate::stop::Stop;
use crate::subproblem::{SubStats, to_plan};
use crate::task::Task;

/// Longest skeleton a bounded skeleton round tries, in pick-places: the skeletons grow as the
/// number of objects to this power, and longer ones are found faster by a restart.
pub const SKELETON_DEPTH: usize = 4;
/// Rounds between bounded skeleton rounds at first (and after each plan with fewer pick-places).
pub const SKELETON_GAP: usize = 3;
/// Random keyframe restarts per skeleton in a bounded skeleton round.
pub const SKELETON_ATTEMPTS: usize = 4;

/// Shortening, meters, below which a plan with as many pick-places is not taken as better.
pub const MIN_GAIN: f64 = 1e-3;

/// The anytime improvement of one solved puzzle (see the module docs).
pub struct Improver {
    puzzle: Puzzle,
    task: Task,
    cfg: SearchConfig,
    seed: u64,
    best: Plan,
    quality: Quality,
    rounds: usize,
    improvements: usize,
    /// The round of the next bounded skeleton round, and the gap after it if it fails.
    next_skeleton: usize,
    skeleton_gap: usize,
    /// The cancel flag and pause gate every round polls (its deadline unused).
    stop: Stop,
}

/// What one round produced: a validated, optimized plan and where it came from.
struct Found {
    plan: Plan,
    source: ImproveSource,
}

impl Improver {
    /// Improvement of `first`, a valid plan of `puzzle` (the search's plan, optimized or not),
    /// with the search's settings and seed.
    pub fn new(puzzle: Puzzle, cfg: SearchConfig, seed: u64, first: Plan) -> Self {
        let quality = Quality::of(&first);
        Self {
            task: Task::new(puzzle.clone()),
            puzzle,
            cfg,
            seed,
            best: first,
            quality,
            rounds: 0,
            improvements: 0,
            next_skeleton: 1,
            skeleton_gap: SKELETON_GAP,
            stop: Stop::never(),
        }
    }

    /// Rounds also stop when `stop` is cancelled, and hold while its gate is paused; its
    /// deadline is replaced by each round's.
    pub fn set_stop(&mut self, stop: Stop) {
        self.stop = stop;
    }

    /// The best plan so far; it has passed the validator.
    pub fn best(&self) -> &Plan {
        &self.best
    }

    /// The best plan's quality.
    pub fn quality(&self) -> Quality {
        self.quality
    }

    /// Rounds completed (those cut short by a deadline are not counted).
    pub fn rounds(&self) -> usize {
        self.rounds
    }

    /// Rounds that found a better plan.
    pub fn improvements(&self) -> usize {
        self.improvements
    }

    /// The seed of round `r`'s restart, unrelated to the search's and to other rounds'.
    pub fn round_seed(&self, r: usize) -> u64 {
        crate::seed::mix(self.seed ^ crate::seed::mix(0x696d_7072_6f76_6500 ^ r as u64))
    }

    /// Whether round `r` is a bounded skeleton round, and its bound.
    fn skeleton_bound(&self, r: usize) -> Option<usize> {
        let depth = self.quality.carries.saturating_sub(1).min(SKELETON_DEPTH);
        (r == self.next_skeleton && depth >= 1).then_some(depth)
    }

    /// After round `r`: when the next bounded skeleton round comes. A skeleton round that
    /// found nothing better doubles the gap (the same bound rarely succeeds later); fewer
    /// pick-places (a new bound) bring the next one at once.
    fn schedule(&mut self, r: usize, skeleton: bool, fewer: bool) {
        if fewer {
            self.skeleton_gap = SKELETON_GAP;
            self.next_skeleton = r + 1;
        } else if skeleton {
            self.skeleton_gap *= 2;
            self.next_skeleton = r + self.skeleton_gap;
        } else if self.next_skeleton <= r {
            self.next_skeleton = r + 1;
        }
    }

    /// Runs one round; returns its events (an [`SearchEvent::Improved`] if it found a better
    /// plan). A round that `deadline` cuts short returns nothing and is not counted.
    pub fn step(&mut self, deadline: Option<Instant>) -> Vec<SearchEvent> {
        let r = self.rounds + 1;
        let seed = self.round_seed(r);
        let bound = self.skeleton_bound(r);
        let found = match bound {
            Some(max_depth) => self.skeleton_round(max_depth, seed, deadline),
            None => self.restart_round(seed, deadline),
        };
        let Ok(found) = found else {
            return Vec::new();
        };
        self.rounds = r;
        let summary = found
            .as_ref()
            .and_then(|f| validate(&self.puzzle, &f.plan).ok());
        let fewer = summary
            .as_ref()
            .is_some_and(|s| s.carries < self.quality.carries);
        self.schedule(r, bound.is_some(), fewer);
        let (Some(found), Some(summary)) = (found, summary) else {
            return Vec::new();
        };
        let q = Quality {
            carries: summary.carries,
            length: summary.length,
        };
        // Fewer pick-places, or as many and shorter by at least MIN_GAIN.
        let better = q.carries < self.quality.carries
            || (q.carries == self.quality.carries && q.length < self.quality.length - MIN_GAIN);
        if !better {
            return Vec::new();
        }
        self.best = found.plan.clone();
        self.quality = q;
        self.improvements += 1;
        vec![SearchEvent::Improved(Improvement {
            round: r,
            source: found.source,
            carries: q.carries,
            length: q.length,
            plan: found.plan,
        })]
    }

    /// Rounds until `deadline` or `max_rounds` rounds completed; calls `on_event` for every
    /// event. `stop` is polled between rounds (an interrupt).
    pub fn run(
        &mut self,
        deadline: Option<Instant>,
        max_rounds: Option<usize>,
        stop: impl Fn() -> bool,
        mut on_event: impl FnMut(&SearchEvent),
    ) {
        let late = || deadline.is_some_and(|d| Instant::now() >= d);
        while !late() && !stop() && max_rounds.is_none_or(|m| self.rounds < m) {
            for e in self.step(deadline) {
                on_event(&e);
            }
        }
    }

    /// Optimizes a round's plan; `Err` if the deadline cut the optimizer short.
    fn optimized(&mut self, plan: &Plan, seed: u64, deadline: Option<Instant>) -> Result<Plan, ()> {
        let cfg = OptimizeConfig::with_sub(self.cfg.sub);
        let o = optimize_until(
            &self.task,
            plan,
            &cfg,
            seed,
            &self.stop.with_deadline(deadline),
        );
        if o.cut_short { Err(()) } else { Ok(o.plan) }
    }

    /// Alg. 1 from x0 with `seed`, then the optimizer. `Err` when cut short, `Ok(None)` when the
    /// search ended without a plan.
    fn restart_round(&mut self, seed: u64, deadline: Option<Instant>) -> Result<Option<Found>, ()> {
        let mut search = ForwardSearch::new(self.puzzle.clone(), self.cfg.clone(), seed);
        search.set_stop(self.stop.clone());
        let status = search.run(deadline, |_| {}).clone();
        match status {
            Status::Solved(plan) => Ok(Some(Found {
                plan: self.optimized(&plan, seed, deadline)?,
                source: ImproveSource::Restart { seed },
            })),
            Status::Exhausted | Status::Capped => Ok(None),
            Status::Running => Err(()),
        }
    }

    /// The skeleton search from x0 over skeletons of at most `max_depth` pick-places, then the
    /// optimizer.
    fn skeleton_round(
        &mut self,
        max_depth: usize,
        seed: u64,
        deadline: Option<Instant>,
    ) -> Result<Option<Found>, ()> {
        let solver = Solver {
            task: &self.task,
            sub: &self.cfg.sub,
        };
        let cfg = SolveConfig {
            max_depth,
            attempts: SKELETON_ATTEMPTS,
        };
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut stats = SubStats::default();
        // Only the objects the best plan moves: the others were not needed.
        let moving = self.best.moved_objects(&self.puzzle);
        let start = self.task.start();
        let stop = self.stop.with_deadline(deadline);
        let solved = solver.solve_moving(&start, &cfg, Some(&moving), &stop, &mut rng, &mut stats);
        match solved {
            Ok(steps) => {
                let plan = to_plan(&self.puzzle, &steps);
                Ok(Some(Found {
                    plan: self.optimized(&plan, seed, deadline)?,
                    source: ImproveSource::Skeleton { max_depth },
                }))
            }
            Err(_) if stop.stopped() => Err(()),
            Err(_) => Ok(None),
        }
    }
}
