//! The run conventions the simulator's commands share: an ensemble run with resume, checkpoints
//! and a progress bar ([`run_ensemble`], for `simulate` and `sample`), and reading a checkpoint
//! file ([`read_checkpoint`], for those and `merge`, `plot simulation`, the studies).

use fvk_sce::error::Param;
use fvk_sce::langevin::{Checkpoint, LangevinSim};
use fvk_sce::output::write_file;
use fvk_sce::{Error, Result};
use std::path::Path;

/// Progress on stderr through indicatif (it draws nothing when stderr is not a terminal).
pub(crate) struct Bar(pub(crate) indicatif::ProgressBar);

impl fvk_sce::observe::Observe for Bar {
    fn advance(&self, steps: u64) {
        self.0.inc(steps);
    }

    fn warning(&self, message: &str) {
        self.0.suspend(|| eprintln!("warning: {message}"));
    }
}

/// A finished run of [`run_ensemble`].
pub(crate) struct Ran {
    /// The checkpoint with every run at its last step.
    pub checkpoint: Checkpoint,
    /// Steps (or proposals) per second of this process.
    pub rate: f64,
    /// Steps (summed over runs) the resumed checkpoint already held (0 for a fresh start).
    pub resumed: u64,
}

/// Run `plan` as `simulate` and `sample` do: from the checkpoint at `resume` if given, saving
/// the whole checkpoint to `out` (if given) every `every` steps (default a twentieth of the run,
/// at least 1000), with a progress bar of `unit` on stderr; finished work is in `out` whatever
/// happens later.
///
/// # Errors
/// An unreadable `resume`; the simulation's errors; [`Error::Io`] writing `out`.
pub(crate) fn run_ensemble(
    plan: &LangevinSim,
    resume: Option<&Path>,
    out: Option<&Path>,
    every: Option<u64>,
    unit: &str,
) -> Result<Ran> {
    let cfg = plan.config();
    let resume = resume
        .map(|path| {
            let ck = read_checkpoint(Param::Resume, path)?;
            plan.accepts(&ck, &path.display().to_string())?;
            Ok::<_, Error>(ck)
        })
        .transpose()?;
    let every = every.unwrap_or((cfg.steps / 20).max(1000));
    let resumed: u64 = resume
        .as_ref()
        .map_or(0, |c| c.runs.iter().map(|r| r.step).sum());
    let bar = indicatif::ProgressBar::new(cfg.steps.saturating_mul(cfg.runs as u64));
    bar.set_style(
        indicatif::ProgressStyle::with_template(&format!(
            "{{bar:40}} {{pos}}/{{len}} {unit}  {{per_sec}}  eta {{eta}}"
        ))
        .expect("static template"),
    );
    bar.set_position(resumed);
    let obs = Bar(bar);
    let mut save = |ck: &Checkpoint| -> Result<()> {
        if let Some(path) = out {
            write_file(
                path,
                &serde_json::to_string(ck).expect("checkpoints serialise"),
            )?;
        }
        Ok(())
    };
    let (checkpoint, rate) = plan.run(resume, every, &obs, &mut save)?;
    obs.0.finish_and_clear();
    Ok(Ran {
        checkpoint,
        rate,
        resumed,
    })
}

/// The checkpoint file at `path`, every field checked ([`Checkpoint::read`]); errors name
/// `param` and the file.
pub(crate) fn read_checkpoint(param: Param, path: &Path) -> Result<Checkpoint> {
    Checkpoint::read(path, param)
}
