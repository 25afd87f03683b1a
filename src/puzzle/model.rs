//! The puzzle model: what a sequential manipulation puzzle is, independent of any file format.
//!
//! Units are meters and radians; the world frame has x to the right and y up. Everything is
//! planar: the agent is a disk that translates, objects and walls are rounded boxes.

use serde::{Deserialize, Serialize};

/// An RGB colour with components in `[0, 1]`.
pub type Color = [f64; 3];

pub use crate::geometry::RoundedBox;

/// A static obstacle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Wall {
    /// Unique among walls and objects.
    pub name: String,
    pub shape: RoundedBox,
    pub color: Color,
}

/// A movable object: the agent can pick it by touching it and carry it at that offset.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Object {
    /// Unique among walls and objects.
    pub name: String,
    /// The object's shape at its start position.
    pub shape: RoundedBox,
    pub color: Color,
    /// Exactly one object of a puzzle is the goal object.
    pub goal: bool,
}

/// The agent: a disk that translates in x and y.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Agent {
    /// Disk radius, meters.
    pub radius: f64,
    /// Start position of the disk's center, meters.
    pub start: [f64; 2],
    /// Workspace limits of the disk's center: `[x_min, x_max, y_min, y_max]`, meters.
    pub limits: [f64; 4],
}

impl Agent {
    /// Whether `p` lies inside the workspace limits (boundary included).
    pub fn within_limits(&self, p: [f64; 2]) -> bool {
        let [x0, x1, y0, y1] = self.limits;
        p[0] >= x0 && p[0] <= x1 && p[1] >= y0 && p[1] <= y1
    }
}

/// The goal region: a rectangle. The goal holds when the goal object's center lies inside it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GoalRegion {
    /// Center, meters.
    pub center: [f64; 2],
    /// Extents along the region's own axes, meters.
    pub size: [f64; 2],
    /// Orientation, radians (counter-clockwise).
    pub angle: f64,
}

impl GoalRegion {
    /// Whether point `p` lies inside the region (boundary included).
    pub fn contains(&self, p: [f64; 2]) -> bool {
        let (s, c) = self.angle.sin_cos();
        let dx = p[0] - self.center[0];
        let dy = p[1] - self.center[1];
        let lx = c * dx + s * dy;
        let ly = -s * dx + c * dy;
        lx.abs() <= self.size[0] / 2.0 && ly.abs() <= self.size[1] / 2.0
    }

    /// The region's corners, counter-clockwise from the one at its own (-x, -y), with each side
    /// moved `inset` meters inward (not past the center), meters. An inset of 1e-9 keeps
    /// corners computed through the rotation inside the region by [`GoalRegion::contains`].
    pub fn corners(&self, inset: f64) -> [[f64; 2]; 4] {
        let (s, c) = self.angle.sin_cos();
        let hx = (self.size[0] / 2.0 - inset).max(0.0);
        let hy = (self.size[1] / 2.0 - inset).max(0.0);
        [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)].map(|(x, y)| {
            [
                self.center[0] + c * x - s * y,
                self.center[1] + s * x + c * y,
            ]
        })
    }

    /// The axis-aligned box that bounds the region: `[x_min, x_max, y_min, y_max]`, meters.
    pub fn aabb(&self) -> [f64; 4] {
        crate::geometry::rotated_aabb(self.center, self.size, self.angle)
    }
}

/// A human-demonstrated subgoal (the paper's Hum): a position, optionally for one object.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HumSubgoal {
    /// Where the object's center should be put, meters.
    pub position: [f64; 2],
    /// The object this subgoal is meant for; `None` means any object.
    pub object: Option<String>,
    /// How the object was held when it was put there, as a demonstration records it: the
    /// object's center minus the agent's, meters (a plan carry's `grasp`). The search tries
    /// this grasp first for the subgoal; `None`: no preference.
    #[serde(default)]
    pub grasp: Option<[f64; 2]>,
}

/// A whole puzzle. Build one with a loader or by hand, then call
/// [`Puzzle::validate`](crate::puzzle::Puzzle::validate) before planning with it. Serialised
/// as plain JSON by `subgoal import --json` (the files themselves are TOML or `.g`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Puzzle {
    /// A short human-readable name.
    pub name: String,
    /// Free text describing the puzzle; may be empty.
    pub description: String,
    pub agent: Agent,
    pub goal: GoalRegion,
    pub walls: Vec<Wall>,
    pub objects: Vec<Object>,
    /// Ordered human-demonstrated subgoals.
    pub hum_subgoals: Vec<HumSubgoal>,
}

impl Puzzle {
    /// Index of the goal object, if there is exactly one.
    pub fn goal_object(&self) -> Option<usize> {
        let mut it = self.objects.iter().enumerate().filter(|(_, o)| o.goal);
        match (it.next(), it.next()) {
            (Some((i, _)), None) => Some(i),
            _ => None,
        }
    }

    /// The region the agent can work in: the workspace limits cut to the walls' extent (where
    /// there are walls), `[x_min, x_max, y_min, y_max]`, meters.
    pub fn bounds(&self) -> [f64; 4] {
        let [mut x0, mut x1, mut y0, mut y1] = self.agent.limits;
        if let Some([lx, hx, ly, hy]) = self.walls_extent() {
            x0 = x0.max(lx);
            x1 = x1.min(hx).max(x0);
            y0 = y0.max(ly);
            y1 = y1.min(hy).max(y0);
        }
        [x0, x1, y0, y1]
    }

    /// The box bounding every wall, `[x_min, x_max, y_min, y_max]`, meters; `None` without
    /// walls.
    pub fn walls_extent(&self) -> Option<[f64; 4]> {
        self.walls.iter().map(|w| w.shape.aabb()).reduce(|b, a| {
            [
                b[0].min(a[0]),
                b[1].max(a[1]),
                b[2].min(a[2]),
                b[3].max(a[3]),
            ]
        })
    }

    /// Index of the object called `name`.
    pub fn object_index(&self, name: &str) -> Option<usize> {
        self.objects.iter().position(|o| o.name == name)
    }
}
