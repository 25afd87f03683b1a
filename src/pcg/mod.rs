//! Procedural maze-style puzzles like the paper's PCG scenes: a `SIDE` x `SIDE` grid of 0.4 m
//! cells filling a 4 x 4 m walled arena, static blocks on some cells, the goal object and one or
//! more obstacle objects, the agent and a goal region, each on a cell center.
//!
//! A scene is kept only when it is solvable in principle, decided at the grid level
//! ([`grid::solve`]): an exact search over configurations of whole cells, whose plans are plans
//! of the continuous puzzle too. Each scene is labelled occluded or not ([`goal_occluded`]).
//! Scene `index` of seed `seed` depends on nothing else, so any subset can be regenerated.

pub mod grid;
mod occlusion;

pub use occlusion::goal_occluded;

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::puzzle::{
    Agent, GOAL_OBJECT_COLOR, GoalRegion, Object, Puzzle, RoundedBox, WALL_COLOR, Wall,
};
use grid::{Cell, Grid, SIDE, Verdict};

/// Edge of a grid cell, meters.
pub const CELL: f64 = 0.4;
/// Agent disk radius, meters (the paper's scenes: a disk as wide as a cell).
pub const AGENT_RADIUS: f64 = 0.2;
/// Edge of the goal object and of the obstacles, meters.
pub const OBJECT_SIZE: f64 = 0.2;
/// Edge of the square goal region, meters.
pub const GOAL_SIZE: f64 = 0.35;
/// Colour of obstacle objects.
pub const OBSTACLE_COLOR: [f64; 3] = [1.0, 0.0, 1.0];
/// Grid-level configurations the solvability check may explore before it gives up on a scene.
pub const GRID_BUDGET: usize = 30_000;
/// Layouts drawn for one scene before [`generate`] reports failure.
pub const MAX_ATTEMPTS: usize = 2_000;

/// Parameters of the generator.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GenConfig {
    /// Number of obstacle objects besides the goal object, 1 to 8.
    pub obstacles: usize,
    /// Fewest and most static blocks.
    pub blocks: (usize, usize),
    /// Share of scenes whose obstacle is placed to occlude the goal object (the paper's set has
    /// 122 occluded of 360).
    pub occluded_share: f64,
    /// Fewest grid-level carry steps a kept scene needs.
    pub min_carry_steps: usize,
    /// Where the obstacles go.
    pub placement: Placement,
}

/// Where a generator puts the obstacle objects.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Placement {
    /// Anywhere free in the agent's part of the maze (the first one occluding the goal object
    /// in [`GenConfig::occluded_share`] of the scenes).
    Random,
    /// On the route the puzzle would take without obstacles: the agent's shortest walk to the
    /// goal object and the goal object's shortest way to the goal region, so that each
    /// obstacle is in the way.
    Route,
}

impl Default for GenConfig {
    fn default() -> Self {
        Self {
            obstacles: 1,
            blocks: (12, 32),
            occluded_share: 1.0 / 3.0,
            min_carry_steps: 2,
            placement: Placement::Random,
        }
    }
}

/// A generated scene and what the generator knows about it.
#[derive(Debug, Clone, PartialEq)]
pub struct Generated {
    pub puzzle: Puzzle,
    /// [`goal_occluded`] of the puzzle.
    pub occluded: bool,
    /// Static blocks.
    pub blocks: usize,
    /// Fewest carry steps of a grid-level plan.
    pub carry_steps: usize,
    /// Layouts drawn until this one was kept.
    pub attempts: usize,
}

/// Why no scene came out.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GenError {
    #[error("obstacles must be 1 to 8, got {0}")]
    Obstacles(usize),
    #[error("blocks must be a range within 0..={max}, got {0}..={1}", max = SIDE * SIDE / 2)]
    Blocks(usize, usize),
    #[error("no solvable layout for scene {index} of seed {seed} in {MAX_ATTEMPTS} attempts")]
    NoLayout { seed: u64, index: u64 },
}

/// The RNG of scene `index` of seed `seed`.
fn scene_rng(seed: u64, index: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(crate::seed::mix(
        seed ^ index.wrapping_mul(0x9E37_79B9_7F4A_7C15),
    ))
}

/// Center of a cell in world coordinates, meters.
pub fn cell_center(c: Cell) -> [f64; 2] {
    let (x, y) = grid::coords(c);
    let half = SIDE as f64 * CELL / 2.0;
    // Rounded to the micrometer so that files show 0.2, not 0.20000000000000018.
    let at = |i: i32| ((-half + CELL * (i as f64 + 0.5)) * 1e6).round() / 1e6;
    [at(x), at(y)]
}

/// Static blocks laid as short straight runs, as in maze-like levels.
fn lay_blocks(rng: &mut ChaCha8Rng, count: usize) -> Grid {
    let mut g = Grid::empty();
    let mut laid = 0;
    while laid < count {
        let start = rng.random_range(0..(SIDE * SIDE)) as Cell;
        let (dx, dy) = [(1, 0), (0, 1)][rng.random_range(0..2)];
        let len = rng.random_range(1..=4);
        let (x, y) = grid::coords(start);
        for k in 0..len {
            if laid >= count {
                break;
            }
            if let Some(c) = grid::cell(x + dx * k, y + dy * k)
                && !g.blocked[c as usize]
            {
                g.blocked[c as usize] = true;
                laid += 1;
            }
        }
    }
    g
}

/// The puzzle of a layout.
fn build(
    name: &str,
    grid: &Grid,
    agent: Cell,
    goal_object: Cell,
    obstacles: &[Cell],
    goal: Cell,
) -> Puzzle {
    let half = SIDE as f64 * CELL / 2.0;
    let t = 0.1;
    let span = 2.0 * half + 2.0 * t;
    let mut walls = vec![
        ("arena_south", [0.0, -half - t / 2.0], [span, t]),
        ("arena_east", [half + t / 2.0, 0.0], [t, span]),
        ("arena_north", [0.0, half + t / 2.0], [span, t]),
        ("arena_west", [-half - t / 2.0, 0.0], [t, span]),
    ]
    .into_iter()
    .map(|(n, c, s)| Wall {
        name: n.into(),
        shape: RoundedBox::axis_aligned(c, s, 0.02),
        color: WALL_COLOR,
    })
    .collect::<Vec<_>>();
    for c in 0..(SIDE * SIDE) as Cell {
        if grid.blocked[c as usize] {
            let (x, y) = grid::coords(c);
            walls.push(Wall {
                name: format!("block_{}_{}", x + 1, y + 1),
                shape: RoundedBox::axis_aligned(cell_center(c), [CELL, CELL], 0.01),
                color: WALL_COLOR,
            });
        }
    }
    let object = |name: String, c: Cell, goal: bool| Object {
        name,
        shape: RoundedBox::axis_aligned(cell_center(c), [OBJECT_SIZE, OBJECT_SIZE], 0.02),
        color: if goal {
            GOAL_OBJECT_COLOR
        } else {
            OBSTACLE_COLOR
        },
        goal,
    };
    let mut objects = vec![object("obj".into(), goal_object, true)];
    for (i, &c) in obstacles.iter().enumerate() {
        objects.push(object(format!("obj{}", i + 1), c, false));
    }
    Puzzle {
        name: name.into(),
        description: String::new(),
        agent: Agent {
            radius: AGENT_RADIUS,
            start: cell_center(agent),
            limits: [-half, half, -half, half],
        },
        goal: GoalRegion {
            center: cell_center(goal),
            size: [GOAL_SIZE, GOAL_SIZE],
            angle: 0.0,
        },
        walls,
        objects,
        hum_subgoals: Vec::new(),
    }
}

/// Generates scene `index` of seed `seed`, named `name`. Deterministic in (`seed`, `index`,
/// `cfg`). The puzzle passes [`Puzzle::validate`].
pub fn generate(seed: u64, index: u64, name: &str, cfg: &GenConfig) -> Result<Generated, GenError> {
    if !(1..=8).contains(&cfg.obstacles) {
        return Err(GenError::Obstacles(cfg.obstacles));
    }
    let (lo, hi) = cfg.blocks;
    if lo > hi || hi > SIDE * SIDE / 2 {
        return Err(GenError::Blocks(lo, hi));
    }
    let mut rng = scene_rng(seed, index);
    for attempt in 1..=MAX_ATTEMPTS {
        let blocks = rng.random_range(lo..=hi);
        let g = lay_blocks(&mut rng, blocks);
        let free: Vec<Cell> = (0..(SIDE * SIDE) as Cell)
            .filter(|&c| !g.blocked[c as usize])
            .collect();
        let agent = free[rng.random_range(0..free.len())];
        // Everything goes into the agent's part of the maze.
        let region = g.region(agent, &[]);
        let mut cells: Vec<Cell> = free
            .iter()
            .copied()
            .filter(|&c| c != agent && region[c as usize])
            .collect();
        if cells.len() < cfg.obstacles + 4 {
            continue;
        }
        cells.shuffle(&mut rng);
        let goal_object = cells[0];
        let goal = cells[1];
        let want_occluded = rng.random_bool(cfg.occluded_share.clamp(0.0, 1.0));
        let rest = &cells[2..];
        let obstacles = match cfg.placement {
            Placement::Random => {
                // The first obstacle: one whose label is the wanted one, where there is such
                // a cell.
                let first = rest
                    .iter()
                    .copied()
                    .find(|&c| {
                        let p = build(name, &g, agent, goal_object, &[c], goal);
                        goal_occluded(&p) == want_occluded
                    })
                    .unwrap_or(rest[0]);
                let mut obstacles = vec![first];
                obstacles.extend(
                    rest.iter()
                        .copied()
                        .filter(|&c| c != first)
                        .take(cfg.obstacles - 1),
                );
                obstacles
            }
            Placement::Route => {
                let walk = g.path(agent, goal_object, &[]);
                let carry = g.path(goal_object, goal, &[]);
                let mut route: Vec<Cell> = walk
                    .into_iter()
                    .chain(carry)
                    .filter(|&c| c != agent && c != goal_object && c != goal)
                    .collect();
                route.sort_unstable();
                route.dedup();
                if route.len() < cfg.obstacles {
                    continue;
                }
                route.shuffle(&mut rng);
                route.truncate(cfg.obstacles);
                route
            }
        };
        // With one obstacle the state space is small and the search exact; with more, a
        // greedier search finds plans within the budget.
        let weight = if cfg.obstacles == 1 { 1 } else { 3 };
        let verdict = grid::solve(
            &g,
            agent,
            goal_object,
            &obstacles,
            goal,
            weight,
            GRID_BUDGET,
        );
        let carry_steps = match verdict {
            Verdict::Solvable { carry_steps } if carry_steps >= cfg.min_carry_steps => carry_steps,
            _ => continue,
        };
        let mut puzzle = build(name, &g, agent, goal_object, &obstacles, goal);
        if puzzle.validate().is_err() {
            continue;
        }
        let occluded = goal_occluded(&puzzle);
        puzzle.description = format!(
            "Generated by subgoal gen (seed {seed}, scene {index}): {blocks} blocks, {} obstacle \
             object(s), goal object {}; a grid-level plan needs {carry_steps} carry steps.",
            cfg.obstacles,
            if occluded { "occluded" } else { "in sight" }
        );
        return Ok(Generated {
            puzzle,
            occluded,
            blocks,
            carry_steps,
            attempts: attempt,
        });
    }
    Err(GenError::NoLayout { seed, index })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_and_index_give_the_same_scene() {
        let cfg = GenConfig::default();
        let a = generate(7, 3, "s", &cfg).unwrap();
        let b = generate(7, 3, "s", &cfg).unwrap();
        assert_eq!(a, b);
        let c = generate(7, 4, "s", &cfg).unwrap();
        assert_ne!(a.puzzle, c.puzzle);
    }

    #[test]
    fn scenes_are_valid_and_labelled() {
        let cfg = GenConfig::default();
        let mut occluded = 0;
        for i in 0..30 {
            let g = generate(1, i, "s", &cfg).unwrap();
            g.puzzle.validate().unwrap();
            assert_eq!(g.occluded, goal_occluded(&g.puzzle));
            assert_eq!(g.puzzle.objects.len(), 2);
            assert!(g.carry_steps >= cfg.min_carry_steps);
            occluded += usize::from(g.occluded);
        }
        assert!((3..=20).contains(&occluded), "{occluded} of 30 occluded");
    }

    #[test]
    fn more_obstacles_on_request() {
        let cfg = GenConfig {
            obstacles: 5,
            ..GenConfig::default()
        };
        let g = generate(2, 0, "s", &cfg).unwrap();
        assert_eq!(g.puzzle.objects.len(), 6);
        let route = GenConfig {
            placement: Placement::Route,
            ..cfg
        };
        for i in 0..5 {
            let r = generate(2, i, "s", &route).unwrap();
            r.puzzle.validate().unwrap();
            assert_eq!(r.puzzle.objects.len(), 6);
        }
        assert!(matches!(
            generate(
                2,
                0,
                "s",
                &GenConfig {
                    obstacles: 9,
                    ..cfg
                }
            ),
            Err(GenError::Obstacles(9))
        ));
    }
}
