//! The search stepper: the forward search (Alg. 1) on a worker thread, driven by Step / Run /
//! Pause / Reset, and what the UI knows of it, rebuilt from the search's events.
//!
//! The worker runs [`ForwardSearch::step`], one iteration at a time, and sends every
//! iteration's events with the configurations it added; the UI never waits for it. When the
//! search finds a plan, the worker runs the plan optimizer on it before it reports the
//! solution, so that both the raw and the optimized plan can be shown. Once solved, Improve
//! runs the anytime improvement ([`crate::improve`]) on the worker, one round at a time, until
//! its budget is used or Pause; each better plan replaces the one shown.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{self, Receiver, Sender, TryRecvError};
use std::time::{Duration, Instant};

use crate::improve::Improver;
use crate::optimize::{Optimized, optimize_found};
use crate::plan::Plan;
use crate::puzzle::Puzzle;
use crate::search::{
    Counts, Failure, ForwardSearch, Node, Proposal, SearchConfig, SearchEvent, Status,
};
use crate::stop::{PauseGate, Stop};

/// Lines of the event log kept in the UI.
pub const LOG_LINES: usize = 2000;
/// Btl density grids kept for the canvas: those of the latest proposals. Older proposals keep
/// their candidates but drop their grid (a few to a hundred kilobytes each), so that a long run
/// does not grow by a grid per expansion.
pub const DENSITY_GRIDS: usize = 256;
/// Shortest interval between repaints the worker asks for while running.
pub const REPAINT_EVERY: Duration = Duration::from_millis(50);

enum Command {
    Step,
    /// Run for at most this much more search time, then pause.
    Run(Duration),
    /// Once solved: improvement rounds for at most this long (wall-clock), then pause.
    Improve(Duration),
    Pause,
}

/// What the worker reports after each iteration (and once at the start).
struct Update {
    /// Configurations added since the last update.
    new_nodes: Vec<Node>,
    /// The visit count of every configuration.
    visits: Vec<u32>,
    events: Vec<SearchEvent>,
    counts: Counts,
    status: Status,
    /// Time spent in the search, excluding waits for commands.
    elapsed: Duration,
    running: bool,
    /// Commands the worker has taken in so far.
    acked: u64,
    /// The optimizer's result, with the update that reports the solution.
    optimized: Option<Box<Optimized>>,
    /// The anytime improvement's best plan and rounds completed, once it has run.
    improved: Option<(Plan, usize)>,
    improving: bool,
}

/// One search, as the UI sees it.
pub struct Stepper {
    tx: Sender<Command>,
    rx: Receiver<Update>,
    /// The puzzle the search runs on (the editor's puzzle may have changed since).
    pub puzzle: Puzzle,
    pub config: SearchConfig,
    pub seed: u64,
    /// The list L, as far as reported.
    pub nodes: Vec<Node>,
    /// Per configuration: the candidates proposed and the subproblems failed when it was
    /// expanded. Only the latest [`DENSITY_GRIDS`] proposals keep their Btl density grid.
    pub proposals: Vec<Vec<Proposal>>,
    pub failures: Vec<Vec<Failure>>,
    /// The configuration selected by the last iteration.
    pub last_selected: Option<usize>,
    /// The event log, oldest first, at most [`LOG_LINES`].
    pub log: Vec<String>,
    pub counts: Counts,
    pub status: Status,
    /// The plan optimizer's result once the search is solved.
    pub optimized: Option<Box<Optimized>>,
    /// The anytime improvement's best plan (validated) and the rounds it completed, once
    /// Improve has run.
    pub improved: Option<(Plan, usize)>,
    /// Whether improvement rounds are running, as far as the UI knows.
    pub improving: bool,
    /// Whether [`Stepper::plan`] is the search's raw plan rather than the optimized one.
    pub show_raw: bool,
    pub elapsed: Duration,
    /// Whether the worker is running freely (Run) rather than waiting for a Step, as far as
    /// the UI knows (set at once by [`Stepper::run`] and [`Stepper::pause`]).
    pub running: bool,
    /// The proposals that still hold a density grid, oldest first: (configuration, index).
    with_density: std::collections::VecDeque<(usize, usize)>,
    /// Commands sent to the worker, and those it has reported on.
    sent: u64,
    acked: u64,
    names: Vec<String>,
    /// Raised when the stepper is dropped (Reset, a new search, closing the editor): the
    /// worker's search polls it inside its queries and stops within milliseconds instead of
    /// finishing an iteration nobody will see.
    cancel: Arc<AtomicBool>,
    /// Engaged by Pause: the worker holds at its next poll, inside an iteration if it is in
    /// one, and goes on unchanged when Step, Run or Improve open it again.
    gate: Arc<PauseGate>,
    /// The worker thread. The UI never joins it (it does not wait for the worker); the tests
    /// do, to see that a dropped stepper's worker ends.
    #[cfg_attr(not(test), allow(dead_code))]
    worker: Option<std::thread::JoinHandle<()>>,
}

impl Drop for Stepper {
    fn drop(&mut self) {
        self.cancel.store(true, Ordering::Relaxed);
        self.gate.wake();
    }
}

impl Stepper {
    /// Starts a worker with a fresh search of `puzzle` (which must be valid) and waits for
    /// nothing: x0 arrives with the first update.
    pub fn start(
        puzzle: Puzzle,
        config: SearchConfig,
        seed: u64,
        ctx: Option<egui::Context>,
    ) -> Self {
        let (tx, cmd_rx) = mpsc::channel();
        let (up_tx, rx) = mpsc::channel();
        let mut search = ForwardSearch::new(puzzle.clone(), config.clone(), seed);
        let cancel = Arc::new(AtomicBool::new(false));
        let gate = Arc::new(PauseGate::default());
        let stop = Stop::never()
            .with_cancel(cancel.clone())
            .with_gate(gate.clone());
        search.set_stop(stop);
        let worker_gate = gate.clone();
        let handle = std::thread::Builder::new()
            .name("subgoal search".into())
            .spawn(move || worker(search, seed, cmd_rx, up_tx, ctx, worker_gate))
            .expect("the search thread starts");
        Self {
            tx,
            rx,
            names: puzzle.objects.iter().map(|o| o.name.clone()).collect(),
            puzzle,
            config,
            seed,
            nodes: Vec::new(),
            proposals: Vec::new(),
            failures: Vec::new(),
            last_selected: None,
            log: Vec::new(),
            with_density: std::collections::VecDeque::new(),
            counts: Counts::default(),
            status: Status::Running,
            optimized: None,
            improved: None,
            improving: false,
            show_raw: false,
            elapsed: Duration::ZERO,
            running: false,
            sent: 0,
            acked: 0,
            cancel,
            gate,
            worker: Some(handle),
        }
    }

    /// One iteration of Alg. 1; when paused inside an iteration, the rest of that iteration.
    pub fn step(&mut self) {
        if self.gate.is_holding() {
            // The Pause sent before stops the worker once this iteration ends.
            self.gate.resume();
            return;
        }
        self.gate.resume();
        if self.status == Status::Running && self.tx.send(Command::Step).is_ok() {
            self.sent += 1;
        }
    }

    /// Iterations one after another until paused, ended, or `budget` more search time is used.
    pub fn run(&mut self, budget: Duration) {
        self.gate.resume();
        if self.status == Status::Running && self.tx.send(Command::Run(budget)).is_ok() {
            self.sent += 1;
            self.running = true;
        }
    }

    /// Once solved: improvement rounds for at most `budget`, or until paused.
    pub fn improve(&mut self, budget: Duration) {
        self.gate.resume();
        if self.raw_plan().is_some() && self.tx.send(Command::Improve(budget)).is_ok() {
            self.sent += 1;
            self.improving = true;
        }
    }

    /// Stops the worker within milliseconds: it holds at its next poll, in the middle of an
    /// iteration if need be, and nothing it has done is lost or changed.
    pub fn pause(&mut self) {
        self.gate.pause();
        if self.tx.send(Command::Pause).is_ok() {
            self.sent += 1;
        }
        self.running = false;
        self.improving = false;
    }

    /// Whether the worker is paused inside an iteration (or an improvement round).
    pub fn held(&self) -> bool {
        self.gate.is_holding()
    }

    /// Whether the worker is busy: running, improving, or with commands not yet reported on.
    pub fn busy(&self) -> bool {
        (self.status == Status::Running && self.running) || self.improving || self.acked < self.sent
    }

    /// The plan shown: the improvement's best, else the optimized plan, or the search's own
    /// with [`Stepper::show_raw`] (or before the optimizer has reported). All passed the
    /// validator.
    pub fn plan(&self) -> Option<&Plan> {
        self.raw_plan()?;
        if self.show_raw {
            return self.raw_plan();
        }
        match (&self.improved, &self.optimized) {
            (Some((p, _)), _) => Some(p),
            (None, Some(o)) => Some(&o.plan),
            _ => self.raw_plan(),
        }
    }

    /// The plan as the search found it, validated by the search.
    pub fn raw_plan(&self) -> Option<&Plan> {
        match &self.status {
            Status::Solved(p) => Some(p),
            _ => None,
        }
    }

    /// Takes in what the worker reported; returns whether anything changed.
    pub fn poll(&mut self) -> bool {
        let mut changed = false;
        while let Ok(u) = self.rx.try_recv() {
            changed = true;
            self.apply(u);
        }
        changed
    }

    fn apply(&mut self, u: Update) {
        self.nodes.extend(u.new_nodes);
        for (n, v) in self.nodes.iter_mut().zip(&u.visits) {
            n.visits = *v;
        }
        self.proposals.resize_with(self.nodes.len(), Vec::new);
        self.failures.resize_with(self.nodes.len(), Vec::new);
        for e in &u.events {
            self.log.push(e.describe(&self.names));
            match e {
                SearchEvent::NodeSelected { node, .. } => self.last_selected = Some(*node),
                SearchEvent::SubgoalsProposed { node, proposal } => {
                    if let Some(p) = self.proposals.get_mut(*node) {
                        if proposal.density.is_some() {
                            self.with_density.push_back((*node, p.len()));
                        }
                        p.push(proposal.clone());
                    }
                }
                SearchEvent::SubproblemFailed { from, failure } => {
                    if let Some(f) = self.failures.get_mut(*from) {
                        f.push(*failure);
                    }
                }
                _ => {}
            }
        }
        while self.with_density.len() > DENSITY_GRIDS {
            if let Some((node, i)) = self.with_density.pop_front()
                && let Some(p) = self.proposals.get_mut(node).and_then(|v| v.get_mut(i))
            {
                p.density = None;
            }
        }
        if self.log.len() > LOG_LINES {
            let cut = self.log.len() - LOG_LINES;
            self.log.drain(..cut);
        }
        self.counts = u.counts;
        self.status = u.status;
        if u.optimized.is_some() {
            self.optimized = u.optimized;
        }
        if u.improved.is_some() {
            self.improved = u.improved;
        }
        self.elapsed = u.elapsed;
        self.acked = u.acked;
        // An update sent before the worker saw the latest command says nothing of it.
        if self.acked == self.sent {
            self.running = u.running;
            self.improving = u.improving;
        }
    }

    /// Waits up to `timeout` for the worker to finish what was asked (tests and scripted
    /// use); returns whether it is idle.
    pub fn wait_idle(&mut self, timeout: Duration) -> bool {
        let end = Instant::now() + timeout;
        loop {
            self.poll();
            // Held at a paused gate counts as idle; once resumed it does not.
            if !self.busy() || (self.held() && self.gate.is_paused()) {
                return true;
            }
            if Instant::now() >= end {
                return false;
            }
            std::thread::sleep(Duration::from_millis(5));
        }
    }
}

/// How long the worker's plan optimizer may take, at most.
const OPTIMIZE_BUDGET: Duration = Duration::from_secs(60);

/// The worker's side of one search: the search, what it has sent, and the run or improvement
/// under way.
struct Worker {
    search: ForwardSearch,
    seed: u64,
    tx: Sender<Update>,
    ctx: Option<egui::Context>,
    /// Configurations sent so far.
    sent: usize,
    elapsed: Duration,
    running: bool,
    acked: u64,
    /// The search time at which the current Run pauses.
    until: Duration,
    /// The optimizer's plan, the first plan of an improvement.
    first: Option<Plan>,
    improver: Option<Improver>,
    /// When the current Improve ends; `None` when not improving.
    improve_until: Option<Instant>,
    /// The Pause gate the search polls; the time held there is not search time.
    gate: Arc<PauseGate>,
}

impl Worker {
    /// Sends an update; returns false once the UI is gone.
    fn report(
        &mut self,
        events: Vec<SearchEvent>,
        optimized: Option<Box<Optimized>>,
        improved: bool,
    ) -> bool {
        let nodes = self.search.nodes();
        let improving = self.improve_until.is_some();
        let u = Update {
            optimized,
            improved: if improved {
                self.improver
                    .as_ref()
                    .map(|i| (i.best().clone(), i.rounds()))
            } else {
                None
            },
            improving,
            new_nodes: nodes[self.sent..].to_vec(),
            visits: nodes.iter().map(|n| n.visits).collect(),
            events,
            counts: self.search.counts(),
            status: self.search.status().clone(),
            elapsed: self.elapsed,
            running: self.running,
            acked: self.acked,
        };
        self.sent = nodes.len();
        let ok = self.tx.send(u).is_ok();
        if let Some(c) = &self.ctx {
            // While running, at most REPAINT_EVERY: drawing every iteration would take CPU
            // from the search for frames nobody can see.
            if self.running || improving {
                c.request_repaint_after(REPAINT_EVERY);
            } else {
                c.request_repaint();
            }
        }
        ok
    }

    /// Takes in a command; returns whether the search should step now.
    fn command(&mut self, cmd: Command) -> bool {
        self.acked += 1;
        match cmd {
            Command::Step => true,
            Command::Run(budget) => {
                self.running = true;
                self.until = self.elapsed.saturating_add(budget);
                true
            }
            Command::Improve(budget) => {
                if let Status::Solved(raw) = self.search.status() {
                    let first = self.first.clone().unwrap_or_else(|| raw.clone());
                    let (puzzle, cfg) = (self.search.puzzle().clone(), self.search.config());
                    let stop = self.search.stop().clone();
                    self.improver.get_or_insert_with(|| {
                        let mut imp = Improver::new(puzzle, cfg.clone(), self.seed, first);
                        imp.set_stop(stop);
                        imp
                    });
                    self.improve_until = Some(Instant::now() + budget);
                }
                false
            }
            Command::Pause => {
                self.running = false;
                self.improve_until = None;
                false
            }
        }
    }

    /// One iteration of Alg. 1, then the optimizer if it solved the puzzle; returns false once
    /// the UI is gone.
    fn step(&mut self) -> bool {
        let (t0, held) = (Instant::now(), self.gate.held());
        let Some(events) = self.search.turn() else {
            self.running = false;
            return self.report(Vec::new(), None, false);
        };
        self.elapsed += t0.elapsed().saturating_sub(self.gate.held() - held);
        if *self.search.status() != Status::Running || self.elapsed >= self.until {
            self.running = false;
        }
        let optimized = match self.search.status() {
            Status::Solved(plan) => {
                let budget = Instant::now() + OPTIMIZE_BUDGET;
                let o = optimize_found(&self.search, plan, self.seed, Some(budget));
                self.first = Some(o.plan.clone());
                Some(Box::new(o))
            }
            _ => None,
        };
        self.report(events, optimized, false)
    }

    /// One improvement round; returns false once the UI is gone.
    fn improve(&mut self) -> bool {
        let (Some(imp), Some(until)) = (&mut self.improver, self.improve_until) else {
            return true;
        };
        let events = imp.step(Some(until));
        if Instant::now() >= until {
            self.improve_until = None;
        }
        self.report(events, None, true)
    }
}

fn worker(
    search: ForwardSearch,
    seed: u64,
    rx: Receiver<Command>,
    tx: Sender<Update>,
    ctx: Option<egui::Context>,
    gate: Arc<PauseGate>,
) {
    let mut w = Worker {
        search,
        seed,
        tx,
        ctx,
        sent: 0,
        elapsed: Duration::ZERO,
        running: false,
        acked: 0,
        until: Duration::MAX,
        first: None,
        improver: None,
        improve_until: None,
        gate,
    };
    if !w.report(Vec::new(), None, false) {
        return;
    }
    loop {
        let busy = w.running || w.improve_until.is_some();
        let cmd = if busy {
            match rx.try_recv() {
                Ok(c) => Some(c),
                Err(TryRecvError::Empty) => None,
                Err(TryRecvError::Disconnected) => return,
            }
        } else {
            match rx.recv() {
                Ok(c) => Some(c),
                Err(_) => return,
            }
        };
        let had_cmd = cmd.is_some();
        let step = match cmd {
            Some(c) => w.command(c),
            None => w.running,
        };
        let ok = if step && *w.search.status() == Status::Running {
            w.step()
        } else if w.improve_until.is_some() {
            w.improve()
        } else if had_cmd {
            w.report(Vec::new(), None, false)
        } else {
            true
        };
        if !ok {
            return;
        }
    }
}

/// The tree of configurations in depth-first order: (node, depth) rows, children in the
/// order they were added.
pub fn tree_rows(nodes: &[Node]) -> Vec<(usize, usize)> {
    let mut children = vec![Vec::new(); nodes.len()];
    let mut roots = Vec::new();
    for (i, n) in nodes.iter().enumerate() {
        match &n.parent {
            Some((p, _)) if *p < nodes.len() => children[*p].push(i),
            _ => roots.push(i),
        }
    }
    let mut out = Vec::with_capacity(nodes.len());
    let mut stack: Vec<(usize, usize)> = roots.into_iter().rev().map(|r| (r, 0)).collect();
    while let Some((n, d)) = stack.pop() {
        out.push((n, d));
        for c in children[n].iter().rev() {
            stack.push((*c, d + 1));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tree_rows_are_depth_first_in_insertion_order() {
        let p = crate::puzzle::load("puzzles/four-blocks.toml".as_ref())
            .unwrap()
            .puzzle;
        let mut s = ForwardSearch::new(p, SearchConfig::default(), 0);
        s.step();
        let nodes = s.nodes();
        let rows = tree_rows(nodes);
        assert_eq!(rows.len(), nodes.len());
        assert_eq!(rows[0], (0, 0));
        for w in rows.windows(2) {
            let (n, d) = w[1];
            let parent = nodes[n].parent.as_ref().map(|(p, _)| *p).unwrap();
            // A row's parent is the nearest row above it one level up.
            let above = rows
                .iter()
                .take_while(|r| r.0 != n)
                .filter(|r| r.1 + 1 == d)
                .last();
            assert_eq!(above.map(|r| r.0), Some(parent));
        }
    }

    #[test]
    fn only_the_latest_proposals_keep_their_density_grid() {
        let p = crate::puzzle::load("puzzles/free-cube.toml".as_ref())
            .unwrap()
            .puzzle;
        let mut st = Stepper::start(p, SearchConfig::default(), 0, None);
        let end = Instant::now() + Duration::from_secs(30);
        while st.nodes.is_empty() && Instant::now() < end {
            st.poll();
            std::thread::sleep(Duration::from_millis(5));
        }
        let grid = std::sync::Arc::new(crate::subgoals::DensityGrid {
            origin: crate::geometry::Vec2::ZERO,
            cell: 0.1,
            width: 2,
            height: 2,
            density: vec![1.0; 4],
            points: vec![crate::geometry::Vec2::ZERO; 4],
        });
        let proposal = |object| Proposal {
            object,
            raw: Vec::new(),
            kept: Vec::new(),
            make_way: 0..0,
            density: Some(grid.clone()),
        };
        let n = DENSITY_GRIDS + 44;
        let events = (0..n)
            .map(|i| SearchEvent::SubgoalsProposed {
                node: 0,
                proposal: proposal(i),
            })
            .collect();
        st.apply(Update {
            new_nodes: Vec::new(),
            visits: vec![0],
            events,
            counts: st.counts,
            status: Status::Running,
            elapsed: Duration::ZERO,
            running: false,
            acked: st.acked,
            optimized: None,
            improved: None,
            improving: false,
        });
        let kept = &st.proposals[0];
        assert_eq!(kept.len(), n, "every proposal is kept");
        let with: Vec<usize> = kept
            .iter()
            .filter(|p| p.density.is_some())
            .map(|p| p.object)
            .collect();
        assert_eq!(
            with,
            (n - DENSITY_GRIDS..n).collect::<Vec<_>>(),
            "the latest keep theirs"
        );
    }

    /// A stepper on `p` once x0 has arrived.
    fn started(p: &Puzzle, seed: u64) -> Stepper {
        let mut st = Stepper::start(p.clone(), SearchConfig::default(), seed, None);
        let end = Instant::now() + Duration::from_secs(30);
        while st.nodes.is_empty() && Instant::now() < end {
            st.poll();
            std::thread::sleep(Duration::from_millis(5));
        }
        assert_eq!(st.nodes.len(), 1, "x0 arrives first");
        st
    }

    /// Runs and pauses at once: the worker holds at its first poll, inside the iteration.
    fn paused_at_once(st: &mut Stepper) {
        st.run(Duration::from_secs(600));
        st.pause();
        let end = Instant::now() + Duration::from_secs(60);
        while !st.held() && Instant::now() < end {
            std::thread::sleep(Duration::from_millis(1));
        }
        assert!(st.held(), "the worker holds inside its first iteration");
    }

    #[test]
    fn a_pause_inside_an_iteration_holds_it_and_changes_nothing() {
        let p = crate::puzzle::load("puzzles/maze-hard.toml".as_ref())
            .unwrap()
            .puzzle;
        // Two iterations, never paused.
        let mut a = started(&p, 5);
        for _ in 0..2 {
            a.step();
            assert!(a.wait_idle(Duration::from_secs(120)));
        }
        assert_eq!(a.counts.iterations, 2);

        // A Run paused at once: the worker holds at its first poll, inside the iteration.
        let mut b = started(&p, 5);
        paused_at_once(&mut b);
        assert!(b.wait_idle(Duration::from_secs(1)), "held counts as idle");
        std::thread::sleep(Duration::from_millis(50));
        b.poll();
        assert!(b.held() && b.nodes.len() == 1, "nothing moves while paused");
        // Step finishes the held iteration (and no more), then one more.
        b.step();
        assert!(b.wait_idle(Duration::from_secs(120)));
        assert!(!b.held());
        assert_eq!(b.counts.iterations, 1, "Step ends the held iteration");
        b.step();
        assert!(b.wait_idle(Duration::from_secs(120)));

        assert_eq!(
            b.nodes, a.nodes,
            "the same configurations, in the same order"
        );
        assert_eq!(b.log, a.log, "the same events");
        let (ca, cb) = (a.counts, b.counts);
        assert_eq!(
            (
                ca.iterations,
                ca.subproblems,
                ca.solved_subproblems,
                ca.solves
            ),
            (
                cb.iterations,
                cb.subproblems,
                cb.solved_subproblems,
                cb.solves
            )
        );
        assert_eq!(cb.sub, ca.sub);
        assert!(b.elapsed < Duration::from_secs(600));
    }

    #[test]
    fn a_reset_ends_a_search_held_inside_its_iteration() {
        let p = crate::puzzle::load("puzzles/maze-hard.toml".as_ref())
            .unwrap()
            .puzzle;
        let mut st = started(&p, 1);
        paused_at_once(&mut st);
        let worker = st.worker.take().expect("a worker");
        // Reset drops the stepper: the held search must end, not wait for a resume forever.
        drop(st);
        let (tx, rx) = mpsc::channel();
        std::thread::spawn(move || tx.send(worker.join().is_ok()));
        assert_eq!(rx.recv_timeout(Duration::from_secs(60)), Ok(true));
    }

    #[test]
    fn a_stepper_steps_once_per_step() {
        let p = crate::puzzle::load("puzzles/free-cube.toml".as_ref())
            .unwrap()
            .puzzle;
        let mut st = Stepper::start(p.clone(), SearchConfig::default(), 3, None);
        let end = Instant::now() + Duration::from_secs(30);
        while st.nodes.is_empty() && Instant::now() < end {
            st.poll();
            std::thread::sleep(Duration::from_millis(5));
        }
        assert_eq!(st.nodes.len(), 1, "x0 arrives first");
        assert_eq!(st.counts.iterations, 0);
        st.step();
        assert!(st.wait_idle(Duration::from_secs(60)));
        assert_eq!(st.counts.iterations, 1);
        assert!(st.plan().is_some(), "the free cube is solved at once");
        let (raw, opt) = (
            st.raw_plan().unwrap().clone(),
            st.optimized.clone().unwrap(),
        );
        assert_eq!(st.plan(), Some(&opt.plan), "the optimized plan is shown");
        assert!(opt.optimized.carries <= raw.carries());
        assert!(opt.optimized.length <= raw.length() + 1e-9);
        crate::plan::validate(&p, &opt.plan).expect("the optimized plan is valid");
        st.show_raw = true;
        assert_eq!(st.plan(), Some(&raw));
    }

    #[test]
    fn a_run_pauses_when_its_budget_is_used() {
        let p = crate::puzzle::load("puzzles/four-blocks.toml".as_ref())
            .unwrap()
            .puzzle;
        let mut st = Stepper::start(p, SearchConfig::default(), 0, None);
        st.run(Duration::ZERO);
        assert!(st.wait_idle(Duration::from_secs(60)));
        assert!(!st.running);
        assert_eq!(st.counts.iterations, 1, "a zero budget runs one iteration");
    }
}
