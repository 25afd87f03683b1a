//! Demonstrate mode: the user drives the agent (drag it, or the arrow keys), clicks an object
//! the agent touches to pick it and clicks again to put it down. The demonstration
//! ([`crate::demonstration`]) is validated as it goes, can be played back and saved as a plan,
//! and its places become Hum subgoals when the user keeps them. Its steps have their own undo.

use crate::demonstration::Demonstration;
use crate::puzzle::Puzzle;

/// Demonstration steps kept for undo.
pub const DEMO_UNDO_LIMIT: usize = 500;

/// The validator's word on a demonstration, computed when it changes.
#[derive(Debug, Clone, PartialEq)]
pub struct Verdict {
    /// `Ok` while every motion so far is valid, else the validator's message.
    pub motion: Result<(), String>,
    /// Whether it is a full plan: valid, goal reached, nothing carried.
    pub solves: bool,
    pub carries: usize,
    /// Agent path length, meters.
    pub length: f64,
}

/// A demonstration being recorded in the editor.
#[derive(Debug, Clone)]
pub struct DemoMode {
    pub demo: Demonstration,
    undo: Vec<Demonstration>,
    /// Whether the places of every object (not only the goal object's) become Hum subgoals.
    pub every_object: bool,
    /// The agent is being dragged; the pointer's offset from the agent, meters.
    pub(super) grab: Option<[f64; 2]>,
    /// The last message for the user (a pick that could not be made, ...).
    pub message: Option<String>,
    pub verdict: Verdict,
}

/// Whether two puzzles have the same scene (agent, goal, walls, objects), whatever their names
/// and Hum subgoals.
pub fn same_scene(a: &Puzzle, b: &Puzzle) -> bool {
    a.agent == b.agent && a.goal == b.goal && a.walls == b.walls && a.objects == b.objects
}

fn verdict(d: &Demonstration) -> Verdict {
    let plan = d.plan();
    Verdict {
        motion: d.check().map(|_| ()).map_err(|e| e.to_string()),
        solves: d.solves(),
        carries: plan.carries(),
        length: plan.length(),
    }
}

impl DemoMode {
    /// A fresh demonstration of `puzzle` from its start.
    pub fn new(puzzle: &Puzzle) -> Self {
        let demo = Demonstration::new(puzzle);
        let verdict = verdict(&demo);
        Self {
            demo,
            undo: Vec::new(),
            every_object: false,
            grab: None,
            message: None,
            verdict,
        }
    }

    /// Remembers the demonstration before a step (a drag, a key, a pick or a place).
    pub fn checkpoint(&mut self) {
        self.undo.push(self.demo.clone());
        if self.undo.len() > DEMO_UNDO_LIMIT {
            self.undo.remove(0);
        }
    }

    /// Drops the last checkpoint when the step it was taken for changed nothing.
    pub fn drop_checkpoint_if_unchanged(&mut self) {
        if self
            .undo
            .last()
            .is_some_and(|d| d.plan() == self.demo.plan() && d.carried() == self.demo.carried())
        {
            self.undo.pop();
        }
    }

    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// Undoes the last step; whether there was one.
    pub fn undo(&mut self) -> bool {
        match self.undo.pop() {
            Some(d) => {
                self.demo = d;
                self.grab = None;
                self.refresh();
                true
            }
            None => false,
        }
    }

    /// Re-runs the validator (after a change).
    pub fn refresh(&mut self) {
        self.verdict = verdict(&self.demo);
    }

    /// A click on the canvas at `at` hitting object `hit` (if any): puts the carried object
    /// down, or picks the object clicked; one undo step when something changed.
    pub fn click(&mut self, hit: Option<usize>) {
        self.checkpoint();
        self.message = None;
        if let Some(i) = self.demo.carried() {
            self.demo.place();
            let name = &self.demo.puzzle().objects[i].name;
            self.message = Some(format!("put {name} down"));
        } else if let Some(i) = hit {
            if let Err(e) = self.demo.pick(i) {
                self.message = Some(e.to_string());
            }
        } else {
            self.message = Some("click an object the agent touches to pick it".into());
        }
        self.drop_checkpoint_if_unchanged();
        self.refresh();
    }

    /// Drives the agent by `d` meters (an arrow key): one undo step.
    pub fn drive_by(&mut self, d: [f64; 2]) {
        self.checkpoint();
        let a = self.demo.agent();
        self.demo.drive([a[0] + d[0], a[1] + d[1]]);
        self.drop_checkpoint_if_unchanged();
        self.refresh();
    }
}
