//! Where the first-order SCE holds: the raw forms of `validity` (the validity map, cached and
//! resumable) and of `zero_d` (the exactly solvable 0-D analogue it is read against).

use crate::convert::{choice, count_usize, mode_kind, to_py};
use crate::errors::invalid;
use crate::progress::{Interrupt, Progress};
use pyo3::prelude::*;
use std::time::Duration;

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

/// Raw form of `fvk_sce.validity`: the library's `ValidityResult` as nested dicts and lists.
#[pyfunction]
#[pyo3(signature = (g, n, modes, budget, runs, seed, out, progress, noise = "conserved", retry_failed = false, step = "sweep"))]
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
    noise: &str,
    retry_failed: bool,
    step: &str,
) -> PyResult<PyObject> {
    use fvk_sce::validity::{Cell, Plan, StepRule, ValidityParams};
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
        step: crate::convert::choice(
            "step",
            step,
            &[("sweep", StepRule::Sweep), ("advised", StepRule::Advised)],
        )?,
    };
    let noise = crate::convert::noise_kind(noise)?;
    let mut interrupt = Interrupt::default();
    let mut line = Progress::new(progress, Duration::ZERO);
    let result = py.allow_threads(|| {
        let plan = Plan::with_noise(&p, noise)?.retry_failed(retry_failed);
        let total = plan.cells.len();
        let mut each = |k: usize, c: &Cell| {
            Python::with_gil(|py| {
                line.show(py, || {
                    format!(
                        "validity: cell {}/{total} done (g = {}, N = {})",
                        k + 1,
                        c.g,
                        c.n
                    )
                })
            });
        };
        // Ctrl-C is seen between saved chunks (a tenth of a cell): the run stops with every
        // finished chunk in the cache, so calling again resumes.
        let mut hook = || -> fvk_sce::Result<()> {
            Python::with_gil(|py| interrupt.check(py, || fvk_sce::Error::Interrupted))
        };
        plan.sweep_hooked(&out, &fvk_sce::langevin::Quiet, &mut each, &mut hook)
    });
    line.finish(py);
    let r = interrupt.finish(result)?;
    to_py(py, &r)
}

/// Add this family's functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_zero_d, m)?)?;
    m.add_function(wrap_pyfunction!(_validity, m)?)?;
    Ok(())
}
