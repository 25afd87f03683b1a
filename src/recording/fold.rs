//! Siblings folded into a count, so that a tree of thousands of configurations stays readable:
//! under each configuration only a few children are shown (those that must be, then those with
//! the most descendants), and the rest become one item that says how many it stands for.

/// One item of a folded tree.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Item {
    /// The search's configuration with this index.
    Node(usize),
    /// `children` siblings folded into one, standing for `total` configurations in all (the
    /// folded children and everything under them); `total >= children >= 1`.
    Fold { children: usize, total: usize },
}

/// A folded forest. Invariant: `parent[i] < i` wherever it is `Some`, so it can be laid out
/// by [`super::tidy`]; every configuration of the original tree is either an item or counted
/// in exactly one fold's `total`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Folded {
    pub items: Vec<Item>,
    pub parent: Vec<Option<usize>>,
}

/// Folds the forest given by `parent` (a parent's index is below its child's; anything else is
/// a root) so that each configuration shows at most `limit` children besides those with
/// `keep` set (the path to the selected configuration, the solution). Children keep their
/// order by index; the fold comes last.
pub fn fold(parent: &[Option<usize>], keep: &[bool], limit: usize) -> Folded {
    let n = parent.len();
    let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut roots = Vec::new();
    for (i, p) in parent.iter().enumerate() {
        match p {
            Some(p) if *p < i => children[*p].push(i),
            _ => roots.push(i),
        }
    }
    // Sizes of the subtrees, children before parents.
    let mut size = vec![1usize; n];
    for i in (0..n).rev() {
        if let Some(p) = parent[i].filter(|p| *p < i) {
            size[p] += size[i];
        }
    }
    let kept = |i: usize| keep.get(i).copied().unwrap_or(false);
    let mut out = Folded {
        items: Vec::with_capacity(n.min(4096)),
        parent: Vec::with_capacity(n.min(4096)),
    };
    let mut stack = Vec::new();
    for r in roots {
        out.items.push(Item::Node(r));
        out.parent.push(None);
        stack.push((r, out.items.len() - 1));
        while let Some((v, at)) = stack.pop() {
            let mut show = children[v].clone();
            show.sort_by_key(|&c| (!kept(c), std::cmp::Reverse(size[c]), c));
            let shown = show.iter().filter(|&&c| kept(c)).count().max(limit);
            let hide = show.split_off(shown.min(show.len()));
            show.sort_unstable();
            for c in show {
                out.items.push(Item::Node(c));
                out.parent.push(Some(at));
                stack.push((c, out.items.len() - 1));
            }
            if !hide.is_empty() {
                out.items.push(Item::Fold {
                    children: hide.len(),
                    total: hide.iter().map(|&c| size[c]).sum(),
                });
                out.parent.push(Some(at));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The configurations an item stands for.
    fn covered(f: &Folded) -> usize {
        f.items
            .iter()
            .map(|i| match i {
                Item::Node(_) => 1,
                Item::Fold { total, .. } => *total,
            })
            .sum()
    }

    #[test]
    fn a_wide_root_keeps_its_largest_children_and_folds_the_rest() {
        // 0 has children 1..=6; 3 has two children (7, 8), 5 one (9).
        let parent = [
            None,
            Some(0),
            Some(0),
            Some(0),
            Some(0),
            Some(0),
            Some(0),
            Some(3),
            Some(3),
            Some(5),
        ];
        let f = fold(&parent, &[false; 10], 2);
        assert_eq!(covered(&f), 10);
        let root_children: Vec<Item> = (0..f.items.len())
            .filter(|&i| f.parent[i] == Some(0))
            .map(|i| f.items[i])
            .collect();
        assert_eq!(
            root_children,
            vec![
                Item::Node(3),
                Item::Node(5),
                Item::Fold {
                    children: 4,
                    total: 4
                }
            ]
        );
        for (i, p) in f.parent.iter().enumerate() {
            assert!(p.is_none_or(|p| p < i));
        }
    }

    #[test]
    fn kept_nodes_are_never_folded() {
        let parent: Vec<Option<usize>> = (0..30).map(|i| (i > 0).then_some(0)).collect();
        let mut keep = vec![false; 30];
        keep[17] = true;
        keep[29] = true;
        let f = fold(&parent, &keep, 1);
        assert!(f.items.contains(&Item::Node(17)) && f.items.contains(&Item::Node(29)));
        assert!(f.items.contains(&Item::Fold {
            children: 27,
            total: 27
        }));
        assert_eq!(covered(&f), 30);
    }

    #[test]
    fn a_small_tree_is_unchanged() {
        let parent = [None, Some(0), Some(1), Some(0)];
        let f = fold(&parent, &[], 5);
        assert_eq!(
            f.items,
            vec![Item::Node(0), Item::Node(1), Item::Node(3), Item::Node(2)]
        );
        assert_eq!(f.parent, vec![None, Some(0), Some(0), Some(1)]);
    }
}
