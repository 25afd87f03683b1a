//! The spaces of one world by configuration: each mover among the objects at given positions
//! gets one [`Space`], built on first use and shared by every later query among the same
//! obstacles, with its roadmap and its kept answers.
//!
//! The optimizer realises many candidate plans that pass through the same configurations
//! (every candidate after a change re-plans the carries that follow it), and the search plans
//! every subproblem from one configuration among the same obstacles; both ask a [`Spaces`].

use std::cell::RefCell;
use std::rc::Rc;

use rustc_hash::FxHashMap;

use rand::Rng;

use super::cspace::{CSpace, pieces};
use super::kept_cobstacles::KeptCObstacles;
use super::space::Space;
use super::{MotionConfig, MotionFailure, Planner, STRAIGHT, plan_in};
use crate::geometry::{Mover, Vec2, World, nearest_on_segment};
use crate::stop::Stop;

/// Slack of the test for C-obstacles that can be near a straight motion, meters: far above
/// rounding, far below any shape.
const NEAR_SLACK: f64 = 1e-6;

/// Spaces kept at most; when one more is needed, all are dropped first (what they answer does
/// not depend on them being kept, so this changes no result).
const MOST_SPACES: usize = 256;

/// The spaces of the movers of one world among objects at given positions (see the module
/// docs).
///
/// Invariant: every call of [`Spaces::of`] on one value passes the same world.
#[derive(Debug, Default)]
pub struct Spaces {
    /// By the bits of the object positions (the carried object's left out) and of the mover
    /// (carried object and offset).
    kept: RefCell<FxHashMap<Vec<u64>, Rc<Space>>>,
    /// The C-obstacles of every space built so far, for the next ones.
    cobstacles: RefCell<KeptCObstacles>,
}

impl Spaces {
    /// No spaces yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// No spaces yet, but the C-obstacles of earlier ones (of the same world): for a caller
    /// that builds the spaces of one configuration after another, taking them back with
    /// [`Spaces::into_cobstacles`].
    pub fn with_cobstacles(cobstacles: KeptCObstacles) -> Self {
        Self {
            kept: RefCell::default(),
            cobstacles: RefCell::new(cobstacles),
        }
    }

    /// The C-obstacles of every space built so far, for [`Spaces::with_cobstacles`].
    pub fn into_cobstacles(self) -> KeptCObstacles {
        self.cobstacles.into_inner()
    }

    /// The space of `mover` in `world` with the objects at `objects` ([`Space::of`]), the one
    /// kept when it was asked for before; a new one takes the C-obstacles it shares with those
    /// built before from them (the same space, bit for bit).
    pub fn of(&self, world: &World, objects: &[Vec2], mover: Mover) -> Rc<Space> {
        let key = Self::key(objects, mover);
        if let Some(s) = self.kept.borrow().get(&key) {
            return Rc::clone(s);
        }
        self.build(key, world, objects, mover)
    }

    /// The key a space is kept under: the bits of the object positions and of the mover.
    fn key(objects: &[Vec2], mover: Mover) -> Vec<u64> {
        // The carried object is no obstacle of its own carry: where it stood does not change
        // the space, so it is left out of the key (every carry with one grasp shares a space).
        let carried = mover.carried();
        let mut key: Vec<u64> = objects
            .iter()
            .enumerate()
            .flat_map(|(i, p)| {
                if carried == Some(i) {
                    [u64::MAX; 2]
                } else {
                    [p.x.to_bits(), p.y.to_bits()]
                }
            })
            .collect();
        match mover {
            Mover::Free => key.push(0),
            Mover::Carry(g) => key.extend([
                1 + g.object as u64,
                g.offset.x.to_bits(),
                g.offset.y.to_bits(),
            ]),
        }
        key
    }

    /// Builds the space of `mover` among `objects` and keeps it under `key`.
    fn build(&self, key: Vec<u64>, world: &World, objects: &[Vec2], mover: Mover) -> Rc<Space> {
        let cs = CSpace::ignoring_kept(
            world,
            objects,
            mover,
            None,
            Some(&mut self.cobstacles.borrow_mut()),
        );
        let s = Rc::new(Space::new(cs));
        let mut kept = self.kept.borrow_mut();
        if kept.len() >= MOST_SPACES {
            kept.clear();
        }
        kept.insert(key, Rc::clone(&s));
        s
    }

    /// [`plan_in`] on the space of `mover` in `world` with the objects at `objects`
    /// ([`Spaces::of`]): the same answer. For the exact planner, a straight motion that the
    /// space would take (the segment within the roadmap's shrink of every C-obstacle; see
    /// [`Spaces::straight`]) is answered from the C-obstacles near the segment alone, so the
    /// space is built only for motions that need it (a space built already answers itself).
    #[allow(clippy::too_many_arguments)]
    pub fn plan(
        &self,
        world: &World,
        objects: &[Vec2],
        mover: Mover,
        from: Vec2,
        to: Vec2,
        cfg: &MotionConfig,
        stop: &Stop,
        rng: &mut impl Rng,
    ) -> Result<Vec<Vec2>, MotionFailure> {
        let key = Self::key(objects, mover);
        let built = self.kept.borrow().get(&key).map(Rc::clone);
        let space = match built {
            Some(s) => s,
            None if cfg.planner == Planner::Exact
                && self.straight(world, objects, mover, from, to) =>
            {
                return Ok(vec![from, to]);
            }
            None => self.build(key, world, objects, mover),
        };
        plan_in(&space, mover, from, to, cfg, stop, rng)
    }

    /// Whether, on the space of `mover` among `objects`, the segment from `from` to `to`
    /// penetrates no C-obstacle beyond [`STRAIGHT`] ([`CSpace::segment_within`]): the exact
    /// planner's answer is then that segment (its ends are free, [`CSpace::is_free`] allowing
    /// the deeper [`super::PLAN_MARGIN`]). Decided on the C-obstacles whose bounding disk
    /// comes within [`NEAR_SLACK`] of the segment, by the space's own tests of one obstacle on
    /// the same pieces: a C-obstacle farther away passes all of them, so the answer is the
    /// space's, without the others.
    fn straight(
        &self,
        world: &World,
        objects: &[Vec2],
        mover: Mover,
        from: Vec2,
        to: Vec2,
    ) -> bool {
        let [x0, x1, y0, y1] = world.limits();
        let within = |p: Vec2| p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1;
        if !(within(from) && within(to)) {
            return false;
        }
        let mut kept = self.cobstacles.borrow_mut();
        for (part, offset, carried_part) in world.parts(mover, Vec2::ZERO) {
            let part_id = if carried_part { mover.carried() } else { None };
            for (obstacle, shape, at) in world.obstacles(objects, mover) {
                let reach = shape.bounding_radius() + part.bounding_radius() + NEAR_SLACK;
                let center = at - offset;
                if nearest_on_segment(center, from, to).distance_squared(center) > reach * reach {
                    continue;
                }
                let o = kept.get(part_id, part, offset, shape, at, obstacle);
                // The pieces are computed again for each near obstacle: a few products each,
                // less than keeping them in a vector (measured: 0.3 % more instructions on the
                // Maze variant with one).
                if !pieces(from, to).all(|(p, q)| o.within(p, q, STRAIGHT)) {
                    return false;
                }
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};

    use super::*;
    use crate::geometry::{Grasp, RoundedBox};
    use crate::motion::Space;
    use crate::motion::test_shapes::turned;

    /// The kept spaces' planning answers every motion as a space built for it alone does, the
    /// straight motions answered without a space included: random turned rooms, the agent and
    /// carries, straight motions that graze obstacles, motions that need a detour, ends in
    /// collision, ends outside the limits; and many of the straight ones are answered without
    /// building a space.
    #[test]
    fn planning_on_kept_spaces_answers_as_a_space_of_its_own() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(21);
        let (mut straight, mut other, mut failed, mut unbuilt) = (0, 0, 0, 0);
        for _ in 0..30 {
            let boxes = |n: usize, rng: &mut rand::rngs::StdRng| -> Vec<RoundedBox> {
                (0..n)
                    .map(|_| {
                        let c = [rng.random_range(-1.8..1.8), rng.random_range(-1.8..1.8)];
                        let s = [rng.random_range(0.1..0.9), rng.random_range(0.1..0.5)];
                        turned(
                            c,
                            s,
                            rng.random_range(0.0..0.05),
                            rng.random_range(-1.0..1.0),
                        )
                    })
                    .collect()
            };
            let walls = boxes(rng.random_range(2..7), &mut rng);
            let objects = boxes(2, &mut rng);
            let world = World::build(&walls, &objects, 0.15, [-2.0, 2.0, -2.0, 2.0]);
            let at: Vec<Vec2> = objects.iter().map(|o| Vec2::from(o.center)).collect();
            let spaces = Spaces::new();
            let cfg = MotionConfig::default();
            let (stop, mut rng2) = (Stop::never(), rand::rngs::StdRng::seed_from_u64(0));
            for _ in 0..40 {
                let mover = if rng.random_bool(0.5) {
                    Mover::Free
                } else {
                    Mover::Carry(Grasp {
                        object: rng.random_range(0..2),
                        offset: Vec2::new(rng.random_range(-0.4..0.4), 0.3),
                    })
                };
                let p = |rng: &mut rand::rngs::StdRng| {
                    Vec2::new(rng.random_range(-2.2..2.2), rng.random_range(-2.2..2.2))
                };
                let from = p(&mut rng);
                let to = if rng.random_bool(0.5) {
                    from + Vec2::new(rng.random_range(-0.3..0.3), rng.random_range(-0.3..0.3))
                } else {
                    p(&mut rng)
                };
                let kept = spaces.plan(&world, &at, mover, from, to, &cfg, &stop, &mut rng2);
                let own = Space::of(&world, &at, mover);
                let alone = plan_in(&own, mover, from, to, &cfg, &stop, &mut rng2);
                assert_eq!(kept, alone, "{mover:?} from {from} to {to}");
                let built = spaces.kept.borrow().contains_key(&Spaces::key(&at, mover));
                unbuilt += usize::from(!built);
                match kept {
                    Ok(path) if path.len() == 2 => straight += 1,
                    Ok(_) => other += 1,
                    Err(_) => failed += 1,
                }
            }
        }
        assert!(
            straight > 100 && other > 30 && failed > 100 && unbuilt > 50,
            "{straight} {other} {failed} {unbuilt}"
        );
    }
}
