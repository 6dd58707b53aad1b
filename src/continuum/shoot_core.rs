//! The machinery both shooting solvers share: one integration with ode_solvers' Dop853 in a
//! shifted, increasing variable (Sparse output), an x-only convergence test for roots' Brent,
//! the bracketing of the shooting parameter and the bracketed solve, each reporting how far it
//! got as [`Reached`] numbers.

use crate::error::{Error, Reached, Result};
use crate::observe::Observe;
use ode_solvers::{Dop853, OutputType, SVector, System};
use roots::Convergency;

/// The smallest tolerance the shooting solvers can honour in double precision: Dop853's error
/// control stops working near 1e-15, and the bracket on γ cannot shrink below a few ulps.
/// (Here, with the machinery that enforces it; `shooting` re-exports it.)
pub const MIN_TOL: f64 = 1e-14;

/// Step cap of one integration (ode_solvers' default is 100,000).
const MAX_STEPS: u32 = 1_000_000;

/// Result of one integration: where it stopped, the state there, RHS evaluations.
pub(super) struct Run<const N: usize> {
    pub(super) s: f64,
    pub(super) y: SVector<f64, N>,
    pub(super) evals: u64,
}

/// Integrate `sys` from s0 to s1 (0 ≤ s0 < s1) and return the last state (Sparse output).
///
/// Systems must be autonomous: ode_solvers 0.6.2's Dop853 tableau has c₁₂ = 0 where it should be
/// 1, so stage 12 sees x instead of x + h. For an autonomous system that is harmless; for a
/// non-autonomous one the method degrades to first order (measured here: error ∝ rtol^½ and
/// steps ∝ 1/rtol on `eq:ODE` in q). The independent variable is therefore carried as a state.
pub(super) fn run<const N: usize, S: System<f64, SVector<f64, N>>>(
    sys: S,
    s0: f64,
    s1: f64,
    y0: SVector<f64, N>,
    rtol: f64,
    method: &'static str,
) -> Result<Run<N>> {
    // Effectively pure relative control: Γ stays above ~1e-24 down to q_stop = 1e-6. (An atol
    // near 1e-300 overflows the initial-step estimate and ode_solvers then takes h = 0.)
    let atol = rtol * 1e-30;
    // Dop853's defaults (safety 0.9, β = 0, step factors in [0.333, 6], h chosen by the
    // solver), but with the stiffness test off: near q → 0 the term 3Γ′/q makes the downward
    // shot look stiff although an explicit method integrates it fine at the requested accuracy.
    let mut solver = Dop853::from_param(
        sys,
        s0,
        s1,
        s1 - s0,
        y0,
        rtol,
        atol,
        0.9,
        0.0,
        0.333,
        6.0,
        s1 - s0,
        0.0,
        MAX_STEPS,
        u32::MAX,
        OutputType::Sparse,
    );
    let stats = match solver.integrate() {
        Ok(st) => st,
        Err(ode_solvers::dop_shared::IntegrationError::StepSizeUnderflow { x }) => {
            // Only the downward shot meets this, at a movable singularity; the caller sees a
            // stop before s1 and reads it as one.
            let (xs, ys) = (solver.x_out(), solver.y_out());
            return Ok(Run {
                s: xs.last().copied().unwrap_or(x),
                y: ys.last().copied().unwrap_or(y0),
                evals: 0,
            });
        }
        Err(e) => {
            return Err(Error::not_converged(
                method,
                Reached::Integrator {
                    message: e.to_string(),
                },
            ))
        }
    };
    let (xs, ys) = (solver.x_out(), solver.y_out());
    Ok(Run {
        s: *xs.last().unwrap_or(&s0),
        y: *ys.last().unwrap_or(&y0),
        evals: stats.num_eval as u64,
    })
}

/// Brent's convergence on the bracket width only (roots' `SimpleConvergency` also tests |f|,
/// which for a small-scaled f "converges" anywhere).
pub(super) struct Width {
    tol: f64,
    max_iter: usize,
}

impl Convergency<f64> for Width {
    fn is_root_found(&mut self, y: f64) -> bool {
        // An exact root (±0) ends Brent early.
        y.classify() == std::num::FpCategory::Zero
    }
    fn is_converged(&mut self, x1: f64, x2: f64) -> bool {
        (x1 - x2).abs() <= self.tol * x1.abs().max(x2.abs()).max(1.0)
    }
    fn is_iteration_limit_reached(&mut self, iter: usize) -> bool {
        iter >= self.max_iter
    }
}

/// A shooting function with a memo (roots' Brent re-evaluates the bracket ends every
/// iteration) and a record of the tightest sign-change bracket seen.
pub(super) struct Shot<'o, F: FnMut(f64) -> Result<f64>> {
    pub(super) f: F,
    pub(super) method: &'static str,
    pub(super) obs: &'o dyn Observe,
    pub(super) memo: Vec<(f64, f64)>,
    pub(super) neg: f64,
    pub(super) pos: f64,
    pub(super) error: Option<Error>,
    pub(super) evaluations: usize,
}

impl<'o, F: FnMut(f64) -> Result<f64>> Shot<'o, F> {
    pub(super) fn new(f: F, method: &'static str, obs: &'o dyn Observe) -> Self {
        Shot {
            f,
            method,
            obs,
            memo: Vec::new(),
            neg: f64::NEG_INFINITY,
            pos: f64::INFINITY,
            error: None,
            evaluations: 0,
        }
    }

    fn eval(&mut self, x: f64) -> f64 {
        // The same argument again (Brent re-evaluates its ends): compare bit patterns.
        if let Some(&(_, y)) = self
            .memo
            .iter()
            .rev()
            .find(|(m, _)| m.to_bits() == x.to_bits())
        {
            return y;
        }
        if self.error.is_some() {
            return f64::NAN;
        }
        self.evaluations += 1;
        match (self.f)(x) {
            Ok(y) => {
                self.obs.shot(self.method, self.evaluations, x, y);
                if y < 0.0 && x > self.neg {
                    self.neg = x;
                }
                if y > 0.0 && x < self.pos {
                    self.pos = x;
                }
                self.memo.push((x, y));
                if self.memo.len() > 8 {
                    self.memo.remove(0);
                }
                y
            }
            Err(e) => {
                self.error = Some(e);
                f64::NAN
            }
        }
    }
}

/// Find a bracket [lo, hi] with f(lo) < 0 < f(hi) for an increasing f, growing geometrically
/// from `x0` (×/÷ 2, at most 60 times each way; `floor` bounds lo from below).
pub(super) fn bracket<F: FnMut(f64) -> Result<f64>>(
    shot: &mut Shot<'_, F>,
    x0: f64,
    floor: f64,
    method: &'static str,
) -> Result<(f64, f64)> {
    let mut tried = Vec::new();
    let (mut lo, mut hi) = (x0, x0);
    for _ in 0..60 {
        let y = shot.eval(lo);
        tried.push((lo, y));
        if let Some(e) = shot.error.take() {
            return Err(e);
        }
        if y <= 0.0 {
            break;
        }
        hi = lo;
        lo = floor + (lo - floor) * 0.5;
    }
    for _ in 0..60 {
        let y = shot.eval(hi);
        if let Some(e) = shot.error.take() {
            return Err(e);
        }
        if !tried.iter().any(|&(x, _)| x.to_bits() == hi.to_bits()) {
            tried.push((hi, y));
        }
        if y >= 0.0 {
            break;
        }
        lo = hi;
        hi = floor + (hi - floor) * 2.0;
    }
    let (ylo, yhi) = (shot.eval(lo), shot.eval(hi));
    if ylo <= 0.0 && yhi >= 0.0 {
        Ok((lo, hi))
    } else {
        Err(Error::not_converged(
            method,
            Reached::NoSignChange { tried },
        ))
    }
}

/// Brent on a bracketed increasing shooting function; the relative bracket width `tol`.
pub(super) fn solve_bracketed<F: FnMut(f64) -> Result<f64>>(
    shot: &mut Shot<'_, F>,
    lo: f64,
    hi: f64,
    tol: f64,
    max_evaluations: usize,
    method: &'static str,
) -> Result<f64> {
    let mut conv = Width {
        tol,
        max_iter: max_evaluations,
    };
    let r = roots::find_root_brent(lo, hi, |x| shot.eval(x), &mut conv);
    if let Some(e) = shot.error.take() {
        return Err(e);
    }
    match r {
        Ok(x) => Ok(x),
        Err(_) => Err(Error::not_converged(
            method,
            Reached::Bracket {
                lo: shot.neg,
                hi: shot.pos,
                evals: shot.evaluations,
                tol,
                min_tol: MIN_TOL,
            },
        )),
    }
}
