//! `subgoal.solve`, `subgoal.ForwardSearch` (Alg. 1 one iteration at a time), its events as
//! dicts, and `subgoal.record`.
//!
//! `solve` runs the search, the optimizer and each improvement round without the GIL on a
//! thread of their own while the calling thread checks for signals ([`crate::watch`]): Ctrl-C
//! raises `KeyboardInterrupt` within milliseconds, also inside an iteration. A stepped
//! `ForwardSearch.step()` runs its one iteration to its end.

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use subgoal::motion::Planner;
use subgoal::search::{ImproveSource, Method, SearchConfig, SearchEvent, Status};
use subgoal::stop::Stop;

use crate::plan::Plan;
use crate::puzzle::Puzzle;
use crate::watch::watched;
use crate::{PlanError, load_err};

/// The search configuration from the keyword arguments, as `subgoal solve` builds it from its
/// flags.
fn config(
    method: &str,
    filter: bool,
    prio: bool,
    reject: bool,
    planner: &str,
) -> PyResult<SearchConfig> {
    let method: Method = method
        .parse()
        .map_err(|e: subgoal::search::UnknownName| PyValueError::new_err(e.to_string()))?;
    let planner = <Planner as clap::ValueEnum>::from_str(planner, false).map_err(|_| {
        PyValueError::new_err(format!(
            "unknown planner '{planner}': expected one of exact, lattice, rrt"
        ))
    })?;
    Ok(SearchConfig::with_switches(
        method, filter, prio, reject, planner,
    ))
}

/// The puzzle with a demonstration file's Hum subgoals added, if one is given.
fn with_demos(puzzle: &Puzzle, demos: Option<PathBuf>) -> PyResult<subgoal::puzzle::Puzzle> {
    let mut p = puzzle.inner.clone();
    if let Some(d) = demos {
        subgoal::puzzle::Demos::load(&d)
            .and_then(|demos| demos.apply(&mut p, &d))
            .map_err(load_err)?;
    }
    Ok(p)
}

fn status_name(s: &Status) -> &'static str {
    match s {
        Status::Solved(_) => "solved",
        Status::Exhausted => "exhausted",
        Status::Capped => "capped",
        Status::Running => "running",
    }
}

fn counts<'py>(
    py: Python<'py>,
    s: &subgoal::search::ForwardSearch,
) -> PyResult<Bound<'py, PyDict>> {
    let c = s.counts();
    let d = PyDict::new(py);
    d.set_item("iterations", c.iterations)?;
    d.set_item("subproblems", c.subproblems)?;
    d.set_item("solved_subproblems", c.solved_subproblems)?;
    d.set_item("solves", c.solves)?;
    d.set_item("configurations", s.nodes().len())?;
    d.set_item("motion_queries", c.sub.motion_queries)?;
    d.set_item("subgoal_time", c.subgoal_time.as_secs_f64())?;
    Ok(d)
}

/// What `solve` returns.
#[pyclass(module = "subgoal", frozen)]
pub struct SolveResult {
    /// True when a plan was found (it passed the validator).
    #[pyo3(get)]
    solved: bool,
    /// `"solved"`, `"unsolvable"` (proven from the walls before any search), `"exhausted"` (no
    /// configuration left), `"capped"` (stopped at `max_configurations`) or `"timeout"`.
    #[pyo3(get)]
    status: &'static str,
    /// Why the puzzle cannot be solved, when status is `"unsolvable"`; else None.
    #[pyo3(get)]
    unsolvable: Option<String>,
    /// The plan (optimized unless `optimize=False`), or None.
    #[pyo3(get)]
    plan: Option<Plan>,
    /// The plan as the search found it, before the optimizer, or None.
    #[pyo3(get)]
    raw_plan: Option<Plan>,
    /// Seconds the plan optimizer took (0 when it did not run).
    #[pyo3(get)]
    optimize_time: f64,
    /// The anytime improvement's better plans, in order, as `Improved` event dicts (empty when
    /// `improve=0` or nothing better was found); `plan` is the last one's.
    #[pyo3(get)]
    improvements: Py<PyList>,
    /// Improvement rounds completed.
    #[pyo3(get)]
    improve_rounds: usize,
    /// The search's counts: iterations, subproblems, solved_subproblems, solves,
    /// configurations, motion_queries, subgoal_time (seconds).
    #[pyo3(get)]
    counts: Py<PyDict>,
    /// Seconds the search took.
    #[pyo3(get)]
    time: f64,
    /// The seed the search ran with.
    #[pyo3(get)]
    seed: u64,
}

#[pymethods]
impl SolveResult {
    fn __repr__(&self) -> String {
        match &self.plan {
            Some(p) => format!(
                "SolveResult(solved, {} pick-places, {:.3} m, {:.3} s)",
                p.inner.carries(),
                p.inner.length(),
                self.time
            ),
            None => format!("SolveResult({}, {:.3} s)", self.status, self.time),
        }
    }
}

/// Plans `puzzle` with the forward subproblem search (or `method="mbts"`, the baseline alone)
/// and returns a `SolveResult`. The same seed gives the same plan as `subgoal solve --seed`.
/// `timeout` is in seconds; `demos` is a demonstration file of Hum subgoals; `rerun` a path to
/// record the search and its plan to, as `subgoal solve --rerun` does. `improve` seconds of
/// anytime improvement follow the first plan, at most `improve_rounds` rounds, as
/// `subgoal solve --improve --improve-rounds` do. The search stops unsolved, status
/// `"capped"`, once it holds `max_configurations` configurations (`--max-configurations`).
/// A puzzle whose walls prove it cannot be solved ends at once with status `"unsolvable"` and
/// the reason in `SolveResult.unsolvable`, unless `prove=False` (`--no-prove`).
#[pyfunction]
#[pyo3(signature = (puzzle, method = "rnd", seed = 0, timeout = 60.0, filter = true, prio = true, reject = true, planner = "exact", demos = None, rerun = None, optimize = true, improve = 0.0, improve_rounds = None, max_configurations = subgoal::limits::DEFAULT_MAX_CONFIGURATIONS, prove = true))]
#[allow(clippy::too_many_arguments)]
pub fn solve(
    py: Python<'_>,
    puzzle: &Puzzle,
    method: &str,
    seed: u64,
    timeout: f64,
    filter: bool,
    prio: bool,
    reject: bool,
    planner: &str,
    demos: Option<PathBuf>,
    rerun: Option<PathBuf>,
    optimize: bool,
    improve: f64,
    improve_rounds: Option<usize>,
    max_configurations: usize,
    prove: bool,
) -> PyResult<SolveResult> {
    if max_configurations == 0 {
        return Err(PyValueError::new_err(
            "max_configurations must be at least 1 (x0 itself)",
        ));
    }
    if !(timeout.is_finite() && timeout > 0.0) {
        return Err(PyValueError::new_err(format!(
            "timeout must be a positive number of seconds, got {timeout}"
        )));
    }
    if !(improve.is_finite() && improve >= 0.0) {
        return Err(PyValueError::new_err(format!(
            "improve must be zero or a positive number of seconds, got {improve}"
        )));
    }
    let mut cfg = config(method, filter, prio, reject, planner)?;
    cfg.max_configurations = max_configurations;
    cfg.prove = prove;
    let p = with_demos(puzzle, demos)?;
    let t0 = Instant::now();
    let deadline = t0 + Duration::from_secs_f64(timeout);
    let mut rec = match &rerun {
        Some(path) => Some(
            subgoal::recording::Recorder::create(path, &p, Some(cfg.method))
                .map_err(|e| PyRuntimeError::new_err(e.to_string()))?,
        ),
        None => None,
    };
    let mut search = subgoal::search::ForwardSearch::new(p.clone(), cfg, seed);
    let cancel = Arc::new(AtomicBool::new(false));
    search.set_stop(Stop::at(Some(deadline)).with_cancel(cancel.clone()));
    let (run, mut interrupted) = watched(py, &cancel, || -> Result<(), String> {
        while *search.status() == Status::Running && !search.stop().stopped() {
            for e in search.step() {
                if let Some(r) = rec.as_mut() {
                    r.on_event(&e, search.nodes()).map_err(|e| e.to_string())?;
                }
            }
        }
        Ok(())
    });
    run.map_err(PyRuntimeError::new_err)?;
    let search_time = t0.elapsed().as_secs_f64();
    let mut status = search.status().clone();
    let mut raw_plan = None;
    let mut optimize_time = 0.0;
    if let Status::Solved(raw) = &status
        && optimize
        && interrupted.is_none()
    {
        // As `subgoal solve` does: a budget of its own as long as the search's.
        let budget = Instant::now() + Duration::from_secs_f64(timeout);
        let (o, signal) = watched(py, &cancel, || {
            subgoal::optimize::optimize_found(&search, raw, seed, Some(budget))
        });
        interrupted = interrupted.or(signal);
        optimize_time = o.time.as_secs_f64();
        raw_plan = Some(Plan { inner: raw.clone() });
        status = Status::Solved(o.plan);
    }
    let improvements = PyList::empty(py);
    let mut rounds = 0;
    if let Status::Solved(first) = &status
        && improve > 0.0
        && interrupted.is_none()
    {
        // Round by round, so that Ctrl-C is seen between rounds.
        let names: Vec<String> = p.objects.iter().map(|o| o.name.clone()).collect();
        let until = Instant::now() + Duration::from_secs_f64(improve);
        let mut imp = subgoal::improve::Improver::new(
            p.clone(),
            search.config().clone(),
            seed,
            first.clone(),
        );
        imp.set_stop(Stop::never().with_cancel(cancel.clone()));
        while Instant::now() < until && improve_rounds.is_none_or(|m| imp.rounds() < m) {
            let (events, signal) = watched(py, &cancel, || imp.step(Some(until)));
            if let Some(e) = signal {
                interrupted = Some(e);
                break;
            }
            for e in &events {
                if let Some(r) = rec.as_mut() {
                    r.on_event(e, search.nodes())
                        .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
                }
                improvements.append(event_dict(py, e, &names)?)?;
            }
            if let Err(e) = py.check_signals() {
                interrupted = Some(e);
                break;
            }
        }
        rounds = imp.rounds();
        status = Status::Solved(imp.best().clone());
    }
    if let Some(r) = rec.as_mut() {
        r.finish(search.nodes(), &status)
            .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    }
    if let Some(e) = interrupted {
        return Err(e);
    }
    let plan = match &status {
        Status::Solved(plan) => {
            subgoal::plan::validate(&p, plan).map_err(|e| {
                PlanError::new_err(format!("internal error: the plan found is invalid: {e}"))
            })?;
            Some(Plan {
                inner: plan.clone(),
            })
        }
        _ => None,
    };
    Ok(SolveResult {
        solved: plan.is_some(),
        status: match status {
            Status::Running => "timeout",
            Status::Exhausted if search.unsolvable().is_some() => "unsolvable",
            ref s => status_name(s),
        },
        unsolvable: search.unsolvable().map(ToString::to_string),
        raw_plan: raw_plan.or_else(|| plan.clone()),
        plan,
        optimize_time,
        improvements: improvements.unbind(),
        improve_rounds: rounds,
        counts: counts(py, &search)?.unbind(),
        time: search_time,
        seed,
    })
}

/// Optimizes a valid `plan` of `puzzle` as `solve` does after a search (fewer pick-places, a
/// shorter path; docs/planner.md), with the default motion settings, and returns the new plan
/// (validated). The same plan and seed give the same result. `PlanError` if `plan` is invalid.
#[pyfunction]
#[pyo3(signature = (puzzle, plan, seed = 0, timeout = 60.0))]
pub fn optimize(
    py: Python<'_>,
    puzzle: &Puzzle,
    plan: &Plan,
    seed: u64,
    timeout: f64,
) -> PyResult<Plan> {
    if !(timeout.is_finite() && timeout > 0.0) {
        return Err(PyValueError::new_err(format!(
            "timeout must be a positive number of seconds, got {timeout}"
        )));
    }
    subgoal::plan::validate(&puzzle.inner, &plan.inner)
        .map_err(|e| PlanError::new_err(e.to_string()))?;
    let task = subgoal::task::Task::new(puzzle.inner.clone());
    let cfg = subgoal::optimize::OptimizeConfig::default();
    let deadline = Instant::now() + Duration::from_secs_f64(timeout);
    let o =
        py.detach(|| subgoal::optimize::optimize(&task, &plan.inner, &cfg, seed, Some(deadline)));
    Ok(Plan { inner: o.plan })
}

/// Writes `plan` (a `Plan` or a solved `SolveResult`) for `puzzle` as an animation in a Rerun
/// file, as `subgoal replay` does; the plan is validated first (`PlanError` if it fails).
#[pyfunction]
pub fn record(puzzle: &Puzzle, plan: &Bound<'_, PyAny>, path: PathBuf) -> PyResult<()> {
    let plan: Plan = if let Ok(p) = plan.cast::<Plan>() {
        p.get().clone()
    } else if let Ok(r) = plan.cast::<SolveResult>() {
        r.get()
            .plan
            .clone()
            .ok_or_else(|| PyValueError::new_err("the result has no plan: it is not solved"))?
    } else {
        return Err(pyo3::exceptions::PyTypeError::new_err(
            "record() takes a Plan or a SolveResult",
        ));
    };
    subgoal::plan::validate(&puzzle.inner, &plan.inner)
        .map_err(|e| PlanError::new_err(e.to_string()))?;
    let mut r = subgoal::recording::Recorder::create(&path, &puzzle.inner, None)
        .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    r.plan(&plan.inner)
        .and_then(|()| r.close())
        .map_err(|e| PyRuntimeError::new_err(e.to_string()))
}

/// The forward search of Alg. 1, stepped from Python: each `step()` runs one iteration and
/// returns its events as dicts (the same events the editor's stepper and the recorder consume).
#[pyclass(module = "subgoal")]
pub struct ForwardSearch {
    inner: subgoal::search::ForwardSearch,
    names: Vec<String>,
}

#[pymethods]
impl ForwardSearch {
    #[new]
    #[pyo3(signature = (puzzle, method = "rnd", seed = 0, filter = true, prio = true, reject = true, planner = "exact", demos = None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        puzzle: &Puzzle,
        method: &str,
        seed: u64,
        filter: bool,
        prio: bool,
        reject: bool,
        planner: &str,
        demos: Option<PathBuf>,
    ) -> PyResult<Self> {
        let cfg = config(method, filter, prio, reject, planner)?;
        let p = with_demos(puzzle, demos)?;
        let names = p.objects.iter().map(|o| o.name.clone()).collect();
        Ok(ForwardSearch {
            inner: subgoal::search::ForwardSearch::new(p, cfg, seed),
            names,
        })
    }

    /// Runs one iteration (without the GIL) and returns its events: dicts with `kind` (the
    /// event's name, e.g. `"SubproblemSolved"`), `text` (one line for people) and the event's
    /// fields (`node`, `object`, `z`, `plan`, ...). An empty list once the search has ended.
    fn step<'py>(&mut self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        if *self.inner.status() != Status::Running {
            return Ok(Vec::new());
        }
        let inner = &mut self.inner;
        let events = py.detach(|| inner.step());
        events
            .iter()
            .map(|e| event_dict(py, e, &self.names))
            .collect()
    }

    /// `"running"`, `"solved"`, `"exhausted"` or `"capped"`.
    #[getter]
    fn status(&self) -> &'static str {
        status_name(self.inner.status())
    }

    /// The plan once solved, else None.
    #[getter]
    fn plan(&self) -> Option<Plan> {
        match self.inner.status() {
            Status::Solved(p) => Some(Plan { inner: p.clone() }),
            _ => None,
        }
    }

    /// The search's counts, as in `SolveResult.counts`.
    #[getter]
    fn counts<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        counts(py, &self.inner)
    }
}

fn xy(v: &subgoal::geometry::Vec2) -> (f64, f64) {
    (v.x, v.y)
}

/// One search event as a dict.
fn event_dict<'py>(
    py: Python<'py>,
    e: &SearchEvent,
    names: &[String],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let name = |o: &usize| names.get(*o).cloned().unwrap_or_default();
    d.set_item("text", e.describe(names))?;
    let kind = match e {
        SearchEvent::NodeSelected {
            node,
            score,
            visits,
        } => {
            d.set_item("node", node)?;
            d.set_item("score", score)?;
            d.set_item("visits", visits)?;
            "NodeSelected"
        }
        SearchEvent::SolveTried { node, result } => {
            d.set_item("node", node)?;
            d.set_item("solved", result.is_ok())?;
            d.set_item("reason", result.as_ref().err().map(|r| r.to_string()))?;
            "SolveTried"
        }
        SearchEvent::Unreachable { node, object } => {
            d.set_item("node", node)?;
            d.set_item("object", name(object))?;
            "Unreachable"
        }
        SearchEvent::SubgoalsProposed { node, proposal } => {
            d.set_item("node", node)?;
            d.set_item("object", name(&proposal.object))?;
            d.set_item("raw", proposal.raw.iter().map(xy).collect::<Vec<_>>())?;
            d.set_item("kept", proposal.kept.iter().map(xy).collect::<Vec<_>>())?;
            "SubgoalsProposed"
        }
        SearchEvent::SubproblemSolved {
            from,
            to,
            object,
            z,
            ..
        } => {
            d.set_item("from", from)?;
            d.set_item("to", to)?;
            d.set_item("object", name(object))?;
            d.set_item("z", xy(z))?;
            "SubproblemSolved"
        }
        SearchEvent::SubproblemFailed { from, failure } => {
            d.set_item("from", from)?;
            d.set_item("object", name(&failure.object))?;
            d.set_item("z", xy(&failure.z))?;
            d.set_item("reason", failure.reason.to_string())?;
            "SubproblemFailed"
        }
        SearchEvent::Rejected { from, object, z } => {
            d.set_item("from", from)?;
            d.set_item("object", name(object))?;
            d.set_item("z", xy(z))?;
            "Rejected"
        }
        SearchEvent::NoWay { from, object, z } => {
            d.set_item("from", from)?;
            d.set_item("object", name(object))?;
            d.set_item("z", xy(z))?;
            "NoWay"
        }
        SearchEvent::Unsolvable { reason } => {
            d.set_item("reason", reason)?;
            "Unsolvable"
        }
        SearchEvent::Solved { node, plan } => {
            d.set_item("node", node)?;
            d.set_item(
                "plan",
                Plan {
                    inner: plan.clone(),
                },
            )?;
            "Solved"
        }
        SearchEvent::InvalidPlan { node, reason } => {
            d.set_item("node", node)?;
            d.set_item("reason", reason)?;
            "InvalidPlan"
        }
        SearchEvent::Exhausted => "Exhausted",
        SearchEvent::Capped { configurations } => {
            d.set_item("configurations", configurations)?;
            "Capped"
        }
        SearchEvent::Improved(i) => {
            d.set_item("round", i.round)?;
            d.set_item("carries", i.carries)?;
            d.set_item("length", i.length)?;
            let source = match i.source {
                ImproveSource::Restart { seed } => format!("restart {seed}"),
                ImproveSource::Skeleton { max_depth } => format!("skeleton {max_depth}"),
            };
            d.set_item("source", source)?;
            d.set_item(
                "plan",
                Plan {
                    inner: i.plan.clone(),
                },
            )?;
            "Improved"
        }
    };
    d.set_item("kind", kind)?;
    Ok(d)
}
