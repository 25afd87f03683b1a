//! Running one job: a search on a scene with a method, a seed and a time budget.

use std::time::{Duration, Instant};

use crate::improve::Improver;
use crate::optimize::optimize_found;
use crate::plan::validate;
use crate::search::{ForwardSearch, Status};

use super::BenchError;
use super::jobs::{Job, Scene};
use super::runs::{RunRecord, SCHEMA};

/// The machine a bench runs on, as recorded with every run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Machine {
    pub version: String,
    pub host: String,
    pub cpu: String,
}

impl Machine {
    /// This machine: the crate version, the host name and the CPU model (from the OS, or
    /// `unknown`).
    pub fn this() -> Self {
        let host = std::fs::read_to_string("/etc/hostname")
            .ok()
            .map(|s| s.trim().to_string())
            .filter(|s| !s.is_empty())
            .or_else(|| std::env::var("HOSTNAME").ok())
            .unwrap_or_else(|| "unknown".into());
        let cpu = std::fs::read_to_string("/proc/cpuinfo")
            .ok()
            .and_then(|t| {
                t.lines()
                    .find(|l| l.starts_with("model name"))
                    .and_then(|l| l.split_once(':'))
                    .map(|(_, v)| v.trim().to_string())
            })
            .unwrap_or_else(|| "unknown".into());
        Self {
            version: env!("CARGO_PKG_VERSION").to_string(),
            host,
            cpu,
        }
    }
}

/// What a job does after its search, and the search's budget.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JobSettings {
    /// Time budget of the search, seconds.
    pub timeout: f64,
    /// Whether a solved run's plan goes through the plan optimizer.
    pub optimize: bool,
    /// Budget of the anytime improvement after the first plan, seconds (0: none).
    pub improve: f64,
    /// Rounds of the anytime improvement at most (`None`: until its budget runs out).
    pub improve_rounds: Option<usize>,
}

/// Runs one job to its end or its time budget, then, as `settings` say, the plan optimizer on
/// its plan and the anytime improvement. Every plan is validated here once more.
pub fn run_job(
    scene: &Scene,
    job: &Job,
    settings: &JobSettings,
    machine: &Machine,
) -> Result<RunRecord, BenchError> {
    let (timeout, optimize) = (settings.timeout, settings.optimize);
    let cfg = job.method.config();
    let t0 = Instant::now();
    let mut search = ForwardSearch::new(scene.puzzle.clone(), cfg, job.seed);
    let status = search
        .run(Some(t0 + Duration::from_secs_f64(timeout)), |_| {})
        .clone();
    let time = t0.elapsed().as_secs_f64();
    let counts = search.counts();
    let invalid = |e: crate::plan::PlanError| BenchError::InvalidPlan {
        scene: scene.name.clone(),
        method: job.method.to_string(),
        seed: job.seed,
        reason: e.to_string(),
    };
    let mut quality = None;
    let mut optimize_time = 0.0;
    let mut optimized = None;
    let (mut rounds, mut improvements) = (0, 0);
    let outcome = match &status {
        Status::Solved(plan) => {
            let raw = validate(&scene.puzzle, plan).map_err(invalid)?;
            let mut done = (raw.carries, raw.length);
            if optimize {
                // The optimizer gets a budget of its own, as long as the search's.
                let budget = Instant::now() + Duration::from_secs_f64(timeout);
                let o = optimize_found(&search, plan, job.seed, Some(budget));
                optimize_time = o.time.as_secs_f64();
                let s = validate(&scene.puzzle, &o.plan).map_err(invalid)?;
                done = (s.carries, s.length);
                optimized = Some(o.plan);
            }
            let first = done;
            if settings.improve > 0.0 {
                let t = Instant::now() + Duration::from_secs_f64(settings.improve);
                let start = optimized.unwrap_or_else(|| plan.clone());
                let mut imp = Improver::new(
                    scene.puzzle.clone(),
                    search.config().clone(),
                    job.seed,
                    start,
                );
                imp.run(Some(t), settings.improve_rounds, || false, |_| {});
                let s = validate(&scene.puzzle, imp.best()).map_err(invalid)?;
                done = (s.carries, s.length);
                (rounds, improvements) = (imp.rounds(), imp.improvements());
            }
            quality = Some((raw.carries, raw.length, done.0, done.1, first));
            "solved"
        }
        Status::Exhausted if search.unsolvable().is_some() => "unsolvable",
        Status::Exhausted => "exhausted",
        Status::Capped => "capped",
        Status::Running => "timeout",
    };
    let solved = quality.is_some();
    Ok(RunRecord {
        schema: SCHEMA,
        scene: scene.name.clone(),
        file: scene.file.display().to_string(),
        file_hash: scene.hash.clone(),
        method: job.method.to_string(),
        run: job.run,
        seed: job.seed,
        solved,
        outcome: outcome.to_string(),
        time,
        subgoal_time: counts.subgoal_time.as_secs_f64(),
        timeout,
        iterations: counts.iterations,
        subproblems: counts.subproblems,
        configurations: search.nodes().len(),
        length: quality.map(|q| q.3),
        carries: quality.map(|q| q.2),
        length_raw: quality.map(|q| q.1),
        carries_raw: quality.map(|q| q.0),
        optimize_time,
        length_optimized: quality.map(|q| q.4.1),
        carries_optimized: quality.map(|q| q.4.0),
        improve: settings.improve,
        improve_rounds: rounds,
        improvements,
        obstacles: scene.obstacles,
        occluded: scene.occluded,
        version: machine.version.clone(),
        host: machine.host.clone(),
        cpu: machine.cpu.clone(),
    })
}
