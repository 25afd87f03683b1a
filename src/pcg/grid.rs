//! The grid level of a generated puzzle, and the check that it is solvable in principle.
//!
//! The arena is a `SIDE` x `SIDE` grid of cells. A cell is blocked (a static block) or free. At
//! the grid level the agent fills one cell and each object sits in one cell. The agent walks
//! between 4-adjacent free cells that hold no object; standing next to an object it may carry it:
//! both step together by one cell in any of the four directions, when both target cells are
//! free of blocks and of other objects. That is a pick-place of the continuous puzzle, because a
//! carried object touching the agent lies inside the union of the two cells, so every grid-level
//! plan is a plan of the continuous puzzle (the converse does not hold: the continuous agent can
//! also grasp off-center and place objects between cells).

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashSet};

/// Cells per side of the grid.
pub const SIDE: usize = 10;

/// A cell index, `column + SIDE * row`, with column and row in `0..SIDE`.
pub type Cell = u8;

const DIRS: [(i32, i32); 4] = [(1, 0), (-1, 0), (0, 1), (0, -1)];

/// The static part of the grid: which cells hold a block.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Grid {
    pub blocked: [bool; SIDE * SIDE],
}

/// Column and row of a cell.
pub fn coords(c: Cell) -> (i32, i32) {
    ((c as usize % SIDE) as i32, (c as usize / SIDE) as i32)
}

/// The cell at column `x`, row `y`, if it is on the grid.
pub fn cell(x: i32, y: i32) -> Option<Cell> {
    let side = SIDE as i32;
    ((0..side).contains(&x) && (0..side).contains(&y)).then(|| (x + side * y) as Cell)
}

fn step(c: Cell, d: (i32, i32)) -> Option<Cell> {
    let (x, y) = coords(c);
    cell(x + d.0, y + d.1)
}

fn manhattan(a: Cell, b: Cell) -> usize {
    let (ax, ay) = coords(a);
    let (bx, by) = coords(b);
    ((ax - bx).abs() + (ay - by).abs()) as usize
}

impl Grid {
    /// A grid without blocks.
    pub fn empty() -> Self {
        Self {
            blocked: [false; SIDE * SIDE],
        }
    }

    /// The cells reachable from `from` by 4-adjacent steps through cells that are neither
    /// blocked nor in `occupied`, `from` included; as a membership table.
    pub fn region(&self, from: Cell, occupied: &[Cell]) -> [bool; SIDE * SIDE] {
        let mut seen = [false; SIDE * SIDE];
        let mut stack = vec![from];
        seen[from as usize] = true;
        while let Some(c) = stack.pop() {
            for d in DIRS {
                if let Some(n) = step(c, d)
                    && !seen[n as usize]
                    && !self.blocked[n as usize]
                    && !occupied.contains(&n)
                {
                    seen[n as usize] = true;
                    stack.push(n);
                }
            }
        }
        seen
    }
}

impl Grid {
    /// A shortest 4-adjacent path from `from` to `to` through free cells not in `occupied`
    /// (`to` itself may be occupied), both ends included; empty when there is none.
    pub fn path(&self, from: Cell, to: Cell, occupied: &[Cell]) -> Vec<Cell> {
        let mut prev = [u8::MAX; SIDE * SIDE];
        let mut seen = [false; SIDE * SIDE];
        let mut queue = std::collections::VecDeque::from([from]);
        seen[from as usize] = true;
        while let Some(c) = queue.pop_front() {
            if c == to {
                let mut out = vec![c];
                let mut at = c;
                while at != from {
                    at = prev[at as usize];
                    out.push(at);
                }
                out.reverse();
                return out;
            }
            for d in DIRS {
                if let Some(n) = step(c, d)
                    && !seen[n as usize]
                    && (n == to || (!self.blocked[n as usize] && !occupied.contains(&n)))
                {
                    seen[n as usize] = true;
                    prev[n as usize] = c;
                    queue.push_back(n);
                }
            }
        }
        Vec::new()
    }
}

/// What the grid-level search found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Solvable, with the carry steps of the plan found (one step moves one object by one
    /// cell); the fewest when the search's weight is 1.
    Solvable { carry_steps: usize },
    /// No grid-level plan exists.
    Unsolvable,
    /// The search met its state budget first.
    Undecided,
}

/// A grid-level configuration: the agent's region (by its smallest cell), the goal object's
/// cell and the obstacles' cells, sorted (obstacles are interchangeable).
type Key = Vec<Cell>;

fn key(region: &[bool; SIDE * SIDE], objects: &[Cell]) -> Key {
    let first = region.iter().position(|&r| r).unwrap_or(0) as Cell;
    let mut obs = objects[1..].to_vec();
    obs.sort_unstable();
    let mut k = vec![first, objects[0]];
    k.extend(obs);
    k
}

/// A* over grid-level configurations, by carry steps, with the goal object's Manhattan
/// distance to `goal` as the heuristic, multiplied by `weight` (1: admissible, so the plan has
/// the fewest carry steps; more: greedier, faster to find a plan). Explores at most `max_states`
/// configurations.
pub fn solve(
    grid: &Grid,
    agent: Cell,
    goal_object: Cell,
    obstacles: &[Cell],
    goal: Cell,
    weight: usize,
    max_states: usize,
) -> Verdict {
    // A queue entry: f, g, and the configuration with an agent cell inside its region.
    let mut open: BinaryHeap<Reverse<(usize, usize, Vec<Cell>)>> = BinaryHeap::new();
    let mut closed: HashSet<Key> = HashSet::new();
    let mut start = vec![agent, goal_object];
    start.extend_from_slice(obstacles);
    open.push(Reverse((weight * manhattan(goal_object, goal), 0, start)));
    while let Some(Reverse((_, g, s))) = open.pop() {
        let (a, objects) = (s[0], &s[1..]);
        if objects[0] == goal {
            return Verdict::Solvable { carry_steps: g };
        }
        let region = grid.region(a, objects);
        if !closed.insert(key(&region, objects)) {
            continue;
        }
        if closed.len() > max_states {
            return Verdict::Undecided;
        }
        for (j, &o) in objects.iter().enumerate() {
            let others: Vec<Cell> = objects
                .iter()
                .enumerate()
                .filter(|&(i, _)| i != j)
                .map(|(_, &c)| c)
                .collect();
            let open_cell = |c: Cell| !grid.blocked[c as usize] && !others.contains(&c);
            for side in DIRS {
                // The agent stands on the side of the object opposite to `side`.
                let Some(at) = step(o, (-side.0, -side.1)) else {
                    continue;
                };
                if !region[at as usize] {
                    continue;
                }
                for e in DIRS {
                    let (Some(a2), Some(o2)) = (step(at, e), step(o, e)) else {
                        continue;
                    };
                    if !open_cell(a2) || !open_cell(o2) {
                        continue;
                    }
                    let mut next = Vec::with_capacity(s.len());
                    next.push(a2);
                    next.extend(
                        objects
                            .iter()
                            .enumerate()
                            .map(|(i, &c)| if i == j { o2 } else { c }),
                    );
                    // Duplicates are dropped when popped: one flood fill per expansion rather
                    // than one per successor.
                    let h = manhattan(next[1], goal);
                    open.push(Reverse((g + 1 + weight * h, g + 1, next)));
                }
            }
        }
    }
    Verdict::Unsolvable
}

#[cfg(test)]
mod tests {
    use super::*;

    fn c(x: i32, y: i32) -> Cell {
        cell(x, y).unwrap()
    }

    #[test]
    fn shortest_paths_go_around_blocks() {
        let mut g = Grid::empty();
        for y in 0..9 {
            g.blocked[c(1, y) as usize] = true;
        }
        let p = g.path(c(0, 0), c(2, 0), &[]);
        assert_eq!(
            p.len(),
            2 * 9 + 3,
            "up the first column, over and down: {p:?}"
        );
        assert_eq!((p[0], p[p.len() - 1]), (c(0, 0), c(2, 0)));
        g.blocked[c(1, 9) as usize] = true;
        assert!(g.path(c(0, 0), c(2, 0), &[]).is_empty());
    }

    #[test]
    fn open_grid_needs_the_manhattan_distance() {
        let g = Grid::empty();
        let v = solve(&g, c(0, 0), c(2, 2), &[c(9, 9)], c(5, 2), 1, 100_000);
        assert_eq!(v, Verdict::Solvable { carry_steps: 3 });
    }

    #[test]
    fn a_corner_object_is_pulled_out_from_its_only_open_side() {
        // The goal object in the corner (0, 0), blocks at (1, 0) and (1, 1): the agent can
        // only stand above it, at (0, 1), and carry it up the first column.
        let mut g = Grid::empty();
        g.blocked[c(1, 0) as usize] = true;
        g.blocked[c(1, 1) as usize] = true;
        let v = solve(&g, c(5, 5), c(0, 0), &[c(9, 9)], c(0, 5), 1, 100_000);
        assert_eq!(v, Verdict::Solvable { carry_steps: 5 });
        // Walled in completely: unsolvable.
        g.blocked[c(0, 1) as usize] = true;
        let v = solve(&g, c(5, 5), c(0, 0), &[c(9, 9)], c(0, 5), 1, 100_000);
        assert_eq!(v, Verdict::Unsolvable);
    }

    #[test]
    fn an_obstacle_in_a_corridor_needs_a_two_cell_bay() {
        // A one-cell corridor along row 0 from the agent to the goal object, an obstacle in it
        // at (4, 0) and a bay of two cells, (3, 1) and (4, 1), above it: the agent lifts the
        // obstacle into the bay (both step up together) and walks on below it.
        let mut g = Grid::empty();
        for x in 0..SIDE as i32 {
            for y in 1..SIDE as i32 {
                if !(y == 1 && (x == 3 || x == 4)) {
                    g.blocked[c(x, y) as usize] = true;
                }
            }
        }
        let with_bay = solve(&g, c(0, 0), c(7, 0), &[c(4, 0)], c(9, 0), 1, 1_000_000);
        assert!(matches!(with_bay, Verdict::Solvable { .. }), "{with_bay:?}");
        // A one-cell bay is not enough: the agent cannot step up beside the obstacle.
        g.blocked[c(3, 1) as usize] = true;
        let one_cell = solve(&g, c(0, 0), c(7, 0), &[c(4, 0)], c(9, 0), 1, 1_000_000);
        assert_eq!(one_cell, Verdict::Unsolvable);
    }
}
