//! Live validation of the puzzle under edit: every problem that keeps it from being planned,
//! with where to mark it on the canvas.

use super::tools::Selection;
use crate::geometry::{Mover, Obstacle, Vec2, World};
use crate::puzzle::Puzzle;

/// One problem of the puzzle.
#[derive(Debug, Clone, PartialEq)]
pub struct Problem {
    pub message: String,
    /// What it is about, to select from the list and to mark on the canvas.
    pub about: Option<Selection>,
}

fn name_of(p: &Puzzle, o: Obstacle) -> String {
    match o {
        Obstacle::Wall(i) => format!("wall '{}'", p.walls[i].name),
        Obstacle::Object(i) => format!("object '{}'", p.objects[i].name),
        Obstacle::Limits => "the workspace limits".into(),
    }
}

/// Every problem found: the model's field checks (only the first of these, as the rest may not
/// be checkable), then the goal object, the Hum subgoals' objects and every start collision.
pub fn problems(p: &Puzzle) -> Vec<Problem> {
    let mut out = Vec::new();
    let first = match p.validate() {
        Ok(()) => return out,
        Err(e) => e,
    };
    // Problems the checks below find for themselves; anything else is a field error that may
    // make the geometry meaningless, so it is reported alone.
    // (The model's checks run in order: numbers and sizes, then the goal object, then the Hum
    // subgoals' objects, then collisions; so past any of these three, the shapes are sound.)
    let later = first.field == "objects"
        || first.message.contains("in collision")
        || (first.field.starts_with("hum[") && first.field.ends_with(".object"));
    if !later {
        out.push(Problem {
            message: first.to_string(),
            about: None,
        });
        return out;
    }
    match p.objects.iter().filter(|o| o.goal).count() {
        1 => {}
        0 => out.push(Problem {
            message: "no goal object: choose one in the properties of an object".into(),
            about: None,
        }),
        n => out.push(Problem {
            message: format!("{n} goal objects: exactly one is allowed"),
            about: None,
        }),
    }
    for (i, h) in p.hum_subgoals.iter().enumerate() {
        if let Some(n) = &h.object
            && p.object_index(n).is_none()
        {
            out.push(Problem {
                message: format!("Hum subgoal {} names no object '{n}'", i + 1),
                about: Some(Selection::Hum(i)),
            });
        }
    }
    let world = World::new(p);
    let objects: Vec<Vec2> = p
        .objects
        .iter()
        .map(|o| Vec2::from(o.shape.center))
        .collect();
    if let Some(hit) = world.collision(&objects, Mover::Free, Vec2::from(p.agent.start)) {
        out.push(Problem {
            message: format!("the agent starts in collision with {}", name_of(p, hit)),
            about: Some(Selection::Agent),
        });
    }
    for i in 0..p.objects.len() {
        if let Some(hit) = world.object_collision(&objects, i) {
            // Each overlapping pair of objects once.
            if matches!(hit, Obstacle::Object(j) if j < i) {
                continue;
            }
            out.push(Problem {
                message: format!(
                    "object '{}' overlaps {}",
                    p.objects[i].name,
                    name_of(p, hit)
                ),
                about: Some(Selection::Object(i)),
            });
        }
    }
    if out.is_empty() {
        out.push(Problem {
            message: first.to_string(),
            about: None,
        });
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
                .any(|f| f.message.starts_with("no goal object"))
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
    }
}
