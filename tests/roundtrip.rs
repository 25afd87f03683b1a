//! Files round-trip: TOML save/load is exact, `.g` export/import gives the same puzzle.

mod common;

use std::path::Path;

use subgoal::puzzle::{self, HumSubgoal, Puzzle, rai};

fn toml_roundtrip(p: &Puzzle, what: &str) {
    let text = puzzle::to_toml_string(p).expect("writes");
    let back = puzzle::from_toml_str(&text, Path::new("roundtrip.toml"))
        .unwrap_or_else(|e| panic!("{what}: {e}\n{text}"));
    assert_eq!(&back, p, "{what}: TOML load(save(p)) != p");
    assert_eq!(
        puzzle::to_toml_string(&back).expect("writes"),
        text,
        "{what}: saving twice differs"
    );
}

/// Exports `p` in both dialects and imports each back; both must give the same puzzle, read
/// as the dialect it was written in.
fn g_roundtrip(p: &Puzzle, what: &str) -> Puzzle {
    let mut backs = Vec::new();
    for (dialect, read_as) in [
        (rai::Dialect::Robotic, rai::ReadAs::Robotic),
        (rai::Dialect::Benchmark, rai::ReadAs::Benchmark),
    ] {
        let text = rai::to_g_string(p, dialect);
        let back = rai::import_str(&text, Path::new("roundtrip.g"))
            .unwrap_or_else(|e| panic!("{what} ({dialect:?}): {e}\n{text}"));
        assert!(back.warnings.is_empty(), "{what}: {:?}", back.warnings);
        assert_eq!(back.read_as, read_as, "{what}: {dialect:?}");
        backs.push(back.puzzle);
    }
    assert_eq!(
        backs[0], backs[1],
        "{what}: the two dialects import differently"
    );
    backs.remove(0)
}

#[test]
fn own_puzzles_roundtrip_through_toml_and_g() {
    let files = common::own_puzzles();
    assert!(files.len() >= 8, "puzzles/ holds {} puzzles", files.len());
    for f in files {
        let what = f.display().to_string();
        let p = puzzle::load(&f).unwrap_or_else(|e| panic!("{e}")).puzzle;
        // The files in puzzles/ are kept in canonical form.
        let on_disk = std::fs::read_to_string(&f).expect("reads");
        assert_eq!(
            puzzle::to_toml_string(&p).expect("writes"),
            on_disk,
            "{what} is not canonical: re-save it"
        );
        toml_roundtrip(&p, &what);
        assert_eq!(g_roundtrip(&p, &what), p, "{what}: .g export then import");
    }
}

#[test]
fn benchmark_scenes_roundtrip_through_toml_and_g() {
    let Some(dir) = common::benchmarks() else {
        return;
    };
    for f in common::scenes(&dir) {
        let what = f.display().to_string();
        let p = puzzle::load(&f).unwrap_or_else(|e| panic!("{e}")).puzzle;
        toml_roundtrip(&p, &what);
        assert_eq!(g_roundtrip(&p, &what), p, "{what}: .g export then import");
    }
}

#[test]
fn awkward_names_rotations_and_tied_subgoals_survive_g_export() {
    let mut p = puzzle::load(&common::own("walled-goal"))
        .expect("loads")
        .puzzle;
    // A non-goal object called "obj" (the goal object's frame name in .g), a wall called
    // "floor" (a support surface in .g), names with spaces and quotes, a rotated wall, a
    // subgoal tied to an object and a multi-line description.
    p.objects[0].name = "obj".into();
    p.objects[1].name = "it's a \"block\"".into();
    p.walls[0].name = "floor".into();
    p.walls[1].name = "sub-goal7".into();
    p.walls[2].name = "north wall".into();
    p.walls.push(subgoal::puzzle::Wall {
        name: "tilted".into(),
        shape: subgoal::puzzle::RoundedBox {
            center: [0.5, 0.5],
            size: [0.6, 0.1],
            radius: 0.01,
            angle: 0.7,
        },
        color: [0.2, 0.3, 0.4],
    });
    p.hum_subgoals = vec![
        HumSubgoal {
            position: [0.3, -0.4],
            object: Some("cube".into()),
            grasp: Some([0.35, -0.05]),
        },
        HumSubgoal {
            position: [-0.5, 0.25],
            object: None,
            grasp: None,
        },
    ];
    p.description = "line one\nline 'two' with \\ backslash".into();
    p.validate().expect("still valid");
    toml_roundtrip(&p, "edited");
    let back = g_roundtrip(&p, "edited");
    let tilted = back
        .walls
        .iter()
        .find(|w| w.name == "tilted")
        .expect("tilted wall");
    assert!(
        (tilted.shape.angle - 0.7).abs() < 1e-12,
        "{}",
        tilted.shape.angle
    );
    // Apart from the angle's last bits, the puzzle is the same.
    let mut expect = p.clone();
    expect.walls.last_mut().expect("has walls").shape.angle = tilted.shape.angle;
    assert_eq!(back, expect);
}

#[test]
fn plan_json_reads_back_bit_for_bit() {
    use subgoal::search::{ForwardSearch, Preset, Status};
    let p = puzzle::load(&common::own("walled-goal"))
        .expect("loads")
        .puzzle;
    let mut s = ForwardSearch::new(p, Preset::RndFpr.config(), 1);
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
    let Status::Solved(plan) = s.run(Some(deadline), |_| {}).clone() else {
        panic!("walled-goal not solved")
    };
    let text = plan.to_json_string();
    let back = subgoal::plan::Plan::from_json_str(&text, Path::new("plan.json")).expect("reads");
    assert_eq!(back, plan, "every coordinate must read back exactly");
    assert_eq!(back.to_json_string(), text);
    // Numbers whose shortest decimal form the fast parser used to round wrongly.
    let tricky = "{\"format\": 1, \"segments\": [{\"kind\": \"move\", \"path\": [[0.30000000000000004, 2.2250738585072014e-308], [1.7976931348623157e308, 0.1]]}]}";
    let t = subgoal::plan::Plan::from_json_str(tricky, Path::new("t.json")).expect("reads");
    assert_eq!(
        t.segments[0].path()[0],
        [0.30000000000000004, 2.2250738585072014e-308]
    );
}
