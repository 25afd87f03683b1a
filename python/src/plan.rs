//! `subgoal.Plan`, `subgoal.Segment` and `subgoal.validate`.

use std::path::Path;

use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::convert::path_array;
use crate::puzzle::Puzzle;
use crate::{PlanError, load_err};

/// A plan: segments in order, each a move of the agent alone or a carry of one object
/// (docs/plan-format.md).
#[pyclass(module = "subgoal", frozen)]
#[derive(Clone)]
pub struct Plan {
    pub inner: subgoal::plan::Plan,
}

/// One segment of a plan.
#[pyclass(module = "subgoal", frozen)]
pub struct Segment {
    inner: subgoal::plan::Segment,
}

#[pymethods]
impl Segment {
    /// `"move"` or `"carry"`.
    #[getter]
    fn kind(&self) -> &'static str {
        match self.inner {
            subgoal::plan::Segment::Move { .. } => "move",
            subgoal::plan::Segment::Carry { .. } => "carry",
        }
    }

    /// The carried object's name, None for a move.
    #[getter]
    fn object(&self) -> Option<String> {
        match &self.inner {
            subgoal::plan::Segment::Carry { object, .. } => Some(object.clone()),
            subgoal::plan::Segment::Move { .. } => None,
        }
    }

    /// The object's center relative to the agent's during a carry (meters), None for a move.
    #[getter]
    fn grasp(&self) -> Option<(f64, f64)> {
        match &self.inner {
            subgoal::plan::Segment::Carry { grasp, .. } => Some((grasp[0], grasp[1])),
            subgoal::plan::Segment::Move { .. } => None,
        }
    }

    /// The agent's path: a numpy array of shape (n, 2), meters.
    #[getter]
    fn path<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        path_array(py, self.inner.path())
    }

    /// The path's length, meters.
    #[getter]
    fn length(&self) -> f64 {
        self.inner.length()
    }

    fn __repr__(&self) -> String {
        format!(
            "Segment({}, {} points, {:.3} m)",
            self.kind(),
            self.inner.path().len(),
            self.inner.length()
        )
    }
}

#[pymethods]
impl Plan {
    /// Reads a plan from its JSON text; `path` names it in errors.
    #[staticmethod]
    #[pyo3(signature = (text, path = "<string>"))]
    fn from_json(text: &str, path: &str) -> PyResult<Plan> {
        subgoal::plan::Plan::from_json_str(text, Path::new(path))
            .map(|inner| Plan { inner })
            .map_err(load_err)
    }

    /// The plan as JSON text, as `subgoal solve --plan-out` writes it.
    fn to_json(&self) -> String {
        self.inner.to_json_string()
    }

    /// The name of the puzzle the plan is for.
    #[getter]
    fn puzzle(&self) -> &str {
        &self.inner.puzzle
    }

    #[getter]
    fn segments(&self) -> Vec<Segment> {
        self.inner
            .segments
            .iter()
            .map(|s| Segment { inner: s.clone() })
            .collect()
    }

    /// The agent's total path length, meters.
    #[getter]
    fn length(&self) -> f64 {
        self.inner.length()
    }

    /// The number of pick-places (carries).
    #[getter]
    fn carries(&self) -> usize {
        self.inner.carries()
    }

    fn __repr__(&self) -> String {
        format!(
            "Plan({} segments, {} pick-places, {:.3} m)",
            self.inner.segments.len(),
            self.inner.carries(),
            self.inner.length()
        )
    }
}

/// Re-checks `plan` against `puzzle` with the independent validator. Returns its summary
/// (`length`, `carries`, `final_objects`) or raises `PlanError` with the validator's reason.
#[pyfunction]
pub fn validate<'py>(
    py: Python<'py>,
    puzzle: &Puzzle,
    plan: &Plan,
) -> PyResult<Bound<'py, PyDict>> {
    let s = subgoal::plan::validate(&puzzle.inner, &plan.inner)
        .map_err(|e| PlanError::new_err(e.to_string()))?;
    let d = PyDict::new(py);
    d.set_item("length", s.length)?;
    d.set_item("carries", s.carries)?;
    let finals: Vec<(f64, f64)> = s.final_objects.iter().map(|p| (p[0], p[1])).collect();
    d.set_item("final_objects", finals)?;
    Ok(d)
}
