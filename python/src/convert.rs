//! Python values in, library results out (pythonize, numpy). Every argument of every function
//! is read here by one rule of its kind, so that nothing is coerced silently:
//!
//! - a real number ([`real`]): int, float, a numpy integer or floating scalar, or a 0-d array
//!   of one; bool, str, complex and anything else are a `TypeError` naming the argument;
//! - a whole number ([`count`]): int, a numpy integer, or an integral float (8.0, 5e5); a
//!   fractional or non-finite float and a negative value are an `InvalidArgument`; bool and str
//!   a `TypeError`;
//! - a flag ([`flag`]): `True` or `False` (or `numpy.bool_`) only;
//! - a name ([`choice`]): a str, one of the listed names;
//! - a real or an array of them ([`reals`]): a scalar gives a float back, anything else goes
//!   through `numpy.asarray` and must hold integers or floats;
//! - `None` means the default wherever an argument has one ([`given`]).

use crate::errors::invalid;
use fvk_sce::error::Short;
use fvk_sce::modes::ModeKind;
use numpy::ndarray::{Array2, IxDyn};
use numpy::{AllowTypeChange, PyArrayLikeDyn};
use pyo3::exceptions::{PyRuntimeError, PyTypeError};
use pyo3::prelude::*;
use pyo3::sync::GILOnceCell;
use pyo3::types::{PyBool, PyFloat, PyInt, PyString, PyType};

/// numpy's abstract scalar types and `asarray`, looked up once.
struct Numpy {
    integer: Py<PyType>,
    floating: Py<PyType>,
    bool_: Py<PyType>,
    ndarray: Py<PyType>,
    asarray: PyObject,
}

static NUMPY: GILOnceCell<Numpy> = GILOnceCell::new();

fn numpy(py: Python<'_>) -> PyResult<&Numpy> {
    NUMPY.get_or_try_init(py, || {
        let np = py.import("numpy")?;
        let ty = |n: &str| -> PyResult<Py<PyType>> {
            Ok(np.getattr(n)?.downcast_into::<PyType>()?.unbind())
        };
        Ok(Numpy {
            integer: ty("integer")?,
            floating: ty("floating")?,
            bool_: ty("bool_")?,
            ndarray: ty("ndarray")?,
            asarray: np.getattr("asarray")?.unbind(),
        })
    })
}

/// A number as the rules read it.
enum Num {
    /// An integer (Python's or numpy's); `None` when it does not fit an i128.
    Int(Option<i128>),
    /// A float (Python's or numpy's, any width).
    Float(f64),
}

/// The type of `x` as a message names it ("str", "numpy.bool_").
fn type_name(x: &Bound<'_, PyAny>) -> String {
    let t = x.get_type();
    let name = t
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".into());
    match t.module().map(|m| m.to_string()) {
        Ok(m) if m != "builtins" => format!("{m}.{name}"),
        _ => name,
    }
}

/// `x` as a number, or `None` for any other type (bools included: they are not numbers here).
fn number(x: &Bound<'_, PyAny>) -> PyResult<Option<Num>> {
    if x.is_instance_of::<PyFloat>() {
        return Ok(Some(Num::Float(x.extract()?)));
    }
    if x.is_instance_of::<PyBool>() {
        return Ok(None);
    }
    if x.is_instance_of::<PyInt>() {
        return Ok(Some(Num::Int(x.extract::<i128>().ok())));
    }
    let np = numpy(x.py())?;
    if x.is_instance(np.bool_.bind(x.py()))? {
        return Ok(None);
    }
    if x.is_instance(np.integer.bind(x.py()))? {
        return Ok(Some(Num::Int(
            x.call_method0("__index__")?.extract::<i128>().ok(),
        )));
    }
    if x.is_instance(np.floating.bind(x.py()))? {
        return Ok(Some(Num::Float(x.call_method0("__float__")?.extract()?)));
    }
    if x.is_instance(np.ndarray.bind(x.py()))? && x.getattr("ndim")?.extract::<usize>()? == 0 {
        let kind: String = x.getattr("dtype")?.getattr("kind")?.extract()?;
        if matches!(kind.as_str(), "i" | "u" | "f") {
            return number(&x.call_method0("item")?);
        }
    }
    Ok(None)
}

/// A value as an error message writes it: a str quoted, a float in its shortest form, anything
/// else by its repr.
pub fn shown(x: &Bound<'_, PyAny>) -> String {
    if x.is_instance_of::<PyString>() {
        return format!("{:?}", x.extract::<String>().unwrap_or_default());
    }
    if x.is_instance_of::<PyFloat>() {
        if let Ok(v) = x.extract::<f64>() {
            return Short(v).to_string();
        }
    }
    x.repr().map(|r| r.to_string()).unwrap_or_default()
}

/// The `TypeError` of an argument of the wrong type: "NAME must be WHAT, not TYPE".
pub fn wrong_type(name: &str, x: &Bound<'_, PyAny>, what: &str) -> PyErr {
    PyTypeError::new_err(format!("{name} must be {what}, not {}", type_name(x)))
}

const A_REAL: &str = "a real number (int or float)";
const A_WHOLE: &str = "an integer (int, numpy integer, or a float without a fraction such as 5e5)";

/// A real-number argument ([`Num`] of an int or a float); its range is the library's to check.
pub fn real(name: &str, x: &Bound<'_, PyAny>) -> PyResult<f64> {
    match number(x)? {
        Some(Num::Float(v)) => Ok(v),
        Some(Num::Int(Some(v))) => Ok(v as f64),
        Some(Num::Int(None)) => Err(invalid(
            name,
            shown(x),
            "must be a finite number (this integer is beyond the range of a double)",
        )),
        None => Err(wrong_type(name, x, A_REAL)),
    }
}

/// [`real`] of an argument whose `None` means its default.
pub fn opt_real(name: &str, x: Option<&Bound<'_, PyAny>>) -> PyResult<Option<f64>> {
    given(x).map(|v| real(name, v)).transpose()
}

/// `x` unless it is absent or `None`.
pub fn given<'a, 'py>(x: Option<&'a Bound<'py, PyAny>>) -> Option<&'a Bound<'py, PyAny>> {
    x.filter(|v| !v.is_none())
}

/// A whole-number argument ≥ 0: an int, a numpy integer, or a float without a fraction.
pub fn count(name: &str, x: &Bound<'_, PyAny>) -> PyResult<u64> {
    let negative = || invalid(name, shown(x), "must be a non-negative integer");
    let huge = || invalid(name, shown(x), "must be a non-negative integer below 2^64");
    match number(x)? {
        Some(Num::Int(Some(v))) if v < 0 => Err(negative()),
        Some(Num::Int(Some(v))) => u64::try_from(v).map_err(|_| huge()),
        Some(Num::Int(None)) => Err(if x.lt(0)? { negative() } else { huge() }),
        Some(Num::Float(v)) => {
            if !(v.is_finite() && v.fract() == 0.0) {
                Err(invalid(
                    name,
                    Short(v),
                    "must be a whole number (a float is accepted without a fraction, as 5e5)",
                ))
            } else if v < 0.0 {
                Err(invalid(name, Short(v), "must be a non-negative integer"))
            } else if v >= 18446744073709551616.0 {
                Err(invalid(
                    name,
                    Short(v),
                    "must be a non-negative integer below 2^64",
                ))
            } else {
                Ok(v as u64)
            }
        }
        None => Err(wrong_type(name, x, A_WHOLE)),
    }
}

/// [`count`] as a `usize`.
pub fn count_usize(name: &str, x: &Bound<'_, PyAny>) -> PyResult<usize> {
    let v = count(name, x)?;
    usize::try_from(v).map_err(|_| invalid(name, v, "is too large for this machine"))
}

/// [`count_usize`] of an argument whose `None` means its default.
pub fn opt_count(name: &str, x: Option<&Bound<'_, PyAny>>) -> PyResult<Option<usize>> {
    given(x).map(|v| count_usize(name, v)).transpose()
}

/// A flag: `True` or `False` (or a `numpy.bool_`), nothing else; `None` is `default`.
pub fn flag(name: &str, x: Option<&Bound<'_, PyAny>>, default: bool) -> PyResult<bool> {
    let Some(x) = given(x) else {
        return Ok(default);
    };
    if x.is_instance_of::<PyBool>() {
        return x.extract();
    }
    if x.is_instance(numpy(x.py())?.bool_.bind(x.py()))? {
        return x.is_truthy();
    }
    Err(wrong_type(name, x, "True or False"))
}

/// A str argument.
pub fn text(name: &str, x: &Bound<'_, PyAny>) -> PyResult<String> {
    if x.is_instance_of::<PyString>() {
        return x.extract();
    }
    Err(wrong_type(name, x, "a str"))
}

/// One of `options` by name, case-insensitively, `_` read as `-`; `None` is `default`.
pub fn choice<T: Copy>(
    name: &str,
    x: Option<&Bound<'_, PyAny>>,
    default: T,
    options: &[(&str, T)],
) -> PyResult<T> {
    match given(x) {
        None => Ok(default),
        Some(x) => choice_of(name, &text(name, x)?, options),
    }
}

/// One of `options` by the name `s`.
pub fn choice_of<T: Copy>(name: &str, s: &str, options: &[(&str, T)]) -> PyResult<T> {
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
pub fn noise_kind(x: Option<&Bound<'_, PyAny>>) -> PyResult<fvk_sce::model::Noise> {
    use fvk_sce::model::Noise;
    choice(
        "noise",
        x,
        Noise::Conserved,
        &[("conserved", Noise::Conserved), ("white", Noise::White)],
    )
}

/// The `modes` keyword: "square" (the default) or "disk".
pub fn mode_kind(x: Option<&Bound<'_, PyAny>>) -> PyResult<ModeKind> {
    choice(
        "modes",
        x,
        ModeKind::Square,
        &[("square", ModeKind::Square), ("disk", ModeKind::Disk)],
    )
}

/// A real or an array of them, read by [`reals`].
pub enum Reals {
    /// A scalar (a float is returned for it).
    Scalar(f64),
    /// The values of an array (of integers or floats) in C order, with its shape.
    Array(Vec<f64>, IxDyn),
}

/// A real ([`real`]: a float back) or an array-like of integers or floats (through
/// `numpy.asarray`; bool, complex, str and object arrays are a `TypeError`).
pub fn reals(name: &str, x: &Bound<'_, PyAny>) -> PyResult<Reals> {
    let what = "a real number or an array of them";
    if let Some(n) = number(x)? {
        return Ok(Reals::Scalar(match n {
            Num::Float(v) => v,
            _ => real(name, x)?,
        }));
    }
    if x.is_none() || x.is_instance_of::<PyBool>() || x.is_instance_of::<PyString>() {
        return Err(wrong_type(name, x, what));
    }
    let np = numpy(x.py())?;
    let arr = np
        .asarray
        .bind(x.py())
        .call1((x,))
        .map_err(|_| wrong_type(name, x, what))?;
    let kind: String = arr.getattr("dtype")?.getattr("kind")?.extract()?;
    if !matches!(kind.as_str(), "i" | "u" | "f") {
        let dtype = arr.getattr("dtype")?.str()?.to_string();
        return Err(PyTypeError::new_err(format!(
            "{name} must be {what}, not an array of {dtype}"
        )));
    }
    let a: PyArrayLikeDyn<'_, f64, AllowTypeChange> = arr.extract()?;
    let view = a.as_array();
    if view.ndim() == 0 {
        return Ok(Reals::Scalar(
            view.iter().copied().next().unwrap_or(f64::NAN),
        ));
    }
    Ok(Reals::Array(view.iter().copied().collect(), view.raw_dim()))
}

/// The items of a list argument (list, tuple, any sequence or ndarray; a single item where
/// it is not a str or bytes is read as a list of one), each read by `item` with its index.
pub fn items<T>(
    name: &str,
    x: &Bound<'_, PyAny>,
    what: &str,
    single: impl Fn(&Bound<'_, PyAny>) -> PyResult<bool>,
    item: impl Fn(&Bound<'_, PyAny>) -> PyResult<T>,
) -> PyResult<Vec<T>> {
    if single(x)? {
        return Ok(vec![item(x)?]);
    }
    // A str or bytes is a sequence too, of characters or of byte values: never a list here.
    if x.is_none()
        || x.is_instance_of::<PyString>()
        || x.is_instance_of::<pyo3::types::PyBytes>()
        || x.is_instance_of::<pyo3::types::PyByteArray>()
    {
        return Err(wrong_type(name, x, what));
    }
    let it = x.try_iter().map_err(|_| wrong_type(name, x, what))?;
    it.map(|v| item(&v?)).collect()
}

/// A list of reals (or one real) for `name`.
pub fn real_list(name: &str, x: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    items(
        name,
        x,
        "a real number or a sequence of them",
        |v| Ok(number(v)?.is_some()),
        |v| real(name, v),
    )
}

/// A list of whole numbers (or one) for `name`.
pub fn count_list(name: &str, x: &Bound<'_, PyAny>) -> PyResult<Vec<usize>> {
    items(
        name,
        x,
        "an integer or a sequence of them",
        |v| Ok(number(v)?.is_some()),
        |v| count_usize(name, v),
    )
}

/// A signed whole number: an int, a numpy integer, or a float without a fraction, within i64.
pub fn integer(name: &str, x: &Bound<'_, PyAny>) -> PyResult<i64> {
    let range = || invalid(name, shown(x), "must be an integer within ±2^63");
    match number(x)? {
        Some(Num::Int(Some(v))) => i64::try_from(v).map_err(|_| range()),
        Some(Num::Int(None)) => Err(range()),
        Some(Num::Float(v)) if v.is_finite() && v.fract() == 0.0 && v.abs() < 9.2e18 => {
            Ok(v as i64)
        }
        Some(Num::Float(v)) => Err(invalid(name, Short(v), "must be a whole number")),
        None => Err(wrong_type(name, x, "an integer")),
    }
}

/// Whether `x` is one pair of numbers (not a sequence of pairs).
fn is_pair(x: &Bound<'_, PyAny>) -> PyResult<bool> {
    if x.is_instance_of::<PyString>() || x.len().ok() != Some(2) {
        return Ok(false);
    }
    Ok(number(&x.get_item(0)?)?.is_some() && number(&x.get_item(1)?)?.is_some())
}

/// Lattice modes (nx, ny) for `name`: one pair of integers or a sequence of pairs.
pub fn mode_list(name: &str, x: &Bound<'_, PyAny>) -> PyResult<Vec<(i64, i64)>> {
    let what = "a pair (nx, ny) of integers or a sequence of such pairs";
    items(name, x, what, is_pair, |v| {
        if !is_pair(v)? {
            return Err(wrong_type(name, v, what));
        }
        Ok((
            integer(name, &v.get_item(0)?)?,
            integer(name, &v.get_item(1)?)?,
        ))
    })
}

/// A list of names (or one name) for `name`.
pub fn text_list(name: &str, x: &Bound<'_, PyAny>) -> PyResult<Vec<String>> {
    if x.is_instance_of::<PyString>() {
        return Ok(vec![x.extract()?]);
    }
    items(
        name,
        x,
        "a str or a sequence of them",
        |_| Ok(false),
        |v| text(name, v),
    )
}

/// A file-system path (str or os.PathLike); `None` is `default`.
pub fn path(
    name: &str,
    x: Option<&Bound<'_, PyAny>>,
    default: &str,
) -> PyResult<std::path::PathBuf> {
    let Some(x) = given(x) else {
        return Ok(default.into());
    };
    if x.is_instance_of::<PyString>() || x.hasattr("__fspath__")? {
        return x
            .extract::<std::path::PathBuf>()
            .map_err(|_| wrong_type(name, x, "a path (str or os.PathLike)"));
    }
    Err(wrong_type(name, x, "a path (str or os.PathLike)"))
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
