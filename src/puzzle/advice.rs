//! Warnings about a plannable puzzle: what is allowed but probably not meant (the agent's
//! limits far beyond the walls, a goal region the goal object cannot occupy anywhere).

use super::model::Puzzle;
use crate::geometry::{COLLISION_TOLERANCE, Vec2, World};
use crate::motion::{CSpace, Shifted, free_vertices};

impl Puzzle {
    /// Warnings about a valid puzzle, each naming its field; empty when nothing looks wrong.
    pub fn advice(&self) -> Vec<String> {
        let mut out = Vec::new();
        if let Some(w) = self.limits_beyond_walls() {
            out.push(w);
        }
        self.never_touched(&mut out);
        if !self.goal_can_hold_goal_object() {
            out.push(
                "goal: no place in the goal region can hold the goal object's center \
                 without the object entering a wall, so the puzzle is probably unsolvable"
                    .to_string(),
            );
        }
        out
    }

    /// Warnings for walls and objects (other than the goal object, an error) that nothing can
    /// ever touch: an object beyond the limits grown by the agent's radius is never picked; a
    /// wall beyond them grown also by the widest object's diagonal is never touched by a
    /// carried object either. Harmless to the planner, but probably a mistake.
    fn never_touched(&self, out: &mut Vec<String>) {
        let r = self.agent.radius;
        let limits = self.agent.limits;
        for (i, o) in self.objects.iter().enumerate() {
            if !o.goal && self.beyond_reach(o.shape.aabb(), r) {
                out.push(format!(
                    "objects[{i}]: object '{}' lies wholly outside the agent's reach (agent.limits {limits:?} grown by the radius): it can never be picked",
                    o.name
                ));
            }
        }
        let widest = self
            .objects
            .iter()
            .map(|o| o.shape.size[0].hypot(o.shape.size[1]))
            .fold(0.0, f64::max);
        for (i, w) in self.walls.iter().enumerate() {
            if self.beyond_reach(w.shape.aabb(), r + widest) {
                out.push(format!(
                    "walls[{i}]: wall '{}' lies wholly outside the agent's reach (agent.limits {limits:?} grown by the radius and the widest object): nothing can ever touch it",
                    w.name
                ));
            }
        }
    }

    /// A warning when the agent's limits reach far past the walls' extent: by more than 1 m,
    /// and by more than the walls' extent itself on that axis.
    fn limits_beyond_walls(&self) -> Option<String> {
        let b = self.walls_extent()?;
        let l = self.agent.limits;
        let over = [b[0] - l[0], l[1] - b[1], b[2] - l[2], l[3] - b[3]];
        let extent = [b[1] - b[0], b[1] - b[0], b[3] - b[2], b[3] - b[2]];
        let far = (0..4).filter(|&k| over[k] > 1.0f64.max(extent[k])).count();
        (far > 0).then(|| {
            format!(
                "agent.limits: {:?} reach far beyond the walls (which span x {:.3}..{:.3} m, \
                 y {:.3}..{:.3} m); the planner works within the walls' extent",
                l, b[0], b[1], b[2], b[3]
            )
        })
    }

    /// Whether some place in the goal region holds the goal object's center with the object
    /// clear of every wall, up to the model's tolerance (objects can be moved, so they do not
    /// count): exactly, by the vertices of the region's free set ([`free_vertices`]), so a
    /// region the object fits at one point only counts. `true` when there is no goal object:
    /// that is a validation problem instead.
    fn goal_can_hold_goal_object(&self) -> bool {
        let Some(g) = self.goal_object() else {
            return true;
        };
        let world = World::new(self);
        let among_walls = CSpace::object_among_walls(&world, g, 0.0);
        let walls = Shifted::each(among_walls.obstacles(), Vec2::ZERO);
        let r = &self.goal;
        // Inset by rounding, so that the corners are inside the region by its own test.
        let corners = r.corners(1e-9).map(Vec2::from);
        let center = Vec2::from(r.center);
        walls
            .iter()
            .all(|w| w.clearance(center) >= -COLLISION_TOLERANCE)
            || !free_vertices(&corners, &walls, COLLISION_TOLERANCE).is_empty()
    }
}
