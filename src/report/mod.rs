//! The report: every figure of the paper and ours, each a *scene* ([`scenes::Scene`]) that
//! computes only what it needs, written into one directory with the tables behind it,
//! `summary.json`, `report.md` ([`markdown`]) and `index.html`, the same page rendered
//! self-contained by [`crate::output::html`]. Simulations, the only expensive inputs, are
//! cached under `DIR/cache/` ([`cache`]) by a key made of their whole configuration and the
//! crate version, so re-rendering never reruns them. A scene that fails is reported and the
//! others are still written. The report times each scene; the statistics it quotes come from
//! [`crate::analysis`].

pub mod cache;
mod keep;
pub mod markdown;
pub mod scenes;

use crate::error::{Error, Result};
use crate::langevin::sim::Observe;
use crate::output::{to_json, write_file};
use crate::theory::Theory;
use serde::Serialize;
use serde_json::json;
use std::path::PathBuf;
use std::time::Instant;

pub use scenes::simulation::simulation_configs;

/// The g grid from `from` to `to` in steps of `step`, each point computed as from + i·step (no
/// accumulated rounding); `to` is included when it lies on the grid to within 1e-9 steps.
pub fn grid(from: f64, to: f64, step: f64) -> Vec<f64> {
    let n = ((to - from) / step + 1e-9).floor() as usize;
    (0..=n).map(|i| from + i as f64 * step).collect()
}

/// The scenes, in report order.
pub const SCENES: [&str; 13] = [
    "ab",
    "structure-theory",
    "ode",
    "continuum-error",
    "screened-continuum",
    "lattice",
    "lattice-ab",
    "simulation",
    "dynamics",
    "screened",
    "validity",
    "work-precision",
    "thermal",
];

/// What to render.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportOptions {
    /// Output directory.
    pub out: PathBuf,
    /// Scenes to render (all when `None`).
    pub only: Option<Vec<String>>,
    /// Small simulations (≤ 2 minutes in all).
    pub quick: bool,
}

impl ReportOptions {
    /// Check the scene names.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `only` and listing the valid scenes.
    pub fn validate(&self) -> Result<()> {
        check_out_dir(&self.out)?;
        if let Some(list) = &self.only {
            for name in list {
                if !SCENES.contains(&name.as_str()) {
                    return Err(Error::bad(
                        crate::error::Param::Only,
                        name,
                        crate::error::Range::OneOf(&SCENES),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Whether the scene `name` is to be rendered.
    pub fn wants(&self, name: &str) -> bool {
        self.only
            .as_ref()
            .is_none_or(|only| only.iter().any(|o| o == name))
    }

    /// Simulation steps (summed over runs) the report still has to run, given the cache: the
    /// total of a progress bar over the `simulation`, `dynamics` and `validity` scenes.
    pub fn planned_steps(&self) -> u64 {
        // The dynamics, screened and validity scenes read the simulation scene's runs: the same steps,
        // run once; validity adds its small cells.
        let mut steps = 0;
        if self.wants("simulation")
            || self.wants("dynamics")
            || self.wants("screened")
            || self.wants("validity")
        {
            steps += simulation_configs(self.quick)
                .iter()
                .map(|c| cache::remaining_steps(&self.out, c))
                .sum::<u64>();
        }
        if self.wants("validity") {
            if let Ok(plan) = crate::validity::Plan::new(&scenes::validity::small_grid(self.quick))
            {
                steps += plan
                    .cells
                    .iter()
                    .map(|(c, _)| cache::remaining_steps(&self.out, c))
                    .sum::<u64>();
            }
        }
        steps
    }
}

/// Check that `out` can be an output directory: it is one, or nothing is there yet.
///
/// # Errors
/// [`Error::Invalid`] naming `out` when it is an existing file.
pub fn check_out_dir(out: &std::path::Path) -> Result<()> {
    if out.exists() && !out.is_dir() {
        return Err(Error::bad(
            crate::error::Param::Out,
            out.display(),
            crate::error::Range::Directory,
        ));
    }
    Ok(())
}

/// One scene's outcome.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneOutcome {
    /// Scene name.
    pub name: String,
    /// Files written (relative to the output directory).
    pub files: Vec<String>,
    /// Wall time, seconds.
    pub seconds: f64,
    /// Whether its simulations came from the cache.
    pub cached: bool,
    /// The error, if the scene failed.
    pub error: Option<String>,
    /// The numbers that matter.
    pub numbers: serde_json::Value,
    /// What the scene shows, in at most three sentences (report.md, index.html).
    #[serde(skip)]
    pub text: String,
    /// Its numbers as captioned tables (report.md, index.html).
    #[serde(skip)]
    pub tables: Vec<scenes::SceneTable>,
}

/// What the report wrote.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReportSummary {
    /// Output directory.
    pub out: String,
    /// Quick mode.
    pub quick: bool,
    /// Every scene run.
    pub scenes: Vec<SceneOutcome>,
}

/// Render the report: build the theory once, run each wanted scene (timed), write
/// `summary.json`, `report.md` and `index.html`.
///
/// # Errors
/// [`Error::Invalid`] for unknown scene names; the theory's errors; [`Error::Io`] if the
/// summary, report.md or index.html cannot be written (or a figure the page shows read). Scene failures are recorded in the summary, not returned.
pub fn write_report(opts: &ReportOptions, obs: &dyn Observe) -> Result<ReportSummary> {
    opts.validate()?;
    // A partial run keeps the other scenes of the report already there (or refuses, now).
    let kept = keep::previous(opts)?;
    let theory = Theory::new()?;
    let ctx = scenes::Context {
        out: opts.out.as_path(),
        quick: opts.quick,
        theory: &theory,
        obs,
    };
    let mut outcomes = Vec::new();
    for scene in scenes::all() {
        let name = scene.name();
        if !opts.wants(name) {
            continue;
        }
        let t = Instant::now();
        let r = scene.run(&ctx);
        let seconds = t.elapsed().as_secs_f64();
        outcomes.push(match r {
            Ok(s) => SceneOutcome {
                name: name.into(),
                files: s.files,
                seconds,
                cached: s.cached,
                error: None,
                numbers: s.numbers,
                text: s.text,
                tables: s.tables,
            },
            Err(e) => SceneOutcome {
                name: name.into(),
                files: vec![],
                seconds,
                cached: false,
                error: Some(e.to_string()),
                numbers: json!({}),
                text: String::new(),
                tables: Vec::new(),
            },
        });
    }
    let ran: Vec<String> = outcomes.iter().map(|s| s.name.clone()).collect();
    let mut summary = ReportSummary {
        out: opts.out.display().to_string(),
        quick: opts.quick,
        scenes: keep::merged(outcomes, kept),
    };
    keep::record(&opts.out, opts.quick, &summary.scenes)?;
    write_file(&opts.out.join("summary.json"), &to_json(&summary))?;
    let md = markdown::report_md(&summary);
    write_file(&opts.out.join("report.md"), &md)?;
    write_file(
        &opts.out.join("index.html"),
        &crate::output::html::page("fvk-sce report", &md, &opts.out)?,
    )?;
    // The caller hears about the scenes this run rendered; the files hold the whole report.
    summary.scenes.retain(|s| ran.contains(&s.name));
    Ok(summary)
}
