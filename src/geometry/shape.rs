//! Convex planar shapes as a core (point, segment or box) inflated by a radius, and their
//! signed distance.
//!
//! Every shape of the model is such a shape: a disk is a point core with the disk's radius, a
//! rounded box is a box core of half extents `size / 2 - radius` inflated by `radius`. Splitting
//! off the radius keeps every query on sharp cores, where it is exact (parry2d's point
//! projections, and the closed form of [`super::core_distance`] between two cores), and the
//! rounding is added analytically.

use parry2d_f64::math::{Pose, Vec2};
use parry2d_f64::shape::{Ball, Cuboid, Segment, Shape};

use super::RoundedBox;
use super::core_distance::{CorePolygon, core_distance};

/// Half extents below this are treated as zero (the core degenerates to a segment or point).
const DEGENERATE: f64 = 1e-12;

/// The sharp core of a [`Convex`].
#[derive(Debug, Clone)]
enum Core {
    /// A single point: the shape is a disk.
    Point,
    /// A segment, in the shape's local frame: the shape is a stadium.
    Segment(Segment),
    /// A box, in the shape's local frame.
    Cuboid(Cuboid),
}

/// A convex shape in its local frame: the set of points within `radius` of a core.
///
/// Invariant: `radius >= 0`; the core is centered on the local origin and rotated by `angle`
/// radians when placed in the world.
#[derive(Debug, Clone)]
pub struct Convex {
    core: Core,
    /// Rotation of the local frame relative to the world, radians.
    angle: f64,
    /// `(cos angle, sin angle)`.
    rot: Vec2,
    /// Inflation radius, meters.
    radius: f64,
    /// [`Convex::bounding_radius`] and [`Convex::aabb_half_extents`], computed once.
    bounding: f64,
    half: Vec2,
}

/// The signed distance between two shapes and the direction that separates them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignedDistance {
    /// Positive when apart, zero when touching, negative when penetrating (meters).
    pub distance: f64,
    /// Unit vector pointing from the second shape towards the first: moving the first shape
    /// along it increases the distance.
    pub normal: Vec2,
}

impl Convex {
    /// A disk of the given radius.
    pub fn disk(radius: f64) -> Self {
        Self::bounded(Core::Point, 0.0, radius)
    }

    /// The shape of a rounded box, centered on the local origin.
    pub fn rounded_box(b: &RoundedBox) -> Self {
        let hx = (b.size[0] / 2.0 - b.radius).max(0.0);
        let hy = (b.size[1] / 2.0 - b.radius).max(0.0);
        let core = match (hx > DEGENERATE, hy > DEGENERATE) {
            (false, false) => Core::Point,
            (true, false) => Core::Segment(Segment::new(Vec2::new(-hx, 0.0), Vec2::new(hx, 0.0))),
            (false, true) => Core::Segment(Segment::new(Vec2::new(0.0, -hy), Vec2::new(0.0, hy))),
            (true, true) => Core::Cuboid(Cuboid::new(Vec2::new(hx, hy))),
        };
        Self::bounded(core, b.angle, b.radius)
    }

    /// A segment between two points given relative to the local origin (a thin ray for line of
    /// sight).
    pub fn segment(a: Vec2, b: Vec2) -> Self {
        Self::bounded(Core::Segment(Segment::new(a, b)), 0.0, 0.0)
    }

    /// The shape of `core` rotated by `angle` radians and inflated by `radius` meters, with its
    /// bounds.
    fn bounded(core: Core, angle: f64, radius: f64) -> Self {
        let rot = if angle == 0.0 {
            Vec2::X
        } else {
            Vec2::new(angle.cos(), angle.sin())
        };
        let mut shape = Self {
            core,
            angle,
            rot,
            radius,
            bounding: 0.0,
            half: Vec2::ZERO,
        };
        shape.bounding = shape.compute_bounding_radius();
        shape.half = shape.compute_aabb_half_extents();
        shape
    }

    /// The inflation radius, meters.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The core's vertices relative to the shape's center, rotated into the world frame,
    /// counter-clockwise: one for a disk, two for a stadium, four for a box.
    pub fn core_vertices(&self) -> Vec<Vec2> {
        let turn = |v| self.turn(v);
        match &self.core {
            Core::Point => vec![Vec2::ZERO],
            Core::Segment(s) => vec![turn(s.a), turn(s.b)],
            Core::Cuboid(c) => {
                let h = c.half_extents;
                vec![
                    turn(Vec2::new(-h.x, -h.y)),
                    turn(Vec2::new(h.x, -h.y)),
                    turn(Vec2::new(h.x, h.y)),
                    turn(Vec2::new(-h.x, h.y)),
                ]
            }
        }
    }

    /// Radius of the smallest disk around the local origin that contains the shape.
    pub fn bounding_radius(&self) -> f64 {
        self.bounding
    }

    fn compute_bounding_radius(&self) -> f64 {
        let core = match &self.core {
            Core::Point => 0.0,
            Core::Segment(s) => s.a.length().max(s.b.length()),
            Core::Cuboid(c) => c.half_extents.length(),
        };
        core + self.radius
    }

    /// Half extents of the smallest axis-aligned box around the local origin that contains the
    /// shape as placed in the world (rotation included), meters.
    pub fn aabb_half_extents(&self) -> Vec2 {
        self.half
    }

    fn compute_aabb_half_extents(&self) -> Vec2 {
        let (c, s) = (self.rot.x.abs(), self.rot.y.abs());
        let core = match &self.core {
            Core::Point => Vec2::ZERO,
            Core::Segment(seg) => {
                let r = |v: Vec2| {
                    Vec2::new(
                        (self.rot.x * v.x - self.rot.y * v.y).abs(),
                        (self.rot.y * v.x + self.rot.x * v.y).abs(),
                    )
                };
                r(seg.a).max(r(seg.b))
            }
            Core::Cuboid(b) => {
                let h = b.half_extents;
                Vec2::new(c * h.x + s * h.y, s * h.x + c * h.y)
            }
        };
        core + Vec2::splat(self.radius)
    }

    /// A lower bound on the signed distance between `self` at `at` and `other` at `other_at`
    /// (meters), from bounding disks and, when they are apart, axis-aligned bounding boxes; no
    /// distance query. The signed distance is at least this.
    pub fn distance_lower_bound(&self, at: Vec2, other: &Convex, other_at: Vec2) -> f64 {
        super::PairBound::new(self, other).lower_bound(at - other_at)
    }

    fn pose(&self, at: Vec2) -> Pose {
        Pose::new(at, self.angle)
    }

    fn core_shape(&self) -> Option<&dyn Shape> {
        match &self.core {
            Core::Point => None,
            Core::Segment(s) => Some(s),
            Core::Cuboid(c) => Some(c),
        }
    }

    /// Signed distance from point `p` to this shape placed at `at`, with the outward normal at
    /// the nearest boundary point.
    pub fn point_distance(&self, at: Vec2, p: Vec2) -> SignedDistance {
        self.point_distance_inflated(at, p, self.radius)
    }

    /// [`Convex::point_distance`] with the core inflated by `radius` instead of the shape's own.
    fn point_distance_inflated(&self, at: Vec2, p: Vec2, radius: f64) -> SignedDistance {
        if let Core::Cuboid(c) = &self.core {
            return self.box_point_distance(c.half_extents, at, p, radius);
        }
        let (core, normal) = match self.core_shape() {
            None => signed_from_delta(p - at, 0.0),
            Some(shape) => {
                let proj = shape.project_point(&self.pose(at), p, false);
                let delta = p - proj.point;
                let len = delta.length();
                if proj.is_inside {
                    let n = if len > 0.0 {
                        -delta / len
                    } else {
                        fallback_normal(at, p)
                    };
                    (-len, n)
                } else if len > 0.0 {
                    (len, delta / len)
                } else {
                    (0.0, fallback_normal(at, p))
                }
            }
        };
        SignedDistance {
            distance: core - radius,
            normal,
        }
    }

    /// [`Convex::point_distance`] for a box core of half extents `h`, in closed form: in the
    /// box's frame, outside the distance to the nearest boundary point, inside minus the
    /// distance to the nearest side (the normal along that side's axis, x on a tie).
    fn box_point_distance(&self, h: Vec2, at: Vec2, p: Vec2, radius: f64) -> SignedDistance {
        let (sin, cos) = (self.rot.y, self.rot.x);
        let d = p - at;
        let local = Vec2::new(cos * d.x + sin * d.y, -sin * d.x + cos * d.y);
        let sign = Vec2::new(
            if local.x < 0.0 { -1.0 } else { 1.0 },
            if local.y < 0.0 { -1.0 } else { 1.0 },
        );
        let q = Vec2::new(local.x.abs() - h.x, local.y.abs() - h.y);
        let (core, n) = if q.x > 0.0 || q.y > 0.0 {
            let out = Vec2::new(q.x.max(0.0) * sign.x, q.y.max(0.0) * sign.y);
            let len = out.length();
            (len, out / len)
        } else if q.x >= q.y {
            (q.x, Vec2::new(sign.x, 0.0))
        } else {
            (q.y, Vec2::new(0.0, sign.y))
        };
        SignedDistance {
            distance: core - radius,
            normal: Vec2::new(cos * n.x - sin * n.y, sin * n.x + cos * n.y),
        }
    }

    /// Signed distance between `self` placed at `a_at` and `other` placed at `b_at`.
    pub fn distance(&self, a_at: Vec2, other: &Convex, b_at: Vec2) -> SignedDistance {
        let inflate = self.radius + other.radius;
        let core = match (&self.core, &other.core) {
            (Core::Point, Core::Point) => {
                let (d, n) = signed_from_delta(a_at - b_at, 0.0);
                SignedDistance {
                    distance: d,
                    normal: n,
                }
            }
            (Core::Point, _) => other.point_distance_inflated(b_at, a_at, 0.0),
            (_, Core::Point) => {
                let sd = self.point_distance_inflated(a_at, b_at, 0.0);
                SignedDistance {
                    distance: sd.distance,
                    normal: -sd.normal,
                }
            }
            _ => {
                let (distance, normal) =
                    core_distance(&self.placed_core(a_at), &other.placed_core(b_at));
                SignedDistance { distance, normal }
            }
        };
        SignedDistance {
            distance: core.distance - inflate,
            normal: core.normal,
        }
    }

    /// `v` rotated by the shape's angle, with the rotation kept at construction (no sine and
    /// cosine per call).
    fn turn(&self, v: Vec2) -> Vec2 {
        let r = self.rot;
        Vec2::new(r.x * v.x - r.y * v.y, r.y * v.x + r.x * v.y)
    }

    /// The sharp core placed at `at` in the world (a point core as the segment from `at` to
    /// itself; [`Convex::distance`] handles point cores before it needs one).
    fn placed_core(&self, at: Vec2) -> CorePolygon {
        match &self.core {
            Core::Point => CorePolygon::segment(at, at),
            Core::Segment(s) => CorePolygon::segment(at + self.turn(s.a), at + self.turn(s.b)),
            Core::Cuboid(c) => CorePolygon::oriented(at, self.rot, c.half_extents),
        }
    }

    /// A parry2d shape equal to this one (the core inflated), for callers that want parry's own
    /// queries, e.g. ray casts or bounding volumes.
    pub fn to_parry(&self) -> parry2d_f64::shape::SharedShape {
        use parry2d_f64::shape::SharedShape;
        match &self.core {
            Core::Point => SharedShape::new(Ball::new(self.radius)),
            Core::Segment(s) => SharedShape::capsule(s.a, s.b, self.radius),
            Core::Cuboid(c) => {
                SharedShape::round_cuboid(c.half_extents.x, c.half_extents.y, self.radius)
            }
        }
    }
}

/// Signed distance and unit normal of a point at `delta` from a point core.
fn signed_from_delta(delta: Vec2, radius: f64) -> (f64, Vec2) {
    let len = delta.length();
    let n = if len > 0.0 { delta / len } else { Vec2::X };
    (len - radius, n)
}

fn fallback_normal(at: Vec2, p: Vec2) -> Vec2 {
    let d = p - at;
    if d.length() > 0.0 {
        d.normalize()
    } else {
        Vec2::X
    }
}
