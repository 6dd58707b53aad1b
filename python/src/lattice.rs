//! The discrete self-consistency equation on the lattice (`eq:disc integ equ`): `lattice`.

use crate::convert::{
    choice, count_usize, given, grid_to_array, mode_kind, mode_list, noise_kind, opt_real, real,
    to_py,
};
use crate::errors::{invalid, to_pyerr, to_pyerr_in};
use crate::progress::{interruptible_with, StopObserver};
use fvk_sce::modes::ModeKind;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use std::time::Instant;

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
/// tol : float or None
///     Stop when max |T(Γ)/Γ - 1| <= tol, 0 < tol < 1, exactly as asked. None (the default):
///     1e-12, or the iteration's rounding where that is larger (white noise at large N);
///     info["target"] says where it stopped.
/// iteration : {"anderson", "baseline"}
///     Anderson acceleration in ln Γ, or the plain map Γ <- √(Γ T(Γ)).
/// closure : {"first", "screened", "dynamic"}
///     The paper's first order, the response-screened SCE (THEORY.md §9: the stress
///     propagator 1/|m|⁴ screened to 1/(|m|⁴ + Π(m))), solved from the first order's solution,
///     or the dynamic screened closure (THEORY.md §11: screening and noise with their full time
///     dependence, solved from the screened one; gamma is then the initial rate D/(2S));
///     `fvk-sce lattice --closure`. info["closure"] says which.
/// noise : {"conserved", "white"}
///     The forcing: variance |n|² per mode (the paper's) or 1 (the thermal sheet, S = 1/(2Γ),
///     against the white continuum, no fits of `eq:S_n`).
/// components : float, optional
///     Out-of-plane components d_c >= 1 of the screened closure (its bubble Π carries the
///     factor d_c; `fvk-sce lattice --components`); screened and dynamic closures, default 1.
/// trace : (nx, ny) or a sequence of them, optional
///     Modes whose C_n(t) and R_n(t) the dynamic closure returns in info["traces"] (one dict
///     per mode: "n", "t", "C", "R"); dynamic closure only (`fvk-sce lattice --trace`).
///
/// Returns
/// -------
/// (gamma, info) : gamma an ndarray of shape (2N+1, 2N+1) with gamma[N+nx, N+ny] = Γ_n
///     (0 off the mode set and at n = 0); info the rest of `fvk-sce lattice --json` (n_max,
///     sweeps, residual, seconds, "S" in gamma's layout, angles with the per-ray fits of `eq:S_n`,
///     max_rel_dev, ...); with the dynamic closure also info["rates"] ("initial", "inv_tau",
///     "half", "non_exponentiality", each in gamma's layout) and info["traces"].
///
/// An N whose solve would not fit in memory raises InvalidArgument with the largest N that
/// does; Ctrl-C raises KeyboardInterrupt.
#[pyfunction]
#[pyo3(
    signature = (g, n, *, modes = None, tol = None, iteration = None, closure = None, noise = None, components = None, trace = None),
    text_signature = "(g, n, *, modes='square', tol=None, iteration='anderson', closure='first', noise='conserved', components=None, trace=None)"
)]
#[allow(clippy::too_many_arguments)]
fn lattice(
    py: Python<'_>,
    g: &Bound<'_, PyAny>,
    n: &Bound<'_, PyAny>,
    modes: Option<&Bound<'_, PyAny>>,
    tol: Option<&Bound<'_, PyAny>>,
    iteration: Option<&Bound<'_, PyAny>>,
    closure: Option<&Bound<'_, PyAny>>,
    noise: Option<&Bound<'_, PyAny>>,
    components: Option<&Bound<'_, PyAny>>,
    trace: Option<&Bound<'_, PyAny>>,
) -> PyResult<(PyObject, PyObject)> {
    use fvk_sce::lattice::solve::{Iteration, LatticeParams};
    use fvk_sce::lattice::Closure;
    let g = real("g", g)?;
    let n = count_usize("n", n)?;
    let closure = choice(
        "closure",
        closure,
        Closure::First,
        &[
            ("first", Closure::First),
            ("screened", Closure::Screened),
            ("dynamic", Closure::Dynamic),
        ],
    )?;
    let kind = mode_kind(modes)?;
    let noise = noise_kind(noise)?;
    let iteration = choice(
        "iteration",
        iteration,
        Iteration::Anderson,
        &[
            ("anderson", Iteration::Anderson),
            ("baseline", Iteration::Baseline),
        ],
    )?;
    let tol = opt_real("tol", tol)?;
    let components = opt_real("components", components)?;
    if closure == Closure::First {
        if let Some(d) = components {
            return Err(invalid(
                "components",
                fvk_sce::error::Short(d),
                "is defined only for the screened and dynamic closures (closure = screened or dynamic)",
            ));
        }
    }
    let trace = given(trace)
        .map(|t| mode_list("trace", t))
        .transpose()?
        .unwrap_or_default();
    if closure != Closure::Dynamic {
        if let Some(&(x, y)) = trace.first() {
            return Err(invalid(
                "trace",
                format!("({x}, {y})"),
                "is defined only for the dynamic closure (closure = dynamic)",
            ));
        }
    }
    let params = LatticeParams {
        tol: tol.unwrap_or(LatticeParams::default().tol),
        to_rounding: tol.is_none(),
        iteration,
        ..LatticeParams::default()
    };
    // The iteration stops at its next sweep once asked (a sweep takes well under a second up to
    // N ≈ 1000).
    let mut r = interruptible_with(
        py,
        crate::simulate::GRACE,
        move |stop| {
            let m = fvk_sce::modes::ModeSet::new(kind, n)
                .and_then(|ms| fvk_sce::model::Model::with_noise(g, ms, noise))?;
            let theory = fvk_sce::theory::Theory::new()?;
            fvk_sce::analysis::lattice_report::run_with_components(
                &m,
                closure,
                params,
                components.unwrap_or(1.0),
                &theory,
                &StopObserver(stop),
            )
            .and_then(|r| r.with_traces(&trace))
        },
        |e| to_pyerr_in(e, &KEYWORDS),
    )?;
    let gamma = grid_to_array(&std::mem::take(&mut r.gamma));
    let info = to_py(py, &r)?;
    info.bind(py).del_item("gamma")?;
    Ok((gamma.into_pyarray(py).into_any().unbind(), info))
}

/// The keywords of `lattice` (for the advice of its errors).
const KEYWORDS: [&str; 9] = [
    "g",
    "n",
    "modes",
    "tol",
    "iteration",
    "closure",
    "noise",
    "components",
    "trace",
];

// Timing of the Rust side, for the overhead benchmark (python/examples/benchmark.py).

/// Seconds of `analysis::lattice_report::run(g, square, n, defaults)` in Rust, the seconds of the conversion that
/// `lattice` adds (Γ grid into an ndarray, the rest through pythonize), and that raw info dict.
#[pyfunction]
fn _bench_lattice(py: Python<'_>, g: f64, n: usize) -> PyResult<(f64, f64, PyObject)> {
    let t = Instant::now();
    let mut r = py
        .allow_threads(|| {
            fvk_sce::model::Model::of(g, ModeKind::Square, n)
                .and_then(|m| fvk_sce::analysis::lattice_report::run(&m, Default::default()))
        })
        .map_err(to_pyerr)?;
    let solve = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let gamma = grid_to_array(&std::mem::take(&mut r.gamma)).into_pyarray(py);
    let info = to_py(py, &r)?;
    info.bind(py).del_item("gamma")?;
    std::hint::black_box(gamma);
    Ok((solve, t.elapsed().as_secs_f64(), info))
}

/// Add this family's functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(lattice, m)?)?;
    m.add_function(wrap_pyfunction!(_bench_lattice, m)?)?;
    Ok(())
}
