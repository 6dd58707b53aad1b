//! Two shooting solvers for `eq:ODE`, Γ″ = 3Γ′/q − (3π/2)Λ⁻⁸ q⁶/Γ, with Γ(0) = 0 and
//! Γ′(Λ) = 4g/Λ, both with ode_solvers' Dop853 and roots' Brent:
//!
//! * [`shoot_q`], as in the paper: integrate from q = Λ downward with Γ′(Λ) = 4g/Λ and unknown
//!   γ = Γ(Λ), and shoot on γ so that Γ(0) = 0. Every solution obeys the first integral
//!   ½(Γ′/q³)² + (3π/2)Λ⁻⁸ ln Γ = K (THEORY.md §3), from which: too small a γ makes Γ hit 0 at
//!   some q* > 0 with q*⁴/Λ⁴ = 1 − γ/γ* (a movable singularity), too large a γ leaves
//!   Γ(0) > 0. The shooting function is −(q*/Λ)⁴ in the first case and Γ(q_stop) in the second:
//!   monotone, continuous up to O((q_stop/Λ)⁴), and linear near γ* on the low side. Integrating
//!   downward is the unstable direction (a mode growing like q⁻⁴), so its accuracy at small q is
//!   limited.
//! * [`shoot_log`], the stable reformulation: t = ln(q/Λ), Γ = (q/Λ)⁴u(t), where
//!   u″ = −4u′ − (3π/2)/u (independent of Λ and g). Linearised, one mode decays like e^{−4t} in
//!   the direction of integration (toward Λ) and the other is the slow drift along the family of
//!   solutions with Γ(0) = 0. Start at t₀ = ln(q_min/Λ) − 12 on the leading small-q asymptotics
//!   u = √((3π/4)(A − t)); the mismatch decays by e^{−48} before q_min, and the constant A is
//!   shot so that 4u(0) + u′(0) = 4g (`eq:large q BC`). It integrates w = u², which is linear
//!   in t on those asymptotics (see `LogOde`).
//!
//! Both integrate in a shifted variable s ≥ 0 increasing from 0, since ode_solvers 0.6 hangs on
//! backward or negative-x runs (../shared/DEPENDENCIES.md), and use Sparse output.

pub use super::shoot_core::MIN_TOL;
use super::shoot_core::{bracket, run, solve_bracketed, Shot};
use super::ContinuumParams;
use crate::error::{Error, Param, Range, Reached, Result};
use crate::observe::{Observe, Quiet};
use ode_solvers::{System, Vector2, Vector3};
use serde::Serialize;
use std::f64::consts::PI;
use std::time::Instant;

/// Tolerances and limits of a shooting solve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ShootingParams {
    /// Relative tolerance: Dop853's rtol and the relative width at which the shooting bracket
    /// is accepted. Below [`MIN_TOL`] the solve runs at [`MIN_TOL`] and then reports that the
    /// tolerance was not reached.
    pub tol: f64,
    /// Lowest q/Λ the paper's downward shot integrates to (its stand-in for q = 0).
    pub q_stop: f64,
    /// Cap on shooting-function evaluations (each is one ODE integration).
    pub max_evaluations: usize,
}

impl Default for ShootingParams {
    /// tol = 1e-10 (shoot-log reaches it in ~1 ms), q_stop = 1e-6 (the error from stopping
    /// there, ~(q_stop/Λ)⁴, is far below any tolerance), 200 evaluations.
    fn default() -> Self {
        ShootingParams {
            tol: 1e-10,
            q_stop: 1e-6,
            max_evaluations: 200,
        }
    }
}

impl ShootingParams {
    /// Check 0 < tol < 1 and 0 < q_stop < 1.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `tol`.
    pub fn validate(&self) -> Result<()> {
        // Below MIN_TOL the shooting function's rounding is larger than the tolerance: the
        // solvers could only fail.
        if !(self.tol.is_finite() && self.tol >= MIN_TOL && self.tol < 1.0) {
            return Err(Error::bad(
                Param::Tol,
                self.tol,
                Range::RightOpen {
                    lo: MIN_TOL,
                    hi: 1.0,
                },
            ));
        }
        if !(self.q_stop > 0.0 && self.q_stop < 1.0) {
            return Err(Error::bad(
                Param::QStop,
                self.q_stop,
                Range::Open { lo: 0.0, hi: 1.0 },
            ));
        }
        Ok(())
    }
}

/// A shooting solution on a grid of q.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShootingSolution {
    /// "shoot-q" or "shoot-log".
    pub method: &'static str,
    /// Γ(Λ) found.
    pub gamma_at_cutoff: f64,
    /// The shot parameter: γ = Γ(Λ) for shoot-q, the constant A for shoot-log.
    pub parameter: f64,
    /// Final bracket on the parameter.
    pub bracket: (f64, f64),
    /// Grid points q (as given).
    pub q: Vec<f64>,
    /// u(q) = Γ(q)/(q/Λ)⁴ at the grid points; NaN where the method does not reach (shoot-q
    /// below q_stop).
    pub u: Vec<f64>,
    /// Shooting-function evaluations (ODE integrations), the final pass included.
    pub evaluations: usize,
    /// Right-hand-side evaluations of the ODE, all integrations included.
    pub rhs_evaluations: u64,
    /// Wall-clock time of the solve.
    pub seconds: f64,
}

impl ShootingSolution {
    /// Γ at grid point i: (q/Λ)⁴ u.
    pub fn gamma(&self, i: usize, cutoff: f64) -> f64 {
        let x = self.q[i] / cutoff;
        x * x * x * x * self.u[i]
    }
}

/// `eq:ODE` in s = Λ − q, autonomous: y = (Γ, Γ′, q), dΓ/ds = −Γ′,
/// dΓ′/ds = −(3Γ′/q − c q⁶/Γ) with c = (3π/2)Λ⁻⁸, dq/ds = −1.
struct DownwardOde {
    c: f64,
    /// Stop once the linear extrapolation puts Γ = 0 within 1% of the current q.
    stop_near_zero: bool,
}

impl System<f64, Vector3<f64>> for DownwardOde {
    fn system(&self, _s: f64, y: &Vector3<f64>, dy: &mut Vector3<f64>) {
        let q = y[2];
        let q2 = q * q;
        dy[0] = -y[1];
        dy[1] = -(3.0 * y[1] / q - self.c * q2 * q2 * q2 / y[0]);
        dy[2] = -1.0;
    }
    fn solout(&mut self, _s: f64, y: &Vector3<f64>, _dy: &Vector3<f64>) -> bool {
        !y[0].is_finite() || y[0] <= 0.0 || (self.stop_near_zero && y[0] < 0.01 * y[2] * y[1])
    }
}

/// The paper's shooting: downward from q = Λ, shooting on γ = Γ(Λ) so that Γ(0) = 0. Returns u at
/// the grid `qs` (ascending, within (0, Λ]); NaN below `params.q_stop`·Λ.
///
/// # Errors
/// [`Error::Invalid`] for bad tolerances; [`Error::NotConverged`] when no bracket is
/// found (with the values tried), when Dop853 fails, or when `params.tol` < [`MIN_TOL`] (with
/// the bracket reached).
pub fn shoot_q(p: ContinuumParams, qs: &[f64], params: ShootingParams) -> Result<ShootingSolution> {
    shoot_q_observed(p, qs, params, &Quiet)
}

/// [`shoot_q`], reporting each evaluation of the shooting function to `obs`
/// ([`Observe::shot`]).
///
/// # Errors
/// As [`shoot_q`].
pub fn shoot_q_observed(
    p: ContinuumParams,
    qs: &[f64],
    params: ShootingParams,
    obs: &dyn Observe,
) -> Result<ShootingSolution> {
    params.validate()?;
    let method = "shoot-q";
    let start = Instant::now();
    let lam = p.cutoff;
    let rtol = params.tol.max(MIN_TOL);
    let c = 1.5 * PI / lam.powi(8);
    let s_end = lam * (1.0 - params.q_stop);
    let mut rhs = 0u64;
    let mut f = |gamma: f64| -> Result<f64> {
        let sys = DownwardOde {
            c,
            stop_near_zero: true,
        };
        let y0 = Vector3::new(gamma, 4.0 * p.g / lam, lam);
        let r = run(sys, 0.0, s_end, y0, rtol, method)?;
        rhs += r.evals;
        let q = lam - r.s;
        if r.s < s_end * (1.0 - 1e-12) || r.y[0] <= 0.0 || !r.y[0].is_finite() {
            // Hit Γ = 0 at q* ≈ q − Γ/Γ′ (or at q itself if Γ is already ≤ 0).
            let qstar = if r.y[0] > 0.0 && r.y[1] > 0.0 {
                (q - r.y[0] / r.y[1]).max(0.0)
            } else {
                q
            };
            let x = qstar / lam;
            Ok(-(x * x * x * x).max(f64::MIN_POSITIVE))
        } else {
            Ok(r.y[0])
        }
    };
    // Start from the small-q form with "A alone" at q = Λ: √((3π/4)A), exact as g → ∞.
    let gamma0 = (0.75 * PI * crate::ab::a_alone(p.g)).sqrt();
    let mut shot = Shot::new(&mut f, method, obs);
    let (lo, hi) = bracket(&mut shot, gamma0, 0.0, method)?;
    let gamma = solve_bracketed(&mut shot, lo, hi, rtol, params.max_evaluations, method)?;
    let bracket = (shot.neg, shot.pos);
    let mut evaluations = shot.evaluations;
    drop(shot);

    // Final pass: integrate grid point to grid point downward.
    let mut u = vec![f64::NAN; qs.len()];
    let mut y = Vector3::new(gamma, 4.0 * p.g / lam, lam);
    let mut s = 0.0;
    for (i, &q) in qs.iter().enumerate().rev() {
        if q < params.q_stop * lam {
            break;
        }
        let si = lam - q;
        if si > s {
            let sys = DownwardOde {
                c,
                stop_near_zero: false,
            };
            let r = run(sys, s, si, y, rtol, method)?;
            rhs += r.evals;
            if r.s < si * (1.0 - 1e-12) {
                break;
            }
            y = r.y;
            s = si;
        }
        let x = q / lam;
        u[i] = y[0] / (x * x * x * x);
    }
    evaluations += 1;
    finish(
        method,
        gamma,
        gamma,
        bracket,
        qs,
        u,
        evaluations,
        rhs,
        start,
        params.tol,
    )
}

#[allow(clippy::too_many_arguments)]
fn finish(
    method: &'static str,
    gamma_at_cutoff: f64,
    parameter: f64,
    bracket: (f64, f64),
    qs: &[f64],
    u: Vec<f64>,
    evaluations: usize,
    rhs_evaluations: u64,
    start: Instant,
    tol: f64,
) -> Result<ShootingSolution> {
    if tol < MIN_TOL {
        return Err(Error::not_converged(
            method,
            Reached::Precision {
                gamma_at_cutoff,
                lo: bracket.0,
                hi: bracket.1,
                tol,
                min_tol: MIN_TOL,
            },
        ));
    }
    Ok(ShootingSolution {
        method,
        gamma_at_cutoff,
        parameter,
        bracket,
        q: qs.to_vec(),
        u,
        evaluations,
        rhs_evaluations,
        seconds: start.elapsed().as_secs_f64(),
    })
}

/// The log-space ODE for w = u² (so Γ = x⁴√w): w″ = −4w′ − 3π + w′²/(2w), in s = t − t₀,
/// y = (w, w′). On the small-q asymptotics w = (3π/4)(A − t) is linear in t, so Dop853's steps are
/// limited only by the stability of the e^{−4t} mode (h ≈ 1) instead of resolving √(A − t): over
/// t ∈ [−703, 0] (q_min = 1e-300) that is 10–50× fewer steps than integrating u itself.
struct LogOde;

impl System<f64, Vector2<f64>> for LogOde {
    fn system(&self, _s: f64, y: &Vector2<f64>, dy: &mut Vector2<f64>) {
        dy[0] = y[1];
        dy[1] = -4.0 * y[1] - 3.0 * PI + y[1] * y[1] / (2.0 * y[0]);
    }
}

/// Leading small-q asymptotics at t: w = (3π/4)(A − t), w′ = −3π/4.
fn log_start(a: f64, t: f64) -> Vector2<f64> {
    Vector2::new(0.75 * PI * (a - t), -0.75 * PI)
}

/// (u, u′) from (w, w′): u = √w, u′ = w′/(2√w).
fn u_of(y: &Vector2<f64>) -> (f64, f64) {
    let u = y[0].sqrt();
    (u, y[1] / (2.0 * u))
}

/// Padding below ln(q_min/Λ) where shoot-log starts: the start's mismatch decays like e^{−4Δt}.
const LOG_PAD: f64 = 12.0;

/// The stable shooting in t = ln(q/Λ) from below q_min up to Λ, shooting on the constant A of the
/// small-q asymptotics. Returns u at the grid `qs` (ascending, within (0, Λ]).
///
/// ```
/// use fvk_sce::continuum::{log_grid, shooting, ContinuumParams, ExactGamma};
/// let p = ContinuumParams::new(0.1, 1.0).unwrap();
/// let s = shooting::shoot_log(p, &log_grid(1e-6, 1.0, 20), Default::default()).unwrap();
/// let exact = ExactGamma::new(0.1, 1.0).gamma_at_cutoff();
/// assert!((s.gamma_at_cutoff / exact - 1.0).abs() < 1e-9);
/// ```
///
/// # Errors
/// As [`shoot_q`].
pub fn shoot_log(
    p: ContinuumParams,
    qs: &[f64],
    params: ShootingParams,
) -> Result<ShootingSolution> {
    shoot_log_observed(p, qs, params, &Quiet)
}

/// [`shoot_log`], reporting each evaluation of the shooting function to `obs`
/// ([`Observe::shot`]).
///
/// # Errors
/// As [`shoot_q`].
pub fn shoot_log_observed(
    p: ContinuumParams,
    qs: &[f64],
    params: ShootingParams,
    obs: &dyn Observe,
) -> Result<ShootingSolution> {
    params.validate()?;
    let method = "shoot-log";
    let start = Instant::now();
    let lam = p.cutoff;
    let rtol = params.tol.max(MIN_TOL);
    let q_min = qs.first().copied().unwrap_or(lam).min(params.q_stop * lam);
    let t0 = (q_min / lam).ln() - LOG_PAD;
    let mut rhs = 0u64;
    let mut f = |a: f64| -> Result<f64> {
        let r = run(LogOde, 0.0, -t0, log_start(a, t0), rtol, method)?;
        rhs += r.evals;
        // eq:large q BC: Γ′(Λ)Λ = 4u(0) + u′(0) = 4g.
        let (u, du) = u_of(&r.y);
        Ok(4.0 * u + du - 4.0 * p.g)
    };
    let a0 = crate::ab::a_alone(p.g);
    let mut shot = Shot::new(&mut f, method, obs);
    // A − t₀ > 0 keeps the start real: A may go down toward t₀ but not past it.
    let (lo, hi) = bracket(&mut shot, a0, t0 + 1e-3, method)?;
    let a = solve_bracketed(&mut shot, lo, hi, rtol, params.max_evaluations, method)?;
    let bracket = (shot.neg, shot.pos);
    let mut evaluations = shot.evaluations;
    drop(shot);

    let mut u = vec![f64::NAN; qs.len()];
    let mut y = log_start(a, t0);
    let mut s = 0.0;
    for (i, &q) in qs.iter().enumerate() {
        let si = (q / lam).ln() - t0;
        if si > s {
            let r = run(LogOde, s, si, y, rtol, method)?;
            rhs += r.evals;
            y = r.y;
            s = si;
        }
        u[i] = u_of(&y).0;
    }
    // Γ(Λ) = u(0): integrate the rest of the way if the grid stops short of Λ.
    let gamma_at_cutoff = if s < -t0 {
        let r = run(LogOde, s, -t0, y, rtol, method)?;
        rhs += r.evals;
        u_of(&r.y).0
    } else {
        u_of(&y).0
    };
    evaluations += 1;
    finish(
        method,
        gamma_at_cutoff,
        a,
        bracket,
        qs,
        u,
        evaluations,
        rhs,
        start,
        params.tol,
    )
}
