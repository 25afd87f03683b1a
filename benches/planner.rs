//! Criterion benchmarks of the motion planners on fixed queries, of sub_solve and of the
//! unsolvability proofs.
//! Run with `cargo bench --bench planner`.

use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use subgoal::geometry::{Grasp, Mover, Vec2, World};
use subgoal::keyframes::Place;
use subgoal::motion::{self, MotionConfig, Planner};
use subgoal::puzzle::{self, Puzzle};
use subgoal::state::State;
use subgoal::subproblem::{SubSolveConfig, SubStats, Subgoal, sub_solve};
use subgoal::task::Task;

fn own(name: &str) -> Puzzle {
    let f = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("puzzles")
        .join(format!("{name}.toml"));
    puzzle::load(&f).expect("the project's puzzles load").puzzle
}

/// Benchmarks one motion query as `group/name`.
#[allow(clippy::too_many_arguments)]
fn query(
    c: &mut Criterion,
    name: &str,
    cfg: &MotionConfig,
    w: &World,
    objects: &[Vec2],
    mover: Mover,
    from: Vec2,
    to: Vec2,
) {
    let group = match cfg.planner {
        Planner::Exact => "exact",
        Planner::Lattice => "lattice",
        Planner::RrtConnect => "rrt-connect",
    };
    c.bench_function(&format!("{group}/{name}"), |b| {
        b.iter(|| {
            let mut rng = ChaCha8Rng::seed_from_u64(0);
            black_box(
                motion::plan(
                    w,
                    objects,
                    mover,
                    from,
                    to,
                    cfg,
                    &subgoal::stop::Stop::never(),
                    &mut rng,
                )
                .is_ok(),
            )
        })
    });
}

fn motion_queries(c: &mut Criterion) {
    let with = |planner| MotionConfig {
        planner,
        ..MotionConfig::default()
    };
    for planner in [Planner::Exact, Planner::Lattice] {
        let cfg = with(planner);
        // The agent through a gap exactly its width.
        let p = own("keyhole");
        let (w, x) = (World::new(&p), State::start(&p));
        let to = Vec2::new(1.0, -1.5);
        let name = "keyhole agent through the 0.4 m gap";
        query(c, name, &cfg, &w, &x.objects, Mover::Free, x.agent, to);
        // Across the hard maze: eight half-meter doors.
        let p = own("maze-hard");
        let (w, x) = (World::new(&p), State::start(&p));
        let to = Vec2::new(-1.5, 1.5);
        let name = "maze-hard agent across the rooms";
        query(c, name, &cfg, &w, &x.objects, Mover::Free, x.agent, to);
        // Carrying the cube out of the closed room through its door.
        let p = own("closed-room");
        let (w, x) = (World::new(&p), State::start(&p));
        let agent = x.objects[0] + Vec2::new(0.35, 0.0);
        let carry = Mover::Carry(Grasp {
            object: 0,
            offset: x.objects[0] - agent,
        });
        let name = "closed-room carry out of the door";
        query(
            c,
            name,
            &cfg,
            &w,
            &x.objects,
            carry,
            agent,
            Vec2::new(1.5, 1.2),
        );
        // The benchmark's Maze, start to the goal corner, when the scenes are beside the project.
        let maze =
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/benchmarks/puzzles/p3-maze.g");
        if let Ok(l) = puzzle::load(&maze) {
            let (w, x) = (World::new(&l.puzzle), State::start(&l.puzzle));
            let to = Vec2::from(l.puzzle.goal.center);
            let name = "benchmark maze agent to the goal region";
            query(c, name, &cfg, &w, &x.objects, Mover::Free, x.agent, to);
        }
    }
    // An open query for RRT-Connect.
    let p = own("free-cube");
    let (w, x) = (World::new(&p), State::start(&p));
    let to = Vec2::new(-1.5, -1.5);
    let name = "free-cube agent across the arena";
    query(
        c,
        name,
        &with(Planner::RrtConnect),
        &w,
        &x.objects,
        Mover::Free,
        x.agent,
        to,
    );
}

fn subproblems(c: &mut Criterion) {
    let cfg = SubSolveConfig::default();
    for name in ["free-cube", "walled-goal"] {
        let p = own(name);
        let task = Task::new(p.clone());
        let x = State::start(&p);
        let gi = p.goal_object().expect("a goal object");
        let place = if name == "free-cube" {
            Place::InRegion(p.goal)
        } else {
            Place::At(Vec2::new(0.5, -0.5))
        };
        c.bench_function(&format!("sub_solve/{name}"), |b| {
            b.iter(|| {
                let mut rng = ChaCha8Rng::seed_from_u64(1);
                let mut stats = SubStats::default();
                let g = Subgoal {
                    object: gi,
                    place,
                    grasp: None,
                };
                black_box(
                    sub_solve(
                        &task,
                        &x,
                        g,
                        &cfg,
                        &subgoal::stop::Stop::never(),
                        &mut rng,
                        &mut stats,
                    )
                    .is_ok(),
                )
            })
        });
    }
}

/// The proofs run before every search: on puzzles that have a plan (each ends at a witness or at
/// the first path found) and on the unsolvable examples (each ends with its proof).
fn proofs(c: &mut Criterion) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cases = [
        ("four-blocks", dir.join("puzzles/four-blocks.toml")),
        ("maze-hard", dir.join("puzzles/maze-hard.toml")),
        (
            "pocket-window-23",
            dir.join("puzzles/pocket-window-23.toml"),
        ),
        (
            "deep-pocket-17",
            dir.join("tests/data/unsolvable/deep-pocket-17.toml"),
        ),
        (
            "closed-room-25",
            dir.join("tests/data/unsolvable/closed-room-25.toml"),
        ),
    ];
    for (name, f) in cases {
        let task = Task::new(puzzle::load(&f).expect("loads").puzzle);
        c.bench_function(&format!("prove/{name}"), |b| {
            b.iter(|| black_box(subgoal::proof::prove_unsolvable(&task)))
        });
    }
}

criterion_group!(benches, motion_queries, subproblems, proofs);
criterion_main!(benches);
