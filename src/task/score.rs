//! The feasibility score of a configuration, s(x) = 10 v_o + 5 v_g + v_dist.

use super::Task;
use crate::geometry::Vec2;
use crate::state::State;

impl Task {
    /// s(x): v_o = 1 when the goal object sees the goal region's center, v_g = 1 when it sees
    /// the agent (lines of sight through walls and the other objects), v_dist = 5 when the goal
    /// object's center is within 0.2 m of the goal's, 2 within 0.4 m, else 0.
    ///
    /// The task must have a goal object (see [`Task::has_goal_object`]).
    pub fn score(&self, state: &State) -> f64 {
        let (world, goal, goal_object) = (self.world(), self.goal(), self.goal_object());
        let o = state.objects[goal_object];
        let g = Vec2::from(goal.center);
        let v_o = world.line_of_sight(&state.objects, o, g, &[goal_object]);
        let v_g = world.line_of_sight(&state.objects, o, state.agent, &[goal_object]);
        let d = (o - g).length();
        let v_dist = if d < 0.2 {
            5.0
        } else if d < 0.4 {
            2.0
        } else {
            0.0
        };
        10.0 * f64::from(u8::from(v_o)) + 5.0 * f64::from(u8::from(v_g)) + v_dist
    }
}
