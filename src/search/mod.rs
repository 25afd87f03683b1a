//! Alg. 1, the forward subproblem search, as a steppable state machine.
//!
//! The list L of configurations grows from x0. Each [`ForwardSearch::step`] is one iteration of
//! the main loop: `select_node`, try the original problem P(x, g) from it, and for every object
//! the agent can reach, propose subgoals and solve the pick-place subproblems towards them
//! ([`ForwardSearch`]'s `expand`), adding the configurations they end in (unless `rej` rejects
//! them). Every step reports what happened as [`SearchEvent`]s; one seeded RNG drives all
//! randomness.
//!
//! A search is an immutable context (the [`Task`] and the [`SearchConfig`]) and mutable state
//! (the RNG, the tree of configurations, the counters, the status), kept apart so that every
//! call borrows each disjointly.

mod config;
mod context;
mod events;
mod progress;
mod reject;
mod tree;

pub use config::{Method, Preset, SearchConfig, UnknownName};
pub use events::{Failure, ImproveSource, Improvement, Proposal, SearchEvent};
pub use progress::Progress;
pub use reject::{MAX_SIMILAR, similarity_key};

use std::time::Instant;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::geometry::Vec2;
use crate::keyframes::Place;
use crate::lgp::SolveFailure;
use crate::motion::{KeptCObstacles, Spaces};
use crate::plan::{Plan, validate};
use crate::proof::{Unsolvable, prove_unsolvable};
use crate::puzzle::Puzzle;
use crate::state::State;
use crate::stop::Stop;
use crate::subproblem::{PickPlace, SubFailure, SubStats, Subgoal, sub_solve_in, to_plan};
use crate::task::Task;
use context::Context;
use progress::Routes;
use tree::Tree;

/// How many times a configuration may be expanded: the paper's rule, a configuration is
/// expanded twice only after all others were tried once, and the search stops when every one
/// was tried twice.
pub const MAX_VISITS: u32 = 2;
/// A tree of fewer configurations than this is not given up when every one was tried
/// [`MAX_VISITS`] times: its configurations are expanded again, the least tried first, up to
/// [`SMALL_TREE_VISITS`] times each. Each expansion draws new random subgoals, and a tree this
/// small means the draws so far missed the few places that open the way: an agent boxed in
/// by the one object it can reach, which only a pull into a thin strip of its own room moves
/// out of the way, can exhaust the paper's two visits of three configurations in 0.07 s of a
/// 60 s budget. A larger tree is left to the paper's rule.
pub const SMALL_TREE: usize = 16;
/// Expansions of a configuration at most in a tree of fewer than [`SMALL_TREE`] (see there).
pub const SMALL_TREE_VISITS: u32 = 16;
/// Offsets of the goal object's nudge subgoals along each of its axes, meters (a 7 x 7 grid).
pub const NUDGE_STEPS: [f64; 7] = [-0.1, -0.05, -0.025, 0.0, 0.025, 0.05, 0.1];
/// Offsets of every other object's nudge subgoals, along one of its axes at a time, meters.
pub const OBSTACLE_NUDGE_STEPS: [f64; 6] = [-0.1, -0.05, -0.025, 0.025, 0.05, 0.1];
/// Restarts of the baseline alone before it gives up (each is a full skeleton search).
pub const MBTS_RESTARTS: usize = 25;

/// A configuration in the list L.
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    pub state: State,
    /// The configuration it was reached from and the pick-place that reached it.
    pub parent: Option<(usize, PickPlace)>,
    /// s(x).
    pub score: f64,
    /// The tie-break of equal scores under Prio ([`Progress`]): measured when the configuration
    /// first competes in `select_node` under Prio (`None` until then).
    pub progress: Option<Progress>,
    /// How often it was expanded.
    pub visits: u32,
    /// Hum: the index in the puzzle's Hum subgoal list after the last one placed on the way to
    /// this configuration (0 at x0): only the subgoals from here on are proposed from it.
    pub hum_next: usize,
}

/// Where the search stands.
#[derive(Debug, Clone, PartialEq)]
pub enum Status {
    Running,
    /// Solved, with the validated plan.
    Solved(Plan),
    /// Every configuration was tried twice (in a tree of fewer than [`SMALL_TREE`],
    /// [`SMALL_TREE_VISITS`] times), or the baseline used its restarts.
    Exhausted,
    /// The list L reached `SearchConfig::max_configurations` before a plan was found.
    Capped,
}

/// Counters of a search.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counts {
    /// Iterations of the main loop.
    pub iterations: usize,
    /// Subproblems tried.
    pub subproblems: usize,
    /// Subproblems solved.
    pub solved_subproblems: usize,
    /// Attempts of the original problem.
    pub solves: usize,
    pub sub: SubStats,
    /// Wall-clock time spent computing raw subgoal candidates (the Btl paths density, Rnd
    /// sampling, Hum lookup), so that Btl can be reported with and without it.
    pub subgoal_time: std::time::Duration,
}

/// The forward subproblem search on one puzzle.
pub struct ForwardSearch {
    ctx: Context,
    rng: ChaCha8Rng,
    tree: Tree,
    status: Status,
    counts: Counts,
    stop: Stop,
    /// Why the puzzle cannot be solved, once the walls proved it (reported as
    /// [`SearchEvent::Unsolvable`]; the search is then [`Status::Exhausted`]).
    unsolvable: Option<Unsolvable>,
    /// Whether the proof has run (it runs at most once).
    proof_tried: bool,
    /// The goal object's routes, for [`Node::progress`]: built when first needed (`None` until
    /// then, and always without a goal object).
    routes: Option<Routes>,
    /// The nodes before this index have their [`Node::progress`].
    measured: usize,
    /// The C-obstacles of the spaces of every step so far, for the next steps' spaces.
    cobstacles: KeptCObstacles,
}

// A search is handed between threads and shared with the Python bindings (a pyclass must be
// `Send + Sync`): its caches hold no cells of their own between steps.
const _: fn() = || {
    fn shareable<T: Send + Sync>() {}
    shareable::<ForwardSearch>();
};

impl ForwardSearch {
    /// A search from the puzzle's start with the given configuration and seed. The puzzle must
    /// be valid (see [`Puzzle::validate`]); one with no goal object is exhausted at once. One that
    /// [`prove_unsolvable`] proves cannot be solved (when `cfg.prove` is set) ends in its first
    /// iteration, as soon as the original problem from x0 has failed once (so a puzzle solved at
    /// once never pays for the proof), with the reason as an event and in
    /// [`ForwardSearch::unsolvable`].
    pub fn new(puzzle: Puzzle, cfg: SearchConfig, seed: u64) -> Self {
        let task = Task::new(puzzle);
        let x0 = task.start();
        let mut tree = Tree::default();
        tree.note_similar(&x0, cfg.reject_cell);
        // A puzzle without a goal object is exhausted from the start and never scored.
        let (status, score) = if task.has_goal_object() {
            (Status::Running, task.score(&x0))
        } else {
            (Status::Exhausted, 0.0)
        };
        tree.nodes.push(Node {
            state: x0,
            parent: None,
            score,
            progress: None,
            visits: 0,
            hum_next: 0,
        });
        Self {
            ctx: Context { task, cfg },
            rng: ChaCha8Rng::seed_from_u64(seed),
            tree,
            status,
            counts: Counts::default(),
            stop: Stop::never(),
            unsolvable: None,
            proof_tried: false,
            routes: None,
            measured: 0,
            cobstacles: KeptCObstacles::new(),
        }
    }

    /// Why the puzzle cannot be solved, when the exact geometry of its walls proved it: the
    /// search ended in its first iteration.
    pub fn unsolvable(&self) -> Option<&Unsolvable> {
        self.unsolvable.as_ref()
    }

    /// Stop work inside a step once this instant has passed (the cancel flag, if any, kept);
    /// [`ForwardSearch::step`] then returns early and the search stays [`Status::Running`].
    pub fn set_deadline(&mut self, deadline: Option<Instant>) {
        self.stop = self.stop.with_deadline(deadline);
    }

    /// Stop work inside a step once `stop` fires, even inside one motion or keyframe query;
    /// the step then returns early, records nothing about the work it cut short, and the
    /// search stays [`Status::Running`].
    pub fn set_stop(&mut self, stop: Stop) {
        self.stop = stop;
    }

    /// The stop the search's steps poll.
    pub fn stop(&self) -> &Stop {
        &self.stop
    }

    pub fn status(&self) -> &Status {
        &self.status
    }

    pub fn nodes(&self) -> &[Node] {
        &self.tree.nodes
    }

    pub fn counts(&self) -> Counts {
        self.counts
    }

    pub fn puzzle(&self) -> &Puzzle {
        self.ctx.task.puzzle()
    }

    /// The task the search plans on.
    pub fn task(&self) -> &Task {
        &self.ctx.task
    }

    pub fn config(&self) -> &SearchConfig {
        &self.ctx.cfg
    }

    fn late(&self) -> bool {
        self.stop.stopped()
    }

    /// Whether the list L is full: then the search ends [`Status::Capped`] (reported once).
    fn capped(&mut self, events: &mut Vec<SearchEvent>) -> bool {
        cap_reached(
            &mut self.status,
            self.tree.nodes.len(),
            self.ctx.cfg.max_configurations,
            events,
        )
    }

    /// Validates and reports a found solution: the pick-places to `node`, then `tail`.
    fn finish(&mut self, node: usize, tail: Vec<PickPlace>, events: &mut Vec<SearchEvent>) {
        let mut steps = self.tree.steps_to(node);
        steps.extend(tail);
        let puzzle = self.ctx.task.puzzle();
        let plan = to_plan(puzzle, &steps);
        match validate(puzzle, &plan) {
            Ok(_) => {
                events.push(SearchEvent::Solved {
                    node,
                    plan: plan.clone(),
                });
                self.status = Status::Solved(plan);
            }
            Err(e) => events.push(SearchEvent::InvalidPlan {
                node,
                reason: e.to_string(),
            }),
        }
    }

    /// Measures [`Node::progress`] of every configuration added since the last call; the
    /// goal object's routes are planned on the first (a search solved from x0 alone, or one
    /// without Prio, never plans one).
    fn measure_progress(&mut self) {
        let task = &self.ctx.task;
        if !task.has_goal_object() {
            return;
        }
        let routes = self.routes.get_or_insert_with(|| Routes::new(task));
        for n in &mut self.tree.nodes[self.measured..] {
            n.progress = Some(routes.progress(task, &n.state));
        }
        self.measured = self.tree.nodes.len();
    }

    /// One iteration of the main loop of Alg. 1 (for the baseline alone: one restart). Returns
    /// its events; none once the search has ended.
    pub fn step(&mut self) -> Vec<SearchEvent> {
        let mut events = Vec::new();
        if self.status != Status::Running {
            return events;
        }
        if self.ctx.cfg.method == Method::Mbts {
            self.step_baseline(&mut events);
            return events;
        }
        if self.ctx.cfg.prio && self.tree.nodes.len() > 1 {
            self.measure_progress();
        }
        let selected = self.tree.select(self.ctx.cfg.prio, &mut self.rng);
        let Some(node) = selected else {
            self.status = Status::Exhausted;
            events.push(SearchEvent::Exhausted);
            return events;
        };
        if self.capped(&mut events) {
            return events;
        }
        self.counts.iterations += 1;
        let n = &mut self.tree.nodes[node];
        n.visits += 1;
        events.push(SearchEvent::NodeSelected {
            node,
            score: n.score,
            visits: n.visits,
        });
        let x = n.state.clone();

        self.counts.solves += 1;
        let result = self.ctx.solver().solve(
            &x,
            &self.ctx.cfg.inner,
            &self.stop,
            &mut self.rng,
            &mut self.counts.sub,
        );
        if result == Err(SolveFailure::Stopped) {
            return events;
        }
        events.push(SearchEvent::SolveTried {
            node,
            result: result.as_ref().map(|_| ()).map_err(|r| *r),
        });
        if let Ok(tail) = result {
            self.finish(node, tail, &mut events);
            if self.status != Status::Running {
                return events;
            }
        } else if self.proven(&mut events) {
            return events;
        }

        // The spaces of x serve every subproblem from it: the free agent's one for all, a carry's
        // for every subproblem with its grasp.
        // Their C-obstacles are shared with those of every configuration before.
        let spaces = Spaces::with_cobstacles(std::mem::take(&mut self.cobstacles));
        // `reachable(x, o)` per object, asked at most once per step: by the object's own
        // expansion and by the make-way test of the other objects' nudges.
        let mut reach = vec![None; x.objects.len()];
        for o in 0..x.objects.len() {
            if self.late() || self.status != Status::Running {
                break;
            }
            self.expand(node, &x, o, &spaces, &mut reach, &mut events);
        }
        self.cobstacles = spaces.into_cobstacles();
        events
    }

    /// Expands configuration `node` (= `x`, whose spaces `spaces` keeps) for object `o`:
    /// `reachable`, `propose_subgoals`, then one subproblem per kept subgoal, adding the
    /// configurations that `rej` lets in. `reach` caches `reachable(x, j)` for this step.
    #[allow(clippy::too_many_arguments)]
    fn expand(
        &mut self,
        node: usize,
        x: &State,
        o: usize,
        spaces: &Spaces,
        reach: &mut [Option<bool>],
        events: &mut Vec<SearchEvent>,
    ) {
        let ctx = &self.ctx;
        let stop = &self.stop;
        let mut reachable = |j: usize| *reach[j].get_or_insert_with(|| ctx.reachable(x, j, stop));
        if !reachable(o) {
            if self.stop.stopped() {
                return;
            }
            events.push(SearchEvent::Unreachable { node, object: o });
            return;
        }
        let hum_next = self.tree.nodes[node].hum_next;
        let proposal = ctx.propose(x, o, hum_next, &self.stop, &mut self.rng, &mut self.counts);
        if self.stop.stopped() {
            return;
        }
        let kept = proposal.kept.clone();
        let make_way = proposal.make_way.clone();
        // The other objects the agent cannot reach in x, once a nudge of obstacle o asks: the
        // nudge's configuration is kept only if it makes one of them reachable.
        let mut unreachable: Option<Vec<usize>> = None;
        events.push(SearchEvent::SubgoalsProposed { node, proposal });
        for (k, z) in kept.into_iter().enumerate() {
            let full = cap_reached(
                &mut self.status,
                self.tree.nodes.len(),
                ctx.cfg.max_configurations,
                events,
            );
            if full || self.late() {
                break;
            }
            self.counts.subproblems += 1;
            let hum = match ctx.cfg.method {
                Method::Hum => crate::subgoals::human_index(&ctx.task, o, hum_next, z),
                _ => None,
            };
            let grasp = hum
                .and_then(|k| ctx.task.puzzle().hum_subgoals[k].grasp)
                .map(Vec2::from);
            let g = Subgoal {
                object: o,
                place: Place::At(z),
                grasp,
            };
            let solved = sub_solve_in(
                &ctx.task,
                spaces,
                x,
                g,
                &ctx.cfg.sub,
                &self.stop,
                &mut self.rng,
                &mut self.counts.sub,
            );
            let (step, next) = match solved {
                Ok(s) => s,
                Err(SubFailure::Stopped) => break,
                Err(reason) => {
                    let failure = Failure {
                        object: o,
                        z,
                        reason,
                    };
                    events.push(SearchEvent::SubproblemFailed {
                        from: node,
                        failure,
                    });
                    continue;
                }
            };
            self.counts.solved_subproblems += 1;
            if make_way.contains(&k) {
                let blocked = unreachable.get_or_insert_with(|| {
                    (0..x.objects.len())
                        .filter(|&j| j != o && !reachable(j))
                        .collect()
                });
                if !blocked.iter().any(|&j| ctx.reachable(&next, j, &self.stop)) {
                    events.push(SearchEvent::NoWay {
                        from: node,
                        object: o,
                        z,
                    });
                    continue;
                }
            }
            let cell = ctx.cfg.reject_cell;
            if ctx.cfg.reject && self.tree.too_similar(&next, cell) {
                events.push(SearchEvent::Rejected {
                    from: node,
                    object: o,
                    z,
                });
                continue;
            }
            self.tree.note_similar(&next, cell);
            let score = ctx.task.score(&next);
            let to = self.tree.nodes.len();
            let hum_next = hum.map_or(hum_next, |k| k + 1);
            self.tree.nodes.push(Node {
                state: next,
                parent: Some((node, step.clone())),
                score,
                progress: None,
                visits: 0,
                hum_next,
            });
            events.push(SearchEvent::SubproblemSolved {
                from: node,
                to,
                object: o,
                z,
                step,
            });
        }
    }

    fn step_baseline(&mut self, events: &mut Vec<SearchEvent>) {
        if self.counts.iterations >= MBTS_RESTARTS {
            self.status = Status::Exhausted;
            events.push(SearchEvent::Exhausted);
            return;
        }
        self.counts.iterations += 1;
        self.counts.solves += 1;
        let root = &self.tree.nodes[0];
        events.push(SearchEvent::NodeSelected {
            node: 0,
            score: root.score,
            visits: self.counts.iterations as u32,
        });
        let x = root.state.clone();
        let mut rng = ChaCha8Rng::seed_from_u64(self.rng.random());
        let result = self.ctx.solver().solve(
            &x,
            &self.ctx.cfg.mbts,
            &self.stop,
            &mut rng,
            &mut self.counts.sub,
        );
        if result == Err(SolveFailure::Stopped) {
            return;
        }
        events.push(SearchEvent::SolveTried {
            node: 0,
            result: result.as_ref().map(|_| ()).map_err(|r| *r),
        });
        if let Ok(tail) = result {
            self.finish(0, tail, events);
        } else {
            self.proven(events);
        }
    }

    /// Runs the proof the first time the original problem fails (when `cfg.prove` is set):
    /// if the walls prove the puzzle unsolvable, reports why, ends the search as
    /// [`Status::Exhausted`] and returns `true`.
    fn proven(&mut self, events: &mut Vec<SearchEvent>) -> bool {
        if self.proof_tried || !self.ctx.cfg.prove {
            return false;
        }
        self.proof_tried = true;
        let Some(r) = prove_unsolvable(&self.ctx.task) else {
            return false;
        };
        events.push(SearchEvent::Unsolvable {
            reason: r.to_string(),
        });
        events.push(SearchEvent::Exhausted);
        self.unsolvable = Some(r);
        self.status = Status::Exhausted;
        true
    }

    /// One turn of the run loop every front end shares (the CLI, the bench, the improvement
    /// rounds and the editor's stepper): `None` once the search has ended (solved, exhausted,
    /// capped) or its stop has fired, else one [`ForwardSearch::step`] and its events.
    pub fn turn(&mut self) -> Option<Vec<SearchEvent>> {
        if self.status != Status::Running || self.late() {
            return None;
        }
        Some(self.step())
    }

    /// Turns until the search ends or its stop fires, handing `on_event` every event with the
    /// list L as it stands after the event's step; the first error ends the run and is
    /// returned.
    pub fn run_observed<E>(
        &mut self,
        mut on_event: impl FnMut(&SearchEvent, &[Node]) -> Result<(), E>,
    ) -> Result<&Status, E> {
        while let Some(events) = self.turn() {
            for e in &events {
                on_event(e, &self.tree.nodes)?;
            }
        }
        Ok(&self.status)
    }

    /// Steps until solved, exhausted or `deadline` (added to the search's stop); calls
    /// `on_event` for every event.
    pub fn run(
        &mut self,
        deadline: Option<Instant>,
        mut on_event: impl FnMut(&SearchEvent),
    ) -> &Status {
        self.set_deadline(deadline);
        let run = self.run_observed(|e, _| {
            on_event(e);
            Ok::<(), std::convert::Infallible>(())
        });
        match run {
            Ok(status) => status,
            Err(never) => match never {},
        }
    }
}

/// Whether a list L of `nodes` configurations has reached `cap` (at least 1): then `status`
/// becomes [`Status::Capped`] and the event is reported, once.
fn cap_reached(
    status: &mut Status,
    nodes: usize,
    cap: usize,
    events: &mut Vec<SearchEvent>,
) -> bool {
    if *status == Status::Capped {
        return true;
    }
    if nodes < cap.max(1) {
        return false;
    }
    *status = Status::Capped;
    events.push(SearchEvent::Capped {
        configurations: nodes,
    });
    true
}
