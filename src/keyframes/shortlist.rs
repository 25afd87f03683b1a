//! The obstacles of the keyframe program that can give a row near an anchor: the program's
//! iterates move little from one to the next, so the bounds of every nearby obstacle need not be
//! evaluated at each.

use super::{AIM, Near};
use crate::geometry::Vec2;

/// How far (meters) an iterate may move from the anchor before the shortlist is taken again.
const MARGIN: f64 = 0.05;
/// Slack for rounding on top of [`MARGIN`] in the widened bounds, meters.
const ROUNDING: f64 = 1e-9;
/// The margin of the widened bounds, meters: an obstacle whose bound passes [`AIM`] for a mover
/// within [`MARGIN`] of a point passes this at the point.
const WIDENED: f64 = AIM + (MARGIN + ROUNDING);

/// The indices of a list of [`Near`] obstacles whose bounds can pass
/// [`crate::geometry::PairBound::below`] with [`AIM`] for a mover anywhere within [`MARGIN`] of
/// the anchors; in the list's order.
///
/// Invariant: for every point within [`MARGIN`] of the anchor, an obstacle left out fails
/// [`crate::geometry::PairBound::below`] with [`AIM`] there (so the rows computed over the
/// shortlist equal those over the list).
#[derive(Debug, Default)]
pub(super) struct Shortlist {
    /// The anchors: the agent's position and the object's (for the place's list, whose object
    /// bounds count too; unused for the pick's).
    anchor: Option<(Vec2, Vec2)>,
    items: Vec<u32>,
}

impl Shortlist {
    /// The shortlist of `list` for the agent at `p` (by the agent's bounds) and, when
    /// `object` is given, for the object at it (by the object's bounds too): the one kept when
    /// both are within [`MARGIN`] of its anchors, else taken anew around them.
    pub(super) fn around(&mut self, list: &[Near], p: Vec2, object: Option<Vec2>) -> &[u32] {
        let z = object.unwrap_or(p);
        let fresh = match self.anchor {
            Some((a, b)) => (p - a).length() <= MARGIN && (z - b).length() <= MARGIN,
            None => false,
        };
        if !fresh {
            self.items.clear();
            self.items.extend(
                list.iter()
                    .enumerate()
                    .filter(|(_, n)| {
                        n.agent.below(p - n.at, WIDENED)
                            || (object.is_some() && n.object.below(z - n.at, WIDENED))
                    })
                    .map(|(i, _)| i as u32),
            );
            self.anchor = Some((p, z));
        }
        &self.items
    }
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};

    use super::*;
    use crate::geometry::{Convex, PairBound};

    /// Every obstacle whose bounds pass at a point within [`MARGIN`] of the anchors is on the
    /// shortlist, and a point farther away takes a new one: random segments and disks about a
    /// disk agent and a segment object.
    #[test]
    fn nothing_that_passes_the_bounds_is_left_out() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(4);
        let agent = Convex::disk(0.2);
        let object = Convex::segment(Vec2::new(-0.2, -0.1), Vec2::new(0.2, 0.1));
        let shapes: Vec<Convex> = (0..40)
            .map(|k| {
                if k % 2 == 0 {
                    Convex::disk(rng.random_range(0.01..0.3))
                } else {
                    let h = Vec2::new(rng.random_range(-0.5..0.5), rng.random_range(-0.5..0.5));
                    Convex::segment(-h, h)
                }
            })
            .collect();
        let list: Vec<Near> = shapes
            .iter()
            .map(|shape| Near {
                shape,
                at: Vec2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0)),
                agent: PairBound::new(&agent, shape),
                object: PairBound::new(&object, shape),
            })
            .collect();
        let (mut passed, mut left_out) = (0, 0);
        for _ in 0..300 {
            let mut short = Shortlist::default();
            let p0 = Vec2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0));
            let z0 = p0 + Vec2::new(0.4, 0.0);
            let first = short.around(&list, p0, Some(z0)).to_vec();
            left_out += list.len() - first.len();
            for _ in 0..20 {
                let turn = rng.random_range(0.0..std::f64::consts::TAU);
                let step = Vec2::new(turn.cos(), turn.sin()) * rng.random_range(0.0..MARGIN);
                let (p, z) = (p0 + step, z0 - step);
                assert_eq!(short.around(&list, p, Some(z)), &first[..]);
                for (i, n) in list.iter().enumerate() {
                    if n.agent.below(p - n.at, AIM) || n.object.below(z - n.at, AIM) {
                        assert!(first.contains(&(i as u32)));
                        passed += 1;
                    }
                }
            }
            let far = p0 + Vec2::new(2.0 * MARGIN, 0.0);
            let again = short.around(&list, far, Some(z0)).to_vec();
            let mut fresh = Shortlist::default();
            assert_eq!(again, fresh.around(&list, far, Some(z0)));
        }
        assert!(passed > 100 && left_out > 1000, "{passed} {left_out}");
    }
}
