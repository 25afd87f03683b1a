//! RAI `.g` scenes: reading (with `Include`), importing as a [`Puzzle`](crate::puzzle::Puzzle)
//! and exporting back.

mod dialect;
mod export;
mod import;
mod lexer;
mod parse;
mod pose;

pub use dialect::{Dialect, ImportOptions, LimitsChoice, LimitsOrder, ReadAs, choose_limits_order};
pub use export::to_g_string;
pub use import::{
    AGENT_FRAME, GOAL_FRAME, GOAL_OBJECT_FRAME, Imported, SUBGOAL_PREFIX, Sources,
    puzzle_from_graph, puzzle_from_graph_with,
};
pub use parse::{
    Attr, DialectHints, Frame, Graph, ReadFile, Value, parse_graph_str, read_graph, read_graph_with,
};

use std::path::Path;

use crate::puzzle::error::LoadError;

/// Reads and imports the `.g` scene at `path`.
pub fn import_file(path: &Path) -> Result<Imported, LoadError> {
    import_file_with(path, &ImportOptions::default())
}

/// [`import_file`] with options.
pub fn import_file_with(path: &Path, opts: &ImportOptions) -> Result<Imported, LoadError> {
    puzzle_from_graph_with(read_graph(path)?, path, opts)
}

/// Imports `.g` text as if it were the file `path` (includes resolve relative to it).
pub fn import_str(text: &str, path: &Path) -> Result<Imported, LoadError> {
    puzzle_from_graph(parse_graph_str(text, path)?, path)
}

/// Reads and imports the `.g` scene at `path`, getting every file (itself and its includes)
/// through `read`: an in-memory file set, say.
pub fn import_with_files(
    path: &Path,
    read: ReadFile<'_>,
    opts: &ImportOptions,
) -> Result<Imported, LoadError> {
    puzzle_from_graph_with(read_graph_with(path, read)?, path, opts)
}
