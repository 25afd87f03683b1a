//! A measurement: the editor's search stepper left running, as the editor runs it (a worker
//! thread, the UI side polling 20 times a second), with the process's resident memory printed
//! as it goes (docs/limits.md).
//!
//! `cargo run --release --example stepper_memory -- SCENE PRESET SECONDS [SEED]`
//! e.g. `cargo run --release --example stepper_memory -- ../shared/benchmarks/puzzles/p3-maze.g btl-fpr 600`

use std::time::{Duration, Instant};

use anyhow::Context;
use subgoal::app::stepper::Stepper;
use subgoal::search::{Preset, Status};

/// The process's resident set, MiB (Linux).
fn rss_mib() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            let line = s.lines().find(|l| l.starts_with("VmRSS:"))?.to_string();
            line.split_whitespace().nth(1)?.parse::<f64>().ok()
        })
        .map_or(f64::NAN, |kib| kib / 1024.0)
}

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [scene, preset, seconds, rest @ ..] = args.as_slice() else {
        anyhow::bail!("usage: stepper_memory SCENE PRESET SECONDS [SEED]");
    };
    let puzzle = subgoal::puzzle::load(scene.as_ref())?.puzzle;
    let preset: Preset = preset.parse()?;
    let seconds: f64 = seconds.parse().context("SECONDS")?;
    let seed: u64 = rest.first().map_or(Ok(0), |s| s.parse()).context("SEED")?;
    let t0 = Instant::now();
    let mut stepper = Stepper::start(puzzle, preset.config(), seed, None);
    stepper.run(Duration::from_secs_f64(seconds));
    let mut next = 0.0;
    println!("seconds  configurations  rss_mib  status");
    loop {
        stepper.poll();
        let t = t0.elapsed().as_secs_f64();
        let done = !stepper.busy() && t > 1.0;
        if t >= next || done {
            println!(
                "{t:7.1}  {:14}  {:7.1}  {}",
                stepper.nodes.len(),
                rss_mib(),
                match &stepper.status {
                    Status::Running => "running",
                    Status::Solved(_) => "solved",
                    Status::Exhausted => "exhausted",
                    Status::Capped => "capped",
                }
            );
            next += 30.0;
        }
        if done {
            break;
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    Ok(())
}
