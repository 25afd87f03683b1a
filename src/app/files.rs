//! Choosing files inside the editor (open, save as, export) and the recent-files list.
//!
//! The file chooser is part of the editor's own UI, so that it behaves the same on every
//! desktop and can be driven in tests.

use std::path::{Path, PathBuf};

/// Recent files kept.
pub const RECENT: usize = 10;

/// What a file is being chosen for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Purpose {
    Open,
    SaveAs,
    ExportPng,
    OpenPlan,
    /// Save the demonstration as a plan (.json).
    SavePlan,
    /// Save the demonstration's Hum subgoals as a demo file beside a scene (.toml).
    SaveDemos,
}

impl Purpose {
    fn title(self) -> &'static str {
        match self {
            Purpose::Open => "Open a puzzle (.toml or .g)",
            Purpose::SaveAs => "Save the puzzle as (.toml, or .g to export)",
            Purpose::ExportPng => "Export the view as PNG",
            Purpose::OpenPlan => "Open a plan (.json) for this puzzle",
            Purpose::SavePlan => "Save the demonstration as a plan (.json)",
            Purpose::SaveDemos => "Save the Hum subgoals as a demo file (.toml)",
        }
    }

    fn accepts(self, p: &Path) -> bool {
        let ext = p.extension().and_then(|e| e.to_str()).unwrap_or("");
        match self {
            Purpose::Open | Purpose::SaveAs => ext == "toml" || ext == "g",
            Purpose::ExportPng => ext == "png",
            Purpose::OpenPlan | Purpose::SavePlan => ext == "json",
            Purpose::SaveDemos => ext == "toml",
        }
    }
}

/// The file chooser window.
#[derive(Debug, Clone)]
pub struct FileChooser {
    pub purpose: Purpose,
    /// The folder listed.
    pub dir: PathBuf,
    /// The path typed or picked.
    pub path: String,
    entries: Vec<(String, bool)>,
    listed: Option<PathBuf>,
}

impl FileChooser {
    /// A chooser in `dir`, with `name` filled in.
    pub fn new(purpose: Purpose, dir: PathBuf, name: &str) -> Self {
        let path = dir.join(name).display().to_string();
        Self {
            purpose,
            dir,
            path,
            entries: Vec::new(),
            listed: None,
        }
    }

    fn list(&mut self) {
        if self.listed.as_ref() == Some(&self.dir) {
            return;
        }
        let mut entries: Vec<(String, bool)> = std::fs::read_dir(&self.dir)
            .map(|rd| {
                rd.filter_map(Result::ok)
                    .filter_map(|e| {
                        let name = e.file_name().to_string_lossy().into_owned();
                        let is_dir = e.file_type().is_ok_and(|t| t.is_dir());
                        let shown = !name.starts_with('.')
                            && (is_dir || self.purpose.accepts(Path::new(&name)));
                        shown.then_some((name, is_dir))
                    })
                    .collect()
            })
            .unwrap_or_default();
        entries.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
        self.entries = entries;
        self.listed = Some(self.dir.clone());
    }

    /// Shows the chooser; `Some(Some(path))` when a file was chosen, `Some(None)` when it was
    /// cancelled, `None` while it stays open.
    pub fn show(&mut self, ctx: &egui::Context) -> Option<Option<PathBuf>> {
        self.list();
        let mut result = None;
        egui::Modal::new(egui::Id::unique("subgoal file chooser")).show(ctx, |ui| {
            ui.set_width(480.0);
            ui.heading(self.purpose.title());
            ui.horizontal(|ui| {
                if ui.button("Up").on_hover_text("The parent folder").clicked()
                    && let Some(p) = self.dir.parent()
                {
                    self.dir = p.to_path_buf();
                }
                ui.label(self.dir.display().to_string());
            });
            egui::ScrollArea::vertical()
                .max_height(260.0)
                .show(ui, |ui| {
                    let mut enter = None;
                    for (name, is_dir) in &self.entries {
                        let label = if *is_dir {
                            format!("{name}/")
                        } else {
                            name.clone()
                        };
                        let r = ui.selectable_label(false, label);
                        if r.clicked() {
                            let p = self.dir.join(name);
                            if *is_dir {
                                enter = Some(p);
                            } else {
                                self.path = p.display().to_string();
                            }
                        }
                        if r.double_clicked() && !*is_dir {
                            result = Some(Some(self.dir.join(name)));
                        }
                    }
                    if let Some(d) = enter {
                        self.dir = d;
                    }
                });
            ui.horizontal(|ui| {
                let l = ui.label("File:");
                let edit = ui
                    .add(
                        egui::TextEdit::singleline(&mut self.path)
                            .desired_width(380.0)
                            .id(egui::Id::unique("subgoal file path")),
                    )
                    .labelled_by(l.id);
                if edit.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter)) {
                    result = Some(Some(PathBuf::from(self.path.trim())));
                }
            });
            ui.horizontal(|ui| {
                let ok = match self.purpose {
                    Purpose::Open | Purpose::OpenPlan => "Open",
                    Purpose::SaveAs | Purpose::SavePlan | Purpose::SaveDemos => "Save",
                    Purpose::ExportPng => "Export",
                };
                if ui.button(ok).clicked() && !self.path.trim().is_empty() {
                    result = Some(Some(PathBuf::from(self.path.trim())));
                }
                if ui.button("Cancel").clicked() {
                    result = Some(None);
                }
            });
        });
        if ctx.input(|i| i.key_pressed(egui::Key::Escape)) {
            result = Some(None);
        }
        result
    }
}

/// The recent-files list, kept in a text file (one path per line) when it has one.
#[derive(Debug, Clone, Default)]
pub struct Recent {
    file: Option<PathBuf>,
    pub items: Vec<PathBuf>,
}

impl Recent {
    /// The list stored in `file` (a missing or unreadable file is an empty list).
    pub fn load(file: Option<PathBuf>) -> Self {
        let items = file
            .as_ref()
            .and_then(|f| std::fs::read_to_string(f).ok())
            .map(|t| {
                t.lines()
                    .filter(|l| !l.trim().is_empty())
                    .map(PathBuf::from)
                    .take(RECENT)
                    .collect()
            })
            .unwrap_or_default();
        Self { file, items }
    }

    /// Puts `path` first and stores the list (atomically; a failure to store is only a
    /// lost convenience, so it is ignored).
    pub fn add(&mut self, path: &Path) {
        let p = std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf());
        self.items.retain(|q| q != &p);
        self.items.insert(0, p);
        self.items.truncate(RECENT);
        if let Some(f) = &self.file {
            if let Some(d) = f.parent() {
                let _ = std::fs::create_dir_all(d);
            }
            let text: String = self
                .items
                .iter()
                .map(|p| format!("{}\n", p.display()))
                .collect();
            let _ = crate::fsutil::write_atomic(f, text.as_bytes());
        }
    }
}

/// Where the editor keeps its settings: `$SUBGOAL_CONFIG_DIR`, else
/// `$XDG_CONFIG_HOME/subgoal`, else `~/.config/subgoal`.
pub fn config_dir() -> Option<PathBuf> {
    if let Some(d) = std::env::var_os("SUBGOAL_CONFIG_DIR") {
        return Some(PathBuf::from(d));
    }
    if let Some(d) = std::env::var_os("XDG_CONFIG_HOME") {
        return Some(PathBuf::from(d).join("subgoal"));
    }
    std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".config").join("subgoal"))
}
