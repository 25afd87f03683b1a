//! RRT-Connect (bi-directional RRT), seeded, with exact edge checks: the paper's motion planner,
//! kept selectable for comparison with the lattice planner.

use rand::Rng;

use super::cspace::CSpace;
use super::shortcut::shortcut;
use crate::geometry::Vec2;
use crate::stop::Stop;

/// Settings of RRT-Connect.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RrtConfig {
    /// Longest edge, meters.
    pub step: f64,
    /// Iterations (one sample each) before giving up.
    pub max_iterations: usize,
}

impl Default for RrtConfig {
    fn default() -> Self {
        Self {
            step: 0.1,
            max_iterations: 5_000,
        }
    }
}

struct Tree {
    nodes: Vec<Vec2>,
    parent: Vec<usize>,
}

impl Tree {
    fn new(root: Vec2) -> Self {
        Self {
            nodes: vec![root],
            parent: vec![0],
        }
    }

    fn nearest(&self, q: Vec2) -> usize {
        let mut best = (f64::INFINITY, 0);
        for (i, n) in self.nodes.iter().enumerate() {
            let d = (*n - q).length_squared();
            if d < best.0 {
                best = (d, i);
            }
        }
        best.1
    }

    fn add(&mut self, p: Vec2, parent: usize) -> usize {
        self.nodes.push(p);
        self.parent.push(parent);
        self.nodes.len() - 1
    }

    fn branch(&self, mut i: usize) -> Vec<Vec2> {
        let mut out = vec![self.nodes[i]];
        while i != 0 {
            i = self.parent[i];
            out.push(self.nodes[i]);
        }
        out
    }
}

enum Extend {
    Trapped,
    Advanced(usize),
    Reached(usize),
}

fn extend(cs: &CSpace, t: &mut Tree, q: Vec2, step: f64) -> Extend {
    let near = t.nearest(q);
    let from = t.nodes[near];
    let d = q - from;
    let len = d.length();
    let (to, reached) = if len <= step {
        (q, true)
    } else {
        (from + d * (step / len), false)
    };
    if !cs.segment_free(from, to) {
        return Extend::Trapped;
    }
    let i = t.add(to, near);
    if reached {
        Extend::Reached(i)
    } else {
        Extend::Advanced(i)
    }
}

/// A free polyline from `start` to `goal`, shortcut, or `None` after `cfg.max_iterations` or
/// once `stop` fires. Samples are drawn uniformly in `bounds` `[x_min, x_max, y_min, y_max]`.
pub fn rrt_connect(
    cs: &CSpace,
    start: Vec2,
    goal: Vec2,
    bounds: [f64; 4],
    cfg: &RrtConfig,
    stop: &Stop,
    rng: &mut impl Rng,
) -> Option<Vec<Vec2>> {
    if cs.segment_free(start, goal) {
        return Some(vec![start, goal]);
    }
    let mut a = Tree::new(start);
    let mut b = Tree::new(goal);
    let mut a_is_start = true;
    let [x0, x1, y0, y1] = bounds;
    let mut poll = stop.poll();
    for _ in 0..cfg.max_iterations {
        if poll.stopped() {
            return None;
        }
        let q = Vec2::new(rng.random_range(x0..=x1), rng.random_range(y0..=y1));
        if let Extend::Advanced(i) | Extend::Reached(i) = extend(cs, &mut a, q, cfg.step) {
            let target = a.nodes[i];
            // Connect: extend b towards the new node until reached or trapped.
            loop {
                match extend(cs, &mut b, target, cfg.step) {
                    Extend::Advanced(_) => continue,
                    Extend::Trapped => break,
                    Extend::Reached(j) => {
                        let mut from_a = a.branch(i);
                        from_a.reverse();
                        let from_b = b.branch(j);
                        from_a.extend(from_b.into_iter().skip(1));
                        if !a_is_start {
                            from_a.reverse();
                        }
                        return Some(shortcut(cs, &from_a));
                    }
                }
            }
        }
        std::mem::swap(&mut a, &mut b);
        a_is_start = !a_is_start;
    }
    None
}
