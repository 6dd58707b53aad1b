//! The thermal sheet's Boltzmann weight exp(−2E) sampled exactly: the raw form of `sample`
//! (`fvk-sce sample`'s arguments and result: the Metropolis-adjusted Langevin algorithm,
//! preconditioned by the white SCE's Γ_n), run as `simulate` runs ([`crate::ensemble`]).

use crate::convert::{choice, count, count_usize, flag, given, mode_kind, opt_count, path};
use crate::convert::{real, to_py};
use crate::ensemble::{run, with_checkpoint, RunOptions};
use crate::errors::{to_pyerr, to_pyerr_in};
use crate::progress::interruptible_with;
use crate::simulate::{resume_of, GRACE};
use pyo3::prelude::*;

/// The keywords of `sample` (for the advice of its errors).
const KEYWORDS: [&str; 17] = [
    "g",
    "n",
    "steps",
    "modes",
    "step",
    "proposal",
    "burn_in",
    "runs",
    "seed",
    "linear",
    "sce_start",
    "first_run",
    "lags",
    "checkpoint",
    "progress",
    "resume",
    "out",
];

/// Raw form of `fvk_sce.sample` (nested lists); the package turns it into arrays. Every
/// argument as the caller gave it (`None` for a default); with `checkpoint`, the dict gains
/// `"checkpoint"` (the bytes `fvk-sce sample --out` writes, which `merge` takes).
#[pyfunction]
#[pyo3(signature = (g, n, steps, modes, step, proposal, burn_in, runs, seed, linear, sce_start, first_run, lags, checkpoint, progress, resume, out, checkpoint_every))]
#[allow(clippy::too_many_arguments)]
fn _sample(
    py: Python<'_>,
    g: &Bound<'_, PyAny>,
    n: &Bound<'_, PyAny>,
    steps: &Bound<'_, PyAny>,
    modes: &Bound<'_, PyAny>,
    step: &Bound<'_, PyAny>,
    proposal: &Bound<'_, PyAny>,
    burn_in: &Bound<'_, PyAny>,
    runs: &Bound<'_, PyAny>,
    seed: &Bound<'_, PyAny>,
    linear: &Bound<'_, PyAny>,
    sce_start: &Bound<'_, PyAny>,
    first_run: &Bound<'_, PyAny>,
    lags: &Bound<'_, PyAny>,
    checkpoint: &Bound<'_, PyAny>,
    progress: &Bound<'_, PyAny>,
    resume: &Bound<'_, PyAny>,
    out: &Bound<'_, PyAny>,
    checkpoint_every: &Bound<'_, PyAny>,
) -> PyResult<PyObject> {
    use fvk_sce::analysis::sampling::SampleResult;
    use fvk_sce::langevin::{self as sim, Integrator, LangevinSim, SimConfig};
    let g = real("g", g)?;
    let n = count_usize("n", n)?;
    let steps = count("steps", steps)?;
    let modes = mode_kind(Some(modes))?;
    let step = given(Some(step)).map(|s| real("step", s)).transpose()?;
    let step = step.unwrap_or(0.2);
    let integrator = choice(
        "proposal",
        Some(proposal),
        Integrator::MalaExp,
        &[("euler", Integrator::Mala), ("exp", Integrator::MalaExp)],
    )?;
    let burn_in = given(Some(burn_in))
        .map(|b| count("burn_in", b))
        .transpose()?;
    let runs = opt_count("runs", Some(runs))?.unwrap_or(4);
    let seed = given(Some(seed)).map(|s| count("seed", s)).transpose()?;
    let linear = flag("linear", Some(linear), false)?;
    let sce_start = flag("sce_start", Some(sce_start), false)?;
    let first_run = opt_count("first_run", Some(first_run))?.unwrap_or(0);
    let lags = opt_count("lags", Some(lags))?.unwrap_or(16);
    let want_checkpoint = flag("checkpoint", Some(checkpoint), false)?;
    let progress = flag("progress", Some(progress), true)?;
    let resume = resume_of(resume)?;
    let out = given(Some(out))
        .map(|o| path("out", Some(o), ""))
        .transpose()?;
    let every = given(Some(checkpoint_every))
        .map(|e| count("checkpoint_every", e))
        .transpose()?;
    let mut cfg = SimConfig {
        g,
        n,
        modes,
        dt: step,
        steps,
        burn_in: 0,
        runs,
        seed: seed.unwrap_or(1),
        integrator,
        linear,
        first_run,
        sce_start,
        corr_lags: None,
        // f64: the acceptance compares energies, so keep them exact to rounding (as the CLI).
        precision: sim::Precision::F64,
        noise: fvk_sce::model::Noise::White,
    };
    cfg.validate().map_err(to_pyerr)?;
    sim::ensemble::check_autocorr_lags(lags).map_err(to_pyerr)?;
    // Before the SCE's solve: a size that cannot fit is refused at once.
    cfg.check_memory(Some(lags)).map_err(to_pyerr)?;
    // As `fvk-sce sample`: a hundred preconditioned relaxations, at most half the run.
    cfg.burn_in = burn_in.unwrap_or_else(|| sim::burn_in_for(0.2, step, steps));
    cfg.validate().map_err(to_pyerr)?;
    let (r, ck) = interruptible_with(
        py,
        GRACE,
        move |stop| {
            let sce = fvk_sce::lattice::sce_gamma(&cfg.model()?)?;
            let plan = LangevinSim::new(&cfg, Some(sce))?.with_autocorr(lags)?;
            let opts = RunOptions {
                resume,
                out,
                every,
                progress,
                label: ("sample", "proposals"),
            };
            let cpu0 = fvk_sce::sysinfo::cpu_seconds();
            let ran = run(&plan, opts, stop)?;
            let cpu = fvk_sce::sysinfo::cpu_seconds() - cpu0;
            let ck = ran.checkpoint;
            let done: u64 = ck.runs.iter().map(|r| r.step).sum::<u64>() - ran.resumed;
            let start = fvk_sce::theory::Theory::new()?.fit_start(cfg.g);
            let sce = plan.sce().expect("the plan holds the SCE it was given");
            let r = SampleResult::from_parts(&ck, sce, start, done, cpu)?;
            Ok((r, ck))
        },
        |e| to_pyerr_in(e, &KEYWORDS),
    )?;
    let result = to_py(py, &r)?;
    if want_checkpoint {
        return with_checkpoint(py, result, &ck);
    }
    Ok(result)
}

/// Add this family's functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_sample, m)?)?;
    Ok(())
}
