//! `sub_solve` P~(x, (o, z)): the fixed skeleton pick o, place o at z. Keyframes first, then the
//! two paths: the agent to the grasp, and the agent with the object to the place.

use rand::Rng;

use crate::geometry::{Grasp, Mover, Vec2};
use crate::keyframes::{self, KeyframeStats, Place};
use crate::motion::{MotionConfig, MotionFailure, Spaces};
use crate::state::State;
use crate::stop::Stop;
use crate::task::Task;

/// Settings of `sub_solve`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SubSolveConfig {
    /// Random initialisations of the keyframe program.
    pub keyframe_attempts: usize,
    /// Distinct feasible grasps whose paths are tried.
    pub max_grasps: usize,
    pub motion: MotionConfig,
}

impl Default for SubSolveConfig {
    fn default() -> Self {
        Self {
            keyframe_attempts: 8,
            max_grasps: 4,
            motion: MotionConfig::default(),
        }
    }
}

/// One solved pick-and-place: the agent walks to the grasp, then carries the object.
#[derive(Debug, Clone, PartialEq)]
pub struct PickPlace {
    pub grasp: Grasp,
    /// Agent path from where it was to the pick position.
    pub approach: Vec<Vec2>,
    /// Agent path carrying the object from the pick to the place.
    pub carry: Vec<Vec2>,
}

/// Why a subproblem failed; later stages are the more informative.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum SubFailure {
    /// The object does not fit at the place at all.
    PlaceBlocked,
    /// No grasp and place pair satisfies the mode-switch constraints.
    NoFeasibleKeyframe,
    /// The agent has no path to a feasible grasp (where walks are planned first: to any of
    /// them; else: to any whose carry plans).
    NoPathToGrasp,
    /// A feasible grasp has no carry path to the place (where walks are planned first: any
    /// the agent reaches; else: any of them).
    NoCarryPath,
    /// The stop fired first: not a result about the subproblem, never recorded as one.
    Stopped,
}

impl std::fmt::Display for SubFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            SubFailure::PlaceBlocked => "the object does not fit at the place",
            SubFailure::NoFeasibleKeyframe => "no feasible grasp and place keyframes",
            SubFailure::NoPathToGrasp => "no path for the agent to a feasible grasp",
            SubFailure::NoCarryPath => "no path to carry the object to the place",
            SubFailure::Stopped => "stopped before it was decided",
        })
    }
}

/// What a sub_solve did, for statistics.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SubStats {
    pub keyframes: KeyframeStats,
    pub motion_queries: usize,
    /// Walks to a grasp and carries from one, planned and failed.
    pub walks: Tally,
    pub carries: Tally,
}

/// Queries planned and how many of them found no path.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Tally {
    pub planned: usize,
    pub failed: usize,
}

impl Tally {
    /// Counts one query; `ok` when it found a path.
    pub fn count(&mut self, ok: bool) {
        self.planned += 1;
        self.failed += usize::from(!ok);
    }

    /// The share that failed, with one failure and one success counted beforehand (one half
    /// before anything was planned).
    fn failure_rate(&self) -> f64 {
        (self.failed + 1) as f64 / (self.planned + 2) as f64
    }
}

impl SubStats {
    /// Whether a grasp's carry should be planned before the walk to it: where carries have
    /// failed more often than walks so far. Both must have a path, so the order changes only
    /// the work (the query planned second is skipped where the first fails), never the paths of
    /// a deterministic planner; the walk goes first while the two have failed alike. The
    /// search's walks fail more often (objects out of reach), the optimizer's carries on some
    /// scenes (steps re-realised from moved configurations).
    pub fn carry_first(&self) -> bool {
        self.carries.failure_rate() > self.walks.failure_rate()
    }
}

/// A subgoal g = (o, z) of the paper: put object `object` at `place`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Subgoal {
    /// The object's index in the puzzle.
    pub object: usize,
    /// Where it goes: a point z, or a region.
    pub place: Place,
    /// A grasp to try first (object center minus agent center, meters), as a Hum subgoal
    /// may record it; `None`: random initialisations only.
    pub grasp: Option<Vec2>,
}

/// Solves P~(state, g): pick `g.object`, place it at `g.place`. On success returns the
/// pick-place and the configuration it ends in; [`SubFailure::Stopped`] once `stop` fires.
pub fn sub_solve(
    task: &Task,
    state: &State,
    g: Subgoal,
    cfg: &SubSolveConfig,
    stop: &Stop,
    rng: &mut impl Rng,
    stats: &mut SubStats,
) -> Result<(PickPlace, State), SubFailure> {
    sub_solve_in(task, &Spaces::new(), state, g, cfg, stop, rng, stats)
}

/// [`sub_solve`] with the spaces of `task`'s world kept by the caller: several subproblems from
/// one configuration share the free agent's space, and those of one grasp its carry space.
#[allow(clippy::too_many_arguments)]
pub fn sub_solve_in<R: Rng>(
    task: &Task,
    spaces: &Spaces,
    state: &State,
    g: Subgoal,
    cfg: &SubSolveConfig,
    stop: &Stop,
    rng: &mut R,
    stats: &mut SubStats,
) -> Result<(PickPlace, State), SubFailure> {
    let world = task.world();
    let Subgoal {
        object,
        place,
        grasp,
    } = g;
    if let Place::At(z) = place
        && !keyframes::object_fits(world, state, object, z)
    {
        return Err(SubFailure::PlaceBlocked);
    }
    // The walk to each grasp and its carry, the one that has failed more often first (see
    // `SubStats::carry_first`); the failure reported is the furthest stage any grasp reached.
    let order = if stats.carry_first() {
        [Part::Carry, Part::Walk]
    } else {
        [Part::Walk, Part::Carry]
    };
    // Distinct grasps only (many initialisations converge to the same one), at most
    // `max_grasps`, each planned as soon as the keyframe program finds it: the initialisations
    // after the first grasp that plans are never solved. The grasps are tried in the order the
    // program finds them, after the given one.
    let mut distinct: Vec<keyframes::Keyframes> = Vec::new();
    let mut furthest = 0;
    let mut outcome = None;
    let mut try_grasp = |k: keyframes::Keyframes, rng: &mut R, stats: &mut SubStats| -> bool {
        if distinct.len() == cfg.max_grasps {
            return true;
        }
        let new = distinct.iter().all(|d| d.differs_from(&k));
        if !new {
            return false;
        }
        distinct.push(k);
        match plan_grasp(
            task, spaces, state, object, &k, order, cfg, stop, rng, stats,
        ) {
            Ok(done) => outcome = Some(Ok(done)),
            Err(None) => outcome = Some(Err(SubFailure::Stopped)),
            Err(Some(planned)) => furthest = furthest.max(planned),
        }
        outcome.is_some() || distinct.len() == cfg.max_grasps
    };
    let mut done = false;
    if let Some(offset) = grasp {
        let c = state.objects[object];
        let z0 = match place {
            Place::At(z) => z,
            _ => c,
        };
        if let Some(k) = keyframes::keyframes_from(world, state, object, place, c - offset, z0) {
            done = try_grasp(k, rng, stats);
        }
    }
    if !done {
        let attempts = cfg.keyframe_attempts;
        let counts = &mut *stats;
        let ks = keyframes::keyframes_each(world, state, object, place, attempts, stop, rng, {
            move |k, rng| try_grasp(k, rng, counts)
        });
        stats.keyframes.attempts += ks.attempts;
        stats.keyframes.feasible += ks.feasible;
    }
    if let Some(result) = outcome {
        return result;
    }
    if stop.stopped() {
        return Err(SubFailure::Stopped);
    }
    if distinct.is_empty() {
        return Err(SubFailure::NoFeasibleKeyframe);
    }
    // Nothing planned: the first part failed for every grasp; else the second for some.
    let failed = if furthest == 0 { order[0] } else { order[1] };
    Err(match failed {
        Part::Walk => SubFailure::NoPathToGrasp,
        Part::Carry => SubFailure::NoCarryPath,
    })
}

/// The two paths of a grasp: the walk to it and the carry from it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Part {
    Walk,
    Carry,
}

/// Plans grasp `k`'s walk from `state` and its carry, in `order`: the pick-place and the
/// configuration it ends in, or how many of the two parts planned before one failed (`None`
/// once `stop` fires).
#[allow(clippy::too_many_arguments)]
fn plan_grasp(
    task: &Task,
    spaces: &Spaces,
    state: &State,
    object: usize,
    k: &keyframes::Keyframes,
    order: [Part; 2],
    cfg: &SubSolveConfig,
    stop: &Stop,
    rng: &mut impl Rng,
    stats: &mut SubStats,
) -> Result<(PickPlace, State), Option<usize>> {
    let world = task.world();
    let (mut approach, mut carry) = (Vec::new(), Vec::new());
    for (planned, part) in order.into_iter().enumerate() {
        let (mover, from, to) = match part {
            Part::Walk => (Mover::Free, state.agent, k.pick),
            Part::Carry => (Mover::Carry(k.grasp), k.pick, k.place),
        };
        stats.motion_queries += 1;
        let found = spaces.plan(
            world,
            &state.objects,
            mover,
            from,
            to,
            &cfg.motion,
            stop,
            rng,
        );
        if found != Err(MotionFailure::Stopped) {
            let tally = match part {
                Part::Walk => &mut stats.walks,
                Part::Carry => &mut stats.carries,
            };
            tally.count(found.is_ok());
        }
        match found {
            Ok(p) if part == Part::Walk => approach = p,
            Ok(p) => carry = p,
            Err(MotionFailure::Stopped) => return Err(None),
            Err(_) => return Err(Some(planned)),
        }
    }
    let next = state.with_moved(object, k.object_at, k.place);
    Ok((
        PickPlace {
            grasp: k.grasp,
            approach,
            carry,
        },
        next,
    ))
}

/// The plan of a sequence of pick-places (each approach is a move, each carry a carry).
pub fn to_plan(puzzle: &crate::puzzle::Puzzle, steps: &[PickPlace]) -> crate::plan::Plan {
    use crate::plan::{Plan, Segment};
    let pts = |v: &[Vec2]| v.iter().map(|p| p.to_array()).collect::<Vec<_>>();
    let mut plan = Plan::new(puzzle.name.clone());
    for s in steps {
        plan.segments.push(Segment::Move {
            path: pts(&s.approach),
        });
        plan.segments.push(Segment::Carry {
            object: puzzle.objects[s.grasp.object].name.clone(),
            grasp: s.grasp.offset.to_array(),
            path: pts(&s.carry),
        });
    }
    plan
}
