//! A C-space together with its exact roadmap, built on the first query that needs it and kept
//! for the later ones, and the answers of the deterministic queries asked on it.
//!
//! The roadmap (the tangent graph of the shrunk C-obstacles) depends only on the C-space, and
//! building it costs about as much as one query on it. Several queries of one mover among the
//! same obstacles (the walks to every grasp of every subproblem from one configuration, say)
//! share it through a [`Space`]. The exact and lattice planners answer a query from its start,
//! goal and settings alone, so a [`Space`] also keeps their answers: a query asked again (the
//! optimizer re-plans the same walks and carries for many candidates) is answered at once, with
//! the same path.

use std::cell::{OnceCell, RefCell};
use std::ops::Deref;

use rustc_hash::FxHashMap;

use super::cspace::CSpace;
use super::roadmap::Roadmap;
use super::{MotionConfig, MotionFailure};
use crate::geometry::{Mover, Vec2, World};

/// A path or why there is none, as the deterministic planners answer.
pub type Answer = Result<Vec<Vec2>, MotionFailure>;

/// Answers kept per space, at most; beyond that a query is answered without being kept.
const MOST_ANSWERS: usize = 256;

/// A [`CSpace`] and its [`Roadmap`], built once on first use, with the answers of the
/// deterministic queries asked on it. Dereferences to the C-space.
///
/// Invariant: every kept answer is what the planner returns for its start, goal and settings
/// on this C-space; [`MotionFailure::Stopped`] is never kept (it depends on the clock).
#[derive(Debug)]
pub struct Space {
    cs: CSpace,
    map: OnceCell<Roadmap>,
    /// By the bits of start and goal: the settings asked with and the answer.
    answers: RefCell<FxHashMap<[u64; 4], (MotionConfig, Answer)>>,
}

impl Space {
    /// The space of `cs`; its roadmap is not built yet.
    pub fn new(cs: CSpace) -> Self {
        Self {
            cs,
            map: OnceCell::new(),
            answers: RefCell::default(),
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

    /// The kept answer from `start` to `goal` with settings `cfg`, or `plan()`'s, kept unless
    /// it is [`MotionFailure::Stopped`]. `plan` must be deterministic in these inputs.
    pub fn answer(
        &self,
        start: Vec2,
        goal: Vec2,
        cfg: &MotionConfig,
        plan: impl FnOnce() -> Answer,
    ) -> Answer {
        let key = [
            start.x.to_bits(),
            start.y.to_bits(),
            goal.x.to_bits(),
            goal.y.to_bits(),
        ];
        if let Some((asked, a)) = self.answers.borrow().get(&key)
            && asked == cfg
        {
            return a.clone();
        }
        let a = plan();
        let mut answers = self.answers.borrow_mut();
        if a != Err(MotionFailure::Stopped) && answers.len() < MOST_ANSWERS {
            answers.insert(key, (*cfg, a.clone()));
        }
        a
    }
}

impl Deref for Space {
    type Target = CSpace;

    fn deref(&self) -> &CSpace {
        &self.cs
    }
}
