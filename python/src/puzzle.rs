//! `subgoal.Puzzle` and `subgoal.load`.

use std::path::{Path, PathBuf};

use pyo3::prelude::*;

use crate::convert::to_py;
use crate::load_err;

/// A puzzle: walls, movable objects (one of them the goal object), a disk agent and a goal
/// region, in meters. Read its parts as plain Python values; `to_toml()` writes it.
#[pyclass(module = "subgoal", frozen)]
pub struct Puzzle {
    pub inner: subgoal::puzzle::Puzzle,
    warnings: Vec<String>,
}

impl Puzzle {
    pub fn new(inner: subgoal::puzzle::Puzzle, warnings: Vec<String>) -> Self {
        Puzzle { inner, warnings }
    }
}

#[pymethods]
impl Puzzle {
    /// Reads a puzzle from TOML text (docs/puzzle-format.md); `path` names it in errors.
    #[staticmethod]
    #[pyo3(signature = (text, path = "<string>"))]
    fn from_toml(text: &str, path: &str) -> PyResult<Puzzle> {
        subgoal::puzzle::from_toml_str(text, Path::new(path))
            .map(|p| Puzzle::new(p, Vec::new()))
            .map_err(load_err)
    }

    /// The puzzle as TOML text in canonical form.
    fn to_toml(&self) -> PyResult<String> {
        subgoal::puzzle::to_toml_string(&self.inner)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
    }

    #[getter]
    fn name(&self) -> &str {
        &self.inner.name
    }

    #[getter]
    fn description(&self) -> &str {
        &self.inner.description
    }

    /// The walls: dicts with `name`, `shape` (`center`, `size`, `radius`, `angle`) and `color`.
    #[getter]
    fn walls<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner.walls)
    }

    /// The movable objects: like walls, with `goal` true for the goal object.
    #[getter]
    fn objects<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner.objects)
    }

    /// The agent: `radius`, `start` (x, y) and `limits` [x_min, x_max, y_min, y_max].
    #[getter]
    fn agent<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner.agent)
    }

    /// The goal region: `center`, `size` and `angle` (radians).
    #[getter]
    fn goal<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner.goal)
    }

    /// The Hum subgoals: dicts with `position`, `object` (or None) and `grasp` (or None).
    #[getter]
    fn hum_subgoals<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, &self.inner.hum_subgoals)
    }

    /// What was tolerated while reading the file.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }

    fn __repr__(&self) -> String {
        format!(
            "Puzzle({:?}: {} walls, {} objects)",
            self.inner.name,
            self.inner.walls.len(),
            self.inner.objects.len()
        )
    }
}

/// Loads and validates a puzzle from a `.toml` or RAI `.g` file (either dialect).
#[pyfunction]
pub fn load(path: PathBuf) -> PyResult<Puzzle> {
    let loaded = subgoal::puzzle::load(&path).map_err(load_err)?;
    Ok(Puzzle::new(loaded.puzzle, loaded.warnings))
}
