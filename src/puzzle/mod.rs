//! Puzzles: the model, its validation and its files (native TOML, RAI `.g` import/export).

mod advice;
mod demos;
mod error;
mod model;
pub mod rai;
mod toml_format;
mod validate;
mod world;

pub use demos::Demos;
pub use error::{LoadError, line_column};
pub use model::{Agent, Color, GoalRegion, HumSubgoal, Object, Puzzle, RoundedBox, Wall};
pub use toml_format::{
    FORMAT_VERSION, GOAL_OBJECT_COLOR, OBJECT_COLOR, WALL_COLOR, draft_from_toml_str,
    from_toml_str, to_toml_string,
};
pub use validate::{ModelError, ProblemKind, Subject};

use std::path::Path;

/// The file formats a puzzle can be read from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// The native format (`.toml`).
    Toml,
    /// RAI's graph format (`.g`), imported.
    Rai,
}

impl Format {
    /// The format of a path, by its extension.
    pub fn of(path: &Path) -> Result<Format, LoadError> {
        match path.extension().and_then(|e| e.to_str()) {
            Some("toml") => Ok(Format::Toml),
            Some("g") => Ok(Format::Rai),
            _ => Err(LoadError::file(
                path,
                "unknown puzzle file type: expected a .toml or .g file",
            )),
        }
    }
}

/// A loaded puzzle and what was tolerated while reading it.
#[derive(Debug, Clone)]
pub struct Loaded {
    pub puzzle: Puzzle,
    pub warnings: Vec<String>,
    /// What was read but ignored, for `-v` (a `.g` file's visual-only frames, say).
    pub notes: Vec<String>,
    /// For a `.g` file: what the importer read and decided.
    pub rai: Option<RaiInfo>,
}

/// What the `.g` importer read and decided about a file.
#[derive(Debug, Clone)]
pub struct RaiInfo {
    pub read_as: rai::ReadAs,
    pub limits: Option<rai::LimitsChoice>,
    pub sources: rai::Sources,
}

/// Loads and validates a puzzle from a `.toml` or `.g` file.
pub fn load(path: &Path) -> Result<Loaded, LoadError> {
    load_with(path, &rai::ImportOptions::default())
}

/// [`load`] with options for `.g` files (ignored for `.toml`).
pub fn load_with(path: &Path, opts: &rai::ImportOptions) -> Result<Loaded, LoadError> {
    match Format::of(path)? {
        Format::Toml => {
            let text = read_text(path)?;
            let puzzle = from_toml_str(&text, path)?;
            Ok(Loaded {
                warnings: puzzle.advice(),
                puzzle,
                notes: Vec::new(),
                rai: None,
            })
        }
        Format::Rai => {
            let imported = rai::import_file_with(path, opts)?;
            let mut warnings = imported.warnings;
            warnings.extend(imported.puzzle.advice());
            Ok(Loaded {
                puzzle: imported.puzzle,
                warnings,
                notes: imported.notes,
                rai: Some(RaiInfo {
                    read_as: imported.read_as,
                    limits: imported.limits,
                    sources: imported.sources,
                }),
            })
        }
    }
}

/// Loads a puzzle that may not be plannable yet (the editor opens drafts): a `.toml` file's
/// validation problem becomes a warning; a `.g` file is imported as by [`load`].
pub fn load_draft(path: &Path) -> Result<Loaded, LoadError> {
    match Format::of(path)? {
        Format::Toml => {
            let text = read_text(path)?;
            let (puzzle, problem) = draft_from_toml_str(&text, path)?;
            Ok(Loaded {
                puzzle,
                warnings: problem.map(|e| e.to_string()).into_iter().collect(),
                notes: Vec::new(),
                rai: None,
            })
        }
        Format::Rai => load(path),
    }
}

/// Reads a puzzle, scene or demonstration file's text, refusing one larger than
/// [`crate::limits::MAX_FILE_BYTES`].
pub(crate) fn read_text(path: &Path) -> Result<String, LoadError> {
    crate::fsutil::read_text_limited(path, crate::limits::MAX_FILE_BYTES)
        .map_err(|m| LoadError::file(path, m))
}

/// Saves a puzzle as TOML (atomically: a temporary file beside it, then a rename).
pub fn save_toml(puzzle: &Puzzle, path: &Path) -> Result<(), LoadError> {
    let text = to_toml_string(puzzle)
        .map_err(|e| LoadError::file(path, format!("cannot write as TOML: {e}")))?;
    crate::fsutil::write_atomic(path, text.as_bytes())
        .map_err(|e| LoadError::file(path, format!("cannot write: {e}")))
}

/// Saves a puzzle as a RAI `.g` scene in `dialect` (atomically).
pub fn save_g(puzzle: &Puzzle, path: &Path, dialect: rai::Dialect) -> Result<(), LoadError> {
    crate::fsutil::write_atomic(path, rai::to_g_string(puzzle, dialect).as_bytes())
        .map_err(|e| LoadError::file(path, format!("cannot write: {e}")))
}
