//! What the forward search reports, one event at a time: the GUI stepper, the recorder and the
//! benchmark consume these; the search knows nothing of them.

use std::sync::Arc;

use crate::geometry::Vec2;
use crate::lgp::SolveFailure;
use crate::plan::Plan;
use crate::subgoals::DensityGrid;
use crate::subproblem::{PickPlace, SubFailure};

/// Subgoal candidates for one object: all generated, and those kept (filtered and sampled, the
/// trivial subgoal last). Btl also reports the paths density it sampled from.
#[derive(Debug, Clone, PartialEq)]
pub struct Proposal {
    pub object: usize,
    pub raw: Vec<Vec2>,
    pub kept: Vec<Vec2>,
    /// The indices of `kept` that are nudges of an obstacle (not the goal object): their
    /// configurations are kept only when they make way (see [`SearchEvent::NoWay`]).
    pub make_way: std::ops::Range<usize>,
    pub density: Option<Arc<DensityGrid>>,
}

/// A subproblem that failed: putting `object` at `z`, and why.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Failure {
    pub object: usize,
    pub z: Vec2,
    pub reason: SubFailure,
}

/// Where an anytime improvement round looked for a better plan (see [`crate::improve`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImproveSource {
    /// Alg. 1 run again from x0 with this seed, its plan then optimized.
    Restart { seed: u64 },
    /// The skeleton search from x0 bounded to skeletons of at most `max_depth` pick-places
    /// (fewer than the best plan's), its plan then optimized.
    Skeleton { max_depth: usize },
}

/// A better plan found after the first one: fewer pick-places, or as many and a shorter path.
#[derive(Debug, Clone, PartialEq)]
pub struct Improvement {
    /// The improvement round that found it (1 is the first round after the first plan).
    pub round: usize,
    pub source: ImproveSource,
    /// Pick-places of the new plan.
    pub carries: usize,
    /// The new plan's agent path, meters.
    pub length: f64,
    /// The new plan; it has passed the validator.
    pub plan: Plan,
}

/// One event of the forward search. Node indices refer to [`super::ForwardSearch::nodes`].
#[derive(Debug, Clone, PartialEq)]
pub enum SearchEvent {
    /// A configuration was selected for expansion.
    NodeSelected {
        node: usize,
        score: f64,
        visits: u32,
    },
    /// The original problem was tried from a configuration.
    SolveTried {
        node: usize,
        result: Result<(), SolveFailure>,
    },
    /// `reachable(x, o)` said the agent cannot get to an object.
    Unreachable { node: usize, object: usize },
    /// Subgoal candidates for an object of a configuration.
    SubgoalsProposed { node: usize, proposal: Proposal },
    /// A subproblem was solved and gave a new configuration.
    SubproblemSolved {
        from: usize,
        to: usize,
        object: usize,
        z: Vec2,
        step: PickPlace,
    },
    /// A subproblem from a configuration failed.
    SubproblemFailed { from: usize, failure: Failure },
    /// A solved subproblem's configuration was rejected as too similar to others.
    Rejected { from: usize, object: usize, z: Vec2 },
    /// The walls prove the puzzle cannot be solved ([`crate::proof::prove_unsolvable`]): the
    /// search ends with this reason in its first iteration, once the original problem from x0
    /// has failed.
    Unsolvable { reason: String },
    /// A nudge of an obstacle was solved but its configuration was dropped: no object that the
    /// agent could not reach before became reachable, so the small move made no way.
    NoWay { from: usize, object: usize, z: Vec2 },
    /// The search found a plan; it passed the validator.
    Solved { node: usize, plan: Plan },
    /// A plan was found but failed the validator: a bug; the search goes on without it.
    InvalidPlan { node: usize, reason: String },
    /// Every configuration was tried twice (in a tree of fewer than
    /// [`super::SMALL_TREE`], [`super::SMALL_TREE_VISITS`] times): no plan.
    Exhausted,
    /// The list L reached its cap of `configurations` (`SearchConfig::max_configurations`):
    /// the search stops, unsolved.
    Capped { configurations: usize },
    /// After the first plan, the anytime improvement found a better one.
    Improved(Improvement),
}

impl SearchEvent {
    /// One line about the event for people; `names` are the puzzle's object names.
    pub fn describe(&self, names: &[String]) -> String {
        let e = self;
        let name = |o: &usize| names.get(*o).map_or("?", |s| s.as_str());
        let xy = |v: &crate::geometry::Vec2| format!("({:.2}, {:.2})", v.x, v.y);
        match e {
            SearchEvent::NodeSelected {
                node,
                score,
                visits,
            } => format!("select x{node} (score {score}, visit {visits})"),
            SearchEvent::SolveTried {
                node,
                result: Ok(()),
            } => format!("x{node}: the original problem is solved"),
            SearchEvent::SolveTried {
                node,
                result: Err(r),
            } => format!("x{node}: the original problem failed: {r}"),
            SearchEvent::Unreachable { node, object } => {
                format!("x{node}: {} is not reachable", name(object))
            }
            SearchEvent::SubgoalsProposed {
                node,
                proposal: Proposal {
                    object, raw, kept, ..
                },
            } => {
                let k: Vec<String> = kept.iter().map(xy).collect();
                format!(
                    "x{node}: {} subgoals for {} ({} raw): {}",
                    kept.len(),
                    name(object),
                    raw.len(),
                    k.join(" ")
                )
            }
            SearchEvent::SubproblemSolved {
                from,
                to,
                object,
                z,
                ..
            } => format!("x{from}: {} to {} solved -> x{to}", name(object), xy(z)),
            SearchEvent::SubproblemFailed {
                from,
                failure: Failure { object, z, reason },
            } => format!("x{from}: {} to {} failed: {reason}", name(object), xy(z)),
            SearchEvent::Rejected { from, object, z } => {
                format!("x{from}: {} to {} rejected as similar", name(object), xy(z))
            }
            SearchEvent::Unsolvable { reason } => format!("the puzzle cannot be solved: {reason}"),
            SearchEvent::NoWay { from, object, z } => format!(
                "x{from}: {} nudged to {} makes no way (no object became reachable)",
                name(object),
                xy(z)
            ),
            SearchEvent::Solved { node, plan } => format!(
                "x{node}: solved, {} segments, validated",
                plan.segments.len()
            ),
            SearchEvent::InvalidPlan { node, reason } => {
                format!("x{node}: BUG: the plan found is invalid: {reason}")
            }
            SearchEvent::Exhausted => {
                "every configuration was tried as often as it may be".to_string()
            }
            SearchEvent::Capped { configurations } => {
                format!("stopped at the cap of {configurations} configurations")
            }
            SearchEvent::Improved(i) => {
                let from = match i.source {
                    ImproveSource::Restart { seed } => format!("Alg. 1 restarted with seed {seed}"),
                    ImproveSource::Skeleton { max_depth } => {
                        format!("skeletons of at most {max_depth} pick-places")
                    }
                };
                format!(
                    "improved in round {}: {} pick-places, {:.3} m ({from}), validated",
                    i.round, i.carries, i.length
                )
            }
        }
    }
}
