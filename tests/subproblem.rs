//! sub_solve on the project's puzzles: solved pick-places validate.

mod common;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use subgoal::keyframes::Place;
use subgoal::plan::{validate, validate_motion};
use subgoal::puzzle;
use subgoal::state::State;
use subgoal::subproblem::{
    SubFailure, SubSolveConfig, SubStats, Subgoal, Tally, sub_solve, to_plan,
};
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

/// The goal region of `pocket-window-23` is covered by the pocket's walls but for a strip 1 cm
/// wide where the cube fits; with both walls moved 5 mm in, the strip has width 0 (the pocket is
/// exactly the cube's width). One pick-place still puts the cube there at every seed: the
/// keyframe program finds the place, the exact planner the carry into the pocket.
#[test]
fn a_goal_region_the_cube_fits_only_in_a_strip_of_width_zero_is_reached_in_one_pick_place() {
    use subgoal::geometry::Vec2;
    let base = puzzle::load(&common::own("pocket-window-23"))
        .expect("loads")
        .puzzle;
    for squeeze in [0.0, 0.005] {
        let mut p = base.clone();
        for w in &mut p.walls {
            let side = match w.name.as_str() {
                "pocket_left" => -1.0,
                "pocket_right" => 1.0,
                _ => continue,
            };
            let (s, c) = w.shape.angle.sin_cos();
            let n = Vec2::new(-s, c) * (side * squeeze);
            w.shape.center = (Vec2::from(w.shape.center) + n).to_array();
        }
        p.validate().expect("valid");
        let task = Task::new(p.clone());
        let x0 = State::start(&p);
        let gi = p.goal_object().expect("goal");
        for seed in 0..10 {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let mut stats = SubStats::default();
            let (step, x1) = sub_solve(
                &task,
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
            .unwrap_or_else(|e| panic!("squeeze {squeeze}, seed {seed}: {e}"));
            assert!(p.goal.contains(x1.objects[gi].to_array()));
            validate(&p, &to_plan(&p, &[step]))
                .unwrap_or_else(|e| panic!("squeeze {squeeze}, seed {seed}: {e}"));
        }
    }
}

/// The order of a grasp's walk and carry follows which has failed more often so far, and it
/// changes only the work: from the same seed, walk-first and carry-first solve the same
/// subproblems with the same pick-places.
#[test]
fn walk_first_and_carry_first_give_the_same_pick_places() {
    let mut fresh = SubStats::default();
    assert!(
        !fresh.carry_first(),
        "the walk goes first while nothing failed"
    );
    fresh.carries.count(false);
    assert!(fresh.carry_first());
    fresh.walks.count(false);
    assert!(
        !fresh.carry_first(),
        "the walk goes first while both failed alike"
    );

    let p = puzzle::load(&common::own("three-rows-open"))
        .expect("loads")
        .puzzle;
    let w = Task::new(p.clone());
    let x0 = State::start(&p);
    let carry_first = SubStats {
        carries: Tally {
            planned: 10,
            failed: 10,
        },
        ..SubStats::default()
    };
    assert!(carry_first.carry_first());
    let (mut solved, mut failed) = (0, 0);
    for o in 0..p.objects.len() {
        let c = x0.objects[o];
        let places = [
            Place::InRegion(p.goal),
            Place::At(c + subgoal::geometry::Vec2::new(0.3, 0.0)),
            Place::At(c + subgoal::geometry::Vec2::new(0.0, -0.4)),
            Place::At(c + subgoal::geometry::Vec2::new(-0.6, 0.2)),
        ];
        for place in places {
            let g = Subgoal {
                object: o,
                place,
                grasp: None,
            };
            let run = |mut stats: SubStats| {
                let mut rng = ChaCha8Rng::seed_from_u64(11);
                let cfg = SubSolveConfig::default();
                let stop = subgoal::stop::Stop::never();
                let r = sub_solve(&w, &x0, g, &cfg, &stop, &mut rng, &mut stats);
                (r, stats)
            };
            let (a, sa) = run(SubStats::default());
            let (b, sb) = run(carry_first);
            match (a, b) {
                (Ok(a), Ok(b)) => {
                    assert_eq!(a, b, "object {o} to {place:?}");
                    validate_motion(&p, &to_plan(&p, &[a.0])).unwrap_or_else(|e| panic!("{e}"));
                    solved += 1;
                }
                (Err(_), Err(_)) => failed += 1,
                (a, b) => panic!("object {o} to {place:?}: {a:?} against {b:?}"),
            }
            assert_eq!(sa.keyframes, sb.keyframes);
        }
    }
    assert!(solved > 0 && failed > 0, "{solved} solved, {failed} failed");
}

#[test]
fn a_subproblem_takes_the_first_grasp_that_plans_and_solves_no_initialisation_after_it() {
    use subgoal::geometry::{Mover, Vec2};
    use subgoal::keyframes::{Keyframes, keyframes};
    use subgoal::motion;

    let p = puzzle::load(&common::own("three-rows-open"))
        .expect("loads")
        .puzzle;
    let w = Task::new(p.clone());
    let world = w.world();
    let x0 = State::start(&p);
    let cfg = SubSolveConfig::default();
    let stop = subgoal::stop::Stop::never();
    let (mut solved, mut early) = (0, 0);
    for o in 0..p.objects.len() {
        let c = x0.objects[o];
        let places = [
            Place::InRegion(p.goal),
            Place::At(c + Vec2::new(0.3, 0.0)),
            Place::At(c + Vec2::new(0.0, -0.4)),
            Place::At(c + Vec2::new(-0.6, 0.2)),
        ];
        for place in places {
            for seed in 0..3 {
                // Every keyframe the program finds from this seed, distinct, as many as are tried.
                let before = &mut ChaCha8Rng::seed_from_u64(seed);
                let (all, counts) =
                    keyframes(world, &x0, o, place, cfg.keyframe_attempts, &stop, before);
                let mut distinct: Vec<Keyframes> = Vec::new();
                for k in all {
                    if distinct.iter().all(|d| {
                        (d.grasp.offset - k.grasp.offset).length() > 0.01
                            || (d.object_at - k.object_at).length() > 0.01
                    }) {
                        distinct.push(k);
                    }
                }
                distinct.truncate(cfg.max_grasps);
                let plans = |k: &Keyframes| {
                    let rng = &mut ChaCha8Rng::seed_from_u64(0);
                    let m = &cfg.motion;
                    let walk = motion::plan(
                        world,
                        &x0.objects,
                        Mover::Free,
                        x0.agent,
                        k.pick,
                        m,
                        &stop,
                        rng,
                    );
                    let carry = motion::plan(
                        world,
                        &x0.objects,
                        Mover::Carry(k.grasp),
                        k.pick,
                        k.place,
                        m,
                        &stop,
                        rng,
                    );
                    walk.is_ok() && carry.is_ok()
                };
                let expected = distinct.iter().position(plans);
                let g = Subgoal {
                    object: o,
                    place,
                    grasp: None,
                };
                let mut stats = SubStats::default();
                let rng = &mut ChaCha8Rng::seed_from_u64(seed);
                match (
                    expected,
                    sub_solve(&w, &x0, g, &cfg, &stop, rng, &mut stats),
                ) {
                    (Some(i), Ok((pp, after))) => {
                        assert_eq!(
                            pp.grasp, distinct[i].grasp,
                            "object {o}, {place:?}, seed {seed}"
                        );
                        assert_eq!(after.objects[o], distinct[i].object_at);
                        solved += 1;
                        assert!(stats.keyframes.attempts <= counts.attempts);
                        if stats.keyframes.attempts < counts.attempts {
                            early += 1;
                        }
                    }
                    // A place the object cannot stand at is refused before any keyframe.
                    (None, Err(SubFailure::PlaceBlocked)) => continue,
                    (None, Err(e)) => assert_ne!(e, SubFailure::Stopped),
                    (expected, got) => panic!(
                        "object {o}, {place:?}, seed {seed}: expected grasp {expected:?}, got {got:?}"
                    ),
                }
                // The initialisations skipped were drawn all the same: the search goes on with
                // the RNG where solving them all would have left it.
                use rand::RngCore;
                assert_eq!(
                    rng.next_u64(),
                    before.next_u64(),
                    "object {o}, {place:?}, seed {seed}"
                );
            }
        }
    }
    assert!(solved > 0, "some subproblems are solved");
    assert!(
        early > 0,
        "a solved subproblem stops before the last initialisation"
    );
}

#[test]
fn the_first_keyframes_are_the_first_of_the_full_search_and_leave_the_rng_where_it_does() {
    use rand::RngCore;
    use subgoal::geometry::Vec2;
    use subgoal::keyframes::{first_keyframes, keyframes};

    let p = puzzle::load(&common::own("three-rows-open"))
        .expect("loads")
        .puzzle;
    let w = Task::new(p.clone());
    let x0 = State::start(&p);
    let stop = subgoal::stop::Stop::never();
    let mut found = 0;
    for o in 0..p.objects.len() {
        let c = x0.objects[o];
        for place in [
            Place::InRegion(p.goal),
            Place::At(c),
            Place::At(c + Vec2::new(0.0, -0.4)),
        ] {
            for seed in 0..3 {
                let (a, b) = (
                    &mut ChaCha8Rng::seed_from_u64(seed),
                    &mut ChaCha8Rng::seed_from_u64(seed),
                );
                let (all, _) = keyframes(w.world(), &x0, o, place, 6, &stop, a);
                let first = first_keyframes(w.world(), &x0, o, place, 6, &stop, b);
                assert_eq!(first, all.first().copied(), "object {o}, {place:?}");
                assert_eq!(a.next_u64(), b.next_u64(), "object {o}, {place:?}");
                found += usize::from(first.is_some());
            }
        }
    }
    assert!(found > 0);
}
