//! The independent validator accepts a hand-made valid plan and rejects hand-made bad ones,
//! naming the segment, the place and what collided.

mod common;

use std::path::Path;

use subgoal::plan::{Plan, PlanFailure, Segment, validate};
use subgoal::puzzle::{self, Puzzle};

fn free_cube() -> Puzzle {
    puzzle::load(&common::own("free-cube"))
        .expect("loads")
        .puzzle
}

fn good_plan() -> Plan {
    Plan::load(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/free-cube-plan.json"))
        .expect("plan loads")
}

fn mv(path: &[[f64; 2]]) -> Segment {
    Segment::Move {
        path: path.to_vec(),
    }
}

fn carry(grasp: [f64; 2], path: &[[f64; 2]]) -> Segment {
    Segment::Carry {
        object: "cube".into(),
        grasp,
        path: path.to_vec(),
    }
}

fn plan(segments: Vec<Segment>) -> Plan {
    Plan {
        segments,
        ..Plan::new("Free cube")
    }
}

#[test]
fn accepts_a_hand_made_plan_for_the_free_cube() {
    let p = free_cube();
    let s = validate(&p, &good_plan()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.carries, 1);
    let cube = s.final_objects[p.goal_object().expect("goal object")];
    assert!(
        (cube[0] + 1.5).abs() < 1e-12 && (cube[1] - 1.4).abs() < 1e-12,
        "{cube:?}"
    );
    assert!(p.goal.contains(cube));
}

#[test]
fn plan_json_round_trips() {
    let plan = good_plan();
    let back = Plan::from_json_str(&plan.to_json_string(), Path::new("x.json")).expect("parses");
    assert_eq!(back, plan);
}

#[test]
fn rejects_a_teleport() {
    let e =
        validate(&free_cube(), &plan(vec![mv(&[[0.0, 0.0], [1.2, -0.85]])])).expect_err("jumps");
    assert_eq!(e.segment, Some(0));
    assert!(matches!(e.failure, PlanFailure::Teleport { .. }), "{e}");
    // A later segment that does not start where the previous one ended is a jump too.
    let e = validate(
        &free_cube(),
        &plan(vec![
            mv(&[[0.8, 0.6], [1.0, 0.0]]),
            mv(&[[1.0, 0.1], [1.0, 0.5]]),
        ]),
    )
    .expect_err("jumps");
    assert_eq!(e.segment, Some(1));
    assert!(e.to_string().contains("jump"), "{e}");
}

#[test]
fn rejects_a_penetration_and_names_the_wall() {
    let e = validate(&free_cube(), &plan(vec![mv(&[[0.8, 0.6], [1.9, 0.6]])]))
        .expect_err("hits the east wall");
    assert_eq!(e.segment, Some(0));
    let PlanFailure::Collision {
        mover,
        obstacle,
        depth,
    } = &e.failure
    else {
        panic!("{e}")
    };
    assert_eq!(mover, "the agent");
    assert_eq!(obstacle, "wall 'arena_east'");
    assert!((depth - 0.1).abs() < 1e-6, "{depth}");
    let at = e.at.expect("has a place");
    assert!(at[0] > 1.7, "{at:?}");
}

#[test]
fn rejects_the_carried_object_hitting_a_wall() {
    let e = validate(
        &free_cube(),
        &plan(vec![
            mv(&[[0.8, 0.6], [1.2, -0.85]]),
            carry([0.0, -0.35], &[[1.2, -0.85], [1.2, -1.6]]),
        ]),
    )
    .expect_err("the cube is pushed into the floor wall");
    assert_eq!(e.segment, Some(1));
    assert!(
        e.to_string()
            .contains("the carried object 'cube' penetrates wall 'arena_south'"),
        "{e}"
    );
}

#[test]
fn rejects_a_carry_without_touching() {
    let e = validate(
        &free_cube(),
        &plan(vec![
            mv(&[[0.8, 0.6], [1.2, -0.8]]),
            carry([0.0, -0.4], &[[1.2, -0.8], [-1.5, 1.8]]),
        ]),
    )
    .expect_err("5 cm away");
    assert_eq!(e.segment, Some(1));
    let PlanFailure::NotTouching { distance, .. } = e.failure else {
        panic!("{e}")
    };
    assert!((distance - 0.05).abs() < 1e-9);
}

#[test]
fn rejects_a_grasp_that_does_not_match_the_object() {
    let e = validate(
        &free_cube(),
        &plan(vec![
            mv(&[[0.8, 0.6], [1.2, -0.85]]),
            carry([0.0, -0.36], &[[1.2, -0.85], [-1.5, 1.75]]),
        ]),
    )
    .expect_err("offset off by 1 cm");
    assert!(
        matches!(e.failure, PlanFailure::GraspMismatch { .. }),
        "{e}"
    );
}

#[test]
fn rejects_a_missed_goal() {
    let e = validate(
        &free_cube(),
        &plan(vec![
            mv(&[[0.8, 0.6], [1.2, -0.85]]),
            carry([0.0, -0.35], &[[1.2, -0.85], [-1.0, 1.0]]),
        ]),
    )
    .expect_err("cube ends at (-1, 0.65)");
    assert_eq!(e.segment, None);
    assert!(matches!(e.failure, PlanFailure::GoalMissed { .. }), "{e}");
    // The empty plan misses it too.
    assert!(matches!(
        validate(&free_cube(), &plan(vec![]))
            .expect_err("empty")
            .failure,
        PlanFailure::GoalMissed { .. }
    ));
}

#[test]
fn rejects_malformed_segments() {
    let p = free_cube();
    assert_eq!(
        validate(&p, &plan(vec![mv(&[])]))
            .expect_err("empty")
            .failure,
        PlanFailure::EmptyPath
    );
    assert_eq!(
        validate(&p, &plan(vec![mv(&[[0.8, 0.6], [f64::NAN, 0.0]])]))
            .expect_err("nan")
            .failure,
        PlanFailure::NotFinite
    );
    let unknown = Segment::Carry {
        object: "ghost".into(),
        grasp: [0.0, 0.0],
        path: vec![[0.8, 0.6]],
    };
    assert!(matches!(
        validate(&p, &plan(vec![unknown]))
            .expect_err("unknown")
            .failure,
        PlanFailure::UnknownObject(_)
    ));
    let e =
        validate(&p, &plan(vec![mv(&[[0.8, 0.6], [0.8, 3.0]])])).expect_err("leaves the workspace");
    assert_eq!(e.failure, PlanFailure::OutsideLimits);
}

#[test]
fn keyhole_gap_exactly_the_agents_width_is_passable_only_on_center() {
    // The keyhole's gap spans y in [-0.4, 0.0]: the agent (radius 0.2) fits exactly at y = -0.2.
    let p = puzzle::load(&common::own("keyhole")).expect("loads").puzzle;
    let through = |y: f64| plan(vec![mv(&[[-1.0, -1.0], [-1.0, y], [1.0, y]])]);
    let e = validate(&p, &through(-0.2)).expect_err("reaches no goal");
    assert!(
        matches!(e.failure, PlanFailure::GoalMissed { .. }),
        "passing on center must be collision free: {e}"
    );
    // Half a millimeter off center, between two vertices 2 m apart, penetrates a divider.
    let e = validate(&p, &through(-0.2005)).expect_err("penetrates");
    assert_eq!(e.segment, Some(0));
    assert!(e.to_string().contains("wall 'divider_south'"), "{e}");
}
