//! The command line as a user runs it: exit codes, summaries, conversions.

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn subgoal(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_subgoal"))
        .args(args)
        .output()
        .expect("runs")
}

fn text(o: &Output) -> (String, String) {
    (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("subgoal-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn s(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

#[test]
fn check_summarises_every_own_puzzle() {
    let files = common::own_puzzles();
    let args: Vec<&str> = std::iter::once("check")
        .chain(files.iter().map(|f| s(f)))
        .collect();
    let o = subgoal(&args);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert_eq!(out.lines().count(), files.len());
    assert!(!err.contains("cannot be solved"), "{err}");
    let line = out
        .lines()
        .find(|l| l.contains("four-blocks"))
        .expect("four-blocks listed");
    assert!(line.contains("4 walls, 5 objects (goal object 'cube'), agent radius 0.2 at (-1.5, -1.5), goal region 0.3 x 0.3 at (1.5, 1.5)"), "{line}");
}

#[test]
fn check_exits_2_on_an_invalid_file_and_names_it() {
    let bad = tmp("bad.toml");
    std::fs::write(&bad, "format = 1\nname = 'x'\n[agent]\nradius = 0.2\n").expect("writes");
    let o = subgoal(&["check", s(&common::own("free-cube")), s(&bad)]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(out.lines().count(), 1, "the valid file is still summarised");
    assert!(err.contains("bad.toml"), "{err}");
}

#[test]
fn check_reads_benchmark_scenes() {
    let Some(dir) = common::benchmarks() else {
        return;
    };
    let f = dir.join("puzzles/p4-four-blocks.g");
    let o = subgoal(&["check", s(&f)]);
    let (out, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(
        out.contains("4 walls, 5 objects (goal object 'obj'), agent radius 0.2 at (-1.3, -1.3)"),
        "{out}"
    );
}

#[test]
fn import_export_round_trip_on_the_command_line() {
    let g = tmp("wall.g");
    let t = tmp("wall.toml");
    let o = subgoal(&["export", s(&common::own("wall-regrasp")), "-o", s(&g)]);
    assert_eq!(o.status.code(), Some(0), "{:?}", text(&o));
    let o = subgoal(&["import", s(&g), "-o", s(&t)]);
    assert_eq!(o.status.code(), Some(0), "{:?}", text(&o));
    let original = std::fs::read_to_string(common::own("wall-regrasp")).expect("reads");
    assert_eq!(std::fs::read_to_string(&t).expect("reads"), original);
    // Without -o the TOML goes to standard output.
    let o = subgoal(&["import", s(&g)]);
    assert_eq!(text(&o).0, original);
    // A missing input is bad input.
    assert_eq!(
        subgoal(&["import", "/nonexistent/x.g"]).status.code(),
        Some(2)
    );
}

#[test]
fn validate_exit_codes() {
    let puzzle = common::own("free-cube");
    let good = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/free-cube-plan.json");
    let o = subgoal(&["validate", s(&puzzle), "--plan", s(&good)]);
    assert_eq!(o.status.code(), Some(0), "{:?}", text(&o));
    assert!(
        text(&o).0.starts_with("valid: 3 segments, 1 pick-places"),
        "{:?}",
        text(&o)
    );

    let bad = tmp("bad-plan.json");
    std::fs::write(
        &bad,
        r#"{"format":1,"segments":[{"kind":"move","path":[[0.8,0.6],[1.9,0.6]]}]}"#,
    )
    .expect("writes");
    let o = subgoal(&["validate", s(&puzzle), "--plan", s(&bad)]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o).0.contains("segment 0: at (") && text(&o).0.contains("wall 'arena_east'"),
        "{:?}",
        text(&o)
    );

    let broken = tmp("broken-plan.json");
    std::fs::write(&broken, r#"{"format":1,"segments":[{"kind":"fly"}]}"#).expect("writes");
    let o = subgoal(&["validate", s(&puzzle), "--plan", s(&broken)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o).1.contains("broken-plan.json:1:"), "{:?}", text(&o));
}

#[test]
fn every_subcommand_has_help_with_an_example() {
    for cmd in [
        "check", "import", "export", "validate", "solve", "gen", "bench", "replay",
    ] {
        let o = subgoal(&[cmd, "--help"]);
        assert_eq!(o.status.code(), Some(0));
        assert!(text(&o).0.contains("Example"), "{cmd}");
    }
}

#[test]
fn unknown_methods_and_planners_are_errors_that_name_the_known_ones() {
    let puzzle = common::own("free-cube");
    for (flag, bad, known) in [
        ("--method", "random", "rnd"),
        ("--planner", "prm", "lattice"),
    ] {
        let o = subgoal(&["solve", s(&puzzle), flag, bad]);
        let (_, err) = text(&o);
        assert_eq!(o.status.code(), Some(2), "{flag} {bad}: {err}");
        assert!(err.contains(bad) && err.contains(known), "{err}");
    }
    let o = subgoal(&[
        "bench",
        "--methods",
        "rnd-fpr,rnd",
        "--out",
        s(&tmp("bad-methods")),
    ]);
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("'rnd'") && err.contains("btl-fpr"), "{err}");
}

/// A puzzle its walls prove unsolvable: `check` accepts the file and warns with the reason;
/// `solve` ends in its first iteration (no subproblem) with exit 1 and the reason, also with the
/// baseline.
#[test]
fn unsolvable_puzzles_are_warned_about_and_end_at_once() {
    for (name, reason) in [
        (
            "deep-pocket-17",
            "cannot hold 'cube' anywhere in the goal region",
        ),
        (
            "closed-room-25",
            "the goal region is walled off from 'cube'",
        ),
        ("locked-out-25", "the agent cannot get to 'cube'"),
    ] {
        let f = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("tests/data/unsolvable")
            .join(format!("{name}.toml"));
        let o = subgoal(&["check", s(&f)]);
        let (out, err) = text(&o);
        assert_eq!(o.status.code(), Some(0), "{name}: {err}");
        assert!(out.contains(": ok: "), "{name}: {out}");
        assert!(
            err.contains("warning:") && err.contains(reason),
            "{name}: {err}"
        );
        let o = subgoal(&["solve", s(&f), "--timeout", "60"]);
        let (out, err) = text(&o);
        assert_eq!(o.status.code(), Some(1), "{name}: {out}{err}");
        assert!(
            out.contains("cannot be solved") && out.contains(reason),
            "{name}: {out}"
        );
        assert!(out.contains("1 iterations, 0 subproblems"), "{name}: {out}");
    }
}

#[test]
fn solve_into_a_closed_pipe_finishes_its_plan_without_a_panic() {
    // `subgoal solve ... | head -1`: the reader is gone before the plan is printed.
    let plan = tmp("closed-pipe-plan.json");
    let _ = std::fs::remove_file(&plan);
    let puzzle = common::own("four-blocks");
    let mut child = Command::new(env!("CARGO_BIN_EXE_subgoal"))
        .args(["solve", s(&puzzle), "--seed", "3", "--plan-out", s(&plan)])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("runs");
    drop(child.stdout.take());
    let o = child.wait_with_output().expect("ends");
    let (_, err) = text(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let o = subgoal(&["validate", s(&puzzle), "--plan", s(&plan)]);
    assert_eq!(o.status.code(), Some(0), "{:?}", text(&o));
}

#[test]
fn messages_into_a_closed_stderr_pipe_end_with_their_exit_code_not_a_panic() {
    // `subgoal ... 2>&1 | head` once the reader has gone: every write to standard error fails
    // with a broken pipe. The read end is closed before the run starts, so every write fails.
    for args in [
        &["check", "no/such/puzzle.toml"][..],
        &["solve", "no/such/puzzle.toml"][..],
    ] {
        let (reader, writer) = std::io::pipe().expect("a pipe");
        drop(reader);
        let status = Command::new(env!("CARGO_BIN_EXE_subgoal"))
            .args(args)
            .stdout(std::process::Stdio::null())
            .stderr(writer)
            .status()
            .expect("runs");
        // 2: bad input, as with standard error open (101 would be a panic).
        assert_eq!(status.code(), Some(2), "{args:?}");
    }
}
