//! Live validation of the puzzle under edit: every problem that keeps it from being planned
//! ([`Puzzle::problems`]), with where to mark it on the canvas; and the warnings about a puzzle
//! that can be planned (what `subgoal check` warns: [`Puzzle::advice`] and a proof that it
//! cannot be solved, [`prove_unsolvable`]), from the same exact geometry as the planner.

use super::tools::Selection;
use crate::proof::prove_unsolvable;
use crate::puzzle::{ModelError, Puzzle, Subject};
use crate::task::Task;

/// One problem of the puzzle.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    pub message: String,
    /// What it is about, to select from the list and to mark on the canvas.
    pub about: Option<Selection>,
    /// The model's problem itself (its kind and field).
    pub error: ModelError,
}

/// The selection that shows a problem's subject.
fn selection_of(subject: Subject) -> Selection {
    match subject {
        Subject::Agent => Selection::Agent,
        Subject::Goal => Selection::Goal,
        Subject::Wall(i) => Selection::Wall(i),
        Subject::Object(i) => Selection::Object(i),
        Subject::Hum(i) => Selection::Hum(i),
    }
}

/// Every problem of the puzzle, as the model reports them.
pub fn problems(p: &Puzzle) -> Vec<Problem> {
    p.problems()
        .into_iter()
        .map(|error| Problem {
            message: error.to_string(),
            about: error.subject.map(selection_of),
            error,
        })
        .collect()
}

/// The warnings about `p` when it has no problems (none otherwise: the problems come first):
/// its advice, then why it cannot be solved, if that is proven.
pub fn warnings(p: &Puzzle) -> Vec<String> {
    if !p.problems().is_empty() {
        return Vec::new();
    }
    let mut out = p.advice();
    if let Some(reason) = prove_unsolvable(&Task::new(p.clone())) {
        out.push(format!("cannot be solved: {reason}"));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_valid_puzzle_has_no_problems_and_overlaps_are_listed() {
        let mut p = crate::puzzle::load("puzzles/four-blocks.toml".as_ref())
            .unwrap()
            .puzzle;
        assert!(problems(&p).is_empty());
        p.agent.start = p.objects[0].shape.center;
        p.objects[1].shape.center = p.objects[2].shape.center;
        for o in &mut p.objects {
            o.goal = false;
        }
        let found = problems(&p);
        assert!(
            found
                .iter()
                .any(|f| f.error.kind == crate::puzzle::ProblemKind::GoalObject)
        );
        assert!(found.iter().any(|f| f.about == Some(Selection::Agent)));
        assert!(found.iter().any(|f| f.about == Some(Selection::Object(1))));
    }

    #[test]
    fn a_goal_region_inside_a_wall_is_warned_about_and_a_free_one_is_not() {
        let mut p = crate::puzzle::load("puzzles/free-cube.toml".as_ref())
            .unwrap()
            .puzzle;
        assert!(warnings(&p).is_empty());
        // The goal region inside the east wall: valid, but never reached.
        p.goal.center = [2.05, 0.0];
        let found = warnings(&p);
        assert!(found.iter().any(|w| w.starts_with("goal: ")), "{found:?}");
        assert!(
            found.iter().any(|w| w.starts_with("cannot be solved: ")),
            "{found:?}"
        );
        // With a problem, only the problem is shown.
        p.objects[0].goal = false;
        assert!(warnings(&p).is_empty());
    }

    #[test]
    fn a_field_error_is_reported_alone_without_touching_the_geometry() {
        let mut p = crate::puzzle::load("puzzles/four-blocks.toml".as_ref())
            .unwrap()
            .puzzle;
        p.walls[0].shape.center[0] = f64::NAN;
        p.objects[1].shape.size[1] = -1.0;
        let found = problems(&p);
        assert_eq!(found.len(), 1, "{found:?}");
        assert!(found[0].message.starts_with("walls[0].center"), "{found:?}");
        assert_eq!(found[0].about, Some(Selection::Wall(0)));
    }
}
