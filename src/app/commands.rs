//! The editor's file commands: open, new, save, save as, the file chooser, dropped files, plans
//! opened for playback, the view exported as PNG, and closing with unsaved changes.

use std::path::{Path, PathBuf};

use super::document::Document;
use super::files::{FileChooser, Purpose};
use super::playback::Playback;
use super::{EditorApp, Pending, blank_puzzle};

impl EditorApp {
    /// Opens `path` now, replacing the document (unsaved changes are the caller's concern).
    /// On failure the current puzzle stays and the error is shown.
    pub fn open_now(&mut self, path: &Path) {
        match Document::open(path) {
            Ok((doc, warnings)) => {
                self.replace_doc(doc);
                self.offer_recovery();
                self.shell.recent.add(path);
                self.shell.error = None;
                self.shell.notice = Some(if warnings.is_empty() {
                    format!("opened {}", path.display())
                } else {
                    format!("opened {}: {}", path.display(), warnings.join("; "))
                });
            }
            Err(e) => self.shell.error = Some(format!("cannot open: {e}")),
        }
    }

    /// Opens `path`, asking first when there are unsaved changes.
    pub fn request_open(&mut self, path: PathBuf) {
        if self.edit.doc.dirty() {
            self.shell.pending = Some(Pending::Open(path));
        } else {
            self.open_now(&path);
        }
    }

    /// Starts a new puzzle, asking first when there are unsaved changes.
    pub fn request_new(&mut self) {
        if self.edit.doc.dirty() {
            self.shell.pending = Some(Pending::New);
        } else {
            self.new_now();
        }
    }

    pub(super) fn new_now(&mut self) {
        self.replace_doc(Document::new(blank_puzzle(), None));
    }

    /// Puts `doc` in place of the document, with a fresh view and no search.
    fn replace_doc(&mut self, doc: Document) {
        self.edit.replace_doc(doc);
        self.session.clear();
    }

    /// Saves to the document's path, or asks for one. Returns whether it was saved.
    pub fn save(&mut self) -> bool {
        match self.edit.doc.save() {
            Ok(true) => {
                self.shell.notice = self
                    .edit
                    .doc
                    .path()
                    .map(|p| format!("saved {}", p.display()));
                if let Some(p) = self.edit.doc.path().map(Path::to_path_buf) {
                    self.shell.recent.add(&p);
                }
                true
            }
            Ok(false) => {
                self.choose(Purpose::SaveAs);
                false
            }
            Err(e) => {
                self.shell.error = Some(format!("cannot save: {e}"));
                false
            }
        }
    }

    pub(super) fn save_as(&mut self, path: &Path) {
        match self.edit.doc.save_as(path) {
            Ok(()) => {
                self.shell.notice = Some(format!("saved {}", path.display()));
                self.shell.recent.add(path);
            }
            Err(e) => self.shell.error = Some(format!("cannot save: {e}")),
        }
    }

    pub(super) fn choose(&mut self, purpose: Purpose) {
        let doc = &self.edit.doc;
        let dir = doc
            .path()
            .or(doc.source())
            .and_then(Path::parent)
            .filter(|d| !d.as_os_str().is_empty())
            .map(Path::to_path_buf)
            .or_else(|| std::env::current_dir().ok())
            .unwrap_or_else(|| PathBuf::from("."));
        let stem = doc
            .path()
            .or(doc.source())
            .and_then(Path::file_stem)
            .map_or_else(
                || "untitled".to_string(),
                |s| s.to_string_lossy().into_owned(),
            );
        let name = match purpose {
            Purpose::Open | Purpose::OpenPlan => String::new(),
            Purpose::SaveAs => format!("{stem}.toml"),
            Purpose::ExportPng => format!("{stem}.png"),
            Purpose::SavePlan => format!("{stem}-demonstration.json"),
            Purpose::SaveDemos => format!("{stem}-demos.toml"),
        };
        self.shell.chooser = Some(FileChooser::new(purpose, dir, &name));
    }

    pub(super) fn handle_close(&mut self, ctx: &egui::Context) {
        if ctx.input(|i| i.viewport().close_requested())
            && self.edit.doc.dirty()
            && !self.shell.allow_close
        {
            ctx.send_viewport_cmd(egui::ViewportCommand::CancelClose);
            self.shell.pending = Some(Pending::Close);
        }
    }

    pub(super) fn handle_drops(&mut self, ctx: &egui::Context) {
        let dropped: Vec<PathBuf> = ctx.input(|i| {
            i.raw
                .dropped_files
                .iter()
                .map(|f| f.path().to_path_buf())
                .filter(|p| !p.as_os_str().is_empty())
                .collect()
        });
        if let Some(p) = dropped.into_iter().next() {
            if p.extension().and_then(|e| e.to_str()) == Some("json") {
                self.open_plan(&p);
            } else {
                self.request_open(p);
            }
        }
    }

    /// Loads a plan for the current puzzle, validates it and plays it back.
    pub fn open_plan(&mut self, path: &Path) {
        let plan = match crate::plan::Plan::load(path) {
            Ok(p) => p,
            Err(e) => {
                self.shell.error = Some(format!("cannot open the plan: {e}"));
                return;
            }
        };
        match crate::plan::validate(self.edit.doc.puzzle(), &plan) {
            Ok(_) => {
                self.session.playback = Some(Playback::new(self.edit.doc.puzzle(), plan));
                self.shell.notice = Some(format!("{}: the plan is valid", path.display()));
            }
            Err(e) => {
                self.shell.error = Some(format!(
                    "{}: the plan is not valid for this puzzle: {e}",
                    path.display()
                ))
            }
        }
    }

    pub(super) fn export_png(&mut self, path: &Path) {
        let size = [
            self.edit.canvas.rect.width().round().max(1.0) as u32,
            self.edit.canvas.rect.height().round().max(1.0) as u32,
        ];
        let shapes = self.scene_shapes().0;
        let result = crate::render::Offscreen::new()
            .and_then(|mut r| r.render(&self.edit.canvas.view, size, &shapes))
            .and_then(|img| crate::render::write_png(&img, path));
        match result {
            Ok(()) => self.shell.notice = Some(format!("exported {}", path.display())),
            Err(e) => self.shell.error = Some(format!("cannot export: {e}")),
        }
    }
}
