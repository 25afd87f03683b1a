//! How often one keyframe search (8 initialisations) finds a place for the cube in the goal
//! region of `puzzles/pocket-window-23.toml`, whose walls leave a strip 1 cm wide where the cube
//! fits, and with the pocket walls moved 5 mm in each (a strip of width 0).
//!
//! `cargo run --release --example window_rate`

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use subgoal::geometry::{Vec2, World};
use subgoal::keyframes::{Place, keyframes};
use subgoal::state::State;
use subgoal::stop::Stop;

fn main() -> anyhow::Result<()> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let base = subgoal::puzzle::load(&dir.join("puzzles/pocket-window-23.toml"))?.puzzle;
    for squeeze in [0.0, 0.005] {
        let mut p = base.clone();
        for w in &mut p.walls {
            let side = match w.name.as_str() {
                "pocket_left" => -1.0,
                "pocket_right" => 1.0,
                _ => continue,
            };
            let (s, c) = w.shape.angle.sin_cos();
            w.shape.center =
                (Vec2::from(w.shape.center) + Vec2::new(-s, c) * (side * squeeze)).to_array();
        }
        let world = World::new(&p);
        let x0 = State::start(&p);
        let gi = p.goal_object().expect("a goal object");
        let runs = 200;
        let mut found = 0;
        let t = std::time::Instant::now();
        for seed in 0..runs {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let (k, _) = keyframes(
                &world,
                &x0,
                gi,
                Place::InRegion(p.goal),
                8,
                &Stop::never(),
                &mut rng,
            );
            found += usize::from(!k.is_empty());
        }
        println!(
            "window {:.0} mm: {found}/{runs} keyframe searches found a place ({:.1} us each)",
            10.0 - 2000.0 * squeeze,
            t.elapsed().as_secs_f64() * 1e6 / runs as f64
        );
    }
    Ok(())
}
