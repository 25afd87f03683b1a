//! A plan as its skeleton: the sequence of places (which object ends where), and the
//! realisation of a skeleton as motions again.
//!
//! A skeleton fixes what every carry achieves, not how: the configurations between carries
//! follow from it (object `o` at `place`, the agent where the carry ended), and so a skeleton
//! step can be realised with the grasp it had, or with any other grasp that reaches the same
//! place, without changing what later steps see, except where the agent stands.

use rand::Rng;

use crate::geometry::{Grasp, Mover, Vec2};
use crate::keyframes::{self, Place};
use crate::motion::{self, MotionFailure, Spaces};
use crate::plan::{Plan, Segment};
use crate::state::State;
use crate::stop::Stop;
use crate::subproblem::{PickPlace, SubSolveConfig, SubStats, Subgoal, sub_solve_in};
use crate::task::Task;

/// One carry of a skeleton: put object `object` at `place` (a point, meters, or for the goal
/// object's last carry, anywhere in the goal region).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    pub object: usize,
    pub place: Place,
    /// The grasp offset to try first (the object rides at `agent + offset`); `None` leaves the
    /// choice to the keyframe program.
    pub grasp: Option<Vec2>,
}

/// A realised skeleton: its pick-places and the configuration before each of them.
///
/// Invariant: `states.len() == steps.len() + 1`; `states[0]` is the start and `states[k + 1]`
/// is where `steps[k]` ends.
#[derive(Debug, Clone, PartialEq)]
pub struct Realised {
    pub steps: Vec<PickPlace>,
    pub states: Vec<State>,
}

impl Realised {
    /// The skeleton of this realisation, every step with the grasp it has.
    pub fn skeleton(&self) -> Vec<Step> {
        self.steps
            .iter()
            .zip(&self.states[1..])
            .map(|(s, after)| Step {
                object: s.grasp.object,
                place: Place::At(after.objects[s.grasp.object]),
                grasp: Some(s.grasp.offset),
            })
            .collect()
    }

    /// The last carry of the run of consecutive carries of carry `i`'s object that starts at
    /// `i` (`i` itself when the next carry moves another object). Requires `i < steps.len()`.
    pub fn run_end(&self, i: usize) -> usize {
        let o = self.steps[i].grasp.object;
        let more = self.steps[i + 1..]
            .iter()
            .take_while(|s| s.grasp.object == o)
            .count();
        i + more
    }

    /// The first `k` steps (and the `k + 1` configurations they pass through).
    pub fn prefix(&self, k: usize) -> Realised {
        Realised {
            steps: self.steps[..k].to_vec(),
            states: self.states[..=k].to_vec(),
        }
    }
}

/// Reads a plan back as pick-places from `start`: the moves before each carry become its
/// approach (joined), moves after the last carry are dropped. `None` when the plan names an
/// unknown object (a plan that passed the validator never does).
pub fn from_plan(task: &Task, start: &State, plan: &Plan) -> Option<Realised> {
    let puzzle = task.puzzle();
    let mut out = Realised {
        steps: Vec::new(),
        states: vec![start.clone()],
    };
    let mut approach: Vec<Vec2> = vec![start.agent];
    for seg in &plan.segments {
        match seg {
            Segment::Move { path } => join(&mut approach, path),
            Segment::Carry {
                object,
                grasp,
                path,
            } => {
                let o = puzzle.object_index(object)?;
                let carry: Vec<Vec2> = path.iter().map(|&p| Vec2::from(p)).collect();
                let end = *carry.last()?;
                let offset = Vec2::from(*grasp);
                let before = out.states.last()?;
                let after = before.with_moved(o, end + offset, end);
                out.steps.push(PickPlace {
                    grasp: Grasp { object: o, offset },
                    approach: std::mem::take(&mut approach),
                    carry,
                });
                out.states.push(after);
                approach = vec![end];
            }
        }
    }
    Some(out)
}

/// Appends `path` to `to`, dropping its first point where it repeats `to`'s last.
fn join(to: &mut Vec<Vec2>, path: &[[f64; 2]]) {
    for (i, &p) in path.iter().enumerate() {
        let p = Vec2::from(p);
        if i == 0 && to.last().is_some_and(|&q| (q - p).length() < 1e-12) {
            continue;
        }
        to.push(p);
    }
}

/// A lower bound, meters, on the agent's path of `steps` realised from `state`, from straight
/// lines alone: each carry moves its object at least from where it stands to its place (for a
/// region, to the region's circumcircle), and each walk brings the agent at least to within the
/// object's reach ([`crate::geometry::World::reach`]) of it, from within the last carried
/// object's reach of where that was put (where the agent stands after a carry, whatever the
/// grasp). Positions known only to lie in a disk are kept as (center, radius).
pub fn length_bound(task: &Task, state: &State, steps: &[Step]) -> f64 {
    let world = task.world();
    let mut objects: Vec<(Vec2, f64)> = state.objects.iter().map(|&p| (p, 0.0)).collect();
    let mut agent = (state.agent, 0.0);
    let mut total = 0.0;
    for step in steps {
        let o = step.object;
        let reach = world.reach(o);
        let (at, r) = objects[o];
        total += ((at - agent.0).length() - agent.1 - r - reach).max(0.0);
        let to = match step.place {
            Place::At(z) => (z, 0.0),
            Place::InRegion(g) => (Vec2::from(g.center), Vec2::from(g.size).length() / 2.0),
            Place::Anywhere([x0, x1, y0, y1]) => (
                Vec2::new((x0 + x1) / 2.0, (y0 + y1) / 2.0),
                Vec2::new(x1 - x0, y1 - y0).length() / 2.0,
            ),
        };
        total += ((to.0 - at).length() - to.1 - r).max(0.0);
        objects[o] = to;
        agent = (to.0, to.1 + reach);
    }
    total
}

/// The length of a carry's walk and of the carry itself, meters.
pub fn walked(s: &PickPlace) -> f64 {
    motion::length(&s.approach) + motion::length(&s.carry)
}

/// The agent's path length of `r`'s carries and the walks to them, meters.
pub fn length_of(r: &Realised) -> f64 {
    r.steps.iter().map(walked).sum()
}

/// Realises `steps` after `from` (whose last configuration they start from), appending to it;
/// `None` when some step cannot be realised.
#[allow(clippy::too_many_arguments)]
pub fn realise(
    task: &Task,
    spaces: &Spaces,
    mut from: Realised,
    steps: &[Step],
    cfg: &SubSolveConfig,
    stop: &Stop,
    rng: &mut impl Rng,
    stats: &mut SubStats,
) -> Option<Realised> {
    for &step in steps {
        let state = from.states.last()?;
        let (pp, next) = realise_step(task, spaces, state, step, cfg, stop, rng, stats)?;
        from.steps.push(pp);
        from.states.push(next);
    }
    Some(from)
}

/// One step from `state`: with its grasp where it has one and that grasp's paths exist, else
/// with any grasp the keyframe program finds for the same place, else, for a point place, with
/// a grasp from the explicit free set of its grasps.
#[allow(clippy::too_many_arguments)]
pub fn realise_step(
    task: &Task,
    spaces: &Spaces,
    state: &State,
    step: Step,
    cfg: &SubSolveConfig,
    stop: &Stop,
    rng: &mut impl Rng,
    stats: &mut SubStats,
) -> Option<(PickPlace, State)> {
    // The object carried to `z` with grasp offset `offset` ([`with_grasp`]).
    let to_with = |z, offset, rng: &mut _, stats: &mut _| {
        with_grasp(
            task,
            spaces,
            state,
            step.object,
            z,
            offset,
            cfg,
            stop,
            rng,
            stats,
        )
    };
    if let Some(offset) = step.grasp {
        // A region: the place nearest the region's center that keeps the grasp.
        let z = match step.place {
            Place::At(z) => Some(z),
            // Or, where the program finds none from there (the grasp may touch a wall at the
            // pick, and its places in the region be a thin set), from the explicit free set.
            Place::InRegion(g) => keyframes::keyframes_from(
                task.world(),
                state,
                step.object,
                step.place,
                state.objects[step.object] - offset,
                Vec2::from(g.center),
            )
            .or_else(|| {
                keyframes::grasp_place_in_region(task.world(), state, step.object, g, offset)
            })
            .map(|k| k.object_at),
            Place::Anywhere(_) => None,
        };
        if let Some(z) = z
            && let Some(done) = to_with(z, offset, rng, stats)
        {
            return Some(done);
        }
    }
    let g = Subgoal {
        object: step.object,
        place: step.place,
        grasp: None,
    };
    if let Ok(done) = sub_solve_in(task, spaces, state, g, cfg, stop, rng, stats) {
        return Some(done);
    }
    // A point place whose grasps the program missed: they may be a thin set.
    let Place::At(z) = step.place else {
        return None;
    };
    let world = task.world();
    keyframes::exact_point_keyframes(world, state, step.object, z, EXACT_GRASPS)
        .into_iter()
        .find_map(|k| to_with(z, k.grasp.offset, rng, stats))
}

/// Grasps from the explicit free set a point place is re-planned with at most, where the
/// keyframe program finds none that plans.
const EXACT_GRASPS: usize = 4;

/// Object `object` carried to `place` with the given grasp offset: the approach to
/// `object - offset` and the carry to `place - offset`, both planned; `None` if either has no
/// path, in the order [`SubStats::carry_first`] says.
#[allow(clippy::too_many_arguments)]
pub fn with_grasp(
    task: &Task,
    spaces: &Spaces,
    state: &State,
    object: usize,
    place: Vec2,
    offset: Vec2,
    cfg: &SubSolveConfig,
    stop: &Stop,
    rng: &mut impl Rng,
    stats: &mut SubStats,
) -> Option<(PickPlace, State)> {
    let pick = state.objects[object] - offset;
    let grasp = Grasp { object, offset };
    let carry = |approach, rng: &mut _, stats: &mut _| {
        carry_after(
            task, spaces, state, grasp, place, approach, cfg, stop, rng, stats,
        )
    };
    if !stats.carry_first() {
        let approach = walk(task, spaces, state, pick, cfg, stop, rng, stats)?;
        return carry(approach, rng, stats);
    }
    let (mut done, next) = carry(Vec::new(), rng, stats)?;
    done.approach = walk(task, spaces, state, pick, cfg, stop, rng, stats)?;
    Some((done, next))
}

/// The agent's walk from where it stands in `state` to `to`, if it has a path.
#[allow(clippy::too_many_arguments)]
pub fn walk(
    task: &Task,
    spaces: &Spaces,
    state: &State,
    to: Vec2,
    cfg: &SubSolveConfig,
    stop: &Stop,
    rng: &mut impl Rng,
    stats: &mut SubStats,
) -> Option<Vec<Vec2>> {
    stats.motion_queries += 1;
    let (world, objects) = (task.world(), &state.objects);
    let found = spaces.plan(
        world,
        objects,
        Mover::Free,
        state.agent,
        to,
        &cfg.motion,
        stop,
        rng,
    );
    if found != Err(MotionFailure::Stopped) {
        stats.walks.count(found.is_ok());
    }
    found.ok()
}

/// The carry with `grasp` from `state` to `place` (the object's center), after the walk
/// `approach` to the pick, and the configuration it ends in; `None` if the carry has no path.
#[allow(clippy::too_many_arguments)]
pub fn carry_after(
    task: &Task,
    spaces: &Spaces,
    state: &State,
    grasp: Grasp,
    place: Vec2,
    approach: Vec<Vec2>,
    cfg: &SubSolveConfig,
    stop: &Stop,
    rng: &mut impl Rng,
    stats: &mut SubStats,
) -> Option<(PickPlace, State)> {
    let (object, offset) = (grasp.object, grasp.offset);
    let pick = state.objects[object] - offset;
    let at = place - offset;
    stats.motion_queries += 1;
    let mover = Mover::Carry(grasp);
    let found = spaces.plan(
        task.world(),
        &state.objects,
        mover,
        pick,
        at,
        &cfg.motion,
        stop,
        rng,
    );
    if found != Err(MotionFailure::Stopped) {
        stats.carries.count(found.is_ok());
    }
    let carry = found.ok()?;
    let next = state.with_moved(object, place, at);
    Some((
        PickPlace {
            grasp,
            approach,
            carry,
        },
        next,
    ))
}
