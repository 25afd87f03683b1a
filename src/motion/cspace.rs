//! The configuration space of one moving shape among fixed obstacles, exactly.
//!
//! For shapes that only translate, the set of agent positions where a moving part overlaps an
//! obstacle is the Minkowski sum of the obstacle and the reflected part: for rounded boxes, a
//! convex polygon core inflated by the sum of the corner radii. Planning for a point among these
//! C-obstacles is exact: a passage exactly as wide as the mover is a line of positions with
//! clearance 0, which a planner can follow.

use super::polygon::Polygon;
use crate::geometry::{COLLISION_TOLERANCE, Mover, Obstacle, Vec2, World};

/// Penetration the planners allow themselves (meters): half the model's tolerance, so that every
/// path they return passes the validator with room for rounding.
pub const PLAN_MARGIN: f64 = COLLISION_TOLERANCE / 2.0;

/// Side of the broad-phase buckets, meters.
const BUCKET: f64 = 0.5;

/// One configuration-space obstacle: agent positions within `radius` of `core` collide.
#[derive(Debug, Clone)]
pub struct CObstacle {
    pub core: Polygon,
    /// Inflation, meters.
    pub radius: f64,
    /// What the mover hits there.
    pub obstacle: Obstacle,
}

/// The free space of one mover among walls and objects at fixed positions.
#[derive(Debug, Clone)]
pub struct CSpace {
    obstacles: Vec<CObstacle>,
    limits: [f64; 4],
    /// Broad phase: bucket (ix, iy) -> indices of C-obstacles whose inflated bounds touch it.
    buckets: std::collections::HashMap<(i64, i64), Vec<usize>>,
}

fn bucket_of(p: Vec2) -> (i64, i64) {
    ((p.x / BUCKET).floor() as i64, (p.y / BUCKET).floor() as i64)
}

impl CSpace {
    /// The C-space of `mover` with the objects at `objects` (the carried one is ignored as an
    /// obstacle).
    pub fn new(world: &World, objects: &[Vec2], mover: Mover) -> Self {
        Self::ignoring(world, objects, mover, None)
    }

    /// [`CSpace::new`] with one more object left out of the obstacles (e.g. the object the agent
    /// is heading for).
    pub fn ignoring(world: &World, objects: &[Vec2], mover: Mover, ignored: Option<usize>) -> Self {
        let mut obstacles = Vec::new();
        for (part, offset, _) in world.parts(mover, Vec2::ZERO) {
            // Reflected part: positions p with part at p + offset overlapping obstacle at c are
            // p in c - offset + (core_obstacle (+) -core_part).
            let reflected: Vec<Vec2> = part.core_vertices().into_iter().map(|v| -v).collect();
            for (obstacle, shape, c) in world.obstacles(objects, mover) {
                if matches!((obstacle, ignored), (Obstacle::Object(i), Some(j)) if i == j) {
                    continue;
                }
                let core =
                    Polygon::minkowski(&shape.core_vertices(), c - offset, &reflected, Vec2::ZERO);
                obstacles.push(CObstacle {
                    core,
                    radius: shape.radius() + part.radius(),
                    obstacle,
                });
            }
        }
        let mut buckets: std::collections::HashMap<(i64, i64), Vec<usize>> =
            std::collections::HashMap::new();
        for (i, o) in obstacles.iter().enumerate() {
            let (lo, hi) = o.core.bounds();
            let grow = Vec2::splat(o.radius + 1e-9);
            let (b0, b1) = (bucket_of(lo - grow), bucket_of(hi + grow));
            for x in b0.0..=b1.0 {
                for y in b0.1..=b1.1 {
                    buckets.entry((x, y)).or_default().push(i);
                }
            }
        }
        Self {
            obstacles,
            limits: world.limits(),
            buckets,
        }
    }

    /// The C-obstacles.
    pub fn obstacles(&self) -> &[CObstacle] {
        &self.obstacles
    }

    /// Whether `p` is inside the agent's workspace limits.
    pub fn within_limits(&self, p: Vec2) -> bool {
        let [x0, x1, y0, y1] = self.limits;
        p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1
    }

    /// The workspace limits `[x_min, x_max, y_min, y_max]`.
    pub fn limits(&self) -> [f64; 4] {
        self.limits
    }

    fn candidates(&self, lo: Vec2, hi: Vec2) -> Vec<usize> {
        let (b0, b1) = (bucket_of(lo), bucket_of(hi));
        let mut out: Vec<usize> = Vec::new();
        for x in b0.0..=b1.0 {
            for y in b0.1..=b1.1 {
                if let Some(v) = self.buckets.get(&(x, y)) {
                    out.extend_from_slice(v);
                }
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    /// Clearance of position `p`: the signed distance of the mover to the nearest obstacle, capped
    /// at the broad-phase reach (about half a meter), with what is nearest. Limits not included.
    pub fn clearance(&self, p: Vec2) -> (f64, Option<Obstacle>) {
        let mut best = (BUCKET, None);
        let reach = Vec2::splat(BUCKET);
        for i in self.candidates(p - reach, p + reach) {
            let o = &self.obstacles[i];
            let d = o.core.signed_distance(p) - o.radius;
            if d < best.0 {
                best = (d, Some(o.obstacle));
            }
        }
        best
    }

    /// Whether the mover at `p` is free (within the limits, penetrating nothing beyond
    /// [`PLAN_MARGIN`]).
    pub fn is_free(&self, p: Vec2) -> bool {
        self.within_limits(p) && self.clearance(p).0 >= -PLAN_MARGIN
    }

    /// Whether the straight motion from `a` to `b` is free, exactly.
    pub fn segment_free(&self, a: Vec2, b: Vec2) -> bool {
        if !self.within_limits(a) || !self.within_limits(b) {
            return false;
        }
        let lo = a.min(b) - Vec2::splat(1e-9);
        let hi = a.max(b) + Vec2::splat(1e-9);
        self.candidates(lo, hi).into_iter().all(|i| {
            let o = &self.obstacles[i];
            o.core.segment_distance(a, b) - o.radius >= -PLAN_MARGIN
        })
    }
}
