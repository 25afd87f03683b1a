//! The list L of configurations and the similarity counts of `rej`.

use std::collections::HashMap;

use rand::Rng;
use rand::seq::IndexedRandom;

use super::reject::{MAX_SIMILAR, similarity_key};
use super::{MAX_VISITS, Node, SMALL_TREE, SMALL_TREE_VISITS};
use crate::state::State;
use crate::subproblem::PickPlace;

/// The configurations found so far, each with how it was reached, and how many configurations
/// share each similarity key.
#[derive(Debug, Default)]
pub(super) struct Tree {
    pub nodes: Vec<Node>,
    similar: HashMap<Vec<(i64, i64)>, usize>,
}

impl Tree {
    /// Counts `x` under its similarity key (cells of `cell` meters); returns the new count.
    pub fn note_similar(&mut self, x: &State, cell: f64) -> usize {
        let c = self.similar.entry(similarity_key(x, cell)).or_insert(0);
        *c += 1;
        *c
    }

    /// Whether `rej` turns `x` away: [`MAX_SIMILAR`] configurations like it are known.
    pub fn too_similar(&self, x: &State, cell: f64) -> bool {
        self.similar
            .get(&similarity_key(x, cell))
            .copied()
            .unwrap_or(0)
            >= MAX_SIMILAR
    }

    /// `select_node`: among the configurations tried least often (and fewer than twice, or than
    /// [`SMALL_TREE_VISITS`] times in a tree of fewer than [`SMALL_TREE`]), the best scoring (Prio; ties to the better [`super::Progress`], then to the older) or a
    /// random one.
    pub fn select(&self, prio: bool, rng: &mut impl Rng) -> Option<usize> {
        let cap = if self.nodes.len() < SMALL_TREE {
            SMALL_TREE_VISITS
        } else {
            MAX_VISITS
        };
        let least = self
            .nodes
            .iter()
            .map(|n| n.visits)
            .filter(|v| *v < cap)
            .min()?;
        let open: Vec<usize> = (0..self.nodes.len())
            .filter(|&i| self.nodes[i].visits == least)
            .collect();
        if prio {
            // s(x) has few levels: ties go to fewer blockers and a shorter route of the goal
            // object, then to the older configuration.
            open.iter().copied().max_by(|&a, &b| {
                let (na, nb) = (&self.nodes[a], &self.nodes[b]);
                na.score
                    .total_cmp(&nb.score)
                    .then(match (na.progress, nb.progress) {
                        (Some(pa), Some(pb)) => pb.cmp_rank(&pa),
                        _ => std::cmp::Ordering::Equal,
                    })
                    .then(b.cmp(&a))
            })
        } else {
            open.choose(rng).copied()
        }
    }

    /// The pick-places from x0 to `node`.
    pub fn steps_to(&self, mut node: usize) -> Vec<PickPlace> {
        let mut steps = Vec::new();
        while let Some((parent, step)) = &self.nodes[node].parent {
            steps.push(step.clone());
            node = *parent;
        }
        steps.reverse();
        steps
    }
}

#[cfg(test)]
mod tests {
    use rand::SeedableRng;

    use super::*;
    use crate::geometry::Vec2;

    /// A tree of `n` configurations, each expanded `visits` times.
    fn tree(n: usize, visits: u32) -> Tree {
        let node = Node {
            state: State {
                agent: Vec2::ZERO,
                objects: vec![Vec2::X],
            },
            parent: None,
            score: 0.0,
            progress: None,
            visits,
            hum_next: 0,
        };
        Tree {
            nodes: vec![node; n],
            similar: HashMap::new(),
        }
    }

    /// The paper's rule ends a tree whose configurations were all tried twice; a tree of fewer
    /// than `SMALL_TREE` goes on until each was tried `SMALL_TREE_VISITS` times, the least
    /// tried first.
    #[test]
    fn a_small_tree_is_tried_again_and_a_large_one_ends_at_two_visits() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        for prio in [false, true] {
            assert_eq!(tree(SMALL_TREE, MAX_VISITS).select(prio, &mut rng), None);
            assert!(
                tree(SMALL_TREE - 1, MAX_VISITS)
                    .select(prio, &mut rng)
                    .is_some()
            );
            assert_eq!(
                tree(SMALL_TREE - 1, SMALL_TREE_VISITS).select(prio, &mut rng),
                None
            );
            let mut t = tree(3, MAX_VISITS);
            t.nodes[1].visits = MAX_VISITS + 1;
            let picked = t.select(prio, &mut rng).expect("one is open");
            assert_ne!(picked, 1, "the least tried go first");
            // Before every configuration was tried twice, the rule is the paper's.
            let mut t = tree(SMALL_TREE + 4, MAX_VISITS);
            t.nodes[7].visits = 1;
            assert_eq!(t.select(prio, &mut rng), Some(7));
        }
    }
}
