//! Proofs that a puzzle cannot be solved: they fire where the geometry rules every plan out, at
//! any angle and offset, stay silent just inside the limit, and never on a puzzle that has a
//! plan (the project's own and the benchmark's scenes).

mod common;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use subgoal::geometry::Vec2;
use subgoal::proof::{Unsolvable, prove_unsolvable};
use subgoal::puzzle::{self, Puzzle, RoundedBox, Wall};
use subgoal::search::{ForwardSearch, Preset, SearchEvent, Status};
use subgoal::task::Task;

/// The free-cube arena without its inner walls, with `walls` added, the agent at `agent`, the
/// cube (0.3 m, sharp) turned by `angle` at `cube`, and the goal region `size` at `goal`, turned
/// by `angle`.
fn scene(walls: Vec<Wall>, angle: f64, [agent, cube, goal]: [Vec2; 3], size: [f64; 2]) -> Puzzle {
    let mut p = puzzle::load(&common::own("free-cube"))
        .expect("loads")
        .puzzle;
    p.walls.retain(|w| w.name.starts_with("arena_"));
    p.walls.extend(walls);
    p.agent.start = agent.to_array();
    let o = &mut p.objects[0];
    o.shape.center = cube.to_array();
    o.shape.radius = 0.0;
    o.shape.angle = angle;
    p.goal.center = goal.to_array();
    p.goal.size = size;
    p.goal.angle = angle;
    p.validate().expect("a valid puzzle");
    p
}

/// A sharp wall: the box from (x0, y0) to (x1, y1) in the frame `frame`, turned by `angle`.
fn block(frame: &impl Fn(f64, f64) -> Vec2, angle: f64, x: [f64; 2], y: [f64; 2]) -> Wall {
    Wall {
        name: format!("wall_{:.3}_{:.3}", x[0], y[0]),
        shape: RoundedBox {
            center: frame((x[0] + x[1]) / 2.0, (y[0] + y[1]) / 2.0).to_array(),
            size: [x[1] - x[0], y[1] - y[0]],
            radius: 0.0,
            angle,
        },
        color: [0.5; 3],
    }
}

fn frame(center: Vec2, angle: f64) -> impl Fn(f64, f64) -> Vec2 {
    move |x: f64, y: f64| {
        let (s, c) = angle.sin_cos();
        center + Vec2::new(c * x - s * y, s * x + c * y)
    }
}

/// A room 1 m square inside (walls 0.2 m thick) in `frame`, with one door of width `door` in
/// its east wall.
fn room(frame: &impl Fn(f64, f64) -> Vec2, angle: f64, door: f64) -> Vec<Wall> {
    let h = door / 2.0;
    vec![
        block(frame, angle, [-0.7, 0.7], [-0.7, -0.5]),
        block(frame, angle, [-0.7, 0.7], [0.5, 0.7]),
        block(frame, angle, [-0.7, -0.5], [-0.5, 0.5]),
        block(frame, angle, [0.5, 0.7], [-0.5, -h]),
        block(frame, angle, [0.5, 0.7], [h, 0.5]),
    ]
}

/// Rnd+FPR on `p` ends in its first iteration, before any subproblem, with a reason saying
/// `says`.
fn ends_at_once_saying(p: Puzzle, says: &str) {
    let mut s = ForwardSearch::new(p, Preset::RndFpr.config(), 0);
    let events = s.step();
    assert!(
        events
            .iter()
            .any(|e| matches!(e, SearchEvent::Unsolvable { reason } if reason.contains(says))),
        "{events:?}"
    );
    assert!(s.unsolvable().is_some());
    assert_eq!(s.status(), &Status::Exhausted);
    assert_eq!(s.counts().iterations, 1);
    assert_eq!(s.counts().subproblems, 0);
}

/// Rnd+FPR solves `p` within 60 s with a plan the validator accepts.
fn solved_with_a_valid_plan(p: &Puzzle, angle: f64) {
    let mut s = ForwardSearch::new(p.clone(), Preset::RndFpr.config(), 0);
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(60);
    match s.run(Some(deadline), |_| {}).clone() {
        Status::Solved(plan) => {
            subgoal::plan::validate(p, &plan).expect("valid");
        }
        other => panic!("angle {angle}: {other:?}"),
    }
}

/// A pocket 0.32 m wide along +x from its mouth at x = 0 holds the goal region (0.02 m deep,
/// starting `depth` m in). An agent (radius 0.2) reaches into the mouth until it meets the
/// corners (0, ±0.16): x = -sqrt(0.2² - 0.16²) = -0.12, so the cube's face gets 0.08 m in and
/// its center 0.23 m. Beyond that by 2 mm the proof fires; short of it by 2 mm it must not.
#[test]
fn a_goal_deeper_in_a_pocket_than_a_touching_agent_reaches_is_unholdable() {
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for _ in 0..8 {
        let angle = rng.random_range(-3.2..3.2);
        let at = Vec2::new(rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3));
        let f = frame(at, angle);
        let walls = vec![
            block(&f, angle, [0.0, 0.8], [0.16, 0.36]),
            block(&f, angle, [0.0, 0.8], [-0.36, -0.16]),
            block(&f, angle, [0.8, 1.0], [-0.36, 0.36]),
        ];
        for (depth, proven) in [(0.232, true), (0.228, false)] {
            let goal = f(depth + 0.01, 0.0);
            let p = scene(
                walls.clone(),
                angle,
                [f(-1.0, 0.0), f(-1.0, 0.6), goal],
                [0.02, 0.1],
            );
            let r = prove_unsolvable(&Task::new(p));
            assert_eq!(
                matches!(r, Some(Unsolvable::GoalUnholdable { .. })),
                proven,
                "angle {angle}, depth {depth}: {r:?}"
            );
        }
    }
}

/// The goal just inside a room whose one door is exactly the cube's width: not walled off (and
/// the search pushes the cube in); the door 4e-4 m narrower (2e-4 m into each side, beyond the
/// tolerance): walled off.
#[test]
fn a_room_whose_door_is_narrower_than_the_cube_is_walled_off() {
    let mut rng = ChaCha8Rng::seed_from_u64(9);
    for k in 0..6 {
        let angle = rng.random_range(-3.2..3.2);
        let at = Vec2::new(rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3));
        let f = frame(at, angle);
        for (door, proven) in [(0.3, false), (0.3 - 4e-4, true)] {
            let walls = room(&f, angle, door);
            let p = scene(
                walls,
                angle,
                [f(1.1, 0.6), f(1.1, 0.0), f(0.45, 0.0)],
                [0.3, 0.3],
            );
            let r = prove_unsolvable(&Task::new(p.clone()));
            assert_eq!(
                matches!(r, Some(Unsolvable::GoalWalledOff { .. })),
                proven,
                "angle {angle}, door {door}: {r:?}"
            );
            if proven {
                ends_at_once_saying(p, "walled off");
            } else if k < 2 {
                // The cube pushed in through the exact-width door.
                solved_with_a_valid_plan(&p, angle);
            }
        }
    }
}

/// The cube and the goal inside a room whose one door is exactly the agent's width: the agent
/// walks in and the search solves it; the door 4e-4 m narrower (2e-4 m into each side, beyond
/// the tolerance): the agent can never touch the cube, and the search ends at once saying so.
#[test]
fn a_cube_behind_a_door_narrower_than_the_agent_is_unreachable() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    for k in 0..6 {
        let angle = rng.random_range(-3.2..3.2);
        let at = Vec2::new(rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3));
        let f = frame(at, angle);
        for (door, proven) in [(0.4, false), (0.4 - 4e-4, true)] {
            let walls = room(&f, angle, door);
            let p = scene(
                walls,
                angle,
                [f(1.1, 0.6), f(-0.2, 0.0), f(0.2, 0.3)],
                [0.3, 0.3],
            );
            let r = prove_unsolvable(&Task::new(p.clone()));
            assert_eq!(
                matches!(r, Some(Unsolvable::GoalObjectUnreachable { .. })),
                proven,
                "angle {angle}, door {door}: {r:?}"
            );
            if proven {
                ends_at_once_saying(p, "cannot get to 'cube'");
            } else if k < 2 {
                // The agent walks in through the exact-width door and carries the cube.
                solved_with_a_valid_plan(&p, angle);
            }
        }
    }
}

/// No puzzle with a plan is called unsolvable: the project's own puzzles and every benchmark
/// scene (each solved in the benchmark).
#[test]
fn solvable_puzzles_are_never_called_unsolvable() {
    let mut files = common::own_puzzles();
    if let Some(dir) = common::benchmarks() {
        files.extend(common::scenes(&dir.join("puzzles")));
        files.extend(common::scenes(&dir.join("autogenerated")));
    }
    for f in files {
        let p = puzzle::load(&f).expect("loads").puzzle;
        if p.goal_object().is_none() {
            continue;
        }
        let r = prove_unsolvable(&Task::new(p));
        assert!(r.is_none(), "{}: {r:?}", f.display());
    }
}
