//! What a bench runs: scenes, the (scene, method, run) jobs, their seeds and shards.

use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

use crate::pcg::goal_occluded;
use crate::puzzle::{self, Demos, Puzzle};
use crate::search::Preset;

use super::BenchError;
use crate::seed::mix;

/// A scene of a bench, loaded.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The file name without extension; unique within a bench.
    pub name: String,
    /// The file as given.
    pub file: PathBuf,
    /// The puzzle, with Hum subgoals from a demonstration file where one was given.
    pub puzzle: Puzzle,
    /// SHA-256 of the file (then of the demonstration file, if any), hex.
    pub hash: String,
    /// Movable objects besides the goal object.
    pub obstacles: usize,
    /// Whether an obstacle hides the goal object from the agent at the start.
    pub occluded: bool,
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Loads a scene; `demos` are demonstration files, applied where their `scene` names this
/// file.
pub fn load_scene(path: &Path, demos: &[(PathBuf, Demos)]) -> Result<Scene, BenchError> {
    let bytes = std::fs::read(path).map_err(|source| BenchError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let mut puzzle = puzzle::load(path)?.puzzle;
    let mut h = Sha256::new();
    h.update(&bytes);
    let file_name = path.file_name().map(|n| n.to_string_lossy().into_owned());
    for (dp, d) in demos {
        if Some(&d.scene) == file_name.as_ref() {
            d.apply(&mut puzzle, dp)?;
            let db = std::fs::read(dp).map_err(|source| BenchError::Io {
                path: dp.clone(),
                source,
            })?;
            h.update(&db);
        }
    }
    let name = path
        .file_stem()
        .map_or_else(|| "scene".into(), |s| s.to_string_lossy().into_owned());
    Ok(Scene {
        name,
        file: path.to_path_buf(),
        obstacles: puzzle.objects.len().saturating_sub(1),
        occluded: goal_occluded(&puzzle),
        hash: hex(&h.finalize()),
        puzzle,
    })
}

/// The scene files a list of paths names: files as they are, folders by their `.toml` and
/// `.g` files (sorted). A `.g` file without an agent in a folder is an include and is skipped.
pub fn scene_files(paths: &[PathBuf]) -> Result<Vec<PathBuf>, BenchError> {
    let mut out = Vec::new();
    for p in paths {
        if p.is_dir() {
            let mut found: Vec<PathBuf> = std::fs::read_dir(p)
                .map_err(|source| BenchError::Io {
                    path: p.clone(),
                    source,
                })?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|f| {
                    matches!(f.extension().and_then(|e| e.to_str()), Some("toml" | "g"))
                        && !is_include(f)
                })
                .collect();
            found.sort();
            out.extend(found);
        } else {
            out.push(p.clone());
        }
    }
    Ok(out)
}

/// A `.g` file meant to be included by scenes: it has no agent frame (`ego`).
fn is_include(path: &Path) -> bool {
    path.extension().and_then(|e| e.to_str()) == Some("g")
        && std::fs::read_to_string(path).is_ok_and(|t| {
            !t.lines()
                .any(|l| l.trim_start().starts_with("ego ") || l.trim_start().starts_with("ego("))
        })
}

/// The methods a `--methods` value names: a comma-separated list of Table I names, or `all`.
pub fn parse_methods(list: &str) -> Result<Vec<Preset>, BenchError> {
    if list == "all" {
        return Ok(Preset::ALL.to_vec());
    }
    let mut out = Vec::new();
    for m in list.split(',').map(str::trim).filter(|m| !m.is_empty()) {
        let p: Preset = m.parse().map_err(BenchError::Method)?;
        if !out.contains(&p) {
            out.push(p);
        }
    }
    if out.is_empty() {
        return Err(BenchError::Method(list.parse::<Preset>().unwrap_err()));
    }
    Ok(out)
}

/// One run to do.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Job {
    /// Index into the bench's scenes.
    pub scene: usize,
    pub method: Preset,
    pub run: u32,
    pub seed: u64,
}

/// The seed of one run: a hash of the bench seed, the scene name, the method and the run, so
/// that it does not depend on which other scenes or methods a bench has.
pub fn run_seed(bench_seed: u64, scene: &str, method: &str, run: u32) -> u64 {
    // FNV-1a over the names, then mixed with the seed and run.
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in scene.bytes().chain([0]).chain(method.bytes()) {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    mix(mix(h ^ bench_seed.wrapping_mul(0x9E37_79B9_7F4A_7C15)) ^ u64::from(run))
}

/// Every job of a bench, scene by scene, method by method, run by run. `hum-r` is left out
/// for scenes without Hum subgoals (it has nothing to propose there).
pub fn jobs(scenes: &[Scene], methods: &[Preset], runs: u32, seed: u64) -> Vec<Job> {
    let mut out = Vec::new();
    for (i, s) in scenes.iter().enumerate() {
        for &m in methods {
            if m == Preset::HumR && s.puzzle.hum_subgoals.is_empty() {
                continue;
            }
            for run in 0..runs {
                out.push(Job {
                    scene: i,
                    method: m,
                    run,
                    seed: run_seed(seed, &s.name, m.name(), run),
                });
            }
        }
    }
    out
}

/// The jobs of shard `i` of `n` (1-based): those whose seed is `i - 1` modulo `n`. Every job is
/// in exactly one shard, whatever the order of the scenes.
pub fn shard(jobs: Vec<Job>, i: u64, n: u64) -> Vec<Job> {
    jobs.into_iter().filter(|j| j.seed % n == i - 1).collect()
}

/// Parses `I/N` with `1 <= I <= N`.
pub fn parse_shard(s: &str) -> Result<(u64, u64), BenchError> {
    let bad = || BenchError::Shard(s.to_string());
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let i: u64 = i.trim().parse().map_err(|_| bad())?;
    let n: u64 = n.trim().parse().map_err(|_| bad())?;
    if n == 0 || i == 0 || i > n {
        return Err(bad());
    }
    Ok((i, n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_parse_and_partition_the_jobs() {
        assert_eq!(parse_shard("2/4").unwrap(), (2, 4));
        for bad in ["0/4", "5/4", "1/0", "x", "1/", "/2", "-1/2"] {
            assert!(parse_shard(bad).is_err(), "{bad}");
        }
        let jobs: Vec<Job> = (0..200)
            .map(|k| Job {
                scene: 0,
                method: Preset::RndFpr,
                run: k,
                seed: run_seed(3, "s", "rnd-fpr", k),
            })
            .collect();
        let mut total = 0;
        for i in 1..=3 {
            let part = shard(jobs.clone(), i, 3);
            assert!(!part.is_empty());
            total += part.len();
        }
        assert_eq!(total, jobs.len());
    }

    #[test]
    fn methods_are_table1_names() {
        assert_eq!(parse_methods("all").unwrap().len(), 7);
        assert_eq!(
            parse_methods("mbts, rnd-fpr,mbts").unwrap(),
            vec![Preset::Mbts, Preset::RndFpr]
        );
        assert!(parse_methods("rnd").is_err());
        assert!(parse_methods("").is_err());
    }
}
