//! `subgoal check`: validate puzzle files and summarise each on one line.

use std::path::PathBuf;

use subgoal::proof::prove_unsolvable;
use subgoal::puzzle::Puzzle;
use subgoal::task::Task;

/// Check puzzle files (.toml or .g) and print a one-line summary of each.
///
/// Exits 0 when every file is a valid puzzle, 2 otherwise (each problem is printed with its
/// file, line and field). A valid puzzle that its walls prove cannot be solved (docs/planner.md)
/// gets a warning with the reason.
#[derive(clap::Args)]
#[command(
    after_help = "Example:\n  subgoal check puzzles/*.toml ../shared/benchmarks/puzzles/p3-maze.g"
)]
pub struct Args {
    /// Puzzle files to check.
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// Also list what was read but ignored (a .g file's visual-only frames, duplicates, edits)
    /// and how the agent's limits were read.
    #[arg(short, long)]
    verbose: bool,
    #[command(flatten)]
    load: super::load::LoadArgs,
}

fn fmt2(p: [f64; 2]) -> String {
    format!("({}, {})", round(p[0]), round(p[1]))
}

fn round(x: f64) -> f64 {
    (x * 1e4).round() / 1e4
}

/// The one-line summary of a valid puzzle.
pub fn summary(p: &Puzzle) -> String {
    let goal_obj = p
        .goal_object()
        .map_or("none".to_string(), |i| format!("'{}'", p.objects[i].name));
    format!(
        "{} walls, {} objects (goal object {goal_obj}), agent radius {} at {}, goal region {} x {} at {}, {} Hum subgoals",
        p.walls.len(),
        p.objects.len(),
        round(p.agent.radius),
        fmt2(p.agent.start),
        round(p.goal.size[0]),
        round(p.goal.size[1]),
        fmt2(p.goal.center),
        p.hum_subgoals.len()
    )
}

pub fn run(args: Args) -> anyhow::Result<u8> {
    let mut bad = 0;
    for f in &args.files {
        match args.load.load(f) {
            Ok(l) => {
                if args.verbose {
                    for n in &l.notes {
                        err!("note: {n}");
                    }
                }
                let dialect = l
                    .rai
                    .as_ref()
                    .map_or(String::new(), |r| format!("; read as {}", r.read_as));
                out!("{}: ok: {}{dialect}", f.display(), summary(&l.puzzle));
                if l.puzzle.goal_object().is_some()
                    && let Some(reason) = prove_unsolvable(&Task::new(l.puzzle.clone()))
                {
                    err!("warning: {}: cannot be solved: {reason}", f.display());
                }
            }
            Err(e) => {
                bad += 1;
                err!("{e}");
            }
        }
    }
    if bad > 0 {
        err!("{bad} of {} files are not valid puzzles", args.files.len());
        Ok(super::EXIT_BAD_INPUT)
    } else {
        Ok(0)
    }
}
