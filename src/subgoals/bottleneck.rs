//! Btl: bottleneck subgoals from the "paths density" of a rasterised grid graph.
//!
//! The scene is rasterised into cells; a cell is a vertex when the object fits at its center,
//! and neighbouring vertices are joined when the object can move between them. Shortest paths
//! run from the vertices in a small area around the object to all others; the paths density of
//! a vertex is the number of those paths passing through it divided by the number of vertices.
//! Narrow passages that many paths must cross get the highest density.

use std::collections::BinaryHeap;

use rand::Rng;

use crate::geometry::Vec2;
use crate::keyframes::object_fits;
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
            out.push(self.center(idx % self.width, idx / self.width));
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
    let fits: Vec<bool> = (0..n)
        .map(|k| !poll.stopped() && object_fits(world, state, object, at(k)))
        .collect();
    // Moving between neighbours: both ends and the midpoint fit.
    let step_ok = |a: usize, b: usize| {
        fits[a] && fits[b] && object_fits(world, state, object, (at(a) + at(b)) / 2.0)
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
                .filter(|&(m, _)| step_ok(k, m))
                .collect();
        }
    }
    let here = state.objects[object];
    let mut sources: Vec<usize> = (0..n)
        .filter(|&k| fits[k] && (at(k) - here).length() <= source_radius)
        .collect();
    if sources.is_empty()
        && let Some(k) = (0..n)
            .filter(|&k| fits[k])
            .min_by(|&a, &b| (at(a) - here).length().total_cmp(&(at(b) - here).length()))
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
    }
}
