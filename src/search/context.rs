//! The immutable half of a forward search: the task and the configuration. Everything here
//! reads them and takes the search's mutable parts (its RNG, its counters) as arguments, so
//! that the borrows of a step are disjoint.

use std::sync::Arc;
use std::time::Instant;

use rand::Rng;
use rand::seq::SliceRandom;

use super::config::{Method, SearchConfig};
use super::events::Proposal;
use super::{Counts, NUDGE_STEPS, OBSTACLE_NUDGE_STEPS};
use crate::geometry::{Mover, Vec2};
use crate::lgp::Solver;
use crate::motion::{CSpace, Space, deterministic_path};
use crate::state::State;
use crate::stop::Stop;
use crate::subgoals;
use crate::task::Task;

/// What a search never changes.
pub(super) struct Context {
    pub task: Task,
    pub cfg: SearchConfig,
}

impl Context {
    /// `solve` P(x, g) on this task with this search's subproblem settings.
    pub fn solver(&self) -> Solver<'_> {
        Solver {
            task: &self.task,
            sub: &self.cfg.sub,
        }
    }

    /// `reachable(x, o)`: a path for the agent to the object (the object itself left out of the
    /// obstacles) within the step budget, by the exact planner when it is the configured one,
    /// else the lattice; `false` also when `stop` fires.
    pub fn reachable(&self, x: &State, o: usize, stop: &Stop) -> bool {
        let world = self.task.world();
        let cs = Space::new(CSpace::ignoring(world, &x.objects, Mover::Free, Some(o)));
        let c = x.objects[o];
        // The object's center, or the nearest free point around it when the agent does not fit
        // there (an object in a tight corner).
        let reach = world.reach(o);
        let target = std::iter::once(c)
            .chain(
                (1..=4)
                    .flat_map(|ring| (0..16).map(move |k| (ring, k)))
                    .map(|(ring, k)| {
                        let a = k as f64 * std::f64::consts::TAU / 16.0;
                        c + Vec2::new(a.cos(), a.sin()) * reach * ring as f64 / 4.0
                    }),
            )
            .find(|p| cs.is_free(*p));
        let Some(target) = target else { return false };
        if !cs.is_free(x.agent) {
            return false;
        }
        let mut cfg = self.cfg.sub.motion;
        cfg.exact.max_expansions = self.cfg.reach_budget;
        cfg.lattice.max_expansions = self.cfg.reach_budget;
        deterministic_path(&cs, Mover::Free, x.agent, target, &cfg, stop).is_ok()
    }

    /// `propose_subgoals(x, o)`: the raw candidates of the configured method, and the kept ones
    /// (filtered, a random subset, the object's nudges, the trivial subgoal last).
    /// For Hum, the candidates are the Hum subgoals from index `hum_next` on (see
    /// [`subgoals::human_candidates`]).
    /// The time spent on raw candidates is added to `counts.subgoal_time`. Once `stop` fires
    /// the proposal is incomplete and must not be used (the caller asks the stop).
    pub fn propose(
        &self,
        x: &State,
        o: usize,
        hum_next: usize,
        stop: &Stop,
        rng: &mut impl Rng,
        counts: &mut Counts,
    ) -> Proposal {
        let (task, cfg) = (&self.task, &self.cfg);
        let t0 = Instant::now();
        let mut density = None;
        let raw = match cfg.method {
            Method::Rnd | Method::Mbts => {
                subgoals::random_candidates(task, x, o, cfg.candidates, rng)
            }
            Method::Btl => {
                let d = subgoals::paths_density(task, x, o, cfg.btl_cell, 0.2, stop);
                let raw = d.sample(cfg.candidates, rng);
                density = Some(Arc::new(d));
                raw
            }
            Method::Hum => subgoals::human_candidates(task, o, hum_next),
        };
        counts.subgoal_time += t0.elapsed();
        let mut kept = if cfg.filter {
            subgoals::filter(task, x, o, &raw, cfg.subset)
        } else {
            raw.clone()
        };
        kept.shuffle(rng);
        kept.truncate(cfg.subset);
        let here = x.objects[o];
        let first = kept.len();
        if cfg.nudges && cfg.method != Method::Hum {
            kept.extend(nudges(task, o, here));
        }
        let make_way = if o == task.goal_object() {
            first..first
        } else {
            first..kept.len()
        };
        kept.push(here);
        Proposal {
            object: o,
            raw,
            kept,
            make_way,
            density,
        }
    }
}

/// The nudge subgoals of object `o` at `here`: small moves along the object's own axes (its
/// `angle`, so that a rotated slot or pocket is entered straight). The goal object gets the
/// whole grid `NUDGE_STEPS x NUDGE_STEPS` (48 moves): some passages are passed only by inching
/// it along. Every other object gets the moves along one axis at a time
/// (`OBSTACLE_NUDGE_STEPS` on each, 12 moves): an obstacle that only has to make way, pushed a
/// few centimeters into a pocket or out of a door, where random places almost never land in
/// the thin set of places that fit. Their configurations are kept only when they make way
/// (an object the agent could not reach becomes reachable); else, in clutter, every obstacle's
/// dozen small moves would each add a configuration that changes nothing.
fn nudges(task: &Task, o: usize, here: Vec2) -> Vec<Vec2> {
    let angle = task.puzzle().objects[o].shape.angle;
    let (s, c) = angle.sin_cos();
    let frame = |dx: f64, dy: f64| here + Vec2::new(c * dx - s * dy, s * dx + c * dy);
    if o == task.goal_object() {
        NUDGE_STEPS
            .iter()
            .flat_map(|&dx| NUDGE_STEPS.iter().map(move |&dy| (dx, dy)))
            .filter(|&(dx, dy)| dx != 0.0 || dy != 0.0)
            .map(|(dx, dy)| frame(dx, dy))
            .collect()
    } else {
        OBSTACLE_NUDGE_STEPS
            .iter()
            .flat_map(|&d| [frame(d, 0.0), frame(0.0, d)])
            .collect()
    }
}
