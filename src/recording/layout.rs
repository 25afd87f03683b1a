//! A tidy layout of the search tree in the manner of Reingold and Tilford: depth down the page,
//! each subtree drawn on its own and then pushed as close to its left sibling as their outlines
//! allow (one leaf spacing apart at every depth they share), each parent centered over its
//! first and last child. Leaves beside a deep subtree stay next to their parent instead of
//! being pushed past the whole subtree. Rerun's force layout scrambles trees, so the recorder
//! gives every node a fixed position.
//!
//! Outlines are deques of (left, right) per depth, stored relative to a per-outline `base` so
//! that re-framing one is O(1); when two are merged the deeper one is kept and the shallower
//! folded into it, so the whole layout costs O(n log n) even for deep, lopsided trees.

use std::collections::VecDeque;

/// The outline of a laid-out subtree: at depth `d` below its root it spans
/// `rows[d].0 + base ..= rows[d].1 + base`, in a frame where the subtree's root is at 0.
struct Outline {
    rows: VecDeque<(f32, f32)>,
    base: f32,
}

impl Outline {
    fn leaf() -> Self {
        Self {
            rows: VecDeque::from([(0.0, 0.0)]),
            base: 0.0,
        }
    }

    fn get(&self, d: usize) -> (f32, f32) {
        let (l, r) = self.rows[d];
        (l + self.base, r + self.base)
    }

    /// Adds `other`, placed with its root at `at` in this outline's frame, to its right.
    fn absorb(mut self, mut other: Outline, at: f32) -> Outline {
        other.base += at;
        if other.rows.len() > self.rows.len() {
            // Keep the deeper deque; the lefts of the shallower one win where both exist.
            for d in 0..self.rows.len() {
                let (l, _) = self.get(d);
                other.rows[d].0 = l - other.base;
            }
            other
        } else {
            for d in 0..other.rows.len() {
                let (_, r) = other.get(d);
                self.rows[d].1 = r - self.base;
            }
            self
        }
    }
}

/// Positions of the nodes of a forest given by `parent` (`None` for a root; a parent's index is
/// always below its child's; anything else counts as a root), children left to right in index
/// order. Units: `dx` between neighbours at one depth (at least), `dy` per level (growing
/// downwards: positive y on screen). The leftmost node is at x = 0.
pub fn tidy(parent: &[Option<usize>], dx: f32, dy: f32) -> Vec<[f32; 2]> {
    let n = parent.len();
    // Node n is a virtual root over the real roots.
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n + 1];
    for (i, p) in parent.iter().enumerate() {
        match p {
            Some(p) if *p < i => children[*p].push(i),
            _ => children[n].push(i),
        }
    }
    let mut rel = vec![0.0f32; n + 1];
    let mut depth = vec![0usize; n + 1];
    let mut outline: Vec<Option<Outline>> = (0..=n).map(|_| None).collect();
    // Iterative post-order: (node, children visited).
    let mut stack = vec![(n, false)];
    while let Some((v, done)) = stack.pop() {
        if !done && !children[v].is_empty() {
            stack.push((v, true));
            for &c in children[v].iter().rev() {
                depth[c] = if v == n { 0 } else { depth[v] + 1 };
                stack.push((c, false));
            }
            continue;
        }
        if children[v].is_empty() {
            outline[v] = Some(Outline::leaf());
            continue;
        }
        let mut offsets = Vec::with_capacity(children[v].len());
        let mut acc: Option<Outline> = None;
        for &c in &children[v] {
            let o = outline[c].take().unwrap_or_else(Outline::leaf);
            acc = Some(match acc {
                None => {
                    offsets.push(0.0);
                    o
                }
                Some(a) => {
                    let common = a.rows.len().min(o.rows.len());
                    let at = (0..common)
                        .map(|d| a.get(d).1 - o.get(d).0 + 1.0)
                        .fold(f32::NEG_INFINITY, f32::max);
                    offsets.push(at);
                    a.absorb(o, at)
                }
            });
        }
        let mid = (offsets[0] + offsets[offsets.len() - 1]) / 2.0;
        for (&c, o) in children[v].iter().zip(&offsets) {
            rel[c] = o - mid;
        }
        let mut a = acc.unwrap_or_else(Outline::leaf);
        a.base -= mid;
        if v != n {
            a.rows.push_front((-a.base, -a.base));
        }
        outline[v] = Some(a);
    }
    // Top down: absolute x from the offsets (parents come before their children).
    let mut x = vec![0.0f32; n];
    for i in 0..n {
        x[i] = match parent[i] {
            Some(p) if p < i => x[p] + rel[i],
            _ => rel[i],
        };
    }
    let min = x.iter().copied().fold(f32::INFINITY, f32::min);
    let min = if min.is_finite() { min } else { 0.0 };
    (0..n)
        .map(|i| [(x[i] - min) * dx, depth[i] as f32 * dy])
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parents_are_centered_over_their_children() {
        // 0 -> 1, 2; 1 -> 3, 4
        let p = tidy(&[None, Some(0), Some(0), Some(1), Some(1)], 1.0, 2.0);
        assert_eq!(p[3], [0.0, 4.0]);
        assert_eq!(p[4], [1.0, 4.0]);
        assert_eq!(p[1], [0.5, 2.0]);
        // The leaf 2 only has to clear 1 at its own depth.
        assert_eq!(p[2], [1.5, 2.0]);
        assert_eq!(p[0], [1.0, 0.0]);
    }

    #[test]
    fn leaves_beside_a_deep_subtree_stay_next_to_their_parent() {
        // A comb: every node of a chain also has a leaf child to its left.
        let mut parent = vec![None];
        let mut spine = 0;
        for _ in 0..50 {
            parent.push(Some(spine));
            parent.push(Some(spine));
            spine = parent.len() - 1;
        }
        let p = tidy(&parent, 1.0, 1.0);
        let width = p.iter().map(|q| q[0]).fold(0.0, f32::max);
        assert!(width <= 51.0, "width {width}");
        for (i, q) in parent.iter().enumerate() {
            if let Some(q) = q {
                assert!((p[i][0] - p[*q][0]).abs() <= 0.5 + 1e-6, "node {i}");
            }
        }
    }

    #[test]
    fn no_two_nodes_of_one_depth_are_closer_than_the_spacing() {
        let parent: Vec<Option<usize>> = (0..300usize)
            .map(|i| (i > 0).then(|| (i * 7919 + 13) % i))
            .collect();
        let p = tidy(&parent, 1.0, 1.0);
        let mut rows: std::collections::BTreeMap<i64, Vec<f32>> = Default::default();
        for q in &p {
            rows.entry(q[1] as i64).or_default().push(q[0]);
        }
        for xs in rows.values_mut() {
            xs.sort_by(f32::total_cmp);
            for w in xs.windows(2) {
                assert!(w[1] - w[0] >= 1.0 - 1e-4, "{w:?}");
            }
        }
    }

    #[test]
    fn a_long_chain_does_not_overflow_the_stack() {
        let parent: Vec<Option<usize>> = (0..100_000usize).map(|i| i.checked_sub(1)).collect();
        let p = tidy(&parent, 1.0, 1.0);
        assert_eq!(p[99_999], [0.0, 99_999.0]);
    }

    #[test]
    fn a_forest_puts_its_trees_side_by_side() {
        let p = tidy(&[None, None, Some(0)], 1.0, 1.0);
        assert_eq!(p[0][1], 0.0);
        assert_eq!(p[1][1], 0.0);
        assert!(p[1][0] - p[0][0] >= 1.0);
        assert_eq!(p[2], [p[0][0], 1.0]);
    }
}
