//! What the demonstration panel asks for: keep the places as Hum subgoals, play the
//! demonstration back, save it as a plan or its subgoals as a demo file beside a scene.

use std::path::Path;

use super::EditorApp;
use super::playback::Playback;
use crate::puzzle::Demos;

impl EditorApp {
    /// Replaces the Hum subgoals of the demonstrated objects by the demonstration's places, in
    /// order (one undo step); other objects' subgoals stay.
    pub(super) fn demo_keep(&mut self) {
        let Some(d) = &self.edit.demo else {
            return;
        };
        let hums = d.demo.hum_subgoals(d.every_object);
        if hums.is_empty() {
            self.shell.notice = Some("nothing to keep: no object was put down yet".into());
            return;
        }
        let n = hums.len();
        self.edit.doc.edit(|p| {
            p.hum_subgoals.retain(|h| {
                !hums
                    .iter()
                    .any(|k| k.object.is_some() && k.object == h.object)
            });
            p.hum_subgoals.extend(hums);
        });
        self.shell.notice = Some(format!(
            "kept {n} Hum subgoals from the demonstration (save the puzzle to keep them on disk)"
        ));
    }

    /// Plays the demonstration back (it must be valid so far).
    pub(super) fn demo_play(&mut self) {
        let Some(d) = &self.edit.demo else {
            return;
        };
        let plan = d.demo.plan();
        match crate::plan::validate_motion(d.demo.puzzle(), &plan) {
            Ok(_) => {
                self.session.playback = Some(Playback::new(d.demo.puzzle(), plan));
                self.edit.tool = super::tools::Tool::Select;
            }
            Err(e) => self.shell.error = Some(format!("the demonstration is not valid: {e}")),
        }
    }

    /// Saves the demonstration as plan JSON (docs/plan-format.md), atomically.
    pub(super) fn save_demo_plan(&mut self, path: &Path) {
        let Some(d) = &self.edit.demo else {
            return;
        };
        match d.demo.plan().save(path) {
            Ok(()) => {
                self.shell.notice = Some(format!("saved the demonstration to {}", path.display()))
            }
            Err(e) => self.shell.error = Some(format!("cannot save the plan: {e}")),
        }
    }

    /// Saves the demonstration's Hum subgoals as a demo file for the scene the puzzle was
    /// opened from (for `--demos`), atomically.
    pub(super) fn save_demos(&mut self, path: &Path) {
        let Some(d) = &self.edit.demo else {
            return;
        };
        let scene = self
            .edit
            .doc
            .source()
            .and_then(Path::file_name)
            .map_or_else(
                || format!("{}.g", self.edit.doc.puzzle().name),
                |n| n.to_string_lossy().into_owned(),
            );
        let demos = Demos {
            scene,
            subgoals: d.demo.hum_subgoals(d.every_object),
        };
        let plan = d.demo.plan();
        let comment = format!(
            "Hum subgoals recorded by demonstration in the editor: {} pick-places, {:.2} m{}.",
            plan.carries(),
            plan.length(),
            if d.verdict.solves {
                ", reaching the goal"
            } else {
                ""
            }
        );
        let text = demos.to_toml_string(&comment);
        match crate::fsutil::write_atomic(path, text.as_bytes()) {
            Ok(()) => self.shell.notice = Some(format!("saved {}", path.display())),
            Err(e) => self.shell.error = Some(format!("cannot save {}: {e}", path.display())),
        }
    }
}
