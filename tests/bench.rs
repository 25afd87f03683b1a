//! The benchmark: resuming, sharding, reports, the paper's table and the scene generator.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use subgoal::bench::{
    self, BenchSpec, PaperTable, RunRecord, load_scene, parse_methods, read_runs, table,
    write_reports,
};

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir()
        .join(format!("subgoal-bench-{}", std::process::id()))
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

fn own(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("puzzles")
        .join(name)
}

fn spec(out: &Path, shard: Option<(u64, u64)>) -> BenchSpec {
    BenchSpec {
        scenes: vec![
            load_scene(&own("free-cube.toml"), &[]).unwrap(),
            load_scene(&own("corner-cube.toml"), &[]).unwrap(),
        ],
        methods: parse_methods("rnd-fpr,mbts").unwrap(),
        runs: 2,
        timeout: 30.0,
        optimize: true,
        improve: 0.0,
        improve_rounds: None,
        threads: 2,
        seed: 11,
        shard,
        out: out.to_path_buf(),
    }
}

/// The records with what varies from one execution to the next (times, machine) blanked.
fn normalised(mut rs: Vec<RunRecord>) -> Vec<RunRecord> {
    rs.sort_by_key(RunRecord::key);
    for r in &mut rs {
        r.time = 0.0;
        r.subgoal_time = 0.0;
        r.optimize_time = 0.0;
        r.host.clear();
        r.cpu.clear();
    }
    rs
}

#[test]
fn an_interrupted_bench_resumes_without_rerunning_finished_runs() {
    let out = tmp("resume");
    let spec = spec(&out, None);
    let first = bench::run_bench(&spec, |_| {}).unwrap();
    assert_eq!(first.len(), 8);
    assert!(first.iter().all(|r| r.solved), "{first:?}");
    // Interrupt: keep three whole lines and half of the fourth.
    let path = out.join(bench::RUNS_FILE);
    let text = std::fs::read_to_string(&path).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let kept = format!(
        "{}\n{}",
        lines[..3].join("\n"),
        &lines[3][..lines[3].len() / 2]
    );
    std::fs::write(&path, &kept).unwrap();
    let (todo, already) = bench::pending(&spec, &read_runs(&path).unwrap()).unwrap();
    assert_eq!((todo.len(), already), (5, 3));
    let seen = std::sync::Mutex::new(Vec::new());
    let all = bench::run_bench(&spec, |p| {
        seen.lock().unwrap().push(p.record.key());
    });
    let _ = all.unwrap();
    assert_eq!(seen.lock().unwrap().len(), 5, "only the missing runs ran");
    let text2 = std::fs::read_to_string(&path).unwrap();
    assert!(
        text2.starts_with(&(lines[..3].join("\n") + "\n")),
        "finished runs are kept as they were"
    );
    let after = read_runs(&path).unwrap();
    assert_eq!(after.len(), 8, "the partial line was cut, not kept");
    let (dedup, dropped) = bench::summary::dedup(after.clone());
    assert_eq!((dedup.len(), dropped), (8, 0));
    // Nothing left to do.
    assert_eq!(bench::pending(&spec, &after).unwrap().0.len(), 0);
}

#[test]
fn a_round_limit_makes_the_improved_runs_repeat() {
    // Walled-goal's first plans take the long way round at some seeds, and restarts find
    // shorter ones: with a round limit, two benches record the same improved plans.
    let run = |name: &str| {
        let out = tmp(name);
        let spec = BenchSpec {
            scenes: vec![load_scene(&own("walled-goal.toml"), &[]).unwrap()],
            methods: parse_methods("rnd-fpr").unwrap(),
            improve: 600.0,
            improve_rounds: Some(3),
            ..spec(&out, None)
        };
        let rs = bench::run_bench(&spec, |_| {}).unwrap();
        let _ = std::fs::remove_dir_all(&out);
        rs
    };
    let a = run("rounds-a");
    assert_eq!(a.len(), 2);
    for r in &a {
        assert!(r.solved, "{r:?}");
        assert_eq!(r.improve_rounds, 3, "{r:?}");
        assert!(
            r.length.unwrap() <= r.length_optimized.unwrap() + 1e-9,
            "{r:?}"
        );
    }
    assert_eq!(normalised(a), normalised(run("rounds-b")));
}

#[test]
fn two_shards_merged_give_the_report_of_one_unsharded_run() {
    let whole = tmp("whole");
    let s1 = tmp("shard1");
    let s2 = tmp("shard2");
    let all = bench::run_bench(&spec(&whole, None), |_| {}).unwrap();
    let a = bench::run_bench(&spec(&s1, Some((1, 2))), |_| {}).unwrap();
    let b = bench::run_bench(&spec(&s2, Some((2, 2))), |_| {}).unwrap();
    assert_eq!(a.len() + b.len(), all.len());
    assert!(!a.is_empty() && !b.is_empty(), "both shards have work");
    let (merged, dropped) = bench::read_folders(&[s1, s2]).unwrap();
    assert_eq!(dropped, 0);
    let merged = normalised(merged);
    let all = normalised(all);
    assert_eq!(merged, all);
    assert_eq!(table::render(&merged, None), table::render(&all, None));
}

#[test]
fn every_run_has_its_own_recorded_seed() {
    let scenes = spec(Path::new("."), None).scenes;
    let jobs = bench::jobs(&scenes, &parse_methods("all").unwrap(), 10, 0);
    let mut seeds: Vec<u64> = jobs.iter().map(|j| j.seed).collect();
    seeds.sort_unstable();
    seeds.dedup();
    assert_eq!(seeds.len(), jobs.len());
    // A run's seed does not depend on the other scenes of the bench.
    let alone = bench::jobs(&scenes[1..], &parse_methods("mbts").unwrap(), 10, 0);
    assert!(alone.iter().all(|j| seeds.contains(&j.seed)));
    // free-cube has no Hum subgoals: no hum-r runs for it.
    assert!(
        !jobs
            .iter()
            .any(|j| j.method == subgoal::search::Preset::HumR && j.scene == 0)
    );
}

#[test]
fn reports_are_written_with_plots() {
    let out = tmp("report");
    let base = RunRecord {
        schema: bench::runs::SCHEMA,
        scene: "p6-wall".into(),
        file: "p6-wall.g".into(),
        file_hash: "h".into(),
        method: "rnd-fpr".into(),
        run: 0,
        seed: 1,
        solved: true,
        outcome: "solved".into(),
        time: 0.25,
        subgoal_time: 0.01,
        timeout: 60.0,
        iterations: 3,
        subproblems: 10,
        configurations: 8,
        length: Some(12.0),
        carries: Some(3),
        length_raw: Some(14.0),
        carries_raw: Some(5),
        optimize_time: 0.01,
        length_optimized: Some(12.0),
        carries_optimized: Some(3),
        improve: 0.0,
        improve_rounds: 0,
        improvements: 0,
        obstacles: 0,
        occluded: false,
        version: "t".into(),
        host: "h".into(),
        cpu: "c".into(),
    };
    let mut rs = Vec::new();
    for (k, (m, t, ok)) in [
        ("rnd-fpr", 0.2, true),
        ("rnd-fpr", 0.3, true),
        ("mbts", 60.0, false),
        ("btl-fpr", 0.5, true),
    ]
    .into_iter()
    .enumerate()
    {
        rs.push(RunRecord {
            method: m.into(),
            run: k as u32,
            seed: k as u64,
            time: t,
            solved: ok,
            outcome: if ok { "solved" } else { "timeout" }.into(),
            ..base.clone()
        });
    }
    // Another scene with more obstacles, for the scaling plot.
    rs.push(RunRecord {
        scene: "gen".into(),
        obstacles: 3,
        occluded: true,
        ..base.clone()
    });
    let paper = PaperTable::parse(
        "# comment\nscene,file,rnd_fpr_mean,rnd_fpr_std,rnd_fpr_rate,mbts_mean,mbts_std,mbts_solved\n\
         Wall,puzzles/p6-wall.g,190.1,130.6,100,,,0\n",
        Path::new("t.csv"),
    )
    .unwrap();
    let files = write_reports(&rs, &out, Some(&paper)).unwrap();
    let md = std::fs::read_to_string(out.join("table.md")).unwrap();
    assert!(
        md.contains("| **Wall (p6-wall)** | ours | 0.250 ± 0.071 |"),
        "{md}"
    );
    assert!(md.contains("| | paper | 190.1 ± 130.6 |"), "{md}");
    assert!(md.contains("760x"), "speed-up 190.1 / 0.25: {md}");
    assert!(md.contains("- (0/1)"), "an unsolved cell: {md}");
    assert!(md.contains("| rnd-fpr | 100.0 % (3/3) |"), "{md}");
    assert!(
        md.contains("## Time against the number of obstacles"),
        "{md}"
    );
    // Plan quality: pick-places 3 (raw 5), length 12 m (raw 14) in every solved run.
    assert!(md.contains("## Plan quality"), "{md}");
    assert!(
        md.contains("| p6-wall | 3.0 (5.0) · 12.0 m (14.0) | 3.0 (5.0) · 12.0 m (14.0) | - |"),
        "{md}"
    );
    assert!(md.contains("| **optimizer time** | 0.010 s |"), "{md}");
    assert!(!md.contains("improvement rounds"), "{md}");
    // With the anytime improvement, the first optimized plan's quality in braces and the
    // rounds.
    let improved: Vec<RunRecord> = rs
        .iter()
        .map(|r| RunRecord {
            carries: Some(2),
            length: Some(9.0),
            improve: 5.0,
            improve_rounds: 7,
            improvements: 1,
            ..r.clone()
        })
        .collect();
    let out2 = tmp("report-improved");
    write_reports(&improved, &out2, None).unwrap();
    let md2 = std::fs::read_to_string(out2.join("table.md")).unwrap();
    assert!(
        md2.contains("| p6-wall | 2.0 {3.0} (5.0) · 9.0 m {12.0} (14.0) |"),
        "{md2}"
    );
    assert!(md2.contains("| **improvement rounds** | 7.0 |"), "{md2}");
    let csv = std::fs::read_to_string(out.join("runs.csv")).unwrap();
    assert_eq!(csv.lines().count(), 6);
    assert!(
        csv.lines()
            .next()
            .unwrap()
            .contains("length,carries,length_raw,carries_raw")
    );
    let required = std::env::var("SUBGOAL_REQUIRE_PLOTS").is_ok_and(|v| v == "1");
    assert!(
        files.warnings.is_empty() || !required,
        "plots not drawn and SUBGOAL_REQUIRE_PLOTS=1: {:?}",
        files.warnings
    );
    if files.warnings.is_empty() {
        for f in [
            "fig6-wall.svg",
            "fig6-wall.png",
            "scaling.svg",
            "scaling.png",
            "quality.svg",
            "quality.png",
        ] {
            assert!(files.written.contains(&out.join(f)), "{f}");
        }
        let png = std::fs::read(out.join("fig6-wall.png")).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let svg = std::fs::read_to_string(out.join("fig6-wall.svg")).unwrap();
        assert!(svg.contains("rnd-fpr (2/2)") && svg.contains("mbts (0/1)"));
    } else {
        eprintln!("skipping the plot checks: {:?}", files.warnings);
    }
}

#[test]
fn the_papers_table_reads_and_bad_rows_name_their_line() {
    let bad = PaperTable::parse("scene,file,rnd_fpr_mean\nA,a.g,x\n", Path::new("t.csv"));
    let e = bad.unwrap_err().to_string();
    assert!(e.contains("t.csv:2") && e.contains("rnd_fpr_mean"), "{e}");
    let short = PaperTable::parse("scene,file,rnd_fpr_mean\nA,a.g\n", Path::new("t.csv"));
    assert!(short.unwrap_err().to_string().contains("t.csv:2"));
    let Some(dir) = common::benchmarks() else {
        return;
    };
    let p = dir.join("../reference/paper-table1.csv");
    if !p.is_file() {
        eprintln!("skipping: {} not found", p.display());
        return;
    }
    let t = PaperTable::load(&p).unwrap();
    let maze = t.row("p3-maze").expect("Maze row");
    assert_eq!(maze.name, "Maze");
    assert_eq!(maze.cells["rnd-fpr"].mean, Some(926.2));
    assert_eq!(maze.cells["rnd-r"].rate, Some(40.0));
    assert!(!maze.cells["mbts"].solved);
    assert_eq!(
        t.row("p9-cube-free").unwrap().cells["btl-fpr"].without_subgoals,
        None
    );
}

#[test]
fn a_broken_runs_file_names_the_line() {
    let out = tmp("broken");
    let p = out.join(bench::RUNS_FILE);
    std::fs::write(&p, "{\"schema\":1}\nnot json\n").unwrap();
    let e = read_runs(&p).unwrap_err().to_string();
    assert!(e.contains("runs.jsonl:1"), "{e}");
}

#[test]
fn a_schema_1_record_reads_with_its_plan_as_the_raw_plan() {
    let out = tmp("schema1");
    let p = out.join(bench::RUNS_FILE);
    let v1 = r#"{"schema":1,"scene":"p6-wall","file":"p6-wall.g","file_hash":"h","method":"rnd-fpr","run":0,"seed":1,"solved":true,"outcome":"solved","time":0.4,"subgoal_time":0.0,"timeout":60.0,"iterations":6,"subproblems":265,"configurations":166,"path_length":17.9,"pick_places":7,"obstacles":0,"occluded":false,"version":"0.1.0","host":"h","cpu":"c"}"#;
    std::fs::write(&p, format!("{v1}\n")).unwrap();
    let rs = read_runs(&p).unwrap();
    assert_eq!(rs.len(), 1);
    assert_eq!((rs[0].carries, rs[0].carries_raw), (Some(7), Some(7)));
    assert_eq!((rs[0].length, rs[0].length_raw), (Some(17.9), Some(17.9)));
    assert_eq!(rs[0].optimize_time, 0.0);
    assert_eq!(
        (rs[0].carries_optimized, rs[0].length_optimized),
        (Some(7), Some(17.9))
    );
    // Schema 2 (an optimizer, no anytime improvement): its plan is also the optimized one.
    let v2 = v1
        .replace("\"schema\":1", "\"schema\":2")
        .replace("\"pick_places\":7", "\"carries\":3,\"carries_raw\":7")
        .replace(
            "\"path_length\":17.9",
            "\"length\":12.5,\"length_raw\":17.9",
        );
    std::fs::write(&p, format!("{v2}\n")).unwrap();
    let r2 = &read_runs(&p).unwrap()[0];
    assert_eq!(
        (r2.carries, r2.carries_optimized, r2.carries_raw),
        (Some(3), Some(3), Some(7))
    );
    assert_eq!((r2.length_optimized, r2.improve), (Some(12.5), 0.0));
    // Written back, it is a record of the current schema's fields.
    let line = serde_json::to_string(&rs[0]).unwrap();
    assert!(
        line.contains("\"carries_raw\":7") && !line.contains("pick_places"),
        "{line}"
    );
    std::fs::write(
        &p,
        format!("{}\n", v1.replace("\"schema\":1", "\"schema\":4")),
    )
    .unwrap();
    let e = read_runs(&p).unwrap_err().to_string();
    assert!(e.contains("schema 4"), "{e}");
}

fn subgoal(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_subgoal"))
        .args(args)
        .output()
        .expect("runs")
}

#[test]
fn gen_is_deterministic_and_every_scene_passes_check() {
    let a = tmp("gen-a");
    let b = tmp("gen-b");
    for d in [&a, &b] {
        let o = subgoal(&[
            "gen",
            "--count",
            "12",
            "--seed",
            "5",
            "--out",
            d.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{o:?}");
    }
    let mut files: Vec<PathBuf> = std::fs::read_dir(&a)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert_eq!(files.len(), 13, "12 scenes and index.csv");
    for f in &files {
        let name = f.file_name().unwrap();
        assert_eq!(
            std::fs::read(f).unwrap(),
            std::fs::read(b.join(name)).unwrap(),
            "{name:?}"
        );
    }
    let scenes: Vec<&str> = files
        .iter()
        .filter(|f| f.extension().is_some_and(|e| e == "toml"))
        .map(|f| f.to_str().unwrap())
        .collect();
    let mut args = vec!["check"];
    args.extend(&scenes);
    let o = subgoal(&args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    // The index labels each scene as its puzzle says.
    let index = std::fs::read_to_string(a.join("index.csv")).unwrap();
    for line in index.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let p = subgoal::puzzle::load(&a.join(f[1])).unwrap().puzzle;
        assert_eq!(f[6] == "true", subgoal::pcg::goal_occluded(&p), "{line}");
    }
}

#[test]
fn bench_on_the_command_line_writes_its_reports() {
    let out = tmp("cli");
    let o = subgoal(&[
        "bench",
        "--scenes",
        own("free-cube.toml").to_str().unwrap(),
        "--methods",
        "rnd-fpr",
        "--runs",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{o:?}");
    assert_eq!(read_runs(&out.join(bench::RUNS_FILE)).unwrap().len(), 2);
    for f in ["table.md", "runs.csv", "summary.csv"] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let bad = subgoal(&[
        "bench",
        "--methods",
        "rnd-xyz",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("rnd-xyz"));
    // A round limit without an improvement budget is a mistake, not a silent no-op.
    let bad = subgoal(&[
        "bench",
        "--improve-rounds",
        "2",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--improve-rounds"));
}
