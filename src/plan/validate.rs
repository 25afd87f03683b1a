//! The independent plan validator: re-checks a plan against the puzzle, trusting nothing the
//! planner computed.
//!
//! It replays the plan from the start configuration. Along every straight piece of every path,
//! the moving shape (the agent disk, plus the carried object) is checked exactly against every
//! wall and every other object: the minimum signed distance along the piece is found by the
//! convex search of [`World::sweep_penetration`], so there is no sampling gap. Vertices are
//! checked against the workspace limits (a box, so the pieces between stay inside). A carry
//! must start at the agent's current position, with the object where it lies at `agent +
//! grasp` and the agent touching it; the object then moves rigidly and stays where it is put.
//! At the end the goal object's center must lie in the goal region.

use std::fmt;

use super::{Plan, Segment};
use crate::geometry::{COLLISION_TOLERANCE, Grasp, Mover, Vec2, World};
use crate::puzzle::Puzzle;

/// How far (meters) a segment may start from where the previous one ended, and an object from
/// where a carry says it is, before it counts as a jump.
pub const POSITION_EPS: f64 = 1e-6;

/// Why a plan is invalid.
#[derive(Debug, Clone, PartialEq)]
pub enum PlanFailure {
    /// A segment's path has no point.
    EmptyPath,
    /// A coordinate is NaN or infinite.
    NotFinite,
    /// The segment starts away from where the agent is.
    Teleport { expected: [f64; 2], found: [f64; 2] },
    /// A carry names an object the puzzle does not have.
    UnknownObject(String),
    /// A carry's grasp does not put the object where it lies.
    GraspMismatch {
        object: String,
        lies_at: [f64; 2],
        grasp_puts_at: [f64; 2],
    },
    /// A carry starts with the agent not touching the object.
    NotTouching { object: String, distance: f64 },
    /// The moving shape penetrates an obstacle.
    Collision {
        mover: String,
        obstacle: String,
        depth: f64,
    },
    /// The agent leaves its workspace limits.
    OutsideLimits,
    /// The puzzle has no single goal object, so no plan can reach its goal.
    NoGoalObject,
    /// At the end, the goal object's center is outside the goal region.
    GoalMissed { object: String, center: [f64; 2] },
}

/// A failed validation: where and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub struct PlanError {
    /// Index of the failing segment (0-based), `None` for the final goal check.
    pub segment: Option<usize>,
    /// The agent position where it fails, meters.
    pub at: Option<[f64; 2]>,
    pub failure: PlanFailure,
}

impl fmt::Display for PlanError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(s) = self.segment {
            write!(f, "segment {s}: ")?;
        }
        if let Some([x, y]) = self.at {
            write!(f, "at ({x:.4}, {y:.4}): ")?;
        }
        match &self.failure {
            PlanFailure::EmptyPath => write!(f, "the path has no point"),
            PlanFailure::NotFinite => write!(f, "a coordinate is not a finite number"),
            PlanFailure::Teleport { expected, found } => write!(
                f,
                "the segment starts at ({:.4}, {:.4}) but the agent is at ({:.4}, {:.4}): a jump of {:.4} m",
                found[0],
                found[1],
                expected[0],
                expected[1],
                dist(*expected, *found)
            ),
            PlanFailure::UnknownObject(o) => write!(f, "the puzzle has no object named '{o}'"),
            PlanFailure::GraspMismatch {
                object,
                lies_at,
                grasp_puts_at,
            } => write!(
                f,
                "object '{object}' lies at ({:.4}, {:.4}) but the grasp puts it at ({:.4}, {:.4})",
                lies_at[0], lies_at[1], grasp_puts_at[0], grasp_puts_at[1]
            ),
            PlanFailure::NotTouching { object, distance } => write!(
                f,
                "the agent does not touch object '{object}' when picking it: distance {distance:.5} m (tolerance {COLLISION_TOLERANCE} m)"
            ),
            PlanFailure::Collision {
                mover,
                obstacle,
                depth,
            } => {
                write!(
                    f,
                    "{mover} penetrates {obstacle} by {depth:.5} m (tolerance {COLLISION_TOLERANCE} m)"
                )
            }
            PlanFailure::OutsideLimits => write!(f, "the agent leaves its workspace limits"),
            PlanFailure::NoGoalObject => write!(f, "the puzzle has no single goal object"),
            PlanFailure::GoalMissed { object, center } => write!(
                f,
                "the plan ends with the goal object '{object}' at ({:.4}, {:.4}), outside the goal region",
                center[0], center[1]
            ),
        }
    }
}

/// What a valid plan does.
#[derive(Debug, Clone, PartialEq)]
pub struct PlanSummary {
    /// Total agent path length, meters.
    pub length: f64,
    /// Number of pick-place actions.
    pub carries: usize,
    /// Every object's final center, meters, in puzzle order.
    pub final_objects: Vec<[f64; 2]>,
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// Re-checks `plan` on `puzzle` (see the module docs). The puzzle should be valid.
pub fn validate(puzzle: &Puzzle, plan: &Plan) -> Result<PlanSummary, PlanError> {
    let summary = validate_motion(puzzle, plan)?;
    let Some(gi) = puzzle.goal_object() else {
        return Err(PlanError {
            segment: None,
            at: None,
            failure: PlanFailure::NoGoalObject,
        });
    };
    let center = summary.final_objects[gi];
    if !puzzle.goal.contains(center) {
        return Err(PlanError {
            segment: None,
            at: None,
            failure: PlanFailure::GoalMissed {
                object: puzzle.objects[gi].name.clone(),
                center,
            },
        });
    }
    Ok(summary)
}

/// Re-checks every motion of `plan` like [`validate`], without requiring the goal at the end:
/// for partial plans, such as the solution of one subproblem.
pub fn validate_motion(puzzle: &Puzzle, plan: &Plan) -> Result<PlanSummary, PlanError> {
    let world = World::new(puzzle);
    let mut objects: Vec<Vec2> = puzzle
        .objects
        .iter()
        .map(|o| Vec2::from(o.shape.center))
        .collect();
    let mut agent = puzzle.agent.start;
    let fail = |segment, at, failure| PlanError {
        segment: Some(segment),
        at,
        failure,
    };

    for (si, seg) in plan.segments.iter().enumerate() {
        let path = seg.path();
        let Some(&first) = path.first() else {
            return Err(fail(si, None, PlanFailure::EmptyPath));
        };
        if path.iter().flatten().any(|v| !v.is_finite()) {
            return Err(fail(si, None, PlanFailure::NotFinite));
        }
        if dist(first, agent) > POSITION_EPS {
            return Err(fail(
                si,
                Some(first),
                PlanFailure::Teleport {
                    expected: agent,
                    found: first,
                },
            ));
        }
        let mover = match seg {
            Segment::Move { .. } => Mover::Free,
            Segment::Carry { object, grasp, .. } => {
                let Some(i) = puzzle.object_index(object) else {
                    return Err(fail(
                        si,
                        Some(first),
                        PlanFailure::UnknownObject(object.clone()),
                    ));
                };
                if !grasp.iter().all(|v| v.is_finite()) {
                    return Err(fail(si, Some(first), PlanFailure::NotFinite));
                }
                let put = [first[0] + grasp[0], first[1] + grasp[1]];
                let lies = objects[i].to_array();
                if dist(put, lies) > POSITION_EPS {
                    return Err(fail(
                        si,
                        Some(first),
                        PlanFailure::GraspMismatch {
                            object: object.clone(),
                            lies_at: lies,
                            grasp_puts_at: put,
                        },
                    ));
                }
                let touch = world
                    .touch_distance(Vec2::from(first), i, objects[i])
                    .distance;
                if touch.abs() > COLLISION_TOLERANCE {
                    return Err(fail(
                        si,
                        Some(first),
                        PlanFailure::NotTouching {
                            object: object.clone(),
                            distance: touch,
                        },
                    ));
                }
                Mover::Carry(Grasp {
                    object: i,
                    offset: Vec2::from(*grasp),
                })
            }
        };
        for &p in path {
            if !world.within_limits(Vec2::from(p)) {
                return Err(fail(si, Some(p), PlanFailure::OutsideLimits));
            }
        }
        // A one-point path is a pick and place in place: check the pose itself.
        let pieces: Vec<(Vec2, Vec2)> = if path.len() == 1 {
            vec![(Vec2::from(first), Vec2::from(first))]
        } else {
            path.windows(2)
                .map(|w| (Vec2::from(w[0]), Vec2::from(w[1])))
                .collect()
        };
        for (a, b) in pieces {
            if let Some(hit) = world.sweep_penetration(&objects, mover, a, b) {
                let who = match (hit.carried_part, seg) {
                    (true, Segment::Carry { object, .. }) => {
                        format!("the carried object '{object}'")
                    }
                    _ => "the agent".to_string(),
                };
                return Err(fail(
                    si,
                    Some(hit.at.to_array()),
                    PlanFailure::Collision {
                        mover: who,
                        obstacle: puzzle.obstacle_name(hit.obstacle),
                        depth: -hit.distance,
                    },
                ));
            }
        }
        let last = path[path.len() - 1];
        if let Mover::Carry(g) = mover {
            objects[g.object] = Vec2::from(last) + g.offset;
        }
        agent = last;
    }

    Ok(PlanSummary {
        length: plan.length(),
        carries: plan.carries(),
        final_objects: objects.iter().map(|v| v.to_array()).collect(),
    })
}
