//! `subgoal import` and `subgoal export`: convert between RAI `.g` scenes and TOML puzzles.

use std::path::PathBuf;

use anyhow::Context;
use subgoal::puzzle;

/// Import a RAI .g scene as a TOML puzzle.
///
/// Without -o the TOML is printed. Exits 0 on success, 2 when the scene cannot be read or is
/// not a valid puzzle.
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
}

/// Export a puzzle as a RAI .g scene, in the benchmark's dialect.
///
/// The scene imports back to the same puzzle. Exits 0 on success, 2 on unreadable input.
#[derive(clap::Args)]
#[command(after_help = "Example:\n  subgoal export puzzles/wall.toml -o /tmp/wall.g")]
pub struct ExportArgs {
    /// The puzzle to export (.toml or .g).
    file: PathBuf,
    /// Where to write the .g scene.
    #[arg(short, long)]
    output: PathBuf,
}

pub fn import(args: ImportArgs) -> anyhow::Result<u8> {
    let loaded = puzzle::load(&args.file)?;
    super::print_warnings(&loaded.warnings);
    match args.output {
        Some(out) => {
            puzzle::save_toml(&loaded.puzzle, &out)?;
            eprintln!("wrote {}", out.display());
        }
        None => print!(
            "{}",
            puzzle::to_toml_string(&loaded.puzzle).context("cannot write the puzzle as TOML")?
        ),
    }
    Ok(0)
}

pub fn export(args: ExportArgs) -> anyhow::Result<u8> {
    let loaded = puzzle::load(&args.file)?;
    super::print_warnings(&loaded.warnings);
    puzzle::save_g(&loaded.puzzle, &args.output)?;
    eprintln!("wrote {}", args.output.display());
    Ok(0)
}
