//! The Langevin equation itself (`eq:fvk fourier dmnless`): the raw forms of `simulate` (which
//! can hand back its checkpoint, as the JSON bytes `simulate --out` writes, write it to a file
//! as it goes, and continue one) and of `merge` (the exact combination of such checkpoints from
//! separate jobs, e.g. Dask tasks). The sampler `sample` is in [`crate::sample`]; both run
//! through [`crate::ensemble`].

use crate::convert::{choice, count, count_usize, flag, mode_kind, noise_kind, opt_count, path};
use crate::convert::{real, to_py};
use crate::ensemble::{run, with_checkpoint, RunOptions};
use crate::errors::{to_pyerr, to_pyerr_as, to_pyerr_in};
use crate::progress::interruptible_with;
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use std::time::Duration;

/// How long a stopped run may take to finish its chunk and write its checkpoint before
/// KeyboardInterrupt is raised anyway (a chunk is about 0.1 s).
pub const GRACE: Duration = Duration::from_secs(5);

/// The keywords of `simulate` (for the advice of its errors).
const KEYWORDS: [&str; 21] = [
    "g",
    "n",
    "dt",
    "steps",
    "runs",
    "integrator",
    "modes",
    "burn_in",
    "seed",
    "linear",
    "sce_start",
    "first_run",
    "correlations",
    "corr_lags",
    "precision",
    "checkpoint",
    "progress",
    "noise",
    "resume",
    "out",
    "checkpoint_every",
];

/// The checkpoint to continue: `None`, or its JSON bytes (the package turns a dict or a path
/// into them).
pub fn resume_of(x: &Bound<'_, PyAny>) -> PyResult<Option<fvk_sce::langevin::Checkpoint>> {
    if x.is_none() {
        return Ok(None);
    }
    let bytes = x.downcast::<PyBytes>().map_err(|_| {
        crate::convert::wrong_type("resume", x, "checkpoint bytes, a dict or a path")
    })?;
    fvk_sce::langevin::Checkpoint::from_json(
        bytes.as_bytes(),
        fvk_sce::error::Param::Resume,
        "(checkpoint)",
    )
    .map(Some)
    .map_err(to_pyerr)
}

/// Raw form of `fvk_sce.simulate` (nested lists); the package turns it into arrays. Every
/// argument as the caller gave it (`None` for a default). With `checkpoint`, the dict gains
/// `"checkpoint"`: the finished checkpoint as JSON bytes, the same bytes `fvk-sce simulate
/// --out` writes.
#[pyfunction]
#[pyo3(signature = (g, n, dt, steps, runs, integrator, modes, burn_in, seed, linear, sce_start, first_run, correlations, corr_lags, precision, checkpoint, progress, noise, resume, out, checkpoint_every))]
#[allow(clippy::too_many_arguments)]
fn _simulate(
    py: Python<'_>,
    g: &Bound<'_, PyAny>,
    n: &Bound<'_, PyAny>,
    dt: &Bound<'_, PyAny>,
    steps: &Bound<'_, PyAny>,
    runs: &Bound<'_, PyAny>,
    integrator: &Bound<'_, PyAny>,
    modes: &Bound<'_, PyAny>,
    burn_in: &Bound<'_, PyAny>,
    seed: &Bound<'_, PyAny>,
    linear: &Bound<'_, PyAny>,
    sce_start: &Bound<'_, PyAny>,
    first_run: &Bound<'_, PyAny>,
    correlations: &Bound<'_, PyAny>,
    corr_lags: &Bound<'_, PyAny>,
    precision: &Bound<'_, PyAny>,
    checkpoint: &Bound<'_, PyAny>,
    progress: &Bound<'_, PyAny>,
    noise: &Bound<'_, PyAny>,
    resume: &Bound<'_, PyAny>,
    out: &Bound<'_, PyAny>,
    checkpoint_every: &Bound<'_, PyAny>,
) -> PyResult<PyObject> {
    use fvk_sce::analysis::simulation::SimResult;
    use fvk_sce::langevin::config::DEFAULT_PRECISION;
    use fvk_sce::langevin::{burn_in_for, Integrator, LangevinSim, Precision, SimConfig};
    let g = real("g", g)?;
    let n = count_usize("n", n)?;
    // "auto": exp-lm's advised step, set from the SCE below (1 stands in for the checks).
    let auto = dt.is_instance_of::<pyo3::types::PyString>();
    let dt = if auto {
        let s: String = dt.extract()?;
        if s != "auto" {
            return Err(to_pyerr(fvk_sce::Error::bad(
                fvk_sce::error::Param::Dt,
                format!("{s:?}"),
                fvk_sce::error::Range::PositiveOrAuto,
            )));
        }
        1.0
    } else {
        real("dt", dt)?
    };
    let steps = count("steps", steps)?;
    let runs = opt_count("runs", Some(runs))?.unwrap_or(10);
    let integrator = choice(
        "integrator",
        Some(integrator),
        Integrator::ExpLm,
        &[
            ("euler", Integrator::Euler),
            ("exp", Integrator::Exp),
            ("lm", Integrator::Lm),
            ("exp-lm", Integrator::ExpLm),
            ("rock", Integrator::Rock),
            ("exp-rock", Integrator::ExpRock),
        ],
    )?;
    let modes = mode_kind(Some(modes))?;
    let burn_in = crate::convert::given(Some(burn_in))
        .map(|b| count("burn_in", b))
        .transpose()?;
    let seed = crate::convert::given(Some(seed))
        .map(|s| count("seed", s))
        .transpose()?
        .unwrap_or(1);
    let linear = flag("linear", Some(linear), false)?;
    let sce_start = flag("sce_start", Some(sce_start), false)?;
    let first_run = opt_count("first_run", Some(first_run))?.unwrap_or(0);
    let correlations = flag("correlations", Some(correlations), false)?;
    // 16 lags per level: Ramírez et al.'s default, as the CLI's --correlations.
    let corr_lags = opt_count("corr_lags", Some(corr_lags))?.or(correlations.then_some(16));
    let precision = choice(
        "precision",
        Some(precision),
        DEFAULT_PRECISION,
        &[("f64", Precision::F64), ("f32", Precision::F32)],
    )?;
    let want_checkpoint = flag("checkpoint", Some(checkpoint), false)?;
    let progress = flag("progress", Some(progress), true)?;
    let noise = noise_kind(Some(noise))?;
    let resume = resume_of(resume)?;
    let out = crate::convert::given(Some(out))
        .map(|o| path("out", Some(o), ""))
        .transpose()?;
    let every = crate::convert::given(Some(checkpoint_every))
        .map(|e| count("checkpoint_every", e))
        .transpose()?;
    let mut cfg = SimConfig {
        g,
        n,
        modes,
        dt,
        steps,
        burn_in: 0,
        runs,
        seed,
        integrator,
        linear,
        first_run,
        sce_start,
        corr_lags,
        precision,
        noise,
    };
    cfg.validate().map_err(to_pyerr)?;
    // Before the SCE's solve: a size that cannot fit is refused at once.
    cfg.check_memory(None).map_err(to_pyerr)?;
    if auto {
        fvk_sce::langevin::advice::check_auto(&cfg).map_err(to_pyerr)?;
    }
    let (r, ck) = interruptible_with(
        py,
        GRACE,
        move |stop| {
            // The SCE of this configuration's own noise, as `fvk-sce simulate` solves it: the
            // default burn-in (20/Γ₁) and the exponential integrators' linear part.
            let sce = fvk_sce::lattice::sce_gamma(&cfg.model()?)?;
            let ms = fvk_sce::modes::ModeSet::new(cfg.modes, cfg.n)?;
            if auto {
                cfg.dt = fvk_sce::langevin::advice::advised_dt(cfg.g, &ms, &sce);
            }
            cfg.burn_in = match burn_in {
                Some(b) => b,
                None => burn_in_for(sce[ms.index(1, 0)], cfg.dt, cfg.steps),
            };
            cfg.validate()?;
            let plan = LangevinSim::new(&cfg, Some(sce))?;
            let opts = RunOptions {
                resume,
                out,
                every,
                progress,
                label: ("simulate", "steps"),
            };
            let ran = run(&plan, opts, stop)?;
            let start = fvk_sce::theory::Theory::new()?.fit_start(cfg.g);
            let sce = plan.sce().expect("the plan holds the SCE it was given");
            let r = SimResult::from_parts(&ran.checkpoint, ran.rate, sce, start)?;
            Ok((r, ran.checkpoint))
        },
        |e| to_pyerr_in(e, &KEYWORDS),
    )?;
    let result = to_py(py, &r)?;
    if want_checkpoint {
        return with_checkpoint(py, result, &ck);
    }
    Ok(result)
}

/// Raw form of `fvk_sce.merge`: checkpoints as JSON bytes (as `simulate(checkpoint=True)` and
/// `fvk-sce simulate --out` make them) in; the statistics of the merged checkpoint, exactly what
/// `fvk-sce merge --json` prints (a sampler's for sampler checkpoints), with `"checkpoint"`
/// (its JSON bytes, what `merge --out` writes) out.
#[pyfunction]
#[pyo3(signature = (checkpoints))]
fn _merge(py: Python<'_>, checkpoints: Vec<Bound<'_, PyBytes>>) -> PyResult<PyObject> {
    use fvk_sce::analysis::sampling::SampleResult;
    use fvk_sce::analysis::simulation::SimResult;
    use fvk_sce::langevin::checkpoint::merge_named;
    use fvk_sce::langevin::Checkpoint;
    // Parsed and every field checked by the library, as the CLI's readers do.
    let parts = checkpoints
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let name = format!("[{i}]");
            Checkpoint::from_json(b.as_bytes(), fvk_sce::error::Param::Inputs, &name)
                .map(|c| (name, c))
        })
        .collect::<fvk_sce::Result<Vec<_>>>()
        .map_err(|e| to_pyerr_as(e, "inputs", "checkpoints"))?;
    let (r, ck) = interruptible_with(
        py,
        Duration::ZERO,
        move |_stop| {
            let ck = merge_named(parts)?;
            if ck.config.integrator.sampler() {
                // As `fvk-sce merge` reads a sampler's checkpoint (no timing: the jobs ran
                // elsewhere).
                let sce = fvk_sce::lattice::sce_gamma(&ck.config.model()?)?;
                let start = fvk_sce::theory::Theory::new()?.fit_start(ck.config.g);
                let r = SampleResult::from_parts(&ck, &sce, start, 0, f64::NAN)?;
                return Ok((Merged::Sample(Box::new(r)), ck));
            }
            let r = SimResult::from_checkpoint(&ck, f64::NAN)?;
            Ok((Merged::Sim(Box::new(r)), ck))
        },
        |e| to_pyerr_as(e, "inputs", "checkpoints"),
    )?;
    let result = match &r {
        Merged::Sim(r) => to_py(py, r)?,
        Merged::Sample(r) => to_py(py, r)?,
    };
    with_checkpoint(py, result, &ck)
}

/// The statistics of a merged checkpoint: a simulation's or a sampler's.
enum Merged {
    Sim(Box<fvk_sce::analysis::simulation::SimResult>),
    Sample(Box<fvk_sce::analysis::sampling::SampleResult>),
}

/// Add this family's functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_simulate, m)?)?;
    m.add_function(wrap_pyfunction!(_merge, m)?)?;
    Ok(())
}
