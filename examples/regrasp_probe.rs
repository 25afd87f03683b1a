//! A diagnostic: breadth-first search over small regrasps of the goal object, to tell whether a
//! scene is solvable from a configuration when the forward search does not find a plan.
//!
//! From the start configuration it tries, for every configuration reached, every move of the
//! goal object by up to 10 cm (a 7 x 7 grid of offsets) inside the given bounds, and from each
//! the original problem. It prints the chain of configurations that reaches the goal.
//!
//! `cargo run --release --example regrasp_probe -- SCENE CUBE_X CUBE_Y AGENT_X AGENT_Y X0 X1 Y0 Y1`
//! e.g. for the Maze, with the cube pulled into the corridor:
//! `cargo run --release --example regrasp_probe -- ../shared/benchmarks/puzzles/p3-maze.g -0.6 0.75 -1.0 0.75 -1.95 -0.05 0.5 1.95`

use std::collections::{HashSet, VecDeque};
use std::time::Instant;

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use subgoal::geometry::Vec2;
use subgoal::keyframes::Place;
use subgoal::puzzle;
use subgoal::state::State;
use subgoal::subproblem::{SubSolveConfig, SubStats, Subgoal, sub_solve};
use subgoal::task::Task;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 10 {
        eprintln!("usage: regrasp_probe SCENE CUBE_X CUBE_Y AGENT_X AGENT_Y X0 X1 Y0 Y1");
        std::process::exit(2);
    }
    let num = |i: usize| {
        args[i]
            .parse::<f64>()
            .unwrap_or_else(|_| panic!("argument {i} is not a number"))
    };
    let p = puzzle::load(args[1].as_ref())
        .unwrap_or_else(|e| panic!("{e}"))
        .puzzle;
    let gi = p.goal_object().expect("a goal object");
    let w = Task::new(p.clone());
    let (x0, x1, y0, y1) = (num(6), num(7), num(8), num(9));
    let cfg = SubSolveConfig {
        keyframe_attempts: 24,
        max_grasps: 8,
        ..SubSolveConfig::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let mut start = State::start(&p);
    start.objects[gi] = Vec2::new(num(2), num(3));
    start.agent = Vec2::new(num(4), num(5));
    let key = |x: &State| {
        let c = x.objects[gi];
        (
            (c.x / 0.025).round() as i64,
            (c.y / 0.025).round() as i64,
            (x.agent.x / 0.1).round() as i64,
            (x.agent.y / 0.1).round() as i64,
        )
    };
    let mut all: Vec<(State, usize)> = vec![(start.clone(), usize::MAX)];
    let mut seen = HashSet::from([key(&start)]);
    let mut queue = VecDeque::from([0usize]);
    let offsets = [-0.1, -0.05, -0.025, 0.0, 0.025, 0.05, 0.1];
    let t = Instant::now();
    while let Some(me) = queue.pop_front() {
        let x = all[me].0.clone();
        let mut stats = SubStats::default();
        let g = Subgoal {
            object: gi,
            place: Place::InRegion(p.goal),
            grasp: None,
        };
        if sub_solve(
            &w,
            &x,
            g,
            &cfg,
            &subgoal::stop::Stop::never(),
            &mut rng,
            &mut stats,
        )
        .is_ok()
        {
            println!(
                "goal reached after {} configurations, {:.1} s; the chain, last first:",
                seen.len(),
                t.elapsed().as_secs_f64()
            );
            let mut k = me;
            while k != usize::MAX {
                let (s, parent) = &all[k];
                println!(
                    "  object ({:.3}, {:.3}), agent ({:.3}, {:.3})",
                    s.objects[gi].x, s.objects[gi].y, s.agent.x, s.agent.y
                );
                k = *parent;
            }
            return;
        }
        let c = x.objects[gi];
        for &dx in &offsets {
            for &dy in &offsets {
                let z = c + Vec2::new(dx, dy);
                if z.x < x0 || z.x > x1 || z.y < y0 || z.y > y1 {
                    continue;
                }
                if let Ok((_, next)) = sub_solve(
                    &w,
                    &x,
                    Subgoal {
                        object: gi,
                        place: Place::At(z),
                        grasp: None,
                    },
                    &cfg,
                    &subgoal::stop::Stop::never(),
                    &mut rng,
                    &mut stats,
                ) && seen.insert(key(&next))
                {
                    all.push((next, me));
                    queue.push_back(all.len() - 1);
                }
            }
        }
    }
    println!(
        "no chain within the bounds: {} configurations, {:.1} s",
        seen.len(),
        t.elapsed().as_secs_f64()
    );
}
