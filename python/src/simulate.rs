//! The Langevin equation itself (`eq:fvk fourier dmnless`): the raw forms of `simulate` (which
//! can hand back its checkpoint, as the JSON bytes `simulate --out` writes) and of `merge` (the
//! exact combination of such checkpoints from separate jobs, e.g. Dask tasks). A future
//! `sample` (the Metropolis–Hastings chain) goes beside them with the same chunking, Ctrl-C and
//! progress line ([`crate::progress`]).

use crate::convert::{choice, count, count_usize, mode_kind, to_py};
use crate::errors::{to_pyerr, to_pyerr_as};
use crate::progress::{Interrupt, Progress};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict};
use std::time::{Duration, Instant};

/// Steps per chunk such that one chunk (the runs spread over the pool's threads) takes about
/// 0.1 s: a step costs about 16 ns per point of the FFT grid. Only the responsiveness to
/// Ctrl-C depends on it, not the result (a chunked run continues bit for bit).
fn chunk_steps(n: usize, runs: usize, steps: u64) -> u64 {
    let side = fvk_sce::fft2::fft_len(4 * n + 1) as f64;
    let per_thread = runs.div_ceil(rayon::current_num_threads().max(1)) as f64;
    let per_step = 16e-9 * side * side * per_thread;
    ((0.1 / per_step) as u64).clamp(1, steps.max(1))
}

/// Raw form of `fvk_sce.simulate` (nested lists); the package turns it into arrays. With
/// `checkpoint`, the dict gains `"checkpoint"`: the finished checkpoint as JSON bytes, the same
/// bytes `fvk-sce simulate --out` writes.
#[pyfunction]
#[pyo3(signature = (g, n, dt, steps, runs, integrator, modes, burn_in, seed, linear, sce_start, first_run, corr_lags, precision, checkpoint, progress, noise = "conserved"))]
#[allow(clippy::too_many_arguments)]
fn _simulate(
    py: Python<'_>,
    g: f64,
    n: &Bound<'_, PyAny>,
    dt: &Bound<'_, PyAny>,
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
    checkpoint: bool,
    progress: bool,
    noise: &str,
) -> PyResult<PyObject> {
    use fvk_sce::analysis::simulation::SimResult;
    use fvk_sce::langevin::config::DEFAULT_PRECISION;
    use fvk_sce::langevin::{
        burn_in_for, Checkpoint, Integrator, LangevinSim, Precision, SimConfig,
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
            ("rock", Integrator::Rock),
            ("exp-rock", Integrator::ExpRock),
        ],
    )?;
    // "auto": exp-lm's advised step, set from the SCE below (1 stands in for the checks).
    let bad_dt = |v: String| {
        to_pyerr(fvk_sce::Error::bad(
            fvk_sce::error::Param::Dt,
            v,
            fvk_sce::error::Range::PositiveOrAuto,
        ))
    };
    let (dt, auto) = match dt.extract::<f64>() {
        Ok(v) => (v, false),
        Err(_) if dt.extract::<String>().is_ok_and(|s| s == "auto") => (1.0, true),
        Err(_) => {
            return Err(bad_dt(
                dt.repr().map_or_else(|_| "?".into(), |r| r.to_string()),
            ))
        }
    };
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
        noise: crate::convert::noise_kind(noise)?,
    };
    let burn_in = burn_in.map(|b| count("burn_in", b)).transpose()?;
    cfg.validate().map_err(to_pyerr)?;
    if auto {
        fvk_sce::langevin::advice::check_auto(&cfg).map_err(to_pyerr)?;
    }
    let every = chunk_steps(cfg.n, cfg.runs, cfg.steps);
    let total = cfg.steps * cfg.runs as u64;
    let mut interrupt = Interrupt::default();
    let mut line = Progress::new(progress, Duration::from_millis(500));
    let started = Instant::now();
    let result = py.allow_threads(|| {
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
        let sim = LangevinSim::new(&cfg, Some(sce))?;
        let mut save = |ck: &Checkpoint| -> fvk_sce::Result<()> {
            Python::with_gil(|py| {
                interrupt.check(py, || {
                    fvk_sce::Error::not_converged(
                        "Langevin integration",
                        fvk_sce::error::Reached::Integrator {
                            message: "interrupted".into(),
                        },
                    )
                })?;
                line.show(py, || {
                    let done: u64 = ck.runs.iter().map(|r| r.step).sum();
                    format!(
                        "simulate: {:5.1}% of {} steps x {} runs, {:.0} s",
                        100.0 * done as f64 / total as f64,
                        cfg.steps,
                        cfg.runs,
                        started.elapsed().as_secs_f64()
                    )
                });
                Ok(())
            })
        };
        let (ck, rate) = sim.run(None, every, &fvk_sce::langevin::Quiet, &mut save)?;
        let bytes = checkpoint.then(|| checkpoint_bytes(&ck));
        Ok((SimResult::from_checkpoint(&ck, rate)?, bytes))
    });
    line.finish(py);
    let (r, bytes) = interrupt.finish(result)?;
    with_checkpoint(py, to_py(py, &r)?, bytes)
}

/// A checkpoint as the JSON bytes `fvk-sce simulate --out` and `merge --out` write.
fn checkpoint_bytes(ck: &fvk_sce::langevin::Checkpoint) -> Vec<u8> {
    serde_json::to_vec(ck).expect("checkpoints serialise")
}

/// `result` (a dict) with `"checkpoint"` set to `bytes`, when there are any.
fn with_checkpoint(py: Python<'_>, result: PyObject, bytes: Option<Vec<u8>>) -> PyResult<PyObject> {
    if let Some(b) = bytes {
        result
            .bind(py)
            .downcast::<PyDict>()?
            .set_item("checkpoint", PyBytes::new(py, &b))?;
    }
    Ok(result)
}

/// Raw form of `fvk_sce.merge`: checkpoints as JSON bytes (as `simulate(checkpoint=True)` and
/// `fvk-sce simulate --out` make them) in; the statistics of the merged checkpoint, exactly what
/// `fvk-sce merge --json` prints, with `"checkpoint"` (its JSON bytes, what `merge --out`
/// writes) out.
#[pyfunction]
#[pyo3(signature = (checkpoints))]
fn _merge(py: Python<'_>, checkpoints: Vec<Vec<u8>>) -> PyResult<PyObject> {
    use fvk_sce::analysis::simulation::SimResult;
    use fvk_sce::langevin::checkpoint::merge_named;
    use fvk_sce::langevin::Checkpoint;
    // Parsed and every field checked by the library, as the CLI's readers do.
    let parts = checkpoints
        .iter()
        .enumerate()
        .map(|(i, b)| {
            let name = format!("[{i}]");
            Checkpoint::from_json(b, fvk_sce::error::Param::Inputs, &name).map(|c| (name, c))
        })
        .collect::<fvk_sce::Result<Vec<_>>>()
        .map_err(|e| to_pyerr_as(e, "inputs", "checkpoints"))?;
    let result = py.allow_threads(|| {
        let ck = merge_named(parts)?;
        Ok((
            SimResult::from_checkpoint(&ck, f64::NAN)?,
            checkpoint_bytes(&ck),
        ))
    });
    let (r, bytes) = result.map_err(|e| to_pyerr_as(e, "inputs", "checkpoints"))?;
    with_checkpoint(py, to_py(py, &r)?, Some(bytes))
}

/// Add this family's functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_simulate, m)?)?;
    m.add_function(wrap_pyfunction!(_merge, m)?)?;
    Ok(())
}
