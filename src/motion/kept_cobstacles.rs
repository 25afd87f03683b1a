//! C-obstacles kept across the C-spaces of one search: the same part of a mover against the
//! same obstacle at the same relative position gives the same C-obstacle, so it is built once.
//!
//! Every walk from configurations that share most object positions meets the same walls and
//! objects: the agent's C-obstacles of the walls are the same in every space, and those of an
//! object that has not moved since are too. Only a carried part at a new grasp offset, or an
//! object at a new position, needs a new Minkowski sum (a convex hull).

use rustc_hash::FxHashMap;

use super::cspace::CObstacle;
use crate::geometry::{Convex, Obstacle, Vec2};

/// C-obstacles kept at most; when one more is needed, all are dropped first (what they are does
/// not depend on them being kept, so this changes no result).
const MOST_KEPT: usize = 4096;

/// What identifies a C-obstacle: the moving part (`None`: the agent; `Some(i)`: carried object
/// `i`), the obstacle, and the bits of the obstacle's position minus the part's offset (the
/// C-obstacle's translation), which fix it exactly.
type Key = (Option<usize>, Obstacle, [u64; 2]);

/// The C-obstacles built so far (see the module docs).
///
/// Invariant: every call of [`KeptCObstacles::get`] on one value is about the same world, so a
/// part and an obstacle always name the same shapes.
#[derive(Debug, Default)]
pub struct KeptCObstacles {
    kept: FxHashMap<Key, CObstacle>,
}

impl KeptCObstacles {
    /// None kept yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// [`CObstacle::of`] for `part` (named `part_id`, as in [`Key`]), the one kept when it was
    /// asked for before: equal to it in every bit.
    pub fn get(
        &mut self,
        part_id: Option<usize>,
        part: &Convex,
        offset: Vec2,
        shape: &Convex,
        at: Vec2,
        obstacle: Obstacle,
    ) -> &CObstacle {
        let shift = at - offset;
        let key = (part_id, obstacle, [shift.x.to_bits(), shift.y.to_bits()]);
        if self.kept.len() >= MOST_KEPT && !self.kept.contains_key(&key) {
            self.kept.clear();
        }
        self.kept
            .entry(key)
            .or_insert_with(|| CObstacle::of(part, offset, shape, at, obstacle))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::{Grasp, Mover, World};
    use crate::motion::cspace::CSpace;
    use crate::motion::test_shapes::turned;

    /// Spaces built from kept C-obstacles are the spaces built afresh, bit for bit (their debug
    /// text prints every coordinate exactly), for the agent and for carries at two grasps, in
    /// two configurations (an object moved between them), among turned walls and objects; and
    /// a space asked again takes every C-obstacle from what is kept.
    #[test]
    fn kept_c_obstacles_give_the_same_spaces_bit_for_bit() {
        let walls = [
            turned([0.0, 1.9], [4.0, 0.2], 0.0, 0.07),
            turned([0.0, -1.9], [4.0, 0.2], 0.02, -0.11),
            turned([0.7, 0.3], [0.2, 1.6], 0.0, 0.52),
        ];
        let objects = [
            turned([-1.0, 0.0], [0.4, 0.3], 0.05, 0.3),
            turned([1.2, -0.8], [0.3, 0.3], 0.0, 0.0),
            turned([-0.2, 1.1], [0.6, 0.2], 0.01, -0.8),
        ];
        let world = World::build(&walls, &objects, 0.2, [-2.0, 2.0, -2.0, 2.0]);
        let x0: Vec<Vec2> = objects.iter().map(|o| Vec2::from(o.center)).collect();
        let mut x1 = x0.clone();
        x1[1] += Vec2::new(0.137, -0.052);
        let movers = [
            Mover::Free,
            Mover::Carry(Grasp {
                object: 0,
                offset: Vec2::new(0.41, 0.0),
            }),
            Mover::Carry(Grasp {
                object: 2,
                offset: Vec2::new(-0.05, 0.33),
            }),
        ];
        let mut kept = KeptCObstacles::new();
        for objects in [&x0, &x1, &x0] {
            for mover in movers {
                for ignored in [None, Some(1)] {
                    let fresh = CSpace::ignoring(&world, objects, mover, ignored);
                    let from_kept =
                        CSpace::ignoring_kept(&world, objects, mover, ignored, Some(&mut kept));
                    assert_eq!(format!("{fresh:?}"), format!("{from_kept:?}"));
                }
            }
        }
        let n = kept.kept.len();
        assert!(n > 0);
        let again = CSpace::ignoring_kept(&world, &x1, movers[1], None, Some(&mut kept));
        assert_eq!(kept.kept.len(), n, "nothing new for a space asked before");
        assert_eq!(
            format!("{again:?}"),
            format!("{:?}", CSpace::ignoring(&world, &x1, movers[1], None))
        );
    }
}
