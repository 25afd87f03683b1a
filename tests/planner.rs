//! The planner end to end: every method solves the project's free-cube and two-block puzzles
//! with plans that pass the validator, seeds reproduce plans, budgets are kept.

mod common;

use std::process::Command;
use std::time::{Duration, Instant};

use subgoal::plan::validate;
use subgoal::puzzle::{self, Puzzle};
use subgoal::search::{ForwardSearch, Preset, Status};

fn load(name: &str) -> Puzzle {
    puzzle::load(&common::own(name)).expect("loads").puzzle
}

fn solve(p: &Puzzle, method: &str, seed: u64, secs: f64) -> (Status, ForwardSearch) {
    let cfg = method.parse::<Preset>().expect("a Table I method").config();
    let mut s = ForwardSearch::new(p.clone(), cfg, seed);
    let st = s
        .run(Some(Instant::now() + Duration::from_secs_f64(secs)), |_| {})
        .clone();
    (st, s)
}

#[test]
fn every_method_solves_free_cube_and_walled_goal() {
    for name in ["free-cube", "walled-goal"] {
        let p = load(name);
        for method in Preset::ALL.map(Preset::name) {
            let (st, s) = solve(&p, method, 1, 60.0);
            let Status::Solved(plan) = st else {
                panic!("{method} did not solve {name}: {:?}", s.counts())
            };
            let summary = validate(&p, &plan).unwrap_or_else(|e| panic!("{method} on {name}: {e}"));
            if name == "walled-goal" {
                assert!(
                    summary.carries >= 2,
                    "{method}: a block must be moved first"
                );
            }
        }
    }
}

#[test]
fn a_seed_reproduces_the_identical_plan() {
    let p = load("walled-goal");
    let (a, _) = solve(&p, "rnd-fpr", 42, 60.0);
    let (b, _) = solve(&p, "rnd-fpr", 42, 60.0);
    let (Status::Solved(a), Status::Solved(b)) = (a, b) else {
        panic!("both solve")
    };
    assert_eq!(a, b);
}

#[test]
fn a_walled_in_goal_ends_not_solved_exit_1() {
    let f = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/goal-walled-in.toml");
    let o = Command::new(env!("CARGO_BIN_EXE_subgoal"))
        .args(["solve", f.to_str().expect("utf-8"), "--timeout", "5"])
        .output()
        .expect("runs");
    assert_eq!(
        o.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&o.stdout)
    );
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("not solved"));
}

#[test]
fn timeout_is_kept_on_a_hard_maze() {
    let f = common::own("maze-hard");
    let t = Instant::now();
    let o = Command::new(env!("CARGO_BIN_EXE_subgoal"))
        .args(["solve", f.to_str().expect("utf-8"), "--timeout", "1"])
        .output()
        .expect("runs");
    let took = t.elapsed();
    assert!(matches!(o.status.code(), Some(0 | 1)), "{o:?}");
    // The budget is one second; allow for start-up and the subproblem under way.
    assert!(took < Duration::from_secs(5), "took {took:?}");
}

#[test]
fn solve_prints_actions_and_writes_a_plan_that_validates() {
    let dir = std::env::temp_dir().join(format!("subgoal-planner-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let out = dir.join("plan.json");
    let f = common::own("walled-goal");
    let bin = env!("CARGO_BIN_EXE_subgoal");
    let o = Command::new(bin)
        .args([
            "solve",
            f.to_str().expect("utf-8"),
            "--seed",
            "3",
            "--plan-out",
            out.to_str().expect("utf-8"),
        ])
        .output()
        .expect("runs");
    let text = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{text}");
    assert!(text.contains("1. pick "), "{text}");
    assert!(text.contains("pick-places"), "{text}");
    let v = Command::new(bin)
        .args([
            "validate",
            f.to_str().expect("utf-8"),
            "--plan",
            out.to_str().expect("utf-8"),
        ])
        .output()
        .expect("runs");
    assert_eq!(
        v.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&v.stdout)
    );
}

#[test]
fn the_recorded_demonstrations_guide_hum_r_to_valid_plans_on_wall_and_maze() {
    let Some(dir) = common::benchmarks() else {
        return;
    };
    for name in ["p6-wall", "p3-maze"] {
        let scene = dir.join("puzzles").join(format!("{name}.g"));
        let mut p = puzzle::load(&scene).expect("loads").puzzle;
        let demos_file = std::path::Path::new("puzzles/demos").join(format!("{name}.toml"));
        let demos = subgoal::puzzle::Demos::load(&demos_file).expect("demo file reads");
        assert!(
            demos.subgoals.iter().all(|h| h.grasp.is_some()),
            "{name}: recorded with grasps"
        );
        demos.apply(&mut p, &demos_file).expect("fits the scene");
        let (status, _) = solve(&p, "hum-r", 0, 120.0);
        let Status::Solved(plan) = status else {
            panic!("{name}: Hum+R with the demonstration did not solve it: {status:?}");
        };
        validate(&p, &plan).expect("the plan validates");
    }
}

/// Three rows of wall, each gap plugged by a box: every configuration on the way scores the
/// same s(x), and the route's blockers (search::Progress) order them, so that Rnd+FPR clears
/// the rows one by one.
#[test]
fn a_goal_behind_three_plugged_rows_is_reached_by_clearing_them() {
    let p = load("three-rows");
    for seed in [7, 8, 9] {
        let (st, _) = solve(&p, "rnd-fpr", seed, 120.0);
        let Status::Solved(plan) = st else {
            panic!("seed {seed}: {st:?}")
        };
        validate(&p, &plan).unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        // The cube and the three boxes move at least once each.
        assert!(
            plan.carries() >= 4,
            "seed {seed}: {} carries",
            plan.carries()
        );
    }
}

/// Scene `index` of `subgoal gen --seed 2 --placement route --obstacles K`.
fn route_scene(obstacles: usize, index: u64) -> Puzzle {
    use subgoal::pcg::{GenConfig, Placement, generate};
    let cfg = GenConfig {
        obstacles,
        placement: Placement::Route,
        ..GenConfig::default()
    };
    let name = format!("pcg-2-r{obstacles}-{index:03}");
    generate(2, index, &name, &cfg).expect("generates").puzzle
}

#[test]
fn a_corner_nearer_the_goal_than_its_room_s_exit_does_not_hold_the_search() {
    // A generated maze (seed 2, scene 5, two obstacles on the route): the goal object lies in
    // a room whose one exit, a corridor exactly as wide as the agent, is in its far corner
    // from the goal. Once an obstacle is out of that corridor, every place of the goal object
    // in the room scores the same (the agent sees it, it does not see the goal). Ranked by the
    // straight line to the goal, the room's near corner went first, each expansion there added
    // more places a little nearer still, and at this seed the search spent 2,860 iterations
    // (20 s) in that corner. Ranked by the goal object's route, the exit goes first.
    let p = route_scene(2, 5);
    let mut s = ForwardSearch::new(p.clone(), Preset::RndFpr.config(), 2);
    // Iterations, not seconds, so that the test means the same on any machine.
    for _ in 0..300 {
        if *s.status() != Status::Running {
            break;
        }
        s.step();
    }
    let Status::Solved(plan) = s.status().clone() else {
        panic!("not solved in 300 iterations: {:?}", s.status())
    };
    validate(&p, &plan).expect("the plan is valid");
}

#[test]
fn an_agent_boxed_in_by_the_one_object_it_reaches_is_not_given_up_after_two_visits() {
    // A generated maze (seed 2, scene 9, three obstacles on the route): the agent's room opens
    // through one cell, which the first obstacle plugs; the agent can only pull it up into the
    // room, into a strip about 0.2 m deep where the pull still sets it down. At this search
    // seed the random subgoals of the first six expansions miss that strip, and the paper's
    // rule (every configuration tried twice) ended the search after 3 configurations and
    // 0.07 s. A tree that small is expanded again, and the search solves the puzzle.
    use subgoal::search::MAX_VISITS;
    let p = route_scene(3, 9);
    let mut s = ForwardSearch::new(p.clone(), Preset::RndFpr.config(), 10530472706928867506);
    let status = s
        .run(Some(Instant::now() + Duration::from_secs(60)), |_| {})
        .clone();
    let Status::Solved(plan) = status else {
        panic!("not solved: {status:?}")
    };
    validate(&p, &plan).expect("the plan is valid");
    // Some configuration was expanded more often than the paper's rule allows.
    let most = s.nodes().iter().map(|n| n.visits).max().unwrap_or(0);
    assert!(most > MAX_VISITS, "at most {most} visits");
}
