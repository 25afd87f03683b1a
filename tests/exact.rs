//! The exact planner: complete through passages exactly as wide as the mover at any angle and
//! offset, for the agent and for a carry; silent ("no path") when a gap is narrower than the
//! model's tolerance allows; and shortest, checked against an analytic length and against an
//! independent fine-grid search on the same C-space.

mod common;

use std::collections::BinaryHeap;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use subgoal::geometry::{Grasp, Mover, Vec2, World};
use subgoal::motion::{self, CSpace, ExactConfig, ExactOutcome, MotionConfig, Planner};
use subgoal::plan::{Plan, Segment, validate_motion};
use subgoal::puzzle::{self, Puzzle, RoundedBox, Wall};
use subgoal::stop::Stop;

/// The free-cube arena with its inner walls replaced by `walls`.
fn arena(walls: Vec<Wall>) -> Puzzle {
    let mut p = puzzle::load(&common::own("free-cube"))
        .expect("loads")
        .puzzle;
    p.walls.retain(|w| w.name.starts_with("arena_"));
    p.walls.extend(walls);
    p
}

fn wall(name: &str, center: Vec2, size: [f64; 2], angle: f64) -> Wall {
    Wall {
        name: name.into(),
        shape: RoundedBox {
            center: center.to_array(),
            size,
            radius: 0.0,
            angle,
        },
        color: [0.5; 3],
    }
}

/// A square room (inner half-size 0.5 m, walls 0.2 m thick) turned by `angle` about `center`,
/// with one door in its east wall, `door` wide, centered at local height `at`. Returns the
/// puzzle and the map from room coordinates to the world.
fn room(center: Vec2, angle: f64, door: f64, at: f64) -> (Puzzle, impl Fn(f64, f64) -> Vec2) {
    let (inner, t) = (0.5, 0.2);
    let rot = move |x: f64, y: f64| {
        let (s, c) = angle.sin_cos();
        center + Vec2::new(c * x - s * y, s * x + c * y)
    };
    let side = 2.0 * (inner + t);
    let east = inner + t / 2.0;
    let (top, bottom) = (at + door / 2.0, at - door / 2.0);
    let walls = vec![
        wall("north", rot(0.0, east), [side, t], angle),
        wall("south", rot(0.0, -east), [side, t], angle),
        wall("west", rot(-east, 0.0), [t, 2.0 * inner], angle),
        wall(
            "east_upper",
            rot(east, (top + inner) / 2.0),
            [t, inner - top],
            angle,
        ),
        wall(
            "east_lower",
            rot(east, (bottom - inner) / 2.0),
            [t, bottom + inner],
            angle,
        ),
    ];
    (arena(walls), rot)
}

fn objects(p: &Puzzle) -> Vec<Vec2> {
    p.objects
        .iter()
        .map(|o| Vec2::from(o.shape.center))
        .collect()
}

fn exact(cs: &CSpace, a: Vec2, b: Vec2) -> ExactOutcome {
    motion::exact_path(cs, a, b, &ExactConfig::default(), &Stop::never())
}

fn validate_path(p: &Puzzle, path: &[Vec2], carry: Option<Vec2>) {
    let path: Vec<[f64; 2]> = path.iter().map(|v| v.to_array()).collect();
    let mut p = p.clone();
    p.agent.start = path[0];
    let seg = match carry {
        None => Segment::Move { path },
        Some(d) => Segment::Carry {
            object: p.objects[0].name.clone(),
            grasp: d.to_array(),
            path,
        },
    };
    let plan = Plan {
        segments: vec![seg],
        ..Plan::new("test")
    };
    validate_motion(&p, &plan).unwrap_or_else(|e| panic!("{e}"));
}

#[test]
fn random_rooms_with_an_exact_width_door_are_entered_and_the_cube_carried_in() {
    let mut rng = ChaCha8Rng::seed_from_u64(12);
    for round in 0..12 {
        let angle = rng.random_range(0.0..std::f64::consts::TAU);
        let center = Vec2::new(rng.random_range(-0.15..0.15), rng.random_range(-0.15..0.15));
        let at = rng.random_range(-0.25..0.25);
        let (mut p, rot) = room(center, angle, 0.4, at);
        let w = World::new(&p);
        let os = objects(&p);
        let cs = CSpace::new(&w, &os, Mover::Free);
        // From outside the west wall into the room: round the room to the east door.
        let (from, to) = (rot(-1.2, 0.0), rot(0.1, -0.2));
        let ExactOutcome::Found(path) = exact(&cs, from, to) else {
            panic!("round {round} (angle {angle}): no path into the room");
        };
        validate_path(&p, &path, None);

        // The cube, as wide as the door and leading the agent, carried in level with it.
        p.objects[0].shape = RoundedBox {
            center: rot(0.95, at).to_array(),
            size: [0.3, 0.4],
            radius: 0.0,
            angle,
        };
        let w = World::new(&p);
        let os = objects(&p);
        let agent = rot(1.3, at);
        let grasp = Grasp {
            object: 0,
            offset: os[0] - agent,
        };
        assert!(w.touches(agent, 0, os[0]), "round {round}: grasp");
        let cs = CSpace::new(&w, &os, Mover::Carry(grasp));
        let ExactOutcome::Found(path) = exact(&cs, agent, rot(0.1, at)) else {
            panic!("round {round} (angle {angle}): the cube does not go through the door");
        };
        let mut moved = p.clone();
        moved.objects[0].shape.center = os[0].to_array();
        validate_path(&moved, &path, Some(grasp.offset));
    }
}

#[test]
fn a_door_narrower_than_the_tolerance_allows_has_no_path() {
    let mut rng = ChaCha8Rng::seed_from_u64(13);
    for _ in 0..6 {
        let angle = rng.random_range(0.0..std::f64::consts::TAU);
        // 2e-4 m into each side: twice the model's tolerance.
        let (p, rot) = room(Vec2::ZERO, angle, 0.4 - 4e-4, 0.0);
        let w = World::new(&p);
        let cs = CSpace::new(&w, &objects(&p), Mover::Free);
        assert_eq!(
            exact(&cs, rot(-1.2, 0.0), rot(0.1, -0.2)),
            ExactOutcome::NoPath,
            "angle {angle}"
        );
        // The planner the search uses says the same.
        let mut r = ChaCha8Rng::seed_from_u64(0);
        let cfg = MotionConfig::default();
        assert_eq!(cfg.planner, Planner::Exact);
        let got = motion::plan(
            &w,
            &objects(&p),
            Mover::Free,
            rot(-1.2, 0.0),
            rot(0.1, -0.2),
            &cfg,
            &Stop::never(),
            &mut r,
        );
        assert_eq!(got, Err(motion::MotionFailure::NoPath));
    }
}

#[test]
fn the_path_over_a_box_has_its_analytic_length() {
    // A 0.6 m square; the agent (0.2 m) goes from (-1.5, 0) to (1.5, 0.0) over or under it: two
    // tangents, two arcs of the rounded C-obstacle's corners and its top edge.
    let mut p = arena(vec![wall("box", Vec2::ZERO, [0.6, 0.6], 0.0)]);
    p.objects[0].shape.center = [1.5, -1.5];
    let w = World::new(&p);
    let os = objects(&p);
    let cs = CSpace::new(&w, &os, Mover::Free);
    let (a, r) = (0.3, 0.2);
    let (s, g) = (Vec2::new(-1.5, 0.0), Vec2::new(1.5, 0.0));
    let v = Vec2::new(-a, a) - s;
    let turn = v.y.atan2(v.x) + (r / v.length()).asin();
    let analytic = 2.0 * ((v.length_squared() - r * r).sqrt() + r * turn) + 2.0 * a;
    let ExactOutcome::Found(path) = exact(&cs, s, g) else {
        panic!("no path");
    };
    validate_path(&p, &path, None);
    let len = motion::length(&path);
    assert!(
        (len - analytic).abs() < 2e-4,
        "exact {len} m, analytic {analytic} m"
    );
}

#[test]
fn queries_on_one_space_share_its_roadmap_and_answer_as_fresh_ones() {
    let mut p = arena(vec![wall("box", Vec2::ZERO, [0.6, 0.6], 0.3)]);
    p.objects[0].shape.center = [1.5, -1.5];
    let w = World::new(&p);
    let os = objects(&p);
    let space = motion::Space::of(&w, &os, Mover::Free);
    let first = space.roadmap() as *const motion::Roadmap;
    let cfg = MotionConfig::default();
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let s = Vec2::new(-1.5, 0.1);
    for g in [
        Vec2::new(1.5, 0.0),
        Vec2::new(0.9, 0.8),
        Vec2::new(-0.2, -1.2),
    ] {
        let shared = motion::plan_in(&space, Mover::Free, s, g, &cfg, &Stop::never(), &mut rng)
            .expect("a path on the shared space");
        let ExactOutcome::Found(fresh) = exact(&space, s, g) else {
            panic!("no path on a fresh roadmap");
        };
        assert_eq!(shared, fresh);
        validate_path(&p, &shared, None);
    }
    assert!(std::ptr::eq(first, space.roadmap()), "built once");
}

/// A [`motion::Spaces`] keeps one space per mover and configuration; a query asked again on a
/// space gets the answer a fresh space gives, with the settings it was asked with; a query the
/// stop cut short is not kept; a carry's space does not depend on where its object stood.
#[test]
fn spaces_keep_a_space_per_configuration_and_its_answers_match_fresh_ones() {
    let mut p = arena(vec![wall("box", Vec2::ZERO, [0.6, 0.6], 0.3)]);
    p.objects[0].shape.center = [1.5, -1.5];
    let w = World::new(&p);
    let os = objects(&p);
    let spaces = motion::Spaces::new();
    let free = spaces.of(&w, &os, Mover::Free);
    assert!(std::rc::Rc::ptr_eq(&free, &spaces.of(&w, &os, Mover::Free)));
    let mut moved = os.clone();
    moved[0].x += 0.01;
    assert!(!std::rc::Rc::ptr_eq(
        &free,
        &spaces.of(&w, &moved, Mover::Free)
    ));
    let carry = |dx: f64| {
        Mover::Carry(Grasp {
            object: 0,
            offset: Vec2::new(dx, 0.0),
        })
    };
    let c = spaces.of(&w, &os, carry(0.3));
    assert!(std::rc::Rc::ptr_eq(&c, &spaces.of(&w, &os, carry(0.3))));
    assert!(!std::rc::Rc::ptr_eq(&c, &spaces.of(&w, &os, carry(0.31))));
    // The carried object is no obstacle of its own carry: wherever it stood, one space.
    assert!(std::rc::Rc::ptr_eq(&c, &spaces.of(&w, &moved, carry(0.3))));

    let (s, g) = (Vec2::new(-1.5, 0.1), Vec2::new(1.5, 0.0));
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let never = Stop::never();
    let exact = MotionConfig::default();
    let lattice = MotionConfig {
        planner: Planner::Lattice,
        ..exact
    };
    // Cut short by a stop that has fired: not kept, so the next query plans.
    let fired = Stop::at(Some(std::time::Instant::now()));
    let cut = motion::plan_in(&free, Mover::Free, s, g, &exact, &fired, &mut rng);
    assert_eq!(cut, Err(motion::MotionFailure::Stopped));
    for cfg in [exact, lattice, exact] {
        let kept = motion::plan_in(&free, Mover::Free, s, g, &cfg, &never, &mut rng);
        let again = motion::plan_in(&free, Mover::Free, s, g, &cfg, &never, &mut rng);
        let fresh = motion::plan_in(
            &motion::Space::of(&w, &os, Mover::Free),
            Mover::Free,
            s,
            g,
            &cfg,
            &never,
            &mut rng,
        );
        let path = kept.clone().expect("a path round the box");
        assert_eq!(kept, again);
        assert_eq!(kept, fresh);
        validate_path(&p, &path, None);
    }
    let by_exact = motion::plan_in(&free, Mover::Free, s, g, &exact, &never, &mut rng);
    let by_lattice = motion::plan_in(&free, Mover::Free, s, g, &lattice, &never, &mut rng);
    assert_ne!(by_exact, by_lattice, "each setting has its own answer");
}

/// A query whose straight segment is free is answered without the roadmap; the answer is the
/// one the roadmap search gives, also for segments that graze an obstacle within the shrink
/// (sharp and rounded walls at random angles, ends drawn near their outlines).
#[test]
fn straight_answers_match_the_roadmap_search() {
    let mut rng = ChaCha8Rng::seed_from_u64(21);
    let (mut straight, mut bent) = (0, 0);
    for scene in 0..12 {
        let walls = (0..5)
            .map(|i| {
                let c = Vec2::new(rng.random_range(-1.4..1.4), rng.random_range(-1.4..1.4));
                let mut w = wall(
                    &format!("w{scene}-{i}"),
                    c,
                    [rng.random_range(0.05..0.8), rng.random_range(0.05..0.8)],
                    rng.random_range(0.0..std::f64::consts::PI),
                );
                if i % 2 == 1 {
                    w.shape.radius = 0.02;
                }
                w
            })
            .collect();
        let mut p = arena(walls);
        p.objects[0].shape.center = [1.8, 1.8];
        let w = World::new(&p);
        let os = objects(&p);
        let space = motion::Space::of(&w, &os, Mover::Free);
        let mut ends = Vec::new();
        while ends.len() < 40 {
            let q = Vec2::new(rng.random_range(-1.9..1.9), rng.random_range(-1.9..1.9));
            // Pulled onto the nearest outline, then a few micrometres out or in.
            let q = match space.nearest(q) {
                Some((_, o)) if rng.random_bool(0.6) => {
                    let on = o.nearest_outline_point(q);
                    let d = q - on;
                    on + d.normalize_or_zero() * rng.random_range(-2e-5..4e-5)
                }
                _ => q,
            };
            if space.is_free(q) {
                ends.push(q);
            }
        }
        let cfg = MotionConfig::default();
        for pair in ends.chunks(2) {
            let (s, g) = (pair[0], pair[1]);
            let answer = motion::plan_in(&space, Mover::Free, s, g, &cfg, &Stop::never(), &mut rng);
            match exact(&space, s, g) {
                ExactOutcome::Found(path) => {
                    assert_eq!(answer.as_ref(), Ok(&path), "{s} to {g}");
                    if path.len() == 2 {
                        straight += 1;
                    } else {
                        bent += 1;
                    }
                }
                ExactOutcome::NoPath => {
                    assert_eq!(answer, Err(motion::MotionFailure::NoPath), "{s} to {g}")
                }
                // The lattice answers those.
                _ => {}
            }
        }
    }
    assert!(
        straight > 20 && bent > 20,
        "{straight} straight, {bent} bent"
    );
}

/// The length of the shortest path on a 16-connected grid of `h` meters over the C-space,
/// every node and edge checked exactly, then shortcut: a valid path, so never shorter than the
/// true shortest.
fn grid_estimate(cs: &CSpace, s: Vec2, g: Vec2, h: f64) -> Option<f64> {
    let [x0, x1, y0, y1] = cs.limits();
    let (nx, ny) = (((x1 - x0) / h) as i64 + 1, ((y1 - y0) / h) as i64 + 1);
    let pos = |i: i64, j: i64| Vec2::new(x0 + i as f64 * h, y0 + j as f64 * h);
    let id = |i: i64, j: i64| (j * nx + i) as usize;
    let snap = |p: Vec2| {
        (
            ((p.x - x0) / h).round() as i64,
            ((p.y - y0) / h).round() as i64,
        )
    };
    let (si, sj) = snap(s);
    let (gi, gj) = snap(g);
    let mut dist = vec![f64::INFINITY; (nx * ny) as usize];
    let mut parent = vec![usize::MAX; (nx * ny) as usize];
    let mut heap = BinaryHeap::new();
    let key = |d: f64| std::cmp::Reverse((d * 1e9) as u64);
    if !(cs.is_free(pos(si, sj)) && cs.segment_free(s, pos(si, sj))) {
        return None;
    }
    dist[id(si, sj)] = 0.0;
    heap.push((key(0.0), si, sj));
    let mut moves = Vec::new();
    for di in -2i64..=2 {
        for dj in -2i64..=2 {
            let primitive = (di, dj) != (0, 0)
                && (di.abs() <= 1 && dj.abs() <= 1
                    || (di.abs() + dj.abs() == 3 && di.abs() != 0 && dj.abs() != 0));
            if primitive {
                moves.push((di, dj));
            }
        }
    }
    while let Some((_, i, j)) = heap.pop() {
        let d = dist[id(i, j)];
        if (i, j) == (gi, gj) {
            break;
        }
        for &(di, dj) in &moves {
            let (a, b) = (i + di, j + dj);
            if a < 0 || b < 0 || a >= nx || b >= ny {
                continue;
            }
            let nd = d + pos(i, j).distance(pos(a, b));
            if nd < dist[id(a, b)] && cs.is_free(pos(a, b)) && cs.segment_free(pos(i, j), pos(a, b))
            {
                dist[id(a, b)] = nd;
                parent[id(a, b)] = id(i, j);
                heap.push((key(nd), a, b));
            }
        }
    }
    if !dist[id(gi, gj)].is_finite() || !cs.segment_free(pos(gi, gj), g) {
        return None;
    }
    let mut path = vec![g];
    let mut k = id(gi, gj);
    while k != usize::MAX {
        path.push(pos(k as i64 % nx, k as i64 / nx));
        k = parent[k];
    }
    path.push(s);
    path.reverse();
    Some(motion::length(&motion::shortcut(cs, &path)))
}

#[test]
fn exact_paths_are_no_longer_than_an_independent_grid_search() {
    let mut rng = ChaCha8Rng::seed_from_u64(14);
    let mut compared = 0;
    for round in 0..3 {
        // Rotated boxes scattered in the arena.
        let walls: Vec<Wall> = (0..6)
            .map(|i| {
                let c = Vec2::new(rng.random_range(-1.2..1.2), rng.random_range(-1.2..1.2));
                let size = [rng.random_range(0.1..0.7), rng.random_range(0.1..0.7)];
                wall(&format!("b{i}"), c, size, rng.random_range(0.0..3.2))
            })
            .collect();
        let mut p = arena(walls);
        p.objects[0].shape.center = [1.7, 1.7];
        let w = World::new(&p);
        let os = objects(&p);
        let cs = CSpace::new(&w, &os, Mover::Free);
        let (s, g) = (Vec2::new(-1.7, -1.7), Vec2::new(1.7, -1.0));
        if !(cs.is_free(s) && cs.is_free(g)) {
            continue;
        }
        let estimate = grid_estimate(&cs, s, g, 0.02);
        match exact(&cs, s, g) {
            ExactOutcome::Found(path) => {
                validate_path(&p, &path, None);
                let len = motion::length(&path);
                let est = estimate.expect("the grid finds a path where one exists");
                assert!(
                    len <= est + (est * 1e-3).max(1e-3),
                    "round {round}: exact {len} m, grid {est} m"
                );
                eprintln!("round {round}: exact {len:.4} m, grid {est:.4} m");
                compared += 1;
            }
            other => assert!(
                estimate.is_none(),
                "round {round}: {other:?} but the grid found one"
            ),
        }
    }
    assert!(compared >= 2, "only {compared} scenes compared");
}

#[test]
fn exact_paths_in_the_benchmark_maze_are_no_longer_than_the_lattice() {
    let Some(p) = common::benchmark("puzzles/p3-maze.g") else {
        return;
    };
    let w = World::new(&p);
    let os = objects(&p);
    let start = Vec2::from(p.agent.start);
    let cs = CSpace::new(&w, &os, Mover::Free);
    for goal in [
        Vec2::new(-1.5, 1.5),
        Vec2::new(1.5, -1.5),
        Vec2::new(0.0, 0.0),
    ] {
        if !cs.is_free(goal) {
            continue;
        }
        let lattice = motion::lattice_path(
            &cs,
            start,
            goal,
            &[Vec2::ZERO],
            &motion::LatticeConfig::default(),
            &Stop::never(),
        );
        let exact = exact(&cs, start, goal);
        match (exact, lattice) {
            (ExactOutcome::Found(e), Some(l)) => {
                validate_path(&p, &e, None);
                assert!(
                    motion::length(&e) <= motion::length(&l) + 1e-9,
                    "{goal}: exact {} m, lattice {} m",
                    motion::length(&e),
                    motion::length(&l)
                );
            }
            (ExactOutcome::NoPath, None) => {}
            (e, l) => panic!("{goal}: exact {e:?}, lattice found {}", l.is_some()),
        }
    }
}

#[test]
fn a_sharp_cube_carried_across_a_sharp_wall_is_not_free() {
    // Sharp against sharp: a C-obstacle of radius 0, where the segment's unsigned distance is 0
    // whether it grazes the obstacle or crosses it.
    let mut p = arena(vec![wall("thin", Vec2::ZERO, [1.0, 0.1], 0.0)]);
    p.objects[0].shape.radius = 0.0;
    p.objects[0].shape.center = [-0.45, -0.5];
    let w = World::new(&p);
    let os = objects(&p);
    let g = Grasp {
        object: 0,
        offset: Vec2::new(0.35, 0.0),
    };
    let cs = CSpace::new(&w, &os, Mover::Carry(g));
    // The agent passes west of the wall's tip; the cube, held east of it, through the tip.
    let (a, b) = (Vec2::new(-0.8, -0.5), Vec2::new(-0.8, 0.5));
    assert!(cs.is_free(a) && cs.is_free(b));
    assert!(!cs.is_free(Vec2::new(-0.8, 0.0)));
    assert!(!cs.segment_free(a, b));
    for planner in [Planner::Exact, Planner::Lattice] {
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let cfg = MotionConfig {
            planner,
            ..MotionConfig::default()
        };
        let path = motion::plan(
            &w,
            &os,
            Mover::Carry(g),
            a,
            b,
            &cfg,
            &Stop::never(),
            &mut rng,
        )
        .expect("around the wall");
        let mut moved = p.clone();
        moved.objects[0].shape.center = (a + g.offset).to_array();
        validate_path(&moved, &path, Some(g.offset));
    }
}

#[test]
fn own_puzzles_drawn_off_the_grid_are_solved_with_valid_plans() {
    use std::time::{Duration, Instant};
    use subgoal::plan::validate;
    use subgoal::search::{ForwardSearch, Preset, Status};
    for name in [
        "corridor-17",
        "corridor-30",
        "l-corridor-offgrid",
        "pocket-23",
        "boxed-in",
        "boxed-in-tight",
        "boxed-in-tight-35",
        "plate-pocket",
        "plate-pocket-20",
        "pocket-window-23",
        "walled-goal-rotated",
    ] {
        let p = puzzle::load(&common::own(name)).expect("loads").puzzle;
        for seed in 0..3 {
            let mut s = ForwardSearch::new(p.clone(), Preset::RndFpr.config(), seed);
            let deadline = Instant::now() + Duration::from_secs(30);
            match s.run(Some(deadline), |_| {}).clone() {
                Status::Solved(plan) => {
                    validate(&p, &plan).unwrap_or_else(|e| panic!("{name} seed {seed}: {e}"));
                }
                other => panic!("{name} seed {seed}: {other:?}"),
            }
        }
    }
}

/// Three plates block a turned dead-end hall, each beside a pocket that it fits with 1 cm to
/// spare: only nudges of obstacles along their own axes find those places (random places in a
/// 1 cm window are all but never drawn). Every plan is valid and pushes the first two plates at
/// least 4 cm along their axes, within the window (no other place of theirs lets the agent by;
/// the third may also leave by the hall's mouth), and nudges that made no way were dropped.
#[test]
fn plates_are_nudged_into_their_pockets() {
    use std::time::{Duration, Instant};
    use subgoal::plan::validate;
    use subgoal::search::{ForwardSearch, Preset, SearchEvent, Status};
    let p = puzzle::load(&common::own("plates-pockets-12"))
        .expect("loads")
        .puzzle;
    for seed in 0..3 {
        let mut s = ForwardSearch::new(p.clone(), Preset::RndFpr.config(), seed);
        let mut no_way = 0;
        let deadline = Instant::now() + Duration::from_secs(60);
        let plan = match s
            .run(Some(deadline), |e| {
                no_way += usize::from(matches!(e, SearchEvent::NoWay { .. }));
            })
            .clone()
        {
            Status::Solved(plan) => plan,
            other => panic!("seed {seed}: {other:?}"),
        };
        validate(&p, &plan).unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        assert!(no_way > 0, "seed {seed}: no nudge was dropped");
        for o in p
            .objects
            .iter()
            .filter(|o| ["plate_1", "plate_2"].contains(&o.name.as_str()))
        {
            // The plate's last place: where its last carry ends, plus the grasp.
            let end = plan
                .segments
                .iter()
                .rev()
                .find_map(|seg| match seg {
                    Segment::Carry {
                        object,
                        grasp,
                        path,
                    } if *object == o.name => {
                        let a = path.last().unwrap();
                        Some(Vec2::new(a[0] + grasp[0], a[1] + grasp[1]))
                    }
                    _ => None,
                })
                .unwrap_or_else(|| panic!("seed {seed}: {} never moved", o.name));
            let d = end - Vec2::from(o.shape.center);
            let (sn, cs) = o.shape.angle.sin_cos();
            let (along, across) = (cs * d.x + sn * d.y, -sn * d.x + cs * d.y);
            assert!(
                along.abs() >= 0.04,
                "seed {seed}: {} moved {along} along",
                o.name
            );
            assert!(
                across.abs() <= 0.005,
                "seed {seed}: {} moved {across} across",
                o.name
            );
        }
    }
}
