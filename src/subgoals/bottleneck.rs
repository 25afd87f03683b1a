//! Btl: bottleneck subgoals from the "paths density" of a rasterised grid graph.
//!
//! The scene is rasterised into cells; a cell is a vertex when the object fits at its center, or
//! else at a point of the cell on the outline of one of its C-obstacles (the nearest to the
//! center: see [`snap`]), so that a passage exactly as wide as the object, at any angle and
//! offset, still has vertices along it. Neighbouring vertices are joined when the object can
//! move between them. Shortest paths
//! run from the vertices in a small area around the object to all others; the paths density of
//! a vertex is the number of those paths passing through it divided by the number of vertices.
//! Narrow passages that many paths must cross get the highest density.

use std::collections::BinaryHeap;

use rand::Rng;

use crate::geometry::{COLLISION_TOLERANCE, Vec2};
use crate::keyframes::object_fits;
use crate::motion::{CSpace, ExactConfig, ExactOutcome, Roadmap, exact_path_in, length};
use crate::state::State;
use crate::stop::Stop;
use crate::task::Task;

/// Most cells along a side of the grid graph (a scene with huge limits and no walls is cut to
/// this).
const MAX_SIDE: usize = 400;

/// The paths density over a grid.
#[derive(Debug, Clone, PartialEq)]
pub struct DensityGrid {
    /// Center of cell (0, 0), meters.
    pub origin: Vec2,
    /// Cell side, meters.
    pub cell: f64,
    pub width: usize,
    pub height: usize,
    /// Row-major, `width * height`; 0 where the object does not fit.
    pub density: Vec<f64>,
    /// Row-major, `width * height`: each cell's vertex, where the object fits (the cell's center
    /// when it fits there), meters; the center where the cell has no vertex (density 0).
    pub points: Vec<Vec2>,
}

impl DensityGrid {
    /// Center of cell (i, j).
    pub fn center(&self, i: usize, j: usize) -> Vec2 {
        self.origin + Vec2::new(i as f64, j as f64) * self.cell
    }

    /// Up to `n` cell centers drawn with probability proportional to their density, distinct.
    pub fn sample(&self, n: usize, rng: &mut impl Rng) -> Vec<Vec2> {
        let mut weights: Vec<(usize, f64)> = self
            .density
            .iter()
            .copied()
            .enumerate()
            .filter(|(_, d)| *d > 0.0)
            .collect();
        let mut out = Vec::new();
        while out.len() < n && !weights.is_empty() {
            let total: f64 = weights.iter().map(|w| w.1).sum();
            let mut t = rng.random_range(0.0..total);
            let mut pick = weights.len() - 1;
            for (k, w) in weights.iter().enumerate() {
                if t < w.1 {
                    pick = k;
                    break;
                }
                t -= w.1;
            }
            let (idx, _) = weights.swap_remove(pick);
            out.push(
                self.points
                    .get(idx)
                    .copied()
                    .unwrap_or_else(|| self.center(idx % self.width, idx / self.width)),
            );
        }
        out
    }
}

#[derive(PartialEq)]
struct Item(f64, usize);
impl Eq for Item {}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        o.0.total_cmp(&self.0).then(o.1.cmp(&self.1))
    }
}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}

/// The paths density for `object` in configuration `state`, on cells of `cell` meters over
/// the task's bounds; sources are the vertices within `source_radius` of the object. Polls
/// `stop` per cell and per search step; once it fires, the density so far is returned and
/// must not be used (the caller asks the stop).
pub fn paths_density(
    task: &Task,
    state: &State,
    object: usize,
    cell: f64,
    source_radius: f64,
    stop: &Stop,
) -> DensityGrid {
    let mut poll = stop.poll();
    let world = task.world();
    let [x0, x1, y0, y1] = task.bounds();
    let width = (((x1 - x0) / cell).floor() as usize).clamp(1, MAX_SIDE);
    let height = (((y1 - y0) / cell).floor() as usize).clamp(1, MAX_SIDE);
    let origin = Vec2::new(x0 + cell / 2.0, y0 + cell / 2.0);
    let n = width * height;
    let at = |k: usize| origin + Vec2::new((k % width) as f64, (k / width) as f64) * cell;
    let space = CSpace::object_alone(world, &state.objects, object);
    let points: Vec<Option<Vec2>> = (0..n)
        .map(|k| {
            if poll.stopped() {
                None
            } else if object_fits(world, state, object, at(k)) {
                Some(at(k))
            } else {
                snap(&space, at(k), cell / 2.0).filter(|&p| object_fits(world, state, object, p))
            }
        })
        .collect();
    let fits: Vec<bool> = points.iter().map(Option::is_some).collect();
    let point = |k: usize| points[k].unwrap_or_else(|| at(k));
    let snapped = |k: usize| points[k].is_some_and(|p| p != at(k));
    // A snapped vertex lies in a passage with no room to spare, where a straight step to a
    // neighbour often leaves it: those steps are the exact planner's shortest path in the
    // object's C-space instead, when it is short.
    let map = std::cell::OnceCell::new();
    let exact = ExactConfig {
        max_expansions: STEP_EXPANSIONS,
    };
    // Moving between neighbours: both ends and the midpoint fit, or (next to a snapped vertex)
    // a short exact path; the cost, in cells.
    let step = |a: usize, b: usize, straight: f64| -> Option<f64> {
        if !(fits[a] && fits[b]) {
            return None;
        }
        let (pa, pb) = (point(a), point(b));
        if object_fits(world, state, object, (pa + pb) / 2.0) {
            return Some(if snapped(a) || snapped(b) {
                (pb - pa).length() / cell
            } else {
                straight
            });
        }
        if !(snapped(a) || snapped(b)) {
            return None;
        }
        if space.segment_free(pa, pb) {
            return Some((pb - pa).length() / cell);
        }
        let map = map.get_or_init(|| Roadmap::new(&space));
        match exact_path_in(map, &space, pa, pb, &exact, &Stop::never()) {
            ExactOutcome::Found(path) if length(&path) <= STEP_DETOUR * (pb - pa).length() => {
                Some(length(&path) / cell)
            }
            _ => None,
        }
    };
    let neighbours = |k: usize| {
        let (i, j) = ((k % width) as i64, (k / width) as i64);
        let mut v = Vec::with_capacity(8);
        for (di, dj) in crate::motion::NEIGHBOURS_8 {
            let (a, b) = (i + i64::from(di), j + i64::from(dj));
            if a >= 0 && b >= 0 && (a as usize) < width && (b as usize) < height {
                let cost = if di != 0 && dj != 0 {
                    std::f64::consts::SQRT_2
                } else {
                    1.0
                };
                v.push((b as usize * width + a as usize, cost));
            }
        }
        v
    };
    let mut adj: Vec<Vec<(usize, f64)>> = vec![Vec::new(); n];
    for (k, list) in adj.iter_mut().enumerate() {
        if fits[k] && !poll.stopped() {
            *list = neighbours(k)
                .into_iter()
                .filter_map(|(m, c)| step(k, m, c).map(|c| (m, c)))
                .collect();
        }
    }
    let here = state.objects[object];
    let mut sources: Vec<usize> = (0..n)
        .filter(|&k| fits[k] && (point(k) - here).length() <= source_radius)
        .collect();
    if sources.is_empty()
        && let Some(k) = (0..n).filter(|&k| fits[k]).min_by(|&a, &b| {
            (point(a) - here)
                .length()
                .total_cmp(&(point(b) - here).length())
        })
    {
        sources.push(k);
    }
    let vertices = fits.iter().filter(|f| **f).count().max(1);
    let mut count = vec![0.0f64; n];
    for &s in &sources {
        let mut dist = vec![f64::INFINITY; n];
        let mut pred = vec![usize::MAX; n];
        let mut heap = BinaryHeap::new();
        dist[s] = 0.0;
        heap.push(Item(0.0, s));
        while let Some(Item(d, k)) = heap.pop() {
            if d > dist[k] || poll.stopped() {
                continue;
            }
            for &(m, c) in &adj[k] {
                if d + c < dist[m] {
                    dist[m] = d + c;
                    pred[m] = k;
                    heap.push(Item(d + c, m));
                }
            }
        }
        for t in 0..n {
            if t == s || !dist[t].is_finite() || poll.stopped() {
                continue;
            }
            let mut k = pred[t];
            while k != s && k != usize::MAX {
                count[k] += 1.0;
                k = pred[k];
            }
        }
    }
    let density = count.into_iter().map(|c| c / vertices as f64).collect();
    DensityGrid {
        origin,
        cell,
        width,
        height,
        density,
        points: (0..n).map(point).collect(),
    }
}

/// Expansions of the exact planner for one step next to a snapped vertex.
const STEP_EXPANSIONS: usize = 2_000;
/// A step next to a snapped vertex counts only if its exact path is at most this many times the
/// straight distance: a neighbour, not a way round.
const STEP_DETOUR: f64 = 1.5;

/// Projections onto a C-obstacle's outline tried per cell before giving up (a point between two
/// or three outlines needs one each).
const SNAP_STEPS: usize = 4;

/// A point within `half` meters (in x and in y) of `center` that is inside no C-obstacle of
/// `space`, found by projecting onto the outline of the deepest C-obstacle it is in, up to
/// [`SNAP_STEPS`] times; `None` when that leaves the cell or does not get free. A passage exactly
/// as wide as the object is a line of such points: a cell it crosses, with its center in a wall,
/// snaps to it.
fn snap(space: &CSpace, center: Vec2, half: f64) -> Option<Vec2> {
    let mut p = center;
    for step in 0..=SNAP_STEPS {
        let deepest = space
            .nearest(p)
            .filter(|(d, _)| *d < -COLLISION_TOLERANCE / 10.0);
        let Some((depth, c)) = deepest else {
            let d = p - center;
            return (d.x.abs() <= half && d.y.abs() <= half).then_some(p);
        };
        // From the center, an outline farther than the cell's corners is outside the cell.
        if step == 0 && -depth > half * std::f64::consts::SQRT_2 {
            return None;
        }
        p = c.nearest_outline_point(p);
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::RoundedBox;
    use crate::puzzle::{Puzzle, Wall};

    /// `p` in the frame turned by `angle` radians (and shifted by nothing): world coordinates.
    fn turned(p: [f64; 2], angle: f64) -> [f64; 2] {
        let (s, c) = angle.sin_cos();
        [c * p[0] - s * p[1], s * p[0] + c * p[1]]
    }

    /// The free cube's arena split by a wall 0.1 m thick with a slot exactly as wide as the cube
    /// (0.3 m, zero clearance) at `offset` meters along it, the wall and the cube turned by
    /// `angle`; the cube starts below the wall.
    fn slotted(angle: f64, offset: f64) -> Puzzle {
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("puzzles/free-cube.toml");
        let mut p = crate::puzzle::load(&path).expect("loads").puzzle;
        let color = p.walls[0].color;
        let (lo, hi) = (offset - 0.15, offset + 0.15);
        for (name, from, to) in [("left", -3.0, lo), ("right", hi, 3.0)] {
            p.walls.push(Wall {
                name: name.into(),
                shape: RoundedBox {
                    center: turned([(from + to) / 2.0, 0.0], angle),
                    size: [to - from, 0.1],
                    radius: 0.02,
                    angle,
                },
                color,
            });
        }
        let cube = &mut p.objects[0];
        cube.shape.center = turned([0.6, -1.0], angle);
        cube.shape.angle = angle;
        p
    }

    #[test]
    fn a_slot_exactly_as_wide_as_the_object_off_the_grid_has_vertices_and_is_the_bottleneck() {
        for (angle, offset) in [(17f64.to_radians(), 0.0137), (30f64.to_radians(), -0.2213)] {
            let task = Task::new(slotted(angle, offset));
            let state = task.start();
            let cube = task.goal_object();
            let d = paths_density(&task, &state, cube, 0.1, 0.2, &Stop::never());
            // In the slot's own frame.
            let local = |p: Vec2| Vec2::from(turned(p.to_array(), -angle));
            // On the slot's center line, well inside the cube's C-obstacle band (0.2 m either
            // side of the wall's center line, less the 0.04 m rounding at its mouths).
            let in_slot = |p: Vec2| {
                let q = local(p);
                (q.x - offset).abs() < 1e-3 && q.y.abs() <= 0.15
            };
            let world = task.world();
            let mut slot_vertices = 0;
            for (k, (&v, &p)) in d.density.iter().zip(&d.points).enumerate() {
                if v > 0.0 {
                    assert!(object_fits(world, &state, cube, p), "{p:?} does not fit");
                    let c = d.center(k % d.width, k / d.width);
                    let off = p - c;
                    assert!(off.x.abs() <= 0.05 + 1e-12 && off.y.abs() <= 0.05 + 1e-12);
                    slot_vertices += usize::from(in_slot(p));
                }
            }
            assert!(slot_vertices >= 1, "angle {angle}: no vertex in the slot");
            // Every path from the cube to the far side crosses the slot: its vertices carry
            // nearly the highest density (the vertices on the way to its mouth carry as much).
            let max = d.density.iter().copied().fold(0.0, f64::max);
            let slot = d
                .density
                .iter()
                .zip(&d.points)
                .filter(|(_, p)| in_slot(**p))
                .map(|(v, _)| *v)
                .fold(0.0, f64::max);
            assert!(
                slot >= 0.9 * max && max > 0.0,
                "angle {angle}: slot density {slot}, highest {max}"
            );
            // Vertices beyond the wall are reached through it.
            assert!(
                d.density
                    .iter()
                    .zip(&d.points)
                    .any(|(&v, &p)| v > 0.0 && local(p).y > 0.3)
            );
        }
    }
}
