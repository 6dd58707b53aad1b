//! A finished Langevin ensemble read against the theory: S_n on the paper's rays with error
//! bars, the first-order SCE |n|²/(2Γ_n) of the same mode set beside it, `eq:S_n` fitted per
//! ray, the stationarity check, and the time correlations when they were measured.

use super::dynamics::{correlations_with, Correlations};
use super::jackknife::{jackknife_many, t_p_value};
use super::validity::{bands, with_screened, Band, Prediction};
use crate::error::Result;
use crate::fit::{fit_s_form, Fit};
use crate::langevin::stats::{moments_of, orbit_positions, stationarity, units, UnitKind, Units};
use crate::langevin::{Checkpoint, SimConfig};
use serde::ser::SerializeStruct;
use serde::{Serialize, Serializer};

/// One ray of a simulation result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimRay {
    /// Angle, degrees.
    pub degrees: f64,
    /// |n| of each point.
    pub n: Vec<f64>,
    /// Measured S_n.
    #[serde(rename = "S")]
    pub s: Vec<f64>,
    /// Its standard error.
    #[serde(rename = "S_err")]
    pub s_err: Vec<f64>,
    /// The SCE prediction |n|²/(2Γ_n) of the same mode set (1/(2g|n|²) in the linear model).
    #[serde(rename = "S_sce")]
    pub s_sce: Vec<f64>,
    /// The screened closure's prediction |n|²/(2Γ_n) (THEORY.md §9), when it was solved
    /// (see [`SimResult::screened_error`]).
    #[serde(rename = "S_screened", skip_serializing_if = "Option::is_none")]
    pub s_screened: Option<Vec<f64>>,
    /// `eq:S_n` fitted with A, B free (least squares on ln S, unweighted), with `A_err`,
    /// `B_err` from the jackknife over runs (None below 3 points, and for white noise, whose S
    /// is not of that form: then absent from the JSON).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fit: Option<Fit>,
}

/// What `fvk-sce simulate` reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SimResult {
    /// The configuration simulated. In the JSON (and Python's dict) as its fields g, n, modes,
    /// dt, steps, burn_in, runs, seed, integrator, linear, noise and precision at the top level,
    /// noise and precision always (the private `config_keys`).
    #[serde(flatten, serialize_with = "config_keys")]
    pub config: SimConfig,
    /// Steps per second summed over the runs in flight (this invocation only).
    pub steps_per_second: f64,
    /// S_n as `S[N+nx][N+ny]` (0 off the mode set), averaged over the mode's symmetry orbit
    /// ([`crate::langevin::Moments::s`]).
    #[serde(rename = "S")]
    pub s: Vec<Vec<f64>>,
    /// Standard errors between runs, same layout.
    #[serde(rename = "S_err")]
    pub s_err: Vec<Vec<f64>>,
    /// Degrees of freedom of every error bar of this result (units − 1).
    pub dof: usize,
    /// What the independent units are: "runs", or the 10 "batches" of a single run.
    pub error_units: UnitKind,
    /// Each mode's own mean |ξ_n|², not orbit-averaged (to check the symmetry), same layout.
    #[serde(rename = "S_mode")]
    pub s_mode: Vec<Vec<f64>>,
    /// Its standard errors.
    #[serde(rename = "S_mode_err")]
    pub s_mode_err: Vec<Vec<f64>>,
    /// The paper's rays.
    pub angles: Vec<SimRay>,
    /// S/S_SCE − 1 against the first-order SCE by bands of |n| (the validity map's bands),
    /// errors between runs.
    pub bands: Vec<Band>,
    /// The same over every mode with |n| ≥ 2.
    pub excess_all: Option<f64>,
    /// Its standard error between runs.
    pub excess_all_err: Option<f64>,
    /// S/S_screened − 1 over every mode with |n| ≥ 2 against the screened closure (THEORY.md
    /// §9), the same rule; `None` in the linear model or when the screened solve failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub excess_all_screened: Option<f64>,
    /// Its standard error between runs.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub excess_all_screened_err: Option<f64>,
    /// Why the screened fields are absent: the screened solve's failure (what it reached), or
    /// the linear model (whose prediction is exact and needs no closure).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub screened_error: Option<String>,
    /// Stationarity check (THEORY.md §1): the mode-averaged relative change of S from the first
    /// to the second half of the accumulation, in standard errors between runs (a t-statistic
    /// with runs − 1 degrees of freedom); `None` with one run. Above ~4 the burn-in was probably
    /// too short.
    pub stationarity_z: Option<f64>,
    /// Its degrees of freedom (runs − 1).
    pub stationarity_dof: Option<usize>,
    /// The two-sided p-value of `stationarity_z` under Student's t with that dof.
    pub stationarity_p: Option<f64>,
    /// The time correlations of the ray modes, when the run measured them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub correlations: Option<Correlations>,
}

impl SimResult {
    /// Statistics, rays, SCE prediction and fits of a finished run; solves the lattice SCE and
    /// the (A, B) branch itself (see [`SimResult::from_parts`] to pass them in).
    ///
    /// # Errors
    /// Lattice or fit errors.
    pub fn from_checkpoint(ck: &Checkpoint, steps_per_second: f64) -> Result<Self> {
        Self::with_theory(ck, steps_per_second, &crate::theory::Theory::new()?)
    }

    /// As [`SimResult::from_checkpoint`] with the command's [`crate::theory::Theory`]: solves
    /// only the lattice SCE of the run's mode set.
    ///
    /// # Errors
    /// Lattice or fit errors.
    pub fn with_theory(
        ck: &Checkpoint,
        steps_per_second: f64,
        theory: &crate::theory::Theory,
    ) -> Result<Self> {
        let cfg = &ck.config;
        let sce = crate::lattice::sce_gamma(&cfg.model()?)?;
        Self::from_parts(ck, steps_per_second, &sce, theory.fit_start(cfg.g))
    }

    /// As [`SimResult::from_checkpoint`], with the lattice SCE Γ of the run's mode set (`sce`,
    /// on [`crate::modes::ModeSet::index`]) and the fits' starting (A, B) given.
    ///
    /// # Errors
    /// Fit errors.
    pub fn from_parts(
        ck: &Checkpoint,
        steps_per_second: f64,
        sce: &[f64],
        (a0, b0): (f64, f64),
    ) -> Result<Self> {
        let cfg = &ck.config;
        let model = cfg.model()?;
        let (screened, screened_error) = screened_gamma(&model, cfg.linear);
        let ms = &model.modes;
        let u = units(ck)?;
        let m = moments_of(&u);
        let side = ms.side();
        let nn = cfg.n as i64;
        let grid = |values: &[f64]| {
            let mut out = vec![vec![0.0; side]; side];
            for (j, &(x, y)) in m.modes.iter().enumerate() {
                for (u, v) in [(x, y), (-x, -y)] {
                    out[(u + nn) as usize][(v + nn) as usize] = values[j];
                }
            }
            out
        };
        let (s, e) = (grid(&m.s), grid(&m.s_err));
        let (s_mode, s_mode_err) = (grid(&m.s_mode), grid(&m.s_mode_err));
        // In the linear model the prediction is the exact OU one, w(n)/(2g|n|⁴).
        let pred = if cfg.linear {
            Prediction::linear(&model, &u.modes)
        } else {
            Prediction::from_gamma(&model, &u.modes, sce)
        };
        let pred_screened = screened
            .as_ref()
            .map(|gs| Prediction::from_gamma(&model, &u.modes, gs));
        let position: std::collections::HashMap<(i64, i64), usize> =
            u.modes.iter().enumerate().map(|(j, &k)| (k, j)).collect();
        let orbits = orbit_positions(&u.modes);
        let mut angles = Vec::new();
        for deg in crate::lattice::PAPER_ANGLES {
            let pts = ms.ray(deg);
            let mut ray = SimRay {
                degrees: deg,
                n: vec![],
                s: vec![],
                s_err: vec![],
                s_sce: vec![],
                s_screened: pred_screened.as_ref().map(|_| vec![]),
                fit: None,
            };
            // The orbit of each ray point, as positions in the units' modes.
            let mut members: Vec<&[usize]> = Vec::new();
            for (x, y) in pts {
                let canon = if y > 0 || (y == 0 && x > 0) {
                    (x, y)
                } else {
                    (-x, -y)
                };
                let j = position[&canon];
                members.push(&orbits[j]);
                ray.n.push(((x * x + y * y) as f64).sqrt());
                ray.s.push(m.s[j]);
                ray.s_err.push(m.s_err[j]);
                ray.s_sce.push(pred.s[j]);
                if let (Some(v), Some(p)) = (ray.s_screened.as_mut(), &pred_screened) {
                    v.push(p.s[j]);
                }
            }
            // eq:S_n is the conserved noise's form; a white run's rays are not fitted.
            if ray.s.iter().all(|v| *v > 0.0) && ray.n.len() >= 3 && ck.config.noise.is_conserved()
            {
                ray.fit = Some(ray_fit(&u, &members, &ray, ms.n_max(), (a0, b0))?);
            }
            angles.push(ray);
        }
        let (mut bands, all) = bands(&u, &pred, ms);
        let all_screened = pred_screened
            .as_ref()
            .and_then(|p| with_screened(&mut bands, &u, p, ms));
        let stationarity_z = stationarity(ck);
        let stationarity_dof = stationarity_z.map(|_| ck.runs.len() - 1);
        let correlations = match cfg.corr_lags {
            Some(_) => Some(correlations_with(ck, sce, screened.as_deref())?),
            None => None,
        };
        Ok(SimResult {
            config: cfg.clone(),
            steps_per_second,
            s,
            s_err: e,
            dof: u.dof(),
            error_units: u.kind,
            s_mode,
            s_mode_err,
            angles,
            bands,
            excess_all: all.map(|a| a.value),
            excess_all_err: all.map(|a| a.err),
            excess_all_screened: all_screened.map(|a| a.value),
            excess_all_screened_err: all_screened.map(|a| a.err),
            screened_error,
            stationarity_z,
            stationarity_dof,
            stationarity_p: stationarity_z
                .zip(stationarity_dof)
                .map(|(z, d)| t_p_value(z, d)),
            correlations,
        })
    }
}

/// The result's view of its configuration: the keys a result has always had, in their order
/// (first_run, sce_start and corr_lags are the checkpoint's business, not the result's; noise
/// and precision are written even at their defaults).
fn config_keys<S: Serializer>(c: &SimConfig, s: S) -> std::result::Result<S::Ok, S::Error> {
    let mut st = s.serialize_struct("SimConfig", 12)?;
    st.serialize_field("g", &c.g)?;
    st.serialize_field("n", &c.n)?;
    st.serialize_field("modes", &c.modes)?;
    st.serialize_field("dt", &c.dt)?;
    st.serialize_field("steps", &c.steps)?;
    st.serialize_field("burn_in", &c.burn_in)?;
    st.serialize_field("runs", &c.runs)?;
    st.serialize_field("seed", &c.seed)?;
    st.serialize_field("integrator", &c.integrator)?;
    st.serialize_field("linear", &c.linear)?;
    st.serialize_field("noise", &c.noise)?;
    st.serialize_field("precision", &c.precision)?;
    st.end()
}

/// The screened closure's Γ of `model` (solved once per result), or why there is none: the
/// linear model needs no closure, and a failed screened solve is reported, not fatal (the
/// first-order comparison stands on its own).
fn screened_gamma(model: &crate::model::Model, linear: bool) -> (Option<Vec<f64>>, Option<String>) {
    if linear {
        return (None, Some("linear model: the prediction is exact".into()));
    }
    match crate::lattice::sce_gamma_with(model, crate::lattice::Closure::Screened) {
        Ok(g) => (Some(g), None),
        Err(e) => (None, Some(format!("the screened SCE did not solve: {e}"))),
    }
}

/// `eq:S_n` fitted to a ray's S, unweighted on ln S, and the jackknife of A and B over the units:
/// each leave-one-out mean of the orbit-averaged S is refitted from the whole sample's (A, B).
/// `members[i]` are the positions in `u.modes` of ray point i's orbit.
///
/// Unweighted, because weights (S/σ)² from errors estimated on a few runs make the fitted
/// value depend on the noise of the weights: the form misfits S by several per cent, far more
/// than S's errors, so the weights move (A, B). Measured (tests/errors.rs, N = 4, 20 seeds of 6
/// runs): weighted fits scattered 5–12× their jackknife errors between seeds, unweighted ones
/// 0.8–1.2×.
fn ray_fit(
    u: &Units,
    members: &[&[usize]],
    ray: &SimRay,
    n_max: f64,
    (a0, b0): (f64, f64),
) -> Result<Fit> {
    let mut fit = fit_s_form(&ray.n, &ray.s, n_max, a0, b0)?;
    let (a, b) = (fit.a, fit.b);
    let ray_s = |m: &[f64]| -> Vec<f64> {
        members
            .iter()
            .map(|o| o.iter().map(|&j| m[j]).sum::<f64>() / o.len() as f64)
            .collect()
    };
    let est = jackknife_many(&u.values, 2, |m| {
        match fit_s_form(&ray.n, &ray_s(m), n_max, a, b) {
            Ok(f) => vec![Some(f.a), Some(f.b)],
            Err(_) => vec![None, None],
        }
    });
    fit.a_err = est[0].map(|e| e.err);
    fit.b_err = est[1].map(|e| e.err);
    fit.dof = est[0].map(|e| e.dof);
    Ok(fit)
}
