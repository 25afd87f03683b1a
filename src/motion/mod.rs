//! Motion planning for the free agent and for the agent carrying an object, on the exact
//! configuration space ([`CSpace`]).
//!
//! Three planners: the exact planner (default; shortest paths over the tangent graph of the
//! C-obstacles, complete for any geometry), the lattice planner (A* on scene-aligned lattices)
//! and RRT-Connect (the paper's planner). All check every edge exactly.

mod cspace;
mod exact;
mod free_set;
mod kept_cobstacles;
mod lattice;
mod polygon;
mod roadmap;
mod rrt;
mod shortcut;
mod space;
mod spaces;
#[cfg(test)]
mod test_shapes;

pub use cspace::{CObstacle, CSpace, PLAN_MARGIN};
pub use exact::{ExactConfig, ExactOutcome, exact_path, exact_path_in};
pub use free_set::{Shifted, free_curve_points, free_vertices};
pub use kept_cobstacles::KeptCObstacles;
pub use lattice::{LatticeConfig, NEIGHBOURS_8, lattice_path};
pub use polygon::Polygon;
pub use roadmap::Roadmap;
pub use rrt::{RrtConfig, rrt_connect};
pub use shortcut::{length, shortcut};
pub use space::{Answer, Space};
pub use spaces::Spaces;

use rand::Rng;

use crate::geometry::{Mover, Vec2, World};
use crate::stop::Stop;

/// Which motion planner to use; named `exact`, `lattice` and `rrt` on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum Planner {
    /// Shortest paths over the tangent graph of the C-obstacles.
    #[default]
    Exact,
    /// A* on scene-aligned lattices.
    Lattice,
    /// Bi-directional RRT.
    #[value(name = "rrt")]
    RrtConnect,
}

/// Settings of motion planning.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotionConfig {
    pub planner: Planner,
    pub exact: ExactConfig,
    pub lattice: LatticeConfig,
    pub rrt: RrtConfig,
}

/// Why no path was found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MotionFailure {
    /// The start configuration is in collision.
    StartInCollision,
    /// The goal configuration is in collision.
    GoalInCollision,
    /// The planner found no path within its budget.
    NoPath,
    /// The stop fired before the planner finished.
    Stopped,
}

impl std::fmt::Display for MotionFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            MotionFailure::StartInCollision => "the start is in collision",
            MotionFailure::GoalInCollision => "the goal is in collision",
            MotionFailure::NoPath => "no path found within the budget",
            MotionFailure::Stopped => "stopped before a path was found",
        })
    }
}

/// The bounds to sample in: the workspace limits cut to the C-obstacles' extent.
fn sample_bounds(cs: &CSpace) -> [f64; 4] {
    let [mut x0, mut x1, mut y0, mut y1] = cs.limits();
    let mut lo = Vec2::splat(f64::INFINITY);
    let mut hi = Vec2::splat(f64::NEG_INFINITY);
    for o in cs.obstacles() {
        let (a, b) = o.core.bounds();
        lo = lo.min(a - Vec2::splat(o.radius));
        hi = hi.max(b + Vec2::splat(o.radius));
    }
    if lo.x.is_finite() {
        x0 = x0.max(lo.x);
        x1 = x1.min(hi.x);
        y0 = y0.max(lo.y);
        y1 = y1.min(hi.y);
    }
    [x0, x1.max(x0), y0, y1.max(y0)]
}

/// A collision-free path for `mover` from `start` to `goal` (agent positions), with the objects
/// at `objects`; the path starts at `start` and ends at `goal`. [`MotionFailure::Stopped`]
/// when `stop` fired before the planner finished.
#[allow(clippy::too_many_arguments)]
pub fn plan(
    world: &World,
    objects: &[Vec2],
    mover: Mover,
    start: Vec2,
    goal: Vec2,
    cfg: &MotionConfig,
    stop: &Stop,
    rng: &mut impl Rng,
) -> Result<Vec<Vec2>, MotionFailure> {
    let space = Space::of(world, objects, mover);
    plan_in(&space, mover, start, goal, cfg, stop, rng)
}

/// [`plan`] on a space built beforehand: several queries of one mover share its C-space and
/// its roadmap.
pub fn plan_in(
    space: &Space,
    mover: Mover,
    start: Vec2,
    goal: Vec2,
    cfg: &MotionConfig,
    stop: &Stop,
    rng: &mut impl Rng,
) -> Result<Vec<Vec2>, MotionFailure> {
    if !space.is_free(start) {
        return Err(MotionFailure::StartInCollision);
    }
    if !space.is_free(goal) {
        return Err(MotionFailure::GoalInCollision);
    }
    match cfg.planner {
        Planner::Exact | Planner::Lattice => space.answer(start, goal, cfg, || {
            deterministic_path(space, mover, start, goal, cfg, stop)
        }),
        Planner::RrtConnect => found(
            rrt_connect(
                space,
                start,
                goal,
                sample_bounds(space),
                &cfg.rrt,
                stop,
                rng,
            ),
            stop,
        ),
    }
}

/// A planner's answer as a result: no path is [`MotionFailure::Stopped`] once `stop` fired.
fn found(path: Option<Vec<Vec2>>, stop: &Stop) -> Result<Vec<Vec2>, MotionFailure> {
    match path {
        Some(p) => Ok(p),
        None if stop.stopped() => Err(MotionFailure::Stopped),
        None => Err(MotionFailure::NoPath),
    }
}

/// Penetration (meters) below which a straight segment is taken without the roadmap: the
/// roadmap's obstacles are the C-obstacles shrunk by [`roadmap::SHRINK`], so a segment that
/// penetrates none deeper than that misses them all, and the exact planner returns it. A
/// nanometre less keeps rounding from deciding otherwise than the roadmap's own test.
const STRAIGHT: f64 = roadmap::SHRINK - 1e-9;

/// [`plan_in`] for the planners that need no randomness: the exact planner (falling back to the
/// lattice where it cannot answer), or the lattice for any other choice. `start` and `goal`
/// must be free.
pub fn deterministic_path(
    space: &Space,
    mover: Mover,
    start: Vec2,
    goal: Vec2,
    cfg: &MotionConfig,
    stop: &Stop,
) -> Result<Vec<Vec2>, MotionFailure> {
    if cfg.planner == Planner::Exact {
        // A straight segment the shrunk obstacles leave free is the exact planner's answer;
        // deciding that on the C-space itself spares building the roadmap (see `STRAIGHT`).
        if space.segment_within(start, goal, STRAIGHT) {
            return Ok(vec![start, goal]);
        }
        match exact_path_in(space.roadmap(), space, start, goal, &cfg.exact, stop) {
            ExactOutcome::Found(p) => return Ok(p),
            ExactOutcome::NoPath | ExactOutcome::Budget => return Err(MotionFailure::NoPath),
            ExactOutcome::Stopped => return Err(MotionFailure::Stopped),
            // The start or goal penetrates an obstacle by less than the tolerance: the lattice
            // planner works on the unshrunk model.
            ExactOutcome::Unsupported => {}
        }
    }
    let mut origins = vec![Vec2::ZERO];
    if let Mover::Carry(g) = mover {
        // Put the carried object's center on lattice points too.
        origins.push(-g.offset);
    }
    found(
        lattice_path(space, start, goal, &origins, &cfg.lattice, stop),
        stop,
    )
}
