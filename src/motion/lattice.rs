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

    /// Whether the edge between two free lattice nodes `a` (with clearance `ca`) and `b` is free.
    fn edge_free(&self, a: Vec2, ca: f64, b: Vec2) -> bool {
        // The clearance is 1-Lipschitz: an edge shorter than it is free without a check.
        (a - b).length() + PLAN_MARGIN <= ca || self.cs.segment_free(a, b)
    }
}

/// A collision-free polyline from `start` to `goal` on lattices of `cfg.step` with the given
/// origins (at least the world origin), shortcut; `None` when the search exhausts the reachable
/// lattice or the expansion budget. `start` and `goal` must be free.
pub fn lattice_path(
    cs: &CSpace,
    start: Vec2,
    goal: Vec2,
    origins: &[Vec2],
    cfg: &LatticeConfig,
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

    let mut g_cost: FxHashMap<Node, f64> = FxHashMap::default();
    let mut parent: FxHashMap<Node, Node> = FxHashMap::default();
    let mut open = BinaryHeap::new();
    g_cost.insert(Node::Start, 0.0);
    open.push(Open {
        f: (goal - start).length(),
        g: 0.0,
        node: Node::Start,
    });
    let mut expansions = 0usize;

    while let Some(Open { g, node, .. }) = open.pop() {
        if g > g_cost.get(&node).copied().unwrap_or(f64::INFINITY) {
            continue; // stale entry
        }
        if node == Node::Goal {
            let mut path = vec![goal];
            let mut cur = node;
            while let Some(&p) = parent.get(&cur) {
                path.push(s.pos(p));
                cur = p;
            }
            path.reverse();
            return Some(shortcut(cs, &path));
        }
        expansions += 1;
        if expansions > cfg.max_expansions {
            return None;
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
                let ck = s.node_clearance(k, i, j);
                if let Some(d) = to_goal.get(&(k, i, j)) {
                    succ.push((Node::Goal, *d));
                }
                let mut cands: Vec<(u8, i32, i32)> = Vec::with_capacity(16);
                for (di, dj) in [
                    (1, 0),
                    (-1, 0),
                    (0, 1),
                    (0, -1),
                    (1, 1),
                    (1, -1),
                    (-1, 1),
                    (-1, -1),
                ] {
                    cands.push((k, i + di, j + dj));
                }
                // Hops to the other lattices: the corners of the cell around this node.
                for (k2, o) in s.origins.clone().iter().enumerate() {
                    if k2 as u8 == k {
                        continue;
                    }
                    let fi = ((here.x - o.x) / h).floor() as i32;
                    let fj = ((here.y - o.y) / h).floor() as i32;
                    for (di, dj) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                        cands.push((k2 as u8, fi + di, fj + dj));
                    }
                }
                for (k2, i2, j2) in cands {
                    if !s.free_node(k2, i2, j2) {
                        continue;
                    }
                    let p = s.pos(Node::Grid(k2, i2, j2));
                    if s.edge_free(here, ck, p) {
                        succ.push((Node::Grid(k2, i2, j2), (p - here).length()));
                    }
                }
            }
            Node::Goal => {}
        }
        for (n, cost) in succ {
            let ng = g + cost;
            if ng < g_cost.get(&n).copied().unwrap_or(f64::INFINITY) {
                g_cost.insert(n, ng);
                parent.insert(n, node);
                open.push(Open {
                    f: ng + (s.pos(n) - goal).length(),
                    g: ng,
                    node: n,
                });
            }
        }
    }
    None
}
