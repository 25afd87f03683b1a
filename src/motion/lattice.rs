//! A* on lattices aligned with the scene: the default motion planner.
//!
//! Puzzle scenes are built on a grid (walls and blocks at multiples of 5 cm), so their narrowest
//! passages, exactly as wide as the agent, are lines of C-space that a lattice of the same step
//! and origin contains. Several lattices are searched together: one aligned with the world, and
//! one shifted so that a carried object's center lies on lattice points (the passages of the
//! object). Every node and edge is checked exactly against the C-obstacles, lazily, and the
//! path is then shortcut.

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use rustc_hash::FxHashMap;

use super::cspace::{CSpace, PLAN_MARGIN};
use super::shortcut::shortcut;
use crate::geometry::Vec2;
use crate::stop::{Poll, Stop};

/// Offsets of the 8 neighbours of a grid cell.
pub const NEIGHBOURS_8: [(i32, i32); 8] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
];

/// Settings of the lattice planner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LatticeConfig {
    /// Lattice step, meters.
    pub step: f64,
    /// Node expansions before giving up.
    pub max_expansions: usize,
}

impl Default for LatticeConfig {
    fn default() -> Self {
        Self {
            step: 0.05,
            max_expansions: 400_000,
        }
    }
}

/// A node: lattice `k`, index (i, j); or the start / goal themselves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Node {
    Start,
    Goal,
    Grid(u8, i32, i32),
}

#[derive(PartialEq)]
struct Open {
    f: f64,
    g: f64,
    node: Node,
    /// The node it is reached from; the edge is checked lazily, when this entry is popped.
    parent: Option<Node>,
}

impl Eq for Open {}

impl Ord for Open {
    fn cmp(&self, other: &Self) -> Ordering {
        // Smallest f first; among equal f, largest g (deeper) first.
        other.f.total_cmp(&self.f).then(self.g.total_cmp(&other.g))
    }
}

impl PartialOrd for Open {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

struct Search<'a> {
    cs: &'a CSpace,
    origins: Vec<Vec2>,
    h: f64,
    start: Vec2,
    goal: Vec2,
    /// Node -> clearance (meters), or NaN when outside the limits.
    clearance: FxHashMap<(u8, i32, i32), f64>,
    /// Polled once per expansion or flood step.
    poll: Poll<'a>,
}

impl Search<'_> {
    fn pos(&self, n: Node) -> Vec2 {
        match n {
            Node::Start => self.start,
            Node::Goal => self.goal,
            Node::Grid(k, i, j) => {
                self.origins[k as usize] + Vec2::new(i as f64, j as f64) * self.h
            }
        }
    }

    fn node_clearance(&mut self, k: u8, i: i32, j: i32) -> f64 {
        if let Some(c) = self.clearance.get(&(k, i, j)) {
            return *c;
        }
        let p = self.pos(Node::Grid(k, i, j));
        let c = if self.cs.within_limits(p) {
            self.cs.clearance(p).0
        } else {
            f64::NAN
        };
        self.clearance.insert((k, i, j), c);
        c
    }

    fn free_node(&mut self, k: u8, i: i32, j: i32) -> bool {
        self.node_clearance(k, i, j) >= -PLAN_MARGIN
    }

    /// Lattice nodes of every lattice within `cells` steps of `p`.
    fn near(&self, p: Vec2, cells: i32) -> Vec<(u8, i32, i32)> {
        let mut out = Vec::new();
        for (k, o) in self.origins.iter().enumerate() {
            let ci = ((p.x - o.x) / self.h).round() as i32;
            let cj = ((p.y - o.y) / self.h).round() as i32;
            for i in ci - cells..=ci + cells {
                for j in cj - cells..=cj + cells {
                    out.push((k as u8, i, j));
                }
            }
        }
        out
    }

    /// The lattice neighbours of a node: 8-connected in its own lattice, and the corners of the
    /// cell around it in every other lattice.
    fn neighbours(&self, k: u8, i: i32, j: i32) -> Vec<(u8, i32, i32)> {
        let here = self.pos(Node::Grid(k, i, j));
        let mut out = Vec::with_capacity(8 + 4 * self.origins.len());
        for (di, dj) in NEIGHBOURS_8 {
            out.push((k, i + di, j + dj));
        }
        for (k2, o) in self.origins.iter().enumerate() {
            if k2 as u8 == k {
                continue;
            }
            let fi = ((here.x - o.x) / self.h).floor() as i32;
            let fj = ((here.y - o.y) / self.h).floor() as i32;
            for (di, dj) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                out.push((k2 as u8, fi + di, fj + dj));
            }
        }
        out
    }

    /// Whether the edge between two free lattice nodes `a` (with clearance `ca`) and `b` is free.
    fn edge_free(&self, a: Vec2, ca: f64, b: Vec2) -> bool {
        // The clearance is 1-Lipschitz: an edge shorter than it is free without a check.
        (a - b).length() + PLAN_MARGIN <= ca || self.cs.segment_free(a, b)
    }
}

/// Lattice nodes the goal-side flood may visit before the forward search takes over.
const GOAL_POCKET: usize = 3000;

/// Whether the goal lies in a pocket of the free space that the start is not in: a flood from
/// the goal's lattice nodes that runs out of nodes within `budget` without meeting the start.
/// Such failures, common when a goal is walled in, then cost a small flood instead of a search
/// of the whole free space around the start.
fn goal_enclosed(
    s: &mut Search<'_>,
    to_goal: &FxHashMap<(u8, i32, i32), f64>,
    budget: usize,
) -> bool {
    let start = s.start;
    let mut seen: rustc_hash::FxHashSet<(u8, i32, i32)> = to_goal.keys().copied().collect();
    let mut queue: std::collections::VecDeque<(u8, i32, i32)> = seen.iter().copied().collect();
    let mut visited = 0usize;
    while let Some((k, i, j)) = queue.pop_front() {
        visited += 1;
        if visited > budget || s.poll.stopped() {
            return false;
        }
        let here = s.pos(Node::Grid(k, i, j));
        if (here - start).length() <= 3.0 * s.h && s.cs.segment_free(here, start) {
            return false;
        }
        let ck = s.node_clearance(k, i, j);
        for n in s.neighbours(k, i, j) {
            if seen.contains(&n) || !s.free_node(n.0, n.1, n.2) {
                continue;
            }
            let p = s.pos(Node::Grid(n.0, n.1, n.2));
            if s.edge_free(here, ck, p) {
                seen.insert(n);
                queue.push_back(n);
            }
        }
    }
    true
}

/// A collision-free polyline from `start` to `goal` on lattices of `cfg.step` with the given
/// origins (at least the world origin), shortcut; `None` when the search exhausts the reachable
/// lattice or the expansion budget, or `stop` fires. `start` and `goal` must be free.
pub fn lattice_path(
    cs: &CSpace,
    start: Vec2,
    goal: Vec2,
    origins: &[Vec2],
    cfg: &LatticeConfig,
    stop: &Stop,
) -> Option<Vec<Vec2>> {
    if cs.segment_free(start, goal) {
        return Some(vec![start, goal]);
    }
    let h = cfg.step;
    let mut origins: Vec<Vec2> = origins
        .iter()
        .map(|o| Vec2::new(o.x.rem_euclid(h), o.y.rem_euclid(h)))
        .collect();
    if origins.is_empty() {
        origins.push(Vec2::ZERO);
    }
    origins.dedup_by(|a, b| (*a - *b).length() < 1e-12);
    let mut s = Search {
        cs,
        origins,
        h,
        start,
        goal,
        clearance: FxHashMap::default(),
        poll: stop.poll(),
    };

    // Lattice nodes that see the goal.
    let mut to_goal: FxHashMap<(u8, i32, i32), f64> = FxHashMap::default();
    for (k, i, j) in s.near(goal, 2) {
        if s.free_node(k, i, j) {
            let p = s.pos(Node::Grid(k, i, j));
            if cs.segment_free(p, goal) {
                to_goal.insert((k, i, j), (p - goal).length());
            }
        }
    }
    if to_goal.is_empty() {
        return None;
    }

    // Most queries succeed within a short search; when one does not, a small flood from the goal
    // tells whether the goal is in a pocket the start cannot reach before the full search runs.
    match astar(&mut s, &to_goal, QUICK.min(cfg.max_expansions)) {
        Ok(found) => return found,
        Err(BudgetHit) if QUICK >= cfg.max_expansions => return None,
        Err(BudgetHit) => {}
    }
    if goal_enclosed(&mut s, &to_goal, GOAL_POCKET) {
        return None;
    }
    astar(&mut s, &to_goal, cfg.max_expansions).unwrap_or(None)
}

/// Expansions of the first, short search.
const QUICK: usize = 1500;

/// The search stopped at its expansion budget.
struct BudgetHit;

/// Lazy A* from the start to the goal: `Ok(Some(path))`, `Ok(None)` when the reachable lattice
/// is exhausted, `Err` at the budget.
fn astar(
    s: &mut Search<'_>,
    to_goal: &FxHashMap<(u8, i32, i32), f64>,
    budget: usize,
) -> Result<Option<Vec<Vec2>>, BudgetHit> {
    let (cs, start, goal) = (s.cs, s.start, s.goal);
    // Lazy A*: successors are queued without their edge check, which runs when an entry is
    // popped; most queued entries are never popped, so most edges are never checked. When a
    // popped edge fails, the node is offered again from its other closed neighbours, so the
    // search stays complete.
    let mut parent: FxHashMap<Node, Node> = FxHashMap::default();
    let mut closed: FxHashMap<Node, f64> = FxHashMap::default();
    let mut best: FxHashMap<Node, f64> = FxHashMap::default();
    let mut failed: rustc_hash::FxHashSet<(Node, Node)> = rustc_hash::FxHashSet::default();
    let mut open = BinaryHeap::new();
    open.push(Open {
        f: (goal - start).length(),
        g: 0.0,
        node: Node::Start,
        parent: None,
    });
    let mut expansions = 0usize;

    while let Some(Open {
        g,
        node,
        parent: from,
        ..
    }) = open.pop()
    {
        if closed.contains_key(&node) || best.get(&node).is_some_and(|b| *b < g) {
            continue;
        }
        if let (Some(m @ Node::Grid(pk, pi, pj)), Node::Grid(k, i, j)) = (from, node) {
            let a = s.pos(m);
            let ca = s.node_clearance(pk, pi, pj);
            if !s.edge_free(a, ca, s.pos(node)) {
                failed.insert((m, node));
                best.remove(&node);
                let here = s.pos(node);
                for (k2, i2, j2) in s.neighbours(k, i, j) {
                    let m2 = Node::Grid(k2, i2, j2);
                    if let Some(g2) = closed.get(&m2)
                        && !failed.contains(&(m2, node))
                    {
                        let ng = g2 + (s.pos(m2) - here).length();
                        if best.get(&node).is_none_or(|b| ng < *b) {
                            best.insert(node, ng);
                            open.push(Open {
                                f: ng + (here - goal).length(),
                                g: ng,
                                node,
                                parent: Some(m2),
                            });
                        }
                    }
                }
                continue;
            }
        }
        closed.insert(node, g);
        if let Some(f) = from {
            parent.insert(node, f);
        }
        if node == Node::Goal {
            let mut path = vec![goal];
            let mut cur = node;
            while let Some(&p) = parent.get(&cur) {
                path.push(s.pos(p));
                cur = p;
            }
            path.reverse();
            return Ok(Some(shortcut(cs, &path)));
        }
        expansions += 1;
        if s.poll.stopped() {
            return Ok(None);
        }
        if expansions > budget {
            return Err(BudgetHit);
        }
        let here = s.pos(node);
        let mut succ: Vec<(Node, f64)> = Vec::with_capacity(16);
        match node {
            Node::Start => {
                for (k, i, j) in s.near(start, 2) {
                    if s.free_node(k, i, j) {
                        let p = s.pos(Node::Grid(k, i, j));
                        if cs.segment_free(start, p) {
                            succ.push((Node::Grid(k, i, j), (p - start).length()));
                        }
                    }
                }
            }
            Node::Grid(k, i, j) => {
                if let Some(d) = to_goal.get(&(k, i, j)) {
                    succ.push((Node::Goal, *d));
                }
                for (k2, i2, j2) in s.neighbours(k, i, j) {
                    let n = Node::Grid(k2, i2, j2);
                    if !closed.contains_key(&n) && s.free_node(k2, i2, j2) {
                        succ.push((n, (s.pos(n) - here).length()));
                    }
                }
            }
            Node::Goal => {}
        }
        for (n, cost) in succ {
            let ng = g + cost;
            if best.get(&n).is_none_or(|b| ng < *b) {
                best.insert(n, ng);
                open.push(Open {
                    f: ng + (s.pos(n) - goal).length(),
                    g: ng,
                    node: n,
                    parent: Some(node),
                });
            }
        }
    }
    Ok(None)
}
