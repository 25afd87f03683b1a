//! Both `.g` dialects: the fixtures in tests/data/rai (written for this project, one construct
//! of each dialect or more per file) import with the geometry robotic gives them (CI compares
//! with robotic itself, .ci/rai-check.py), are solved, and bad input is refused with its place.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use subgoal::plan::validate;
use subgoal::puzzle::rai::{self, ImportOptions, Imported, LimitsOrder, ReadAs};
use subgoal::puzzle::{LoadError, Puzzle};
use subgoal::search::{ForwardSearch, Preset, Status};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/rai")
        .join(name)
}

fn import(name: &str) -> Imported {
    rai::import_file(&fixture(name)).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn wall<'a>(p: &'a Puzzle, name: &str) -> &'a subgoal::puzzle::Wall {
    p.walls
        .iter()
        .find(|w| w.name == name)
        .unwrap_or_else(|| panic!("no wall '{name}'"))
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-12
}

#[test]
fn robotic_dialect_reads_include_edit_delete_and_every_transformation() {
    let i = import("robotic-dialect.g");
    assert_eq!(i.read_as, ReadAs::Robotic);
    let p = &i.puzzle;
    // Delete: pillar is gone; Edit moved wall_east 10 cm in (from the base file's 1.8).
    assert!(p.walls.iter().all(|w| w.name != "pillar"));
    assert!(close(wall(p, "wall_east").shape.center[0], 1.7));
    // d (degrees), E (roll pitch yaw), r (radians), q (quaternion).
    assert!(close(wall(p, "divider").shape.angle, 30f64.to_radians()));
    assert!(close(wall(p, "post").shape.angle, 0.4));
    assert!(close(wall(p, "beam").shape.angle, 0.5));
    assert!(close(wall(p, "plate").shape.angle, PI / 4.0));
    let div = wall(p, "divider").shape;
    assert!(close(div.center[0], 0.3) && close(div.center[1], -0.45));
    // The cameras (tilted, one defined twice) are ignored: four outer walls and four inside.
    assert_eq!(
        p.walls.len(),
        8,
        "{:?}",
        p.walls.iter().map(|w| &w.name).collect::<Vec<_>>()
    );
    assert!(
        i.notes
            .iter()
            .any(|n| n.contains("camera_gl") && n.contains("second time"))
    );
    // Limits [-1.2 -1.4 1.8 1.0] as rows: x in [-1.2, 1.8], y in [-1.4, 1.0].
    assert_eq!(p.agent.limits, [-1.2, 1.8, -1.4, 1.0]);
    assert_eq!(i.limits.as_ref().map(|l| l.order), Some(LimitsOrder::Rows));
    assert_eq!(p.agent.radius, 0.15);
    assert_eq!(p.agent.start, [-0.8, -0.9]);
    assert_eq!(p.hum_subgoals.len(), 1);
    let crate_box = &p.objects[1];
    assert!(close(crate_box.shape.angle, 15f64.to_radians()));
}

#[test]
fn benchmark_dialect_reads_quoted_include_angle_poses_and_limit_pairs() {
    let i = import("benchmark-dialect.g");
    assert_eq!(i.read_as, ReadAs::Benchmark);
    let p = &i.puzzle;
    assert_eq!(p.agent.limits, [-1.2, 1.8, -1.4, 1.0]);
    assert_eq!(i.limits.as_ref().map(|l| l.order), Some(LimitsOrder::Pairs));
    assert_eq!(p.agent.radius, 0.17);
    // The goal and the object hang below the floor frame at (0.3, -0.2).
    assert!(close(p.goal.center[0], 1.2) && close(p.goal.center[1], 0.55));
    assert!(close(p.objects[0].shape.center[0], -0.45));
}

#[test]
fn mixed_file_reads_limit_pairs_where_rows_would_be_empty() {
    let i = import("mixed-dialect.g");
    // Around the joint's parent at (0.3, -0.2): [-1.5 1.5 -1.5 1.5] as pairs.
    let l = i.puzzle.agent.limits;
    for (a, b) in l.iter().zip([-1.2, 1.8, -1.7, 1.3]) {
        assert!(close(*a, b), "{l:?}");
    }
    assert_eq!(i.limits.as_ref().map(|l| l.order), Some(LimitsOrder::Pairs));
    assert!(close(i.puzzle.goal.angle, PI / 4.0));
}

#[test]
fn matrix_limits_of_a_three_dof_agent_are_rows() {
    let i = import("matrix-limits.g");
    assert_eq!(i.puzzle.agent.limits, [-1.2, 1.8, -1.4, 1.0]);
    assert_eq!(i.limits.as_ref().map(|l| l.order), Some(LimitsOrder::Rows));
}

#[test]
fn every_fixture_is_solved_with_a_valid_plan() {
    for name in [
        "robotic-dialect.g",
        "benchmark-dialect.g",
        "mixed-dialect.g",
        "matrix-limits.g",
    ] {
        let p = import(name).puzzle;
        let cfg = Preset::RndFpr.config();
        let mut s = ForwardSearch::new(p.clone(), cfg, 0);
        let st = s
            .run(Some(Instant::now() + Duration::from_secs(60)), |_| {})
            .clone();
        let Status::Solved(plan) = st else {
            panic!("{name}: not solved: {st:?} {:?}", s.counts())
        };
        validate(&p, &plan).unwrap_or_else(|e| panic!("{name}: {e}"));
    }
}

/// Imports `text` as a file in a fresh folder holding the fixtures' base files.
fn import_text(text: &str, opts: &ImportOptions) -> Result<Imported, LoadError> {
    let dir = std::env::temp_dir().join(format!(
        "subgoal-dialects-{}-{:x}",
        std::process::id(),
        text.len() * 31 + text.bytes().map(usize::from).sum::<usize>()
    ));
    std::fs::create_dir_all(&dir).expect("temp dir");
    for base in ["arena-base.g", "arena-base-benchmark.g"] {
        std::fs::copy(fixture(base), dir.join(base)).expect("copies");
    }
    let path = dir.join("scene.g");
    std::fs::write(&path, text).expect("writes");
    rai::import_file_with(&path, opts)
}

const SMALL: &str = "Include: <arena-base.g>\nDelete: pillar\n\
egoJoint (world) { Q:[0 0 .1] }\n\
ego (egoJoint) { shape:ssCylinder, size:[.2 .15 .02], joint:transXY, limits:LIMITS, Q:[0 0.5 0], contact:1 }\n\
goal (world) { shape:ssBox, Q:[-0.3 0.6 0], size:[.3 .3 .1 .005], contact:0, logical:{ table } }\n\
obj (world) { shape:ssBox, Q:[-0.2 0.25 .15], size:[.2 .2 .2 .02], logical:{ object }, contact:1 }\n";

#[test]
fn ambiguous_limits_warn_and_follow_the_override() {
    // Pairs: x [-1, 1.5], y [0.2, 0.9]; rows: x [-1, 0.2], y [1.5, 0.9] (empty). Unambiguous.
    let text = SMALL.replace("LIMITS", "[-1 1.5 0.2 0.9]");
    let i = import_text(&text, &ImportOptions::default()).expect("imports");
    assert_eq!(i.limits.as_ref().map(|l| l.order), Some(LimitsOrder::Pairs));
    assert!(i.warnings.is_empty(), "{:?}", i.warnings);
    // Pairs: x [-0.5, 0.1], y [0.2, 0.8]; rows: x [-0.5, 0.2], y [0.1, 0.8]. Both hold the
    // start (0, 0.5).
    let text = SMALL.replace("LIMITS", "[-0.5 0.1 0.2 0.8]");
    let i = import_text(&text, &ImportOptions::default()).expect("imports");
    let l = i.limits.as_ref().expect("limits");
    // The file is robotic's dialect (Include: <..>, Delete:), which implies rows.
    assert_eq!(l.order, LimitsOrder::Rows, "{}", l.reason);
    assert_eq!(i.puzzle.agent.limits, [-0.5, 0.2, 0.1, 0.8]);
    let forced = import_text(
        &text,
        &ImportOptions {
            limits_order: Some(LimitsOrder::Pairs),
        },
    )
    .expect("imports");
    assert_eq!(forced.puzzle.agent.limits, [-0.5, 0.1, 0.2, 0.8]);
    // Without any dialect construct, a tie is read as pairs with a warning.
    let plain = text.replace(
        "Include: <arena-base.g>\nDelete: pillar\n",
        "world { X:[0 0 .1] }\nwall_x (world) { shape:ssBox, Q:[0 -1.4 .2], size:[3 .1 .4 .02], contact:1 }\n",
    );
    let i = import_text(&plain, &ImportOptions::default()).expect("imports");
    assert_eq!(i.read_as, ReadAs::Plain);
    assert_eq!(i.puzzle.agent.limits, [-0.5, 0.1, 0.2, 0.8]);
    assert!(
        i.warnings.iter().any(|w| w.contains("--limits-order")),
        "{:?}",
        i.warnings
    );
}

#[test]
fn bad_constructs_are_refused_with_file_line_and_field() {
    let ok = SMALL.replace("LIMITS", "[-1 -1 1 1]");
    import_text(&ok, &ImportOptions::default()).expect("the base scene imports");
    let cases: [(&str, String, usize, &str); 5] = [
        (
            "unknown transformation op",
            ok.replace("Q:[-0.3 0.6 0]", "Q:\"t(-0.3 0.6 0) x(1)\""),
            5,
            "'x(..)'",
        ),
        (
            "Delete without its colon",
            ok.replace("Delete: pillar", "Delete pillar"),
            2,
            "Delete: name",
        ),
        (
            "a second agent",
            format!("{ok}ego (world) {{ shape:ssCylinder, size:[.2 .1], Q:[0 0 0] }}\n"),
            7,
            "second frame",
        ),
        (
            "a matrix with ragged rows",
            ok.replace("limits:[-1 -1 1 1]", "limits:[-1 -1; 1]"),
            4,
            "same length",
        ),
        (
            "a missing include in angle brackets",
            ok.replace("<arena-base.g>", "<nowhere.g>"),
            1,
            "nowhere.g",
        ),
    ];
    for (what, text, line, needle) in cases {
        let e = import_text(&text, &ImportOptions::default()).expect_err(what);
        assert_eq!(e.line, Some(line), "{what}: {e}");
        assert!(e.to_string().contains(needle), "{what}: {e}");
        assert!(e.path.ends_with("scene.g"), "{what}: {e}");
    }
}

#[test]
fn an_edit_in_another_file_is_blamed_on_that_file() {
    let text = SMALL.replace("LIMITS", "[-1 -1 1 1]").replace(
        "Delete: pillar\n",
        "Delete: pillar\nEdit wall_north { size:[3.1] }\n",
    );
    let e = import_text(&text, &ImportOptions::default()).expect_err("a wall needs 4 sizes");
    assert!(e.path.ends_with("scene.g"), "{e}");
    assert_eq!(e.line, Some(3), "{e}");
    assert!(e.to_string().contains("wall_north"), "{e}");
}

#[test]
fn two_walls_of_one_name_are_both_kept() {
    let text = SMALL.replace("LIMITS", "[-1 -1 1 1]").replace(
        "Delete: pillar\n",
        "Delete: pillar\nwall_north (world) { shape:ssBox, Q:[0.3 0.2 .2], size:[.5 .1 .4 .02], contact:1 }\n",
    );
    let i = import_text(&text, &ImportOptions::default()).expect("imports");
    let names: Vec<&str> = i.puzzle.walls.iter().map(|w| w.name.as_str()).collect();
    assert!(
        names.contains(&"wall_north") && names.contains(&"wall_north-2"),
        "{names:?}"
    );
}
