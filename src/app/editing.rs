//! The editing concern of the editor: the document, the tool, the selection, the canvas and the
//! live validation of the puzzle under edit.

use super::canvas::Canvas;
use super::demo_mode::{self, DemoMode};
use super::document::Document;
use super::problems::{self, Problem};
use super::selection::Selected;
use super::tools::Tool;

/// What is being edited and how it is shown.
pub struct Editing {
    pub doc: Document,
    pub tool: Tool,
    pub selection: Selected,
    pub canvas: Canvas,
    /// The problems of the puzzle as it is now (see [`Editing::refresh_problems`]).
    pub problems: Vec<Problem>,
    /// The warnings about the puzzle as it is now, when it has no problems
    /// ([`problems::warnings`]); they do not keep it from being searched.
    pub warnings: Vec<String>,
    /// The document revision `problems` and `warnings` were computed for.
    problems_rev: Option<u64>,
    /// The demonstration being recorded (kept while other tools are used).
    pub demo: Option<DemoMode>,
}

impl Editing {
    /// Editing `doc` with the select tool, nothing selected.
    pub fn new(doc: Document) -> Self {
        Self {
            doc,
            tool: Tool::Select,
            selection: Selected::none(),
            canvas: Canvas::default(),
            problems: Vec::new(),
            warnings: Vec::new(),
            problems_rev: None,
            demo: None,
        }
    }

    /// The demonstration of the puzzle as it is now: the one in progress, or a fresh one when
    /// there is none or the scene changed since it began.
    pub fn demo_mut(&mut self) -> &mut DemoMode {
        let p = self.doc.puzzle();
        let stale = self
            .demo
            .as_ref()
            .is_none_or(|d| !demo_mode::same_scene(d.demo.puzzle(), p));
        if stale {
            self.demo = Some(DemoMode::new(p));
        }
        self.demo.get_or_insert_with(|| DemoMode::new(p))
    }

    /// Whether the canvas shows the demonstration (the Demonstrate tool is on).
    pub fn demonstrating(&self) -> bool {
        self.tool == super::tools::Tool::Demonstrate
    }

    /// Puts `doc` in place of the document, with a fresh view.
    pub fn replace_doc(&mut self, doc: Document) {
        self.doc = doc;
        self.demo = None;
        self.problems_rev = None;
        self.selection = Selected::none();
        self.canvas.fit_pending = true;
    }

    /// Recomputes the problems and warnings when the document changed since they were
    /// computed, and drops selected parts that no longer exist.
    pub fn refresh_problems(&mut self) {
        if self.problems_rev != Some(self.doc.revision()) {
            let p = self.doc.puzzle();
            self.selection
                .retain(|s| super::tools::selected_center(p, s).is_some());
            self.problems = problems::problems(self.doc.puzzle());
            self.warnings = problems::warnings(self.doc.puzzle());
            self.problems_rev = Some(self.doc.revision());
        }
    }

    /// Fits the view to the puzzle.
    pub fn fit(&mut self) {
        self.canvas.fit(self.doc.puzzle().bounds());
    }
}
