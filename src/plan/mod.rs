//! Plans: what the agent does, as a sequence of free moves and carries, their JSON file format
//! (docs/plan-format.md) and the independent validator.

pub mod timeline;
mod validate;

pub use validate::{POSITION_EPS, PlanError, PlanFailure, PlanSummary, validate, validate_motion};

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::limits::MAX_PLAN_POINTS;
use crate::puzzle::LoadError;

/// The plan file format version this build reads and writes.
pub const PLAN_FORMAT_VERSION: u32 = 1;

/// One piece of a plan: a polyline of agent positions (meters), moving free or carrying.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
pub enum Segment {
    /// The agent moves alone.
    Move { path: Vec<[f64; 2]> },
    /// The agent picks `object` at the path's first point, carries it with its center at
    /// `agent + grasp` along the path, and places it at the path's last point.
    Carry {
        object: String,
        grasp: [f64; 2],
        path: Vec<[f64; 2]>,
    },
}

impl Segment {
    /// The agent's path.
    pub fn path(&self) -> &[[f64; 2]] {
        match self {
            Segment::Move { path } | Segment::Carry { path, .. } => path,
        }
    }

    /// The path's length, meters.
    pub fn length(&self) -> f64 {
        self.path()
            .windows(2)
            .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
            // From +0.0: a float `sum` of nothing is -0.0, which prints as "-0.00 m".
            .fold(0.0, |a, b| a + b)
    }
}

/// A plan for one puzzle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plan {
    /// Always [`PLAN_FORMAT_VERSION`].
    pub format: u32,
    /// The puzzle's name, for people reading the file; the validator does not rely on it.
    #[serde(default)]
    pub puzzle: String,
    pub segments: Vec<Segment>,
}

impl Plan {
    /// An empty plan for the puzzle called `puzzle`.
    pub fn new(puzzle: impl Into<String>) -> Self {
        Self {
            format: PLAN_FORMAT_VERSION,
            puzzle: puzzle.into(),
            segments: Vec::new(),
        }
    }

    /// Total agent path length, meters.
    pub fn length(&self) -> f64 {
        self.segments
            .iter()
            .map(Segment::length)
            .fold(0.0, |a, b| a + b)
    }

    /// Number of carries (pick-place actions).
    pub fn carries(&self) -> usize {
        self.segments
            .iter()
            .filter(|s| matches!(s, Segment::Carry { .. }))
            .count()
    }

    /// The indices in `puzzle` of the objects the plan carries, in the order of their first
    /// carry, each once; names that are not the puzzle's are skipped.
    pub fn moved_objects(&self, puzzle: &crate::puzzle::Puzzle) -> Vec<usize> {
        let mut out = Vec::new();
        for s in &self.segments {
            if let Segment::Carry { object, .. } = s
                && let Some(i) = puzzle.objects.iter().position(|o| &o.name == object)
                && !out.contains(&i)
            {
                out.push(i);
            }
        }
        out
    }

    /// Parses plan JSON; `path` is used in error messages only.
    pub fn from_json_str(text: &str, path: &Path) -> Result<Plan, LoadError> {
        let plan: Plan = serde_json::from_str(text).map_err(|e| LoadError {
            path: path.to_path_buf(),
            line: Some(e.line()),
            column: Some(e.column()),
            field: None,
            message: e.to_string(),
        })?;
        let points: usize = plan.segments.iter().map(|s| s.path().len()).sum();
        if points > MAX_PLAN_POINTS {
            return Err(LoadError::in_field(
                path,
                "segments",
                format!("{points} points in all, more than the {MAX_PLAN_POINTS} a plan may have"),
            ));
        }
        if plan.format != PLAN_FORMAT_VERSION {
            return Err(LoadError::in_field(
                path,
                "format",
                format!(
                    "unsupported plan format {}: this build reads format {PLAN_FORMAT_VERSION}",
                    plan.format
                ),
            ));
        }
        Ok(plan)
    }

    /// Reads a plan file.
    pub fn load(path: &Path) -> Result<Plan, LoadError> {
        let text = crate::fsutil::read_text_limited(path, crate::limits::MAX_PLAN_BYTES)
            .map_err(|m| LoadError::file(path, m))?;
        Self::from_json_str(&text, path)
    }

    /// The plan as pretty JSON.
    pub fn to_json_string(&self) -> String {
        // Serialising plain data with finite or non-finite floats cannot fail: serde_json writes
        // non-finite numbers as null.
        serde_json::to_string_pretty(self).unwrap_or_default()
    }

    /// Writes the plan as JSON, atomically.
    pub fn save(&self, path: &Path) -> Result<(), LoadError> {
        crate::fsutil::write_atomic(path, self.to_json_string().as_bytes())
            .map_err(|e| LoadError::file(path, format!("cannot write: {e}")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_empty_plan_is_zero_meters_long_not_minus_zero() {
        let p = Plan::new("empty");
        assert!(p.length().is_sign_positive());
        assert_eq!(format!("{:.2}", p.length()), "0.00");
    }
}
