//! The list L of configurations and the similarity counts of `rej`.

use std::collections::HashMap;

use rand::Rng;
use rand::seq::IndexedRandom;

use super::reject::{MAX_SIMILAR, similarity_key};
use super::{MAX_VISITS, Node};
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

    /// `select_node`: among the configurations tried least often (and fewer than twice), the
    /// best scoring (Prio; ties to the better [`super::Progress`], then to the older) or a
    /// random one.
    pub fn select(&self, prio: bool, rng: &mut impl Rng) -> Option<usize> {
        let least = self
            .nodes
            .iter()
            .map(|n| n.visits)
            .filter(|v| *v < MAX_VISITS)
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
