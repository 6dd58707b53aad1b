//! What `simulate` and `sample` share, as `fvk-sce simulate` and `sample` share
//! `run_ensemble`: a planned ensemble run on a thread of its own, resumed from a checkpoint if
//! asked, its checkpoint rewritten to a file every so many steps (and when Ctrl-C stops it, so
//! no finished step is lost), a progress line, and the checkpoint as the bytes the CLI writes.

use crate::progress::{Progress, Stop, StopObserver};
use fvk_sce::langevin::{Checkpoint, LangevinSim};
use pyo3::prelude::*;
use std::path::PathBuf;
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

/// How a run goes beside its plan.
pub struct RunOptions {
    /// The checkpoint to continue (of this very configuration).
    pub resume: Option<Checkpoint>,
    /// The file the checkpoint is rewritten to.
    pub out: Option<PathBuf>,
    /// Steps between rewrites of `out` (default: a twentieth of the run, at least 1000).
    pub every: Option<u64>,
    /// Whether the progress line is drawn.
    pub progress: bool,
    /// The command's name and what a step is called, for the progress line.
    pub label: (&'static str, &'static str),
}

/// A finished run: the checkpoint with every run at its last step, the steps per second of
/// this call and the steps (summed over runs) the resumed checkpoint already held.
pub struct Ran {
    pub checkpoint: Checkpoint,
    pub rate: f64,
    pub resumed: u64,
}

/// Run `plan` with `opts` (on the caller's worker thread: Ctrl-C arrives through `stop`, and
/// the chunk in progress finishes and is written before the run returns `Interrupted`).
///
/// # Errors
/// As `LangevinSim::run`; writing `out`; [`fvk_sce::Error::Interrupted`] after Ctrl-C.
pub fn run(plan: &LangevinSim, opts: RunOptions, stop: Stop) -> fvk_sce::Result<Ran> {
    let cfg = plan.config();
    let every = opts.every.unwrap_or((cfg.steps / 20).max(1000)).max(1);
    let total = cfg.steps.saturating_mul(cfg.runs as u64);
    let resumed: u64 = opts
        .resume
        .as_ref()
        .map_or(0, |c| c.runs.iter().map(|r| r.step).sum());
    let mut written = opts
        .resume
        .as_ref()
        .map_or(0, |c| c.runs.iter().map(|r| r.step).max().unwrap_or(0));
    let mut line = Progress::new(opts.progress, Duration::from_millis(500));
    let started = Instant::now();
    let (name, unit) = opts.label;
    let mut save = |ck: &Checkpoint| -> fvk_sce::Result<()> {
        let at = ck.runs.iter().map(|r| r.step).max().unwrap_or(0);
        let done = at >= cfg.steps;
        if let Some(path) = &opts.out {
            if at - written >= every || done || stop.requested() {
                fvk_sce::output::write_file(path, &checkpoint_json(ck))?;
                written = at;
            }
        }
        line.show(|| {
            let steps: u64 = ck.runs.iter().map(|r| r.step).sum();
            format!(
                "{name}: {:5.1}% of {} {unit} x {} runs, {:.0} s",
                100.0 * steps as f64 / total.max(1) as f64,
                cfg.steps,
                cfg.runs,
                started.elapsed().as_secs_f64()
            )
        });
        stop.check()
    };
    let chunk = chunk_steps(cfg.n, cfg.runs, cfg.steps);
    let r = plan.run(opts.resume, chunk, &StopObserver(stop.clone()), &mut save);
    line.finish();
    let (checkpoint, rate) = r?;
    Ok(Ran {
        checkpoint,
        rate,
        resumed,
    })
}

/// A checkpoint as the JSON `fvk-sce simulate --out` and `merge --out` write.
pub fn checkpoint_json(ck: &Checkpoint) -> String {
    serde_json::to_string(ck).expect("checkpoints serialise")
}

/// `result` (a dict) with `"checkpoint"` set to the bytes of `ck`.
pub fn with_checkpoint(py: Python<'_>, result: PyObject, ck: &Checkpoint) -> PyResult<PyObject> {
    use pyo3::types::{PyBytes, PyDict};
    result.bind(py).downcast::<PyDict>()?.set_item(
        "checkpoint",
        PyBytes::new(py, checkpoint_json(ck).as_bytes()),
    )?;
    Ok(result)
}
