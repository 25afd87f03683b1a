//! The puzzle being edited: its file, whether it has unsaved changes, and undo / redo.
//!
//! Every edit goes through [`Document::edit`] (one step) or a gesture
//! ([`Document::begin_gesture`] ... [`Document::end_gesture`], one step for a whole drag), so
//! every change to the puzzle can be undone.

use std::path::{Path, PathBuf};

use crate::puzzle::{self, LoadError, Puzzle};

/// Undo steps kept.
pub const UNDO_LIMIT: usize = 500;

/// A puzzle under edit.
#[derive(Debug, Clone)]
pub struct Document {
    puzzle: Puzzle,
    /// Where it was loaded from or last saved to; `None` for a new puzzle.
    path: Option<PathBuf>,
    /// The file the puzzle was read from (also for an imported `.g` scene, which keeps no
    /// path).
    source: Option<PathBuf>,
    /// The puzzle as last loaded or saved: the document is dirty when it differs.
    saved: Option<Puzzle>,
    undo: Vec<Puzzle>,
    redo: Vec<Puzzle>,
    /// The puzzle before the gesture in progress.
    gesture: Option<Puzzle>,
    /// Counts changes of the puzzle (edits, gesture moves, undo, redo), for caches.
    revision: u64,
}

impl Document {
    /// A document for `puzzle`, loaded from `path` (then clean) or new (then dirty when it has
    /// any content).
    pub fn new(puzzle: Puzzle, path: Option<PathBuf>) -> Self {
        let saved = path.as_ref().map(|_| puzzle.clone());
        Self {
            puzzle,
            source: path.clone(),
            path,
            saved,
            undo: Vec::new(),
            redo: Vec::new(),
            gesture: None,
            revision: 0,
        }
    }

    /// A number that changes whenever the puzzle does.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// Opens a file (a `.toml` draft or a `.g` scene). A `.g` file is imported: it keeps no
    /// path, so that saving asks where to write the TOML.
    pub fn open(path: &Path) -> Result<(Self, Vec<String>), LoadError> {
        let loaded = puzzle::load_draft(path)?;
        let keep = puzzle::Format::of(path)? == puzzle::Format::Toml;
        let mut doc = Self::new(loaded.puzzle, keep.then(|| path.to_path_buf()));
        doc.source = Some(path.to_path_buf());
        if !keep {
            doc.saved = Some(doc.puzzle.clone());
        }
        Ok((doc, loaded.warnings))
    }

    pub fn puzzle(&self) -> &Puzzle {
        &self.puzzle
    }

    pub fn path(&self) -> Option<&Path> {
        self.path.as_deref()
    }

    /// The file the puzzle was opened from, `.g` scenes included.
    pub fn source(&self) -> Option<&Path> {
        self.source.as_deref()
    }

    /// Whether there are changes since the last load or save.
    pub fn dirty(&self) -> bool {
        self.saved.as_ref() != Some(&self.puzzle)
    }

    /// Applies one edit as one undo step (none when it changed nothing).
    pub fn edit(&mut self, f: impl FnOnce(&mut Puzzle)) {
        let before = self.puzzle.clone();
        f(&mut self.puzzle);
        self.revision += 1;
        if self.puzzle != before {
            self.push_undo(before);
        }
    }

    /// Starts a gesture (a drag): its changes become one undo step at [`Self::end_gesture`].
    pub fn begin_gesture(&mut self) {
        if self.gesture.is_none() {
            self.gesture = Some(self.puzzle.clone());
        }
    }

    /// The puzzle, to change during a gesture (started with [`Self::begin_gesture`]).
    pub fn gesture_mut(&mut self) -> &mut Puzzle {
        self.begin_gesture();
        self.revision += 1;
        &mut self.puzzle
    }

    /// Ends the gesture in progress.
    pub fn end_gesture(&mut self) {
        if let Some(before) = self.gesture.take()
            && before != self.puzzle
        {
            self.push_undo(before);
        }
    }

    fn push_undo(&mut self, before: Puzzle) {
        self.undo.push(before);
        if self.undo.len() > UNDO_LIMIT {
            self.undo.remove(0);
        }
        self.redo.clear();
    }

    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }

    /// Undoes the last step; returns whether there was one.
    pub fn undo(&mut self) -> bool {
        self.end_gesture();
        match self.undo.pop() {
            Some(p) => {
                self.revision += 1;
                self.redo.push(std::mem::replace(&mut self.puzzle, p));
                true
            }
            None => false,
        }
    }

    /// Redoes the last undone step; returns whether there was one.
    pub fn redo(&mut self) -> bool {
        self.end_gesture();
        match self.redo.pop() {
            Some(p) => {
                self.revision += 1;
                self.undo.push(std::mem::replace(&mut self.puzzle, p));
                true
            }
            None => false,
        }
    }

    /// Saves to `path` (atomically), as TOML or, for a `.g` path, as a RAI scene; `path`
    /// becomes the document's path when it is TOML.
    pub fn save_as(&mut self, path: &Path) -> Result<(), LoadError> {
        self.end_gesture();
        match puzzle::Format::of(path)? {
            puzzle::Format::Toml => {
                puzzle::save_toml(&self.puzzle, path)?;
                self.path = Some(path.to_path_buf());
                self.saved = Some(self.puzzle.clone());
            }
            puzzle::Format::Rai => {
                puzzle::save_g(&self.puzzle, path, puzzle::rai::Dialect::default())?
            }
        }
        Ok(())
    }

    /// Saves to the document's path; `Ok(false)` when it has none yet (ask for one).
    pub fn save(&mut self) -> Result<bool, LoadError> {
        match self.path.clone() {
            Some(p) => self.save_as(&p).map(|()| true),
            None => Ok(false),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc() -> Document {
        let p = puzzle::load("puzzles/free-cube.toml".as_ref())
            .unwrap()
            .puzzle;
        Document::new(p, Some("free-cube.toml".into()))
    }

    #[test]
    fn an_edit_undoes_and_redoes() {
        let mut d = doc();
        let before = d.puzzle().clone();
        d.edit(|p| p.agent.start[0] += 0.1);
        assert!(d.dirty());
        assert!(d.undo());
        assert_eq!(d.puzzle(), &before);
        assert!(!d.dirty());
        assert!(d.redo());
        assert!((d.puzzle().agent.start[0] - before.agent.start[0] - 0.1).abs() < 1e-12);
    }

    #[test]
    fn a_gesture_is_one_step_and_a_no_op_is_none() {
        let mut d = doc();
        d.edit(|_| {});
        assert!(!d.can_undo());
        for _ in 0..5 {
            d.gesture_mut().agent.start[1] += 0.01;
        }
        d.end_gesture();
        assert!(d.undo());
        assert!(!d.can_undo());
    }
}
