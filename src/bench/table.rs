//! `table.md`: the report in the layout of the paper's Table I, with the paper's numbers beside
//! ours, then success rates by occlusion and the time against the number of obstacles.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt::Write as _;

use super::paper::{PAPER_SUCCESS, PaperCell, PaperTable};
use super::runs::RunRecord;
use super::summary::{CellStats, cells, mean_std, median, success_rates};
use crate::search::Preset;

/// Scenes above this count get no per-scene table in `table.md` (see `summary.csv`).
pub const MAX_TABLE_SCENES: usize = 40;

/// Seconds with about three significant digits.
pub fn secs(t: f64) -> String {
    if t == 0.0 {
        "0".into()
    } else if t < 0.01 {
        format!("{t:.4}")
    } else if t < 1.0 {
        format!("{t:.3}")
    } else if t < 100.0 {
        format!("{t:.2}")
    } else {
        format!("{t:.1}")
    }
}

fn ours(c: Option<&CellStats>) -> String {
    let Some(c) = c else {
        return "n/a".into();
    };
    let Some((m, s)) = c.time() else {
        return format!("- (0/{})", c.runs);
    };
    let mut out = format!("{} ± {}", secs(m), secs(s));
    if c.method == "btl-fpr"
        && let Some((w, _)) = mean_std(&c.without_subgoals)
    {
        let _ = write!(out, " [{}]", secs(w));
    }
    if c.solved < c.runs {
        let _ = write!(out, " ({:.0} %)", c.rate());
    }
    out
}

fn paper(p: Option<&PaperCell>) -> String {
    let Some(p) = p else {
        return String::new();
    };
    if !p.solved {
        return "-".into();
    }
    let Some(m) = p.mean else {
        return String::new();
    };
    let mut out = format!("{m} ± {}", p.std.unwrap_or(0.0));
    if let Some(w) = p.without_subgoals {
        let _ = write!(out, " [{w}]");
    }
    if let Some(r) = p.rate
        && r < 100.0
    {
        let _ = write!(out, " ({r:.0} %)");
    }
    out
}

fn speedup(c: Option<&CellStats>, p: Option<&PaperCell>) -> String {
    match (
        c.and_then(CellStats::time),
        p.filter(|p| p.solved).and_then(|p| p.mean),
    ) {
        (Some((m, _)), Some(pm)) if m > 0.0 => {
            let x = pm / m;
            if x >= 10.0 {
                format!("{x:.0}x")
            } else {
                format!("{x:.1}x")
            }
        }
        _ => String::new(),
    }
}

fn pct(p: (usize, usize)) -> String {
    if p.1 == 0 {
        "n/a".into()
    } else {
        format!("{:.1} % ({}/{})", 100.0 * p.0 as f64 / p.1 as f64, p.0, p.1)
    }
}

/// The methods present, in Table I order.
pub fn methods(records: &[RunRecord]) -> Vec<String> {
    let present: BTreeSet<&str> = records.iter().map(|r| r.method.as_str()).collect();
    let mut out: Vec<String> = Preset::ALL
        .iter()
        .map(|p| p.name())
        .filter(|m| present.contains(m))
        .map(str::to_string)
        .collect();
    out.extend(
        present
            .iter()
            .filter(|m| m.parse::<Preset>().is_err())
            .map(|m| m.to_string()),
    );
    out
}

/// The scenes present: those in the paper's table in its order, then the others by name.
pub fn scenes(records: &[RunRecord], table: Option<&PaperTable>) -> Vec<String> {
    let present: BTreeSet<&str> = records.iter().map(|r| r.scene.as_str()).collect();
    let mut out = Vec::new();
    if let Some(t) = table {
        out.extend(
            t.rows
                .iter()
                .filter(|r| present.contains(r.stem.as_str()))
                .map(|r| r.stem.clone()),
        );
    }
    out.extend(
        present
            .iter()
            .filter(|s| !out.iter().any(|o| o == *s))
            .map(|s| s.to_string())
            .collect::<Vec<_>>(),
    );
    out
}

/// The whole markdown report.
pub fn render(records: &[RunRecord], table: Option<&PaperTable>) -> String {
    let mut md = String::new();
    let stats = cells(records);
    let methods = methods(records);
    let scenes = scenes(records, table);
    let hosts: BTreeSet<String> = records
        .iter()
        .map(|r| format!("{} ({}), subgoal {}", r.host, r.cpu, r.version))
        .collect();
    let timeouts: BTreeSet<String> = records.iter().map(|r| secs(r.timeout)).collect();
    let _ = writeln!(md, "# Benchmark report\n");
    let _ = writeln!(
        md,
        "{} runs on {} scenes with {} methods; time budget {} s per run.\n",
        records.len(),
        scenes.len(),
        methods.len(),
        timeouts.into_iter().collect::<Vec<_>>().join(", ")
    );
    for h in &hosts {
        let _ = writeln!(md, "- machine: {h}");
    }
    let _ = writeln!(
        md,
        "\nTimes are wall-clock seconds of one search on one thread: the mean ± standard \
         deviation over the solved runs, then the solution rate when below 100 %; `-` when \
         no run solved it; `n/a` when not run (hum-r needs Hum subgoals). For btl-fpr, the \
         number in brackets leaves out the time spent computing the bottleneck subgoals. The \
         paper's rows are its Table I (one i7-11700 core); speed-up = paper mean / our mean.\n"
    );
    if table.is_none() {
        let _ = writeln!(
            md,
            "The paper's table was not found, so its numbers are not shown (see `--paper`).\n"
        );
    }
    if scenes.len() <= MAX_TABLE_SCENES {
        let _ = writeln!(md, "## Table I\n");
        let _ = writeln!(md, "| Scene | | {} |", methods.join(" | "));
        let _ = writeln!(md, "|---|---|{}", "---|".repeat(methods.len()));
        for s in &scenes {
            let row = table.and_then(|t| t.row(s));
            let title = match row {
                Some(r) if r.name != *s => format!("{} ({s})", r.name),
                _ => s.clone(),
            };
            let cell = |m: &String| stats.get(&(s.clone(), m.clone()));
            let pc = |m: &String| row.and_then(|r| r.cells.get(m));
            let ours_row: Vec<String> = methods.iter().map(|m| ours(cell(m))).collect();
            let _ = writeln!(md, "| **{title}** | ours | {} |", ours_row.join(" | "));
            if row.is_some() {
                let p: Vec<String> = methods.iter().map(|m| paper(pc(m))).collect();
                let x: Vec<String> = methods.iter().map(|m| speedup(cell(m), pc(m))).collect();
                let _ = writeln!(md, "| | paper | {} |", p.join(" | "));
                let _ = writeln!(md, "| | speed-up | {} |", x.join(" | "));
            }
        }
        let _ = writeln!(md);
    } else {
        let _ = writeln!(
            md,
            "{} scenes: the per-scene numbers are in `summary.csv`.\n",
            scenes.len()
        );
    }
    if scenes.len() <= MAX_TABLE_SCENES {
        quality_section(&mut md, &stats, &scenes, &methods);
    }
    success_section(&mut md, records);
    scaling_section(&mut md, records, &methods);
    md
}

/// The mean of `v`, or `None`.
fn mean(v: &[f64]) -> Option<f64> {
    mean_std(v).map(|(m, _)| m)
}

/// One plan-quality cell: reported (raw) pick-places, then length.
fn quality(c: Option<&CellStats>) -> String {
    let Some(c) = c else {
        return "n/a".into();
    };
    let improved = !c.improve_rounds.is_empty();
    match (
        mean(&c.carries),
        mean(&c.carries_raw),
        mean(&c.lengths),
        mean(&c.lengths_raw),
        mean(&c.carries_optimized),
        mean(&c.lengths_optimized),
    ) {
        (Some(k), Some(kr), Some(l), Some(lr), Some(ko), Some(lo)) if improved => {
            format!("{k:.1} {{{ko:.1}}} ({kr:.1}) · {l:.1} m {{{lo:.1}}} ({lr:.1})")
        }
        (Some(k), Some(kr), Some(l), Some(lr), _, _) => {
            format!("{k:.1} ({kr:.1}) · {l:.1} m ({lr:.1})")
        }
        _ => "-".into(),
    }
}

fn quality_section(
    md: &mut String,
    stats: &BTreeMap<(String, String), CellStats>,
    scenes: &[String],
    methods: &[String],
) {
    let _ = writeln!(
        md,
        "## Plan quality
"
    );
    let _ = writeln!(
        md,
        "Per scene and method, over the solved runs: the mean pick-places of the reported plans \
         (after the plan optimizer), in brackets those of the plans as the search found them, \
         then the mean agent path length in meters, likewise. The last rows add the means over \
         the scenes where a method solved at least one run, and give the optimizer's mean \
         time.\n"
    );
    let improved = stats.values().any(|c| !c.improve_rounds.is_empty());
    if improved {
        let _ = writeln!(
            md,
            "The runs had an anytime improvement after their first plan (`--improve`): the \
             reported plans are its best, in braces the first plans after the optimizer, and \
             the last row gives the mean improvement rounds completed.\n"
        );
    }
    let _ = writeln!(md, "| Scene | {} |", methods.join(" | "));
    let _ = writeln!(md, "|---|{}", "---|".repeat(methods.len()));
    for s in scenes {
        let row: Vec<String> = methods
            .iter()
            .map(|m| quality(stats.get(&(s.clone(), m.clone()))))
            .collect();
        let _ = writeln!(md, "| {s} | {} |", row.join(" | "));
    }
    let cells_of = |m: &String| -> Vec<&CellStats> {
        scenes
            .iter()
            .filter_map(|s| stats.get(&(s.clone(), m.clone())))
            .collect()
    };
    let sums: Vec<String> = methods
        .iter()
        .map(|m| {
            let mut t = [0.0f64; 6];
            let mut n = 0;
            for c in cells_of(m) {
                if let (Some(k), Some(kr), Some(l), Some(lr), Some(ko), Some(lo)) = (
                    mean(&c.carries),
                    mean(&c.carries_raw),
                    mean(&c.lengths),
                    mean(&c.lengths_raw),
                    mean(&c.carries_optimized),
                    mean(&c.lengths_optimized),
                ) {
                    for (a, b) in t.iter_mut().zip([k, kr, l, lr, ko, lo]) {
                        *a += b;
                    }
                    n += 1;
                }
            }
            if improved {
                format!(
                    "{:.1} {{{:.1}}} ({:.1}) · {:.1} m {{{:.1}}} ({:.1}) over {n}",
                    t[0], t[4], t[1], t[2], t[5], t[3]
                )
            } else {
                format!(
                    "{:.1} ({:.1}) · {:.1} m ({:.1}) over {n}",
                    t[0], t[1], t[2], t[3]
                )
            }
        })
        .collect();
    let _ = writeln!(md, "| **sum of means** | {} |", sums.join(" | "));
    // Per method: the mean of one per-run value over all its cells, formatted, or "-".
    let pooled = |values: fn(&CellStats) -> &Vec<f64>, show: &dyn Fn(f64) -> String| {
        let row: Vec<String> = methods
            .iter()
            .map(|m| {
                let all: Vec<f64> = cells_of(m)
                    .iter()
                    .flat_map(|c| values(c).iter().copied())
                    .collect();
                mean(&all).map_or_else(|| "-".into(), show)
            })
            .collect();
        row.join(" | ")
    };
    let times = pooled(|c| &c.optimize_times, &|t| format!("{} s", secs(t)));
    let _ = writeln!(md, "| **optimizer time** | {times} |");
    if improved {
        let rounds = pooled(|c| &c.improve_rounds, &|r| format!("{r:.1}"));
        let _ = writeln!(md, "| **improvement rounds** | {rounds} |");
    }
    let _ = writeln!(md);
}

fn success_section(md: &mut String, records: &[RunRecord]) {
    let rates = success_rates(records);
    let occluded_scenes: BTreeSet<&str> = records
        .iter()
        .filter(|r| r.occluded)
        .map(|r| r.scene.as_str())
        .collect();
    let all_scenes: BTreeSet<&str> = records.iter().map(|r| r.scene.as_str()).collect();
    let _ = writeln!(md, "## Success rate by occlusion\n");
    let _ = writeln!(
        md,
        "Runs solved within the budget, over all scenes ({}), those where the goal object is in \
         sight of the agent ({}) and those where an obstacle occludes it ({}). The paper's \
         figures are for its 360 generated scenes (238 in sight, 122 occluded).\n",
        all_scenes.len(),
        all_scenes.len() - occluded_scenes.len(),
        occluded_scenes.len()
    );
    let _ = writeln!(
        md,
        "| Method | all | in sight | occluded | paper: all | in sight | occluded |"
    );
    let _ = writeln!(md, "|---|---|---|---|---|---|---|");
    for (m, r) in &rates {
        let p = PAPER_SUCCESS.iter().find(|(pm, _)| pm == m);
        let ps = p.map_or_else(
            || " | | ".to_string(),
            |(_, v)| format!("{} % | {} % | {} %", v[0], v[1], v[2]),
        );
        let _ = writeln!(
            md,
            "| {m} | {} | {} | {} | {ps} |",
            pct(r.all),
            pct(r.in_sight),
            pct(r.occluded)
        );
    }
    let _ = writeln!(md);
}

fn scaling_section(md: &mut String, records: &[RunRecord], methods: &[String]) {
    let counts: BTreeSet<usize> = records.iter().map(|r| r.obstacles).collect();
    if counts.len() < 2 {
        return;
    }
    let _ = writeln!(md, "## Time against the number of obstacles\n");
    let _ = writeln!(
        md,
        "Per number of movable obstacles: solved runs / runs, then the median and the mean \
         time of the solved runs, seconds (plotted in scaling.svg).\n"
    );
    let _ = writeln!(md, "| Obstacles | {} |", methods.join(" | "));
    let _ = writeln!(md, "|---|{}", "---|".repeat(methods.len()));
    let mut by: BTreeMap<(usize, &str), Vec<&RunRecord>> = BTreeMap::new();
    for r in records {
        by.entry((r.obstacles, r.method.as_str()))
            .or_default()
            .push(r);
    }
    for k in counts {
        let row: Vec<String> = methods
            .iter()
            .map(|m| match by.get(&(k, m.as_str())) {
                None => "n/a".into(),
                Some(rs) => {
                    let t: Vec<f64> = rs.iter().filter(|r| r.solved).map(|r| r.time).collect();
                    match (median(&t), mean_std(&t)) {
                        (Some(med), Some((mean, _))) => {
                            format!("{}/{}: {} / {}", t.len(), rs.len(), secs(med), secs(mean))
                        }
                        _ => format!("0/{}", rs.len()),
                    }
                }
            })
            .collect();
        let _ = writeln!(md, "| {k} | {} |", row.join(" | "));
    }
    let _ = writeln!(md);
}
