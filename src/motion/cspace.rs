//! The configuration space of one moving shape among fixed obstacles, exactly.
//!
//! For shapes that only translate, the set of agent positions where a moving part overlaps an
//! obstacle is the Minkowski sum of the obstacle and the reflected part: for rounded boxes, a
//! convex polygon core inflated by the sum of the corner radii. Planning for a point among these
//! C-obstacles is exact: a passage exactly as wide as the mover is a line of positions with
//! clearance 0, which a planner can follow.

use super::kept_cobstacles::KeptCObstacles;
use super::polygon::Polygon;
use crate::geometry::{
    COLLISION_TOLERANCE, Convex, Grasp, Mover, Obstacle, Vec2, World, nearest_on_segment,
};

/// Penetration the planners allow themselves (meters): half the model's tolerance, so that every
/// path they return passes the validator with room for rounding.
pub const PLAN_MARGIN: f64 = COLLISION_TOLERANCE / 2.0;

/// Side of the broad-phase buckets, meters. Every space builds its buckets, and an obstacle is
/// listed in every bucket within [`REACH`] of it, so small buckets cost more to build than they
/// save in tests: measured on O-Room, the Maze, maze-hard and generated route scenes, 0.25 m
/// took 2-11 % more instructions than 0.5 m, and 1 m at most 3 % fewer.
const BUCKET: f64 = 0.5;
/// How far [`CSpace::clearance`] looks, meters: it reports at most this.
const REACH: f64 = 0.5;

/// One configuration-space obstacle: agent positions within `radius` of `core` collide.
#[derive(Debug, Clone)]
pub struct CObstacle {
    pub core: Polygon,
    /// Inflation, meters.
    pub radius: f64,
    /// What the mover hits there.
    pub obstacle: Obstacle,
}

impl CObstacle {
    /// The positions of a moving convex `part`, carried at `offset` from the reference point,
    /// where it overlaps `shape` at `at`: `at - offset + (core of shape (+) reflected core of
    /// part)`, inflated by both radii.
    pub fn of(part: &Convex, offset: Vec2, shape: &Convex, at: Vec2, obstacle: Obstacle) -> Self {
        let reflected: Vec<Vec2> = part.core_vertices().into_iter().map(|v| -v).collect();
        Self {
            core: Polygon::minkowski(&shape.core_vertices(), at - offset, &reflected, Vec2::ZERO),
            radius: shape.radius() + part.radius(),
            obstacle,
        }
    }

    /// The point of this C-obstacle's outline nearest to `p` (`p` inside or outside): the nearest
    /// point of the core's boundary, then `radius` outward from it (away from `p` when `p` is
    /// inside the core, along the edge's outward normal when `p` is on the boundary).
    pub fn nearest_outline_point(&self, p: Vec2) -> Vec2 {
        let v = self.core.vertices();
        let mut best = (f64::INFINITY, p, Vec2::X);
        let n = v.len();
        if n == 0 {
            return p;
        }
        for i in 0..n {
            let (a, b) = (v[i], v[(i + 1) % n]);
            let q = nearest_on_segment(p, a, b);
            let d = (p - q).length();
            if d < best.0 {
                let e = b - a;
                let normal = if e.length() > 1e-12 {
                    Vec2::new(e.y, -e.x) / e.length()
                } else {
                    Vec2::X
                };
                best = (d, q, normal);
            }
        }
        let (d, q, normal) = best;
        let inside = self.core.signed_distance(p) < 0.0;
        let dir = if d < 1e-12 {
            normal
        } else if inside {
            (q - p) / d
        } else {
            (p - q) / d
        };
        q + dir * self.radius
    }

    /// Whether the straight motion from `p` to `q` penetrates this C-obstacle by at most
    /// `depth` meters ([`CSpace::segment_within`]'s test of one obstacle and piece).
    pub fn within(&self, p: Vec2, q: Vec2, depth: f64) -> bool {
        self.core.segment_at_least(p, q, self.radius - depth)
    }

    /// This C-obstacle shrunk by `d` meters (its radius first, then its core); `None` when it
    /// is thinner than that and vanishes.
    pub fn shrunk(&self, d: f64) -> Option<Self> {
        let (core, radius) = if self.radius >= d {
            (self.core.clone(), self.radius - d)
        } else {
            (self.core.shrunk(d - self.radius)?, 0.0)
        };
        Some(Self {
            core,
            radius,
            obstacle: self.obstacle,
        })
    }
}

/// The free space of one mover among walls and objects at fixed positions.
#[derive(Debug, Clone)]
pub struct CSpace {
    obstacles: Vec<CObstacle>,
    limits: [f64; 4],
    /// Broad phase: a dense grid of buckets from `grid_lo`, each listing the C-obstacles whose
    /// inflated bounds, grown by [`REACH`], touch it; bucket `k` is
    /// `members[starts[k]..starts[k + 1]]`.
    starts: Vec<u32>,
    members: Vec<u32>,
    grid_lo: Vec2,
    grid_w: i64,
    grid_h: i64,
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
        Self::ignoring_kept(world, objects, mover, ignored, None)
    }

    /// [`CSpace::ignoring`], taking its C-obstacles from `kept` where it has them (and keeping
    /// the new ones there): the same space, bit for bit.
    pub fn ignoring_kept(
        world: &World,
        objects: &[Vec2],
        mover: Mover,
        ignored: Option<usize>,
        mut kept: Option<&mut KeptCObstacles>,
    ) -> Self {
        let mut obstacles = Vec::new();
        for (part, offset, carried_part) in world.parts(mover, Vec2::ZERO) {
            let part_id = if carried_part { mover.carried() } else { None };
            for (obstacle, shape, c) in world.obstacles(objects, mover) {
                if matches!((obstacle, ignored), (Obstacle::Object(i), Some(j)) if i == j) {
                    continue;
                }
                obstacles.push(match kept.as_deref_mut() {
                    Some(k) => k.get(part_id, part, offset, shape, c, obstacle).clone(),
                    None => CObstacle::of(part, offset, shape, c, obstacle),
                });
            }
        }
        Self::from_obstacles(obstacles, world.limits())
    }

    /// The C-space of given C-obstacles within `limits` (`[x_min, x_max, y_min, y_max]`,
    /// meters): for a mover the [`World`] does not describe (an object alone, say).
    pub fn from_obstacles(obstacles: Vec<CObstacle>, limits: [f64; 4]) -> Self {
        // The grid covers every obstacle's inflated bounds; outside it nothing is near.
        let mut lo = Vec2::splat(f64::INFINITY);
        let mut hi = Vec2::splat(f64::NEG_INFINITY);
        for o in &obstacles {
            let (a, b) = o.core.bounds();
            lo = lo.min(a - Vec2::splat(o.radius + REACH));
            hi = hi.max(b + Vec2::splat(o.radius + REACH));
        }
        if !(lo.is_finite() && hi.is_finite()) {
            lo = Vec2::ZERO;
            hi = Vec2::ZERO;
        }
        let grid_w = (((hi.x - lo.x) / BUCKET).floor() as i64 + 1).clamp(1, 4096);
        let grid_h = (((hi.y - lo.y) / BUCKET).floor() as i64 + 1).clamp(1, 4096);
        let cell = |p: Vec2| {
            (
                ((p.x - lo.x) / BUCKET).floor() as i64,
                ((p.y - lo.y) / BUCKET).floor() as i64,
            )
        };
        // Each obstacle's range of buckets; counted, then filled in place.
        let ranges: Vec<_> = obstacles
            .iter()
            .map(|o| {
                let (a, b) = o.core.bounds();
                let grow = Vec2::splat(o.radius + REACH);
                let (c0, c1) = (cell(a - grow), cell(b + grow));
                (
                    c0.0.max(0)..=c1.0.min(grid_w - 1),
                    c0.1.max(0)..=c1.1.min(grid_h - 1),
                )
            })
            .collect();
        let cells = (grid_w * grid_h) as usize;
        let mut starts = vec![0u32; cells + 1];
        for (xs, ys) in &ranges {
            for x in xs.clone() {
                for y in ys.clone() {
                    starts[(y * grid_w + x) as usize + 1] += 1;
                }
            }
        }
        for k in 0..cells {
            starts[k + 1] += starts[k];
        }
        let mut fill = starts.clone();
        let mut members = vec![0u32; starts[cells] as usize];
        for (i, (xs, ys)) in ranges.iter().enumerate() {
            for x in xs.clone() {
                for y in ys.clone() {
                    let k = (y * grid_w + x) as usize;
                    members[fill[k] as usize] = i as u32;
                    fill[k] += 1;
                }
            }
        }
        Self {
            obstacles,
            limits,
            starts,
            members,
            grid_lo: lo,
            grid_w,
            grid_h,
        }
    }

    /// The C-space of object `o` moved alone among the walls (no agent, no other object),
    /// every C-obstacle shrunk by `shrink` meters, within the agent's limits grown by the reach
    /// of any carry of it (the agent's radius and the object's bounding radius) and `shrink`:
    /// a relaxation of every carry of `o`, so that what it cannot do, no carry can.
    pub fn object_among_walls(world: &World, o: usize, shrink: f64) -> Self {
        let object = world.object_shape(o);
        let grow = world.agent_shape().radius() + object.bounding_radius() + shrink;
        let [x0, x1, y0, y1] = world.limits();
        Self::from_obstacles(
            walls_for(world, object, shrink),
            [x0 - grow, x1 + grow, y0 - grow, y1 + grow],
        )
    }

    /// The C-space of object `o` moved alone (no agent) among the walls and the other objects at
    /// `objects`, within the agent's limits.
    pub fn object_alone(world: &World, objects: &[Vec2], o: usize) -> Self {
        let shape = world.object_shape(o);
        let mover = Mover::Carry(Grasp {
            object: o,
            offset: Vec2::ZERO,
        });
        let obstacles = world
            .obstacles(objects, mover)
            .map(|(id, s, at)| CObstacle::of(shape, Vec2::ZERO, s, at, id))
            .collect();
        Self::from_obstacles(obstacles, world.limits())
    }

    /// The C-space of the free agent among the walls alone (every object out of the way),
    /// every C-obstacle shrunk by `shrink` meters, within the agent's limits: a relaxation of
    /// every motion of the agent, free or carrying.
    pub fn agent_among_walls(world: &World, shrink: f64) -> Self {
        Self::from_obstacles(
            walls_for(world, world.agent_shape(), shrink),
            world.limits(),
        )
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

    /// The obstacles within [`REACH`] of the bucket of `p` (none outside the grid), by index
    /// in [`CSpace::obstacles`]: every obstacle `p` is inside of, among them.
    pub(super) fn near(&self, p: Vec2) -> &[u32] {
        let x = ((p.x - self.grid_lo.x) / BUCKET).floor() as i64;
        let y = ((p.y - self.grid_lo.y) / BUCKET).floor() as i64;
        if x < 0 || y < 0 || x >= self.grid_w || y >= self.grid_h {
            return &[];
        }
        let k = (y * self.grid_w + x) as usize;
        &self.members[self.starts[k] as usize..self.starts[k + 1] as usize]
    }

    /// Clearance of position `p`: the signed distance of the mover to the nearest obstacle, capped
    /// at [`REACH`], with what is nearest. Limits not included.
    pub fn clearance(&self, p: Vec2) -> (f64, Option<Obstacle>) {
        match self.nearest(p) {
            Some((d, o)) if d < REACH => (d, Some(o.obstacle)),
            _ => (REACH, None),
        }
    }

    /// The C-obstacle nearest to `p` among those within [`REACH`] of its bucket (when `p` is
    /// inside some, the deepest), with the mover's signed distance to it; the first of equals.
    pub fn nearest(&self, p: Vec2) -> Option<(f64, &CObstacle)> {
        let mut best: Option<(f64, &CObstacle)> = None;
        for &i in self.near(p) {
            let o = &self.obstacles[i as usize];
            let d = o.core.signed_distance(p) - o.radius;
            if best.is_none_or(|(b, _)| d < b) {
                best = Some((d, o));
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
        self.segment_within(a, b, PLAN_MARGIN)
    }

    /// Whether the straight motion from `a` to `b` stays within the limits and penetrates no
    /// C-obstacle deeper than `depth` meters (`0 <= depth <= PLAN_MARGIN`).
    pub fn segment_within(&self, a: Vec2, b: Vec2, depth: f64) -> bool {
        if !self.within_limits(a) || !self.within_limits(b) {
            return false;
        }
        // A bucket lists every obstacle within REACH of it, so a piece no longer than REACH /
        // 2 is fully covered by the bucket of its midpoint.
        pieces(a, b).all(|(p, q)| {
            self.near((p + q) / 2.0).iter().all(|&i| {
                let o = &self.obstacles[i as usize];
                o.within(p, q, depth)
            })
        })
    }
}

/// The pieces [`CSpace::segment_within`] tests the segment `a`-`b` in: equal parts no longer
/// than half of [`REACH`], as pairs of ends.
pub(super) fn pieces(a: Vec2, b: Vec2) -> impl Iterator<Item = (Vec2, Vec2)> {
    let len = (b - a).length();
    let pieces = ((len / (REACH / 2.0)).ceil() as usize).max(1);
    (0..pieces).map(move |k| {
        let p = a + (b - a) * (k as f64 / pieces as f64);
        let q = a + (b - a) * ((k + 1) as f64 / pieces as f64);
        (p, q)
    })
}

/// The walls' C-obstacles for `mover` alone (no offset), each shrunk by `shrink` meters (those
/// thinner than that left out).
fn walls_for(world: &World, mover: &Convex, shrink: f64) -> Vec<CObstacle> {
    world
        .walls()
        .enumerate()
        .filter_map(|(i, (wall, c))| {
            CObstacle::of(mover, Vec2::ZERO, wall, c, Obstacle::Wall(i)).shrunk(shrink)
        })
        .collect()
}
