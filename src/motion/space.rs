//! A C-space together with its exact roadmap, built on the first query that needs it and kept
//! for the later ones.
//!
//! The roadmap (the tangent graph of the shrunk C-obstacles) depends only on the C-space, and
//! building it costs about as much as one query on it. Several queries of one mover among the
//! same obstacles (the walks to every grasp of every subproblem from one configuration, say)
//! share it through a [`Space`].

use std::cell::OnceCell;
use std::ops::Deref;

use super::cspace::CSpace;
use super::roadmap::Roadmap;
use crate::geometry::{Mover, Vec2, World};

/// A [`CSpace`] and its [`Roadmap`], built once on first use. Dereferences to the C-space.
#[derive(Debug)]
pub struct Space {
    cs: CSpace,
    map: OnceCell<Roadmap>,
}

impl Space {
    /// The space of `cs`; its roadmap is not built yet.
    pub fn new(cs: CSpace) -> Self {
        Self {
            cs,
            map: OnceCell::new(),
        }
    }

    /// The space of `mover` with the objects at `objects` ([`CSpace::new`]).
    pub fn of(world: &World, objects: &[Vec2], mover: Mover) -> Self {
        Self::new(CSpace::new(world, objects, mover))
    }

    /// The roadmap of the C-space, built on the first call.
    pub fn roadmap(&self) -> &Roadmap {
        self.map.get_or_init(|| Roadmap::new(&self.cs))
    }
}

impl Deref for Space {
    type Target = CSpace;

    fn deref(&self) -> &CSpace {
        &self.cs
    }
}
