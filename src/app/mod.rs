//! The editor and search stepper (`subgoal edit`): eframe with the wgpu backend, egui panels
//! around a canvas drawn by our own shape pipeline ([`crate::render`]).
//!
//! The editor's state is grouped by concern: [`Editing`] (the document, tool, selection,
//! canvas, problems), [`Session`] (the search and its playback) and the shell (files, dialogs,
//! messages). Each panel is a function of the state it shows that returns the [`Action`] the
//! user asked for; [`EditorApp::apply`] is the one place that carries actions out.
//!
//! - [`document`]: the puzzle under edit, its file, undo / redo;
//! - [`tools`] and [`canvas`]: the editing tools and their pointer gestures;
//! - [`problems`]: live validation;
//! - [`stepper`]: the forward search on a worker thread, stepped from the UI;
//! - [`files`]: the file chooser and recent files;
//! - `panels` and `search_panel`: the panels around the canvas; `compose`: what the canvas
//!   shows; `dialogs`: the modal dialogs; `playback`: a plan played back; `stats`: frame
//!   timing.

mod action;
pub mod canvas;
mod clipboard;
mod commands;
mod compose;
mod demo_commands;
pub mod demo_mode;
mod demo_panel;
mod dialogs;
pub mod document;
mod editing;
pub mod files;
pub mod group;
mod panels;
mod playback;
pub mod problems;
pub mod recovery;
mod search_panel;
pub mod selection;
mod session;
mod shortcuts;
pub mod snap;
mod stats;
pub mod stepper;
pub mod tools;

pub use action::Action;
pub use editing::Editing;
pub use session::{Overlays, Session};

use std::path::{Path, PathBuf};

use document::Document;
use files::{FileChooser, Recent};
use stats::FrameStats;

use crate::puzzle::{Agent, GoalRegion, Puzzle, RoundedBox, WALL_COLOR, Wall};
use crate::render::ShapeRenderer;

/// Text to write at world points (meters).
type Labels = Vec<([f64; 2], String)>;

/// A change that would drop unsaved work, waiting for the user's answer.
#[derive(Debug, Clone, PartialEq)]
pub enum Pending {
    Open(PathBuf),
    New,
    Close,
}

/// The editor application.
pub struct EditorApp {
    pub edit: Editing,
    pub session: Session,
    shell: Shell,
}

/// The window around the canvas: files, dialogs, messages, the title and frame timing.
struct Shell {
    chooser: Option<FileChooser>,
    /// A change waiting for the answer to the unsaved-changes question.
    pending: Option<Pending>,
    /// The user chose to close despite unsaved changes.
    allow_close: bool,
    recent: Recent,
    /// The last error, shown until dismissed.
    error: Option<String>,
    /// The last notice (saved, opened with warnings, ...).
    notice: Option<String>,
    title: String,
    ctx: Option<egui::Context>,
    stats: FrameStats,
    /// Autosave of unsaved edits.
    recovery: recovery::Recovery,
    /// Unsaved work of an earlier window, waiting for the user to restore or discard it.
    recover: Option<recovery::Found>,
    /// The last autosave failure, shown once.
    autosave_failed: Option<String>,
}

/// A new puzzle: a 4 x 4 m walled arena with the agent and the goal region, no objects yet.
pub fn blank_puzzle() -> Puzzle {
    let wall = |name: &str, center: [f64; 2], size: [f64; 2]| Wall {
        name: name.into(),
        shape: RoundedBox::axis_aligned(center, size, 0.02),
        color: WALL_COLOR,
    };
    Puzzle {
        name: "Untitled".into(),
        description: String::new(),
        agent: Agent {
            radius: 0.2,
            start: [-1.5, -1.5],
            limits: [-2.0, 2.0, -2.0, 2.0],
        },
        goal: GoalRegion {
            center: [1.5, 1.5],
            size: [0.3, 0.3],
            angle: 0.0,
        },
        walls: vec![
            wall("arena_south", [0.0, -2.05], [4.2, 0.1]),
            wall("arena_east", [2.05, 0.0], [0.1, 4.2]),
            wall("arena_north", [0.0, 2.05], [4.2, 0.1]),
            wall("arena_west", [-2.05, 0.0], [0.1, 4.2]),
        ],
        objects: Vec::new(),
        hum_subgoals: Vec::new(),
    }
}

/// Opens the editor window on `doc` and runs until it is closed.
pub fn run(doc: Document) -> Result<(), eframe::Error> {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_inner_size([1280.0, 820.0])
            .with_min_inner_size([640.0, 400.0])
            .with_title("subgoal")
            .with_drag_and_drop(true),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    eframe::run_native(
        "subgoal",
        options,
        Box::new(move |cc| Ok(Box::new(EditorApp::new(cc, doc, files::config_dir())))),
    )
}

impl EditorApp {
    /// The editor on `doc`; recent files are kept in `config_dir` (none: not kept).
    pub fn new(
        cc: &eframe::CreationContext<'_>,
        doc: Document,
        config_dir: Option<PathBuf>,
    ) -> Self {
        if let Some(rs) = &cc.wgpu_render_state {
            let r = ShapeRenderer::new(&rs.device, rs.target_format);
            rs.renderer.write().callback_resources.insert(r);
        }
        let ctx = Some(cc.egui_ctx.clone());
        let recovery =
            recovery::Recovery::new(config_dir.as_ref().map(|d| d.join(recovery::FOLDER)));
        let mut app = Self {
            edit: Editing::new(doc),
            session: Session::new(ctx.clone()),
            shell: Shell {
                chooser: None,
                pending: None,
                allow_close: false,
                recent: Recent::load(config_dir.map(|d| d.join("recent.txt"))),
                error: None,
                notice: None,
                title: String::new(),
                ctx,
                stats: FrameStats::new(),
                recovery,
                recover: None,
                autosave_failed: None,
            },
        };
        app.offer_recovery();
        app
    }

    /// How often unsaved edits are autosaved (at most), for tests and settings.
    pub fn set_autosave_every(&mut self, every: std::time::Duration) {
        self.shell.recovery.every = every;
    }

    /// Autosaved work of an earlier window that the editor offers to restore.
    pub fn recovery_offer(&self) -> Option<&recovery::Found> {
        self.shell.recover.as_ref()
    }

    /// Looks for autosaved work of the document's puzzle and offers it when it differs from
    /// the document; a recovery file that does not read is reported and kept.
    pub(super) fn offer_recovery(&mut self) {
        match self.shell.recovery.find(self.edit.doc.path()) {
            Ok(Some(found)) if found.puzzle != *self.edit.doc.puzzle() => {
                self.shell.recover = Some(found);
            }
            Ok(Some(same)) => {
                let _ = self.shell.recovery.discard(&same);
            }
            Ok(None) => {}
            Err(e) => {
                self.shell.error = Some(format!(
                    "an autosaved recovery file does not read ({e}); it is kept"
                ))
            }
        }
    }

    /// Restores the offered autosaved work (one undo step, unsaved) or discards it.
    pub(super) fn recover(&mut self, restore: bool) {
        let Some(found) = self.shell.recover.take() else {
            return;
        };
        if restore {
            self.edit.doc.edit(|p| *p = found.puzzle.clone());
            self.shell.notice = Some(format!(
                "restored the work autosaved {} from {}",
                found.age(),
                found.file.display()
            ));
        } else if let Err(e) = self.shell.recovery.discard(&found) {
            self.shell.error = Some(format!("cannot remove {}: {e}", found.file.display()));
        }
    }

    /// Autosaves unsaved edits when due (not while a recovery offer waits for its answer).
    fn autosave(&mut self, ctx: &egui::Context) {
        if self.shell.recover.is_some() {
            return;
        }
        match self
            .shell
            .recovery
            .tick(&self.edit.doc, std::time::Instant::now())
        {
            Ok(Some(wait)) => ctx.request_repaint_after(wait),
            Ok(None) => self.shell.autosave_failed = None,
            Err(e) => {
                if self.shell.autosave_failed.as_ref() != Some(&e) {
                    self.shell.notice = Some(format!("autosave failed: {e}"));
                    self.shell.autosave_failed = Some(e);
                }
            }
        }
    }

    /// The error shown, if any.
    pub fn error(&self) -> Option<&str> {
        self.shell.error.as_deref()
    }

    /// The notice shown, if any.
    pub fn notice(&self) -> Option<&str> {
        self.shell.notice.as_deref()
    }

    fn title(&self) -> String {
        let name = self.edit.doc.path().and_then(Path::file_name).map_or_else(
            || self.edit.doc.puzzle().name.clone(),
            |n| n.to_string_lossy().into_owned(),
        );
        let mark = if self.edit.doc.dirty() { " *" } else { "" };
        format!("{name}{mark} - subgoal")
    }
}

impl eframe::App for EditorApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        let nodes = self.session.stepper.as_ref().map_or(0, |s| s.nodes.len());
        self.shell.stats.record(frame, nodes);
        self.session.poll(self.edit.doc.puzzle());
        self.handle_close(&ctx);
        self.handle_drops(&ctx);
        for a in self.shortcuts(&ctx) {
            self.apply(a);
        }
        self.edit.refresh_problems();
        self.autosave(&ctx);
        let title = self.title();
        if title != self.shell.title {
            ctx.send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
            self.shell.title = title;
        }
        // Each panel's action is carried out as soon as the panel is drawn, so that what it
        // opens (a dialog, a search) is drawn in the same frame.
        if let Some(a) = panels::menu_bar(ui, &mut self.edit, &self.shell.recent) {
            self.apply(a);
        }
        panels::status_bar(
            ui,
            &self.edit,
            &self.shell.stats,
            self.shell.notice.as_deref(),
        );
        if let Some(a) = panels::right_panel(ui, &self.edit) {
            self.apply(a);
        }
        let current = self.session.current(self.edit.doc.puzzle());
        let can_search = self.edit.problems.is_empty();
        let human = self
            .edit
            .demo
            .as_ref()
            .filter(|d| {
                d.verdict.solves && demo_mode::same_scene(d.demo.puzzle(), self.edit.doc.puzzle())
            })
            .map(|d| (d.verdict.carries, d.verdict.length));
        if let Some(a) = search_panel::left_panel(ui, &mut self.session, current, can_search, human)
        {
            self.apply(a);
        }
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                if self.edit.demonstrating() {
                    self.edit.demo_mut();
                }
                let (shapes, editable, labels) = self.scene_shapes();
                let Editing {
                    doc,
                    tool,
                    selection,
                    canvas,
                    problems,
                    demo,
                    ..
                } = &mut self.edit;
                let scene = canvas::Scene {
                    shapes,
                    editable,
                    problems,
                    labels,
                };
                let demo = demo.as_mut().filter(|_| *tool == tools::Tool::Demonstrate);
                canvas.show(ui, doc, *tool, selection, demo, scene);
            });
        if let Some(pb) = &mut self.session.playback
            && pb.active
            && pb.playing
        {
            pb.advance(ctx.input(|i| f64::from(i.stable_dt)));
            ctx.request_repaint();
        }
        if let Some(a) = self.dialogs(&ctx) {
            self.apply(a);
        }
    }
}
