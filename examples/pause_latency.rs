//! A measurement: how long the editor's Pause takes to stop a running search (docs/editor.md).
//! The stepper runs as the editor runs it; after a seeded random wait of 50 to 300 ms it is
//! paused, and the latency is the time until the worker holds at its pause gate (inside an
//! iteration) or has taken the Pause between two iterations. Then Run again, PAUSES times.
//!
//! `cargo run --release --example pause_latency -- SCENE PRESET [PAUSES] [SEED]`
//! e.g. `cargo run --release --example pause_latency -- ../shared/benchmarks/puzzles/p3-maze.g rnd-fpr 20`

use std::time::{Duration, Instant};

use anyhow::Context;
use rand::{Rng, SeedableRng};
use subgoal::app::stepper::Stepper;
use subgoal::search::{Preset, Status};

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [scene, preset, rest @ ..] = args.as_slice() else {
        anyhow::bail!("usage: pause_latency SCENE PRESET [PAUSES] [SEED]");
    };
    let puzzle = subgoal::puzzle::load(scene.as_ref())?.puzzle;
    let preset: Preset = preset.parse()?;
    let pauses: usize = rest
        .first()
        .map_or(Ok(20), |s| s.parse())
        .context("PAUSES")?;
    let seed: u64 = rest.get(1).map_or(Ok(0), |s| s.parse()).context("SEED")?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut st = Stepper::start(puzzle, preset.config(), seed, None);
    let mut latencies = Vec::new();
    let (mut inside, mut between) = (0, 0);
    println!("pause  latency_ms  where             iterations");
    while latencies.len() < pauses && st.status == Status::Running {
        st.run(Duration::from_secs(3600));
        std::thread::sleep(Duration::from_millis(rng.random_range(50..=300)));
        let t0 = Instant::now();
        st.pause();
        let held = loop {
            st.poll();
            if st.held() {
                break true;
            }
            if !st.busy() {
                break false;
            }
            if t0.elapsed() > Duration::from_secs(600) {
                anyhow::bail!("the worker did not stop within 600 s");
            }
            std::thread::sleep(Duration::from_micros(200));
        };
        let ms = t0.elapsed().as_secs_f64() * 1e3;
        if st.status != Status::Running && !held {
            break; // the search ended on its own before the pause
        }
        if held {
            inside += 1;
        } else {
            between += 1;
        }
        latencies.push(ms);
        println!(
            "{:5}  {ms:10.2}  {:16}  {}",
            latencies.len(),
            if held { "inside iteration" } else { "between" },
            st.counts.iterations
        );
    }
    latencies.sort_by(f64::total_cmp);
    let Some(max) = latencies.last() else {
        anyhow::bail!("the search ended before the first pause");
    };
    let median = latencies[latencies.len() / 2];
    println!(
        "{} pauses ({inside} inside an iteration, {between} between): median {median:.2} ms, max {max:.2} ms; \
         search time {:.2} s over {} iterations",
        latencies.len(),
        st.elapsed.as_secs_f64(),
        st.counts.iterations
    );
    Ok(())
}
