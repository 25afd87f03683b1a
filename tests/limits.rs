//! What a file or a run may ask for (docs/limits.md): the malformed corpus of
//! tests/data/malformed, inputs too large to keep (generated here), the warnings, and the
//! search's cap on configurations.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use rand::SeedableRng;

use subgoal::limits::{MAX_FRAMES, MAX_INCLUDE_DEPTH, MAX_INCLUDED_FILES, MAX_PLAN_POINTS};
use subgoal::plan::Plan;
use subgoal::puzzle::{self, Demos, LoadError};
use subgoal::search::{ForwardSearch, SearchConfig, SearchEvent, Status};

fn malformed(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/malformed")
        .join(name)
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("subgoal-limits-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).expect("temp dir");
    d
}

/// `subgoal ARGS`: exit code and stderr.
fn cli(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_subgoal"))
        .args(args)
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
    (out.status.code().unwrap_or(-1), stderr)
}

/// Refused by the library with `field` (if given) and `message` in the error, and by
/// `subgoal check` with exit code 2 and the same text.
fn refused(path: &Path, field: Option<&str>, message: &str) -> LoadError {
    let e = puzzle::load(path).expect_err("must be refused");
    assert!(e.to_string().contains(message), "{e}");
    if let Some(f) = field {
        assert_eq!(e.field.as_deref(), Some(f), "{e}");
    }
    // The file at fault: the scene, or one it includes.
    assert!(
        e.path.starts_with(path.parent().expect("in a folder")),
        "{e}"
    );
    let (code, stderr) = cli(&["check", path.to_str().expect("utf-8")]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains(message), "{stderr}");
    e
}

#[test]
fn the_malformed_corpus_is_refused_naming_file_line_and_field() {
    // A .g error names the frame and key, on the key's line.
    let bound = "beyond the bound of 1e6 m";
    let far = malformed("far-object.g");
    let e = refused(&far, Some("frame 'obj': Q"), bound);
    assert_eq!((e.path.as_path(), e.line), (far.as_path(), Some(6)), "{e}");
    let e = refused(
        &malformed("long-size.g"),
        Some("frame 'obj': size"),
        "a ssBox's size has 4 numbers [x y z corner-radius], found 5",
    );
    assert_eq!(e.line, Some(6), "{e}");
    let e = refused(
        &malformed("deep-sets.g"),
        None,
        "sets nested deeper than 32",
    );
    assert_eq!(e.line, Some(6), "{e}");
    refused(
        &malformed("self-include.g"),
        Some("Include"),
        &format!("includes nested deeper than {MAX_INCLUDE_DEPTH}"),
    );
    refused(
        &malformed("object-outside.g"),
        Some("frame 'obj': Q"),
        "lies wholly outside the agent's reach",
    );
    // TOML errors name the field and its line.
    let e = refused(&malformed("wall-far.toml"), Some("walls[0].center"), bound);
    assert!(e.line.is_some(), "{e}");
    refused(&malformed("huge-radius.toml"), Some("agent.radius"), bound);
    refused(
        &malformed("object-outside.toml"),
        Some("objects[0].center"),
        "the goal object 'cube' lies wholly outside the agent's reach",
    );
    refused(
        &malformed("goal-outside.toml"),
        Some("goal.center"),
        "the goal region lies wholly outside",
    );
    let e = refused(
        &malformed("three-number-size.toml"),
        None,
        "invalid length 3, expected an array of 2 numbers",
    );
    assert!(e.line.is_some(), "{e}");
}

#[test]
fn a_demonstration_with_nan_is_refused_at_its_line() {
    let path = malformed("nan-demos.toml");
    let e = Demos::load(&path).expect_err("NaN refused");
    assert_eq!(e.field.as_deref(), Some("hum[1].position"), "{e}");
    assert_eq!(e.line, Some(9), "{e}");
    assert!(e.message.contains("must be finite"), "{e}");
    let own = common::own("free-cube");
    let (code, stderr) = cli(&[
        "solve",
        own.to_str().expect("utf-8"),
        "--demos",
        path.to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("hum[1].position: must be finite"),
        "{stderr}"
    );
}

/// The arena of the generated `.g` scenes, then `extra` lines.
fn g_scene(extra: &str) -> String {
    format!(
        "world {{}}\n\
         egoJoint (world) {{ Q:[0 0 .1] }}\n\
         ego (egoJoint) {{ shape:ssCylinder, size:[.2 .15 .02], joint:transXY, limits:[-1.5 1.5 -1.5 1.5], contact:1 }}\n\
         goal (world) {{ shape:ssBox, Q:[0.8 0.8 0], size:[.3 .3 .1 .005], contact:0, logical:{{ table }} }}\n\
         obj (world) {{ shape:ssBox, Q:[-0.5 -0.5 .15], size:[.2 .2 .2 .02], logical:{{ object }}, contact:1 }}\n{extra}"
    )
}

#[test]
fn generated_scenes_beyond_the_limits_are_refused() {
    let d = scratch("g");
    // The scene itself is fine.
    let ok = d.join("ok.g");
    std::fs::write(&ok, g_scene("")).expect("writes");
    puzzle::load(&ok).expect("the base scene loads");

    // A size of 300,000 numbers.
    let numbers = vec![".1"; 300_000].join(" ");
    let path = d.join("wide-size.g");
    let scene = g_scene(&format!(
        "block (world) {{ shape:ssBox, Q:[0 0 .1], size:[{numbers}], contact:1 }}\n"
    ));
    std::fs::write(&path, scene).expect("writes");
    refused(&path, Some("frame 'block': size"), "found 300000");

    // A million frames: refused at the first frame past the bound.
    let mut frames = String::with_capacity(20_000_000);
    for i in 0..1_000_000 {
        frames.push_str(&format!("f{i} {{}}\n"));
    }
    let path = d.join("million.g");
    std::fs::write(&path, g_scene(&frames)).expect("writes");
    let e = refused(&path, None, &format!("more than {MAX_FRAMES} frames"));
    // The scene's own five frames come first.
    assert_eq!(e.line, Some(MAX_FRAMES + 1), "{e}");

    // An include chain 10,000 files deep.
    for i in 0..10_000 {
        let next = format!("Include 'chain{}.g'\n", i + 1);
        std::fs::write(d.join(format!("chain{i}.g")), next).expect("writes");
    }
    let path = d.join("deep.g");
    std::fs::write(&path, g_scene("Include 'chain0.g'\n")).expect("writes");
    let e = refused(&path, Some("Include"), "includes nested deeper than");
    assert_eq!(
        e.path,
        d.join(format!("chain{}.g", MAX_INCLUDE_DEPTH - 1)),
        "{e}"
    );

    // A tree of includes, each file including the next level ten times: 10^5 reads unbounded.
    for level in 0..5 {
        let body = format!("Include 'tree{}.g'\n", level + 1).repeat(10);
        std::fs::write(d.join(format!("tree{level}.g")), body).expect("writes");
    }
    std::fs::write(d.join("tree5.g"), "leaf (world) { }\n").expect("writes");
    let path = d.join("tree.g");
    std::fs::write(&path, g_scene("Include 'tree0.g'\n")).expect("writes");
    refused(
        &path,
        Some("Include"),
        &format!("more than {MAX_INCLUDED_FILES} files"),
    );

    // A file past the byte bound is refused before it is read.
    let path = d.join("huge.g");
    let f = std::fs::File::create(&path).expect("creates");
    f.set_len(subgoal::limits::MAX_FILE_BYTES + 1)
        .expect("sizes");
    refused(&path, None, "more than the 16777216 this reader accepts");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn generated_puzzles_and_plans_beyond_the_limits_are_refused() {
    let d = scratch("toml");
    let base = std::fs::read_to_string(common::own("free-cube")).expect("reads");
    let mut many = base.clone();
    for i in 0..10_001 {
        many.push_str(&format!(
            "\n[[walls]]\nname = \"w{i}\"\ncenter = [{}, -1.9]\nsize = [0.01, 0.01]\n",
            -1.9 + (i % 300) as f64 * 0.0125
        ));
    }
    let path = d.join("many.toml");
    std::fs::write(&path, many).expect("writes");
    refused(&path, Some("objects"), "more than the 10000 accepted");

    // A plan of a million and one points.
    let points = vec!["[0.8,0.6]"; MAX_PLAN_POINTS + 1].join(",");
    let json = format!(
        "{{\"format\":1,\"puzzle\":\"Free cube\",\"segments\":[{{\"kind\":\"move\",\"path\":[{points}]}}]}}"
    );
    let path = d.join("long-plan.json");
    std::fs::write(&path, json).expect("writes");
    let e = Plan::load(&path).expect_err("too many points");
    assert_eq!(e.field.as_deref(), Some("segments"), "{e}");
    assert!(e.message.contains("more than the 1000000"), "{e}");
    let own = common::own("free-cube");
    let (code, stderr) = cli(&[
        "validate",
        own.to_str().expect("utf-8"),
        "--plan",
        path.to_str().expect("utf-8"),
    ]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("more than the 1000000"), "{stderr}");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn warnings_name_what_looks_wrong_and_valid_puzzles_have_none() {
    for p in common::own_puzzles() {
        let l = puzzle::load(&p).expect("own puzzle loads");
        assert!(l.warnings.is_empty(), "{}: {:?}", p.display(), l.warnings);
    }
    let base = std::fs::read_to_string(common::own("free-cube")).expect("reads");
    let path = Path::new("w.toml");
    // The goal region inside the east wall: valid, but the cube can never go there.
    let inside = base.replace("center = [-1.5, 1.5]", "center = [2.05, 0.0]");
    let p = puzzle::from_toml_str(&inside, path).expect("still valid");
    let advice = p.advice();
    assert!(advice.iter().any(|w| w.starts_with("goal: ")), "{advice:?}");
    // Limits reaching 20 m past a 4 m arena.
    let wide = base.replace(
        "limits = [-2.0, 2.0, -2.0, 2.0]",
        "limits = [-2.0, 22.0, -2.0, 2.0]",
    );
    let p = puzzle::from_toml_str(&wide, path).expect("still valid");
    let advice = p.advice();
    assert!(
        advice.iter().any(|w| w.starts_with("agent.limits: ")),
        "{advice:?}"
    );
    // A wall and a second object beyond reach: harmless, so warned about, not refused.
    let far = format!(
        "{base}\n[[objects]]\nname = \"spare\"\ncenter = [3.0, 0.0]\nsize = [0.2, 0.2]\n\n\
         [[walls]]\nname = \"far\"\ncenter = [0.0, 3.0]\nsize = [1.0, 0.1]\n"
    );
    let advice = puzzle::from_toml_str(&far, path)
        .expect("still valid")
        .advice();
    assert!(
        advice
            .iter()
            .any(|w| w.starts_with("objects[1]: object 'spare'")),
        "{advice:?}"
    );
    assert!(
        advice.iter().any(|w| w.starts_with("walls[4]: wall 'far'")),
        "{advice:?}"
    );
    assert!(
        puzzle::from_toml_str(&base, path)
            .expect("valid")
            .advice()
            .is_empty()
    );
}

/// The free cube's arena with a closed pocket exactly the cube's size (0.3 m square inside),
/// turned 17 degrees about an off-grid center, the cube turned with it, and the goal region
/// (0.3 m, turned too) centered off the pocket's center: the cube's center fits in the region
/// at one point only, which a grid over the region misses.
fn exact_pocket(base: &str) -> String {
    let (px, py, a) = (-0.8131f64, 0.6173f64, 17f64.to_radians());
    let (s, c) = a.sin_cos();
    let at = |u: f64, v: f64| [px + c * u - s * v, py + s * u + c * v];
    let mut text = base.replace(
        "center = [-1.5, 1.5]\nsize = [0.3, 0.3]",
        &format!(
            "center = {:?}\nsize = [0.3, 0.3]\nangle = {a}",
            at(0.011, -0.007)
        ),
    );
    // The cube turned with the pocket.
    text = text.replace("name = \"cube\"", &format!("name = \"cube\"\nangle = {a}"));
    for (name, u, v, w, h) in [
        ("pocket_w", -0.25, 0.0, 0.2, 0.7),
        ("pocket_e", 0.25, 0.0, 0.2, 0.7),
        ("pocket_s", 0.0, -0.25, 0.3, 0.2),
        ("pocket_n", 0.0, 0.25, 0.3, 0.2),
    ] {
        text.push_str(&format!(
            "\n[[walls]]\nname = \"{name}\"\ncenter = {:?}\nsize = [{w}, {h}]\nangle = {a}\n",
            at(u, v)
        ));
    }
    text
}

#[test]
fn a_goal_the_object_fits_at_one_point_only_gets_no_warning_and_a_tighter_one_does() {
    let base = std::fs::read_to_string(common::own("free-cube")).expect("reads");
    let path = Path::new("pocket.toml");
    let text = exact_pocket(&base);
    assert!(text.contains("angle = 0.29"), "the goal was not moved");
    let p = puzzle::from_toml_str(&text, path).expect("valid");
    let advice = p.advice();
    assert!(
        advice.iter().all(|w| !w.starts_with("goal: ")),
        "{advice:?}"
    );
    // The pocket 0.4 mm narrower (each side wall 0.2 mm in, beyond the tolerance): no place.
    let tighter = text.replace("size = [0.2, 0.7]", "size = [0.2004, 0.7]");
    let p = puzzle::from_toml_str(&tighter, path).expect("valid");
    let advice = p.advice();
    assert!(advice.iter().any(|w| w.starts_with("goal: ")), "{advice:?}");
}

#[test]
fn benchmark_scenes_load_without_a_goal_warning() {
    let Some(dir) = common::benchmarks() else {
        return;
    };
    for p in common::scenes(&dir) {
        let l = puzzle::load(&p).expect("benchmark scene loads");
        assert!(
            !l.warnings.iter().any(|w| w.starts_with("goal: ")),
            "{}: {:?}",
            p.display(),
            l.warnings
        );
    }
}

#[test]
fn the_search_stops_at_its_cap_of_configurations() {
    let p = puzzle::load(&common::own("maze-hard"))
        .expect("loads")
        .puzzle;
    let cfg = SearchConfig {
        max_configurations: 7,
        ..SearchConfig::default()
    };
    let mut s = ForwardSearch::new(p, cfg, 0);
    let mut capped = 0;
    let status = s
        .run(None, |e| {
            if matches!(e, SearchEvent::Capped { .. }) {
                capped += 1;
            }
        })
        .clone();
    assert_eq!(status, Status::Capped);
    assert_eq!(capped, 1);
    assert_eq!(s.nodes().len(), 7);
    // Stepping on does nothing.
    assert!(s.step().is_empty());

    let own = common::own("maze-hard");
    let out = Command::new(env!("CARGO_BIN_EXE_subgoal"))
        .args([
            "solve",
            own.to_str().expect("utf-8"),
            "--max-configurations",
            "7",
        ])
        .output()
        .expect("runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{stdout}");
    assert!(
        stdout.contains("stopped at the cap of 7 configurations"),
        "{stdout}"
    );
    let (code, stderr) = cli(&[
        "solve",
        own.to_str().expect("utf-8"),
        "--max-configurations",
        "0",
    ]);
    assert_eq!(code, 2, "{stderr}");
}

fn split_hall() -> subgoal::puzzle::Puzzle {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/split-hall.toml");
    puzzle::load(&p).expect("loads").puzzle
}

#[test]
fn a_stopped_motion_query_says_stopped_not_no_path() {
    use subgoal::geometry::{Mover, Vec2, World};
    use subgoal::motion::{self, MotionConfig, MotionFailure, Planner};
    use subgoal::stop::Stop;

    let p = split_hall();
    let w = World::new(&p);
    let objects: Vec<Vec2> = p
        .objects
        .iter()
        .map(|o| Vec2::from(o.shape.center))
        .collect();
    // From the west half to the east half: there is no path, and finding that out searches the
    // whole west half.
    let (from, to) = (Vec2::new(-6.0, 0.0), Vec2::new(6.0, 0.0));
    let raised = Arc::new(AtomicBool::new(true));
    for planner in [Planner::Exact, Planner::Lattice, Planner::RrtConnect] {
        let cfg = MotionConfig {
            planner,
            ..MotionConfig::default()
        };
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
        let plan = |stop: &Stop, rng: &mut rand_chacha::ChaCha8Rng| {
            motion::plan(&w, &objects, Mover::Free, from, to, &cfg, stop, rng)
        };
        let cancelled = Stop::never().with_cancel(raised.clone());
        assert_eq!(
            plan(&cancelled, &mut rng),
            Err(MotionFailure::Stopped),
            "{planner:?}"
        );
        let past = Stop::at(Some(std::time::Instant::now()));
        assert_eq!(
            plan(&past, &mut rng),
            Err(MotionFailure::Stopped),
            "{planner:?}"
        );
        assert_eq!(
            plan(&Stop::never(), &mut rng),
            Err(MotionFailure::NoPath),
            "{planner:?}"
        );
        // A query the stop does not cut short still answers.
        let near = Vec2::new(-3.0, 5.0);
        assert!(
            motion::plan(
                &w,
                &objects,
                Mover::Free,
                from,
                near,
                &cfg,
                &cancelled,
                &mut rng
            )
            .is_ok_and(|path| path.len() == 2),
            "{planner:?}: a straight line needs no search"
        );
        // Around the cube: a path exists, but only a search finds it, and the stop ends the
        // search before it does.
        let (below, above) = (Vec2::new(-5.0, -2.0), Vec2::new(-5.0, 2.0));
        let around = |stop: &Stop, rng: &mut rand_chacha::ChaCha8Rng| {
            motion::plan(&w, &objects, Mover::Free, below, above, &cfg, stop, rng)
        };
        assert_eq!(
            around(&cancelled, &mut rng),
            Err(MotionFailure::Stopped),
            "{planner:?}"
        );
        assert!(
            around(&Stop::never(), &mut rng).is_ok(),
            "{planner:?}: unstopped, the search goes around the cube"
        );
    }
}

/// Steps the split hall once with `stop`; the step must end without a verdict on the work it
/// cut short (the first step, unstopped, decides the original problem from x0 after a full
/// search of half the hall).
fn step_is_cut_short(stop: subgoal::stop::Stop) {
    // The lattice planner, whose proof that the halves are apart is a search of half the hall:
    // the exact planner proves it in a few expansions, before any stop is read.
    let mut cfg = SearchConfig::default();
    cfg.sub.motion.planner = subgoal::motion::Planner::Lattice;
    // Searched although its walls prove it unsolvable: the premise is a long search.
    cfg.prove = false;
    let mut s = ForwardSearch::new(split_hall(), cfg, 0);
    s.set_stop(stop);
    let events = s.step();
    assert_eq!(*s.status(), Status::Running);
    assert!(
        events.iter().all(|e| !matches!(
            e,
            SearchEvent::SolveTried { .. }
                | SearchEvent::SubproblemFailed { .. }
                | SearchEvent::Unreachable { .. }
        )),
        "a cut-short query was recorded: {events:?}"
    );
    // The subproblem gave up at the stop, within its first grasp (an approach and a carry):
    // had it taken the stopped carry for a failure, it would have gone on to its other grasps.
    // (That the stop cuts the query itself short is the motion test above.)
    let queries = s.counts().sub.motion_queries;
    assert!(queries <= 2, "{queries} motion queries before the stop");
}

#[test]
fn a_deadline_or_a_cancel_ends_a_step_inside_its_first_query() {
    use subgoal::stop::Stop;
    let soon = std::time::Instant::now() + std::time::Duration::from_millis(50);
    step_is_cut_short(Stop::at(Some(soon)));
    // A cancel raised by another thread while the step runs (the editor's Reset, Ctrl-C).
    let flag = Arc::new(AtomicBool::new(false));
    let raise = {
        let flag = flag.clone();
        std::thread::spawn(move || {
            std::thread::sleep(std::time::Duration::from_millis(50));
            flag.store(true, Ordering::Relaxed);
        })
    };
    step_is_cut_short(Stop::never().with_cancel(flag));
    raise.join().expect("joins");

    // The CLI: the timeout ends the run, reported as such, with no verdict on the original
    // problem (which the cut-short first solve never reached; with the lattice planner, as
    // above).
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/split-hall.toml");
    let out = Command::new(env!("CARGO_BIN_EXE_subgoal"))
        .args([
            "solve",
            p.to_str().expect("utf-8"),
            "--timeout",
            "0.2",
            "--planner",
            "lattice",
            "--no-prove",
            "-v",
        ])
        .output()
        .expect("runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stdout}{stderr}");
    assert!(stdout.contains("ran out of time (0.2 s)"), "{stdout}");
    assert!(!stderr.contains("original problem failed"), "{stderr}");
}
