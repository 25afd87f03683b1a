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

use super::cspace::CSpace;
use super::kept_cobstacles::KeptCObstacles;
use super::space::Space;
use crate::geometry::{Mover, Vec2, World};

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
        if let Some(s) = self.kept.borrow().get(&key) {
            return Rc::clone(s);
        }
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
}
