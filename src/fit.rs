//! The least-squares fit of the paper's S_n form (`eq:S_n`) with A, B free: shared by the
//! lattice comparison along rays, the simulator's statistics, the figures and the report.
//!
//! The fit minimises Σ w_i (ln S_fit − ln S_i)² with
//! S_fit = 1/(n² √(3π[A − ln(n/n_max)]) [1 + B n/n_max]), by argmin's Nelder–Mead from a given
//! start (the branch's (A, B), or "A alone", B = 0 beyond the fold).

use crate::error::{Error, Reached, Result};
use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use serde::Serialize;
use std::f64::consts::PI;

/// The paper's S_n form (`eq:S_n`), 1/(n² √(3π[A − ln(n/n_max)]) [1 + B n/n_max]), written as
/// 1/(2n²u) with u the two-point form of [`crate::continuum::two_point_u`].
pub fn s_form(a: f64, b: f64, n: f64, n_max: f64) -> f64 {
    1.0 / (2.0 * n * n * crate::continuum::two_point_u(a, b, n / n_max))
}

/// (A, B) fitted on one ray.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Fit {
    /// A.
    #[serde(rename = "A")]
    pub a: f64,
    /// B.
    #[serde(rename = "B")]
    pub b: f64,
    /// RMS of ln S_fit − ln S over the ray.
    pub rms: f64,
    /// The standard error of A between independent runs (jackknife, simulations only).
    #[serde(rename = "A_err", skip_serializing_if = "Option::is_none")]
    pub a_err: Option<f64>,
    /// The standard error of B between independent runs (jackknife, simulations only).
    #[serde(rename = "B_err", skip_serializing_if = "Option::is_none")]
    pub b_err: Option<f64>,
    /// Degrees of freedom of `A_err`, `B_err` (runs − 1).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dof: Option<usize>,
}

struct FitProblem<'a> {
    x: &'a [f64],
    ln_s: &'a [f64],
    ln_n2: &'a [f64],
    w: &'a [f64],
}

impl CostFunction for FitProblem<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, p: &Vec<f64>) -> std::result::Result<f64, argmin::core::Error> {
        let (a, b) = (p[0], p[1]);
        let mut c = 0.0;
        for i in 0..self.x.len() {
            let arg = 3.0 * PI * (a - self.x[i].ln());
            let lin = 1.0 + b * self.x[i];
            if arg <= 0.0 || lin <= 0.0 {
                return Ok(1e30);
            }
            let fit = -self.ln_n2[i] - 0.5 * arg.ln() - lin.ln();
            c += self.w[i] * (fit - self.ln_s[i]).powi(2);
        }
        Ok(c)
    }
}

/// Fit `eq:S_n` with A, B free to the points (n, S) with cut-off `n_max`, starting at (a0, b0).
///
/// # Errors
/// [`Error::NotConverged`] if argmin fails (fewer than 3 points, say).
pub fn fit_s_form(n: &[f64], s: &[f64], n_max: f64, a0: f64, b0: f64) -> Result<Fit> {
    fit_s_form_weighted(n, s, None, n_max, a0, b0)
}

/// [`fit_s_form`] with error bars: least squares on ln S weighted by (S/σ)², the inverse
/// variance of ln S.
///
/// # Errors
/// As [`fit_s_form`].
pub fn fit_s_form_weighted(
    n: &[f64],
    s: &[f64],
    err: Option<&[f64]>,
    n_max: f64,
    a0: f64,
    b0: f64,
) -> Result<Fit> {
    let w: Vec<f64> = match err {
        Some(e) => {
            let raw: Vec<f64> = s
                .iter()
                .zip(e)
                .map(|(v, e)| (v / e.max(1e-300)).powi(2))
                .collect();
            let mean = raw.iter().sum::<f64>() / raw.len() as f64;
            raw.iter().map(|r| r / mean).collect()
        }
        None => vec![1.0; n.len()],
    };
    fit_s_form_with_weights(n, s, &w, n_max, a0, b0)
}

/// [`fit_s_form`] with given weights w_i of (ln S_fit − ln S_i)².
///
/// # Errors
/// As [`fit_s_form`].
pub fn fit_s_form_with_weights(
    n: &[f64],
    s: &[f64],
    w: &[f64],
    n_max: f64,
    a0: f64,
    b0: f64,
) -> Result<Fit> {
    if n.len() < 3 {
        return Err(Error::not_converged(
            "S_n fit",
            Reached::TooFewPoints { points: n.len() },
        ));
    }
    let x: Vec<f64> = n.iter().map(|v| v / n_max).collect();
    let ln_s: Vec<f64> = s.iter().map(|v| v.ln()).collect();
    let ln_n2: Vec<f64> = n.iter().map(|v| 2.0 * v.ln()).collect();
    let prob = FitProblem {
        x: &x,
        ln_s: &ln_s,
        ln_n2: &ln_n2,
        w,
    };
    let simplex = vec![vec![a0, b0], vec![a0 + 0.05, b0], vec![a0, b0 + 0.05]];
    let err = |e: argmin::core::Error| {
        Error::not_converged(
            "S_n fit (Nelder-Mead)",
            Reached::Optimizer {
                message: e.to_string(),
            },
        )
    };
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(1e-15)
        .map_err(err)?;
    let res = Executor::new(prob, solver)
        .configure(|st| st.max_iters(5000))
        .run()
        .map_err(err)?;
    let best = res
        .state()
        .get_best_param()
        .cloned()
        .unwrap_or(vec![a0, b0]);
    let cost = res.state().get_best_cost();
    Ok(Fit {
        a: best[0],
        b: best[1],
        rms: (cost / w.iter().sum::<f64>()).sqrt(),
        a_err: None,
        b_err: None,
        dof: None,
    })
}
