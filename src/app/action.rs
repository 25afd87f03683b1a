//! What the panels, dialogs and shortcuts ask the editor to do. They read the editor's state
//! and change only their own widgets' state directly; every change that reaches across
//! concerns (the document, the search, the files) is an [`Action`], carried out in one place,
//! [`EditorApp::apply`], as soon as the panel that asked for it is drawn.

use std::path::PathBuf;

use super::files::Purpose;
use super::group;
use super::selection::Selected;
use super::tools::{Selection, Tool};
use super::{EditorApp, Pending};
use crate::puzzle::Puzzle;

/// One request to the editor.
#[derive(Debug, Clone, PartialEq)]
pub enum Action {
    /// A new puzzle (asking first when there are unsaved changes).
    New,
    /// Open a puzzle file (asking first when there are unsaved changes).
    Open(PathBuf),
    /// Show the file chooser for a purpose.
    Choose(Purpose),
    /// Save to the document's path, or ask for one.
    Save,
    /// What the file chooser returned.
    Chosen(Purpose, PathBuf),
    /// The user's answer to the unsaved-changes question: save first or not, then go on.
    Resume {
        save_first: bool,
        pending: Pending,
    },
    Undo,
    Redo,
    /// Fit the view to the puzzle.
    Fit,
    Tool(Tool),
    Select(Option<Selection>),
    /// Replace the puzzle by this edited copy (one undo step), then select `select`.
    Edit {
        puzzle: Box<Puzzle>,
        select: Option<Selection>,
    },
    /// Delete a part of the puzzle.
    Delete(Selection),
    /// Delete every selected part.
    DeleteSelection,
    /// Select every part of the puzzle.
    SelectAll,
    /// Copies of the selected parts, beside them (Ctrl+D).
    Duplicate,
    /// The selection to the clipboard as puzzle TOML (Ctrl+C).
    Copy,
    /// Copy, then delete the selection (Ctrl+X).
    Cut,
    /// Parts from clipboard text (Ctrl+V).
    Paste(String),
    /// Move the selection by this much, meters (arrow keys).
    Nudge([f64; 2]),
    /// Drive the demonstrating agent by this much, meters (arrow keys in Demonstrate mode).
    DemoDrive([f64; 2]),
    /// Undo the last demonstration step.
    DemoUndo,
    /// Whether the places of every object become Hum subgoals (else the goal object's only).
    DemoEveryObject(bool),
    /// Start the demonstration again from the puzzle's start.
    DemoRestart,
    /// Play the demonstration back.
    DemoPlay,
    /// Make the demonstration's places the puzzle's Hum subgoals (one undo step).
    DemoKeep,
    /// The answer to the recovery question: restore the autosaved work or discard it.
    Recover {
        restore: bool,
    },
    /// One iteration of the search.
    Step,
    /// Iterations until the Run budget is used.
    Run,
    /// Once solved: anytime improvement for the Improve budget.
    Improve,
    Pause,
    /// A fresh search of the puzzle as it is now.
    Reset,
    /// Back to the puzzle under edit (Esc).
    StopShowing,
}

impl EditorApp {
    /// Applies one action.
    pub fn apply(&mut self, action: Action) {
        let edit = &mut self.edit;
        match action {
            Action::New => self.request_new(),
            Action::Open(p) => self.request_open(p),
            Action::Choose(purpose) => self.choose(purpose),
            Action::Save => {
                self.save();
            }
            Action::Chosen(purpose, path) => match purpose {
                Purpose::Open => self.request_open(path),
                Purpose::SaveAs => self.save_as(&path),
                Purpose::ExportPng => self.export_png(&path),
                Purpose::OpenPlan => self.open_plan(&path),
                Purpose::SavePlan => self.save_demo_plan(&path),
                Purpose::SaveDemos => self.save_demos(&path),
            },
            Action::Resume {
                save_first,
                pending,
            } => {
                if !save_first {
                    // The user discarded the changes: so goes their autosave.
                    self.shell.recovery.forget();
                }
                if !save_first || self.save() {
                    self.resume(pending);
                }
            }
            Action::Undo => {
                edit.doc.undo();
            }
            Action::Redo => {
                edit.doc.redo();
            }
            Action::Fit => edit.fit(),
            Action::Tool(t) => edit.tool = t,
            Action::Select(s) => edit.selection = Selected::only(s),
            Action::Edit { puzzle, select } => {
                if *puzzle != *edit.doc.puzzle() {
                    edit.doc.edit(|q| *q = *puzzle);
                }
                if select != edit.selection.primary() {
                    edit.selection = Selected::only(select);
                }
            }
            Action::Delete(s) => {
                edit.doc.edit(|q| super::tools::delete(q, s));
                edit.selection = Selected::none();
            }
            Action::DeleteSelection => {
                let sel = std::mem::take(&mut edit.selection);
                edit.doc.edit(|q| group::delete_all(q, &sel));
            }
            Action::SelectAll => {
                let p = edit.doc.puzzle();
                edit.selection = Selected::of(super::tools::inside(
                    p,
                    [f64::MIN / 4.0, f64::MIN / 4.0],
                    [f64::MAX / 4.0, f64::MAX / 4.0],
                ));
            }
            Action::Duplicate => {
                let step = edit.canvas.step.max(0.01);
                let sel = edit.selection.clone();
                let mut added = Selected::none();
                edit.doc
                    .edit(|q| added = group::duplicate(q, &sel, [2.0 * step, -2.0 * step]));
                if !added.is_empty() {
                    edit.selection = added;
                }
            }
            Action::Copy => {
                self.copy();
            }
            Action::Cut => {
                if self.copy() {
                    self.apply(Action::DeleteSelection);
                }
            }
            Action::Paste(text) => self.paste(&text),
            Action::Nudge(d) => {
                let sel = edit.selection.clone();
                edit.doc.edit(|q| group::translate(q, &sel, d));
            }
            Action::Recover { restore } => self.recover(restore),
            Action::DemoDrive(d) => edit.demo_mut().drive_by(d),
            Action::DemoUndo => {
                edit.demo_mut().undo();
            }
            Action::DemoEveryObject(on) => edit.demo_mut().every_object = on,
            Action::DemoRestart => {
                let p = edit.doc.puzzle().clone();
                let d = edit.demo_mut();
                d.checkpoint();
                d.demo = crate::demonstration::Demonstration::new(&p);
                d.refresh();
            }
            Action::DemoPlay => self.demo_play(),
            Action::DemoKeep => self.demo_keep(),
            Action::Step | Action::Run | Action::Reset if !edit.problems.is_empty() => {
                self.session.clear();
                self.shell.error =
                    Some("the puzzle has problems: fix them before searching".into());
            }
            Action::Step => self.session.step(edit.doc.puzzle()),
            Action::Run => self.session.run(edit.doc.puzzle()),
            Action::Reset => self.session.reset(edit.doc.puzzle()),
            Action::Pause => self.session.pause(),
            Action::Improve => self.session.improve(),
            Action::StopShowing => self.session.stop_showing(),
        }
    }
}
