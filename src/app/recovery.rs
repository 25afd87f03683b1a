//! Autosave and recovery: unsaved edits are written every [`AUTOSAVE_EVERY`] to a recovery file
//! in the editor's config folder (`recovery/`), one file per puzzle path (and one for untitled
//! puzzles). Saving, or discarding the changes when asked, removes the file; a crash or a killed
//! process leaves it, and the next time the puzzle is opened the editor offers to restore it.
//!
//! A recovery file is puzzle TOML (docs/puzzle-format.md) after a comment line naming the
//! puzzle's path, written atomically, so it is never half written and can also be opened as a
//! puzzle by hand.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

use super::document::Document;
use crate::puzzle::{self, LoadError, Puzzle};

/// How often unsaved edits are written, at most.
pub const AUTOSAVE_EVERY: Duration = Duration::from_secs(2);

/// The recovery folder under the config folder.
pub const FOLDER: &str = "recovery";

/// Unsaved work found in a recovery file.
#[derive(Debug, Clone)]
pub struct Found {
    pub file: PathBuf,
    pub puzzle: Puzzle,
    /// When it was written.
    pub written: Option<SystemTime>,
}

impl Found {
    /// "12 s ago", "5 min ago", ... for the dialog.
    pub fn age(&self) -> String {
        let Some(s) = self
            .written
            .and_then(|t| t.elapsed().ok())
            .map(|d| d.as_secs())
        else {
            return "at an unknown time".into();
        };
        match s {
            0..120 => format!("{s} s ago"),
            120..7200 => format!("{} min ago", s / 60),
            _ => format!("{} h ago", s / 3600),
        }
    }
}

/// The autosave state of one editor window.
#[derive(Debug)]
pub struct Recovery {
    /// The recovery folder; `None`: no autosave.
    dir: Option<PathBuf>,
    /// Minimum time between two writes.
    pub every: Duration,
    last: Option<Instant>,
    /// The file this window last wrote and the document revision it holds.
    written: Option<(PathBuf, u64)>,
}

/// FNV-1a, for a stable file name per puzzle path.
fn fnv(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The recovery file's name for a puzzle at `path` (`None`: untitled).
pub fn file_name(path: Option<&Path>) -> String {
    match path {
        None => "untitled.toml".into(),
        Some(p) => {
            let full = std::fs::canonicalize(p)
                .or_else(|_| std::path::absolute(p))
                .unwrap_or_else(|_| p.to_path_buf());
            let stem = p
                .file_stem()
                .map_or_else(|| "puzzle".into(), |s| s.to_string_lossy().into_owned());
            let stem: String = stem
                .chars()
                .map(|c| {
                    if c.is_alphanumeric() || c == '-' {
                        c
                    } else {
                        '_'
                    }
                })
                .take(40)
                .collect();
            format!("{stem}-{:016x}.toml", fnv(&full.to_string_lossy()))
        }
    }
}

impl Recovery {
    /// Autosave into `dir` (created when first needed); `None` turns autosave off.
    pub fn new(dir: Option<PathBuf>) -> Self {
        Self {
            dir,
            every: AUTOSAVE_EVERY,
            last: None,
            written: None,
        }
    }

    /// The recovery file of a puzzle at `path`.
    pub fn file_for(&self, path: Option<&Path>) -> Option<PathBuf> {
        self.dir.as_ref().map(|d| d.join(file_name(path)))
    }

    /// Called every frame: writes the document when it has unsaved edits not yet written and
    /// the last write is [`Recovery::every`] old; removes this window's file once the document
    /// is clean or has moved to another path. Returns how long until a write is due, when one
    /// is waiting (to schedule a repaint).
    pub fn tick(&mut self, doc: &Document, now: Instant) -> Result<Option<Duration>, String> {
        let Some(file) = self.file_for(doc.path()) else {
            return Ok(None);
        };
        let edited = doc.dirty() && doc.revision() != 0;
        if let Some((old, _)) = &self.written
            && (!edited || *old != file)
        {
            let _ = std::fs::remove_file(old);
            self.written = None;
        }
        if !edited
            || self
                .written
                .as_ref()
                .is_some_and(|(_, r)| *r == doc.revision())
        {
            return Ok(None);
        }
        if let Some(last) = self.last {
            let since = now.saturating_duration_since(last);
            if since < self.every {
                return Ok(Some(self.every - since));
            }
        }
        self.last = Some(now);
        let text = recovery_text(doc)?;
        if let Some(d) = file.parent() {
            std::fs::create_dir_all(d).map_err(|e| format!("{}: {e}", d.display()))?;
        }
        crate::fsutil::write_atomic(&file, text.as_bytes())
            .map_err(|e| format!("{}: {e}", file.display()))?;
        self.written = Some((file, doc.revision()));
        Ok(None)
    }

    /// Removes this window's recovery file (the user discarded the changes).
    pub fn forget(&mut self) {
        if let Some((f, _)) = self.written.take() {
            let _ = std::fs::remove_file(f);
        }
    }

    /// Unsaved work left for a puzzle at `path` by an earlier window, if any. A file that does
    /// not read back is an error naming it (and is kept).
    pub fn find(&self, path: Option<&Path>) -> Result<Option<Found>, LoadError> {
        let Some(file) = self.file_for(path) else {
            return Ok(None);
        };
        if self.written.as_ref().is_some_and(|(f, _)| *f == file) || !file.exists() {
            return Ok(None);
        }
        let text = crate::fsutil::read_text_limited(&file, crate::limits::MAX_FILE_BYTES)
            .map_err(|e| LoadError::file(&file, e))?;
        let (puzzle, _) = puzzle::draft_from_toml_str(&text, &file)?;
        let written = std::fs::metadata(&file).and_then(|m| m.modified()).ok();
        Ok(Some(Found {
            file,
            puzzle,
            written,
        }))
    }

    /// Removes a recovery file found by [`Recovery::find`] (the user chose not to restore it).
    pub fn discard(&self, found: &Found) -> std::io::Result<()> {
        std::fs::remove_file(&found.file)
    }
}

fn recovery_text(doc: &Document) -> Result<String, String> {
    let of = doc
        .path()
        .map_or_else(|| "an untitled puzzle".into(), |p| p.display().to_string());
    let body = puzzle::to_toml_string(doc.puzzle()).map_err(|e| e.to_string())?;
    Ok(format!("# subgoal recovery file of {of}\n{body}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_edit_is_written_then_found_and_a_save_removes_it() {
        let dir = std::env::temp_dir().join(format!("subgoal-recovery-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("cube.toml");
        std::fs::copy("puzzles/free-cube.toml", &path).unwrap();
        let (mut doc, _) = Document::open(&path).unwrap();
        let mut r = Recovery::new(Some(dir.join(FOLDER)));
        let t0 = Instant::now();
        assert_eq!(r.tick(&doc, t0), Ok(None));
        let file = r.file_for(Some(&path)).unwrap();
        assert!(!file.exists(), "a clean document is not written");
        doc.edit(|p| p.agent.start[0] += 0.05);
        r.tick(&doc, t0).unwrap();
        assert!(file.exists());
        doc.edit(|p| p.agent.start[0] += 0.05);
        assert!(r.tick(&doc, t0).unwrap().is_some(), "the next write waits");
        r.tick(&doc, t0 + AUTOSAVE_EVERY).unwrap();
        let other = Recovery::new(Some(dir.join(FOLDER)));
        let found = other.find(Some(&path)).unwrap().expect("found");
        assert_eq!(&found.puzzle, doc.puzzle());
        doc.save().unwrap();
        r.tick(&doc, t0 + AUTOSAVE_EVERY * 2).unwrap();
        assert!(!file.exists(), "saving removes the recovery file");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
