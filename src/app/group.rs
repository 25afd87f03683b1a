//! Edits of a whole selection: delete, move, duplicate, and copy / paste through the clipboard
//! as puzzle TOML (so that parts travel between two editor windows, or from a text editor).
//!
//! Pasted parts keep their shapes and colours; a name already used gets a fresh one (and the
//! pasted Hum subgoals follow their object's new name); a pasted goal object stays the goal
//! object only when the puzzle has none.

use std::collections::HashMap;
use std::path::Path;

use super::selection::Selected;
use super::tools::{self, Selection};
use crate::puzzle::{self, LoadError, Puzzle};

/// What the clipboard text is called in error messages.
pub const CLIPBOARD: &str = "clipboard";

/// Deletes every selected part (the agent and the goal region cannot be deleted); a deleted
/// object's Hum subgoals go with it.
pub fn delete_all(p: &mut Puzzle, sel: &Selected) {
    let mut hums: Vec<usize> = kind(sel, |s| match s {
        Selection::Hum(i) => Some(i),
        _ => None,
    });
    hums.sort_unstable();
    for i in hums.into_iter().rev() {
        tools::delete(p, Selection::Hum(i));
    }
    let mut objects = kind(sel, |s| match s {
        Selection::Object(i) => Some(i),
        _ => None,
    });
    objects.sort_unstable();
    for i in objects.into_iter().rev() {
        tools::delete(p, Selection::Object(i));
    }
    let mut walls = kind(sel, |s| match s {
        Selection::Wall(i) => Some(i),
        _ => None,
    });
    walls.sort_unstable();
    for i in walls.into_iter().rev() {
        tools::delete(p, Selection::Wall(i));
    }
}

fn kind(sel: &Selected, f: impl Fn(Selection) -> Option<usize>) -> Vec<usize> {
    sel.items().iter().filter_map(|&s| f(s)).collect()
}

/// Moves every selected part by `d` meters.
pub fn translate(p: &mut Puzzle, sel: &Selected, d: [f64; 2]) {
    for &s in sel.items() {
        if let Some(c) = tools::selected_center(p, s) {
            tools::set_center(p, s, [c[0] + d[0], c[1] + d[1]]);
        }
    }
}

/// The selected walls, objects and Hum subgoals (with the Hum subgoals of selected objects) as
/// a puzzle of their own, with `p`'s agent and goal region.
pub fn fragment(p: &Puzzle, sel: &Selected) -> Puzzle {
    let mut walls: Vec<usize> = kind(sel, |s| match s {
        Selection::Wall(i) if i < p.walls.len() => Some(i),
        _ => None,
    });
    walls.sort_unstable();
    let mut objects: Vec<usize> = kind(sel, |s| match s {
        Selection::Object(i) if i < p.objects.len() => Some(i),
        _ => None,
    });
    objects.sort_unstable();
    let names: Vec<&str> = objects
        .iter()
        .map(|&i| p.objects[i].name.as_str())
        .collect();
    let hums = p
        .hum_subgoals
        .iter()
        .enumerate()
        .filter(|(i, h)| {
            sel.contains(Selection::Hum(*i))
                || h.object.as_deref().is_some_and(|n| names.contains(&n))
        })
        .map(|(_, h)| h.clone())
        .collect();
    Puzzle {
        name: format!("selection of {}", p.name),
        description: String::new(),
        agent: p.agent,
        goal: p.goal,
        walls: walls.iter().map(|&i| p.walls[i].clone()).collect(),
        objects: objects.iter().map(|&i| p.objects[i].clone()).collect(),
        hum_subgoals: hums,
    }
}

/// Adds the walls, objects and Hum subgoals of `part` to `p`, moved by `offset` meters;
/// returns the added parts.
pub fn paste(p: &mut Puzzle, part: &Puzzle, offset: [f64; 2]) -> Selected {
    let shift = |c: [f64; 2]| [c[0] + offset[0], c[1] + offset[1]];
    let mut added = Vec::new();
    let mut renamed: HashMap<String, String> = HashMap::new();
    for w in &part.walls {
        let mut w = w.clone();
        w.name = unused(p, &w.name);
        w.shape.center = shift(w.shape.center);
        added.push(Selection::Wall(p.walls.len()));
        p.walls.push(w);
    }
    for o in &part.objects {
        let mut o = o.clone();
        let name = unused(p, &o.name);
        renamed.insert(o.name.clone(), name.clone());
        o.name = name;
        o.goal = o.goal && p.goal_object().is_none();
        o.shape.center = shift(o.shape.center);
        added.push(Selection::Object(p.objects.len()));
        p.objects.push(o);
    }
    for h in &part.hum_subgoals {
        let mut h = h.clone();
        h.position = shift(h.position);
        h.object = h.object.and_then(|n| match renamed.get(&n) {
            Some(m) => Some(m.clone()),
            None => p.object_index(&n).is_some().then_some(n),
        });
        added.push(Selection::Hum(p.hum_subgoals.len()));
        p.hum_subgoals.push(h);
    }
    Selected::of(added)
}

/// `name` when no wall or object has it yet, else a fresh name with its letters as prefix.
fn unused(p: &Puzzle, name: &str) -> String {
    let taken = p.walls.iter().any(|w| w.name == name) || p.objects.iter().any(|o| o.name == name);
    if !taken && !name.is_empty() {
        return name.to_string();
    }
    let prefix = name.trim_end_matches(|c: char| c.is_ascii_digit() || c == '_');
    tools::fresh_name(p, if prefix.is_empty() { "part" } else { prefix })
}

/// Copies of the selected parts, `offset` meters away; returns the copies.
pub fn duplicate(p: &mut Puzzle, sel: &Selected, offset: [f64; 2]) -> Selected {
    let part = fragment(p, sel);
    paste(p, &part, offset)
}

/// The clipboard text of the selection: puzzle TOML (see docs/puzzle-format.md). `None` when
/// nothing copyable is selected or a number is not finite.
pub fn to_clipboard(p: &Puzzle, sel: &Selected) -> Option<String> {
    let part = fragment(p, sel);
    if part.walls.is_empty() && part.objects.is_empty() && part.hum_subgoals.is_empty() {
        return None;
    }
    puzzle::to_toml_string(&part).ok()
}

/// The parts in clipboard text: puzzle TOML, as a draft (it need not be plannable), errors
/// naming the line and field.
pub fn from_clipboard(text: &str) -> Result<Puzzle, LoadError> {
    puzzle::draft_from_toml_str(text, Path::new(CLIPBOARD)).map(|(p, _)| p)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> Puzzle {
        crate::puzzle::load("puzzles/free-cube.toml".as_ref())
            .unwrap()
            .puzzle
    }

    #[test]
    fn copy_then_paste_adds_renamed_copies_and_keeps_one_goal_object() {
        let mut p = cube();
        let goal = p.goal_object().unwrap();
        let sel = Selected::of([Selection::Wall(0), Selection::Object(goal)]);
        let text = to_clipboard(&p, &sel).expect("copyable");
        let part = from_clipboard(&text).expect("reads back");
        let (nw, no) = (p.walls.len(), p.objects.len());
        let added = paste(&mut p, &part, [0.1, 0.0]);
        assert_eq!(added.len(), 2);
        assert_eq!((p.walls.len(), p.objects.len()), (nw + 1, no + 1));
        assert_ne!(p.walls[nw].name, p.walls[0].name);
        assert!((p.walls[nw].shape.center[0] - p.walls[0].shape.center[0] - 0.1).abs() < 1e-9);
        assert_eq!(p.objects.iter().filter(|o| o.goal).count(), 1);
    }

    #[test]
    fn deleting_a_mixed_selection_removes_exactly_those_parts() {
        let mut p = cube();
        p.hum_subgoals.push(crate::puzzle::HumSubgoal {
            position: [0.0, 0.0],
            object: None,
            grasp: None,
        });
        let names: Vec<String> = p.walls.iter().map(|w| w.name.clone()).collect();
        let sel = Selected::of([Selection::Wall(2), Selection::Wall(0), Selection::Hum(0)]);
        delete_all(&mut p, &sel);
        assert!(p.hum_subgoals.is_empty());
        let left: Vec<&str> = p.walls.iter().map(|w| w.name.as_str()).collect();
        let want: Vec<&str> = names
            .iter()
            .enumerate()
            .filter(|(i, _)| *i != 0 && *i != 2)
            .map(|(_, n)| n.as_str())
            .collect();
        assert_eq!(left, want);
    }

    #[test]
    fn bad_clipboard_text_names_its_line() {
        let e = from_clipboard("format = 1\nname = 3\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("clipboard") && e.contains('2'), "{e}");
    }
}
