//! sub_solve on the project's puzzles: solved pick-places validate.

mod common;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use subgoal::keyframes::Place;
use subgoal::plan::validate;
use subgoal::puzzle;
use subgoal::state::State;
use subgoal::subproblem::{SubFailure, SubSolveConfig, SubStats, Subgoal, sub_solve, to_plan};
use subgoal::task::Task;

#[test]
fn free_cube_to_the_goal_in_one_pick_place() {
    let p = puzzle::load(&common::own("free-cube"))
        .expect("loads")
        .puzzle;
    let w = Task::new(p.clone());
    let x0 = State::start(&p);
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut stats = SubStats::default();
    let gi = p.goal_object().expect("goal");
    let (step, x1) = sub_solve(
        &w,
        &x0,
        Subgoal {
            object: gi,
            place: Place::InRegion(p.goal),
            grasp: None,
        },
        &SubSolveConfig::default(),
        &subgoal::stop::Stop::never(),
        &mut rng,
        &mut stats,
    )
    .expect("solves");
    assert!(p.goal.contains(x1.objects[gi].to_array()));
    validate(&p, &to_plan(&p, &[step])).unwrap_or_else(|e| panic!("{e}"));
    assert!(stats.keyframes.feasible > 0);
}

#[test]
fn a_blocked_place_fails_with_the_reason() {
    let p = puzzle::load(&common::own("walled-goal"))
        .expect("loads")
        .puzzle;
    let w = Task::new(p.clone());
    let x0 = State::start(&p);
    let mut rng = ChaCha8Rng::seed_from_u64(8);
    let mut stats = SubStats::default();
    let gi = p.goal_object().expect("goal");
    // On top of block_a: the cube does not fit.
    let r = sub_solve(
        &w,
        &x0,
        Subgoal {
            object: gi,
            place: Place::At(x0.objects[0]),
            grasp: None,
        },
        &SubSolveConfig::default(),
        &subgoal::stop::Stop::never(),
        &mut rng,
        &mut stats,
    );
    assert_eq!(r.err(), Some(SubFailure::PlaceBlocked));
    // Into the walled-in goal corner: it fits, but there is no carry path.
    let r = sub_solve(
        &w,
        &x0,
        Subgoal {
            object: gi,
            place: Place::InRegion(p.goal),
            grasp: None,
        },
        &SubSolveConfig::default(),
        &subgoal::stop::Stop::never(),
        &mut rng,
        &mut stats,
    );
    assert_eq!(r.err(), Some(SubFailure::NoCarryPath));
}
