//! CSV exports of a bench, for pandas and spreadsheets: every run, and the per-cell summary.

use std::fmt::Write as _;

use super::paper::PaperTable;
use super::runs::RunRecord;
use super::summary::{cells, mean_std, median};

fn field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

fn opt(v: Option<f64>) -> String {
    v.map_or_else(String::new, |x| format!("{x}"))
}

/// `runs.csv`: one row per run record, the columns of the record.
pub fn runs_csv(records: &[RunRecord]) -> String {
    let mut out = String::from(
        "scene,file,file_hash,method,run,seed,solved,outcome,time,subgoal_time,timeout,\
         iterations,subproblems,configurations,length,carries,length_raw,carries_raw,\
         optimize_time,length_optimized,carries_optimized,improve,improve_rounds,improvements,\
         obstacles,occluded,version,host,cpu\n",
    );
    for r in records {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            field(&r.scene),
            field(&r.file),
            r.file_hash,
            field(&r.method),
            r.run,
            r.seed,
            r.solved,
            r.outcome,
            r.time,
            r.subgoal_time,
            r.timeout,
            r.iterations,
            r.subproblems,
            r.configurations,
            opt(r.length),
            r.carries.map_or_else(String::new, |p| p.to_string()),
            opt(r.length_raw),
            r.carries_raw.map_or_else(String::new, |p| p.to_string()),
            r.optimize_time,
            opt(r.length_optimized),
            r.carries_optimized
                .map_or_else(String::new, |p| p.to_string()),
            r.improve,
            r.improve_rounds,
            r.improvements,
            r.obstacles,
            r.occluded,
            field(&r.version),
            field(&r.host),
            field(&r.cpu)
        );
    }
    out
}

/// `summary.csv`: one row per (scene, method) with our aggregates and the paper's.
pub fn summary_csv(records: &[RunRecord], table: Option<&PaperTable>) -> String {
    let mut out = String::from(
        "scene,method,runs,solved,rate,mean,std,median,mean_without_subgoals,obstacles,occluded,\
         paper_mean,paper_std,paper_rate\n",
    );
    for ((scene, method), c) in cells(records) {
        let t = mean_std(&c.solved_times);
        let p = table
            .and_then(|t| t.row(&scene))
            .and_then(|r| r.cells.get(&method))
            .filter(|p| p.solved);
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
            field(&scene),
            field(&method),
            c.runs,
            c.solved,
            c.rate(),
            opt(t.map(|t| t.0)),
            opt(t.map(|t| t.1)),
            opt(median(&c.solved_times)),
            opt(mean_std(&c.without_subgoals).map(|t| t.0)),
            c.obstacles,
            c.occluded,
            opt(p.and_then(|p| p.mean)),
            opt(p.and_then(|p| p.std)),
            opt(p.and_then(|p| p.rate)),
        );
    }
    out
}
