//! Simulations against the first-order SCE of the same mode set: the mean of S/S_sce − 1 over
//! the ray points with its standard error, the fitted S_n form as curves, and the theory's
//! A(g), B(g) over the simulated range. The simulation figures and the report read these.

use crate::fit::s_form;
use crate::modes::ModeSet;
use crate::theory::Theory;
use serde::Serialize;

/// The result of one simulation (its statistics and fits), at the path the figures read it from.
pub use super::simulation::SimResult;

/// One simulation against the SCE prediction |n|²/(2Γ_n).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SimVsSce {
    /// Coupling.
    pub g: f64,
    /// Mean of S/S_sce − 1 over every mode with |n| ≥ 2 ([`SimResult::excess_all`]).
    pub mean_rel_dev: f64,
    /// Its standard error between runs (not from the ray points' error bars taken as
    /// independent, which they are not).
    pub std_err: f64,
    /// Degrees of freedom of `std_err`.
    pub dof: usize,
}

impl SimVsSce {
    /// Compare one simulation with its S_sce (NaN where it has no mode with |n| ≥ 2).
    pub fn of(r: &SimResult) -> Self {
        SimVsSce {
            g: r.config.g,
            mean_rel_dev: r.excess_all.unwrap_or(f64::NAN),
            std_err: r.excess_all_err.unwrap_or(f64::NAN),
            dof: r.dof,
        }
    }
}

/// Per ray of one simulation, the fitted S_n form as a curve (`None` without a fit).
pub type RayFits = Vec<Option<crate::analysis::Curve>>;

/// `eq:S_n` with each ray's fitted (A, B) at the ray's |n|, one entry per ray (`None` without a
/// fit): the dashed lines of the structure figure.
pub fn fit_curves(r: &SimResult) -> RayFits {
    let nm = ModeSet {
        kind: r.config.modes,
        n: r.config.n,
    }
    .n_max();
    r.angles
        .iter()
        .map(|ray| {
            ray.fit.map(|f| {
                ray.n
                    .iter()
                    .map(|&m| (m, s_form(f.a, f.b, m, nm)))
                    .collect()
            })
        })
        .collect()
}

/// The largest simulated g (at least 0.1; 1 with no results): the right end of the A, B panels.
pub fn g_max(results: &[SimResult]) -> f64 {
    let mut gs: Vec<f64> = results.iter().map(|r| r.config.g).collect();
    gs.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    gs.last().copied().unwrap_or(1.0).max(0.1)
}

/// The theory's A(g), B(g) as (g, A, B) on 101 points from 0 to the panels' right end (or the
/// fold).
pub fn ab_theory_curve(results: &[SimResult], theory: &Theory) -> Vec<(f64, f64, f64)> {
    theory.ab_curve(g_max(results), 100)
}
