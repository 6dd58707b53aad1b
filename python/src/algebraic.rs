//! The two-point approximation's (A, B) (`eq:A,B 1`, `eq:A,B 2`): `ab`, `fold`, `series`, and
//! the coupling g from material constants (`coupling`).

use crate::convert::{choice, count_usize, given, opt_real, real, reals, Reals};
use crate::errors::{invalid, to_pyerr};
use crate::progress::interruptible;
use fvk_sce::ab::{AbSeries, Branch, SeriesParams};
use numpy::ndarray::ArrayD;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use pyo3::IntoPyObjectExt;
use std::sync::OnceLock;
use std::time::Duration;
use std::time::Instant;

static BRANCH: OnceLock<Branch> = OnceLock::new();

/// The physical (A, B) branch, traced once per process.
pub fn branch() -> PyResult<&'static Branch> {
    if let Some(b) = BRANCH.get() {
        return Ok(b);
    }
    let b = Branch::new().map_err(to_pyerr)?;
    Ok(BRANCH.get_or_init(|| b))
}

/// The two-point approximation's constants at coupling g on the physical branch.
///
/// With ``closure="first"`` (the default) the paper's (A, B): the root of `eq:A,B 1`,
/// `eq:A,B 2` continued from g = 0 (`fig:A B plot`). With ``closure="screened"`` the screened
/// two-point approximation Γ ≈ q⁴ √C (A − ln q)^β (1 + Bq), β = 2/(4 + d_c), its constants
/// fixed by collocation of the screened continuum equation at q/Λ = 1, 1/2, 1/8 (as
/// ``fvk-sce ab --closure screened``; conserved noise); about 0.3 s per g.
///
/// Parameters
/// ----------
/// g : float or array_like
///     Dimensionless coupling (int, float, numpy scalar, or an array of them). First order:
///     g_end_negative <= g <= g_fold, i.e. about -0.5593055140119653 <= g <= 0.9119693725168053
///     (see `fold()`); the branch ends at its two folds. Screened: 0 <= g <= its fold (0.8834
///     at d_c = 1, lower for more components; a g past the first order's fold is refused at
///     once, one between the two folds after the screened fold is found, about 7 s).
/// closure : {"first", "screened"}
///     Which closure's approximation.
/// components : float, optional
///     Out-of-plane components d_c >= 1 (screened closure only; default 1).
///
/// Returns
/// -------
/// (A, B) : tuple of floats for a scalar g (numpy scalars and 0-d arrays included), of
///     ndarrays of g's shape for an array (first order).
///     A(0) = 0.13741176714709583, B(0) = -0.26540883991488907.
/// (C, A, B) : the same for the screened closure.
///
/// Raises
/// ------
/// TypeError
///     g not a real number or an array of them (str, bool, complex, None).
/// InvalidArgument
///     g not finite or beyond the branch (the message gives the valid range); components with
///     the first order, or d_c < 1.
///
/// Ctrl-C stops an array (or the screened closure) between values: KeyboardInterrupt.
#[pyfunction]
#[pyo3(
    signature = (g, closure = None, components = None),
    text_signature = "(g, closure='first', components=None)"
)]
fn ab(
    py: Python<'_>,
    g: &Bound<'_, PyAny>,
    closure: Option<&Bound<'_, PyAny>>,
    components: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyObject> {
    let screened = choice(
        "closure",
        closure,
        false,
        &[("first", false), ("screened", true)],
    )?;
    let components = opt_real("components", components)?;
    if !screened {
        if let Some(d) = components {
            return Err(invalid(
                "components",
                fvk_sce::error::Short(d),
                "is defined only for the screened closure (closure = screened)",
            ));
        }
    }
    let (xs, shape) = match reals("g", g)? {
        Reals::Scalar(x) if !screened => {
            // The fast path of a scalar call: no thread, no array.
            let p = branch()?.solve(x).map_err(to_pyerr)?;
            return (p.a, p.b).into_py_any(py);
        }
        Reals::Scalar(x) => (vec![x], None),
        Reals::Array(xs, shape) => (xs, Some(shape)),
    };
    let cols: Vec<Vec<f64>> = if screened {
        let d = components.unwrap_or(1.0);
        // The screened fold lies below the first order's (0.8834 at d_c = 1, 0.7972 at
        // d_c = 3, falling with d_c: docs/guide/ab.md), so a g past the first order's is
        // refused at once instead of after the screened fold's search.
        let first_fold = branch()?.upper_fold().g;
        if let Some(&x) = xs.iter().find(|x| **x > first_fold) {
            return Err(invalid(
                "g",
                fvk_sce::error::Short(x),
                &format!(
                    "beyond the upper fold of the screened branch, which lies below the first \
                     order's at g = {first_fold} (0.8834 at d_c = 1)"
                ),
            ));
        }
        let t = interruptible(py, Duration::ZERO, move |_stop| screened_constants(&xs, d))?;
        vec![t.0, t.1, t.2]
    } else {
        let br = branch()?;
        let mut a = Vec::with_capacity(xs.len());
        let mut b = Vec::with_capacity(xs.len());
        // A long array in pieces, Ctrl-C looked for between them.
        for chunk in xs.chunks(1 << 16) {
            let res: fvk_sce::Result<()> = py.allow_threads(|| {
                for &x in chunk {
                    let p = br.solve(x)?;
                    a.push(p.a);
                    b.push(p.b);
                }
                Ok(())
            });
            res.map_err(to_pyerr)?;
            py.check_signals()?;
        }
        vec![a, b]
    };
    let Some(shape) = shape else {
        return match cols.as_slice() {
            [c, a, b] => (c[0], a[0], b[0]).into_py_any(py),
            _ => unreachable!("a scalar reaches here only with the screened closure"),
        };
    };
    let arrays: Vec<_> = cols
        .into_iter()
        .map(|c| {
            ArrayD::from_shape_vec(shape.clone(), c)
                .expect("shape")
                .into_pyarray(py)
        })
        .collect();
    match arrays.as_slice() {
        [a, b] => (a, b).into_py_any(py),
        [c, a, b] => (c, a, b).into_py_any(py),
        _ => unreachable!("two or three columns"),
    }
}

/// (C, A, B) of the screened two-point approximation at every g, continued along the branch in
/// increasing g; a g past the fold is reported as beyond the branch.
fn screened_constants(gs: &[f64], d: f64) -> fvk_sce::Result<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    use fvk_sce::continuum::screened_two_point::ScreenedBranch;
    use fvk_sce::error::{Error, Param, Range};
    if let Some(&g) = gs.iter().find(|g| !(g.is_finite() && **g >= 0.0)) {
        return Err(Error::bad(Param::G, g, Range::FiniteAtLeast(0.0)));
    }
    if !(d.is_finite() && d >= 1.0) {
        return Err(Error::bad(Param::Components, d, Range::FiniteAtLeast(1.0)));
    }
    let br = ScreenedBranch::new(d)?;
    let beyond = |g: f64, fold: f64| Error::BeyondBranch {
        g,
        g_min: 0.0,
        g_max: fold,
        end: "upper fold",
        g_end: fold,
    };
    let mut traced = Vec::new();
    for (g, r) in br.trace(gs) {
        match r {
            Ok(r) => traced.push((g, r.constants)),
            Err(e) => {
                let fold = br.fold()?.constants.g;
                return Err(if g > fold { beyond(g, fold) } else { e });
            }
        }
    }
    let at = |g: f64| {
        traced
            .iter()
            .find(|(x, _)| x.to_bits() == g.to_bits())
            .map(|(_, c)| *c)
            .expect("traced every g")
    };
    Ok((
        gs.iter().map(|&g| at(g).c).collect(),
        gs.iter().map(|&g| at(g).a).collect(),
        gs.iter().map(|&g| at(g).b).collect(),
    ))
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
    let order = match given(order) {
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
#[pyo3(
    signature = (*, thickness, young, noise, friction = None, density = None, damping_rate = None, poisson = None),
    text_signature = "(*, thickness, young, noise, friction=None, density=None, damping_rate=None, poisson=0.0)"
)]
#[allow(clippy::too_many_arguments)]
fn coupling(
    thickness: &Bound<'_, PyAny>,
    young: &Bound<'_, PyAny>,
    noise: &Bound<'_, PyAny>,
    friction: Option<&Bound<'_, PyAny>>,
    density: Option<&Bound<'_, PyAny>>,
    damping_rate: Option<&Bound<'_, PyAny>>,
    poisson: Option<&Bound<'_, PyAny>>,
) -> PyResult<f64> {
    use fvk_sce::coupling::{Friction, Material};
    let opt = opt_real;
    let poisson = opt("poisson", poisson)?.unwrap_or(0.0);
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

// Timing of the Rust side, for the overhead benchmark (python/examples/benchmark.py).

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

/// Add this family's functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(ab, m)?)?;
    m.add_function(wrap_pyfunction!(fold, m)?)?;
    m.add_function(wrap_pyfunction!(series, m)?)?;
    m.add_function(wrap_pyfunction!(coupling, m)?)?;
    m.add_function(wrap_pyfunction!(_bench_ab, m)?)?;
    Ok(())
}
