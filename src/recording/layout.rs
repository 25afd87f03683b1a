//! A tidy layout of the search tree: depth down the page, leaves side by side in depth-first
//! order, each parent centered over its children. Rerun's force layout scrambles trees, so
//! the recorder gives every node a fixed position.

/// Positions of the nodes of a forest given by `parent` (`None` for a root; a parent's index is
/// always below its child's). Units: one leaf spacing between neighbouring leaves, `dy` per
/// level (growing downwards as negative y in world terms, positive y on screen).
pub fn tidy(parent: &[Option<usize>], dx: f32, dy: f32) -> Vec<[f32; 2]> {
    let n = parent.len();
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut roots = Vec::new();
    for (i, p) in parent.iter().enumerate() {
        match p {
            Some(p) if *p < i => children[*p].push(i),
            _ => roots.push(i),
        }
    }
    let mut pos = vec![[0.0f32; 2]; n];
    let mut next_leaf = 0.0f32;
    // Iterative post-order: (node, depth, children visited).
    for r in roots {
        let mut stack = vec![(r, 0usize, false)];
        while let Some((v, depth, done)) = stack.pop() {
            if done || children[v].is_empty() {
                let x = if children[v].is_empty() {
                    let x = next_leaf;
                    next_leaf += dx;
                    x
                } else {
                    let first = pos[children[v][0]][0];
                    let last = pos[*children[v].last().unwrap_or(&v)][0];
                    (first + last) / 2.0
                };
                pos[v] = [x, depth as f32 * dy];
            } else {
                stack.push((v, depth, true));
                for &c in children[v].iter().rev() {
                    stack.push((c, depth + 1, false));
                }
            }
        }
        next_leaf += dx;
    }
    pos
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
        assert_eq!(p[2], [2.0, 2.0]);
        assert_eq!(p[0], [1.25, 0.0]);
    }

    #[test]
    fn a_long_chain_does_not_overflow_the_stack() {
        let parent: Vec<Option<usize>> = (0..100_000usize).map(|i| i.checked_sub(1)).collect();
        let p = tidy(&parent, 1.0, 1.0);
        assert_eq!(p[99_999], [0.0, 99_999.0]);
    }
}
