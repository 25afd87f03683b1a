//! Plain Python values (dicts, lists, floats, tuples) from the library's data, by way of serde.

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// A JSON value as the Python value `json.loads` would give (arrays of two numbers become
/// tuples, so that points read as `(x, y)`).
pub fn json_to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value;
    Ok(match v {
        Value::Null => py.None().into_bound(py),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any(),
        Value::Number(n) => match n.as_i64() {
            Some(i) if !n.is_f64() => i.into_pyobject(py)?.into_any(),
            _ => n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any(),
        Value::Array(a) => {
            let items: Vec<Bound<'py, PyAny>> = a
                .iter()
                .map(|x| json_to_py(py, x))
                .collect::<PyResult<_>>()?;
            if a.len() == 2 && a.iter().all(Value::is_number) {
                pyo3::types::PyTuple::new(py, items)?.into_any()
            } else {
                PyList::new(py, items)?.into_any()
            }
        }
        Value::Object(o) => {
            let d = PyDict::new(py);
            for (k, x) in o {
                d.set_item(k, json_to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// Any serialisable value as a plain Python value.
pub fn to_py<'py, T: serde::Serialize>(py: Python<'py>, v: &T) -> PyResult<Bound<'py, PyAny>> {
    let json = serde_json::to_value(v)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
    json_to_py(py, &json)
}

/// A path as a numpy array of shape (n, 2), float64.
pub fn path_array<'py>(py: Python<'py>, path: &[[f64; 2]]) -> PyResult<Bound<'py, PyAny>> {
    let np = py.import("numpy")?;
    let flat: Vec<f64> = path.iter().flat_map(|p| [p[0], p[1]]).collect();
    let arr = np.call_method1("array", (flat, "float64"))?;
    arr.call_method1("reshape", ((path.len(), 2),))
}
