//! Errors of loading and saving puzzle files: each names the file and, where known, the line,
//! column and field at fault.

use std::fmt;
use std::path::PathBuf;

/// A puzzle or plan file that could not be read, parsed or accepted.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub struct LoadError {
    /// The file at fault.
    pub path: PathBuf,
    /// 1-based line, where known.
    pub line: Option<usize>,
    /// 1-based column, where known.
    pub column: Option<usize>,
    /// The field at fault, e.g. `walls[2].size` or, in a `.g` file, `frame 'obj1': size`.
    pub field: Option<String>,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.path.display())?;
        if let Some(line) = self.line {
            write!(f, ":{line}")?;
            if let Some(col) = self.column {
                write!(f, ":{col}")?;
            }
        }
        write!(f, ": ")?;
        if let Some(field) = &self.field {
            write!(f, "{field}: ")?;
        }
        write!(f, "{}", self.message)
    }
}

impl LoadError {
    /// An error about the whole file (no line or field).
    pub fn file(path: impl Into<PathBuf>, message: impl Into<String>) -> Self {
        Self {
            path: path.into(),
            line: None,
            column: None,
            field: None,
            message: message.into(),
        }
    }

    /// An error about one field of the file, at no known line.
    pub fn in_field(
        path: impl Into<PathBuf>,
        field: impl Into<String>,
        message: impl Into<String>,
    ) -> Self {
        Self {
            field: Some(field.into()),
            ..Self::file(path, message)
        }
    }

    /// An error at a byte offset of `text`.
    pub fn at(
        path: impl Into<PathBuf>,
        text: &str,
        offset: Option<usize>,
        field: Option<String>,
        message: impl Into<String>,
    ) -> Self {
        let (line, column) = match offset {
            Some(o) => {
                let (l, c) = line_column(text, o);
                (Some(l), Some(c))
            }
            None => (None, None),
        };
        Self {
            path: path.into(),
            line,
            column,
            field,
            message: message.into(),
        }
    }
}

/// 1-based line and column (in characters) of byte `offset` in `text`; offsets past the end or
/// inside a character are clamped.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let mut o = offset.min(text.len());
    while !text.is_char_boundary(o) {
        o -= 1;
    }
    let before = &text[..o];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}
