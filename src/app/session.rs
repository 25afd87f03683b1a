//! The search concern of the editor: the configuration and seed of the next search, the search
//! running on its worker thread, what of it is shown, and the plan played back.

use super::playback::Playback;
use super::stepper::Stepper;
use crate::puzzle::Puzzle;
use crate::search::{Preset, SearchConfig};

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

/// The search of the puzzle and what of it is shown.
pub struct Session {
    /// The configuration of the next search (a Table I preset, with its switches changeable).
    pub config: SearchConfig,
    pub seed: u64,
    /// Search time one Run may use before it pauses, seconds.
    pub run_budget: f64,
    /// Wall-clock seconds of anytime improvement per Improve.
    pub improve_budget: f64,
    pub stepper: Option<Stepper>,
    /// The search configuration shown on the canvas.
    pub view_node: Option<usize>,
    pub playback: Option<Playback>,
    pub overlays: Overlays,
    /// The context to repaint when the worker reports (none in tests without a window).
    ctx: Option<egui::Context>,
}

impl Session {
    /// No search yet: Rnd+FPR, seed 0, a Run budget of 300 s.
    pub fn new(ctx: Option<egui::Context>) -> Self {
        Self {
            config: Preset::RndFpr.config(),
            seed: 0,
            run_budget: 300.0,
            improve_budget: 10.0,
            stepper: None,
            view_node: None,
            playback: None,
            overlays: Overlays::default(),
            ctx,
        }
    }

    /// Drops the search and everything shown of it.
    pub fn clear(&mut self) {
        self.stepper = None;
        self.view_node = None;
        self.playback = None;
    }

    /// Whether the search is of `puzzle` as it is now.
    pub fn current(&self, puzzle: &Puzzle) -> bool {
        self.stepper.as_ref().is_some_and(|s| &s.puzzle == puzzle)
    }

    /// Starts a fresh search of `puzzle` with the chosen configuration and seed.
    pub fn reset(&mut self, puzzle: &Puzzle) {
        self.view_node = None;
        self.playback = None;
        self.stepper = Some(Stepper::start(
            puzzle.clone(),
            self.config.clone(),
            self.seed,
            self.ctx.clone(),
        ));
    }

    /// One iteration of Alg. 1 (starting a search of `puzzle` first when there is none for it).
    pub fn step(&mut self, puzzle: &Puzzle) {
        if !self.current(puzzle) {
            self.reset(puzzle);
        }
        if let Some(s) = &mut self.stepper {
            s.step();
        }
    }

    /// Iterations one after another, for at most [`Session::run_budget`] seconds of search.
    pub fn run(&mut self, puzzle: &Puzzle) {
        if !self.current(puzzle) {
            self.reset(puzzle);
        }
        let budget = std::time::Duration::from_secs_f64(self.run_budget.max(0.0));
        if let Some(s) = &mut self.stepper {
            s.run(budget);
        }
    }

    /// Once solved: anytime improvement rounds for [`Session::improve_budget`] seconds.
    pub fn improve(&mut self) {
        let budget = std::time::Duration::from_secs_f64(self.improve_budget.max(0.0));
        if let Some(s) = &mut self.stepper {
            s.improve(budget);
        }
    }

    /// Pauses a running search (or improvement).
    pub fn pause(&mut self) {
        if let Some(s) = &mut self.stepper {
            s.pause();
        }
    }

    /// Takes in what the worker reported; when it found a plan not yet played back, plays it
    /// back on `puzzle`.
    pub fn poll(&mut self, puzzle: &Puzzle) {
        if let Some(s) = &mut self.stepper
            && s.poll()
            && let Some(plan) = s.plan().cloned()
            && self.playback.as_ref().is_none_or(|pb| pb.plan != plan)
        {
            self.playback = Some(Playback::new(puzzle, plan));
        }
    }

    /// Back to the puzzle under edit: no configuration shown, the playback hidden.
    pub fn stop_showing(&mut self) {
        self.view_node = None;
        if let Some(p) = &mut self.playback {
            p.active = false;
        }
    }
}
