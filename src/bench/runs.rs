//! One finished benchmark run, and the JSON-lines file of them (`runs.jsonl`).
//!
//! Each line of `runs.jsonl` is one [`RunRecord`] as a JSON object (schema in
//! docs/bench-format.md). Lines are appended whole, one write each, as runs finish, so an
//! interrupted bench leaves at most one partial last line, which [`RunLog::open`] cuts off.
//! Files from several shards merge by concatenation.

use std::fs::OpenOptions;
use std::io::{Read, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

/// Version of the record schema this build writes. Version 2 (no anytime improvement: its
/// optimized values are read as `carries_optimized` and `length_optimized` too) and version 1
/// (no optimizer: its `path_length` and `pick_places` are read as `length` and `carries`, and
/// as their raw and optimized values) are still read.
pub const SCHEMA: u32 = 3;

/// The oldest schema version still read.
pub const OLDEST_SCHEMA: u32 = 1;

/// One (scene, method, run) of a bench and its outcome.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    /// [`SCHEMA`].
    pub schema: u32,
    /// Scene name: the file name without extension.
    pub scene: String,
    /// The scene file as it was given.
    pub file: String,
    /// SHA-256 of the scene file's bytes (and of its demonstration file, where one was used),
    /// hex.
    pub file_hash: String,
    /// Method: one of the Table I configurations (`rnd-fpr`, ..., `mbts`).
    pub method: String,
    /// Run number within (scene, method), from 0.
    pub run: u32,
    /// Seed of the search's RNG, derived from the bench seed, scene, method and run.
    pub seed: u64,
    /// Whether a plan was found (and passed the validator).
    pub solved: bool,
    /// `solved`, `exhausted` (the search gave up) or `timeout`.
    pub outcome: String,
    /// Wall-clock time of the search, seconds (to the solution when solved).
    pub time: f64,
    /// Of `time`, the part spent computing raw subgoal candidates, seconds.
    pub subgoal_time: f64,
    /// The time budget, seconds.
    pub timeout: f64,
    /// Iterations of Alg. 1 (restarts for the baseline alone).
    pub iterations: usize,
    /// Subproblems tried.
    pub subproblems: usize,
    /// Configurations in the search's list L.
    pub configurations: usize,
    /// Agent path length of the reported plan (after the optimizer and any anytime
    /// improvement), meters.
    #[serde(alias = "path_length")]
    pub length: Option<f64>,
    /// Pick-places of the reported plan (after the optimizer and any anytime improvement).
    #[serde(alias = "pick_places")]
    pub carries: Option<usize>,
    /// Agent path length of the plan as the search found it, meters.
    #[serde(default)]
    pub length_raw: Option<f64>,
    /// Pick-places of the plan as the search found it.
    #[serde(default)]
    pub carries_raw: Option<usize>,
    /// Wall-clock seconds the plan optimizer took (not part of `time`); 0 when it did not run.
    #[serde(default)]
    pub optimize_time: f64,
    /// Agent path length of the first plan after the optimizer, before the anytime
    /// improvement, meters.
    #[serde(default)]
    pub length_optimized: Option<f64>,
    /// Pick-places of the first plan after the optimizer, before the anytime improvement.
    #[serde(default)]
    pub carries_optimized: Option<usize>,
    /// The anytime improvement's budget, seconds (0: it did not run).
    #[serde(default)]
    pub improve: f64,
    /// Improvement rounds completed.
    #[serde(default)]
    pub improve_rounds: usize,
    /// Rounds that found a better plan.
    #[serde(default)]
    pub improvements: usize,
    /// Movable objects besides the goal object.
    pub obstacles: usize,
    /// Whether an obstacle hides the goal object from the agent at the start.
    pub occluded: bool,
    /// Version of subgoal that ran it.
    pub version: String,
    /// Host name of the machine.
    pub host: String,
    /// CPU model of the machine.
    pub cpu: String,
}

impl RunRecord {
    /// What identifies a run across resumes and shards.
    pub fn key(&self) -> RunKey {
        RunKey {
            scene: self.scene.clone(),
            file_hash: self.file_hash.clone(),
            method: self.method.clone(),
            run: self.run,
            seed: self.seed,
        }
    }
}

/// Identity of a run: a record with the same key is the same run.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct RunKey {
    pub scene: String,
    pub file_hash: String,
    pub method: String,
    pub run: u32,
    pub seed: u64,
}

/// Errors of reading and writing run files.
#[derive(Debug, thiserror::Error)]
pub enum RunsError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}:{line}: not a run record: {message}")]
    Parse {
        path: PathBuf,
        line: usize,
        message: String,
    },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> RunsError + '_ {
    move |source| RunsError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// Parses the text of a runs file. A last line without its newline is an interrupted write
/// and is skipped; any other bad line is an error naming its line number.
pub fn parse_runs(text: &str, path: &Path) -> Result<Vec<RunRecord>, RunsError> {
    let complete = match text.rfind('\n') {
        Some(i) => &text[..=i],
        None => "",
    };
    let mut out = Vec::new();
    for (i, line) in complete.lines().enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        let mut r: RunRecord = serde_json::from_str(line).map_err(|e| RunsError::Parse {
            path: path.to_path_buf(),
            line: i + 1,
            message: e.to_string(),
        })?;
        if !(OLDEST_SCHEMA..=SCHEMA).contains(&r.schema) {
            return Err(RunsError::Parse {
                path: path.to_path_buf(),
                line: i + 1,
                message: format!(
                    "schema {} (this version reads {OLDEST_SCHEMA} to {SCHEMA})",
                    r.schema
                ),
            });
        }
        if r.schema == 1 {
            // Before the optimizer, the reported plan was the raw plan.
            r.length_raw = r.length;
            r.carries_raw = r.carries;
        }
        if r.schema <= 2 {
            // Before the anytime improvement, the reported plan was the optimized one.
            r.length_optimized = r.length;
            r.carries_optimized = r.carries;
        }
        out.push(r);
    }
    Ok(out)
}

/// Reads a runs file; a missing file has no runs.
pub fn read_runs(path: &Path) -> Result<Vec<RunRecord>, RunsError> {
    match std::fs::read_to_string(path) {
        Ok(text) => parse_runs(&text, path),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(Vec::new()),
        Err(e) => Err(io(path)(e)),
    }
}

/// A runs file open for appending.
pub struct RunLog {
    path: PathBuf,
    file: std::fs::File,
}

impl RunLog {
    /// Opens (or creates) `path` for appending and returns the runs it already holds. A partial
    /// last line left by an interrupted write is cut off first.
    pub fn open(path: &Path) -> Result<(RunLog, Vec<RunRecord>), RunsError> {
        let mut file = OpenOptions::new()
            .create(true)
            .read(true)
            .append(true)
            .open(path)
            .map_err(io(path))?;
        let mut text = String::new();
        file.read_to_string(&mut text).map_err(io(path))?;
        let runs = parse_runs(&text, path)?;
        let keep = text.rfind('\n').map_or(0, |i| i + 1);
        if keep < text.len() {
            file.set_len(keep as u64).map_err(io(path))?;
            file.seek(SeekFrom::End(0)).map_err(io(path))?;
        }
        Ok((
            RunLog {
                path: path.to_path_buf(),
                file,
            },
            runs,
        ))
    }

    /// Appends one record as one line, in a single write, and flushes it to the OS.
    pub fn append(&mut self, r: &RunRecord) -> Result<(), RunsError> {
        let mut line = serde_json::to_string(r).map_err(|e| RunsError::Parse {
            path: self.path.clone(),
            line: 0,
            message: e.to_string(),
        })?;
        line.push('\n');
        self.file
            .write_all(line.as_bytes())
            .map_err(io(&self.path))?;
        self.file.flush().map_err(io(&self.path))
    }
}
