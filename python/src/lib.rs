//! The Python extension `fvk_sce._native`: thin PyO3 wrappers over the fvk-sce library, numpy
//! arrays in and out. No physics here: every number comes from the same Rust functions the CLI
//! calls. The pure-Python package `fvk_sce` re-exports these and turns the nested results of
//! `continuum`, `simulate` and `zero_d` into dicts of ndarrays.

use fvk_sce::ab::{AbSeries, Branch, SeriesParams};
use fvk_sce::modes::ModeKind;
use numpy::ndarray::{Array2, ArrayD};
use numpy::{AllowTypeChange, IntoPyArray, PyArrayLikeDyn};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyInt};
use pyo3::IntoPyObjectExt;
use std::sync::OnceLock;
use std::time::Instant;

pyo3::create_exception!(
    fvk_sce,
    ConvergenceError,
    PyRuntimeError,
    "A numerical method of fvk-sce failed (no convergence, a blow-up of a Langevin run, an I/O \
     failure). `.message` holds the library's whole message; `.method` the solver and \
     `.reached` how far it got (None for I/O failures); `.exit_code` the CLI's exit code (1)."
);

// ---------------------------------------------------------------------------------------------
// Errors

/// The library's message with the CLI's flag syntax removed: "invalid --g = -1" becomes
/// "invalid g = -1", "must be < --steps = 10" becomes "must be < steps = 10".
fn python_words(msg: &str) -> String {
    let b = msg.as_bytes();
    let mut out = String::with_capacity(msg.len());
    let mut i = 0;
    while i < b.len() {
        let at_flag = b[i] == b'-'
            && i + 2 < b.len()
            && b[i + 1] == b'-'
            && b[i + 2].is_ascii_alphabetic()
            && (i == 0 || !b[i - 1].is_ascii_alphanumeric());
        if at_flag {
            // Copy the flag name with '-' spelled '_' (Python keywords), skipping the dashes.
            i += 2;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'-') {
                let c = if b[i] == b'-' && i + 1 < b.len() && b[i + 1].is_ascii_alphabetic() {
                    '_'
                } else {
                    b[i] as char
                };
                out.push(c);
                i += 1;
            }
            continue;
        }
        let ch = msg[i..].chars().next().expect("in bounds");
        out.push(ch);
        i += ch.len_utf8();
    }
    // "invalid q-min = …" as a keyword: q_min.
    if let Some(rest) = out.strip_prefix("invalid ") {
        if let Some(eq) = rest.find(" = ") {
            let name = rest[..eq].replace('-', "_");
            return format!("invalid {name}{}", &rest[eq..]);
        }
    }
    out
}

/// Exit code 2 (bad input) → `ValueError`; everything else → `ConvergenceError` with
/// `.message` and `.exit_code`. Written against `exit_code()` and `Display` only, so that it
/// survives changes of the error's variants.
fn to_pyerr(e: fvk_sce::Error) -> PyErr {
    let code = e.exit_code();
    let msg = python_words(&e.to_string());
    if code == 2 {
        return PyValueError::new_err(msg);
    }
    let (method, reached) = match &e {
        fvk_sce::Error::NotConverged { method, reached } => {
            (Some(*method), Some(reached.to_string()))
        }
        _ => (None, None),
    };
    Python::with_gil(|py| {
        let err = ConvergenceError::new_err(msg.clone());
        let v = err.value(py);
        // Setting attributes on a fresh exception instance cannot fail in practice.
        let _ = v.setattr("message", msg);
        let _ = v.setattr("exit_code", code);
        let _ = v.setattr("method", method);
        let _ = v.setattr("reached", reached);
        err
    })
}

/// [`to_pyerr`] for a library check whose message names the argument `from` where the Python
/// keyword is `to` (the library says "order" for the continuum's series order).
fn to_pyerr_as(e: fvk_sce::Error, from: &str, to: &str) -> PyErr {
    if e.exit_code() == 2 {
        let msg = python_words(&e.to_string());
        let head = format!("invalid {from} = ");
        if let Some(rest) = msg.strip_prefix(&head) {
            let rest = rest.replace(&format!(" {from} "), &format!(" {to} "));
            return PyValueError::new_err(format!("invalid {to} = {rest}"));
        }
        return PyValueError::new_err(msg);
    }
    to_pyerr(e)
}

fn invalid(name: &str, value: impl std::fmt::Display, range: &str) -> PyErr {
    PyValueError::new_err(format!("invalid {name} = {value}: {range}"))
}

/// A count keyword: a Python int (or an integral float such as 1e6) ≥ 0.
fn count(name: &str, x: &Bound<'_, PyAny>) -> PyResult<u64> {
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

fn count_usize(name: &str, x: &Bound<'_, PyAny>) -> PyResult<usize> {
    let v = count(name, x)?;
    usize::try_from(v).map_err(|_| invalid(name, v, "is too large"))
}

fn real(name: &str, x: &Bound<'_, PyAny>) -> PyResult<f64> {
    x.extract::<f64>().map_err(|_| {
        invalid(
            name,
            x.repr().map(|r| r.to_string()).unwrap_or_default(),
            "must be a real number",
        )
    })
}

fn choice<T: Copy>(name: &str, s: &str, options: &[(&str, T)]) -> PyResult<T> {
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

fn mode_kind(s: &str) -> PyResult<ModeKind> {
    choice(
        "modes",
        s,
        &[("square", ModeKind::Square), ("disk", ModeKind::Disk)],
    )
}

fn to_py<T: serde::Serialize>(py: Python<'_>, v: &T) -> PyResult<PyObject> {
    Ok(pythonize::pythonize(py, v)
        .map_err(|e| PyRuntimeError::new_err(format!("cannot convert a result: {e}")))?
        .unbind())
}

fn grid_to_array(rows: &[Vec<f64>]) -> Array2<f64> {
    let side = rows.len();
    let cols = rows.first().map_or(0, Vec::len);
    let flat: Vec<f64> = rows.iter().flat_map(|r| r.iter().copied()).collect();
    Array2::from_shape_vec((side, cols), flat).expect("square grid")
}

// ---------------------------------------------------------------------------------------------
// (A, B)

static BRANCH: OnceLock<Branch> = OnceLock::new();

/// The physical (A, B) branch, traced once per process.
fn branch() -> PyResult<&'static Branch> {
    if let Some(b) = BRANCH.get() {
        return Ok(b);
    }
    let b = Branch::new().map_err(to_pyerr)?;
    Ok(BRANCH.get_or_init(|| b))
}

fn is_scalar(x: &Bound<'_, PyAny>) -> bool {
    x.is_instance_of::<PyFloat>() || x.is_instance_of::<PyInt>()
}

/// The two-point approximation's (A, B) at coupling g on the physical branch: the root of the
/// paper's (A, B) system (`eq:A,B 1`, `eq:A,B 2`) continued from g = 0 (`fig:A B plot`).
///
/// Parameters
/// ----------
/// g : float or array_like
///     Dimensionless coupling, g_end_negative <= g <= g_fold, i.e. about
///     -0.5593055140119653 <= g <= 0.9119693725168053 (see `fold()`); the branch ends at its
///     two folds.
///
/// Returns
/// -------
/// (A, B) : tuple of floats, or of ndarrays of g's shape when g is an array.
///     A(0) = 0.13741176714709583, B(0) = -0.26540883991488907.
///
/// Raises
/// ------
/// ValueError
///     g not finite or beyond the branch (the message gives the valid range).
#[pyfunction]
#[pyo3(signature = (g))]
fn ab(py: Python<'_>, g: &Bound<'_, PyAny>) -> PyResult<PyObject> {
    let br = branch()?;
    if is_scalar(g) {
        let x: f64 = g.extract()?;
        let p = br.solve(x).map_err(to_pyerr)?;
        return (p.a, p.b).into_py_any(py);
    }
    let arr: PyArrayLikeDyn<'_, f64, AllowTypeChange> = g.extract().map_err(|_| {
        invalid(
            "g",
            g.repr().map(|r| r.to_string()).unwrap_or_default(),
            "must be a real number or an array of them",
        )
    })?;
    let view = arr.as_array();
    let shape = view.raw_dim();
    let res: fvk_sce::Result<(Vec<f64>, Vec<f64>)> = py.allow_threads(|| {
        let mut a = Vec::with_capacity(view.len());
        let mut b = Vec::with_capacity(view.len());
        for &x in view.iter() {
            let p = br.solve(x)?;
            a.push(p.a);
            b.push(p.b);
        }
        Ok((a, b))
    });
    let (a, b) = res.map_err(to_pyerr)?;
    let a = ArrayD::from_shape_vec(shape.clone(), a)
        .expect("shape")
        .into_pyarray(py);
    let b = ArrayD::from_shape_vec(shape, b)
        .expect("shape")
        .into_pyarray(py);
    (a, b).into_py_any(py)
}

/// The two ends of the physical (A, B) branch, where its Jacobian is singular: the upper fold
/// (the paper's "roughly 0.912", `fig:A B plot`) and the end at negative g.
///
/// Returns
/// -------
/// dict with g_fold, A, B (upper fold: g = 0.9119693725168053) and g_end_negative,
/// A_end_negative, B_end_negative (g = -0.5593055140119653), the keys of `fvk-sce fold --json`.
#[pyfunction]
fn fold(py: Python<'_>) -> PyResult<PyObject> {
    let br = branch()?;
    let (up, lo) = (br.upper_fold(), br.lower_fold());
    let d = PyDict::new(py);
    d.set_item("g_fold", up.g)?;
    d.set_item("A", up.a)?;
    d.set_item("B", up.b)?;
    d.set_item("g_end_negative", lo.g)?;
    d.set_item("A_end_negative", lo.a)?;
    d.set_item("B_end_negative", lo.b)?;
    d.into_py_any(py)
}

/// Taylor coefficients of A(g) and B(g) about g = 0 (`eq:A power series`, `eq:B power series`;
/// the paper gives order 4: A ≈ 0.137 + 0.336g + 0.243g², B ≈ -0.265 + 0.360g - 0.395g²).
///
/// Parameters
/// ----------
/// order : int
///     Highest order K, 1 <= K <= 1000.
///
/// Returns
/// -------
/// (A_n, B_n, radius) : two ndarrays of length K + 1 and the radius of convergence estimated by
///     Domb-Sykes (float, or None when not settled).
#[pyfunction]
#[pyo3(signature = (order = None), text_signature = "(order=4)")]
fn series(py: Python<'_>, order: Option<&Bound<'_, PyAny>>) -> PyResult<PyObject> {
    let order = match order {
        Some(o) => count_usize("order", o)?,
        None => 4,
    };
    let params = SeriesParams { order };
    params.validate().map_err(to_pyerr)?;
    let br = branch()?;
    let root0 = br.solve(0.0).map_err(to_pyerr)?;
    let s = py
        .allow_threads(|| AbSeries::compute(params, root0.a, root0.b))
        .map_err(to_pyerr)?;
    (s.a.into_pyarray(py), s.b.into_pyarray(py), s.radius).into_py_any(py)
}

/// The dimensionless coupling g = 2π/(12(1 - ν²)) · √(α h⁵ E / D) of the nondimensional model
/// (`eq:fvk fourier dmnless`) from a sheet's material constants, all in SI units.
///
/// Parameters
/// ----------
/// thickness : float
///     Thickness h (m), > 0.
/// young : float
///     Young's modulus E (Pa), > 0.
/// noise : float
///     Noise strength D (N²/Hz), > 0.
/// friction : float, optional
///     Friction coefficient α (kg m⁻² s⁻¹), > 0. Give it, or density with damping_rate.
/// density, damping_rate : float, optional
///     Density ρ (kg/m³) and damping rate γ (1/s); α = ρhγ.
/// poisson : float
///     Poisson ratio ν (the paper takes 1 - ν² ≈ 1, i.e. 0).
///
/// Returns
/// -------
/// g : float. The paper's steel sheet (h = 0.5 mm, E = 200 GPa, D = 5e-3, ρ = 8e3, γ = 5)
///     gives g ≈ 0.08.
#[pyfunction]
#[pyo3(signature = (*, thickness, young, noise, friction = None, density = None, damping_rate = None, poisson = 0.0))]
#[allow(clippy::too_many_arguments)]
fn coupling(
    thickness: &Bound<'_, PyAny>,
    young: &Bound<'_, PyAny>,
    noise: &Bound<'_, PyAny>,
    friction: Option<&Bound<'_, PyAny>>,
    density: Option<&Bound<'_, PyAny>>,
    damping_rate: Option<&Bound<'_, PyAny>>,
    poisson: f64,
) -> PyResult<f64> {
    use fvk_sce::coupling::{Friction, Material};
    let opt = |name: &str, x: Option<&Bound<'_, PyAny>>| x.map(|v| real(name, v)).transpose();
    let friction = match (
        opt("friction", friction)?,
        opt("density", density)?,
        opt("damping_rate", damping_rate)?,
    ) {
        (Some(alpha), None, None) => Friction::Alpha(alpha),
        (None, Some(density), Some(damping_rate)) => Friction::DensityDamping {
            density,
            damping_rate,
        },
        (Some(_), _, _) => {
            return Err(invalid(
                "friction",
                "(with density/damping_rate)",
                "give friction alone, or density with damping_rate, not both",
            ))
        }
        (None, Some(_), None) => {
            return Err(invalid(
                "damping_rate",
                "(missing)",
                "give damping_rate with density",
            ))
        }
        (None, None, Some(_)) => {
            return Err(invalid(
                "density",
                "(missing)",
                "give density with damping_rate",
            ))
        }
        (None, None, None) => {
            return Err(invalid(
                "friction",
                "(missing)",
                "give friction=ALPHA, or density=RHO with damping_rate=GAMMA",
            ))
        }
    };
    let m = Material {
        thickness: real("thickness", thickness)?,
        young: real("young", young)?,
        poisson,
        friction,
        noise: real("noise", noise)?,
    };
    Ok(m.coupling().map_err(to_pyerr)?.g)
}

// ---------------------------------------------------------------------------------------------
// Continuum

fn check_q(q: f64, cutoff: f64) -> PyResult<()> {
    if q.is_finite() && (0.0..=cutoff).contains(&q) {
        Ok(())
    } else {
        Err(invalid(
            "q",
            q,
            &format!("must satisfy 0 <= q <= cutoff = {cutoff}"),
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

// ---------------------------------------------------------------------------------------------
// Lattice

/// The discrete self-consistency equation on the integer lattice (`eq:disc integ equ`),
/// Γ_n = g|n|⁴ + ½ Σ_l |l|²|n×l|⁴/(Γ_l|n-l|⁴), solved per lattice point by the exact
/// O(N² log N) FFT operator, with the paper's rays compared against the continuum.
///
/// Parameters
/// ----------
/// g : float
///     Coupling, finite and >= 0.
/// n : int
///     Half-width N of the mode set, >= 1.
/// modes : {"square", "disk"}
///     The square box [-N, N]² (n_max = N√2, the paper's) or the disk |n| <= N (n_max = N).
/// tol : float
///     Stop when max |T(Γ)/Γ - 1| <= tol, 0 < tol < 1.
/// iteration : {"anderson", "baseline"}
///     Anderson acceleration in ln Γ, or the plain map Γ <- √(Γ T(Γ)).
///
/// Returns
/// -------
/// (gamma, info) : gamma an ndarray of shape (2N+1, 2N+1) with gamma[N+nx, N+ny] = Γ_n
///     (0 off the mode set and at n = 0); info the rest of `fvk-sce lattice --json` (n_max,
///     sweeps, residual, seconds, angles with the per-ray fits of `eq:S_n`, max_rel_dev, ...).
#[pyfunction]
#[pyo3(signature = (g, n, *, modes = "square", tol = 1e-12, iteration = "anderson"))]
fn lattice(
    py: Python<'_>,
    g: f64,
    n: &Bound<'_, PyAny>,
    modes: &str,
    tol: f64,
    iteration: &str,
) -> PyResult<(PyObject, PyObject)> {
    use fvk_sce::lattice::solve::{Iteration, LatticeParams};
    let n = count_usize("n", n)?;
    let kind = mode_kind(modes)?;
    let iteration = choice(
        "iteration",
        iteration,
        &[
            ("anderson", Iteration::Anderson),
            ("baseline", Iteration::Baseline),
        ],
    )?;
    let params = LatticeParams {
        tol,
        iteration,
        ..LatticeParams::default()
    };
    let mut r = py
        .allow_threads(|| fvk_sce::model::Model::of(g, kind, n)
            .and_then(|m| fvk_sce::analysis::lattice_report::run(&m, params)))
        .map_err(to_pyerr)?;
    let gamma = grid_to_array(&std::mem::take(&mut r.gamma));
    let info = to_py(py, &r)?;
    info.bind(py).del_item("gamma")?;
    Ok((gamma.into_pyarray(py).into_any().unbind(), info))
}

// ---------------------------------------------------------------------------------------------
// Langevin

/// Steps per chunk such that one chunk (the runs spread over the pool's threads) takes about
/// 0.1 s: a step costs about 16 ns per point of the FFT grid. Only the responsiveness to
/// Ctrl-C depends on it, not the result (a chunked run continues bit for bit).
fn chunk_steps(n: usize, runs: usize, steps: u64) -> u64 {
    let side = fvk_sce::fft2::fft_len(4 * n + 1) as f64;
    let per_thread = runs.div_ceil(rayon::current_num_threads().max(1)) as f64;
    let per_step = 16e-9 * side * side * per_thread;
    ((0.1 / per_step) as u64).clamp(1, steps.max(1))
}

/// Raw form of `fvk_sce.simulate` (nested lists); the package turns it into arrays.
#[pyfunction]
#[pyo3(signature = (g, n, dt, steps, runs, integrator, modes, burn_in, seed, linear, sce_start, first_run, corr_lags, precision, progress))]
#[allow(clippy::too_many_arguments)]
fn _simulate(
    py: Python<'_>,
    g: f64,
    n: &Bound<'_, PyAny>,
    dt: f64,
    steps: &Bound<'_, PyAny>,
    runs: &Bound<'_, PyAny>,
    integrator: &str,
    modes: &str,
    burn_in: Option<&Bound<'_, PyAny>>,
    seed: &Bound<'_, PyAny>,
    linear: bool,
    sce_start: bool,
    first_run: &Bound<'_, PyAny>,
    corr_lags: Option<&Bound<'_, PyAny>>,
    precision: Option<&str>,
    progress: bool,
) -> PyResult<PyObject> {
    use fvk_sce::analysis::simulation::SimResult;
    use fvk_sce::langevin::config::DEFAULT_PRECISION;
    use fvk_sce::langevin::{
        default_burn_in, Checkpoint, Integrator, LangevinSim, Precision, SimConfig,
    };
    let precision = match precision {
        None => DEFAULT_PRECISION,
        Some(p) => choice(
            "precision",
            p,
            &[("f64", Precision::F64), ("f32", Precision::F32)],
        )?,
    };
    let integrator = choice(
        "integrator",
        integrator,
        &[
            ("euler", Integrator::Euler),
            ("exp", Integrator::Exp),
            ("lm", Integrator::Lm),
            ("exp-lm", Integrator::ExpLm),
        ],
    )?;
    let mut cfg = SimConfig {
        g,
        n: count_usize("n", n)?,
        modes: mode_kind(modes)?,
        dt,
        steps: count("steps", steps)?,
        burn_in: 0,
        runs: count_usize("runs", runs)?,
        seed: count("seed", seed)?,
        integrator,
        linear,
        first_run: count_usize("first_run", first_run)?,
        sce_start,
        corr_lags: corr_lags.map(|p| count_usize("corr_lags", p)).transpose()?,
        precision,
        noise: Default::default(),
    };
    let burn_in = burn_in.map(|b| count("burn_in", b)).transpose()?;
    cfg.validate().map_err(to_pyerr)?;
    let every = chunk_steps(cfg.n, cfg.runs, cfg.steps);
    let total = cfg.steps * cfg.runs as u64;
    let mut interrupted: Option<PyErr> = None;
    let mut printed = false;
    let started = Instant::now();
    let result = py.allow_threads(|| {
        cfg.burn_in = match burn_in {
            Some(b) => b,
            None => default_burn_in(cfg.g, cfg.modes, cfg.n, cfg.dt, cfg.steps)?,
        };
        cfg.validate()?;
        let sim = LangevinSim::new(&cfg, None)?;
        let mut last_print = Instant::now();
        let mut save = |ck: &Checkpoint| -> fvk_sce::Result<()> {
            Python::with_gil(|py| {
                if let Err(e) = py.check_signals() {
                    interrupted = Some(e);
                    return Err(fvk_sce::Error::not_converged(
                        "Langevin integration",
                        fvk_sce::error::Reached::Integrator {
                            message: "interrupted".into(),
                        },
                    ));
                }
                if progress && last_print.elapsed().as_secs_f64() > 0.5 {
                    last_print = Instant::now();
                    printed = true;
                    let done: u64 = ck.runs.iter().map(|r| r.step).sum();
                    let line = format!(
                        "\rsimulate: {:5.1}% of {} steps x {} runs, {:.0} s",
                        100.0 * done as f64 / total as f64,
                        cfg.steps,
                        cfg.runs,
                        started.elapsed().as_secs_f64()
                    );
                    if let Ok(err) = py.import("sys").and_then(|s| s.getattr("stderr")) {
                        let _ = err.call_method1("write", (line,));
                        let _ = err.call_method0("flush");
                    }
                }
                Ok(())
            })
        };
        let (ck, rate) = sim.run(None, every, &fvk_sce::langevin::Quiet, &mut save)?;
        SimResult::from_checkpoint(&ck, rate)
    });
    if printed {
        if let Ok(err) = py.import("sys").and_then(|s| s.getattr("stderr")) {
            let _ = err.call_method1("write", ("\r\x1b[K",));
        }
    }
    if let Some(e) = interrupted {
        return Err(e);
    }
    let r = result.map_err(to_pyerr)?;
    to_py(py, &r)
}

// ---------------------------------------------------------------------------------------------
// 0-D

/// Raw form of `fvk_sce.zero_d` (a list of points); the package turns it into arrays.
#[pyfunction]
#[pyo3(signature = (field, points))]
fn _zero_d(py: Python<'_>, field: &str, points: &Bound<'_, PyAny>) -> PyResult<PyObject> {
    use fvk_sce::zero_d::{curve, Field};
    let field = choice(
        "field",
        field,
        &[("real", Field::Real), ("complex", Field::Complex)],
    )?;
    let points = count_usize("points", points)?;
    if points < 2 {
        return Err(invalid("points", points, "must be at least 2"));
    }
    let c = py.allow_threads(|| curve(field, points));
    to_py(py, &c)
}

// ---------------------------------------------------------------------------------------------
// The validity map

/// Raw form of `fvk_sce.validity`: the library's `ValidityResult` as nested dicts and lists.
#[pyfunction]
#[pyo3(signature = (g, n, modes, budget, runs, seed, out, progress))]
#[allow(clippy::too_many_arguments)]
fn _validity(
    py: Python<'_>,
    g: Vec<f64>,
    n: Vec<usize>,
    modes: Vec<String>,
    budget: f64,
    runs: usize,
    seed: u64,
    out: std::path::PathBuf,
    progress: bool,
) -> PyResult<PyObject> {
    use fvk_sce::validity::{Plan, ValidityParams};
    let modes = modes
        .iter()
        .map(|m| mode_kind(m))
        .collect::<PyResult<Vec<_>>>()?;
    let p = ValidityParams {
        gs: g,
        ns: n,
        modes,
        seconds_at_12: budget,
        runs,
        seed,
    };
    let mut interrupted: Option<PyErr> = None;
    let result = py.allow_threads(|| {
        let plan = Plan::new(&p)?;
        let total = plan.cells.len();
        let mut each = |k: usize, c: &fvk_sce::validity::Cell| {
            if progress {
                Python::with_gil(|py| {
                    let line = format!(
                        "\rvalidity: cell {}/{total} done (g = {}, N = {})",
                        k + 1,
                        c.g,
                        c.n
                    );
                    if let Ok(err) = py.import("sys").and_then(|s| s.getattr("stderr")) {
                        let _ = err.call_method1("write", (line,));
                        let _ = err.call_method0("flush");
                    }
                });
            }
        };
        // Ctrl-C is seen between saved chunks (a tenth of a cell): the run stops with every
        // finished chunk in the cache, so calling again resumes.
        let mut hook = || -> fvk_sce::Result<()> {
            Python::with_gil(|py| match py.check_signals() {
                Err(e) => {
                    interrupted = Some(e);
                    Err(fvk_sce::Error::Interrupted)
                }
                Ok(()) => Ok(()),
            })
        };
        plan.sweep_hooked(&out, &fvk_sce::langevin::Quiet, &mut each, &mut hook)
    });
    if progress {
        if let Ok(err) = py.import("sys").and_then(|s| s.getattr("stderr")) {
            let _ = err.call_method1("write", ("\r\x1b[K",));
        }
    }
    if let Some(e) = interrupted {
        return Err(e);
    }
    let r = result.map_err(to_pyerr)?;
    to_py(py, &r)
}

// ---------------------------------------------------------------------------------------------
// Timing of the Rust side, for the overhead benchmark (python/examples/benchmark.py)

/// Seconds per call of `Branch::solve(g)`, over `reps` calls in Rust.
#[pyfunction]
fn _bench_ab(g: f64, reps: usize) -> PyResult<f64> {
    let br = branch()?;
    let t = Instant::now();
    let mut s = 0.0;
    for _ in 0..reps {
        s += std::hint::black_box(br.solve(std::hint::black_box(g)).map_err(to_pyerr)?).a;
    }
    std::hint::black_box(s);
    Ok(t.elapsed().as_secs_f64() / reps.max(1) as f64)
}

/// Seconds of a Rust loop of `ExactGamma::gamma` over `q` into a Vec.
#[pyfunction]
fn _bench_gamma_exact(q: Vec<f64>, g: f64, cutoff: f64) -> f64 {
    let ex = fvk_sce::continuum::ExactGamma::new(g, cutoff);
    let t = Instant::now();
    let out: Vec<f64> = q.iter().map(|&x| ex.gamma(x)).collect();
    std::hint::black_box(out);
    t.elapsed().as_secs_f64()
}

/// Seconds of `lattice::run(g, square, n, defaults)` in Rust, the seconds of the conversion that
/// `lattice` adds (Γ grid into an ndarray, the rest through pythonize), and that raw info dict.
#[pyfunction]
fn _bench_lattice(py: Python<'_>, g: f64, n: usize) -> PyResult<(f64, f64, PyObject)> {
    let t = Instant::now();
    let mut r = py
        .allow_threads(|| fvk_sce::model::Model::of(g, ModeKind::Square, n)
            .and_then(|m| fvk_sce::analysis::lattice_report::run(&m, Default::default())))
        .map_err(to_pyerr)?;
    let solve = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let gamma = grid_to_array(&std::mem::take(&mut r.gamma)).into_pyarray(py);
    let info = to_py(py, &r)?;
    info.bind(py).del_item("gamma")?;
    std::hint::black_box(gamma);
    Ok((solve, t.elapsed().as_secs_f64(), info))
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("ConvergenceError", m.py().get_type::<ConvergenceError>())?;
    m.add_function(wrap_pyfunction!(ab, m)?)?;
    m.add_function(wrap_pyfunction!(fold, m)?)?;
    m.add_function(wrap_pyfunction!(series, m)?)?;
    m.add_function(wrap_pyfunction!(coupling, m)?)?;
    m.add_function(wrap_pyfunction!(gamma_exact, m)?)?;
    m.add_function(wrap_pyfunction!(_continuum, m)?)?;
    m.add_function(wrap_pyfunction!(lattice, m)?)?;
    m.add_function(wrap_pyfunction!(_simulate, m)?)?;
    m.add_function(wrap_pyfunction!(_zero_d, m)?)?;
    m.add_function(wrap_pyfunction!(_validity, m)?)?;
    m.add_function(wrap_pyfunction!(_bench_ab, m)?)?;
    m.add_function(wrap_pyfunction!(_bench_gamma_exact, m)?)?;
    m.add_function(wrap_pyfunction!(_bench_lattice, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
