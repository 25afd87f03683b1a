//! `subgoal import` and `subgoal export`: convert between RAI `.g` scenes and TOML puzzles.

use std::path::PathBuf;

use anyhow::Context;
use subgoal::puzzle;
use subgoal::puzzle::rai::{Dialect, LimitsOrder};

/// Import a RAI .g scene (either dialect) as a TOML puzzle.
///
/// Without -o the TOML is printed. The dialect the file was read as is said on stderr.
/// Exits 0 on success, 2 when the scene cannot be read or is not a valid puzzle.
#[derive(clap::Args)]
#[command(
    after_help = "Example:\n  subgoal import ../shared/benchmarks/puzzles/p6-wall.g -o /tmp/wall.toml"
)]
pub struct ImportArgs {
    /// The scene to import (.g; a .toml puzzle is accepted too and rewritten canonically).
    file: PathBuf,
    /// Where to write the TOML puzzle (default: standard output).
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// Print JSON instead of TOML: the puzzle, the dialect, how the limits were read and the
    /// index of the frame each element came from (the order of robotic's Config.getFrames()).
    #[arg(long, conflicts_with = "output")]
    json: bool,
    /// Also list what was read but ignored (visual-only frames, duplicates, edits).
    #[arg(short, long)]
    verbose: bool,
    #[command(flatten)]
    load: super::load::LoadArgs,
}

/// Export a puzzle as a RAI .g scene, in robotic 0.4's dialect or the benchmark's.
///
/// The scene imports back to the same puzzle; in the default dialect it also loads in PyPI
/// robotic 0.4.2. Exits 0 on success, 2 on unreadable input.
#[derive(clap::Args)]
#[command(
    after_help = "Example:\n  subgoal export puzzles/wall.toml -o /tmp/wall.g\n  subgoal export puzzles/wall.toml -o /tmp/wall-old.g --dialect benchmark"
)]
pub struct ExportArgs {
    /// The puzzle to export (.toml or .g).
    file: PathBuf,
    /// Where to write the .g scene.
    #[arg(short, long)]
    output: PathBuf,
    /// The dialect to write: robotic (loads in robotic 0.4) or benchmark (the paper's scenes').
    #[arg(long, value_enum, default_value_t = Dialect::Robotic)]
    dialect: Dialect,
    #[command(flatten)]
    load: super::load::LoadArgs,
}

/// What `import --json` prints.
#[derive(serde::Serialize)]
struct ImportJson<'a> {
    puzzle: &'a subgoal::puzzle::Puzzle,
    /// `benchmark`, `robotic`, `mixed`, `plain`, or null for a TOML file.
    dialect: Option<&'static str>,
    /// `pairs` or `rows` when the agent has limits in the file.
    limits_order: Option<&'static str>,
    frames: Option<&'a subgoal::puzzle::rai::Sources>,
}

pub fn import(args: ImportArgs) -> anyhow::Result<u8> {
    let loaded = args.load.load(&args.file)?;
    if args.verbose {
        for n in &loaded.notes {
            err!("note: {n}");
        }
    }
    if let Some(r) = &loaded.rai {
        err!("{}: read as {}", args.file.display(), r.read_as);
    }
    if args.json {
        let r = loaded.rai.as_ref();
        let out = ImportJson {
            puzzle: &loaded.puzzle,
            dialect: r.map(|r| r.read_as.name()),
            limits_order: r.and_then(|r| r.limits.as_ref()).map(|l| match l.order {
                LimitsOrder::Pairs => "pairs",
                LimitsOrder::Rows => "rows",
            }),
            frames: r.map(|r| &r.sources),
        };
        out!(
            "{}",
            serde_json::to_string_pretty(&out).context("cannot write the puzzle as JSON")?
        );
        return Ok(0);
    }
    match args.output {
        Some(out) => {
            puzzle::save_toml(&loaded.puzzle, &out)?;
            err!("wrote {}", out.display());
        }
        None => out_inline!(
            "{}",
            puzzle::to_toml_string(&loaded.puzzle).context("cannot write the puzzle as TOML")?
        ),
    }
    Ok(0)
}

pub fn export(args: ExportArgs) -> anyhow::Result<u8> {
    let loaded = args.load.load(&args.file)?;
    puzzle::save_g(&loaded.puzzle, &args.output, args.dialect)?;
    err!("wrote {}", args.output.display());
    Ok(0)
}
