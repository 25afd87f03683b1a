//! Aggregates of run records per (scene, method): the numbers a Table I cell shows.

use std::collections::{BTreeMap, HashSet};

use super::runs::{RunKey, RunRecord};

/// Runs with distinct keys, in their first-seen order; later duplicates (the same run recorded
/// twice, e.g. by overlapping shards) are dropped and counted.
pub fn dedup(records: Vec<RunRecord>) -> (Vec<RunRecord>, usize) {
    let mut seen: HashSet<RunKey> = HashSet::new();
    let mut out = Vec::with_capacity(records.len());
    let mut dropped = 0;
    for r in records {
        if seen.insert(r.key()) {
            out.push(r);
        } else {
            dropped += 1;
        }
    }
    (out, dropped)
}

/// Mean and sample standard deviation (0 for fewer than two values); `None` when empty.
pub fn mean_std(v: &[f64]) -> Option<(f64, f64)> {
    if v.is_empty() {
        return None;
    }
    let n = v.len() as f64;
    let mean = v.iter().sum::<f64>() / n;
    let var = if v.len() > 1 {
        v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)
    } else {
        0.0
    };
    Some((mean, var.sqrt()))
}

/// The median; `None` when empty.
pub fn median(v: &[f64]) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let m = s.len() / 2;
    Some(if s.len() % 2 == 1 {
        s[m]
    } else {
        (s[m - 1] + s[m]) / 2.0
    })
}

/// What the runs of one (scene, method) came to.
#[derive(Debug, Clone, PartialEq)]
pub struct CellStats {
    pub scene: String,
    pub method: String,
    pub runs: usize,
    pub solved: usize,
    /// Times of the solved runs, seconds, in run order.
    pub solved_times: Vec<f64>,
    /// Times of the solved runs less the time spent computing subgoals, seconds.
    pub without_subgoals: Vec<f64>,
    /// Of the solved runs, in run order: the reported plans' pick-places and lengths (meters),
    /// the raw plans' (before the optimizer), and the optimizer's time (seconds).
    pub carries: Vec<f64>,
    pub carries_raw: Vec<f64>,
    pub lengths: Vec<f64>,
    pub lengths_raw: Vec<f64>,
    pub optimize_times: Vec<f64>,
    /// Of the solved runs, the first plans' pick-places and lengths after the optimizer, before
    /// the anytime improvement (equal to the reported ones where it did not run).
    pub carries_optimized: Vec<f64>,
    pub lengths_optimized: Vec<f64>,
    /// Improvement rounds completed per solved run, where the anytime improvement ran.
    pub improve_rounds: Vec<f64>,
    pub obstacles: usize,
    pub occluded: bool,
}

impl CellStats {
    /// Percentage of runs solved.
    pub fn rate(&self) -> f64 {
        if self.runs == 0 {
            0.0
        } else {
            100.0 * self.solved as f64 / self.runs as f64
        }
    }

    /// Mean and standard deviation of the solved runs' times.
    pub fn time(&self) -> Option<(f64, f64)> {
        mean_std(&self.solved_times)
    }
}

/// Per (scene, method) aggregates, sorted by scene then method name.
pub fn cells(records: &[RunRecord]) -> BTreeMap<(String, String), CellStats> {
    let mut by: BTreeMap<(String, String), Vec<&RunRecord>> = BTreeMap::new();
    for r in records {
        by.entry((r.scene.clone(), r.method.clone()))
            .or_default()
            .push(r);
    }
    by.into_iter()
        .map(|(k, mut rs)| {
            rs.sort_by_key(|r| r.run);
            let solved: Vec<&&RunRecord> = rs.iter().filter(|r| r.solved).collect();
            // A count of every solved run that has one, as f64 for the statistics.
            let counts = |f: fn(&RunRecord) -> Option<usize>| -> Vec<f64> {
                solved
                    .iter()
                    .filter_map(|r| f(r))
                    .map(|c| c as f64)
                    .collect()
            };
            let stats = CellStats {
                scene: k.0.clone(),
                method: k.1.clone(),
                runs: rs.len(),
                solved: solved.len(),
                solved_times: solved.iter().map(|r| r.time).collect(),
                without_subgoals: solved
                    .iter()
                    .map(|r| (r.time - r.subgoal_time).max(0.0))
                    .collect(),
                carries: counts(|r| r.carries),
                carries_raw: counts(|r| r.carries_raw),
                lengths: solved.iter().filter_map(|r| r.length).collect(),
                lengths_raw: solved.iter().filter_map(|r| r.length_raw).collect(),
                optimize_times: solved.iter().map(|r| r.optimize_time).collect(),
                carries_optimized: counts(|r| r.carries_optimized),
                lengths_optimized: solved.iter().filter_map(|r| r.length_optimized).collect(),
                improve_rounds: solved
                    .iter()
                    .filter(|r| r.improve > 0.0)
                    .map(|r| r.improve_rounds as f64)
                    .collect(),
                obstacles: rs[0].obstacles,
                occluded: rs[0].occluded,
            };
            (k, stats)
        })
        .collect()
}

/// Solved and total runs of one method, over all runs, the runs on scenes without occlusion and
/// those on occluded scenes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct SuccessRate {
    pub all: (usize, usize),
    pub in_sight: (usize, usize),
    pub occluded: (usize, usize),
}

/// [`SuccessRate`] per method.
pub fn success_rates(records: &[RunRecord]) -> BTreeMap<String, SuccessRate> {
    let mut out: BTreeMap<String, SuccessRate> = BTreeMap::new();
    for r in records {
        let s = out.entry(r.method.clone()).or_default();
        let add = |p: &mut (usize, usize)| {
            p.0 += usize::from(r.solved);
            p.1 += 1;
        };
        add(&mut s.all);
        if r.occluded {
            add(&mut s.occluded);
        } else {
            add(&mut s.in_sight);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_std_and_median_by_hand() {
        assert_eq!(mean_std(&[]), None);
        assert_eq!(mean_std(&[2.0]), Some((2.0, 0.0)));
        let (m, s) = mean_std(&[1.0, 2.0, 3.0, 4.0]).unwrap();
        assert!((m - 2.5).abs() < 1e-12);
        assert!((s - (5.0f64 / 3.0).sqrt()).abs() < 1e-12);
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 2.0, 3.0]), Some(2.5));
    }
}
