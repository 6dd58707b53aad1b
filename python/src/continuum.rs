//! The continuum self-consistency equation (`eq:cont integ equ`, `eq:ODE`): `gamma_exact` and
//! the raw form of `continuum`, first order and screened.

use crate::algebraic::branch;
use crate::convert::{choice, given, noise_kind, opt_count, opt_real, real, reals, to_py, Reals};
use crate::errors::{invalid, to_pyerr, to_pyerr_as, to_pyerr_in};
use crate::progress::{interruptible, interruptible_with};
use fvk_sce::ab::SeriesParams;
use fvk_sce::error::Short;
use numpy::ndarray::ArrayD;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::IntoPyObjectExt;
use std::time::{Duration, Instant};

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
/// float for a scalar q (numpy scalars and 0-d arrays included), else an ndarray of q's shape.
#[pyfunction]
#[pyo3(signature = (q, g, cutoff = None), text_signature = "(q, g, cutoff=1.0)")]
fn gamma_exact(
    py: Python<'_>,
    q: &Bound<'_, PyAny>,
    g: &Bound<'_, PyAny>,
    cutoff: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyObject> {
    use fvk_sce::continuum::{ContinuumParams, ExactGamma};
    let g = real("g", g)?;
    let cutoff = opt_real("cutoff", cutoff)?.unwrap_or(1.0);
    ContinuumParams::new(g, cutoff).map_err(to_pyerr)?;
    let ex = ExactGamma::new(g, cutoff);
    let (xs, shape) = match reals("q", q)? {
        Reals::Scalar(x) => {
            check_q(x, cutoff)?;
            return ex.gamma(x).into_py_any(py);
        }
        Reals::Array(xs, shape) => (xs, shape),
    };
    if let Some(&x) = xs
        .iter()
        .find(|&&x| !(x.is_finite() && (0.0..=cutoff).contains(&x)))
    {
        check_q(x, cutoff)?;
    }
    let mut out = Vec::with_capacity(xs.len());
    // A long array in pieces, Ctrl-C looked for between them.
    for chunk in xs.chunks(1 << 18) {
        py.allow_threads(|| out.extend(chunk.iter().map(|&x| ex.gamma(x))));
        py.check_signals()?;
    }
    ArrayD::from_shape_vec(shape, out)
        .expect("shape")
        .into_pyarray(py)
        .into_py_any(py)
}

/// The keywords of `continuum` (for the advice of its errors).
const KEYWORDS: [&str; 10] = [
    "g",
    "cutoff",
    "points",
    "q_min",
    "method",
    "tol",
    "series_order",
    "closure",
    "noise",
    "components",
];

/// Raw form of `fvk_sce.continuum` (nested lists); the package turns it into arrays. Every
/// argument as the caller gave it, `None` for its default: the first order (the exact
/// solution, the shooting solvers, the two-point forms) or, with `closure="screened"`, the
/// screened continuum beside the first order's exact solution.
#[pyfunction]
#[pyo3(signature = (g, cutoff, points, q_min, method, tol, series_order, closure, noise, components))]
#[allow(clippy::too_many_arguments)]
fn _continuum(
    py: Python<'_>,
    g: &Bound<'_, PyAny>,
    cutoff: &Bound<'_, PyAny>,
    points: &Bound<'_, PyAny>,
    q_min: &Bound<'_, PyAny>,
    method: &Bound<'_, PyAny>,
    tol: &Bound<'_, PyAny>,
    series_order: &Bound<'_, PyAny>,
    closure: &Bound<'_, PyAny>,
    noise: &Bound<'_, PyAny>,
    components: &Bound<'_, PyAny>,
) -> PyResult<PyObject> {
    use fvk_sce::continuum::{shooting::ShootingParams, Comparison, ContinuumParams, Methods};
    let screened = choice(
        "closure",
        Some(closure),
        false,
        &[("first", false), ("screened", true)],
    )?;
    // Every argument's type first, then the options of the other closure (refused, as the CLI
    // refuses their flags), then the values.
    let methods = crate::convert::given(Some(method))
        .map(|m| {
            crate::convert::choice_of(
                "method",
                &crate::convert::text("method", m)?,
                &[
                    ("exact", (false, false)),
                    ("shoot-q", (true, false)),
                    ("shoot-log", (false, true)),
                    ("all", (true, true)),
                ],
            )
        })
        .transpose()?;
    let tol_v = opt_real("tol", Some(tol))?;
    let series_order_v = opt_count("series_order", Some(series_order))?;
    let noise_v = given(Some(noise))
        .map(|n| noise_kind(Some(n)))
        .transpose()?;
    let components_v = opt_real("components", Some(components))?;
    let g = real("g", g)?;
    let cutoff = opt_real("cutoff", Some(cutoff))?.unwrap_or(1.0);
    let points = opt_count("points", Some(points))?.unwrap_or(200);
    let q_min = opt_real("q_min", Some(q_min))?.unwrap_or(1e-6);
    let only = |name: &str, x: &Bound<'_, PyAny>, first: bool| -> PyResult<()> {
        let (which, value) = if first {
            ("the first order", "first")
        } else {
            ("the screened closure", "screened")
        };
        match given(Some(x)) {
            Some(v) => Err(invalid(
                name,
                crate::convert::shown(v),
                &format!("is defined only for {which} (closure = {value})"),
            )),
            None => Ok(()),
        }
    };
    if screened {
        only("method", method, true)?;
        only("tol", tol, true)?;
        only("series_order", series_order, true)?;
    } else {
        only("noise", noise, false)?;
        only("components", components, false)?;
    }
    let p = ContinuumParams::new(g, cutoff).map_err(to_pyerr)?;
    if screened {
        use fvk_sce::continuum::screened_table::ScreenedComparison;
        let noise = noise_v.unwrap_or(fvk_sce::model::Noise::Conserved);
        let components = components_v.unwrap_or(1.0);
        let c = interruptible(py, Duration::ZERO, move |_stop| {
            ScreenedComparison::compute(p, noise, components, q_min, points)
        })?;
        return to_py(py, &c);
    }
    let series_order = series_order_v.unwrap_or(4);
    SeriesParams {
        order: series_order,
    }
    .validate()
    .map_err(|e| to_pyerr_as(e, "order", "series_order"))?;
    let (shoot_q, shoot_log) = methods.unwrap_or((true, true));
    let shooting = ShootingParams {
        tol: tol_v.unwrap_or(ShootingParams::default().tol),
        ..ShootingParams::default()
    };
    shooting.validate().map_err(to_pyerr)?;
    let br = branch()?;
    let c = interruptible_with(
        py,
        Duration::ZERO,
        move |_stop| {
            Comparison::compute(
                p,
                q_min,
                points,
                Methods { shoot_q, shoot_log },
                shooting,
                series_order,
                br,
            )
        },
        |e| to_pyerr_in(e, &KEYWORDS),
    )?;
    to_py(py, &c)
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
    m.add_function(wrap_pyfunction!(_bench_gamma_exact, m)?)?;
    Ok(())
}
