//! The benchmark: Table I's seven configurations on a set of scenes, several seeded runs each,
//! in parallel, recorded run by run to `runs.jsonl` (resumable, shardable), and the reports
//! rebuilt from those records: `table.md` beside the paper's numbers, CSV files and plots.

pub mod csv;
pub mod execute;
pub mod jobs;
pub mod paper;
pub mod plots;
pub mod quality_plot;
pub mod runs;
pub mod summary;
pub mod table;

use std::collections::HashSet;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use rayon::prelude::*;

pub use execute::{JobSettings, Machine, run_job};
pub use jobs::{
    Job, Scene, jobs, load_scene, parse_methods, parse_shard, run_seed, scene_files, shard,
};
pub use paper::PaperTable;
pub use runs::{RunKey, RunLog, RunRecord, read_runs};

/// The file a bench folder keeps its runs in.
pub const RUNS_FILE: &str = "runs.jsonl";

/// Scenes drawn as box plots like the paper's Fig. 6: (file stem, title).
pub const FIG6: [(&str, &str); 2] = [("p6-wall", "Wall"), ("p3-maze", "Maze")];

/// Errors of the benchmark.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error(transparent)]
    Load(#[from] crate::puzzle::LoadError),
    #[error(transparent)]
    Runs(#[from] runs::RunsError),
    #[error("{path}:{line}: {message}")]
    Table {
        path: PathBuf,
        line: usize,
        message: String,
    },
    #[error("{0}: use a comma-separated list of them, or all")]
    Method(crate::search::UnknownName),
    #[error("bad shard {0:?}: expected I/N with 1 <= I <= N")]
    Shard(String),
    #[error("two scenes are named {0:?} ({1} and {2}): scene names (file stems) must be unique")]
    DuplicateScene(String, String, String),
    #[error(
        "internal error: {scene} with {method} (seed {seed}) reported an invalid plan: {reason}"
    )]
    InvalidPlan {
        scene: String,
        method: String,
        seed: u64,
        reason: String,
    },
}

/// What one bench invocation runs.
#[derive(Debug, Clone)]
pub struct BenchSpec {
    pub scenes: Vec<Scene>,
    pub methods: Vec<crate::search::Preset>,
    pub runs: u32,
    /// Time budget per run, seconds.
    pub timeout: f64,
    /// Whether every solved run's plan goes through the plan optimizer (its quality is recorded
    /// before and after).
    pub optimize: bool,
    /// Budget of the anytime improvement after each solved run's first plan, seconds (0: none).
    pub improve: f64,
    /// Rounds of the anytime improvement at most (`None`: as many as the budget allows). With
    /// a limit the improved plans no longer depend on the machine's speed, as long as the
    /// budget lets every round finish.
    pub improve_rounds: Option<usize>,
    /// Runs executed at once (one per thread).
    pub threads: usize,
    pub seed: u64,
    /// `(i, n)`: only shard `i` of `n`.
    pub shard: Option<(u64, u64)>,
    /// The bench folder: `runs.jsonl` and the reports.
    pub out: PathBuf,
}

/// Progress of a bench, reported after every run.
pub struct Progress<'a> {
    pub record: &'a RunRecord,
    pub done: usize,
    pub total: usize,
}

/// The jobs of a spec that its folder has no record of yet, and how many were already done.
pub fn pending(spec: &BenchSpec, done: &[RunRecord]) -> Result<(Vec<Job>, usize), BenchError> {
    for (i, a) in spec.scenes.iter().enumerate() {
        if let Some(b) = spec.scenes[..i].iter().find(|b| b.name == a.name) {
            return Err(BenchError::DuplicateScene(
                a.name.clone(),
                b.file.display().to_string(),
                a.file.display().to_string(),
            ));
        }
    }
    let mut all = jobs(&spec.scenes, &spec.methods, spec.runs, spec.seed);
    if let Some((i, n)) = spec.shard {
        all = shard(all, i, n);
    }
    let keys: HashSet<RunKey> = done.iter().map(RunRecord::key).collect();
    let total = all.len();
    let todo: Vec<Job> = all
        .into_iter()
        .filter(|j| {
            let s = &spec.scenes[j.scene];
            !keys.contains(&RunKey {
                scene: s.name.clone(),
                file_hash: s.hash.clone(),
                method: j.method.to_string(),
                run: j.run,
                seed: j.seed,
            })
        })
        .collect();
    let already = total - todo.len();
    Ok((todo, already))
}

/// Runs the spec's pending jobs in parallel, appending each finished run to `runs.jsonl`, and
/// returns every record of the folder (earlier ones included). Runs already recorded are not
/// run again. A job's internal error does not stop the others; the first is returned at the end.
pub fn run_bench(
    spec: &BenchSpec,
    on_progress: impl Fn(Progress) + Sync,
) -> Result<Vec<RunRecord>, BenchError> {
    std::fs::create_dir_all(&spec.out).map_err(|source| BenchError::Io {
        path: spec.out.clone(),
        source,
    })?;
    let (log, done) = RunLog::open(&spec.out.join(RUNS_FILE))?;
    let (todo, already) = pending(spec, &done)?;
    let total = todo.len() + already;
    let machine = Machine::this();
    let state = Mutex::new((log, done, already, None::<BenchError>));
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(spec.threads.max(1))
        .build()
        .map_err(|e| BenchError::Io {
            path: spec.out.clone(),
            source: std::io::Error::other(e.to_string()),
        })?;
    pool.install(|| {
        todo.par_iter().with_max_len(1).for_each(|job| {
            let settings = JobSettings {
                timeout: spec.timeout,
                optimize: spec.optimize,
                improve: spec.improve,
                improve_rounds: spec.improve_rounds,
            };
            let result = run_job(&spec.scenes[job.scene], job, &settings, &machine);
            let mut st = state.lock().unwrap_or_else(|p| p.into_inner());
            match result {
                Ok(r) => {
                    if let Err(e) = st.0.append(&r) {
                        st.3.get_or_insert(e.into());
                    }
                    st.2 += 1;
                    let done = st.2;
                    on_progress(Progress {
                        record: &r,
                        done,
                        total,
                    });
                    st.1.push(r);
                }
                Err(e) => {
                    st.3.get_or_insert(e);
                }
            }
        });
    });
    let (_, records, _, err) = state.into_inner().unwrap_or_else(|p| p.into_inner());
    match err {
        Some(e) => Err(e),
        None => Ok(records),
    }
}

/// Reads and merges the runs of several bench folders (duplicates dropped, counted).
pub fn read_folders(dirs: &[PathBuf]) -> Result<(Vec<RunRecord>, usize), BenchError> {
    let mut all = Vec::new();
    for d in dirs {
        let p = d.join(RUNS_FILE);
        if !p.exists() {
            return Err(BenchError::Io {
                path: p,
                source: std::io::Error::new(std::io::ErrorKind::NotFound, "no runs file"),
            });
        }
        all.extend(read_runs(&p)?);
    }
    Ok(summary::dedup(all))
}

fn write(path: &Path, text: &str) -> Result<PathBuf, BenchError> {
    crate::fsutil::write_atomic(path, text.as_bytes()).map_err(|source| BenchError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    Ok(path.to_path_buf())
}

/// The files a report wrote, and what it could not draw.
#[derive(Debug, Clone, Default)]
pub struct ReportFiles {
    pub written: Vec<PathBuf>,
    pub warnings: Vec<String>,
}

/// Writes the reports of `records` into `out`: table.md, runs.csv, summary.csv, the Fig. 6 box
/// plots of the scenes in [`FIG6`] that were run, quality.svg/.png (path length raw and
/// optimized, per scene, when some run solved and the scenes fit the table), and
/// scaling.svg/.png when the scenes have
/// different numbers of obstacles. Every file is written atomically.
pub fn write_reports(
    records: &[RunRecord],
    out: &Path,
    paper: Option<&PaperTable>,
) -> Result<ReportFiles, BenchError> {
    std::fs::create_dir_all(out).map_err(|source| BenchError::Io {
        path: out.to_path_buf(),
        source,
    })?;
    let mut files = ReportFiles::default();
    files.written.push(write(
        &out.join("table.md"),
        &table::render(records, paper),
    )?);
    files
        .written
        .push(write(&out.join("runs.csv"), &csv::runs_csv(records))?);
    files.written.push(write(
        &out.join("summary.csv"),
        &csv::summary_csv(records, paper),
    )?);
    let methods = table::methods(records);
    for (stem, title) in FIG6 {
        if records.iter().any(|r| r.scene == stem) {
            let plot = plots::box_plot(
                records,
                stem,
                &format!("{title}: time per run"),
                &methods,
                &out.join(format!("fig6-{}", title.to_lowercase())),
            );
            match plot {
                Ok(p) => files.written.extend(p),
                Err(w) => files.warnings.push(w),
            }
        }
    }
    let scenes = table::scenes(records, paper);
    if records.iter().any(|r| r.solved) && scenes.len() <= table::MAX_TABLE_SCENES {
        match quality_plot::quality_plot(records, &scenes, &methods, &out.join("quality")) {
            Ok(p) => files.written.extend(p),
            Err(w) => files.warnings.push(w),
        }
    }
    let counts: HashSet<usize> = records.iter().map(|r| r.obstacles).collect();
    if counts.len() > 1 {
        match plots::scaling_plot(records, &methods, &out.join("scaling")) {
            Ok(p) => files.written.extend(p),
            Err(w) => files.warnings.push(w),
        }
    }
    Ok(files)
}
