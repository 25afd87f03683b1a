//! A demonstration: a person drives the agent, picks objects it touches, carries them and puts
//! them down; what they did is a plan and its places are the paper's Hum subgoals.
//!
//! Driving uses the planner's own collision model ([`World`]): the agent (with what it carries)
//! moves towards the point it is driven to in straight pieces of at most [`DRIVE_STEP`], each
//! checked exactly along its length; where a piece would enter a wall or an object the agent
//! stops at contact and slides on along the obstacle's surface with the rest of the motion.
//! Every position a demonstration reaches keeps every part at least
//! `-COLLISION_TOLERANCE / 2` from every obstacle, so its plan passes the validator.

use crate::geometry::{COLLISION_TOLERANCE, Grasp, Mover, Vec2, World, part_minimum};
use crate::plan::{self, Plan, PlanError, PlanSummary, Segment};
use crate::puzzle::{HumSubgoal, Puzzle};
use crate::state::{Pose, State};

/// Longest straight piece checked at once when driving, meters.
pub const DRIVE_STEP: f64 = 0.02;
/// How far an object may be from the agent for a pick to move the agent onto it, meters.
pub const REACH: f64 = 0.1;
/// Clearance a driven position keeps at least (negative: penetration allowed), meters.
const KEEP: f64 = -COLLISION_TOLERANCE / 2.0;
/// Bisection steps locating a contact along a piece (the piece shrinks by 2^-n).
const BISECT: usize = 30;
/// Pieces (straight runs and slides) of one drive, at most.
const MAX_PIECES: usize = 4000;

/// Why a pick could not be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DemoError {
    /// The agent is too far from the object to touch it.
    #[error(
        "the agent is {distance:.3} m from {object}: drive it closer (within {REACH} m) to pick it"
    )]
    TooFar { object: String, distance: f64 },
    /// Something is between the agent and the object it should touch.
    #[error("the way to {object} is blocked")]
    Blocked { object: String },
    /// There is no such object.
    #[error("the puzzle has no object {0}")]
    NoObject(usize),
    /// The agent already carries an object.
    #[error("the agent already carries {0}: place it first")]
    Carrying(String),
}

/// A demonstration in progress on one puzzle.
#[derive(Debug, Clone)]
pub struct Demonstration {
    puzzle: Puzzle,
    world: World,
    agent: Vec2,
    /// Every object's center now, meters (the carried one moves with the agent).
    objects: Vec<Vec2>,
    grasp: Option<Grasp>,
    /// What was done; the last segment is the one being extended.
    segments: Vec<Segment>,
    /// Every place, in order: the object, where its center was put, and the grasp it was
    /// carried with (object center minus agent center).
    places: Vec<(usize, [f64; 2], [f64; 2])>,
}

fn v(p: [f64; 2]) -> Vec2 {
    Vec2::new(p[0], p[1])
}

impl Demonstration {
    /// A demonstration from the puzzle's start: the agent at its start, nothing carried.
    pub fn new(puzzle: &Puzzle) -> Self {
        let start = State::start(puzzle);
        Self {
            world: World::new(puzzle),
            puzzle: puzzle.clone(),
            agent: start.agent,
            objects: start.objects,
            grasp: None,
            segments: vec![Segment::Move {
                path: vec![puzzle.agent.start],
            }],
            places: Vec::new(),
        }
    }

    /// The puzzle demonstrated.
    pub fn puzzle(&self) -> &Puzzle {
        &self.puzzle
    }

    /// The agent's center now, meters.
    pub fn agent(&self) -> [f64; 2] {
        self.agent.to_array()
    }

    /// The carried object, if any.
    pub fn carried(&self) -> Option<usize> {
        self.grasp.map(|g| g.object)
    }

    /// Where everything is now (for drawing).
    pub fn pose(&self) -> Pose {
        Pose {
            state: State {
                agent: self.agent,
                objects: self.objects.clone(),
            },
            carried: self.carried(),
        }
    }

    /// The places so far: object index, center and grasp, in order.
    pub fn places(&self) -> &[(usize, [f64; 2], [f64; 2])] {
        &self.places
    }

    fn mover(&self) -> Mover {
        self.grasp.map_or(Mover::Free, Mover::Carry)
    }

    /// The smallest clearance of the mover along the straight piece `a` to `b` (agent
    /// positions), meters; `f64::INFINITY` when nothing is near.
    fn min_clearance(&self, a: Vec2, b: Vec2) -> f64 {
        let mover = self.mover();
        let len = (b - a).length();
        let mut worst = f64::INFINITY;
        for (part, off, _) in self.world.parts(mover, Vec2::ZERO) {
            for (_, shape, c) in self.world.obstacles(&self.objects, mover) {
                let da = part.distance(a + off, shape, c).distance;
                let db = part.distance(b + off, shape, c).distance;
                // The distance is 1-Lipschitz along the piece: a lower bound first.
                let bound = (da + db - len) / 2.0;
                if bound >= worst.min(1.0) {
                    continue;
                }
                worst = worst.min(part_minimum(part, a + off, b + off, shape, c).0);
            }
        }
        worst
    }

    fn free(&self, a: Vec2, b: Vec2) -> bool {
        self.world.within_limits(b) && self.min_clearance(a, b) >= KEEP
    }

    /// The largest fraction `t` of the piece `a` to `b` that is free (0 when none is).
    fn free_fraction(&self, a: Vec2, b: Vec2) -> f64 {
        if self.free(a, b) {
            return 1.0;
        }
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..BISECT {
            let mid = (lo + hi) / 2.0;
            if self.free(a, a + (b - a) * mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo
    }

    /// The unit normal of the nearest obstacle at agent position `p`, pointing to the mover.
    fn contact_normal(&self, p: Vec2) -> Option<Vec2> {
        let [x0, x1, y0, y1] = self.world.limits();
        let mut best = self
            .world
            .clearance(&self.objects, self.mover(), p)
            .map(|c| (c.sd.distance, c.sd.normal));
        // The workspace limits act as walls for the agent's center.
        for (d, n) in [
            (p.x - x0, Vec2::new(1.0, 0.0)),
            (x1 - p.x, Vec2::new(-1.0, 0.0)),
            (p.y - y0, Vec2::new(0.0, 1.0)),
            (y1 - p.y, Vec2::new(0.0, -1.0)),
        ] {
            if best.is_none_or(|(b, _)| d < b) {
                best = Some((d, n));
            }
        }
        best.map(|(_, n)| n)
    }

    /// Drives the agent towards `target` (meters), sliding along what it runs into; returns
    /// where it stopped. The way is added to the demonstration's path.
    pub fn drive(&mut self, target: [f64; 2]) -> [f64; 2] {
        let target = v(target);
        if !target.x.is_finite() || !target.y.is_finite() {
            return self.agent();
        }
        let mut rest = target - self.agent;
        let mut stuck = 0;
        for _ in 0..MAX_PIECES {
            let len = rest.length();
            if len < 1e-9 {
                break;
            }
            let d = if len > DRIVE_STEP {
                rest * (DRIVE_STEP / len)
            } else {
                rest
            };
            let t = self.free_fraction(self.agent, self.agent + d);
            if t > 0.0 {
                self.step_to(self.agent + d * t);
                stuck = 0;
            }
            rest -= d * t;
            if t < 1.0 {
                // Blocked: keep only the motion along the obstacle's surface.
                let Some(n) = self.contact_normal(self.agent) else {
                    break;
                };
                let into = rest.dot(n);
                if into < 0.0 {
                    rest -= n * into;
                }
                stuck += 1;
                if stuck > 3 {
                    break;
                }
            }
        }
        self.agent()
    }

    /// Moves the agent (and what it carries) to `p`, a position already checked free.
    fn step_to(&mut self, p: Vec2) {
        self.agent = p;
        if let Some(g) = self.grasp {
            self.objects[g.object] = p + g.offset;
        }
        if let Some(seg) = self.segments.last_mut() {
            match seg {
                Segment::Move { path } | Segment::Carry { path, .. } => path.push(p.to_array()),
            }
        }
    }

    /// Picks object `i`: the agent must touch it, or be within [`REACH`] of touching it with a
    /// free straight way there (it then moves onto it first).
    pub fn pick(&mut self, i: usize) -> Result<(), DemoError> {
        if let Some(c) = self.carried() {
            return Err(DemoError::Carrying(self.puzzle.objects[c].name.clone()));
        }
        let name = self
            .puzzle
            .objects
            .get(i)
            .map(|o| o.name.clone())
            .ok_or(DemoError::NoObject(i))?;
        let sd = self.world.touch_distance(self.agent, i, self.objects[i]);
        if sd.distance > REACH {
            return Err(DemoError::TooFar {
                object: name,
                distance: sd.distance,
            });
        }
        if sd.distance.abs() > COLLISION_TOLERANCE / 2.0 {
            let to = self.agent - sd.normal * sd.distance;
            if !self.free(self.agent, to) {
                return Err(DemoError::Blocked { object: name });
            }
            self.step_to(to);
        }
        let at = self.agent.to_array();
        self.grasp = Some(Grasp {
            object: i,
            offset: self.objects[i] - self.agent,
        });
        self.segments.push(Segment::Carry {
            object: name,
            grasp: (self.objects[i] - self.agent).to_array(),
            path: vec![at],
        });
        Ok(())
    }

    /// Puts the carried object down where it is; returns it (`None`: nothing was carried).
    pub fn place(&mut self) -> Option<usize> {
        let g = self.grasp.take()?;
        self.places.push((
            g.object,
            self.objects[g.object].to_array(),
            g.offset.to_array(),
        ));
        self.segments.push(Segment::Move {
            path: vec![self.agent.to_array()],
        });
        Some(g.object)
    }

    /// The demonstration as a plan: its moves and carries, with empty moves left out.
    pub fn plan(&self) -> Plan {
        let mut p = Plan::new(self.puzzle.name.clone());
        p.segments = self
            .segments
            .iter()
            .filter(|s| matches!(s, Segment::Carry { .. }) || s.path().len() > 1)
            .cloned()
            .collect();
        if p.segments.is_empty() {
            p.segments.push(Segment::Move {
                path: vec![self.puzzle.agent.start],
            });
        }
        p
    }

    /// The validator's verdict on the motions so far.
    pub fn check(&self) -> Result<PlanSummary, PlanError> {
        plan::validate_motion(&self.puzzle, &self.plan())
    }

    /// Whether the demonstration is a full plan: valid, the goal object in the goal region and
    /// nothing carried.
    pub fn solves(&self) -> bool {
        self.grasp.is_none() && plan::validate(&self.puzzle, &self.plan()).is_ok()
    }

    /// The Hum subgoals the demonstration records: every place of the goal object, and of every
    /// other object when `every_object`, in order, each tied to its object.
    pub fn hum_subgoals(&self, every_object: bool) -> Vec<HumSubgoal> {
        let goal = self.puzzle.goal_object();
        self.places
            .iter()
            .filter(|(i, _, _)| every_object || Some(*i) == goal)
            .map(|&(i, at, grasp)| HumSubgoal {
                position: at,
                object: Some(self.puzzle.objects[i].name.clone()),
                grasp: Some(grasp),
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube() -> Puzzle {
        crate::puzzle::load("puzzles/free-cube.toml".as_ref())
            .unwrap()
            .puzzle
    }

    #[test]
    fn driving_into_a_wall_stops_at_contact_and_slides_along_it() {
        let p = cube();
        let mut d = Demonstration::new(&p);
        // Straight into the east arena wall (inner face x = 2.0) and up along it.
        let end = d.drive([3.0, 1.0]);
        let r = p.agent.radius;
        assert!((end[0] - (2.0 - r)).abs() < 1e-4, "{end:?}");
        assert!(end[1] > p.agent.start[1] + 0.1, "slid up: {end:?}");
        assert!(d.check().is_ok(), "{:?}", d.check());
    }

    #[test]
    fn a_driven_pick_carry_and_place_is_a_valid_plan_with_one_hum_subgoal() {
        let p = cube();
        let mut d = Demonstration::new(&p);
        let c = p.objects[0].shape.center;
        // Near the cube's east face, then pick.
        d.drive([c[0] + 0.4, c[1] + 0.6]);
        d.drive([c[0] + 0.15 + p.agent.radius + 0.05, c[1]]);
        let at = d.agent();
        assert_eq!(d.pick(0), Ok(()), "agent at {at:?}");
        assert_eq!(d.carried(), Some(0));
        let g = p.goal.center;
        let off = [c[0] - d.agent()[0], c[1] - d.agent()[1]];
        d.drive([g[0] - off[0], g[1] - off[1]]);
        assert_eq!(d.place(), Some(0));
        assert!(d.solves(), "{:?}", plan::validate(&p, &d.plan()));
        let hums = d.hum_subgoals(false);
        assert_eq!(hums.len(), 1);
        assert!(p.goal.contains(hums[0].position));
        assert_eq!(d.plan().carries(), 1);
    }

    #[test]
    fn a_far_object_is_not_picked() {
        let p = cube();
        let mut d = Demonstration::new(&p);
        assert!(matches!(d.pick(0), Err(DemoError::TooFar { .. })));
        assert_eq!(d.carried(), None);
    }
}
