//! Where the first-order SCE holds: the raw forms of `validity` (the validity map, cached and
//! resumable) and of `zero_d` (the exactly solvable 0-D analogue it is read against).

use crate::convert::{choice, choice_of, count_list, flag, noise_kind, opt_count, path};
use crate::convert::{real, real_list, text_list, to_py};
use crate::progress::{interruptible, Progress, StopObserver};
use pyo3::prelude::*;
use std::time::Duration;

/// Raw form of `fvk_sce.zero_d` (a list of points); the package turns it into arrays.
#[pyfunction]
#[pyo3(signature = (field, points))]
fn _zero_d(
    py: Python<'_>,
    field: &Bound<'_, PyAny>,
    points: &Bound<'_, PyAny>,
) -> PyResult<PyObject> {
    use fvk_sce::zero_d::{check_curve, curve_part, Field};
    let field = choice(
        "field",
        Some(field),
        Field::Real,
        &[("real", Field::Real), ("complex", Field::Complex)],
    )?;
    let points = opt_count("points", Some(points))?.unwrap_or(101);
    check_curve(points).map_err(crate::errors::to_pyerr)?;
    let c = interruptible(py, Duration::ZERO, move |stop| {
        // In pieces (a point is a few quadratures, ~25 µs), so that Ctrl-C stops a long curve.
        let mut c = Vec::with_capacity(points);
        for lo in (0..points).step_by(4096) {
            stop.check()?;
            c.extend(curve_part(field, points, lo..(lo + 4096).min(points)));
        }
        Ok(c)
    })?;
    to_py(py, &c)
}

/// Raw form of `fvk_sce.validity`: the library's `ValidityResult` as nested dicts and lists
/// (with `shard`, its `ShardResult`; with `status`, the `SweepStatus` of the cache, nothing
/// run). Every argument as the caller gave it (`None` for a default).
#[pyfunction]
#[pyo3(signature = (g, n, modes, budget, runs, seed, out, progress, noise, retry_failed, step, shard, status, csv))]
#[allow(clippy::too_many_arguments)]
fn _validity(
    py: Python<'_>,
    g: &Bound<'_, PyAny>,
    n: &Bound<'_, PyAny>,
    modes: &Bound<'_, PyAny>,
    budget: &Bound<'_, PyAny>,
    runs: &Bound<'_, PyAny>,
    seed: &Bound<'_, PyAny>,
    out: &Bound<'_, PyAny>,
    progress: &Bound<'_, PyAny>,
    noise: &Bound<'_, PyAny>,
    retry_failed: &Bound<'_, PyAny>,
    step: &Bound<'_, PyAny>,
    shard: &Bound<'_, PyAny>,
    status: &Bound<'_, PyAny>,
    csv: &Bound<'_, PyAny>,
) -> PyResult<PyObject> {
    use fvk_sce::modes::ModeKind;
    use fvk_sce::validity::{zero_d_curves, Cell, Plan, Shard, StepRule, ValidityParams};
    use fvk_sce::validity::{ShardResult, SweepStatus, ValidityResult};
    let defaults = ValidityParams::default();
    let given = |x: &Bound<'_, PyAny>| crate::convert::given(Some(x)).is_some();
    let gs = if given(g) {
        real_list("g", g)?
    } else {
        defaults.gs.clone()
    };
    let ns = if given(n) {
        count_list("n", n)?
    } else {
        defaults.ns.clone()
    };
    let modes = if given(modes) {
        text_list("modes", modes)?
            .iter()
            .map(|m| {
                choice_of(
                    "modes",
                    m,
                    &[("square", ModeKind::Square), ("disk", ModeKind::Disk)],
                )
            })
            .collect::<PyResult<Vec<_>>>()?
    } else {
        defaults.modes.clone()
    };
    let p = ValidityParams {
        gs,
        ns,
        modes,
        seconds_at_12: if given(budget) {
            real("budget", budget)?
        } else {
            defaults.seconds_at_12
        },
        runs: opt_count("runs", Some(runs))?.unwrap_or(defaults.runs),
        seed: crate::convert::given(Some(seed))
            .map(|s| crate::convert::count("seed", s))
            .transpose()?
            .unwrap_or(defaults.seed),
        step: choice(
            "step",
            Some(step),
            StepRule::Sweep,
            &[("sweep", StepRule::Sweep), ("advised", StepRule::Advised)],
        )?,
    };
    let out = path("out", Some(out), "validity")?;
    let progress = flag("progress", Some(progress), true)?;
    let noise = noise_kind(Some(noise))?;
    let retry_failed = flag("retry_failed", Some(retry_failed), false)?;
    let shard = crate::convert::given(Some(shard))
        .map(|s| Shard::parse(&crate::convert::text("shard", s)?).map_err(crate::errors::to_pyerr))
        .transpose()?;
    let status = flag("status", Some(status), false)?;
    let csv = crate::convert::given(Some(csv))
        .map(|c| path("csv", Some(c), ""))
        .transpose()?;
    p.validate().map_err(crate::errors::to_pyerr)?;
    /// What a call returns.
    enum Swept {
        Map(ValidityResult),
        Shard(ShardResult),
        Status(SweepStatus),
    }
    // A stopped sweep finishes its chunk (a tenth of a cell) into the cache first.
    let r = interruptible(py, crate::simulate::GRACE, move |stop| {
        let mut line = Progress::new(progress, Duration::ZERO);
        let obs = StopObserver(stop.clone());
        let plan = Plan::with_noise_observed(&p, noise, &obs)?.retry_failed(retry_failed);
        if status {
            return Ok(Swept::Status(plan.status(&out, shard)));
        }
        let total = plan.cells.len();
        let mut each = |k: usize, c: &Cell| {
            line.show(|| {
                format!(
                    "validity: cell {}/{total} done (g = {}, N = {})",
                    k + 1,
                    c.g,
                    c.n
                )
            });
        };
        // Ctrl-C is seen between saved chunks: the run stops with every finished chunk in
        // the cache, so calling again resumes.
        let mut hook = move || stop.check();
        let r = match shard {
            // A shard writes only its cells' cache files: the map is the collecting call's.
            Some(s) => plan
                .sweep_shard(s, &out, &obs, &mut each, &mut hook)
                .map(Swept::Shard),
            None => plan
                .sweep_hooked(&out, &obs, &mut each, &mut hook)
                .map(Swept::Map),
        };
        line.finish();
        let r = r?;
        if let Some(path) = &csv {
            let text = match &r {
                Swept::Map(m) => fvk_sce::output::csv::validity_csv(m),
                Swept::Shard(s) => fvk_sce::output::csv::validity_csv(&ValidityResult {
                    cells: s.cells.iter().map(|c| c.cell.clone()).collect(),
                    zero_d: zero_d_curves(),
                }),
                Swept::Status(_) => unreachable!("a status runs nothing"),
            };
            fvk_sce::output::write_file(path, &text)?;
        }
        Ok(r)
    })?;
    match &r {
        Swept::Map(m) => to_py(py, m),
        Swept::Shard(s) => to_py(py, s),
        Swept::Status(s) => to_py(py, s),
    }
}

/// Add this family's functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_zero_d, m)?)?;
    m.add_function(wrap_pyfunction!(_validity, m)?)?;
    Ok(())
}
