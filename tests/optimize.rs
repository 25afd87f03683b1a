//! The plan optimizer: every plan it returns validates and is no worse than its input; carries
//! that change nothing go, carries that are needed stay; a seed reproduces the result.

mod common;

use std::process::Command;
use std::time::{Duration, Instant};

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use subgoal::geometry::Vec2;
use subgoal::improve::Improver;
use subgoal::keyframes::Place;
use subgoal::motion::Spaces;
use subgoal::optimize::{OptimizeConfig, Optimized, Quality, optimize, optimize_found};
use subgoal::plan::{Plan, Segment, validate};
use subgoal::puzzle::Puzzle;
use subgoal::search::{ForwardSearch, SearchConfig, SearchEvent, Status};
use subgoal::subproblem::{SubSolveConfig, SubStats, Subgoal, sub_solve, to_plan};
use subgoal::task::Task;

fn load(name: &str) -> Puzzle {
    subgoal::puzzle::load(&common::own(name))
        .expect("loads")
        .puzzle
}

/// The search that solved `puzzle` at `seed`, and its plan.
fn solved(puzzle: &Puzzle, seed: u64) -> (ForwardSearch, Plan) {
    let mut search = ForwardSearch::new(puzzle.clone(), SearchConfig::default(), seed);
    let status = search
        .run(Some(Instant::now() + Duration::from_secs(120)), |_| {})
        .clone();
    let Status::Solved(raw) = status else {
        panic!("{} is solved at seed {seed}: {status:?}", puzzle.name)
    };
    (search, raw)
}

/// The search's plan for `puzzle` at `seed`, and the optimizer's result on it.
fn solve_and_optimize(puzzle: &Puzzle, seed: u64) -> (Plan, Optimized) {
    let (search, raw) = solved(puzzle, seed);
    let o = optimize_found(&search, &raw, seed, None);
    (raw, o)
}

/// The optimizer's promises on one plan: valid, no more pick-places, no longer, and its report
/// matches the plans.
fn assert_no_worse(puzzle: &Puzzle, raw: &Plan, o: &Optimized) {
    let s = validate(puzzle, &o.plan).expect("the optimized plan is valid");
    assert_eq!(o.raw, Quality::of(raw));
    assert_eq!(
        (s.carries, o.optimized.carries),
        (o.plan.carries(), s.carries)
    );
    assert!((s.length - o.optimized.length).abs() < 1e-9);
    assert!(o.optimized.carries <= o.raw.carries, "{o:?}");
    assert!(o.optimized.length <= o.raw.length + 1e-6, "{o:?}");
}

/// The pick-places of the optimized plan for `puzzle` at `seed` ([`solve_and_optimize`]),
/// after [`assert_no_worse`].
fn optimized_carries(puzzle: &Puzzle, seed: u64) -> usize {
    let (raw, o) = solve_and_optimize(puzzle, seed);
    assert_no_worse(puzzle, &raw, &o);
    o.optimized.carries
}

/// The optimizer's results on the search's plan for `puzzle` at `seed` with one pass off and on
/// (`switch` turns it off or on in the search's settings), each checked by [`assert_no_worse`].
fn off_and_on(
    puzzle: &Puzzle,
    seed: u64,
    switch: fn(OptimizeConfig, bool) -> OptimizeConfig,
) -> (Optimized, Optimized) {
    let (search, raw) = solved(puzzle, seed);
    let cfg = OptimizeConfig::with_sub(search.config().sub);
    let run = |on| {
        let o = optimize(search.task(), &raw, &switch(cfg, on), seed, None);
        assert_no_worse(puzzle, &raw, &o);
        o
    };
    (run(false), run(true))
}

#[test]
fn optimized_plans_validate_and_are_never_worse() {
    for (name, seed) in [
        ("walled-goal", 3),
        ("four-blocks", 1),
        ("wall-regrasp", 0),
        ("slot-30", 3),
    ] {
        let p = load(name);
        let (raw, o) = solve_and_optimize(&p, seed);
        assert_no_worse(&p, &raw, &o);
    }
}

#[test]
fn a_walk_round_the_wall_is_taken_out_by_relocating_a_carry() {
    // At this seed the plan the remove and place passes leave puts the cube down where it
    // closes the agent's short way to its next grasp, and the agent walks round the wall.
    // Relocating that carry (a place a few centimetres off) opens the short way.
    let p = load("wall-regrasp");
    let seed = 3067094964475826984;
    let (search, raw) = solved(&p, seed);
    let cfg = OptimizeConfig::with_sub(search.config().sub);
    let without = optimize(
        search.task(),
        &raw,
        &OptimizeConfig {
            relocate: false,
            nudge: false,
            ..cfg
        },
        seed,
        None,
    );
    let with = optimize(
        search.task(),
        &raw,
        &OptimizeConfig {
            nudge: false,
            ..cfg
        },
        seed,
        None,
    );
    assert_no_worse(&p, &raw, &without);
    assert_no_worse(&p, &raw, &with);
    assert!(with.optimized.carries <= without.optimized.carries);
    assert!(
        with.optimized.length < without.optimized.length - 0.5,
        "relocating: {:?}, without: {:?}",
        with.optimized,
        without.optimized
    );
}

#[test]
fn a_cube_tucked_across_a_ring_corridor_is_nudged_so_the_agent_steps_past_it() {
    // ring-tucked-35: the cube closes the ring corridor at its corner. At this seed the plan
    // the other passes settle in walks round the ring twice between its three carries (31.4 m).
    // The nudge puts the cube down 13 cm off, against the inner walls, from a grasp where the
    // agent touches the outer wall: the agent then passes east of it with 2 cm to spare and
    // pushes it the whole way along the south corridor.
    let p = load("ring-tucked-35");
    let (without, with) = off_and_on(&p, 11602311767078914397, |c, nudge| OptimizeConfig {
        nudge,
        ..c
    });
    assert!(with.optimized.carries <= without.optimized.carries);
    // A walk round the ring is more than 10 m; the nudged plan has none.
    assert!(
        with.optimized.length < without.optimized.length - 10.0 && with.optimized.length < 10.0,
        "nudged: {:?}, without: {:?}",
        with.optimized,
        without.optimized
    );
    // The first carry moves the cube less than a reach, and the walk to the next is direct.
    let Segment::Carry { path, .. } = &with.plan.segments[1] else {
        panic!("a walk, then a carry: {:?}", with.plan.segments[1])
    };
    let moved = Vec2::from(*path.last().expect("a path")) - Vec2::from(path[0]);
    assert!(moved.length() < 0.39, "{moved:?}");
}

#[test]
fn a_chain_of_regrasps_round_a_corner_is_split_through_extreme_places() {
    // maze-hard: the box is pulled round the corner into the goal room in steps of a few
    // centimetres, one regrasp each. At this seed the other passes settle at 7 pick-places
    // (8 before they bounded each carry before planning it); the split through the extreme
    // places of the box's free sets (the box against one wall, the agent against another)
    // takes a step out of the chain, down to 6.
    let p = load("maze-hard");
    let (without, with) = off_and_on(&p, 1547770354032021641, |c, split_free| OptimizeConfig {
        split_free,
        ..c
    });
    assert!(
        with.optimized.carries < without.optimized.carries,
        "split: {:?}, without: {:?}",
        with.optimized,
        without.optimized
    );
    assert!(with.accepted[1] > without.accepted[1]);
}

#[test]
fn a_chain_of_regrasps_is_merged_into_one_carry_that_ends_near_where_it_did() {
    // The benchmark's Maze: the box is pulled round the corner into the goal room in steps of
    // a few centimetres. At this seed the settled plan has 6 pick-places, and no single carry
    // takes the box from the start of one of its runs to the run's exact end; one carry to a
    // place close by does, and the rest of the plan is realised from there: 5.
    let Some(p) = common::benchmark("puzzles/p3-maze.g") else {
        return;
    };
    let (without, with) = off_and_on(&p, 8310351480239716222, |c, merge_near| OptimizeConfig {
        merge_near,
        ..c
    });
    assert!(
        with.optimized.carries < without.optimized.carries,
        "merged near: {:?}, without: {:?}",
        with.optimized,
        without.optimized
    );
}

#[test]
fn a_carry_there_and_back_is_removed() {
    // The cube carried away and back to where it was, then to the goal: the first two carries
    // change nothing, and the optimizer keeps one carry.
    let p = load("free-cube");
    let task = Task::new(p.clone());
    let cube = p.goal_object().expect("a goal object");
    let start = task.start();
    let home = start.objects[cube];
    let cfg = SubSolveConfig::default();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut stats = SubStats::default();
    let mut state = start.clone();
    let mut steps = Vec::new();
    for place in [
        Place::At(home + Vec2::new(0.0, 0.6)),
        Place::At(home),
        Place::InRegion(p.goal),
    ] {
        let g = Subgoal {
            object: cube,
            place,
            grasp: None,
        };
        let (pp, next) = sub_solve(
            &task,
            &state,
            g,
            &cfg,
            &subgoal::stop::Stop::never(),
            &mut rng,
            &mut stats,
        )
        .expect("the carry plans");
        steps.push(pp);
        state = next;
    }
    let raw = to_plan(&p, &steps);
    let summary = validate(&p, &raw).expect("the made-up plan is valid");
    assert_eq!(summary.carries, 3);
    let o = optimize(&task, &raw, &OptimizeConfig::default(), 1, None);
    assert_no_worse(&p, &raw, &o);
    assert_eq!(o.optimized.carries, 1, "{:?}", o.accepted);
}

#[test]
fn a_no_op_carry_is_removed() {
    // A carry that picks the cube and puts it down where it lies, inserted before the plan's
    // carry.
    let p = load("free-cube");
    let mut raw = Plan::load(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/free-cube-plan.json"),
    )
    .expect("reads");
    let k = raw
        .segments
        .iter()
        .position(|s| matches!(s, Segment::Carry { .. }))
        .expect("a carry");
    let Segment::Carry {
        object,
        grasp,
        path,
    } = raw.segments[k].clone()
    else {
        unreachable!()
    };
    raw.segments.insert(
        k,
        Segment::Carry {
            object,
            grasp,
            path: vec![path[0], path[0]],
        },
    );
    assert_eq!(validate(&p, &raw).expect("still valid").carries, 2);
    let o = optimize(
        &Task::new(p.clone()),
        &raw,
        &OptimizeConfig::default(),
        0,
        None,
    );
    assert_no_worse(&p, &raw, &o);
    assert_eq!(o.optimized.carries, 1);
    assert!(o.accepted[0] >= 1, "{:?}", o.accepted);
}

#[test]
fn needed_regrasps_stay() {
    // Each of the Z corridor's three corridors needs a carry of its own (the grasp that
    // carries along one does not fit the next).
    let p = load("z-corridor");
    for seed in [0, 1] {
        let carries = optimized_carries(&p, seed);
        assert!(carries >= 3, "seed {seed}: {carries}");
    }
}

#[test]
fn a_carry_that_stops_short_of_a_corner_is_split_at_its_edge() {
    // At this seed the Z corridor's plan settles with the cube left in the mouth of the last
    // corridor, where no grasp carries it into the goal room: 4 pick-places. The split through
    // extreme places near where that carry ended puts the cube at the corner's edge instead,
    // and one carry takes it on: the minimum of 3.
    let p = load("z-corridor");
    let (without, with) = off_and_on(&p, 10837669080370642284, |c, split_free| OptimizeConfig {
        split_free,
        ..c
    });
    assert_eq!(without.optimized.carries, 4, "{:?}", without.optimized);
    assert_eq!(with.optimized.carries, 3, "{:?}", with.optimized);
}

#[test]
fn turned_z_corridors_take_their_minimum_of_three_pick_places() {
    // The Z corridor turned by 22 and -37 degrees and moved off the origin: one carry per
    // corridor still suffices, and fewer cannot pass the corridors' corners.
    for name in ["z-corridor-22", "z-corridor-37"] {
        assert_eq!(optimized_carries(&load(name), 1), 3, "{name}");
    }
}

#[test]
fn three_rows_of_plugged_gaps_take_their_minimum_of_four_pick_places() {
    // Each box plugs its gap exactly and must move; the cube must move to the goal: 4 at
    // least, and 4 suffice. Straight and turned by 25 degrees with sharp-cornered walls.
    for name in ["three-rows-open", "three-rows-open-25"] {
        let p = load(name);
        for seed in [1, 2] {
            assert_eq!(optimized_carries(&p, seed), 4, "{name} at seed {seed}");
        }
    }
}

#[test]
fn a_box_set_aside_where_the_cube_stood_is_set_aside_elsewhere_and_the_cube_stays() {
    // Three rows turned by -41 degrees: at this seed the plan moves the cube aside, puts the
    // first box where the cube stood, and carries the cube twice more. The make-way pass drops
    // the cube's first carry while the box goes elsewhere, and the plan reaches its minimum.
    let p = load("three-rows-open-41");
    let (without, with) = off_and_on(&p, 6575395788331449543, |c, make_way| OptimizeConfig {
        make_way,
        ..c
    });
    assert!(
        without.optimized.carries > 4,
        "without: {:?}",
        without.optimized
    );
    assert_eq!(with.optimized.carries, 4, "make way: {:?}", with.optimized);
    assert!(with.accepted[0] > without.accepted[0]);
}

#[test]
fn a_cube_set_aside_twice_is_set_aside_once_where_it_can_still_be_pushed() {
    // Three rows with the cube in front of the first gap: it must go aside. The goal lies
    // against the north wall, where a cube pulled through the last gap (the agent ahead of it)
    // cannot get before the agent meets the wall, so only a push from below puts it there. A
    // plan that set the cube aside too low for the agent to get below it pulls it through the
    // gaps and regrasps it in the goal room (6 pick-places). The make-way pass sets it aside
    // once, where the push still works: the minimum of 5. At seed 6 three draws of the new
    // place found none that works.
    let p = load("three-rows");
    for seed in [2, 6] {
        assert_eq!(optimized_carries(&p, seed), 5, "seed {seed}");
    }
}

#[test]
fn a_bar_pushed_against_the_wall_lets_the_agent_pass_its_end() {
    // Four blocks at this seed: the plan pushes the upper bar off its place, carries the right
    // bar into the agent's corner, and must then carry the upper bar again, for the agent to
    // get out (4 pick-places). Pushed up against the west wall instead (an extreme place of its
    // free set: the passage past its end is then just the agent's width) and with the right
    // bar carried anywhere else, one carry of it suffices: the baseline's 3.
    let Some(p) = common::benchmark("puzzles/p4-four-blocks.g") else {
        return;
    };
    assert_eq!(optimized_carries(&p, 4590274969586217793), 3);
}

#[test]
fn a_seed_reproduces_the_optimized_plan() {
    let p = load("wall-regrasp");
    let (raw_a, a) = solve_and_optimize(&p, 1);
    let (raw_b, b) = solve_and_optimize(&p, 1);
    assert_eq!(raw_a, raw_b);
    assert_eq!(a.plan, b.plan);
    assert_eq!(a.accepted, b.accepted);
}

#[test]
fn an_invalid_plan_is_returned_unchanged() {
    let p = load("free-cube");
    let mut raw = Plan::load(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/free-cube-plan.json"),
    )
    .expect("reads");
    raw.segments.truncate(1);
    assert!(validate(&p, &raw).is_err());
    let o = optimize(&Task::new(p), &raw, &OptimizeConfig::default(), 0, None);
    assert_eq!(o.plan, raw);
    assert_eq!(o.candidates, 0);
}

#[test]
fn solve_prints_the_raw_plan_and_no_optimize_skips_the_optimizer() {
    let f = common::own("wall-regrasp");
    let bin = env!("CARGO_BIN_EXE_subgoal");
    let run = |extra: &[&str]| {
        let o = Command::new(bin)
            .args(["solve", f.to_str().expect("utf-8"), "--seed", "1"])
            .args(extra)
            .output()
            .expect("runs");
        assert_eq!(o.status.code(), Some(0));
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    let optimized = run(&[]);
    let raw = run(&["--no-optimize"]);
    assert!(optimized.contains("raw plan: path length"), "{optimized}");
    assert!(!raw.contains("raw plan"), "{raw}");
    // The raw plan's quality as `solve` reports it is the --no-optimize plan's.
    let quality = |text: &str, prefix: &str| {
        text.lines()
            .find_map(|l| l.strip_prefix(prefix))
            .map(|rest| rest.split(" pick-places").next().unwrap_or("").to_string())
            .expect("a quality line")
    };
    assert_eq!(
        quality(&optimized, "raw plan: path length "),
        quality(&raw, "path length ")
    );
}

/// The improver's rounds on `puzzle` at `seed` after the optimized first plan: the first plan,
/// the events and the best plan.
fn improve(puzzle: &Puzzle, seed: u64, rounds: usize) -> (Plan, Vec<SearchEvent>, Improver) {
    let (_, first) = solve_and_optimize(puzzle, seed);
    let mut imp = Improver::new(
        puzzle.clone(),
        SearchConfig::default(),
        seed,
        first.plan.clone(),
    );
    let mut events = Vec::new();
    imp.run(None, Some(rounds), || false, |e| events.push(e.clone()));
    (first.plan, events, imp)
}

#[test]
fn improvements_validate_get_better_each_time_and_a_seed_reproduces_them() {
    let p = load("walled-goal");
    let (first, events, imp) = improve(&p, 0, 6);
    assert_eq!(imp.rounds(), 6);
    assert_eq!(imp.improvements(), events.len());
    let mut q = Quality::of(&first);
    for e in &events {
        let SearchEvent::Improved(i) = e else {
            panic!("only improvements are reported: {e:?}")
        };
        let s = validate(&p, &i.plan).expect("an improved plan is valid");
        assert_eq!((s.carries, s.length), (i.carries, i.length));
        assert!(
            i.carries < q.carries || (i.carries == q.carries && i.length < q.length - 1e-3),
            "{i:?} improves on {q:?}"
        );
        q = Quality::of(&i.plan);
    }
    assert_eq!(
        imp.best(),
        &events.last().map_or(first.clone(), |e| match e {
            SearchEvent::Improved(i) => i.plan.clone(),
            _ => unreachable!(),
        })
    );
    // Walled-goal's first plan goes around the long way at seed 0: a restart finds a shorter one.
    assert!(
        imp.quality().length < Quality::of(&first).length - 0.1,
        "{events:?}"
    );
    let (_, again, imp2) = improve(&p, 0, 6);
    assert_eq!(again, events);
    assert_eq!(imp2.best(), imp.best());
}

#[test]
fn solve_improve_reports_the_rounds_and_a_round_limit_reproduces_the_plan() {
    let f = common::own("walled-goal");
    let bin = env!("CARGO_BIN_EXE_subgoal");
    let dir = std::env::temp_dir().join(format!("subgoal-improve-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let run = |out: &str| {
        let plan = dir.join(out);
        let o = Command::new(bin)
            .args(["solve", f.to_str().expect("utf-8"), "--seed", "2"])
            .args(["--improve", "600", "--improve-rounds", "3", "--plan-out"])
            .arg(&plan)
            .output()
            .expect("runs");
        assert_eq!(o.status.code(), Some(0));
        let text = String::from_utf8_lossy(&o.stdout).into_owned();
        (text, std::fs::read_to_string(plan).expect("plan written"))
    };
    let (text, a) = run("a.json");
    let (_, b) = run("b.json");
    assert!(text.contains("in 3 rounds"), "{text}");
    assert_eq!(a, b);
    let plan = Plan::from_json_str(&a, std::path::Path::new("a.json")).expect("reads");
    validate(&load("walled-goal"), &plan).expect("valid");
    let bad = Command::new(bin)
        .args(["solve", f.to_str().expect("utf-8"), "--improve=-1"])
        .output()
        .expect("runs");
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--improve"));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_carry_cut_short_saves_the_walk_round_the_ring() {
    // O-Room: the agent walks round the ring to pull the cube west from its corner, pushes it
    // along the south corridor and up the west one. Put down after a few centimetres, the cube
    // leaves the agent room to step round it and push from the east: the place pass cuts the
    // first carry short, and the walk round the ring goes.
    let Some(p) = common::benchmark("puzzles/p7-o-room.g") else {
        return;
    };
    let task = Task::new(p.clone());
    let cube = p.goal_object().expect("a goal object");
    let cfg = SubSolveConfig::default();
    let stop = subgoal::stop::Stop::never();
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    let mut stats = SubStats::default();
    let mut state = task.start();
    let mut steps = Vec::new();
    for (place, offset) in [
        (Vec2::new(0.45, -1.5), Vec2::new(0.35, 0.0)),
        (Vec2::new(-1.608, -1.39), Vec2::new(-0.35, 0.12)),
        (Vec2::new(-1.66, 1.6), Vec2::new(0.0, 0.35)),
    ] {
        let (pp, next) = subgoal::optimize::skeleton::with_grasp(
            &task,
            &Spaces::new(),
            &state,
            cube,
            place,
            offset,
            &cfg,
            &stop,
            &mut rng,
            &mut stats,
        )
        .expect("the carry plans");
        steps.push(pp);
        state = next;
    }
    let raw = to_plan(&p, &steps);
    let summary = validate(&p, &raw).expect("the made-up plan is valid");
    assert_eq!(summary.carries, 3);
    // The keyframe program is randomised: most optimizer seeds find the grasp from the corner.
    let mut cut = 0;
    for seed in 0..4 {
        let o = optimize(&task, &raw, &OptimizeConfig::default(), seed, None);
        assert_no_worse(&p, &raw, &o);
        if o.accepted[2] >= 1 && o.optimized.length < 0.6 * o.raw.length {
            cut += 1;
        }
    }
    assert!(cut >= 3, "{cut} of 4 seeds cut the walk round the ring");
}

#[test]
fn the_length_bound_of_a_skeleton_never_exceeds_a_realisation_of_it() {
    use subgoal::optimize::skeleton::{from_plan, length_bound, length_of};
    // The optimizer realises no candidate whose bound cannot beat the best plan: the bound
    // must hold for every realisation, from any carry on.
    for (name, seed) in [
        ("free-cube", 1),
        ("four-blocks", 2),
        ("z-corridor", 3),
        ("three-rows-open", 4),
    ] {
        let puzzle = load(name);
        let task = Task::new(puzzle.clone());
        let (_, raw) = solved(&puzzle, seed);
        let r = from_plan(&task, &task.start(), &raw).expect("reads back");
        let skeleton = r.skeleton();
        assert!(!skeleton.is_empty(), "{name}");
        for k in 0..skeleton.len() {
            let rest = subgoal::optimize::skeleton::Realised {
                steps: r.steps[k..].to_vec(),
                states: r.states[k..].to_vec(),
            };
            let bound = length_bound(&task, &r.states[k], &skeleton[k..]);
            let length = length_of(&rest);
            assert!(
                bound <= length + 1e-9,
                "{name} from carry {k}: {bound} > {length}"
            );
            assert!(bound > 0.0, "{name} from carry {k}");
        }
        assert!((length_of(&r) - raw.length()).abs() < 1e-9, "{name}");
    }
    // In the open, one carry's walk and carry are nearly straight: the bound is close.
    let puzzle = load("free-cube");
    let task = Task::new(puzzle.clone());
    let (_, raw) = solved(&puzzle, 1);
    let r = from_plan(&task, &task.start(), &raw).expect("reads back");
    let bound = length_bound(&task, &task.start(), &r.skeleton());
    assert!(bound >= 0.5 * raw.length(), "{bound} vs {}", raw.length());
}
