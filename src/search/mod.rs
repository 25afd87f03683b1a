//! Alg. 1, the forward subproblem search, as a steppable state machine.
//!
//! The list L of configurations grows from x0. Each [`ForwardSearch::step`] is one iteration of
//! the main loop: `select_node`, try the original problem P(x, g) from it, and for every object
//! the agent can reach, propose subgoals and solve the pick-place subproblems towards them,
//! adding the configurations they end in (unless `rej` rejects them). Every step reports what
//! happened as [`SearchEvent`]s; one seeded RNG drives all randomness.

mod config;
mod events;
mod reject;
mod score;

pub use config::{Method, SearchConfig, TABLE1};
pub use events::SearchEvent;
pub use reject::{MAX_SIMILAR, similarity_key};
pub use score::score;

use std::collections::HashMap;
use std::sync::Arc;
use std::time::Instant;

use rand::seq::{IndexedRandom, SliceRandom};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::geometry::{Mover, Vec2, World};
use crate::keyframes::Place;
use crate::lgp::Solver;
use crate::motion::{CSpace, LatticeConfig, lattice_path};
use crate::plan::{Plan, validate};
use crate::puzzle::Puzzle;
use crate::state::State;
use crate::subgoals;
use crate::subproblem::{PickPlace, SubStats, sub_solve_in, to_plan};

/// How many times a configuration may be expanded.
pub const MAX_VISITS: u32 = 2;
/// Offsets of the nudge subgoals along each axis, meters.
pub const NUDGE_STEPS: [f64; 7] = [-0.1, -0.05, -0.025, 0.0, 0.025, 0.05, 0.1];
/// Restarts of the baseline alone before it gives up (each is a full skeleton search).
pub const MBTS_RESTARTS: usize = 25;

/// Raw subgoal candidates, the kept ones, and the Btl density they came from.
type Proposal = (Vec<Vec2>, Vec<Vec2>, Option<Arc<subgoals::DensityGrid>>);

/// A configuration in the list L.
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    pub state: State,
    /// The configuration it was reached from and the pick-place that reached it.
    pub parent: Option<(usize, PickPlace)>,
    /// s(x).
    pub score: f64,
    /// How often it was expanded.
    pub visits: u32,
}

/// Where the search stands.
#[derive(Debug, Clone, PartialEq)]
pub enum Status {
    Running,
    /// Solved, with the validated plan.
    Solved(Plan),
    /// Every configuration was tried twice (or the baseline used its restarts).
    Exhausted,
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
    puzzle: Puzzle,
    world: World,
    cfg: SearchConfig,
    rng: ChaCha8Rng,
    goal_object: usize,
    bounds: [f64; 4],
    nodes: Vec<Node>,
    similar: HashMap<Vec<(i64, i64)>, usize>,
    status: Status,
    counts: Counts,
    deadline: Option<Instant>,
}

impl ForwardSearch {
    /// A search from the puzzle's start with the given configuration and seed. The puzzle must
    /// be valid (see [`Puzzle::validate`]); one with no goal object is exhausted at once.
    pub fn new(puzzle: Puzzle, cfg: SearchConfig, seed: u64) -> Self {
        let world = World::new(&puzzle);
        let x0 = State::start(&puzzle);
        let goal_object = puzzle.goal_object().unwrap_or(0);
        let bounds = puzzle.bounds();
        let mut s = Self {
            world,
            cfg,
            rng: ChaCha8Rng::seed_from_u64(seed),
            goal_object,
            bounds,
            nodes: Vec::new(),
            similar: HashMap::new(),
            status: if puzzle.goal_object().is_some() {
                Status::Running
            } else {
                Status::Exhausted
            },
            counts: Counts::default(),
            deadline: None,
            puzzle,
        };
        // A puzzle without a goal object is exhausted from the start and never scored.
        let score = if x0.objects.len() > goal_object {
            s.score_of(&x0)
        } else {
            0.0
        };
        s.note_similar(&x0);
        s.nodes.push(Node {
            state: x0,
            parent: None,
            score,
            visits: 0,
        });
        s
    }

    /// Stop work inside a step once this instant has passed; [`ForwardSearch::step`] then returns
    /// early and the search stays [`Status::Running`].
    pub fn set_deadline(&mut self, deadline: Option<Instant>) {
        self.deadline = deadline;
    }

    pub fn status(&self) -> &Status {
        &self.status
    }

    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    pub fn counts(&self) -> Counts {
        self.counts
    }

    pub fn puzzle(&self) -> &Puzzle {
        &self.puzzle
    }

    pub fn config(&self) -> &SearchConfig {
        &self.cfg
    }

    fn late(&self) -> bool {
        self.deadline.is_some_and(|d| Instant::now() >= d)
    }

    fn score_of(&self, x: &State) -> f64 {
        score(&self.world, &self.puzzle.goal, self.goal_object, x)
    }

    fn note_similar(&mut self, x: &State) -> usize {
        let c = self
            .similar
            .entry(similarity_key(x, self.cfg.reject_cell))
            .or_insert(0);
        *c += 1;
        *c
    }

    fn solver(&self) -> Solver<'_> {
        Solver {
            world: &self.world,
            goal: self.puzzle.goal,
            goal_object: self.goal_object,
            bounds: self.bounds,
        }
    }

    /// `select_node`: among the configurations tried least often (and fewer than twice), the best
    /// scoring (Prio; ties to the goal object nearer the goal) or a random one.
    fn select_node(&mut self) -> Option<usize> {
        let least = self
            .nodes
            .iter()
            .map(|n| n.visits)
            .filter(|v| *v < MAX_VISITS)
            .min()?;
        let open: Vec<usize> = (0..self.nodes.len())
            .filter(|&i| self.nodes[i].visits == least)
            .collect();
        if self.cfg.prio {
            // s(x) has few levels: ties go to the goal object nearer the goal, then to the older
            // configuration.
            let g = Vec2::from(self.puzzle.goal.center);
            let dist = |i: usize| (self.nodes[i].state.objects[self.goal_object] - g).length();
            open.iter().copied().max_by(|&a, &b| {
                self.nodes[a]
                    .score
                    .total_cmp(&self.nodes[b].score)
                    .then(dist(b).total_cmp(&dist(a)))
                    .then(b.cmp(&a))
            })
        } else {
            open.choose(&mut self.rng).copied()
        }
    }

    /// `reachable(x, o)`: a lattice path for the agent to the object (the object itself left out
    /// of the obstacles) within the step budget.
    fn reachable(&self, x: &State, o: usize) -> bool {
        let cs = CSpace::ignoring(&self.world, &x.objects, Mover::Free, Some(o));
        let c = x.objects[o];
        // The object's center, or the nearest free point around it when the agent does not fit
        // there (an object in a tight corner).
        let reach =
            self.world.object_shape(o).bounding_radius() + self.world.agent_shape().radius();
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
        let cfg = LatticeConfig {
            max_expansions: self.cfg.reach_budget,
            ..self.cfg.sub.motion.lattice
        };
        cs.is_free(x.agent) && lattice_path(&cs, x.agent, target, &[Vec2::ZERO], &cfg).is_some()
    }

    /// `propose_subgoals(x, o)`: (raw candidates, kept ones with the trivial subgoal last, the
    /// Btl paths density they were drawn from).
    fn propose(&mut self, x: &State, o: usize) -> Proposal {
        let t0 = Instant::now();
        let mut density = None;
        let raw = match self.cfg.method {
            crate::search::Method::Rnd | crate::search::Method::Mbts => {
                subgoals::random_candidates(
                    &self.world,
                    x,
                    o,
                    self.bounds,
                    self.cfg.candidates,
                    &mut self.rng,
                )
            }
            crate::search::Method::Btl => {
                let d =
                    subgoals::paths_density(&self.world, x, o, self.bounds, self.cfg.btl_cell, 0.2);
                let raw = d.sample(self.cfg.candidates, &mut self.rng);
                density = Some(Arc::new(d));
                raw
            }
            crate::search::Method::Hum => subgoals::human_candidates(&self.puzzle, o),
        };
        self.counts.subgoal_time += t0.elapsed();
        let mut pool = if self.cfg.filter {
            subgoals::filter(
                &self.world,
                &self.puzzle.goal,
                self.goal_object,
                x,
                o,
                &raw,
                self.cfg.subset,
            )
        } else {
            raw.clone()
        };
        pool.shuffle(&mut self.rng);
        pool.truncate(self.cfg.subset);
        let here = x.objects[o];
        if self.cfg.nudges && o == self.goal_object {
            for dx in NUDGE_STEPS {
                for dy in NUDGE_STEPS {
                    if dx != 0.0 || dy != 0.0 {
                        pool.push(here + Vec2::new(dx, dy));
                    }
                }
            }
        }
        pool.push(here);
        (raw, pool, density)
    }

    fn steps_to(&self, mut node: usize) -> Vec<PickPlace> {
        let mut steps = Vec::new();
        while let Some((parent, step)) = &self.nodes[node].parent {
            steps.push(step.clone());
            node = *parent;
        }
        steps.reverse();
        steps
    }

    /// Validates and reports a found solution.
    fn finish(&mut self, node: usize, tail: Vec<PickPlace>, events: &mut Vec<SearchEvent>) {
        let mut steps = self.steps_to(node);
        steps.extend(tail);
        let plan = to_plan(&self.puzzle, &steps);
        match validate(&self.puzzle, &plan) {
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

    /// One iteration of the main loop of Alg. 1 (for the baseline alone: one restart). Returns
    /// its events; none once the search has ended.
    pub fn step(&mut self) -> Vec<SearchEvent> {
        let mut events = Vec::new();
        if self.status != Status::Running {
            return events;
        }
        if self.cfg.method == Method::Mbts {
            self.step_baseline(&mut events);
            return events;
        }
        let Some(node) = self.select_node() else {
            self.status = Status::Exhausted;
            events.push(SearchEvent::Exhausted);
            return events;
        };
        self.counts.iterations += 1;
        self.nodes[node].visits += 1;
        events.push(SearchEvent::NodeSelected {
            node,
            score: self.nodes[node].score,
            visits: self.nodes[node].visits,
        });
        let x = self.nodes[node].state.clone();

        self.counts.solves += 1;
        let inner = self.cfg.inner;
        let mut rng = self.rng.clone();
        let mut sub = self.counts.sub;
        let result = self
            .solver()
            .solve(&x, &inner, self.deadline, &mut rng, &mut sub);
        self.rng = rng;
        self.counts.sub = sub;
        match result {
            Ok(tail) => {
                events.push(SearchEvent::SolveTried {
                    node,
                    result: Ok(()),
                });
                self.finish(node, tail, &mut events);
                if self.status != Status::Running {
                    return events;
                }
            }
            Err(r) => events.push(SearchEvent::SolveTried {
                node,
                result: Err(r),
            }),
        }

        // One free-agent C-space of x serves every subproblem from it.
        let free = CSpace::new(&self.world, &x.objects, Mover::Free);
        for o in 0..x.objects.len() {
            if self.late() {
                break;
            }
            if !self.reachable(&x, o) {
                events.push(SearchEvent::Unreachable { node, object: o });
                continue;
            }
            let (raw, kept, density) = self.propose(&x, o);
            events.push(SearchEvent::SubgoalsProposed {
                node,
                object: o,
                raw,
                kept: kept.clone(),
                density,
            });
            for z in kept {
                if self.late() {
                    break;
                }
                self.counts.subproblems += 1;
                let sub_cfg = self.cfg.sub;
                let mut stats = self.counts.sub;
                let r = sub_solve_in(
                    &self.world,
                    &free,
                    &x,
                    o,
                    Place::At(z),
                    &sub_cfg,
                    &mut self.rng,
                    &mut stats,
                );
                self.counts.sub = stats;
                match r {
                    Err(reason) => events.push(SearchEvent::SubproblemFailed {
                        from: node,
                        object: o,
                        z,
                        reason,
                    }),
                    Ok((step, next)) => {
                        self.counts.solved_subproblems += 1;
                        let key = similarity_key(&next, self.cfg.reject_cell);
                        if self.cfg.reject
                            && self.similar.get(&key).copied().unwrap_or(0) >= MAX_SIMILAR
                        {
                            events.push(SearchEvent::Rejected {
                                from: node,
                                object: o,
                                z,
                            });
                            continue;
                        }
                        self.note_similar(&next);
                        let score = self.score_of(&next);
                        let to = self.nodes.len();
                        self.nodes.push(Node {
                            state: next,
                            parent: Some((node, step.clone())),
                            score,
                            visits: 0,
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
            }
        }
        events
    }

    fn step_baseline(&mut self, events: &mut Vec<SearchEvent>) {
        if self.counts.iterations >= MBTS_RESTARTS {
            self.status = Status::Exhausted;
            events.push(SearchEvent::Exhausted);
            return;
        }
        self.counts.iterations += 1;
        self.counts.solves += 1;
        events.push(SearchEvent::NodeSelected {
            node: 0,
            score: self.nodes[0].score,
            visits: self.counts.iterations as u32,
        });
        let x = self.nodes[0].state.clone();
        let cfg = self.cfg.mbts;
        let mut rng = ChaCha8Rng::seed_from_u64(self.rng.random());
        let mut sub = self.counts.sub;
        let result = self
            .solver()
            .solve(&x, &cfg, self.deadline, &mut rng, &mut sub);
        self.counts.sub = sub;
        match result {
            Ok(tail) => {
                events.push(SearchEvent::SolveTried {
                    node: 0,
                    result: Ok(()),
                });
                self.finish(0, tail, events);
            }
            Err(r) => events.push(SearchEvent::SolveTried {
                node: 0,
                result: Err(r),
            }),
        }
    }

    /// Steps until solved, exhausted or `deadline`; calls `on_event` for every event.
    pub fn run(
        &mut self,
        deadline: Option<Instant>,
        mut on_event: impl FnMut(&SearchEvent),
    ) -> &Status {
        self.set_deadline(deadline);
        while self.status == Status::Running && !self.late() {
            for e in self.step() {
                on_event(&e);
            }
        }
        &self.status
    }
}
