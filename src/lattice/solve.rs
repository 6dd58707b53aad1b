//! Iterations for `eq:disc integ equ`: the robust geometric-mean sweep Γ ← √(Γ·T(Γ)) and
//! Anderson acceleration of the same map in x = ln Γ. Plain Γ ← T(Γ) oscillates (a large Γ_l
//! makes its F_l, hence T, small), the geometric mean halves that overshoot in log space.

use super::{LatticeProblem, Operator};
use crate::error::{Error, Param, Range, Reached, Result};
use crate::observe::{Observe, Quiet};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use std::time::Instant;

/// Which iteration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Iteration {
    /// Γ ← √(Γ·T(Γ)).
    Baseline,
    /// Anderson(m) on x ↦ ½(x + ln T(eˣ)).
    Anderson,
}

/// Stopping rule and method.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LatticeParams {
    /// Stop when max_n |T(Γ)_n/Γ_n − 1| ≤ tol, or ≤ the operator's rounding estimate
    /// ([`Operator::rounding`]) if `to_rounding` and that is larger.
    pub tol: f64,
    /// Whether `tol` gives way to the operator's rounding where that is larger: the default
    /// (so that a default solve succeeds wherever rounding allows, e.g. white noise at g = 0,
    /// where Γ ~ |n|³ and the transforms' rounding, multiplied by |n|⁴, reaches ~1e-12 from
    /// N ≈ 32 on); `false` holds the iteration to `tol` exactly (an asked tolerance), and one
    /// below rounding then fails, saying what was reached.
    pub to_rounding: bool,
    /// Sweep cap.
    pub max_sweeps: usize,
    /// Method.
    pub iteration: Iteration,
    /// Anderson depth m.
    pub depth: usize,
}

impl Default for LatticeParams {
    /// tol 1e-12 (or the operator's rounding, if larger), 2000 sweeps, Anderson with m = 6.
    fn default() -> Self {
        LatticeParams {
            tol: 1e-12,
            to_rounding: true,
            max_sweeps: 2000,
            iteration: Iteration::Anderson,
            depth: 6,
        }
    }
}

impl LatticeParams {
    /// Check 0 < tol < 1.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `tol`.
    pub fn validate(&self) -> Result<()> {
        if !(self.tol.is_finite() && self.tol > 0.0 && self.tol < 1.0) {
            return Err(Error::bad(
                Param::Tol,
                self.tol,
                Range::Open { lo: 0.0, hi: 1.0 },
            ));
        }
        Ok(())
    }
}

/// A converged lattice solution.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LatticeSolution {
    /// Γ on the (2N+1)² grid as `gamma[N+nx][N+ny]` flattened, 0 off the mode set.
    pub gamma: Vec<f64>,
    /// Operator applications.
    pub sweeps: usize,
    /// Final max_n |T(Γ)_n/Γ_n − 1|.
    pub residual: f64,
    /// The residual the iteration stopped at or below: the asked tolerance, or the operator's
    /// rounding estimate where that was larger (and allowed, [`LatticeParams::to_rounding`]).
    pub target: f64,
    /// Residual after each sweep.
    pub history: Vec<f64>,
    /// Wall-clock time, operator construction included.
    pub seconds: f64,
    /// The closure solved.
    pub closure: super::Closure,
    /// Sweeps of the first-order solve the screened closure started from (0 for the first
    /// order itself).
    pub start_sweeps: usize,
}

/// The name errors give the iteration.
pub const METHOD: &str = "lattice iteration";

/// Solve from the continuum starting guess with operator `op`.
///
/// # Errors
/// [`Error::NotConverged`] when the residual stops improving above `tol` (a tolerance below
/// rounding) or the sweep cap is hit, with the residual reached.
pub fn solve<O: Operator>(
    problem: &LatticeProblem,
    op: &mut O,
    params: LatticeParams,
    start: Instant,
) -> Result<LatticeSolution> {
    solve_observed(problem, op, params, start, &Quiet)
}

/// The largest rounding estimate a default solve stops at. Healthy solves reach at most ~1e-10
/// (white screened N = 256: 1.1e-10); estimates of 1e-4 were seen where Γ collapses (white noise,
/// g = 0, d_c = 6), and a solution accepted there is meaningless.
const ROUNDING_LIMIT: f64 = 1e-8;

/// Sweeps without halving the best residual after which the iteration gives up: rounding has
/// won (Anderson's residual wanders within a factor ~2 once it has reached ~1e-15).
const STALL_WINDOW: usize = 40;

/// [`solve`], reporting each sweep's residual to `obs` ([`Observe::sweep`]).
///
/// # Errors
/// As [`solve`].
pub fn solve_observed<O: Operator>(
    problem: &LatticeProblem,
    op: &mut O,
    params: LatticeParams,
    start: Instant,
    obs: &dyn Observe,
) -> Result<LatticeSolution> {
    solve_from(problem, op, params, &problem.continuum_gamma(), start, obs)
}

/// [`solve_observed`] from the guess `guess` (Γ on the (2N+1)² grid, positive on the modes).
///
/// # Errors
/// As [`solve`], naming the operator's closure's iteration ([`METHOD`] or
/// [`super::screened::METHOD`]).
pub fn solve_from<O: Operator>(
    problem: &LatticeProblem,
    op: &mut O,
    params: LatticeParams,
    guess: &[f64],
    start: Instant,
    obs: &dyn Observe,
) -> Result<LatticeSolution> {
    params.validate()?;
    let closure = op.closure();
    let method = match closure {
        super::Closure::First => METHOD,
        super::Closure::Screened => super::screened::METHOD,
    };
    let ms = &problem.modes;
    let modes = ms.modes();
    let idx: Vec<usize> = modes.iter().map(|&(x, y)| ms.index(x, y)).collect();
    let mut gamma = guess.to_vec();
    let mut t = vec![0.0; gamma.len()];
    let k = idx.len();
    // x = ln Γ on the modes; G(x) = ½(x + ln T(eˣ)).
    let mut x: Vec<f64> = idx.iter().map(|&i| gamma[i].ln()).collect();
    let mut history = Vec::new();
    let mut anderson = Anderson::new(params.depth);
    let mut best = f64::INFINITY;
    let mut best_at = 0;
    for sweep in 1..=params.max_sweeps {
        if obs.interrupted() {
            return Err(Error::Interrupted);
        }
        for (j, &i) in idx.iter().enumerate() {
            gamma[i] = x[j].exp();
        }
        op.apply(&gamma, &mut t);
        let mut res: f64 = 0.0;
        let mut gx = DVector::zeros(k);
        for (j, &i) in idx.iter().enumerate() {
            // NaN must win the max: f64::max drops it, and an all-NaN Γ had residual 0.
            let r = (t[i] / gamma[i] - 1.0).abs();
            res = if r.is_nan() || res.is_nan() {
                f64::NAN
            } else {
                res.max(r)
            };
            gx[j] = 0.5 * (x[j] + t[i].ln());
        }
        history.push(res);
        obs.sweep(sweep, res);
        if !res.is_finite() {
            return Err(Error::not_converged(method, Reached::NonFinite { sweep }));
        }
        let rounding = if params.to_rounding {
            op.rounding()
        } else {
            0.0
        };
        let target = params.tol.max(rounding);
        if res <= target {
            // Only a rounding floor above the limit means collapse; an asked tolerance above
            // it is the user's to choose.
            if rounding > params.tol && rounding > ROUNDING_LIMIT {
                return Err(Error::not_converged(
                    method,
                    Reached::RoundingFloor {
                        rounding,
                        limit: ROUNDING_LIMIT,
                        sweep,
                    },
                ));
            }
            return Ok(LatticeSolution {
                gamma,
                sweeps: sweep,
                residual: res,
                target,
                history,
                seconds: start.elapsed().as_secs_f64(),
                closure,
                start_sweeps: 0,
            });
        }
        if res < 0.5 * best {
            best = res;
            best_at = sweep;
        } else if sweep - best_at > STALL_WINDOW {
            return Err(Error::not_converged(
                method,
                Reached::Stalled {
                    value: res,
                    sweeps: sweep,
                    best,
                    window: STALL_WINDOW,
                    tol: params.tol,
                    min_tol: (best * 10.0).max(1e-15),
                },
            ));
        }
        let xv = DVector::from_vec(x.clone());
        let f = &gx - &xv;
        let next = match params.iteration {
            Iteration::Baseline => gx.clone(),
            Iteration::Anderson => anderson.next(&f, &gx),
        };
        x = next.iter().copied().collect();
    }
    Err(Error::not_converged(
        method,
        Reached::Residual {
            value: history.last().copied().unwrap_or(f64::NAN),
            sweeps: params.max_sweeps,
        },
    ))
}

/// Anderson(m) mixing of the fixed-point map x ↦ G(x): the history of differences ΔF of the
/// residuals f = G(x) − x and ΔG of the images, at most `depth` deep.
struct Anderson {
    depth: usize,
    dfs: Vec<DVector<f64>>,
    dgs: Vec<DVector<f64>>,
    prev: Option<(DVector<f64>, DVector<f64>)>,
}

impl Anderson {
    fn new(depth: usize) -> Self {
        Anderson {
            depth,
            dfs: Vec::new(),
            dgs: Vec::new(),
            prev: None,
        }
    }

    /// The next iterate from the residual `f` and the image `gx` of the current one:
    /// gx − ΔG γ with γ = argmin ‖f − ΔF γ‖ (plain gx while the history is empty, and after a
    /// failed factorisation, which also clears the history).
    fn next(&mut self, f: &DVector<f64>, gx: &DVector<f64>) -> DVector<f64> {
        if let Some((pf, pg)) = &self.prev {
            self.dfs.push(f - pf);
            self.dgs.push(gx - pg);
            if self.dfs.len() > self.depth {
                self.dfs.remove(0);
                self.dgs.remove(0);
            }
        }
        self.prev = Some((f.clone(), gx.clone()));
        if self.dfs.is_empty() {
            return gx.clone();
        }
        let m = self.dfs.len();
        let df = DMatrix::from_columns(&self.dfs);
        // min ‖f − ΔF γ‖ by the normal equations with a tiny Tikhonov term.
        let mut a = df.transpose() * &df;
        let scale = (0..m).map(|i| a[(i, i)]).fold(0.0, f64::max);
        for i in 0..m {
            a[(i, i)] += 1e-14 * scale;
        }
        let rhs = df.transpose() * f;
        match a.cholesky() {
            Some(ch) => {
                let gam = ch.solve(&rhs);
                let dg = DMatrix::from_columns(&self.dgs);
                gx - dg * gam
            }
            None => {
                self.dfs.clear();
                self.dgs.clear();
                gx.clone()
            }
        }
    }
}
