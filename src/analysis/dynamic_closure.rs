//! A finished simulation against the three closures (THEORY.md §9, §11): its S_n by bands of |n|
//! against the first order, the screened and the dynamic closure (S_pred/S_sim − 1, the map's
//! convention, with between-run errors), and, where the run measured correlations, each ray
//! mode's C_n(t)/S_n beside the dynamic closure's, with the rates read off both the same way
//! (1/τ, the half-decay rate and the non-exponentiality of THEORY §7).

use super::simulation::SimResult;
use super::validity::{bands, with_closure, Band, Prediction};
use crate::error::Result;
use crate::langevin::stats::units;
use crate::langevin::Checkpoint;
use crate::lattice::dynamic::{self, DynamicSolution};
use crate::lattice::Closure;
use serde::Serialize;

/// One band in S_pred/S_sim − 1 for each closure, with its error.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BandMiss {
    /// Lower edge of |n|.
    pub n_lo: f64,
    /// Upper edge.
    pub n_hi: f64,
    /// First order: S_pred/S_sim − 1 and its error.
    pub first: (f64, f64),
    /// Screened closure (absent where it did not solve).
    pub screened: Option<(f64, f64)>,
    /// Dynamic closure (absent where it did not solve).
    pub dynamic: Option<(f64, f64)>,
}

/// S_pred/S_sim − 1 = 1/(1 + e) − 1 of an excess e = S_sim/S_pred − 1, its error propagated.
fn miss((e, err): (f64, f64)) -> (f64, f64) {
    (1.0 / (1.0 + e) - 1.0, err / ((1.0 + e) * (1.0 + e)))
}

/// One ray mode's decay, simulated and predicted.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModeDecay {
    /// The mode.
    pub n: [i64; 2],
    /// |n|.
    pub abs_n: f64,
    /// The ray's angle, degrees.
    pub angle: f64,
    /// Lags of the simulation (time units).
    pub lags: Vec<f64>,
    /// The simulated C_n(t)/S_n and its error between runs.
    pub c_sim: Vec<f64>,
    /// Its error (`None` with one run).
    pub c_sim_err: Option<Vec<f64>>,
    /// The dynamic closure's time nodes and C_n(t)/S_n.
    pub t_pred: Vec<f64>,
    /// C_n(t)/S_n predicted.
    pub c_pred: Vec<f64>,
    /// The screened closure's rate (its C_n is e^{−Γt}).
    pub gamma_screened: Option<f64>,
    /// 1/τ simulated (with error) and predicted.
    pub inv_tau_sim: Option<(f64, f64)>,
    /// 1/τ of the dynamic closure.
    pub inv_tau_pred: f64,
    /// ln 2/t½ simulated (with error) and predicted.
    pub half_sim: Option<(f64, f64)>,
    /// ln 2/t½ of the dynamic closure.
    pub half_pred: f64,
    /// The non-exponentiality simulated (with error) and predicted.
    pub nonexp_sim: Option<(f64, f64)>,
    /// The dynamic closure's.
    pub nonexp_pred: f64,
}

/// A run against the three closures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClosureComparison {
    /// Coupling.
    pub g: f64,
    /// Half-width.
    pub n: usize,
    /// Mode set.
    pub modes: crate::modes::ModeKind,
    /// Noise.
    pub noise: crate::model::Noise,
    /// Runs (the errors have runs − 1 dof).
    pub runs: usize,
    /// The bands.
    pub bands: Vec<BandMiss>,
    /// The ray modes' decay, when the run measured correlations.
    pub decay: Vec<ModeDecay>,
    /// Why the dynamic closure is missing, if it did not solve.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dynamic_error: Option<String>,
}

impl ClosureComparison {
    /// The run `ck` (read as `sim`) against the closures; the dynamic one solved here with
    /// its default grid.
    ///
    /// # Errors
    /// A checkpoint whose modes cannot be read.
    pub fn of(ck: &Checkpoint, sim: &SimResult) -> Result<Self> {
        let cfg = &ck.config;
        let model = cfg.model()?;
        let u = units(ck)?;
        let first = crate::lattice::sce_gamma(&model)?;
        let (mut b, _) = bands(
            &u,
            &Prediction::from_gamma(&model, &u.modes, &first),
            &model.modes,
        );
        if let Ok(gs) = crate::lattice::sce_gamma_with(&model, Closure::Screened) {
            let p = Prediction::from_gamma(&model, &u.modes, &gs);
            with_closure(&mut b, &u, &p, &model.modes, Closure::Screened);
        }
        let (dyn_sol, dynamic_error) = match dynamic::solve(
            &model,
            1.0,
            &dynamic::DynamicParams::default(),
            &crate::observe::Quiet,
        ) {
            Ok(d) => (Some(d), None),
            Err(e) => (
                None,
                Some(format!("the dynamic closure did not solve: {e}")),
            ),
        };
        if let Some(d) = &dyn_sol {
            let ms = &model.modes;
            let mut gamma = vec![0.0; ms.side() * ms.side()];
            for (i, &(x, y)) in d.modes.iter().enumerate() {
                gamma[ms.index(x, y)] = d.initial_rate[i];
            }
            let p = Prediction::from_gamma(&model, &u.modes, &gamma);
            with_closure(&mut b, &u, &p, &model.modes, Closure::Dynamic);
        }
        let decay = match (&sim.correlations, &dyn_sol) {
            (Some(c), Some(d)) => decays(c, d),
            _ => Vec::new(),
        };
        Ok(ClosureComparison {
            g: cfg.g,
            n: cfg.n,
            modes: cfg.modes,
            noise: cfg.noise,
            runs: cfg.runs,
            bands: b.iter().map(band_miss).collect(),
            decay,
            dynamic_error,
        })
    }

    /// max and rms of |S_pred/S_sim − 1| over the bands with |n| ≥ 2 for `closure` (`None`
    /// where it is missing).
    pub fn miss_over_bands(&self, closure: Closure) -> Option<(f64, f64)> {
        let v: Option<Vec<f64>> = self
            .bands
            .iter()
            .filter(|b| b.n_lo >= 2.0 - 1e-9)
            .map(|b| match closure {
                Closure::First => Some(b.first.0),
                Closure::Screened => b.screened.map(|x| x.0),
                Closure::Dynamic => b.dynamic.map(|x| x.0),
            })
            .collect();
        let v = v.filter(|v| !v.is_empty())?;
        let max = v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
        Some((max, rms))
    }
}

fn band_miss(b: &Band) -> BandMiss {
    BandMiss {
        n_lo: b.n_lo,
        n_hi: b.n_hi,
        first: miss((b.excess, b.excess_err)),
        screened: b.excess_of(Closure::Screened).map(miss),
        dynamic: b.excess_of(Closure::Dynamic).map(miss),
    }
}

/// The ray modes of `c` beside the dynamic closure `d`.
fn decays(c: &super::dynamics::Correlations, d: &DynamicSolution) -> Vec<ModeDecay> {
    c.modes
        .iter()
        .filter_map(|m| {
            let i = d.modes.iter().position(|&x| x == (m.n[0], m.n[1]))?;
            let s = m.c[0];
            let row = d.c_row(i);
            let inv_tau_sim = m.tau.map(|t| (1.0 / t, m.tau_err.unwrap_or(0.0) / (t * t)));
            Some(ModeDecay {
                n: m.n,
                abs_n: m.abs_n,
                angle: m.angle,
                lags: c.lags.clone(),
                c_sim: m.c.iter().map(|x| x / s).collect(),
                c_sim_err: m.c_err.as_ref().map(|e| e.iter().map(|x| x / s).collect()),
                t_pred: d.times.clone(),
                c_pred: row.iter().map(|x| x / row[0]).collect(),
                gamma_screened: m.gamma_screened,
                inv_tau_sim,
                inv_tau_pred: d.inv_tau[i],
                half_sim: m.gamma_half.map(|h| (h, m.gamma_half_err.unwrap_or(0.0))),
                half_pred: d.half_rate[i],
                nonexp_sim: m.nonexp.map(|x| (x, m.nonexp_err.unwrap_or(0.0))),
                nonexp_pred: d.non_exponentiality(i),
            })
        })
        .collect()
}
