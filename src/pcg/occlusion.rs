//! Whether the goal object is hidden from the agent by a movable obstacle.

use crate::geometry::{Convex, Vec2};
use crate::puzzle::Puzzle;

/// True when a movable object other than the goal object at least partly occludes the goal
/// object from the agent's start: one of the sight lines from the agent's center to the goal
/// object's center or to one of its four outer corners passes through that object (touching it
/// does not count). Walls are not considered: only obstacles the agent could move away. False
/// for a puzzle without a goal object.
pub fn goal_occluded(puzzle: &Puzzle) -> bool {
    let Some(g) = puzzle.goal_object() else {
        return false;
    };
    let b = &puzzle.objects[g].shape;
    let (s, c) = b.angle.sin_cos();
    let center = Vec2::new(b.center[0], b.center[1]);
    let mut targets = vec![center];
    for (sx, sy) in [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)] {
        let lx = sx * b.size[0] / 2.0;
        let ly = sy * b.size[1] / 2.0;
        targets.push(center + Vec2::new(c * lx - s * ly, s * lx + c * ly));
    }
    let eye = Vec2::new(puzzle.agent.start[0], puzzle.agent.start[1]);
    puzzle
        .objects
        .iter()
        .enumerate()
        .filter(|&(i, _)| i != g)
        .any(|(_, o)| {
            let shape = Convex::rounded_box(&o.shape);
            let at = Vec2::new(o.shape.center[0], o.shape.center[1]);
            targets.iter().any(|&t| {
                let ray = Convex::segment(Vec2::ZERO, t - eye);
                ray.distance(eye, &shape, at).distance < -1e-9
            })
        })
}
