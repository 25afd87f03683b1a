//! Rerun recordings read back: entity paths, the tree against the search's own counts, the
//! plan's animation ending with the goal object in the goal region, and recordings of failed
//! searches.
#![cfg(feature = "rerun")]

mod common;

use std::collections::BTreeSet;
use std::io::BufReader;
use std::path::{Path, PathBuf};
use std::process::Command;

use rerun::TimelineName;
use rerun::log::{Chunk, LogMsg};
use subgoal::puzzle;
use subgoal::recording::Recorder;
use subgoal::search::{ForwardSearch, Preset, Status};

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("subgoal-rec-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir.join(name)
}

fn own(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("puzzles")
        .join(name)
}

/// The recording's data chunks (the blueprint's are left out), and whether a blueprint came.
fn read(path: &Path) -> (Vec<Chunk>, bool) {
    let f = BufReader::new(std::fs::File::open(path).expect("recording exists"));
    let mut chunks = Vec::new();
    let mut blueprint = false;
    for msg in re_log_encoding::DecoderApp::decode_lazy(f) {
        match msg.expect("every message decodes") {
            LogMsg::ArrowMsg(store, arrow) => {
                if store.kind() == rerun::StoreKind::Recording {
                    chunks.push(Chunk::from_arrow_msg(&arrow).expect("a chunk"));
                } else {
                    blueprint = true;
                }
            }
            LogMsg::BlueprintActivationCommand(_) => blueprint = true,
            LogMsg::SetStoreInfo(_) => {}
        }
    }
    (chunks, blueprint)
}

fn paths(chunks: &[Chunk]) -> BTreeSet<String> {
    chunks.iter().map(|c| c.entity_path().to_string()).collect()
}

/// The values of component `C` (descriptor `d`) at `entity` in the row with the latest time on
/// `timeline` that has any.
fn latest<C: rerun::Component>(
    chunks: &[Chunk],
    entity: &str,
    d: rerun::ComponentDescriptor,
    timeline: &'static str,
) -> Vec<C> {
    latest_with(chunks, entity, d, timeline, false)
}

/// [`latest`], or with `empty_too` the latest row even if it holds no value (for an entity whose
/// one archetype may be logged empty).
fn latest_with<C: rerun::Component>(
    chunks: &[Chunk],
    entity: &str,
    d: rerun::ComponentDescriptor,
    timeline: &'static str,
    empty_too: bool,
) -> Vec<C> {
    let tl = TimelineName::from(timeline);
    let mut best: Option<(i64, Vec<C>)> = None;
    for c in chunks
        .iter()
        .filter(|c| c.entity_path().to_string() == entity)
    {
        let rows: Vec<Vec<C>> = c
            .iter_component::<C>(d.component)
            .map(|s| s.to_vec())
            .collect();
        for ((t, _), v) in c.iter_indices(&tl).zip(rows) {
            if v.is_empty() && !empty_too {
                continue;
            }
            let t = t.as_i64();
            if best.as_ref().is_none_or(|(b, _)| t >= *b) {
                best = Some((t, v));
            }
        }
    }
    best.map(|b| b.1).unwrap_or_default()
}

/// What a recorded search ended with: its configurations, for the solved one the path from the
/// root to it (indices), and its status.
struct Recorded {
    nodes: usize,
    solution_path: Vec<usize>,
    status: Status,
}

fn record_search(puzzle_file: &Path, method: &str, seed: u64, secs: u64, out: &Path) -> Recorded {
    let p = puzzle::load(puzzle_file).unwrap().puzzle;
    let mut cfg = method.parse::<Preset>().unwrap().config();
    // Search even a puzzle proven unsolvable: these tests record searches that fail.
    cfg.prove = false;
    let mut rec = Recorder::create(out, &p, Some(cfg.method)).unwrap();
    let mut search = ForwardSearch::new(p, cfg, seed);
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(secs);
    search.set_deadline(Some(deadline));
    let mut solved = None;
    while *search.status() == Status::Running && std::time::Instant::now() < deadline {
        for e in search.step() {
            if let subgoal::search::SearchEvent::Solved { node, .. } = &e {
                solved = Some(*node);
            }
            rec.on_event(&e, search.nodes()).unwrap();
        }
    }
    let status = search.status().clone();
    rec.finish(search.nodes(), &status).unwrap();
    let mut solution_path = Vec::new();
    let mut at = solved;
    while let Some(i) = at {
        solution_path.push(i);
        at = search.nodes()[i].parent.as_ref().map(|p| p.0);
    }
    solution_path.reverse();
    Recorded {
        nodes: search.nodes().len(),
        solution_path,
        status,
    }
}

/// The configurations the layered tree stands for at the end: its points, and the totals its
/// folds (`+k` or `+k (m)`) stand for; and the number of its edges.
fn layered_tree(chunks: &[Chunk]) -> (usize, usize, usize) {
    let points: Vec<rerun::components::Position2D> = latest(
        chunks,
        "/search/tree_layout/nodes",
        rerun::Points2D::descriptor_positions(),
        "iteration",
    );
    let folds: Vec<rerun::components::Text> = latest_with(
        chunks,
        "/search/tree_layout/folds",
        rerun::Points2D::descriptor_labels(),
        "iteration",
        true,
    );
    let folded: usize = folds
        .iter()
        .map(|t| {
            let t = t.as_str().trim_start_matches('+');
            match t.split_once(" (") {
                Some((_, total)) => total.trim_end_matches(')').parse::<usize>().unwrap(),
                None => t.parse::<usize>().unwrap(),
            }
        })
        .sum();
    let edges: Vec<rerun::components::LineStrip2D> = latest(
        chunks,
        "/search/tree_layout/edges",
        rerun::LineStrips2D::descriptor_strips(),
        "iteration",
    );
    (
        points.len(),
        folded,
        points.len() + folds.len() - edges.len(),
    )
}

#[test]
fn a_solved_search_reads_back_with_its_tree_and_plan() {
    let out = tmp("four-blocks.rrd");
    let file = own("four-blocks.toml");
    // A search that needs subproblems, so that the tree has more than the root.
    let r = record_search(&file, "rnd-fpr", 0, 60, &out);
    assert!(matches!(r.status, Status::Solved(_)));
    assert!(
        r.nodes > 1 && r.solution_path.len() > 1,
        "{} nodes",
        r.nodes
    );
    let (chunks, blueprint) = read(&out);
    assert!(blueprint, "the default layout is in the file");
    let got = paths(&chunks);
    for p in [
        "/scene/walls",
        "/scene/objects",
        "/scene/goal",
        "/search/tree",
        "/search/tree_layout/nodes",
        "/search/tree_layout/edges",
        "/log",
        "/plan/agent",
        "/plan/objects",
        "/plan/trace",
    ] {
        assert!(got.contains(p), "{p} missing from {got:?}");
    }
    let ids: Vec<rerun::components::GraphNode> = latest(
        &chunks,
        "/search/tree",
        rerun::GraphNodes::descriptor_node_ids(),
        "iteration",
    );
    let es: Vec<rerun::components::GraphEdge> = latest(
        &chunks,
        "/search/tree",
        rerun::GraphEdges::descriptor_edges(),
        "iteration",
    );
    // The graph ends on the solution's path (the solved configuration has no children).
    let want: Vec<String> = r.solution_path.iter().map(|i| format!("x{i}")).collect();
    let got_ids: Vec<String> = ids.iter().map(|g| g.as_str().to_owned()).collect();
    assert_eq!(got_ids, want, "the graph shows the path to the solution");
    assert_eq!(
        es.len(),
        want.len() - 1,
        "one edge per solved subproblem on it"
    );
    // The layered tree stands for every configuration, one tree with one edge per item.
    let (points, folded, roots) = layered_tree(&chunks);
    assert_eq!(
        points + folded,
        r.nodes,
        "shown + folded = the configurations"
    );
    assert!(points >= r.solution_path.len());
    assert_eq!(roots, 1, "items = edges + 1");
    // At the end of plan_time the goal object is in the goal region (y is logged negated).
    let p = puzzle::load(&file).unwrap().puzzle;
    let g = p.goal_object().unwrap();
    let at: Vec<rerun::components::Position2D> = latest(
        &chunks,
        "/plan/objects",
        rerun::Points2D::descriptor_positions(),
        "plan_time",
    );
    assert_eq!(at.len(), p.objects.len());
    let c = at[g].0;
    assert!(
        p.goal.contains([c.x() as f64, -c.y() as f64]),
        "goal object ends at {c:?}"
    );
}

#[test]
fn a_failed_search_is_recorded_completely() {
    let out = tmp("walled-in.rrd");
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/goal-walled-in.toml");
    // Out of time after 2 s: the recording must still be complete.
    let r = record_search(&file, "rnd-fpr", 0, 2, &out);
    assert!(!matches!(r.status, Status::Solved(_)));
    let (chunks, _) = read(&out);
    let got = paths(&chunks);
    assert!(
        got.contains("/search/tree") && got.contains("/log"),
        "{got:?}"
    );
    assert!(
        !got.iter().any(|p| p.starts_with("/plan")),
        "no plan: {got:?}"
    );
    let ids: Vec<rerun::components::GraphNode> = latest(
        &chunks,
        "/search/tree",
        rerun::GraphNodes::descriptor_node_ids(),
        "iteration",
    );
    assert!(!ids.is_empty() && ids.len() <= r.nodes);
    let (points, folded, roots) = layered_tree(&chunks);
    assert_eq!(
        points + folded,
        r.nodes,
        "shown + folded = the configurations"
    );
    assert_eq!(roots, 1);
}

#[test]
fn solve_and_replay_write_recordings_on_the_command_line() {
    let bin = env!("CARGO_BIN_EXE_subgoal");
    let out = tmp("cli.rrd");
    let plan = tmp("cli-plan.json");
    let o = Command::new(bin)
        .args([
            "solve",
            own("free-cube.toml").to_str().unwrap(),
            "--method",
            "btl",
        ])
        .args([
            "--rerun",
            out.to_str().unwrap(),
            "--plan-out",
            plan.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    let (chunks, _) = read(&out);
    assert!(paths(&chunks).contains("/plan/agent"));
    let replayed = tmp("replay.rrd");
    let o = Command::new(bin)
        .args(["replay", own("free-cube.toml").to_str().unwrap()])
        .args([
            "--plan",
            plan.to_str().unwrap(),
            "--rerun",
            replayed.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    let got = paths(&read(&replayed).0);
    assert!(
        got.contains("/plan/objects") && got.contains("/scene/walls"),
        "{got:?}"
    );
    // An invalid plan is refused and nothing is written.
    let wrong = tmp("wrong.rrd");
    let o = Command::new(bin)
        .args(["replay", own("corner-cube.toml").to_str().unwrap()])
        .args([
            "--plan",
            plan.to_str().unwrap(),
            "--rerun",
            wrong.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{o:?}");
    assert!(!wrong.exists());
}

#[test]
fn ctrl_c_stops_the_search_and_still_finishes_the_recording() {
    let out = tmp("interrupted.rrd");
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/goal-walled-in.toml");
    let child = Command::new(env!("CARGO_BIN_EXE_subgoal"))
        .args([
            "solve",
            file.to_str().unwrap(),
            "--timeout",
            "120",
            "--no-prove",
        ])
        .args(["--rerun", out.to_str().unwrap()])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let k = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(k.success());
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(130), "{o:?}");
    let (chunks, blueprint) = read(&out);
    assert!(blueprint);
    let got = paths(&chunks);
    assert!(
        got.contains("/search/tree") && got.contains("/log"),
        "{got:?}"
    );
}

#[test]
fn improvements_after_the_search_are_in_the_event_log_and_the_best_plan_is_animated() {
    let out = tmp("improved.rrd");
    let p = puzzle::load(&own("walled-goal.toml")).unwrap().puzzle;
    let cfg = Preset::RndFpr.config();
    let mut rec = Recorder::create(&out, &p, Some(cfg.method)).unwrap();
    let mut search = ForwardSearch::new(p.clone(), cfg.clone(), 0);
    let status = search.run(None, |_| {}).clone();
    let Status::Solved(first) = status else {
        panic!("walled-goal is solved: {status:?}")
    };
    let mut imp = subgoal::improve::Improver::new(p.clone(), cfg, 0, first);
    let mut lines = Vec::new();
    imp.run(
        None,
        Some(6),
        || false,
        |e| {
            lines.push(e.describe(&[]));
            rec.on_event(e, search.nodes()).unwrap();
        },
    );
    assert!(
        !lines.is_empty(),
        "walled-goal at seed 0 improves within 6 rounds"
    );
    rec.finish(search.nodes(), &Status::Solved(imp.best().clone()))
        .unwrap();
    let (chunks, _) = read(&out);
    let logged: Vec<String> = chunks
        .iter()
        .filter(|c| c.entity_path().to_string() == "/log")
        .flat_map(|c| {
            c.iter_component::<rerun::components::Text>(rerun::TextLog::descriptor_text().component)
                .flat_map(|s| s.iter().map(|t| t.as_str().to_string()).collect::<Vec<_>>())
                .collect::<Vec<_>>()
        })
        .collect();
    for l in &lines {
        assert!(logged.contains(l), "{l} is in the log: {logged:?}");
    }
    assert!(paths(&chunks).contains("/plan/agent"));
}
