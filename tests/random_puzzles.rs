//! Random valid puzzles (rotated walls, several objects) through every method with a short
//! budget: no panic, and every plan the search reports passes the validator.

mod common;

use std::time::{Duration, Instant};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use subgoal::plan::validate;
use subgoal::puzzle::{self, Object, RoundedBox, Wall};
use subgoal::search::{ForwardSearch, Preset, SearchConfig, Status};

#[test]
fn random_puzzles_give_valid_plans_or_none() {
    let base = puzzle::load(&common::own("free-cube"))
        .expect("loads")
        .puzzle;
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    let (mut tried, mut solved) = (0, 0);
    while tried < 21 {
        let mut p = base.clone();
        for i in 0..rng.random_range(0..6) {
            let size: [f64; 2] = [rng.random_range(0.05..1.5), rng.random_range(0.05..1.5)];
            let radius = rng.random_range(0.0..size[0].min(size[1]) / 2.0);
            let angle = if rng.random_bool(0.3) {
                rng.random_range(0.0..3.2)
            } else {
                0.0
            };
            let center = [rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0)];
            p.walls.push(Wall {
                name: format!("w{i}"),
                shape: RoundedBox {
                    center,
                    size,
                    radius,
                    angle,
                },
                color: [0.5; 3],
            });
        }
        for i in 0..rng.random_range(0..4) {
            let size = [rng.random_range(0.1..0.8), rng.random_range(0.1..0.8)];
            let center = [rng.random_range(-1.9..1.9), rng.random_range(-1.9..1.9)];
            p.objects.push(Object {
                name: format!("o{i}"),
                shape: RoundedBox {
                    center,
                    size,
                    radius: 0.02,
                    angle: 0.0,
                },
                color: [1.0; 3],
                goal: false,
            });
        }
        p.agent.start = [rng.random_range(-1.8..1.8), rng.random_range(-1.8..1.8)];
        p.objects[0].shape.center = [rng.random_range(-1.8..1.8), rng.random_range(-1.8..1.8)];
        if p.validate().is_err() {
            continue;
        }
        let method = Preset::ALL[tried % Preset::ALL.len()];
        tried += 1;
        let mut s = ForwardSearch::new(p.clone(), method.config(), tried as u64);
        if let Status::Solved(plan) = s
            .run(Some(Instant::now() + Duration::from_millis(300)), |_| {})
            .clone()
        {
            solved += 1;
            validate(&p, &plan)
                .unwrap_or_else(|e| panic!("{method}: an invalid plan was reported: {e}"));
        }
    }
    // Most of these open scenes are easy; a search that never succeeds is broken.
    assert!(solved > tried / 2, "solved {solved} of {tried}");
}

#[test]
fn a_puzzle_without_objects_is_exhausted_not_a_panic() {
    let mut p = puzzle::load(&common::own("free-cube"))
        .expect("loads")
        .puzzle;
    p.objects.clear();
    let mut s = ForwardSearch::new(p, SearchConfig::default(), 0);
    assert_eq!(s.run(None, |_| {}), &Status::Exhausted);
}
