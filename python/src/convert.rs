//! Python values in (counts, reals, names from a list), library results out (pythonize, numpy).

use crate::errors::invalid;
use fvk_sce::modes::ModeKind;
use numpy::ndarray::Array2;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::{PyFloat, PyInt};

/// A count keyword: a Python int (or an integral float such as 1e6) ≥ 0.
pub fn count(name: &str, x: &Bound<'_, PyAny>) -> PyResult<u64> {
    if x.is_instance_of::<PyInt>() {
        return match x.extract::<i128>() {
            Ok(v) if (0..=u64::MAX as i128).contains(&v) => Ok(v as u64),
            _ => Err(invalid(name, x, "must be a non-negative integer")),
        };
    }
    if x.is_instance_of::<PyFloat>() {
        let v: f64 = x.extract()?;
        if v.is_finite() && v >= 0.0 && v.fract() == 0.0 && v < 1.8e19 {
            return Ok(v as u64);
        }
    }
    Err(invalid(name, x.repr()?, "must be a non-negative integer"))
}

/// [`count`] as a `usize`.
pub fn count_usize(name: &str, x: &Bound<'_, PyAny>) -> PyResult<usize> {
    let v = count(name, x)?;
    usize::try_from(v).map_err(|_| invalid(name, v, "is too large"))
}

/// A real-number keyword (int or float).
pub fn real(name: &str, x: &Bound<'_, PyAny>) -> PyResult<f64> {
    x.extract::<f64>().map_err(|_| {
        invalid(
            name,
            x.repr().map(|r| r.to_string()).unwrap_or_default(),
            "must be a real number",
        )
    })
}

/// One of `options` by name, case-insensitively, `_` read as `-`.
pub fn choice<T: Copy>(name: &str, s: &str, options: &[(&str, T)]) -> PyResult<T> {
    let key = s.trim().to_ascii_lowercase().replace('_', "-");
    options
        .iter()
        .find(|(k, _)| *k == key)
        .map(|(_, v)| *v)
        .ok_or_else(|| {
            let names: Vec<&str> = options.iter().map(|(k, _)| *k).collect();
            invalid(
                name,
                format!("{s:?}"),
                &format!("must be one of {}", names.join(", ")),
            )
        })
}

/// The `noise` keyword: "conserved" (the paper's, the default) or "white" (the thermal sheet).
pub fn noise_kind(s: &str) -> PyResult<fvk_sce::model::Noise> {
    use fvk_sce::model::Noise;
    choice(
        "noise",
        s,
        &[("conserved", Noise::Conserved), ("white", Noise::White)],
    )
}

/// The `modes` keyword: "square" or "disk".
pub fn mode_kind(s: &str) -> PyResult<ModeKind> {
    choice(
        "modes",
        s,
        &[("square", ModeKind::Square), ("disk", ModeKind::Disk)],
    )
}

/// A Python int or float (not an array).
pub fn is_scalar(x: &Bound<'_, PyAny>) -> bool {
    x.is_instance_of::<PyFloat>() || x.is_instance_of::<PyInt>()
}

/// A result struct as nested dicts and lists.
pub fn to_py<T: serde::Serialize>(py: Python<'_>, v: &T) -> PyResult<PyObject> {
    Ok(pythonize::pythonize(py, v)
        .map_err(|e| PyRuntimeError::new_err(format!("cannot convert a result: {e}")))?
        .unbind())
}

/// Rows of equal length as one 2-D array.
pub fn grid_to_array(rows: &[Vec<f64>]) -> Array2<f64> {
    let side = rows.len();
    let cols = rows.first().map_or(0, Vec::len);
    let flat: Vec<f64> = rows.iter().flat_map(|r| r.iter().copied()).collect();
    Array2::from_shape_vec((side, cols), flat).expect("square grid")
}
