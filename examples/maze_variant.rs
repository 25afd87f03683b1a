//! The benchmark's Maze with a smaller agent (radius 0.18 m) and a larger goal box
//! (0.4 x 0.3 m), the variant another planner for these puzzles publishes, changed in memory
//! from the shared scene (nothing is stored): Rnd+FPR over seeds, each plan validated. Run with
//! `cargo run --release --example maze_variant -- ../shared/benchmarks [seeds] [timeout s]`.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use subgoal::plan::validate;
use subgoal::puzzle;
use subgoal::search::{ForwardSearch, Preset, Status};

fn main() {
    let mut args = std::env::args().skip(1);
    let bench = args
        .next()
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("../shared/benchmarks"));
    let seeds: u64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(10);
    let timeout: f64 = args.next().and_then(|s| s.parse().ok()).unwrap_or(60.0);
    let file = bench.join("puzzles/p3-maze.g");
    let mut p = match puzzle::load(&file) {
        Ok(l) => l.puzzle,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(2);
        }
    };
    p.agent.radius = 0.18;
    let Some(g) = p.goal_object() else {
        eprintln!("{}: no goal object", file.display());
        std::process::exit(2);
    };
    p.objects[g].shape.size = [0.4, 0.3];
    if let Err(e) = p.validate() {
        eprintln!("the variant is not a valid puzzle: {e}");
        std::process::exit(2);
    }
    println!("seed  time (s)  pick-places  length (m)");
    let mut times = Vec::new();
    for seed in 0..seeds {
        let mut s = ForwardSearch::new(p.clone(), Preset::RndFpr.config(), seed);
        let t0 = Instant::now();
        let status = s
            .run(Some(t0 + Duration::from_secs_f64(timeout)), |_| {})
            .clone();
        let t = t0.elapsed().as_secs_f64();
        match status {
            Status::Solved(plan) => {
                let summary = match validate(&p, &plan) {
                    Ok(s) => s,
                    Err(e) => {
                        eprintln!("seed {seed}: invalid plan: {e}");
                        std::process::exit(1);
                    }
                };
                println!(
                    "{seed:4}  {t:8.3}  {:11}  {:10.2}",
                    plan.carries(),
                    summary.length
                );
                times.push(t);
            }
            other => println!("{seed:4}  {t:8.3}  not solved: {other:?}"),
        }
    }
    times.sort_by(f64::total_cmp);
    if !times.is_empty() {
        let mean = times.iter().sum::<f64>() / times.len() as f64;
        println!(
            "solved {}/{seeds}; mean {mean:.3} s, median {:.3} s",
            times.len(),
            times[times.len() / 2]
        );
    }
}
