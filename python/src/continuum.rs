//! The continuum self-consistency equation (`eq:cont integ equ`, `eq:ODE`): `gamma_exact` and
//! the raw forms of `continuum`, first order and screened.

use crate::algebraic::branch;
use crate::convert::{choice, count_usize, is_scalar, to_py};
use crate::errors::{invalid, to_pyerr, to_pyerr_as};
use fvk_sce::ab::SeriesParams;
use fvk_sce::error::Short;
use numpy::ndarray::ArrayD;
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLikeDyn};
use pyo3::prelude::*;
use pyo3::IntoPyObjectExt;
use std::time::Instant;

fn check_q(q: f64, cutoff: f64) -> PyResult<()> {
    if q.is_finite() && (0.0..=cutoff).contains(&q) {
        Ok(())
    } else {
        Err(invalid(
            "q",
            Short(q),
            &format!("must satisfy 0 <= q <= cutoff = {}", Short(cutoff)),
        ))
    }
}

/// The exact solution Γ(q) of the continuum self-consistency equation (`eq:cont integ equ`,
/// `eq:ODE`), Γ(q) = x⁴ (√3/4)/erfcx(z(q)) with x = q/Λ; Γ(Λ) = √3/4 at g = 0.
///
/// Parameters
/// ----------
/// q : float or array_like
///     Wavenumber(s), 0 <= q <= cutoff (Γ underflows to 0 below q/Λ ≈ 1e-77).
/// g : float
///     Coupling, finite and >= 0.
/// cutoff : float
///     Cut-off Λ, finite and > 0.
///
/// Returns
/// -------
/// float, or an ndarray of q's shape.
#[pyfunction]
#[pyo3(signature = (q, g, cutoff = 1.0))]
fn gamma_exact(py: Python<'_>, q: &Bound<'_, PyAny>, g: f64, cutoff: f64) -> PyResult<PyObject> {
    use fvk_sce::continuum::{ContinuumParams, ExactGamma};
    ContinuumParams::new(g, cutoff).map_err(to_pyerr)?;
    let ex = ExactGamma::new(g, cutoff);
    if is_scalar(q) {
        let x: f64 = q.extract()?;
        check_q(x, cutoff)?;
        return ex.gamma(x).into_py_any(py);
    }
    let arr: PyArrayLikeDyn<'_, f64, AllowTypeChange> = q.extract().map_err(|_| {
        invalid(
            "q",
            q.repr().map(|r| r.to_string()).unwrap_or_default(),
            "must be a real number or an array of them",
        )
    })?;
    let view = arr.as_array();
    let shape = view.raw_dim();
    let out: Result<Vec<f64>, f64> = py.allow_threads(|| {
        let mut out = Vec::with_capacity(view.len());
        for &x in view.iter() {
            if !(x.is_finite() && (0.0..=cutoff).contains(&x)) {
                return Err(x);
            }
            out.push(ex.gamma(x));
        }
        Ok(out)
    });
    let out = out.map_err(|x| check_q(x, cutoff).unwrap_err())?;
    ArrayD::from_shape_vec(shape, out)
        .expect("shape")
        .into_pyarray(py)
        .into_py_any(py)
}

/// Raw form of `fvk_sce.continuum` (nested lists); the package turns it into arrays.
#[pyfunction]
#[pyo3(signature = (g, cutoff, points, q_min, method, tol, series_order))]
#[allow(clippy::too_many_arguments)]
fn _continuum(
    py: Python<'_>,
    g: f64,
    cutoff: f64,
    points: &Bound<'_, PyAny>,
    q_min: f64,
    method: &str,
    tol: f64,
    series_order: &Bound<'_, PyAny>,
) -> PyResult<PyObject> {
    use fvk_sce::continuum::{shooting::ShootingParams, Comparison, ContinuumParams, Methods};
    let p = ContinuumParams::new(g, cutoff).map_err(to_pyerr)?;
    let points = count_usize("points", points)?;
    let series_order = count_usize("series_order", series_order)?;
    SeriesParams {
        order: series_order,
    }
    .validate()
    .map_err(|e| to_pyerr_as(e, "order", "series_order"))?;
    let (shoot_q, shoot_log) = choice(
        "method",
        method,
        &[
            ("exact", (false, false)),
            ("shoot-q", (true, false)),
            ("shoot-log", (false, true)),
            ("all", (true, true)),
        ],
    )?;
    let shooting = ShootingParams {
        tol,
        ..ShootingParams::default()
    };
    shooting.validate().map_err(to_pyerr)?;
    let br = branch()?;
    let c = py
        .allow_threads(|| {
            Comparison::compute(
                p,
                q_min,
                points,
                Methods { shoot_q, shoot_log },
                shooting,
                series_order,
                br,
            )
        })
        .map_err(to_pyerr)?;
    to_py(py, &c)
}

/// Raw form of `fvk_sce.continuum(..., closure="screened")`: the screened continuum beside the
/// first order's exact solution (nested lists). `noise` and `components` are None for the
/// defaults (conserved, 1).
#[pyfunction]
#[pyo3(signature = (g, cutoff, points, q_min, noise, components))]
fn _continuum_screened(
    py: Python<'_>,
    g: f64,
    cutoff: f64,
    points: &Bound<'_, PyAny>,
    q_min: f64,
    noise: Option<&str>,
    components: Option<f64>,
) -> PyResult<PyObject> {
    use fvk_sce::continuum::{screened_table::ScreenedComparison, ContinuumParams};
    let p = ContinuumParams::new(g, cutoff).map_err(to_pyerr)?;
    let points = count_usize("points", points)?;
    let noise = match noise {
        Some(n) => crate::convert::noise_kind(n)?,
        None => fvk_sce::model::Noise::Conserved,
    };
    let c = py
        .allow_threads(|| {
            ScreenedComparison::compute(p, noise, components.unwrap_or(1.0), q_min, points)
        })
        .map_err(to_pyerr)?;
    to_py(py, &c)
}

/// Check `closure` ("first" or "screened") and that `noise` and `components`, defined only for
/// the screened closure, are absent with the first; true for the screened closure.
#[pyfunction]
#[pyo3(signature = (closure, noise, components))]
fn _continuum_closure(
    closure: &str,
    noise: Option<&str>,
    components: Option<f64>,
) -> PyResult<bool> {
    let screened = choice("closure", closure, &[("first", false), ("screened", true)])?;
    let only = "is defined only for the screened closure (closure = screened)";
    if !screened {
        if let Some(n) = noise {
            return Err(invalid("noise", n, only));
        }
        if let Some(d) = components {
            return Err(invalid("components", Short(d), only));
        }
    }
    Ok(screened)
}

// Timing of the Rust side, for the overhead benchmark (python/examples/benchmark.py).

/// Seconds of a Rust loop of `ExactGamma::gamma` over `q` into a Vec.
#[pyfunction]
fn _bench_gamma_exact(q: Vec<f64>, g: f64, cutoff: f64) -> f64 {
    let ex = fvk_sce::continuum::ExactGamma::new(g, cutoff);
    let t = Instant::now();
    let out: Vec<f64> = q.iter().map(|&x| ex.gamma(x)).collect();
    std::hint::black_box(out);
    t.elapsed().as_secs_f64()
}

/// Add this family's functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(gamma_exact, m)?)?;
    m.add_function(wrap_pyfunction!(_continuum, m)?)?;
    m.add_function(wrap_pyfunction!(_continuum_screened, m)?)?;
    m.add_function(wrap_pyfunction!(_continuum_closure, m)?)?;
    m.add_function(wrap_pyfunction!(_bench_gamma_exact, m)?)?;
    Ok(())
}
