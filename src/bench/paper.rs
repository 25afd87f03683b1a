//! The paper's Table I as data (a CSV file such as `reference/paper-table1.csv`), to print
//! beside our numbers, and its success rates on the 360 generated scenes.

use std::collections::BTreeMap;
use std::path::Path;

use super::BenchError;

/// One method's entry for one scene in the paper: mean and standard deviation of the
/// solution time over 10 runs, seconds, and the solution rate in percent.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PaperCell {
    pub mean: Option<f64>,
    pub std: Option<f64>,
    pub rate: Option<f64>,
    /// Btl+FPR only: the time without computing the bottleneck subgoals, seconds.
    pub without_subgoals: Option<f64>,
    /// False where the paper reports that the method failed.
    pub solved: bool,
}

/// One scene's row of the paper's table.
#[derive(Debug, Clone, PartialEq)]
pub struct PaperRow {
    /// The paper's name for the scene ("Maze").
    pub name: String,
    /// The scene's file stem ("p3-maze"), which matches a bench's scene name.
    pub stem: String,
    /// Per method name (`rnd-fpr`, ...).
    pub cells: BTreeMap<String, PaperCell>,
}

/// The paper's table, rows in its order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct PaperTable {
    pub rows: Vec<PaperRow>,
}

/// The paper's success rates on its 360 generated scenes, percent (Sec. V): overall, without
/// occlusion (238 scenes) and occluded (122 scenes); per method.
pub const PAPER_SUCCESS: [(&str, [f64; 3]); 2] = [
    ("rnd-fpr", [99.7, 100.0, 99.1]),
    ("mbts", [73.6, 88.24, 45.08]),
];

impl PaperTable {
    /// Reads the CSV (comment lines start with `#`; a header row names the columns).
    pub fn load(path: &Path) -> Result<PaperTable, BenchError> {
        let text = std::fs::read_to_string(path).map_err(|source| BenchError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::parse(&text, path)
    }

    /// Parses the CSV text; `path` is for messages.
    pub fn parse(text: &str, path: &Path) -> Result<PaperTable, BenchError> {
        let mut lines = text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty() && !l.starts_with('#'));
        let bad = |line: usize, message: String| BenchError::Table {
            path: path.to_path_buf(),
            line,
            message,
        };
        let Some((_, header)) = lines.next() else {
            return Err(bad(1, "no header row".into()));
        };
        let cols: Vec<&str> = header.split(',').map(str::trim).collect();
        let col = |name: &str| cols.iter().position(|c| *c == name);
        let (Some(scene_col), Some(file_col)) = (col("scene"), col("file")) else {
            return Err(bad(1, "the header needs the columns scene and file".into()));
        };
        let mut rows = Vec::new();
        for (i, line) in lines {
            let f: Vec<&str> = line.split(',').map(str::trim).collect();
            if f.len() != cols.len() {
                return Err(bad(
                    i + 1,
                    format!("{} fields, the header has {}", f.len(), cols.len()),
                ));
            }
            let num = |name: &str| -> Result<Option<f64>, BenchError> {
                match col(name).map(|c| f[c]) {
                    None | Some("") => Ok(None),
                    Some(v) => v
                        .parse()
                        .map(Some)
                        .map_err(|_| bad(i + 1, format!("{name}: not a number: {v:?}"))),
                }
            };
            let mut cells = BTreeMap::new();
            for (method, prefix) in [
                ("rnd-fpr", "rnd_fpr"),
                ("rnd-fp", "rnd_fp"),
                ("rnd-fr", "rnd_fr"),
                ("rnd-r", "rnd_r"),
                ("btl-fpr", "btl_fpr"),
                ("hum-r", "hum_r"),
                ("mbts", "mbts"),
            ] {
                let mean = num(&format!("{prefix}_mean"))?;
                // Only the baseline has a `solved` column; elsewhere an empty mean means
                // "not reported", not "failed".
                let solved = match num(&format!("{prefix}_solved"))? {
                    Some(s) => s > 0.0,
                    None => true,
                };
                let rate = num(&format!("{prefix}_rate"))?.or(mean.map(|_| 100.0));
                let without_subgoals = if method == "btl-fpr" {
                    num("btl_without_subgoals")?
                } else {
                    None
                };
                cells.insert(
                    method.to_string(),
                    PaperCell {
                        mean,
                        std: num(&format!("{prefix}_std"))?,
                        rate,
                        without_subgoals,
                        solved,
                    },
                );
            }
            let file = f[file_col];
            let stem = Path::new(file)
                .file_stem()
                .map_or_else(|| file.to_string(), |s| s.to_string_lossy().into_owned());
            rows.push(PaperRow {
                name: f[scene_col].to_string(),
                stem,
                cells,
            });
        }
        Ok(PaperTable { rows })
    }

    /// The row of a scene, by its file stem.
    pub fn row(&self, stem: &str) -> Option<&PaperRow> {
        self.rows.iter().find(|r| r.stem == stem)
    }
}
