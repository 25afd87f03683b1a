//! Motion planning through passages exactly as wide as the mover; every path passes the
//! independent validator.

mod common;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use subgoal::geometry::{Grasp, Mover, Vec2, World};
use subgoal::motion::{self, MotionConfig, Planner};
use subgoal::plan::{Plan, Segment, validate_motion};
use subgoal::puzzle::{self, Puzzle};

fn objects(p: &Puzzle) -> Vec<Vec2> {
    p.objects
        .iter()
        .map(|o| Vec2::from(o.shape.center))
        .collect()
}

fn as_plan(path: &[Vec2], carry: Option<(&str, Vec2)>) -> Plan {
    let path: Vec<[f64; 2]> = path.iter().map(|v| v.to_array()).collect();
    let seg = match carry {
        None => Segment::Move { path },
        Some((o, d)) => Segment::Carry {
            object: o.into(),
            grasp: d.to_array(),
            path,
        },
    };
    Plan {
        segments: vec![seg],
        ..Plan::new("test")
    }
}

fn with(planner: Planner) -> MotionConfig {
    MotionConfig {
        planner,
        ..MotionConfig::default()
    }
}

#[test]
fn both_planners_take_the_agent_through_the_keyhole() {
    let p = puzzle::load(&common::own("keyhole")).expect("loads").puzzle;
    let w = World::new(&p);
    let goal = Vec2::new(1.0, -1.5);
    for planner in [Planner::Exact, Planner::Lattice] {
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let path = motion::plan(
            &w,
            &objects(&p),
            Mover::Free,
            Vec2::from(p.agent.start),
            goal,
            &with(planner),
            &subgoal::stop::Stop::never(),
            &mut rng,
        )
        .expect("path");
        assert_eq!(*path.last().expect("non-empty"), goal);
        validate_motion(&p, &as_plan(&path, None)).unwrap_or_else(|e| panic!("{e}"));
        // It went through the gap, whose free line is y = -0.2 (the exact planner's channel is
        // the model's tolerance wide).
        assert!(
            path.iter().any(|q| (q.y + 0.2).abs() < 1e-4 && q.x > 0.0),
            "{planner:?}: {path:?}"
        );
    }
}

#[test]
fn both_planners_carry_the_cube_level_through_the_keyhole() {
    let p = puzzle::load(&common::own("keyhole")).expect("loads").puzzle;
    let w = World::new(&p);
    let mut os = objects(&p);
    // Put the cube on the near side, level with the gap, and grasp it from its right.
    os[0] = Vec2::new(-0.6, -0.2);
    let agent = Vec2::new(-0.25, -0.2);
    let grasp = Grasp {
        object: 0,
        offset: os[0] - agent,
    };
    assert!(w.touches(agent, 0, os[0]));
    let goal = Vec2::new(1.5, -0.2);
    for planner in [Planner::Exact, Planner::Lattice] {
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let path = motion::plan(
            &w,
            &os,
            Mover::Carry(grasp),
            agent,
            goal,
            &with(planner),
            &subgoal::stop::Stop::never(),
            &mut rng,
        )
        .expect("path");
        let mut moved = p.clone();
        moved.objects[0].shape.center = os[0].to_array();
        moved.agent.start = agent.to_array();
        validate_motion(&moved, &as_plan(&path, Some(("cube", grasp.offset))))
            .unwrap_or_else(|e| panic!("{planner:?}: {e}"));
    }
}

#[test]
fn unreachable_goal_is_reported_not_hung() {
    let p = puzzle::load(&common::own("closed-room"))
        .expect("loads")
        .puzzle;
    let w = World::new(&p);
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    // Grasped from above, the agent and the cube stack 0.7 m tall: they cannot pass the 0.55 m
    // door in the room's east wall, and the search must say so.
    let mut os = objects(&p);
    os[0] = Vec2::new(-0.4, 0.0);
    let agent = Vec2::new(os[0].x, os[0].y + 0.35);
    let grasp = Grasp {
        object: 0,
        offset: os[0] - agent,
    };
    for planner in [Planner::Exact, Planner::Lattice] {
        let r = motion::plan(
            &w,
            &os,
            Mover::Carry(grasp),
            agent,
            Vec2::new(1.5, 1.5),
            &with(planner),
            &subgoal::stop::Stop::never(),
            &mut rng,
        );
        assert_eq!(r, Err(motion::MotionFailure::NoPath), "{planner:?}");
    }
}

#[test]
fn benchmark_maze_agent_paths_validate_with_every_planner() {
    let Some(p) = common::benchmark("puzzles/p3-maze.g") else {
        return;
    };
    let w = World::new(&p);
    let os = objects(&p);
    let start = Vec2::from(p.agent.start);
    let goal = Vec2::new(-1.5, 1.5);
    for planner in [Planner::Exact, Planner::Lattice, Planner::RrtConnect] {
        let cfg = with(planner);
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        if let Ok(path) = motion::plan(
            &w,
            &os,
            Mover::Free,
            start,
            goal,
            &cfg,
            &subgoal::stop::Stop::never(),
            &mut rng,
        ) {
            validate_motion(&p, &as_plan(&path, None))
                .unwrap_or_else(|e| panic!("{planner:?}: {e}"));
        } else {
            assert_eq!(
                planner,
                Planner::RrtConnect,
                "the exact and lattice planners must find the maze path"
            );
        }
    }
}
