//! The editor's modal dialogs: the file chooser's outcome, the unsaved-changes question and
//! the error window.

use super::files::Purpose;
use super::{EditorApp, Pending};

impl EditorApp {
    pub(super) fn dialogs(&mut self, ctx: &egui::Context) {
        if let Some(ch) = &mut self.chooser
            && let Some(choice) = ch.show(ctx)
        {
            let purpose = ch.purpose;
            self.chooser = None;
            if let Some(path) = choice {
                match purpose {
                    Purpose::Open => self.request_open(path),
                    Purpose::SaveAs => self.save_as(&path),
                    Purpose::ExportPng => self.export_png(&path),
                    Purpose::OpenPlan => self.open_plan(&path),
                }
            }
        }
        if let Some(pending) = self.pending.clone() {
            let mut answer = None;
            egui::Modal::new(egui::Id::unique("subgoal unsaved")).show(ctx, |ui| {
                ui.heading("Unsaved changes");
                ui.label(format!(
                    "{} has changes that are not saved.",
                    self.doc.puzzle().name
                ));
                ui.horizontal(|ui| {
                    if ui.button("Save").clicked() {
                        answer = Some(0);
                    }
                    if ui.button("Discard").clicked() {
                        answer = Some(1);
                    }
                    if ui.button("Cancel").clicked() {
                        answer = Some(2);
                    }
                });
            });
            match answer {
                Some(0) => {
                    self.pending = None;
                    if self.save() {
                        self.resume(ctx, pending);
                    }
                }
                Some(1) => {
                    self.pending = None;
                    self.resume(ctx, pending);
                }
                Some(_) => self.pending = None,
                None => {}
            }
        }
        if let Some(e) = self.error.clone() {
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
                self.error = None;
            }
        }
    }

    fn resume(&mut self, ctx: &egui::Context, pending: Pending) {
        match pending {
            Pending::Open(p) => self.open_now(&p),
            Pending::New => self.new_now(),
            Pending::Close => {
                self.allow_close = true;
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            }
        }
    }
}
