//! The editor and search stepper (`subgoal edit`): eframe with the wgpu backend, egui panels
//! around a canvas drawn by our own shape pipeline ([`crate::render`]).
//!
//! - [`document`]: the puzzle under edit, its file, undo / redo;
//! - [`tools`] and [`canvas`]: the editing tools and their pointer gestures;
//! - [`problems`]: live validation;
//! - [`stepper`]: the forward search on a worker thread, stepped from the UI;
//! - [`files`]: the file chooser and recent files;
//! - `panels` and `search_panel`: the panels around the canvas; `compose`: what the canvas
//!   shows; `dialogs`: the modal dialogs; `playback`: a plan played back; `stats`: frame
//!   timing.

pub mod canvas;
mod compose;
mod dialogs;
pub mod document;
pub mod files;
mod panels;
mod playback;
pub mod problems;
mod search_panel;
mod stats;
pub mod stepper;
pub mod tools;

use std::path::{Path, PathBuf};

use canvas::Canvas;
use document::Document;
use files::{FileChooser, Purpose, Recent};
use playback::Playback;
use problems::Problem;
use stats::FrameStats;
use stepper::Stepper;
use tools::{Selection, Tool};

use crate::puzzle::{Agent, GoalRegion, Puzzle, RoundedBox, WALL_COLOR, Wall};
use crate::render::ShapeRenderer;
use crate::search::SearchConfig;

/// Text to write at world points (meters).
type Labels = Vec<([f64; 2], String)>;

/// A change that would drop unsaved work, waiting for the user's answer.
#[derive(Debug, Clone, PartialEq)]
enum Pending {
    Open(PathBuf),
    New,
    Close,
}

/// The editor application.
pub struct EditorApp {
    pub doc: Document,
    pub tool: Tool,
    pub selection: Option<Selection>,
    pub canvas: Canvas,
    pub problems: Vec<Problem>,
    problems_rev: Option<u64>,
    /// The Table I configuration chosen, and its switches.
    pub preset: String,
    pub config: SearchConfig,
    pub seed: u64,
    /// Search time one Run may use before it pauses, seconds.
    pub run_budget: f64,
    pub stepper: Option<Stepper>,
    /// The search configuration shown on the canvas.
    pub view_node: Option<usize>,
    pub playback: Option<Playback>,
    pub overlays: Overlays,
    chooser: Option<FileChooser>,
    pending: Option<Pending>,
    allow_close: bool,
    pub recent: Recent,
    /// The last error, shown until dismissed.
    pub error: Option<String>,
    /// The last notice (saved, opened with warnings, ...).
    pub notice: Option<String>,
    title: String,
    ctx: Option<egui::Context>,
    stats: FrameStats,
}

/// Which search overlays are drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Overlays {
    pub raw: bool,
    pub kept: bool,
    pub density: bool,
    pub failed: bool,
    pub edges: bool,
}

impl Default for Overlays {
    fn default() -> Self {
        Self {
            raw: true,
            kept: true,
            density: true,
            failed: true,
            edges: true,
        }
    }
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
        let preset = "rnd-fpr".to_string();
        let config = SearchConfig::preset(&preset).unwrap_or_default();
        Self {
            doc,
            tool: Tool::Select,
            selection: None,
            canvas: Canvas::default(),
            problems: Vec::new(),
            problems_rev: None,
            preset,
            config,
            seed: 0,
            run_budget: 300.0,
            stepper: None,
            view_node: None,
            playback: None,
            overlays: Overlays::default(),
            chooser: None,
            pending: None,
            allow_close: false,
            recent: Recent::load(config_dir.map(|d| d.join("recent.txt"))),
            error: None,
            notice: None,
            title: String::new(),
            ctx: Some(cc.egui_ctx.clone()),
            stats: FrameStats::new(),
        }
    }

    /// Opens `path` now, replacing the document (unsaved changes are the caller's concern).
    /// On failure the current puzzle stays and the error is shown.
    pub fn open_now(&mut self, path: &Path) {
        match Document::open(path) {
            Ok((doc, warnings)) => {
                self.replace_doc(doc);
                self.recent.add(path);
                self.error = None;
                self.notice = Some(if warnings.is_empty() {
                    format!("opened {}", path.display())
                } else {
                    format!("opened {}: {}", path.display(), warnings.join("; "))
                });
            }
            Err(e) => self.error = Some(format!("cannot open: {e}")),
        }
    }

    /// Opens `path`, asking first when there are unsaved changes.
    pub fn request_open(&mut self, path: PathBuf) {
        if self.doc.dirty() {
            self.pending = Some(Pending::Open(path));
        } else {
            self.open_now(&path);
        }
    }

    /// Starts a new puzzle, asking first when there are unsaved changes.
    pub fn request_new(&mut self) {
        if self.doc.dirty() {
            self.pending = Some(Pending::New);
        } else {
            self.new_now();
        }
    }

    fn new_now(&mut self) {
        self.replace_doc(Document::new(blank_puzzle(), None));
    }

    /// Puts `doc` in place of the document, with a fresh view and no search.
    fn replace_doc(&mut self, doc: Document) {
        self.doc = doc;
        self.problems_rev = None;
        self.selection = None;
        self.stepper = None;
        self.view_node = None;
        self.playback = None;
        self.canvas.fit_pending = true;
    }

    /// Saves to the document's path, or asks for one. Returns whether it was saved.
    pub fn save(&mut self) -> bool {
        match self.doc.save() {
            Ok(true) => {
                self.notice = self.doc.path().map(|p| format!("saved {}", p.display()));
                if let Some(p) = self.doc.path().map(Path::to_path_buf) {
                    self.recent.add(&p);
                }
                true
            }
            Ok(false) => {
                self.choose(Purpose::SaveAs);
                false
            }
            Err(e) => {
                self.error = Some(format!("cannot save: {e}"));
                false
            }
        }
    }

    fn save_as(&mut self, path: &Path) {
        match self.doc.save_as(path) {
            Ok(()) => {
                self.notice = Some(format!("saved {}", path.display()));
                self.recent.add(path);
            }
            Err(e) => self.error = Some(format!("cannot save: {e}")),
        }
    }

    fn choose(&mut self, purpose: Purpose) {
        let dir = self
            .doc
            .path()
            .and_then(Path::parent)
            .filter(|d| !d.as_os_str().is_empty())
            .map(Path::to_path_buf)
            .or_else(|| std::env::current_dir().ok())
            .unwrap_or_else(|| PathBuf::from("."));
        let stem = self.doc.path().and_then(Path::file_stem).map_or_else(
            || "untitled".to_string(),
            |s| s.to_string_lossy().into_owned(),
        );
        let name = match purpose {
            Purpose::Open | Purpose::OpenPlan => String::new(),
            Purpose::SaveAs => format!("{stem}.toml"),
            Purpose::ExportPng => format!("{stem}.png"),
        };
        self.chooser = Some(FileChooser::new(purpose, dir, &name));
    }

    /// Starts a fresh search of the current puzzle with the chosen configuration and seed.
    pub fn reset_search(&mut self) {
        self.view_node = None;
        self.playback = None;
        if !self.problems.is_empty() {
            self.stepper = None;
            self.error = Some("the puzzle has problems: fix them before searching".into());
            return;
        }
        self.stepper = Some(Stepper::start(
            self.doc.puzzle().clone(),
            self.config.clone(),
            self.seed,
            self.ctx.clone(),
        ));
    }

    /// Whether the running search is of the puzzle as it is now.
    pub fn search_current(&self) -> bool {
        self.stepper
            .as_ref()
            .is_some_and(|s| &s.puzzle == self.doc.puzzle())
    }

    /// One iteration of Alg. 1 (starting a search first when there is none for this puzzle).
    pub fn step_search(&mut self) {
        if !self.search_current() {
            self.reset_search();
        }
        if let Some(s) = &mut self.stepper {
            s.step();
        }
    }

    /// Iterations one after another, for at most [`Self::run_budget`] seconds of search.
    pub fn run_search(&mut self) {
        if !self.search_current() {
            self.reset_search();
        }
        let budget = std::time::Duration::from_secs_f64(self.run_budget.max(0.0));
        if let Some(s) = &mut self.stepper {
            s.run(budget);
        }
    }

    fn refresh_problems(&mut self) {
        if self.problems_rev != Some(self.doc.revision()) {
            self.problems = problems::problems(self.doc.puzzle());
            self.problems_rev = Some(self.doc.revision());
        }
    }

    fn shortcuts(&mut self, ctx: &egui::Context) {
        use egui::{Key, KeyboardShortcut, Modifiers};
        let sc = |m: Modifiers, k: Key| KeyboardShortcut::new(m, k);
        let cmd_shift = Modifiers::COMMAND | Modifiers::SHIFT;
        let (redo, undo, redo_y, save_as, save, open, new) = ctx.input_mut(|i| {
            let redo = i.consume_shortcut(&sc(cmd_shift, Key::Z));
            let undo = i.consume_shortcut(&sc(Modifiers::COMMAND, Key::Z));
            let redo_y = i.consume_shortcut(&sc(Modifiers::COMMAND, Key::Y));
            let save_as = i.consume_shortcut(&sc(cmd_shift, Key::S));
            let save = i.consume_shortcut(&sc(Modifiers::COMMAND, Key::S));
            let open = i.consume_shortcut(&sc(Modifiers::COMMAND, Key::O));
            let new = i.consume_shortcut(&sc(Modifiers::COMMAND, Key::N));
            (redo, undo, redo_y, save_as, save, open, new)
        });
        if self.chooser.is_some() || self.pending.is_some() {
            return;
        }
        if redo || redo_y {
            self.doc.redo();
        } else if undo {
            self.doc.undo();
        }
        if save_as {
            self.choose(Purpose::SaveAs);
        } else if save {
            self.save();
        }
        if open {
            self.choose(Purpose::Open);
        }
        if new {
            self.request_new();
        }
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let plain = |i: &egui::InputState, k: Key| i.key_pressed(k) && i.modifiers.is_none();
        for t in Tool::ALL {
            if ctx.input(|i| plain(i, t.key())) {
                self.tool = t;
            }
        }
        if ctx.input(|i| plain(i, Key::F)) {
            self.canvas.fit(self.doc.puzzle().bounds());
        }
        if ctx.input(|i| plain(i, Key::Delete) || plain(i, Key::Backspace))
            && let Some(s) = self.selection.take()
        {
            self.doc.edit(|p| tools::delete(p, s));
        }
        if ctx.input(|i| plain(i, Key::Escape)) {
            self.view_node = None;
            if let Some(p) = &mut self.playback {
                p.active = false;
            }
        }
    }

    fn title(&self) -> String {
        let name = self.doc.path().and_then(Path::file_name).map_or_else(
            || self.doc.puzzle().name.clone(),
            |n| n.to_string_lossy().into_owned(),
        );
        let mark = if self.doc.dirty() { " *" } else { "" };
        format!("{name}{mark} - subgoal")
    }

    fn handle_close(&mut self, ctx: &egui::Context) {
        if ctx.input(|i| i.viewport().close_requested()) && self.doc.dirty() && !self.allow_close {
            ctx.send_viewport_cmd(egui::ViewportCommand::CancelClose);
            self.pending = Some(Pending::Close);
        }
    }

    fn handle_drops(&mut self, ctx: &egui::Context) {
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
                self.error = Some(format!("cannot open the plan: {e}"));
                return;
            }
        };
        match crate::plan::validate(self.doc.puzzle(), &plan) {
            Ok(_) => {
                self.playback = Some(Playback::new(self.doc.puzzle(), plan));
                self.notice = Some(format!("{}: the plan is valid", path.display()));
            }
            Err(e) => {
                self.error = Some(format!(
                    "{}: the plan is not valid for this puzzle: {e}",
                    path.display()
                ))
            }
        }
    }

    fn export_png(&mut self, path: &Path) {
        let size = [
            self.canvas.rect.width().round().max(1.0) as u32,
            self.canvas.rect.height().round().max(1.0) as u32,
        ];
        let shapes = self.scene_shapes().0;
        let result = crate::render::Offscreen::new()
            .and_then(|mut r| r.render(&self.canvas.view, size, &shapes))
            .and_then(|img| crate::render::write_png(&img, path));
        match result {
            Ok(()) => self.notice = Some(format!("exported {}", path.display())),
            Err(e) => self.error = Some(format!("cannot export: {e}")),
        }
    }
}

impl eframe::App for EditorApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        self.frame_stats(frame);
        if let Some(s) = &mut self.stepper
            && s.poll()
            && let Some(plan) = s.plan().cloned()
            && self.playback.as_ref().is_none_or(|pb| pb.plan != plan)
        {
            self.playback = Some(Playback::new(self.doc.puzzle(), plan));
        }
        self.handle_close(&ctx);
        self.handle_drops(&ctx);
        self.shortcuts(&ctx);
        self.refresh_problems();
        let title = self.title();
        if title != self.title {
            ctx.send_viewport_cmd(egui::ViewportCommand::Title(title.clone()));
            self.title = title;
        }
        panels::menu_bar(self, ui);
        panels::status_bar(self, ui);
        panels::right_panel(self, ui);
        search_panel::left_panel(self, ui);
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                let (shapes, editable, labels) = self.scene_shapes();
                let scene = canvas::Scene {
                    shapes,
                    editable,
                    problems: &self.problems,
                    labels,
                };
                self.canvas
                    .show(ui, &mut self.doc, self.tool, &mut self.selection, scene);
            });
        if let Some(pb) = &mut self.playback
            && pb.active
            && pb.playing
        {
            pb.advance(ctx.input(|i| f64::from(i.stable_dt)));
            ctx.request_repaint();
        }
        self.dialogs(&ctx);
    }
}
