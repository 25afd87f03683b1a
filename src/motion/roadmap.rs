//! The free space of one mover as the exact planner sees it: rounded convex polygons, their
//! corner circles, and the tangent lines between circles.
//!
//! Every C-obstacle of a [`CSpace`] is the set of points within `radius` of a convex polygon
//! `core`. The planner shrinks each by [`SHRINK`] (a smaller radius, or for a sharp obstacle an
//! inner parallel polygon of radius 0), so that a passage exactly as wide as the mover, a line of
//! zero clearance in the model, becomes a channel `2 SHRINK` wide that straight lines can follow.
//! A shortest path among convex obstacles bends only on their boundaries, so it is made of
//! segments tangent to the corner circles (center a core vertex, radius the obstacle's radius)
//! and arcs of those circles. A circle is kept only where some of it can be free: a corner lying
//! deep enough inside another obstacle that its whole circle is covered is dropped.
//!
//! Sides: a path goes around a circle with side `+1` when the circle is on its left (it turns
//! counter-clockwise), `-1` when on its right. On a circle, the outward normal `n` at the path's
//! point is `side * right(d)` for the direction of travel `d`. A tangent is usable at a corner
//! only when `n` lies in the corner's normal cone (the line supports the polygon there).

use std::f64::consts::TAU;
use std::sync::OnceLock;
use std::sync::atomic::{AtomicU8, Ordering};

use super::cspace::{CObstacle, CSpace, PLAN_MARGIN};
use super::polygon::Polygon;
use crate::geometry::Vec2;

/// How far every C-obstacle is shrunk before planning, meters. Together with [`SAGITTA`] it stays
/// below [`PLAN_MARGIN`], so every path passes [`CSpace::segment_free`] with room for rounding.
pub const SHRINK: f64 = 0.4 * PLAN_MARGIN;
/// Largest distance between an arc and the chords that stand for it in a path, meters.
pub const SAGITTA: f64 = 0.4 * PLAN_MARGIN;
/// Slack of the planner's own clearance checks for rounding, meters.
pub const SLACK: f64 = 1e-9;
/// Angular slack of the normal-cone checks, radians.
const CONE_EPS: f64 = 1e-7;

/// The vector `d` turned clockwise by a right angle.
pub fn right(d: Vec2) -> Vec2 {
    Vec2::new(d.y, -d.x)
}

/// The counter-clockwise angle from `a` to `b`, in `[0, 2 pi)` radians.
pub fn ccw_angle(a: Vec2, b: Vec2) -> f64 {
    let t = a.perp_dot(b).atan2(a.dot(b));
    if t < 0.0 { t + TAU } else { t }
}

/// `v` turned counter-clockwise by `angle` radians.
pub fn rotate(v: Vec2, angle: f64) -> Vec2 {
    let (s, c) = angle.sin_cos();
    Vec2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

/// A C-obstacle as planned: the points within `radius` (meters, `>= 0`) of `core`.
#[derive(Debug, Clone)]
struct Rounded {
    core: Polygon,
    radius: f64,
    /// Bounds of the rounded shape.
    lo: Vec2,
    hi: Vec2,
}

impl Rounded {
    fn clearance(&self, p: Vec2) -> f64 {
        if p.x < self.lo.x || p.y < self.lo.y || p.x > self.hi.x || p.y > self.hi.y {
            return f64::INFINITY;
        }
        self.core.signed_distance(p) - self.radius
    }

    /// Whether the segment `a`-`b` has clearance at least `-slack` (meters): its signed distance
    /// to the core minus the radius.
    fn segment_clear(&self, a: Vec2, b: Vec2, slack: f64) -> bool {
        let (lo, hi) = (a.min(b), a.max(b));
        if hi.x < self.lo.x || hi.y < self.lo.y || lo.x > self.hi.x || lo.y > self.hi.y {
            return true;
        }
        self.core.segment_at_least(a, b, self.radius - slack)
    }
}

/// A corner circle: center a core vertex, radius the obstacle's, with the corner's normal cone
/// (`width` radians counter-clockwise from the unit normal `cone_start`).
#[derive(Debug, Clone, Copy)]
pub struct Circle {
    pub center: Vec2,
    pub radius: f64,
    cone_start: Vec2,
    width: f64,
    /// The cone's end and bisector, unit vectors.
    cone_end: Vec2,
    cone_mid: Vec2,
    /// Index of the roadmap obstacle whose corner this is ([`NO_OWNER`] for none).
    owner: u32,
}

/// The owner of a circle that is no obstacle's corner.
const NO_OWNER: u32 = u32::MAX;

impl Circle {
    /// A point as a circle of radius 0 that every direction supports (the start and the goal).
    pub fn point(p: Vec2) -> Self {
        Self::new(p, 0.0, Vec2::X, TAU)
    }

    /// The circle at `center` of `radius` meters whose cone spans `width` radians
    /// counter-clockwise from the unit normal `cone_start`.
    pub fn new(center: Vec2, radius: f64, cone_start: Vec2, width: f64) -> Self {
        Self {
            center,
            radius,
            cone_start,
            width,
            cone_end: rotate(cone_start, width),
            cone_mid: rotate(cone_start, width / 2.0),
            owner: NO_OWNER,
        }
    }

    /// This circle as the corner of roadmap obstacle `owner`.
    fn owned_by(self, owner: usize) -> Self {
        Self {
            owner: owner as u32,
            ..self
        }
    }

    /// Whether the outward normal `n` (a unit vector) is in the corner's cone.
    pub fn supports(&self, n: Vec2) -> bool {
        if self.width >= TAU - CONE_EPS {
            return true;
        }
        // Within the cone: not clockwise of its start, and not counter-clockwise of its end
        // (cones are at most a half-turn wide; a half-turn is decided by the bisector).
        if self.width >= std::f64::consts::PI - CONE_EPS {
            return self.cone_mid.dot(n) >= -CONE_EPS;
        }
        self.cone_start.perp_dot(n) >= -CONE_EPS && n.perp_dot(self.cone_end) >= -CONE_EPS
    }

    /// The angle (radians) a path turns on this circle with `side` from normal `from` to normal
    /// `to`, when that arc stays within the cone.
    pub fn sweep(&self, side: f64, from: Vec2, to: Vec2) -> Option<f64> {
        let a = if side > 0.0 {
            ccw_angle(from, to)
        } else {
            ccw_angle(to, from)
        };
        let a = if a >= TAU - CONE_EPS { 0.0 } else { a };
        (a <= self.width + CONE_EPS).then_some(a)
    }

    /// The points after `from` of the chords that stand for the arc from normal `from` turning
    /// `sweep` radians with `side`, each chord within [`SAGITTA`] of the arc; the last point is
    /// the arc's end.
    pub fn arc_points(&self, side: f64, from: Vec2, sweep: f64) -> Vec<Vec2> {
        if self.radius <= 0.0 || sweep <= 0.0 {
            return Vec::new();
        }
        let ratio = SAGITTA / self.radius;
        let step = if ratio >= 1.0 {
            std::f64::consts::FRAC_PI_2
        } else {
            2.0 * (1.0 - ratio).acos()
        };
        let pieces = (sweep / step).ceil().max(1.0) as usize;
        (1..=pieces)
            .map(|i| {
                let t = side * sweep * i as f64 / pieces as f64;
                self.center + rotate(from, t) * self.radius
            })
            .collect()
    }
}

/// The common tangent leaving circle `a` with side `sa` towards circle `b` with side `sb`: the
/// points where it leaves `a` and meets `b`, and the unit vector `right(d)` of its direction
/// `d` (the outward normals there are `sa * right(d)` and `sb * right(d)`). `None` when no such
/// tangent exists (one circle inside the other, or concentric circles).
pub fn tangent(a: &Circle, sa: f64, b: &Circle, sb: f64) -> Option<(Vec2, Vec2, Vec2)> {
    let v = b.center - a.center;
    let l = v.length();
    let k = sb * b.radius - sa * a.radius;
    if l < 1e-12 || k.abs() > l {
        return None;
    }
    // The direction d with v . right(d) = -k and v . d >= 0: in the frame of v's unit vector u
    // and its left normal, d = (sqrt(1 - (k/l)^2), -k/l).
    let u = v / l;
    let beta = -k / l;
    let alpha = (1.0 - beta * beta).max(0.0).sqrt();
    let d = u * alpha + Vec2::new(-u.y, u.x) * beta;
    let r = right(d);
    Some((
        a.center + r * (sa * a.radius),
        b.center + r * (sb * b.radius),
        r,
    ))
}

/// A tangent that leaves a circle with a side and arrives at a target circle with `side`, both
/// cones supporting it: its geometry alone. The exact planner builds the tangents from a query's
/// start and to its goal as values of this type, for that query alone; the roadmap keeps its
/// own between circles as [`Leaving`].
#[derive(Debug, Clone, Copy)]
pub struct Tangent {
    /// Index of the circle it arrives at.
    pub target: u32,
    /// The side it arrives with (`+1` or `-1`).
    pub side: f64,
    /// Where it leaves the first circle and where it meets the target (meters).
    pub leave: Vec2,
    pub arrive: Vec2,
    /// `right(d)` of its unit direction `d` ([`tangent`]).
    pub rt: Vec2,
    /// Its length, `|arrive - leave|` (meters).
    pub length: f64,
}

impl Tangent {
    /// The tangent from `leave` to `arrive` (see the fields).
    pub fn new(target: u32, side: f64, leave: Vec2, arrive: Vec2, rt: Vec2) -> Self {
        Self {
            target,
            side,
            leave,
            arrive,
            rt,
            length: (arrive - leave).length(),
        }
    }
}

/// A [`Tangent`] between two corner circles: an edge of the tangent graph, fixed by the roadmap
/// alone (the exact planner's expansions of one circle and side, in every query), with the
/// answer of whether it is free once asked.
#[derive(Debug)]
pub struct Leaving {
    pub tangent: Tangent,
    /// Whether its segment and its end are free ([`Leaving::free`]): 0 not known yet, 1 free,
    /// 2 not.
    free: AtomicU8,
}

impl Leaving {
    /// The edge of `tangent`, its segment not checked yet.
    pub fn new(tangent: Tangent) -> Self {
        Self {
            tangent,
            free: AtomicU8::new(0),
        }
    }

    /// `check()`, the test of whether this tangent is free, answered once: a tangent of a
    /// roadmap is the same in every query, so is its answer (`check` must depend on the
    /// tangent alone).
    pub fn free(&self, check: impl FnOnce() -> bool) -> bool {
        match self.free.load(Ordering::Relaxed) {
            1 => true,
            2 => false,
            _ => {
                let ok = check();
                self.free.store(if ok { 1 } else { 2 }, Ordering::Relaxed);
                ok
            }
        }
    }
}

/// The shrunk C-obstacles of one mover and their corner circles.
#[derive(Debug)]
pub struct Roadmap {
    obstacles: Vec<Rounded>,
    circles: Vec<Circle>,
    limits: [f64; 4],
    /// Per circle and side (index `2 circle + (side < 0)`), the tangents leaving it
    /// ([`Roadmap::leaving`]), computed on first use.
    leaving: Vec<OnceLock<Box<[Leaving]>>>,
}

impl Roadmap {
    /// The roadmap of the C-space `cs`.
    pub fn new(cs: &CSpace) -> Self {
        let mut obstacles = Vec::with_capacity(cs.obstacles().len());
        // The roadmap obstacle of each C-obstacle (`u32::MAX` for one that vanished).
        let mut kept = Vec::with_capacity(cs.obstacles().len());
        for o in cs.obstacles() {
            // Thinner than the shrink: the model lets the mover through.
            let Some(CObstacle { core, radius, .. }) = o.shrunk(SHRINK) else {
                kept.push(u32::MAX);
                continue;
            };
            kept.push(obstacles.len() as u32);
            let (lo, hi) = core.bounds();
            obstacles.push(Rounded {
                lo: lo - Vec2::splat(radius),
                hi: hi + Vec2::splat(radius),
                core,
                radius,
            });
        }
        let mut circles = Vec::new();
        for (i, o) in obstacles.iter().enumerate() {
            for (center, cone_start, width) in corner_cones(o.core.vertices()) {
                // The whole circle lies in obstacle j when its center is at least this radius
                // inside j's rounded shape (signed distance is 1-Lipschitz). Only obstacles
                // the center is inside of can cover it, and the C-space's bucket of the center
                // lists all of those (and more: every one within its reach).
                let covered = cs.near(center).iter().any(|&c| {
                    let j = kept[c as usize];
                    j != u32::MAX && j as usize != i && {
                        let d = obstacles[j as usize].clearance(center);
                        d <= -o.radius + SLACK && d < 0.0
                    }
                });
                if !covered {
                    circles.push(Circle::new(center, o.radius, cone_start, width).owned_by(i));
                }
            }
        }
        let leaving = (0..2 * circles.len()).map(|_| OnceLock::new()).collect();
        Self {
            obstacles,
            circles,
            limits: cs.limits(),
            leaving,
        }
    }

    /// The corner circles kept.
    pub fn circles(&self) -> &[Circle] {
        &self.circles
    }

    /// The tangents that leave circle `i` (an index into [`Roadmap::circles`]) turning with
    /// `side` and arrive at another circle, where both circles' cones support them, by target
    /// and then side (`+1` first): computed on the first call for this circle and side, the same
    /// slice after. Their segments are not checked.
    pub fn leaving(&self, i: u32, side: f64) -> &[Leaving] {
        let slot = 2 * i as usize + usize::from(side < 0.0);
        self.leaving[slot].get_or_init(|| {
            let a = self.circles[i as usize];
            let mut out = Vec::new();
            for (k, b) in self.circles.iter().enumerate() {
                if k == i as usize {
                    continue;
                }
                for sb in [1.0, -1.0] {
                    let Some((leave, arrive, rt)) = tangent(&a, side, b, sb) else {
                        continue;
                    };
                    if !a.supports(rt * side) || !b.supports(rt * sb) {
                        continue;
                    }
                    out.push(Leaving::new(Tangent::new(k as u32, sb, leave, arrive, rt)));
                }
            }
            out.into_boxed_slice()
        })
    }

    fn within_limits(&self, p: Vec2) -> bool {
        let [x0, x1, y0, y1] = self.limits;
        p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1
    }

    /// Whether `p` is free of the shrunk obstacles and within the limits.
    pub fn point_free(&self, p: Vec2) -> bool {
        self.within_limits(p) && self.obstacles.iter().all(|o| o.clearance(p) >= -SLACK)
    }

    /// Whether the segment `a`-`b` stays within `slack` meters of the free space of the shrunk
    /// obstacles (the limits are convex, so its ends being within them is enough).
    pub fn segment_free(&self, a: Vec2, b: Vec2, slack: f64) -> bool {
        self.within_limits(a)
            && self.within_limits(b)
            && self.obstacles.iter().all(|o| o.segment_clear(a, b, slack))
    }

    /// Whether the chords of the arc of `circle` from `start` (its point at outward normal
    /// `from`) turning `sweep` radians with `side` ([`Circle::arc_points`]) are free, within
    /// [`SAGITTA`], and within the limits. Obstacle by obstacle: the circle's own obstacle is
    /// clear by construction (the arc stays in the corner's cone, at the corner's radius); one
    /// whose bounds miss the chords', or whose clearance at the circle's center exceeds its
    /// radius (every chord lies in the disk), is clear at once; only the rest test each chord.
    /// The chords' points are computed only when the circle's own bounds do not settle the
    /// limits and some obstacle (their superset) needs them.
    pub fn arc_free(
        &self,
        circle: &Circle,
        start: Vec2,
        side: f64,
        from: Vec2,
        sweep: f64,
    ) -> bool {
        let slack = SAGITTA + SLACK;
        // Every point of the arc, and `start`, lies within this of the center (rounding of the
        // turned unit normal included).
        let reach = circle.radius * (1.0 + 1e-9) + 1e-12;
        let (disk_lo, disk_hi) = (
            circle.center - Vec2::splat(reach),
            circle.center + Vec2::splat(reach),
        );
        let mut chords: Option<(Vec<Vec2>, Vec2, Vec2)> = None;
        let arc = |chords: &mut Option<(Vec<Vec2>, Vec2, Vec2)>| {
            if chords.is_none() {
                let points = circle.arc_points(side, from, sweep);
                let (mut lo, mut hi) = (start, start);
                for &p in &points {
                    lo = lo.min(p);
                    hi = hi.max(p);
                }
                *chords = Some((points, lo, hi));
            }
        };
        if !(self.within_limits(disk_lo) && self.within_limits(disk_hi)) {
            arc(&mut chords);
            let (_, lo, hi) = chords.as_ref().expect("computed above");
            if !(self.within_limits(*lo) && self.within_limits(*hi)) {
                return false;
            }
        }
        let (disk_lo, disk_hi) = (disk_lo - Vec2::splat(slack), disk_hi + Vec2::splat(slack));
        self.obstacles.iter().enumerate().all(|(i, o)| {
            if i as u32 == circle.owner
                || disk_hi.x < o.lo.x
                || disk_hi.y < o.lo.y
                || disk_lo.x > o.hi.x
                || disk_lo.y > o.hi.y
                || o.core.signed_distance(circle.center) - o.radius - circle.radius >= -slack
            {
                return true;
            }
            arc(&mut chords);
            let (points, lo, hi) = chords.as_ref().expect("computed above");
            let (lo, hi) = (*lo - Vec2::splat(slack), *hi + Vec2::splat(slack));
            if hi.x < o.lo.x || hi.y < o.lo.y || lo.x > o.hi.x || lo.y > o.hi.y {
                return true;
            }
            let mut prev = start;
            points.iter().all(|&p| {
                let ok = o.segment_clear(prev, p, slack);
                prev = p;
                ok
            })
        })
    }
}

/// Each vertex of a counter-clockwise core with its outward normal cone: the unit normal where
/// the cone starts and its width counter-clockwise, radians.
fn corner_cones(v: &[Vec2]) -> Vec<(Vec2, Vec2, f64)> {
    match v.len() {
        0 => Vec::new(),
        1 => vec![(v[0], Vec2::X, TAU)],
        2 => (0..2)
            .map(|i| {
                let out = (v[i] - v[1 - i]).normalize_or_zero();
                (v[i], right(out), std::f64::consts::PI)
            })
            .collect(),
        n => (0..n)
            .map(|i| {
                let prev = v[i] - v[(i + n - 1) % n];
                let next = v[(i + 1) % n] - v[i];
                let start = right(prev).normalize_or_zero();
                let end = right(next).normalize_or_zero();
                (v[i], start, ccw_angle(start, end))
            })
            .collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::motion::test_shapes::box_obstacle;

    #[test]
    fn tangents_of_two_equal_circles() {
        let a = Circle::new(Vec2::ZERO, 1.0, Vec2::X, TAU);
        let b = Circle::new(Vec2::new(4.0, 0.0), 1.0, Vec2::X, TAU);
        // Outer tangent with both circles on the left: the line y = -1 going +x.
        let (p, q, r) = tangent(&a, 1.0, &b, 1.0).unwrap();
        assert!((p - Vec2::new(0.0, -1.0)).length() < 1e-12, "{p}");
        assert!((q - Vec2::new(4.0, -1.0)).length() < 1e-12, "{q}");
        assert!((r - Vec2::new(0.0, -1.0)).length() < 1e-12);
        // Inner tangent: it crosses between them, length sqrt(16 - 4).
        let (p, q, _) = tangent(&a, 1.0, &b, -1.0).unwrap();
        assert!(((q - p).length() - 12f64.sqrt()).abs() < 1e-12);
        assert!(((p - a.center).length() - 1.0).abs() < 1e-12);
        assert!(((q - b.center).length() - 1.0).abs() < 1e-12);
        // Overlapping circles have no inner tangent.
        let c = Circle::new(Vec2::new(1.5, 0.0), 1.0, Vec2::X, TAU);
        assert!(tangent(&a, 1.0, &c, -1.0).is_none());
    }

    #[test]
    fn chords_stay_within_the_sagitta() {
        let c = Circle::new(Vec2::new(1.0, 2.0), 0.2, Vec2::X, TAU);
        let pts = c.arc_points(1.0, Vec2::X, std::f64::consts::FRAC_PI_2);
        let end = *pts.last().unwrap();
        assert!((end - Vec2::new(1.0, 2.2)).length() < 1e-12);
        let mut prev = Vec2::new(1.2, 2.0);
        for p in pts {
            let mid = (prev + p) / 2.0;
            assert!(0.2 - (mid - c.center).length() <= SAGITTA + 1e-15);
            prev = p;
        }
    }

    /// The arc test with its shortcuts (bounds of the whole disk, clearance at the center,
    /// chords only when needed) agrees with testing every chord against every other obstacle
    /// and the limits: random boxes, every corner circle, random starts and sweeps.
    #[test]
    fn the_arc_test_agrees_with_testing_every_chord() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand::rngs::StdRng::seed_from_u64(11);
        let (mut free, mut blocked) = (0, 0);
        for _ in 0..100 {
            let obstacles = (0..rng.random_range(2..9))
                .map(|i| {
                    let c = Vec2::new(rng.random_range(-1.5..1.5), rng.random_range(-1.5..1.5));
                    let h = Vec2::new(rng.random_range(0.05..0.4), rng.random_range(0.05..0.4));
                    box_obstacle(c, h, rng.random_range(0.0..0.3), i)
                })
                .collect();
            let cs = CSpace::from_obstacles(obstacles, [-1.6, 1.6, -1.6, 1.6]);
            let map = Roadmap::new(&cs);
            for c in map.circles() {
                let side = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
                let from = rotate(Vec2::X, rng.random_range(0.0..TAU));
                let sweep = rng.random_range(0.0..std::f64::consts::PI);
                let start = c.center + from * c.radius;
                let points = c.arc_points(side, from, sweep);
                let slack = SAGITTA + SLACK;
                let within = std::iter::once(start)
                    .chain(points.iter().copied())
                    .all(|p| map.within_limits(p));
                let reference = within
                    && map.obstacles.iter().enumerate().all(|(i, o)| {
                        i as u32 == c.owner || {
                            let mut prev = start;
                            points.iter().all(|&p| {
                                let ok = o.segment_clear(prev, p, slack);
                                prev = p;
                                ok
                            })
                        }
                    });
                assert_eq!(map.arc_free(c, start, side, from, sweep), reference);
                if reference {
                    free += 1;
                } else {
                    blocked += 1;
                }
            }
        }
        assert!(free > 100 && blocked > 100, "{free} {blocked}");
    }

    /// The tangents leaving a circle are the same slice on every call, each with both cones
    /// supporting it, and they are every such tangent to the other circles.
    #[test]
    fn leaving_lists_every_supported_tangent_once() {
        let obstacles = (0..3)
            .map(|i| {
                let c = Vec2::new(i as f64 * 0.9 - 0.9, 0.2 * i as f64);
                box_obstacle(c, Vec2::splat(0.2), 0.1, i)
            })
            .collect();
        let map = Roadmap::new(&CSpace::from_obstacles(obstacles, [-3.0, 3.0, -3.0, 3.0]));
        let n = map.circles().len() as u32;
        assert_eq!(n, 12);
        for i in 0..n {
            for side in [1.0, -1.0] {
                let first = map.leaving(i, side);
                assert!(std::ptr::eq(first, map.leaving(i, side)));
                let a = map.circles()[i as usize];
                let mut expected = Vec::new();
                for k in (0..n).filter(|&k| k != i) {
                    let b = map.circles()[k as usize];
                    for sb in [1.0, -1.0] {
                        if let Some((_, _, rt)) = tangent(&a, side, &b, sb)
                            && a.supports(rt * side)
                            && b.supports(rt * sb)
                        {
                            expected.push((k, sb));
                        }
                    }
                }
                let got: Vec<(u32, f64)> = first
                    .iter()
                    .map(|t| (t.tangent.target, t.tangent.side))
                    .collect();
                assert_eq!(got, expected);
                assert!(!got.is_empty());
            }
        }
    }
}
