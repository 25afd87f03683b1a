//! The editor's modal dialogs: the file chooser's outcome, the unsaved-changes question and
//! the error window. What the user answers comes back as an [`Action`].

use super::action::Action;
use super::{EditorApp, Pending};

impl EditorApp {
    /// Draws the open dialogs; the action the user chose in them, if any.
    pub(super) fn dialogs(&mut self, ctx: &egui::Context) -> Option<Action> {
        let mut action = None;
        let shell = &mut self.shell;
        if let Some(ch) = &mut shell.chooser
            && let Some(choice) = ch.show(ctx)
        {
            let purpose = ch.purpose;
            shell.chooser = None;
            action = choice.map(|path| Action::Chosen(purpose, path));
        }
        if let Some(pending) = shell.pending.clone() {
            let mut answer = None;
            egui::Modal::new(egui::Id::unique("subgoal unsaved")).show(ctx, |ui| {
                ui.heading("Unsaved changes");
                ui.label(format!(
                    "{} has changes that are not saved.",
                    self.edit.doc.puzzle().name
                ));
                ui.horizontal(|ui| {
                    if ui.button("Save").clicked() {
                        answer = Some(Some(true));
                    }
                    if ui.button("Discard").clicked() {
                        answer = Some(Some(false));
                    }
                    if ui.button("Cancel").clicked() {
                        answer = Some(None);
                    }
                });
            });
            if let Some(answer) = answer {
                shell.pending = None;
                if let Some(save_first) = answer {
                    action = Some(Action::Resume {
                        save_first,
                        pending,
                    });
                }
            }
        }
        if let Some(found) = &shell.recover {
            egui::Modal::new(egui::Id::unique("subgoal recover")).show(ctx, |ui| {
                ui.heading("Recover unsaved work");
                ui.label(format!(
                    "Changes to {} were autosaved {} and never saved: the editor was closed \
                     without saving them, or it stopped.",
                    found.puzzle.name,
                    found.age()
                ));
                ui.label(format!("Recovery file: {}", found.file.display()));
                ui.horizontal(|ui| {
                    if ui.button("Restore").clicked() {
                        action = Some(Action::Recover { restore: true });
                    }
                    if ui.button("Discard").clicked() {
                        action = Some(Action::Recover { restore: false });
                    }
                });
            });
        }
        if let Some(e) = shell.error.clone() {
            let mut close = false;
            egui::Window::new("Error")
                .collapsible(false)
                .resizable(false)
                .anchor(egui::Align2::CENTER_TOP, [0.0, 60.0])
                .show(ctx, |ui| {
                    ui.label(egui::RichText::new(e).color(egui::Color32::from_rgb(180, 20, 20)));
                    if ui.button("OK").clicked() {
                        close = true;
                    }
                });
            if close {
                shell.error = None;
            }
        }
        action
    }

    /// Goes on with a change that waited for the unsaved-changes question.
    pub(super) fn resume(&mut self, pending: Pending) {
        match pending {
            Pending::Open(p) => self.open_now(&p),
            Pending::New => self.new_now(),
            Pending::Close => {
                self.shell.allow_close = true;
                if let Some(ctx) = &self.shell.ctx {
                    ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                }
            }
        }
    }
}
