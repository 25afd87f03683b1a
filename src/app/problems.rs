//! Live validation of the puzzle under edit: every problem that keeps it from being planned
//! ([`Puzzle::problems`]), with where to mark it on the canvas.

use super::tools::Selection;
use crate::puzzle::{ModelError, Puzzle, Subject};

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
