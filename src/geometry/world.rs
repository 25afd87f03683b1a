//! The collision world of one puzzle: static walls, the movable objects' shapes and the agent,
//! built once, queried with the objects' current positions.

use parry2d_f64::math::Vec2;

use super::COLLISION_TOLERANCE;
use super::RoundedBox;
use super::shape::{Convex, SignedDistance};

/// What a query ran into.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Obstacle {
    /// The wall with this index (the puzzle's walls, in order).
    Wall(usize),
    /// The movable object with this index (the puzzle's objects, in order).
    Object(usize),
    /// The agent's workspace limits.
    Limits,
}

/// A grasp: object `object` is rigidly attached with its center at `agent + offset` (meters).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grasp {
    pub object: usize,
    pub offset: Vec2,
}

/// The shape that moves with the agent: the free disk, or the disk plus a carried object
/// (a compound of two convex parts).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Mover {
    Free,
    Carry(Grasp),
}

impl Mover {
    /// The carried object's index, if any.
    pub fn carried(&self) -> Option<usize> {
        match self {
            Mover::Free => None,
            Mover::Carry(g) => Some(g.object),
        }
    }
}

/// The nearest obstacle to a moving shape.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clearance {
    /// Signed distance (meters) and the normal pointing from the obstacle to the mover.
    pub sd: SignedDistance,
    pub obstacle: Obstacle,
    /// Whether the agent disk (`false`) or the carried object (`true`) is nearest.
    pub carried_part: bool,
}

/// The collision world, built once per puzzle.
#[derive(Debug, Clone)]
pub struct World {
    walls: Vec<Convex>,
    wall_centers: Vec<Vec2>,
    objects: Vec<Convex>,
    agent: Convex,
    limits: [f64; 4],
}

impl World {
    /// Builds the world of static `walls`, movable `objects` (their shapes at their start, the
    /// index of each is its [`Obstacle::Object`] index) and an agent disk of `agent_radius`
    /// meters confined to `limits` (`[x_min, x_max, y_min, y_max]`, meters). The shapes need not
    /// be valid; queries on invalid ones return meaningless but finite-or-NaN numbers and never
    /// panic. A puzzle's world is `World::new(&puzzle)`.
    pub fn build<'a>(
        walls: impl IntoIterator<Item = &'a RoundedBox>,
        objects: impl IntoIterator<Item = &'a RoundedBox>,
        agent_radius: f64,
        limits: [f64; 4],
    ) -> Self {
        let walls: Vec<&RoundedBox> = walls.into_iter().collect();
        Self {
            wall_centers: walls.iter().map(|w| Vec2::from(w.center)).collect(),
            walls: walls.into_iter().map(Convex::rounded_box).collect(),
            objects: objects.into_iter().map(Convex::rounded_box).collect(),
            agent: Convex::disk(agent_radius),
            limits,
        }
    }

    /// Number of movable objects.
    pub fn object_count(&self) -> usize {
        self.objects.len()
    }

    /// The agent disk's shape.
    pub fn agent_shape(&self) -> &Convex {
        &self.agent
    }

    /// The shape of object `i`, centered on its origin.
    pub fn object_shape(&self, i: usize) -> &Convex {
        &self.objects[i]
    }

    /// Object `i`'s reach, meters: its bounding radius plus the agent's radius, the farthest the
    /// agent's center can be from the object's while the two touch.
    pub fn reach(&self, i: usize) -> f64 {
        self.object_shape(i).bounding_radius() + self.agent_shape().radius()
    }

    /// The walls' shapes and centers.
    pub fn walls(&self) -> impl Iterator<Item = (&Convex, Vec2)> {
        self.walls.iter().zip(self.wall_centers.iter().copied())
    }

    /// The agent's workspace limits `[x_min, x_max, y_min, y_max]`, meters.
    pub fn limits(&self) -> [f64; 4] {
        self.limits
    }

    /// Whether the agent center `p` is inside the workspace limits.
    pub fn within_limits(&self, p: Vec2) -> bool {
        let [x0, x1, y0, y1] = self.limits;
        p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1
    }

    /// The moving parts of `mover` with the agent at `p`: (shape, position, is carried part).
    pub fn parts(&self, mover: Mover, p: Vec2) -> impl Iterator<Item = (&Convex, Vec2, bool)> {
        let carried = match mover {
            Mover::Free => None,
            Mover::Carry(g) => self.objects.get(g.object).map(|s| (s, p + g.offset, true)),
        };
        std::iter::once((&self.agent, p, false)).chain(carried)
    }

    /// Every obstacle the mover can hit, with its shape and position: all walls and every object
    /// but the carried one, at `objects` (one position per object).
    pub fn obstacles<'a>(
        &'a self,
        objects: &'a [Vec2],
        mover: Mover,
    ) -> impl Iterator<Item = (Obstacle, &'a Convex, Vec2)> + 'a {
        let carried = mover.carried();
        let walls = self
            .walls()
            .enumerate()
            .map(|(i, (s, c))| (Obstacle::Wall(i), s, c));
        let objs = self
            .objects
            .iter()
            .zip(objects.iter().copied())
            .enumerate()
            .filter(move |(i, _)| Some(*i) != carried)
            .map(|(i, (s, c))| (Obstacle::Object(i), s, c));
        walls.chain(objs)
    }

    /// The nearest obstacle to the mover with the agent at `p` (limits not included). `None` when
    /// the scene has no obstacle at all.
    pub fn clearance(&self, objects: &[Vec2], mover: Mover, p: Vec2) -> Option<Clearance> {
        let mut best: Option<Clearance> = None;
        for (part, at, carried_part) in self.parts(mover, p) {
            for (obstacle, shape, c) in self.obstacles(objects, mover) {
                let sd = part.distance(at, shape, c);
                if best.is_none_or(|b| sd.distance < b.sd.distance) {
                    best = Some(Clearance {
                        sd,
                        obstacle,
                        carried_part,
                    });
                }
            }
        }
        best
    }

    /// The first obstacle the mover penetrates by more than [`COLLISION_TOLERANCE`] with the agent
    /// at `p`, or [`Obstacle::Limits`] when `p` is outside the workspace; `None` when free.
    pub fn collision(&self, objects: &[Vec2], mover: Mover, p: Vec2) -> Option<Obstacle> {
        if !self.within_limits(p) {
            return Some(Obstacle::Limits);
        }
        self.penetration_beyond(objects, mover, p, COLLISION_TOLERANCE)
    }

    /// The first obstacle the mover penetrates by more than `depth` meters (`>= 0`) with the
    /// agent at `p`, limits not included; `None` when there is none.
    pub fn penetration_beyond(
        &self,
        objects: &[Vec2],
        mover: Mover,
        p: Vec2,
        depth: f64,
    ) -> Option<Obstacle> {
        for (part, at, _) in self.parts(mover, p) {
            for (obstacle, shape, c) in self.obstacles(objects, mover) {
                // Cheap reject: the bounds are apart.
                if part.distance_lower_bound(at, shape, c) >= -depth {
                    continue;
                }
                if part.distance(at, shape, c).distance < -depth {
                    return Some(obstacle);
                }
            }
        }
        None
    }

    /// Signed distance between the agent disk at `p` and object `i` at `at`; the agent can pick
    /// the object when this is within [`COLLISION_TOLERANCE`] of zero.
    pub fn touch_distance(&self, p: Vec2, i: usize, at: Vec2) -> SignedDistance {
        self.agent.distance(p, &self.objects[i], at)
    }

    /// Whether the agent at `p` touches object `i` at `at` (|distance| within the tolerance).
    pub fn touches(&self, p: Vec2, i: usize, at: Vec2) -> bool {
        self.touch_distance(p, i, at).distance.abs() <= COLLISION_TOLERANCE
    }

    /// Line of sight from `a` to `b` (the paper's v_o, v_g): the segment penetrates no wall and no
    /// object other than those in `ignore` by more than the tolerance.
    pub fn line_of_sight(&self, objects: &[Vec2], a: Vec2, b: Vec2, ignore: &[usize]) -> bool {
        let ray = Convex::segment(Vec2::ZERO, b - a);
        let len = (b - a).length();
        self.obstacles(objects, Mover::Free)
            .filter(|(o, _, _)| !matches!(o, Obstacle::Object(i) if ignore.contains(i)))
            .all(|(_, shape, c)| {
                // Reject: the obstacle's bounding disk is far from the segment's.
                let mid = a + (b - a) / 2.0;
                if (mid - c).length() > len / 2.0 + shape.bounding_radius() + 1e-9 {
                    return true;
                }
                // Reject: the segment misses the obstacle's bounding box (the shape lies in it,
                // so the segment penetrates nothing).
                if segment_misses_box(a - c, b - c, shape.aabb_half_extents() + Vec2::splat(1e-9)) {
                    return true;
                }
                ray.distance(a, shape, c).distance >= -COLLISION_TOLERANCE
            })
    }

    /// Object `i`'s collision with walls and other objects at `objects`: the first obstacle it
    /// penetrates by more than the tolerance.
    pub fn object_collision(&self, objects: &[Vec2], i: usize) -> Option<Obstacle> {
        let me = &self.objects[i];
        let at = objects[i];
        self.obstacles(
            objects,
            Mover::Carry(Grasp {
                object: i,
                offset: Vec2::ZERO,
            }),
        )
        .find(|(_, shape, c)| {
            me.distance_lower_bound(at, shape, *c) < -COLLISION_TOLERANCE
                && me.distance(at, shape, *c).distance < -COLLISION_TOLERANCE
        })
        .map(|(o, _, _)| o)
    }
}

/// Whether the segment `a`-`b` misses the axis-aligned box of half extents `h` around the
/// origin, by the separating axes of a segment and a box: the two box axes and the segment's
/// normal.
fn segment_misses_box(a: Vec2, b: Vec2, h: Vec2) -> bool {
    let mid = (a + b) / 2.0;
    let half = (b - a) / 2.0;
    mid.x.abs() > h.x + half.x.abs()
        || mid.y.abs() > h.y + half.y.abs()
        || mid.perp_dot(half).abs() > h.x * half.y.abs() + h.y * half.x.abs()
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};

    use super::*;

    /// The box test agrees with sampling the segment finely: a segment it calls missing has no
    /// sample in the box, and one with a sample in the box is never called missing.
    #[test]
    fn a_segment_misses_a_box_exactly_when_no_point_of_it_is_inside() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(3);
        let (mut missed, mut hit) = (0, 0);
        for _ in 0..5000 {
            let h = Vec2::new(rng.random_range(0.01..1.0), rng.random_range(0.01..1.0));
            let p = |rng: &mut rand::rngs::StdRng| {
                Vec2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0))
            };
            let (a, b) = (p(&mut rng), p(&mut rng));
            let inside = (0..=2000).any(|k| {
                let q = a + (b - a) * (k as f64 / 2000.0);
                q.x.abs() <= h.x && q.y.abs() <= h.y
            });
            if segment_misses_box(a, b, h) {
                assert!(!inside, "{a} {b} {h}");
                missed += 1;
            } else if inside {
                hit += 1;
            }
        }
        assert!(missed > 1000 && hit > 1000, "{missed} {hit}");
    }
}
