//! Carries to the extreme places of an object's explicit free sets, for the passes that look
//! for places off the plan's own trails (the nudge, and the split of a run of regrasps).
//!
//! A place that lets a later carry plan is often thin: the object touching one wall while the
//! agent touches another. The free sets ([`keyframes::free_set_keyframes`]) give such places
//! as the vertices of the places that work with each grasp; this module orders them and plans
//! the walk and the carry to one.
use super::Optimizer;
use super::skeleton;
use crate::geometry::Vec2;
use crate::keyframes::{self, Keyframes};
use crate::puzzle::GoalRegion;
use crate::state::State;
use crate::subproblem::PickPlace;

/// Vertices of the places that work with one grasp, at most.
const PER_GRASP: usize = 8;
/// Keyframes from the free sets for one carry, at most.
const MOST_KEYFRAMES: usize = 64;

/// The axis-aligned square of side `side` (meters) centered on `z`.
pub(super) fn square(z: Vec2, side: f64) -> GoalRegion {
    GoalRegion {
        center: z.into(),
        size: [side, side],
        angle: 0.0,
    }
}

/// Keyframes of moving `object` from `state` into `region` from its explicit free sets, the
/// nearest picks first; those of one grasp stay together, in the order the free sets give them.
pub(super) fn by_pick(
    opt: &Optimizer<'_>,
    state: &State,
    object: usize,
    region: GoalRegion,
) -> Vec<Keyframes> {
    let world = opt.task.world();
    let mut found =
        keyframes::free_set_keyframes(world, state, object, region, PER_GRASP, MOST_KEYFRAMES);
    let agent = state.agent;
    found.sort_by(|a, b| {
        (a.pick - agent)
            .length()
            .total_cmp(&(b.pick - agent).length())
    });
    found
}

/// [`skeleton::walk`] with the optimizer's settings.
pub(super) fn approach(opt: &mut Optimizer<'_>, state: &State, pick: Vec2) -> Option<Vec<Vec2>> {
    let cfg = &opt.cfg.sub;
    skeleton::walk(
        opt.task,
        &opt.spaces,
        state,
        pick,
        cfg,
        &opt.stop,
        &mut opt.rng,
        &mut opt.stats,
    )
}

/// The carry of keyframes `f` from `state` after the walk `approach` to its pick
/// ([`skeleton::carry_after`]).
pub(super) fn carry(
    opt: &mut Optimizer<'_>,
    state: &State,
    f: &Keyframes,
    approach: &[Vec2],
) -> Option<(PickPlace, State)> {
    let (cfg, walk) = (&opt.cfg.sub, approach.to_vec());
    let (stop, rng, stats) = (&opt.stop, &mut opt.rng, &mut opt.stats);
    skeleton::carry_after(
        opt.task,
        &opt.spaces,
        state,
        f.grasp,
        f.object_at,
        walk,
        cfg,
        stop,
        rng,
        stats,
    )
}

/// The walk to the pick of keyframes `f` from `state` and its carry, in the order
/// [`crate::subproblem::SubStats::carry_first`] says ([`skeleton::with_grasp`]).
pub(super) fn pick_place(
    opt: &mut Optimizer<'_>,
    state: &State,
    f: &Keyframes,
) -> Option<(PickPlace, State)> {
    let (cfg, stop) = (&opt.cfg.sub, &opt.stop);
    skeleton::with_grasp(
        opt.task,
        &opt.spaces,
        state,
        f.grasp.object,
        f.object_at,
        f.grasp.offset,
        cfg,
        stop,
        &mut opt.rng,
        &mut opt.stats,
    )
}
