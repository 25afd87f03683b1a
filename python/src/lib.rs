//! The `subgoal` Python extension module (`subgoal._subgoal`): thin bindings over the library.
//! Errors become Python exceptions carrying the library's messages (file:line:field for bad
//! input); nothing here panics on input.

use pyo3::prelude::*;

mod convert;
mod plan;
mod puzzle;
mod search;
mod watch;

pyo3::create_exception!(
    subgoal,
    LoadError,
    pyo3::exceptions::PyValueError,
    "A puzzle, plan or demonstration file that cannot be read; the message names the file, line and field."
);
pyo3::create_exception!(
    subgoal,
    PlanError,
    pyo3::exceptions::PyValueError,
    "A plan that the independent validator rejects; the message says where and why."
);

/// Converts a library load error to [`LoadError`].
pub(crate) fn load_err(e: subgoal::puzzle::LoadError) -> PyErr {
    LoadError::new_err(e.to_string())
}

#[pymodule]
fn _subgoal(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("LoadError", py.get_type::<LoadError>())?;
    m.add("PlanError", py.get_type::<PlanError>())?;
    m.add_class::<puzzle::Puzzle>()?;
    m.add_class::<plan::Plan>()?;
    m.add_class::<plan::Segment>()?;
    m.add_class::<search::SolveResult>()?;
    m.add_class::<search::ForwardSearch>()?;
    m.add_function(wrap_pyfunction!(puzzle::load, m)?)?;
    m.add_function(wrap_pyfunction!(plan::validate, m)?)?;
    m.add_function(wrap_pyfunction!(search::solve, m)?)?;
    m.add_function(wrap_pyfunction!(search::record, m)?)?;
    m.add_function(wrap_pyfunction!(search::optimize, m)?)?;
    Ok(())
}
