//! What every fuzz target checks of one input, shared with `tests/fuzz_regressions.rs`, which
//! runs the inputs kept in `tests/data/fuzz` through the same functions.
//!
//! Each reader must return an error or a value, never panic, and in bounded time; what it
//! accepts must hold up: a puzzle is valid and survives a save and a reload, a plan JSON writes
//! back to itself, demonstrations apply to a puzzle that stays valid.

// Each fuzz target uses one of these functions.
#![allow(dead_code)]

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use subgoal::plan::{Plan, validate};
use subgoal::puzzle::{self, Demos, Puzzle, rai};

/// The puzzle the plan and demonstration targets check their inputs against.
fn free_cube() -> Puzzle {
    puzzle::from_toml_str(
        include_str!("../puzzles/free-cube.toml"),
        Path::new("free-cube.toml"),
    )
    .expect("the project's own puzzle loads")
}

/// The native TOML reader, as a draft (the editor's) and as a plannable puzzle.
pub fn toml_reader(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let path = Path::new("fuzz.toml");
    if let Ok((draft, _problem)) = puzzle::draft_from_toml_str(text, path) {
        let saved = puzzle::to_toml_string(&draft).expect("a draft writes as TOML");
        let (again, _) = puzzle::draft_from_toml_str(&saved, path)
            .unwrap_or_else(|e| panic!("a saved draft reads back: {e}\n{saved}"));
        assert_eq!(
            puzzle::to_toml_string(&again).expect("writes"),
            saved,
            "a draft reads back as itself"
        );
    }
    if let Ok(p) = puzzle::from_toml_str(text, path) {
        assert_eq!(p.validate(), Ok(()), "an accepted puzzle is valid");
        let _ = p.advice();
    }
}

/// Names of the in-memory files of the `.g` target: the scene is the first.
const G_FILES: [&str; 4] = ["a.g", "b.g", "c.g", "d.g"];

/// The `.g` reader and importer, with includes from an in-memory file set: the input is split
/// at lines `%%` into `/mem/a.g` (the scene), `/mem/b.g`, `/mem/c.g` and `/mem/d.g`.
pub fn g_reader(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let files: HashMap<PathBuf, String> = text
        .split("\n%%\n")
        .zip(G_FILES)
        .map(|(t, n)| (Path::new("/mem").join(n), t.to_string()))
        .collect();
    let read = |p: &Path| {
        files
            .get(p)
            .cloned()
            .ok_or_else(|| "not in the in-memory file set".to_string())
    };
    let scene = Path::new("/mem/a.g");
    let Ok(imported) = rai::import_with_files(scene, &read, &rai::ImportOptions::default()) else {
        return;
    };
    let p = imported.puzzle;
    assert_eq!(p.validate(), Ok(()), "an imported puzzle is valid");
    let _ = p.advice();
    for dialect in [rai::Dialect::Robotic, rai::Dialect::Benchmark] {
        let g = rai::to_g_string(&p, dialect);
        let back = rai::import_str(&g, Path::new("/mem/export.g"))
            .unwrap_or_else(|e| panic!("an export in {dialect:?} reads back: {e}\n{g}"))
            .puzzle;
        assert_eq!(back.walls.len(), p.walls.len());
        assert_eq!(back.objects.len(), p.objects.len());
        assert_eq!(back.hum_subgoals.len(), p.hum_subgoals.len());
    }
}

/// The plan JSON reader: an accepted plan writes back to itself and validates (or not)
/// against a puzzle without a panic.
pub fn plan_reader(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let path = Path::new("fuzz.json");
    let Ok(plan) = Plan::from_json_str(text, path) else {
        return;
    };
    let again = Plan::from_json_str(&plan.to_json_string(), path)
        .unwrap_or_else(|e| panic!("a written plan reads back: {e}"));
    assert_eq!(again, plan, "a plan reads back as itself");
    let _ = validate(&free_cube(), &plan);
}

/// The demonstration reader: accepted subgoals apply to a puzzle (or are refused) and the
/// puzzle stays valid.
pub fn demo_reader(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let path = Path::new("fuzz-demos.toml");
    let Ok(demos) = Demos::from_toml_str(text, path) else {
        return;
    };
    let mut p = free_cube();
    if demos.apply(&mut p, path).is_ok() {
        assert_eq!(
            p.validate(),
            Ok(()),
            "a puzzle with demonstrations is valid"
        );
    }
}
