//! The report's file cache of simulations, the only expensive inputs: one checkpoint per
//! configuration under `DIR/cache/`, named by a hash of the configuration and the crate
//! version, so re-rendering never reruns a finished simulation and an interrupted one resumes.

use crate::error::Result;
use crate::langevin::sim::{simulate, Checkpoint, Observe, SimConfig};
use crate::output::write_file;
use std::path::{Path, PathBuf};

/// FNV-1a of a string: the cache file name of a configuration.
fn fnv(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x100_0000_01b3)
    })
}

/// The cache file of `cfg` under `out`: `cache/sim-<FNV-1a of "version|config JSON">.json`.
pub fn path(out: &Path, cfg: &SimConfig) -> PathBuf {
    let key = format!(
        "{}|{}",
        env!("CARGO_PKG_VERSION"),
        serde_json::to_string(cfg).unwrap_or_default()
    );
    out.join("cache")
        .join(format!("sim-{:016x}.json", fnv(&key)))
}

/// The cached checkpoint of `cfg`, if one of the same configuration is there and passes
/// [`Checkpoint::validate`]; a file that is there but fails (truncated, edited, another format)
/// is told to `obs` as a warning and treated as absent, so it is recomputed.
fn read(path: &Path, cfg: &SimConfig, obs: &dyn Observe) -> Option<Checkpoint> {
    let bytes = std::fs::read(path).ok()?;
    match Checkpoint::from_json(
        &bytes,
        crate::error::Param::Resume,
        &path.display().to_string(),
    ) {
        Ok(c) => (&c.config == cfg).then_some(c),
        Err(e) => {
            let why = match &e {
                crate::Error::Invalid { valid, .. } => valid.describe("it", &|p| p.to_string()),
                other => other.to_string(),
            };
            obs.warning(&format!(
                "the cached simulation {} {why}; it is run again",
                path.display()
            ));
            None
        }
    }
}

/// Steps still to run for `cfg` (summed over its runs), given what the cache holds: the total
/// of the report's progress bar.
pub fn remaining_steps(out: &Path, cfg: &SimConfig) -> u64 {
    let all = cfg.steps * cfg.runs as u64;
    match read(&path(out, cfg), cfg, &crate::observe::Quiet) {
        Some(ck) if ck.runs.len() == cfg.runs => {
            all - ck.runs.iter().map(|r| r.step.min(cfg.steps)).sum::<u64>()
        }
        _ => all,
    }
}

/// The finished checkpoint of `cfg`: from the cache if complete (then `true`), else simulated,
/// resuming a partial cached one and saving every `steps/10` (at least 1000) steps.
///
/// # Errors
/// Simulation errors; [`crate::Error::Io`] if the cache cannot be written.
pub fn simulation(out: &Path, cfg: &SimConfig, obs: &dyn Observe) -> Result<(Checkpoint, bool)> {
    run(out, cfg, obs, (cfg.steps / 10).max(1000), &mut || Ok(()))
}

/// [`simulation`] with `hook` called after every saved chunk, a hundredth of the run (at least
/// 1000 steps, at most about 10 s of it), so that it is asked often: an error from it (e.g.
/// [`crate::Error::Interrupted`]) stops the run with the chunk already in the cache. Chunks do
/// not change the result (a resumed run continues bit for bit).
///
/// # Errors
/// As [`simulation`], and whatever `hook` returns.
pub fn simulation_hooked(
    out: &Path,
    cfg: &SimConfig,
    obs: &dyn Observe,
    hook: &mut dyn FnMut() -> Result<()>,
) -> Result<(Checkpoint, bool)> {
    // At most about 10 s of the run per chunk (the validity map's cost model, two cores), so
    // the hook is asked often whatever the length.
    let ten_seconds =
        10.0 * 2.0 * crate::validity::steps_per_second(cfg.n) / cfg.runs.max(1) as f64;
    run(
        out,
        cfg,
        obs,
        (cfg.steps / 100).min(ten_seconds as u64).max(1000),
        hook,
    )
}

/// The cached checkpoint of `cfg`, or its simulation saved every `every` steps.
fn run(
    out: &Path,
    cfg: &SimConfig,
    obs: &dyn Observe,
    every: u64,
    hook: &mut dyn FnMut() -> Result<()>,
) -> Result<(Checkpoint, bool)> {
    let path = path(out, cfg);
    let resume = match read(&path, cfg, obs) {
        Some(ck) if ck.runs.iter().all(|r| r.step == cfg.steps) => return Ok((ck, true)),
        partial => partial,
    };
    let mut saver = |ck: &Checkpoint| {
        write_file(&path, &serde_json::to_string(ck).unwrap_or_default())?;
        hook()
    };
    let (ck, _) = simulate(cfg, resume, every, obs, &mut saver)?;
    Ok((ck, false))
}
