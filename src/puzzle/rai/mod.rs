//! RAI `.g` scenes: reading (with `Include`), importing as a [`Puzzle`](crate::puzzle::Puzzle)
//! and exporting back.

mod export;
mod import;
mod parse;
mod pose;

pub use export::to_g_string;
pub use import::{
    AGENT_FRAME, GOAL_FRAME, GOAL_OBJECT_FRAME, Imported, SUBGOAL_PREFIX, puzzle_from_graph,
};
pub use parse::{Attr, Frame, Graph, Value, parse_graph_str, read_graph};

use std::path::Path;

use crate::puzzle::error::LoadError;

/// Reads and imports the `.g` scene at `path`.
pub fn import_file(path: &Path) -> Result<Imported, LoadError> {
    puzzle_from_graph(read_graph(path)?, path)
}

/// Imports `.g` text as if it were the file `path` (includes resolve relative to it).
pub fn import_str(text: &str, path: &Path) -> Result<Imported, LoadError> {
    puzzle_from_graph(parse_graph_str(text, path)?, path)
}
