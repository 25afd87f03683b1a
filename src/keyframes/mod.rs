//! Mode-switch keyframes of a pick-and-place: where the agent grasps the object (touching it)
//! and where the pair is put down, found as a small nonlinear program from random
//! initialisations, as the paper does with KOMO.
//!
//! Variables: the grasp position `p` of the agent and, when the place is a region rather than a
//! point, the object's place `z`. Constraints, as least-squares residuals that vanish when met:
//! touch (the agent's signed distance to the object is 0), clearance of the agent at the grasp,
//! clearance of the agent and of the object at the place (signed distances at least a small
//! margin), and `z` inside the region. Gradients are the contact normals of the signed
//! distances. Gauss-Newton steps with a Levenberg damping solve it (the 4 x 4 normal equations
//! by `lu4`); every result is then re-checked exactly.

mod exact;
mod lu4;
mod shortlist;
mod window;

pub use window::{WINDOW_SPACING, window_places};

use shortlist::Shortlist;

use rand::Rng;

use crate::geometry::{Convex, Grasp, Mover, PairBound, Vec2, World};
use crate::puzzle::GoalRegion;
use crate::state::State;
use crate::stop::Stop;

/// Clearance the program aims for (meters) at constraints that are inequalities: a little
/// more than the tolerance, so that results stay feasible after rounding.
const AIM: f64 = 1e-3;
/// How close to exact a feasible keyframe must be (meters): a tenth of the model's tolerance, so
/// that the motion planners (which allow half of it) accept the keyframes as they are.
const STRICT: f64 = 1e-5;
/// Gauss-Newton iterations per initialisation.
const ITERATIONS: usize = 40;
/// How far the program's agent iterates stray from the object, in reaches (agent radius plus
/// the object's bounding radius): they start at one reach and are pulled back to touch, so two
/// are plenty; obstacles farther away are not evaluated.
const WANDER: f64 = 2.0;

/// Regions at most this many reaches across (half-diagonal) get the explicit free sets when
/// the program finds nothing ([`exact`]); larger ones (anywhere in the scene) seldom have thin
/// free sets and would cost more.
const EXACT_EXTENT: f64 = 2.0;

/// Where the object goes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Place {
    /// Exactly here (a subgoal z).
    At(Vec2),
    /// Anywhere with the object's center inside this region (the goal).
    InRegion(GoalRegion),
    /// Anywhere free within these bounds `[x_min, x_max, y_min, y_max]` (moving an obstacle
    /// out of the way).
    Anywhere([f64; 4]),
}

/// A feasible pair of mode switches for moving one object.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Keyframes {
    /// The grasp: the object rides at `agent + offset`.
    pub grasp: Grasp,
    /// Agent position at the pick, meters.
    pub pick: Vec2,
    /// Agent position at the place, meters.
    pub place: Vec2,
    /// The object's center at the place, meters.
    pub object_at: Vec2,
}

/// Grasp offsets and places closer than this (meters) make two keyframes the same carry: many
/// initialisations of the program converge to one solution, a few rounding apart.
pub const SAME_KEYFRAMES: f64 = 0.01;

impl Keyframes {
    /// Whether `self` and `other` are different carries: their grasp offsets or their places
    /// differ by more than [`SAME_KEYFRAMES`].
    pub fn differs_from(&self, other: &Keyframes) -> bool {
        (self.grasp.offset - other.grasp.offset).length() > SAME_KEYFRAMES
            || (self.object_at - other.object_at).length() > SAME_KEYFRAMES
    }
}

/// Counts of a keyframe search.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct KeyframeStats {
    pub attempts: usize,
    pub feasible: usize,
}

/// One residual row: value and gradient with respect to (p, z).
struct Row {
    value: f64,
    dp: Vec2,
    dz: Vec2,
}

/// An obstacle that can give a row: its shape, position and bounds against the agent and
/// against the object.
struct Near<'a> {
    shape: &'a Convex,
    at: Vec2,
    agent: PairBound,
    object: PairBound,
}

struct Problem<'a> {
    world: &'a World,
    state: &'a State,
    object: usize,
    place: Place,
    /// The obstacles that can give an active row at the pick, and at the place: those within
    /// reach of where the program's iterates can be (see [`Problem::new`]).
    pick_near: Vec<Near<'a>>,
    place_near: Vec<Near<'a>>,
}

impl<'a> Problem<'a> {
    /// The program for moving `object` of `state` to `place`. Its iterates keep the agent within
    /// [`WANDER`] reaches of the object (else the exact check refuses them anyway), so obstacles
    /// beyond that, and beyond the place's extent, never give a row and are left out.
    fn new(world: &'a World, state: &'a State, object: usize, place: Place) -> Self {
        let c = state.objects[object];
        let agent = world.agent_shape();
        let shape = world.object_shape(object);
        let reach = agent.radius() + shape.bounding_radius();
        let d = WANDER * reach;
        let (center, extent) = match place {
            Place::At(z) => (z, 0.0),
            Place::InRegion(g) => (Vec2::from(g.center), Vec2::from(g.size).length() / 2.0),
            Place::Anywhere([x0, x1, y0, y1]) => (
                Vec2::new((x0 + x1) / 2.0, (y0 + y1) / 2.0),
                Vec2::new(x1 - x0, y1 - y0).length() / 2.0,
            ),
        };
        let parts = agent.bounding_radius().max(shape.bounding_radius()) + AIM;
        let mover = Mover::Carry(Grasp {
            object,
            offset: Vec2::ZERO,
        });
        let mut pick_near = Vec::new();
        let mut place_near = Vec::new();
        for (_, o, at) in world.obstacles(&state.objects, mover) {
            let r = o.bounding_radius() + parts;
            let near = || Near {
                shape: o,
                at,
                agent: PairBound::new(agent, o),
                object: PairBound::new(shape, o),
            };
            if (at - c).length() < r + d {
                pick_near.push(near());
            }
            if (at - center).length() < r + 2.0 * d + extent {
                place_near.push(near());
            }
        }
        Self {
            world,
            state,
            object,
            place,
            pick_near,
            place_near,
        }
    }

    fn object_shape(&self) -> &Convex {
        self.world.object_shape(self.object)
    }

    /// Residuals at (p, z), into `rows` (cleared first). Their `dz` is zero when the place is
    /// a point.
    ///
    /// `near` holds the shortlists of the pick's and the place's obstacles, kept from one call
    /// to the next of one solve (they change nothing in the rows, only what is evaluated).
    fn rows(&self, p: Vec2, z: Vec2, rows: &mut Vec<Row>, near: &mut [Shortlist; 2]) {
        let w = self.world;
        let c = self.state.objects[self.object];
        rows.clear();
        // Touch: equality.
        let t = w.touch_distance(p, self.object, c);
        rows.push(Row {
            value: t.distance,
            dp: t.normal,
            dz: Vec2::ZERO,
        });
        let agent = w.agent_shape();
        // Agent clearance at the pick, with the object where it lies (it is excluded here: the
        // touch row handles it).
        // Bounds apart by more than the aim cannot give an active row.
        for &i in near[0].around(&self.pick_near, p, None) {
            let n = &self.pick_near[i as usize];
            if !n.agent.below(p - n.at, AIM) {
                continue;
            }
            let sd = agent.distance(p, n.shape, n.at);
            if sd.distance < AIM {
                rows.push(Row {
                    value: AIM - sd.distance,
                    dp: -sd.normal,
                    dz: Vec2::ZERO,
                });
            }
        }
        // At the place the agent is at p + (z - c).
        let q = p + (z - c);
        let z_free = !matches!(self.place, Place::At(_));
        for &i in near[1].around(&self.place_near, q, z_free.then_some(z)) {
            let n = &self.place_near[i as usize];
            let sd = if n.agent.below(q - n.at, AIM) {
                agent.distance(q, n.shape, n.at)
            } else {
                crate::geometry::SignedDistance {
                    distance: f64::INFINITY,
                    normal: Vec2::X,
                }
            };
            if sd.distance < AIM {
                let dz = if z_free { -sd.normal } else { Vec2::ZERO };
                rows.push(Row {
                    value: AIM - sd.distance,
                    dp: -sd.normal,
                    dz,
                });
            }
            if z_free && n.object.below(z - n.at, AIM) {
                let so = self.object_shape().distance(z, n.shape, n.at);
                if so.distance < AIM {
                    rows.push(Row {
                        value: AIM - so.distance,
                        dp: Vec2::ZERO,
                        dz: -so.normal,
                    });
                }
            }
        }
        // The place region.
        let bounds = match self.place {
            Place::InRegion(g) if g.angle == 0.0 => Some([
                g.center[0] - g.size[0] / 2.0,
                g.center[0] + g.size[0] / 2.0,
                g.center[1] - g.size[1] / 2.0,
                g.center[1] + g.size[1] / 2.0,
            ]),
            Place::Anywhere(b) => Some(b),
            _ => None,
        };
        if let Some([x0, x1, y0, y1]) = bounds {
            let m = AIM.min((x1 - x0) / 4.0).min((y1 - y0) / 4.0);
            for (v, lo, hi, axis) in [(z.x, x0, x1, Vec2::X), (z.y, y0, y1, Vec2::Y)] {
                if v < lo + m {
                    rows.push(Row {
                        value: lo + m - v,
                        dp: Vec2::ZERO,
                        dz: -axis,
                    });
                } else if v > hi - m {
                    rows.push(Row {
                        value: v - (hi - m),
                        dp: Vec2::ZERO,
                        dz: axis,
                    });
                }
            }
        }
        if let Place::InRegion(g) = self.place
            && g.angle != 0.0
            && !g.contains(z.to_array())
        {
            let d = Vec2::from(g.center) - z;
            rows.push(Row {
                value: d.length(),
                dp: Vec2::ZERO,
                dz: -d.normalize_or_zero(),
            });
        }
    }

    /// Gauss-Newton with Levenberg damping from (p, z): each iteration solves the damped normal
    /// equations (4 x 4; the `z` block is the damping alone when the place is a point, so `z`
    /// stays) and evaluates the residuals once, at the trial point, which become the next
    /// iteration's when the step is taken.
    fn solve(&self, mut p: Vec2, mut z: Vec2) -> (Vec2, Vec2) {
        let cost = |rows: &[Row]| rows.iter().map(|r| r.value * r.value).sum::<f64>();
        let mut lambda = 1e-3;
        let (mut rows, mut trial) = (Vec::new(), Vec::new());
        let mut near = [Shortlist::default(), Shortlist::default()];
        self.rows(p, z, &mut rows, &mut near);
        let mut current = cost(&rows);
        // J^T J (its upper triangle) and J^T r of `rows`, kept while a step is refused (the
        // rows stay, only the damping grows).
        let mut sums: Option<([[f64; 4]; 4], [f64; 4])> = None;
        for _ in 0..ITERATIONS {
            if current < 1e-14 {
                break;
            }
            // The normal equations J^T J + lambda I, -J^T r, summed row by row (the upper
            // triangle, mirrored: the products are the same either way round).
            let (upper, g) = *sums.get_or_insert_with(|| {
                let mut upper = [[0.0f64; 4]; 4];
                let mut g = [0.0f64; 4];
                for row in &rows {
                    let j = [row.dp.x, row.dp.y, row.dz.x, row.dz.y];
                    for (r, (sum_r, gr)) in upper.iter_mut().zip(&mut g).enumerate() {
                        for c in r..4 {
                            sum_r[c] += j[r] * j[c];
                        }
                        *gr += j[r] * row.value;
                    }
                }
                (upper, g)
            });
            let a = std::array::from_fn(|r| {
                std::array::from_fn(|c| match c.cmp(&r) {
                    std::cmp::Ordering::Less => upper[c][r],
                    std::cmp::Ordering::Equal => upper[r][r] + lambda,
                    std::cmp::Ordering::Greater => upper[r][c],
                })
            });
            let Some(step) = lu4::solve(a, g.map(|v| -v)) else {
                break;
            };
            let (np, nz) = (
                p + Vec2::new(step[0], step[1]),
                z + Vec2::new(step[2], step[3]),
            );
            // A step too small to move the iterate leaves its cost as it is (the rows at the same
            // bits are the same), so it is refused without evaluating them again.
            let bits = |v: Vec2| [v.x.to_bits(), v.y.to_bits()];
            let new_cost = if bits(np) == bits(p) && bits(nz) == bits(z) {
                current
            } else {
                self.rows(np, nz, &mut trial, &mut near);
                cost(&trial)
            };
            if new_cost < current {
                p = np;
                z = nz;
                current = new_cost;
                std::mem::swap(&mut rows, &mut trial);
                sums = None;
                lambda = (lambda * 0.3).max(1e-9);
            } else {
                lambda *= 10.0;
                if lambda > 1e6 {
                    break;
                }
            }
        }
        (p, z)
    }

    /// Exact check of a candidate, with the model's tolerance.
    fn feasible(&self, p: Vec2, z: Vec2) -> Option<Keyframes> {
        let w = self.world;
        let c = self.state.objects[self.object];
        if !(p.is_finite() && z.is_finite())
            || w.touch_distance(p, self.object, c).distance.abs() > STRICT
        {
            return None;
        }
        let region_ok = match self.place {
            Place::At(at) => (at - z).length() <= 1e-9,
            Place::InRegion(g) => g.contains(z.to_array()),
            Place::Anywhere([x0, x1, y0, y1]) => z.x >= x0 && z.x <= x1 && z.y >= y0 && z.y <= y1,
        };
        if !region_ok {
            return None;
        }
        let grasp = Grasp {
            object: self.object,
            offset: c - p,
        };
        let place = z - grasp.offset;
        // The pick and the place: the agent and the object clear of everything else (the other
        // objects where they lie), with room to spare for the planners' margin.
        for at in [p, place] {
            if !w.within_limits(at) {
                return None;
            }
            if w.penetration_beyond(&self.state.objects, Mover::Carry(grasp), at, STRICT)
                .is_some()
            {
                return None;
            }
        }
        Some(Keyframes {
            grasp,
            pick: p,
            place,
            object_at: z,
        })
    }
}

/// Whether object `object` could stand at `z` (against walls and the other objects where they
/// lie), ignoring the agent: the cheapest bound on a place.
pub fn object_fits(world: &World, state: &State, object: usize, z: Vec2) -> bool {
    let mut objects = state.objects.clone();
    objects[object] = z;
    world.object_collision(&objects, object).is_none()
}

/// Searches keyframes for moving `object` from configuration `state` to `place`, from up to
/// `attempts` initialisations (alternately the middle of each face of a polygonal object, in a
/// random order, and random angles around it; places drawn in the region); when none is feasible
/// and the place is a region at most [`EXACT_EXTENT`] reaches across, from its explicit free sets
/// ([`exact`]: a place whenever one exists for the grasps it tries); when still none and the
/// place is a region, as many again from places on the boundary of the set where the object fits
/// in it ([`window_places`]). Returns every feasible result found (possibly none), in the order
/// found, and the counts. Stops early, with what it found so far,
/// once `stop` fires.
pub fn keyframes(
    world: &World,
    state: &State,
    object: usize,
    place: Place,
    attempts: usize,
    stop: &Stop,
    rng: &mut impl Rng,
) -> (Vec<Keyframes>, KeyframeStats) {
    let mut out = Vec::new();
    let stats = keyframes_each(world, state, object, place, attempts, stop, rng, |k, _| {
        out.push(k);
        false
    });
    (out, stats)
}

/// The first result of [`keyframes`], if any: the initialisations after it are drawn but not
/// solved, so the RNG is left where [`keyframes`] leaves it.
pub fn first_keyframes(
    world: &World,
    state: &State,
    object: usize,
    place: Place,
    attempts: usize,
    stop: &Stop,
    rng: &mut impl Rng,
) -> Option<Keyframes> {
    let mut first = None;
    keyframes_each(world, state, object, place, attempts, stop, rng, |k, _| {
        first = Some(k);
        true
    });
    first
}

/// [`keyframes`], handing each feasible result to `take` as soon as it is found, until `take`
/// returns `true` (then no further initialisation is solved): for a caller that needs only the
/// first keyframes that work, such as a subproblem whose first grasp plans. The initialisations
/// left are still drawn from the RNG, only not solved. `take` gets the RNG too; while it draws
/// nothing from it, it sees exactly the results of [`keyframes`], in the same order, up to
/// where it stops, and leaves the RNG where [`keyframes`] would. Returns the counts.
#[allow(clippy::too_many_arguments)]
pub fn keyframes_each<R: Rng>(
    world: &World,
    state: &State,
    object: usize,
    place: Place,
    attempts: usize,
    stop: &Stop,
    rng: &mut R,
    mut take: impl FnMut(Keyframes, &mut R) -> bool,
) -> KeyframeStats {
    let prob = Problem::new(world, state, object, place);
    let c = state.objects[object];
    let reach = world.reach(object);
    let faces = face_grasps(world, object, c);
    let first_face = if faces.is_empty() {
        0
    } else {
        rng.random_range(0..faces.len())
    };
    let mut stats = KeyframeStats::default();
    // Every other initialisation, while faces last, starts at the middle of a face.
    let grasp0 = |i: usize, rng: &mut R| {
        if i.is_multiple_of(2) && i / 2 < faces.len() {
            faces[(first_face + i / 2) % faces.len()]
        } else {
            let theta = rng.random_range(0.0..std::f64::consts::TAU);
            c + Vec2::new(theta.cos(), theta.sin()) * reach
        }
    };
    // Attempt i's initialisation, drawn from the RNG in the same way whether it is solved or
    // only skipped (see below).
    let init = |i: usize, rng: &mut R| {
        let p0 = grasp0(i, rng);
        let z0 = match place {
            Place::At(z) => z,
            Place::InRegion(g) => {
                let (lx, ly) = (
                    rng.random_range(-0.5..=0.5) * g.size[0],
                    rng.random_range(-0.5..=0.5) * g.size[1],
                );
                let (s, co) = g.angle.sin_cos();
                Vec2::from(g.center) + Vec2::new(co * lx - s * ly, s * lx + co * ly)
            }
            Place::Anywhere([x0, x1, y0, y1]) => Vec2::new(
                rng.random_range(x0..=x1.max(x0)),
                rng.random_range(y0..=y1.max(y0)),
            ),
        };
        (p0, z0)
    };
    for i in 0..attempts {
        if stop.stopped() {
            return stats;
        }
        stats.attempts += 1;
        let (p0, z0) = init(i, rng);
        let (p, z) = prob.solve(p0, z0);
        if let Some(k) = prob.feasible(p, z) {
            stats.feasible += 1;
            if take(k, rng) {
                // The initialisations left are drawn but not solved, so that the RNG goes on
                // as if they had been: the caller's course is that of [`keyframes`].
                for j in i + 1..attempts {
                    init(j, rng);
                }
                return stats;
            }
        }
    }
    if stats.feasible > 0 || stop.stopped() {
        return stats;
    }
    // Nothing from the program: the grasps or places that work may be a thin set. The explicit
    // free sets find a point of it when it exists for the grasps they try (see [`exact`]).
    stats.attempts += 1;
    let exact = exact::exact_keyframes(&prob, attempts.max(1), 1, EXACT_EXTENT * reach, None);
    stats.feasible += exact.len();
    let any = !exact.is_empty();
    for k in exact {
        if take(k, rng) {
            return stats;
        }
    }
    // Still nothing for a region: as many initialisations again start on the boundary of where
    // the object fits there (see [`window_places`]), for grasps the explicit sets did not try.
    if let Place::InRegion(g) = place
        && !any
        && !stop.stopped()
    {
        let window = window_places(world, state, object, &g);
        let init =
            |i: usize, rng: &mut R| (grasp0(i, rng), window[rng.random_range(0..window.len())]);
        let n = attempts.min(window.len());
        for i in 0..n {
            if stop.stopped() {
                break;
            }
            stats.attempts += 1;
            let (p0, z0) = init(i, rng);
            let (p, z) = prob.solve(p0, z0);
            if let Some(k) = prob.feasible(p, z) {
                stats.feasible += 1;
                if take(k, rng) {
                    for j in i + 1..n {
                        init(j, rng);
                    }
                    return stats;
                }
            }
        }
    }
    stats
}

/// Feasible keyframes for moving `object` from `state` into region `g` (at most
/// [`EXACT_EXTENT`] reaches across; none for a larger one) from its explicit free sets alone:
/// for each grasp they try (the agent touching a wall, face middles, points round the object),
/// up to `per_grasp` vertices of the places that work with it, at most `limit` in all. The
/// vertices are the extreme places: the object, or the agent, touching what bounds them, where
/// a place that leaves the agent room to pass afterwards often lies.
pub fn free_set_keyframes(
    world: &World,
    state: &State,
    object: usize,
    g: GoalRegion,
    per_grasp: usize,
    limit: usize,
) -> Vec<Keyframes> {
    let prob = Problem::new(world, state, object, Place::InRegion(g));
    exact::exact_keyframes(
        &prob,
        limit,
        per_grasp,
        EXACT_EXTENT * world.reach(object),
        None,
    )
}

/// Feasible keyframes for putting `object` down at the point `z` from `state`, from the
/// explicit free set of its grasps (the agent free at the pick and at the place): a grasp
/// whenever one exists among the ends of the free arcs and points 5 cm apart, at most `limit`.
/// The search leaves point places to the program; this is for re-planning a carry whose grasp
/// window is thin (the agent boxed in beside the object) where the program finds none.
pub fn exact_point_keyframes(
    world: &World,
    state: &State,
    object: usize,
    z: Vec2,
    limit: usize,
) -> Vec<Keyframes> {
    let prob = Problem::new(world, state, object, Place::At(z));
    exact::exact_point_keyframes(&prob, z, limit)
}

/// A place in region `g` (at most [`EXACT_EXTENT`] reaches across) for `object`, carried from
/// `state` with grasp `offset` (the object rides at `agent + offset`), from the explicit free
/// set of the places that work with that grasp: one whenever that set is not empty, however
/// thin. For re-planning a known grasp where the keyframe program started from it finds none.
pub fn grasp_place_in_region(
    world: &World,
    state: &State,
    object: usize,
    g: GoalRegion,
    offset: Vec2,
) -> Option<Keyframes> {
    let prob = Problem::new(world, state, object, Place::InRegion(g));
    let pick = [state.objects[object] - offset];
    let reach = EXACT_EXTENT * world.reach(object);
    exact::exact_keyframes(&prob, 1, 1, reach, Some(&pick)).pop()
}

/// Agent positions touching the middle of each face of the object's core at `c`: the grasps
/// that carry the object square to the agent, so that the pair is no wider than the wider of the
/// two across the direction of the face (what a passage the object's own width needs).
fn face_grasps(world: &World, object: usize, c: Vec2) -> Vec<Vec2> {
    let shape = world.object_shape(object);
    let v = shape.core_vertices();
    if v.len() < 3 {
        return Vec::new();
    }
    let gap = shape.radius() + world.agent_shape().radius();
    (0..v.len())
        .map(|i| {
            let (a, b) = (v[i], v[(i + 1) % v.len()]);
            let e = (b - a).normalize_or_zero();
            c + (a + b) / 2.0 + Vec2::new(e.y, -e.x) * gap
        })
        .collect()
}

/// One run of the keyframe program from a given initialisation: the agent's grasp position
/// `p0` and the object's place `z0` (ignored for [`Place::At`]). The feasible keyframes it
/// converges to, if any: for re-planning a known grasp towards a new place.
pub fn keyframes_from(
    world: &World,
    state: &State,
    object: usize,
    place: Place,
    p0: Vec2,
    z0: Vec2,
) -> Option<Keyframes> {
    let prob = Problem::new(world, state, object, place);
    let z0 = match place {
        Place::At(z) => z,
        _ => z0,
    };
    let (p, z) = prob.solve(p0, z0);
    prob.feasible(p, z)
}

#[cfg(test)]
mod tests;
