//! `subgoal validate`: re-check a plan file against a puzzle.

use std::path::PathBuf;

use subgoal::plan::{self, Plan};

/// Re-check a plan (JSON, see docs/plan-format.md) against a puzzle with the independent
/// validator.
///
/// Exits 0 when the plan is valid, 1 with the reason when it is not, 2 when the puzzle or the
/// plan cannot be read.
#[derive(clap::Args)]
#[command(
    after_help = "Example:\n  subgoal validate puzzles/free-cube.toml --plan tests/data/free-cube-plan.json"
)]
pub struct Args {
    /// The puzzle (.toml or .g).
    puzzle: PathBuf,
    #[command(flatten)]
    load: super::load::LoadArgs,
    /// The plan file.
    #[arg(long)]
    plan: PathBuf,
}

pub fn run(args: Args) -> anyhow::Result<u8> {
    let loaded = args.load.load(&args.puzzle)?;
    let plan = Plan::load(&args.plan)?;
    match plan::validate(&loaded.puzzle, &plan) {
        Ok(s) => {
            out!(
                "valid: {} segments, {} pick-places, path length {:.3} m",
                plan.segments.len(),
                s.carries,
                s.length
            );
            Ok(0)
        }
        Err(e) => {
            out!("invalid: {e}");
            Ok(1)
        }
    }
}
