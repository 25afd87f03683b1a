//! `subgoal replay`: record an existing plan to a Rerun file.

use std::path::PathBuf;

use subgoal::plan::{Plan, validate};
use subgoal::puzzle;

/// Record a plan (docs/plan-format.md) as an animation in a Rerun file.
///
/// The plan is checked by the validator first; an invalid plan is reported and not recorded.
/// Exits 0 when written, 1 when the plan is invalid, 2 on unreadable input.
#[derive(clap::Args)]
#[command(
    after_help = "Example:\n  subgoal replay puzzles/free-cube.toml --plan tests/data/free-cube-plan.json --rerun /tmp/free-cube.rrd"
)]
pub struct Args {
    /// The puzzle (.toml or .g).
    puzzle: PathBuf,
    #[command(flatten)]
    load: super::load::LoadArgs,
    /// The plan (JSON).
    #[arg(long)]
    plan: PathBuf,
    /// The recording to write.
    #[arg(long, value_name = "OUT.rrd")]
    rerun: PathBuf,
}

pub fn run(args: Args) -> anyhow::Result<u8> {
    let loaded = args.load.load(&args.puzzle)?;
    let p = loaded.puzzle;
    let plan = Plan::load(&args.plan)?;
    if let Err(e) = validate(&p, &plan) {
        out!("invalid plan, not recorded: {e}");
        return Ok(1);
    }
    record(&p, &plan, &args.rerun)?;
    out!("wrote {}", args.rerun.display());
    Ok(0)
}

#[cfg(feature = "rerun")]
fn record(p: &puzzle::Puzzle, plan: &Plan, out: &std::path::Path) -> anyhow::Result<()> {
    let mut r = subgoal::recording::Recorder::create(out, p, None)?;
    r.plan(plan)?;
    r.close()?;
    Ok(())
}

#[cfg(not(feature = "rerun"))]
fn record(_p: &puzzle::Puzzle, _plan: &Plan, _out: &std::path::Path) -> anyhow::Result<()> {
    anyhow::bail!("this build of subgoal has no Rerun support: build it with the `rerun` feature")
}
