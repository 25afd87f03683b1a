//! `subgoal solve`: plan a puzzle with the forward subproblem search (or the baseline alone).

use std::path::PathBuf;
use std::time::{Duration, Instant};

use subgoal::improve::Improver;
use subgoal::motion::Planner;
use subgoal::optimize::Quality;
use subgoal::plan::{Plan, Segment, validate};
use subgoal::search::{ForwardSearch, Method, SearchConfig, Status};
use subgoal::stop::Stop;

/// Solve a puzzle (.toml or .g) and print the plan as actions.
///
/// Every plan printed has passed the independent validator. The same seed gives the same plan.
/// Exits 0 when solved, 1 when not solved within the budget, 2 on bad input.
#[derive(clap::Args)]
#[command(
    after_help = "Example:\n  subgoal solve puzzles/walled-goal.toml --seed 3 --timeout 30 --plan-out /tmp/plan.json"
)]
pub struct Args {
    /// The puzzle (.toml or .g).
    puzzle: PathBuf,
    #[command(flatten)]
    load: super::load::LoadArgs,
    /// Where subgoals come from: rnd, btl, hum, or mbts for the baseline alone.
    #[arg(long, value_enum, default_value_t = Method::Rnd)]
    method: Method,
    /// Do not filter subgoal candidates by score.
    #[arg(long)]
    no_filter: bool,
    /// Select configurations at random instead of by score.
    #[arg(long)]
    no_prio: bool,
    /// Do not reject similar configurations.
    #[arg(long)]
    no_reject: bool,
    /// Seed of the search's random number generator.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Time budget, seconds.
    #[arg(long, default_value_t = 60.0)]
    timeout: f64,
    /// Motion planner: exact (shortest paths over the tangent graph, complete; the default),
    /// lattice (A* on scene-aligned lattices) or rrt (RRT-Connect).
    #[arg(long, value_enum, default_value_t = Planner::Exact)]
    planner: Planner,
    /// A demonstration file with Hum subgoals for the scene (see docs/puzzle-format.md).
    #[arg(long)]
    demos: Option<PathBuf>,
    /// Report the plan as the search found it, without the plan optimizer.
    #[arg(long)]
    no_optimize: bool,
    /// Search even when the walls prove the puzzle cannot be solved (by default `solve` then
    /// ends at once, exit 1, with the reason; docs/planner.md).
    #[arg(long)]
    no_prove: bool,
    /// After the first plan, keep looking for better plans (fewer pick-places, then shorter)
    /// for this many seconds: the anytime improvement (docs/planner.md). 0: off.
    #[arg(long, value_name = "S", default_value_t = 0.0)]
    improve: f64,
    /// Stop the improvement after this many rounds, so that the result does not depend on the
    /// machine's speed (the improvement's budget still applies).
    #[arg(long, value_name = "N")]
    improve_rounds: Option<usize>,
    /// The most configurations the search may keep; reaching it stops the search unsolved
    /// ("stopped at the cap"). Bounds its memory (docs/limits.md).
    #[arg(long, value_name = "N", default_value_t = subgoal::limits::DEFAULT_MAX_CONFIGURATIONS)]
    max_configurations: usize,
    /// Print every event of the search as it happens.
    #[arg(short, long)]
    verbose: bool,
    /// Write the plan as JSON (docs/plan-format.md).
    #[arg(long)]
    plan_out: Option<PathBuf>,
    /// Record the search and its plan to a Rerun file (docs/recording.md), also when the
    /// search fails.
    #[arg(long, value_name = "OUT.rrd")]
    rerun: Option<PathBuf>,
}

/// The search configuration the flags describe.
fn config(args: &Args) -> SearchConfig {
    let mut cfg = SearchConfig::with_switches(
        args.method,
        !args.no_filter,
        !args.no_prio,
        !args.no_reject,
        args.planner,
    );
    cfg.max_configurations = args.max_configurations;
    cfg.prove = !args.no_prove;
    cfg
}

fn describe(plan: &Plan) -> Vec<String> {
    let mut out = Vec::new();
    for seg in &plan.segments {
        if let Segment::Carry {
            object,
            grasp,
            path,
        } = seg
        {
            let start = path.first().copied().unwrap_or([0.0, 0.0]);
            let end = path.last().copied().unwrap_or(start);
            let angle = (-grasp[1]).atan2(-grasp[0]).to_degrees();
            let at = [end[0] + grasp[0], end[1] + grasp[1]];
            out.push(format!(
                "pick {object} from {angle:.0} deg (agent at ({:.3}, {:.3})), place it at ({:.3}, {:.3})",
                start[0], start[1], at[0], at[1]
            ));
        }
    }
    out
}

pub fn run(args: Args) -> anyhow::Result<u8> {
    if !(args.timeout.is_finite() && args.timeout > 0.0) {
        anyhow::bail!(
            "--timeout must be a positive number of seconds, got {}",
            args.timeout
        );
    }
    let loaded = args.load.load(&args.puzzle)?;
    let mut p = loaded.puzzle;
    if let Some(d) = &args.demos {
        subgoal::puzzle::Demos::load(d)?.apply(&mut p, d)?;
    }
    if args.max_configurations == 0 {
        anyhow::bail!("--max-configurations must be at least 1 (x0 itself)");
    }
    if !(args.improve.is_finite() && args.improve >= 0.0) {
        anyhow::bail!(
            "--improve must be zero or a positive number of seconds, got {}",
            args.improve
        );
    }
    let cfg = config(&args);
    let name = cfg.name();
    let t0 = Instant::now();
    let method = cfg.method;
    let mut search = ForwardSearch::new(p.clone(), cfg, args.seed);
    let names: Vec<String> = p.objects.iter().map(|o| o.name.clone()).collect();
    let mut recorder = super::recording::start(args.rerun.as_deref(), &p, Some(method))?;
    let deadline = t0 + Duration::from_secs_f64(args.timeout);
    let interrupted = super::interrupt::flag();
    // Polled inside every query: the timeout and Ctrl-C take effect within milliseconds.
    search.set_stop(Stop::at(Some(deadline)).with_cancel(interrupted.clone()));
    search.run_observed(|e, nodes| {
        if args.verbose {
            err!(
                "[{:8.3} s] {}",
                t0.elapsed().as_secs_f64(),
                e.describe(&names)
            );
        }
        super::recording::event(&mut recorder, e, nodes)
    })?;
    let mut status = search.status().clone();
    let search_secs = t0.elapsed().as_secs_f64();
    // The plan optimizer (docs/planner.md), with a budget of its own as long as the search's.
    let mut optimized = None;
    if let Status::Solved(plan) = &status
        && !args.no_optimize
    {
        let budget = Instant::now() + Duration::from_secs_f64(args.timeout);
        let o = subgoal::optimize::optimize_found(&search, plan, args.seed, Some(budget));
        status = Status::Solved(o.plan.clone());
        optimized = Some(o);
    }
    // The anytime improvement, with its own budget.
    let mut improved = None;
    if let Status::Solved(plan) = &status
        && args.improve > 0.0
        && !interrupted.load(std::sync::atomic::Ordering::Relaxed)
    {
        let t = Instant::now();
        let budget = t + Duration::from_secs_f64(args.improve);
        let mut imp = Improver::new(p.clone(), search.config().clone(), args.seed, plan.clone());
        let stop = || interrupted.load(std::sync::atomic::Ordering::Relaxed);
        let mut failed = None;
        imp.run(Some(budget), args.improve_rounds, stop, |e| {
            if args.verbose {
                err!(
                    "[{:8.3} s] {}",
                    t0.elapsed().as_secs_f64(),
                    e.describe(&names)
                );
            }
            if failed.is_none()
                && let Err(err) = super::recording::event(&mut recorder, e, search.nodes())
            {
                failed = Some(err);
            }
        });
        if let Some(err) = failed {
            return Err(err);
        }
        let first = Quality::of(plan);
        improved = Some((imp.rounds(), imp.improvements(), t.elapsed(), first));
        status = Status::Solved(imp.best().clone());
    }
    super::recording::finish(&mut recorder, search.nodes(), &status)?;
    if interrupted.load(std::sync::atomic::Ordering::Relaxed) && status == Status::Running {
        err!("interrupted");
        return Ok(super::interrupt::EXIT_INTERRUPTED);
    }
    let secs = search_secs;
    let c = search.counts();
    let counts = format!(
        "{} iterations, {} subproblems ({} solved), {} configurations, {:.3} s",
        c.iterations,
        c.subproblems,
        c.solved_subproblems,
        search.nodes().len(),
        secs
    );
    match status {
        Status::Solved(plan) => {
            // Re-checked here too: the binary reports nothing the validator has not accepted.
            let summary = validate(&p, &plan)
                .map_err(|e| anyhow::anyhow!("internal error: the plan found is invalid: {e}"))?;
            out!("solved {} with {name} (seed {}):", p.name, args.seed);
            for (k, line) in describe(&plan).iter().enumerate() {
                out!("  {}. {line}", k + 1);
            }
            out!(
                "path length {:.3} m, {} pick-places",
                summary.length,
                summary.carries
            );
            out!("{counts}");
            if let Some(o) = &optimized {
                out!(
                    "raw plan: path length {:.3} m, {} pick-places; optimized in {:.3} s ({} removed, {} merged, {} re-placed, {} regrasped{})",
                    o.raw.length,
                    o.raw.carries,
                    o.time.as_secs_f64(),
                    o.accepted[0],
                    o.accepted[1],
                    o.accepted[2],
                    o.accepted[3],
                    if o.cut_short {
                        ", cut short by the budget"
                    } else {
                        ""
                    }
                );
            }
            if let Some((rounds, n, time, first)) = improved {
                out!(
                    "improved {n} times in {rounds} rounds ({:.3} s) from path length {:.3} m, {} pick-places",
                    time.as_secs_f64(),
                    first.length,
                    first.carries
                );
            }
            if let Some(out) = &args.plan_out {
                plan.save(out)?;
                err!("wrote {}", out.display());
            }
            Ok(0)
        }
        Status::Exhausted if search.unsolvable().is_some() => {
            let reason = search
                .unsolvable()
                .map(ToString::to_string)
                .unwrap_or_default();
            out!("not solved: {} cannot be solved: {reason}", p.name);
            out!("{counts}");
            Ok(1)
        }
        Status::Exhausted => {
            out!(
                "not solved: {} with {name} (seed {}) exhausted its configurations",
                p.name,
                args.seed
            );
            out!("{counts}");
            Ok(1)
        }
        Status::Capped => {
            out!(
                "not solved: {} with {name} (seed {}) stopped at the cap of {} configurations (--max-configurations)",
                p.name,
                args.seed,
                search.nodes().len()
            );
            out!("{counts}");
            Ok(1)
        }
        Status::Running => {
            out!(
                "not solved: {} with {name} (seed {}) ran out of time ({} s)",
                p.name,
                args.seed,
                args.timeout
            );
            out!("{counts}");
            Ok(1)
        }
    }
}
