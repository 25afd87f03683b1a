//! Exact shortest paths for a translating mover: A* over the tangent graph of the C-obstacles.
//! The default planner.
//!
//! The free space of a translating disk, or of the disk carrying a convex object at a fixed
//! offset, is the plane minus rounded convex polygons ([`CSpace`]). A shortest path there is a
//! chain of segments tangent to the obstacles' corner circles and arcs of those circles
//! ([`super::roadmap`]), so searching that chain is complete (a path is found whenever one
//! exists in the shrunk model) and optimal (the path found is the shortest, up to the chords
//! that stand for its arcs, which are shorter than the arcs).
//!
//! A search state is a tangent: the circle it leaves with its side and the circle it reaches
//! with its side, which fixes where it touches both. Leaving a circle, the path turns on it in
//! the direction its side says, and only within the corner's cone; so each state leads to at
//! most four tangents per other circle, and to the goal. The heuristic is the straight distance
//! to the goal. Checks are lazy: a tangent's segment, its end point and the arc before it are
//! checked when A* pops it, so most queued tangents are never checked. The returned polyline
//! is checked again on the unshrunk model by [`CSpace::segment_free`].

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use rustc_hash::{FxHashMap, FxHashSet};

use super::cspace::CSpace;
use super::roadmap::{Circle, Roadmap, SLACK, Tangent, tangent};
use crate::geometry::Vec2;
use crate::stop::Stop;

/// Settings of the exact planner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactConfig {
    /// Tangents expanded before giving up.
    pub max_expansions: usize,
}

impl Default for ExactConfig {
    fn default() -> Self {
        Self {
            max_expansions: 200_000,
        }
    }
}

/// How an exact query ended.
#[derive(Debug, Clone, PartialEq)]
pub enum ExactOutcome {
    /// The shortest path, as a polyline from the start to the goal.
    Found(Vec<Vec2>),
    /// Every tangent reachable from the start was expanded: no path exists in the model.
    NoPath,
    /// The expansion budget ran out.
    Budget,
    /// The stop fired.
    Stopped,
    /// The start or the goal lies within the shrink of an obstacle (it penetrates by less than
    /// the model's tolerance), or the polyline failed the unshrunk check: another planner must
    /// answer.
    Unsupported,
}

/// The [`Entry::edge`] of a tangent that is not the roadmap's.
const NO_EDGE: u32 = u32::MAX;

/// A circle index standing for the start and the goal in keys.
const START: u32 = u32::MAX - 1;
const GOAL: u32 = u32::MAX;

fn side_bit(s: f64) -> u64 {
    u64::from(s < 0.0)
}

/// The key of the tangent from circle `a` (side `sa`) to circle `b` (side `sb`).
fn key(a: u32, sa: f64, b: u32, sb: f64) -> u64 {
    (u64::from(a) << 33) | (side_bit(sa) << 32) | (u64::from(b) << 1) | side_bit(sb)
}

/// A state reached: it arrives at `arrive` on `circle` with outward normal `normal`.
#[derive(Debug, Clone, Copy)]
struct Reached {
    circle: u32,
    side: f64,
    arrive: Vec2,
    normal: Vec2,
    g: f64,
    /// Index of the state it was reached from, with the arc turned on that state's circle and
    /// where it left it.
    parent: u32,
    sweep: f64,
}

/// A queued tangent.
#[derive(Debug, Clone, Copy)]
struct Entry {
    f: f64,
    g: f64,
    key: u64,
    parent: u32,
    circle: u32,
    side: f64,
    leave: Vec2,
    /// Index of the tangent in the roadmap's [`Roadmap::leaving`] of the parent's circle and
    /// side, or [`NO_EDGE`] (from the start, or to the goal).
    edge: u32,
    sweep: f64,
    arrive: Vec2,
    normal: Vec2,
}

impl PartialEq for Entry {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Entry {}
impl Ord for Entry {
    fn cmp(&self, other: &Self) -> Ordering {
        other.f.total_cmp(&self.f).then(self.g.total_cmp(&other.g))
    }
}
impl PartialOrd for Entry {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

/// The shortest path for the mover of `cs` from `start` to `goal` (see the module doc).
pub fn exact_path(
    cs: &CSpace,
    start: Vec2,
    goal: Vec2,
    cfg: &ExactConfig,
    stop: &Stop,
) -> ExactOutcome {
    let map = Roadmap::new(cs);
    exact_path_in(&map, cs, start, goal, cfg, stop)
}

/// Expansions the backward probe of [`exact_path_in`] may take: enough to exhaust a pocket
/// around the goal of a few corners, small beside a search that finds a path.
const PROBE_EXPANSIONS: usize = 8;

/// [`exact_path`] on a roadmap built beforehand from `cs`.
///
/// Before searching from the start, a search from the goal with [`PROBE_EXPANSIONS`] expansions
/// looks for a pocket: the free space is the same both ways, so a goal whose tangents are all
/// exhausted reaches nothing, and there is no path (the forward search would have to exhaust
/// everything reachable from the start to say so).
pub fn exact_path_in(
    map: &Roadmap,
    cs: &CSpace,
    start: Vec2,
    goal: Vec2,
    cfg: &ExactConfig,
    stop: &Stop,
) -> ExactOutcome {
    if !map.point_free(start) || !map.point_free(goal) {
        return ExactOutcome::Unsupported;
    }
    if map.segment_free(start, goal, SLACK) {
        return checked(cs, vec![start, goal]);
    }
    if let Search::Exhausted = astar(map, goal, start, PROBE_EXPANSIONS, stop) {
        // Once the stop has fired the caller hears that, as from any planner.
        return if stop.stopped() {
            ExactOutcome::Stopped
        } else {
            ExactOutcome::NoPath
        };
    }
    match astar(map, start, goal, cfg.max_expansions, stop) {
        Search::Found(path) => checked(cs, path),
        Search::Exhausted => ExactOutcome::NoPath,
        Search::Budget => ExactOutcome::Budget,
        Search::Stopped => ExactOutcome::Stopped,
    }
}

/// How one A* over the tangents ended.
enum Search {
    /// The shortest polyline from the start to the goal (not yet checked unshrunk).
    Found(Vec<Vec2>),
    /// Every tangent reachable from the start was expanded.
    Exhausted,
    /// More than the given expansions were needed.
    Budget,
    Stopped,
}

/// A* from `start` to `goal` over the tangents of `map`, both points free (see the module doc).
fn astar(map: &Roadmap, start: Vec2, goal: Vec2, max_expansions: usize, stop: &Stop) -> Search {
    let q = Query { map, start, goal };
    let mut reached: Vec<Reached> = Vec::new();
    let mut closed: FxHashSet<u64> = FxHashSet::default();
    let mut segment_ok: FxHashMap<u64, bool> = FxHashMap::default();
    let mut open = BinaryHeap::new();
    let mut poll = stop.poll();
    reached.push(Reached {
        circle: START,
        side: 1.0,
        arrive: start,
        normal: Vec2::X,
        g: 0.0,
        parent: u32::MAX,
        sweep: 0.0,
    });
    q.expand(&reached[0], 0, &mut open, &closed);
    let mut expansions = 0usize;
    while let Some(e) = open.pop() {
        if closed.contains(&e.key) {
            continue;
        }
        let p = reached[e.parent as usize];
        let check = || {
            (e.circle == GOAL || map.point_free(e.arrive))
                && map.segment_free(e.leave, e.arrive, SLACK)
        };
        let ok = if e.edge == NO_EDGE {
            *segment_ok.entry(e.key).or_insert_with(check)
        } else {
            map.leaving(p.circle, p.side)[e.edge as usize].free(check)
        };
        if !ok {
            continue;
        }
        if e.sweep > 0.0 {
            let c = q.circle(p.circle);
            if !map.arc_free(&c, p.arrive, p.side, p.normal, e.sweep) {
                continue;
            }
        }
        closed.insert(e.key);
        reached.push(Reached {
            circle: e.circle,
            side: e.side,
            arrive: e.arrive,
            normal: e.normal,
            g: e.g,
            parent: e.parent,
            sweep: e.sweep,
        });
        let here = (reached.len() - 1) as u32;
        if e.circle == GOAL {
            return Search::Found(polyline(&reached, here, &|i| q.circle(i)));
        }
        expansions += 1;
        if poll.stopped() {
            return Search::Stopped;
        }
        if expansions > max_expansions {
            return Search::Budget;
        }
        q.expand(&reached[here as usize], here, &mut open, &closed);
    }
    Search::Exhausted
}

/// One query's circles: the roadmap's, and the start and goal as points.
struct Query<'a> {
    map: &'a Roadmap,
    start: Vec2,
    goal: Vec2,
}

impl Query<'_> {
    fn circle(&self, i: u32) -> Circle {
        match i {
            START => Circle::point(self.start),
            GOAL => Circle::point(self.goal),
            i => self.map.circles()[i as usize],
        }
    }

    /// Queues every tangent that leaves state `r` (index `from`) in its circle's cone, turning
    /// the way its side says, and arrives in the cone of its target: to the corner circles (the
    /// roadmap's [`Roadmap::leaving`], or from the start, computed here), then to the goal.
    fn expand(
        &self,
        r: &Reached,
        from: u32,
        open: &mut BinaryHeap<Entry>,
        closed: &FxHashSet<u64>,
    ) {
        let a = self.circle(r.circle);
        if r.circle == START {
            let n = self.map.circles().len() as u32;
            for k in 0..n {
                let b = self.circle(k);
                for sb in [1.0, -1.0] {
                    let Some((leave, arrive, rt)) = tangent(&a, r.side, &b, sb) else {
                        continue;
                    };
                    if !b.supports(rt * sb) {
                        continue;
                    }
                    let t = Tangent::new(k, sb, leave, arrive, rt);
                    self.queue(r, from, &a, &t, NO_EDGE, open, closed);
                }
            }
        } else {
            for (i, t) in self.map.leaving(r.circle, r.side).iter().enumerate() {
                self.queue(r, from, &a, &t.tangent, i as u32, open, closed);
            }
        }
        let b = self.circle(GOAL);
        let Some((leave, arrive, rt)) = tangent(&a, r.side, &b, 1.0) else {
            return;
        };
        if r.circle != START && !a.supports(rt * r.side) {
            return;
        }
        let t = Tangent::new(GOAL, 1.0, leave, arrive, rt);
        self.queue(r, from, &a, &t, NO_EDGE, open, closed);
    }

    /// Queues tangent `t` leaving state `r` (index `from`, on circle `a`; the tangent's index
    /// in the roadmap's [`Roadmap::leaving`] of `a`, or [`NO_EDGE`]) unless its state was
    /// expanded or the turn on `a` to it leaves the cone; both cones are checked already.
    #[allow(clippy::too_many_arguments)]
    fn queue(
        &self,
        r: &Reached,
        from: u32,
        a: &Circle,
        t: &Tangent,
        edge: u32,
        open: &mut BinaryHeap<Entry>,
        closed: &FxHashSet<u64>,
    ) {
        let kk = key(r.circle, r.side, t.target, t.side);
        if closed.contains(&kk) {
            return;
        }
        let sweep = if r.circle == START {
            0.0
        } else {
            match a.sweep(r.side, r.normal, t.rt * r.side) {
                Some(s) => s,
                None => return,
            }
        };
        let g = r.g + a.radius * sweep + t.length;
        open.push(Entry {
            f: g + (self.goal - t.arrive).length(),
            g,
            key: kk,
            parent: from,
            circle: t.target,
            side: t.side,
            leave: t.leave,
            edge,
            sweep,
            arrive: t.arrive,
            normal: t.rt * t.side,
        });
    }
}

/// The polyline of the chain of states ending at `last`: each state's arc chords, then the
/// tangent to the next.
fn polyline(reached: &[Reached], last: u32, circle: &impl Fn(u32) -> Circle) -> Vec<Vec2> {
    let mut chain = Vec::new();
    let mut i = last;
    while i != u32::MAX {
        chain.push(i);
        i = reached[i as usize].parent;
    }
    chain.reverse();
    let mut path = vec![reached[chain[0] as usize].arrive];
    for w in chain.windows(2) {
        let (p, q) = (reached[w[0] as usize], reached[w[1] as usize]);
        path.extend(circle(p.circle).arc_points(p.side, p.normal, q.sweep));
        path.push(q.arrive);
    }
    path.dedup_by(|a, b| (*a - *b).length() < 1e-12);
    path
}

/// The polyline if every piece passes the unshrunk check.
fn checked(cs: &CSpace, path: Vec<Vec2>) -> ExactOutcome {
    if path.windows(2).all(|w| cs.segment_free(w[0], w[1])) {
        ExactOutcome::Found(path)
    } else {
        ExactOutcome::Unsupported
    }
}

#[cfg(test)]
mod tests {
    use rand::{Rng, SeedableRng};

    use super::*;
    use crate::motion::cspace::CObstacle;
    use crate::motion::test_shapes::box_obstacle;

    /// The goal-side probe only ever says "no path" when the search from the start, run to
    /// exhaustion, says so too; and a path found is the one the search alone finds. Random
    /// rooms of boxes, with some goals walled into pockets.
    #[test]
    fn the_probe_agrees_with_the_full_search() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(5);
        let (mut none, mut found) = (0, 0);
        for _ in 0..300 {
            let mut obstacles = Vec::new();
            for i in 0..rng.random_range(3..12) {
                let c = Vec2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0));
                let h = Vec2::new(rng.random_range(0.05..0.6), rng.random_range(0.05..0.6));
                obstacles.push(box_obstacle(c, h, rng.random_range(0.0..0.3), i));
            }
            let goal = Vec2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0));
            if rng.random_bool(0.5) {
                // A ring of four walls around the goal, sometimes with a gap.
                let gap = if rng.random_bool(0.5) { 0.0 } else { 0.5 };
                for (k, (dx, dy, hx, hy)) in [
                    (0.0, 0.6, 0.7, 0.05),
                    (0.0, -0.6, 0.7, 0.05),
                    (0.6, gap, 0.05, 0.7 - gap),
                    (-0.6, 0.0, 0.05, 0.7),
                ]
                .into_iter()
                .enumerate()
                {
                    let (c, h) = (goal + Vec2::new(dx, dy), Vec2::new(hx, hy));
                    obstacles.push(box_obstacle(c, h, 0.1, 100 + k));
                }
            }
            let cs = CSpace::from_obstacles(obstacles, [-3.0, 3.0, -3.0, 3.0]);
            let start = Vec2::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0));
            let map = Roadmap::new(&cs);
            if !map.point_free(start)
                || !map.point_free(goal)
                || map.segment_free(start, goal, SLACK)
            {
                continue;
            }
            let stop = Stop::never();
            let cfg = ExactConfig::default();
            let alone = astar(&map, start, goal, cfg.max_expansions, &stop);
            match (exact_path_in(&map, &cs, start, goal, &cfg, &stop), alone) {
                (ExactOutcome::NoPath, Search::Exhausted) => none += 1,
                (ExactOutcome::Found(p), Search::Found(q)) => {
                    assert_eq!(p, q);
                    found += 1;
                }
                (ExactOutcome::Unsupported, Search::Found(_)) => {}
                (a, _) => panic!("probe and search disagree: {a:?} from {start} to {goal}"),
            }
        }
        assert!(none > 20 && found > 20, "{none} {found}");
    }

    /// A roadmap that has answered queries (its tangents and their checks kept) answers the
    /// next one exactly as a fresh roadmap does: random rooms, many queries per roadmap.
    #[test]
    fn a_used_roadmap_answers_as_a_fresh_one() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(8);
        let mut found = 0;
        for _ in 0..40 {
            let obstacles: Vec<CObstacle> = (0..rng.random_range(3..10))
                .map(|i| {
                    let c = Vec2::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0));
                    let h = Vec2::new(rng.random_range(0.05..0.6), rng.random_range(0.05..0.6));
                    box_obstacle(c, h, rng.random_range(0.0..0.3), i)
                })
                .collect();
            let cs = CSpace::from_obstacles(obstacles, [-3.0, 3.0, -3.0, 3.0]);
            let used = Roadmap::new(&cs);
            let start = Vec2::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0));
            for _ in 0..20 {
                let goal = Vec2::new(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0));
                let (stop, cfg) = (Stop::never(), ExactConfig::default());
                let again = exact_path_in(&used, &cs, start, goal, &cfg, &stop);
                let fresh = exact_path_in(&Roadmap::new(&cs), &cs, start, goal, &cfg, &stop);
                assert_eq!(again, fresh);
                found += usize::from(matches!(again, ExactOutcome::Found(ref p) if p.len() > 2));
            }
        }
        assert!(found > 100, "{found}");
    }
}
