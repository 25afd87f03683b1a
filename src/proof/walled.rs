//! The goal region is walled off from the goal object.
//!
//! Any carry moves the object along a path its own shape can follow among the walls (the agent
//! only adds to what must be clear), and its center stays within the agent's limits grown by
//! the longest grasp. So if the object alone cannot move from its start to any point of the
//! region, no plan exists. A path from outside the region into it crosses the region's
//! boundary at a free point; the free parts of the boundary are intervals of its four edges,
//! each connected, so one point per interval decides it ([`super::boundary`]). The C-obstacles
//! are shrunk by the model's tolerance first, so that a path allowed by the tolerance is never
//! missed.

use super::boundary::boundary_unreachable;
use crate::geometry::{COLLISION_TOLERANCE, Vec2};
use crate::motion::{CSpace, Roadmap};
use crate::task::Task;

/// Whether the goal object provably cannot reach the goal region (see the module doc); `false`
/// also when undecided.
pub fn goal_walled_off(task: &Task) -> bool {
    let o = task.goal_object();
    let start = task.start().objects[o];
    let g = task.goal();
    if g.contains(start.to_array()) {
        return false;
    }
    let cs = CSpace::object_among_walls(task.world(), o, COLLISION_TOLERANCE);
    let map = Roadmap::new(&cs);
    if !map.point_free(start) {
        return false;
    }
    let corners = g.corners(0.0).map(Vec2::from);
    boundary_unreachable(&cs, &map, start, &corners)
}
