//! The run conventions the simulator's commands share: an ensemble run with resume, checkpoints
//! and a progress bar ([`run_ensemble`], for `simulate` and `sample`), and reading a checkpoint
//! file ([`read_checkpoint`], for those and `merge`, `plot simulation`, the studies).

use fvk_sce::error::{Param, Range};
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
        .map(|path| read_checkpoint(Param::Resume, path))
        .transpose()?;
    let every = every.unwrap_or((cfg.steps / 20).max(1000));
    let resumed: u64 = resume
        .as_ref()
        .map_or(0, |c| c.runs.iter().map(|r| r.step).sum());
    let bar = indicatif::ProgressBar::new(cfg.steps * cfg.runs as u64);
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

pub(crate) fn read_checkpoint(
    param: Param,
    path: &std::path::Path,
) -> Result<fvk_sce::langevin::sim::Checkpoint> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        Error::bad(
            param,
            path.display(),
            Range::Readable {
                reason: e.to_string(),
            },
        )
    })?;
    serde_json::from_str(&text).map_err(|e| {
        Error::bad(
            param,
            path.display(),
            Range::Checkpoint {
                reason: e.to_string(),
            },
        )
    })
}
