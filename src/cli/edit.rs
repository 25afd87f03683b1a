//! `subgoal edit [PUZZLE]`, and `subgoal` alone: the editor and search stepper.

use std::path::PathBuf;

/// Open the editor and search stepper on a puzzle (.toml or .g); without one, on the
/// project's four-blocks puzzle.
#[derive(clap::Args, Default)]
pub struct Args {
    /// The puzzle to open.
    puzzle: Option<PathBuf>,
}

/// The puzzle opened when none is named: one of the project's own.
const DEFAULT_PUZZLE: &str = include_str!("../../puzzles/four-blocks.toml");

#[cfg(feature = "gui")]
pub fn run(args: Args) -> anyhow::Result<u8> {
    use subgoal::app::document::Document;
    let doc = match &args.puzzle {
        Some(p) => {
            let (doc, warnings) = Document::open(p)?;
            super::print_warnings(&warnings);
            doc
        }
        None => {
            let here = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("puzzles/four-blocks.toml");
            if here.is_file() {
                Document::open(&here)?.0
            } else {
                let p =
                    subgoal::puzzle::from_toml_str(DEFAULT_PUZZLE, "four-blocks.toml".as_ref())?;
                Document::new(p, None)
            }
        }
    };
    subgoal::app::run(doc).map_err(|e| anyhow::anyhow!("the editor window failed: {e}"))?;
    Ok(0)
}

#[cfg(not(feature = "gui"))]
pub fn run(args: Args) -> anyhow::Result<u8> {
    let _ = (args.puzzle, DEFAULT_PUZZLE);
    anyhow::bail!("this build of subgoal has no editor: build it with the `gui` feature")
}
