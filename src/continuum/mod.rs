//! The continuum self-consistency equation (`eq:cont integ equ`, `eq:ODE`): its exact solution
//! ([`exact`]), two shooting solvers ([`shooting`]), the integral-equation residual by quadrature
//! ([`residual`]), and the paper's approximations measured against the exact answer. With white
//! noise (the thermal sheet, THEORY.md §10) the equation is another one, solved in [`white`].
//! The response-screened SCE's continuum (THEORY.md §9) is [`screened`], tabulated beside the
//! first order by [`screened_table`], and approximated in the paper's two-point form by
//! [`screened_two_point`].

pub mod exact;

pub use exact::ExactGamma;
pub mod residual;
pub mod screened;
pub mod screened_fit;
mod screened_geometry;
mod screened_quad;
pub mod screened_table;
pub mod screened_two_point;
mod shoot_core;
pub mod shooting;
pub mod white;

pub use white::WhiteGamma;

use crate::error::{Error, Param, Range, Reached, Result};
use serde::Serialize;

/// A validated continuum problem: coupling g ≥ 0 and cut-off Λ > 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContinuumParams {
    /// Coupling g (0 ≤ g < ∞).
    pub g: f64,
    /// Cut-off Λ (> 0); the solution lives on 0 ≤ q ≤ Λ.
    pub cutoff: f64,
}

impl ContinuumParams {
    /// Validate g (finite, ≥ 0) and Λ (finite, > 0).
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `g` or `cutoff`.
    pub fn new(g: f64, cutoff: f64) -> Result<Self> {
        if !(g.is_finite() && g >= 0.0) {
            return Err(Error::bad(Param::G, g, Range::FiniteAtLeast(0.0)));
        }
        if !(cutoff.is_finite() && cutoff > 0.0) {
            return Err(Error::bad(Param::Cutoff, cutoff, Range::FiniteAbove(0.0)));
        }
        Ok(ContinuumParams { g, cutoff })
    }
}

/// The two-point form `eq:ODE sol` divided by x⁴: √((3π/4)(A − ln x))·(1 + Bx), x = q/Λ.
/// With B = 0 it is the small-q form `eq:Gamma small q expnsn` (used with `eq:A alone`).
pub fn two_point_u(a: f64, b: f64, x: f64) -> f64 {
    (0.75 * std::f64::consts::PI * (a - x.ln())).sqrt() * (1.0 + b * x)
}

/// Log-spaced grid of `n ≥ 2` points from `q_min` to `q_max` inclusive.
pub fn log_grid(q_min: f64, q_max: f64, n: usize) -> Vec<f64> {
    let (l0, l1) = (q_min.ln(), q_max.ln());
    (0..n)
        .map(|i| {
            if i + 1 == n {
                q_max
            } else if i == 0 {
                q_min
            } else {
                (l0 + (l1 - l0) * i as f64 / (n - 1) as f64).exp()
            }
        })
        .collect()
}

/// Which numerical solvers to run beside the exact solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Methods {
    /// The paper's downward shooting in q.
    pub shoot_q: bool,
    /// The stable shooting in ln q.
    pub shoot_log: bool,
}

/// What [`Comparison::compute_with`] does when a shooting solver fails.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum OnFailure {
    /// Return the solver's error.
    Stop,
    /// Record it in [`Comparison::failed`] and compare the other routes.
    Record,
}

/// A shooting solver that failed, and how far it got.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Failed {
    /// The solver (`shoot-q`, `shoot-log`).
    pub method: &'static str,
    /// Why, in words.
    pub why: String,
    /// Why, as data.
    #[serde(skip)]
    pub reached: Reached,
}

/// One grid point of a [`Comparison`]: Γ from every route. `None` where a route does not apply
/// (a solver not asked for, shoot-q below its stop, the two-point form beyond the fold).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ComparisonPoint {
    /// q.
    pub q: f64,
    /// The exact Γ(q) (underflows to 0 below q/Λ ≈ 1e-77; errors are computed on Γ/x⁴).
    pub exact: f64,
    /// Γ(q) from each route (in the JSON beside `q` and `exact`).
    #[serde(flatten)]
    pub routes: Routes,
}

/// One number per route of a [`Comparison`] beside the exact solution: Γ at a grid point
/// ([`ComparisonPoint::routes`]) or the largest relative error over the grid ([`MaxRelErr`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Routes {
    /// The paper's shooting (a largest error is over the points it reaches).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shoot_q: Option<f64>,
    /// The stable shooting.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shoot_log: Option<f64>,
    /// `eq:ODE sol` with (A, B) from the roots (absent beyond the fold).
    pub two_point: Option<f64>,
    /// `eq:ODE sol` with (A, B) from the Taylor series at `series_order`.
    pub two_point_series: f64,
    /// `eq:Gamma small q expnsn` with `eq:A alone`.
    pub small_q: f64,
}

/// Largest relative error over the grid of each route (relative to the exact solution).
pub type MaxRelErr = Routes;

/// One number per shooting solver (a run time, a Γ(Λ)); absent for a solver not run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PerSolver {
    /// shoot-q.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shoot_q: Option<f64>,
    /// shoot-log.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shoot_log: Option<f64>,
}

/// Γ(q) on a grid from the exact solution, the shooting solvers and the paper's approximations,
/// with the relative error of each.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    /// The closure: always "first" (the screened one is [`screened_table::ScreenedComparison`]).
    pub closure: &'static str,
    /// Coupling.
    pub g: f64,
    /// Cut-off Λ.
    pub cutoff: f64,
    /// Exact Γ(Λ).
    pub gamma_at_cutoff: f64,
    /// (A, B) of the two-point form from the roots (absent beyond the fold).
    #[serde(rename = "AB_roots")]
    pub ab_roots: Option<(f64, f64)>,
    /// (A, B) from the series.
    #[serde(rename = "AB_series")]
    pub ab_series: (f64, f64),
    /// Order of the series.
    pub series_order: usize,
    /// "A alone".
    #[serde(rename = "A_alone")]
    pub a_alone: f64,
    /// Every grid point.
    pub points: Vec<ComparisonPoint>,
    /// Relative errors, maximum over the grid.
    pub max_rel_err: MaxRelErr,
    /// Γ(Λ) from each shooting solver.
    pub shooting_gamma_at_cutoff: PerSolver,
    /// Solver run times, seconds.
    pub seconds: PerSolver,
    /// Shooting solvers that failed (only with [`OnFailure::Record`]); their columns are absent.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub failed: Vec<Failed>,
}

/// Relative error of `approx` against `exact` (both as Γ/x⁴), `None` if `approx` is not finite.
fn rel(approx: f64, exact: f64) -> Option<f64> {
    approx.is_finite().then(|| (approx / exact - 1.0).abs())
}

fn max_opt(v: impl Iterator<Item = Option<f64>>) -> Option<f64> {
    v.flatten()
        .fold(None, |m, x| Some(m.map_or(x, |m: f64| m.max(x))))
}

impl Comparison {
    /// Compute every route on the log grid of `points` from `q_min` to Λ.
    ///
    /// # Errors
    /// [`Error::Invalid`] for q_min outside (0, Λ) or fewer than 2 points or a bad
    /// series order; solver errors from [`shooting`].
    pub fn compute(
        p: ContinuumParams,
        q_min: f64,
        points: usize,
        methods: Methods,
        shooting: shooting::ShootingParams,
        series_order: usize,
        branch: &crate::ab::Branch,
    ) -> Result<Self> {
        Self::compute_with(
            p,
            q_min,
            points,
            methods,
            shooting,
            series_order,
            branch,
            OnFailure::Stop,
        )
    }

    /// [`Comparison::compute`], with a choice of what a failing shooting solver does: with
    /// [`OnFailure::Record`] the exact solution and the approximations are still compared and
    /// the failure is listed in [`Comparison::failed`] (at g = 1e300 both shots fail, the exact
    /// Γ(Λ) does not).
    ///
    /// # Errors
    /// As [`Comparison::compute`]; with [`OnFailure::Record`] no shooting error.
    #[allow(clippy::too_many_arguments)]
    pub fn compute_with(
        p: ContinuumParams,
        q_min: f64,
        points: usize,
        methods: Methods,
        shooting: shooting::ShootingParams,
        series_order: usize,
        branch: &crate::ab::Branch,
        on_failure: OnFailure,
    ) -> Result<Self> {
        check_grid(p, q_min, points, series_order)?;
        let qs = log_grid(q_min, p.cutoff, points);
        let ex = ExactGamma::new(p.g, p.cutoff);
        let ab_roots = branch.solve(p.g).ok().map(|r| (r.a, r.b));
        let root0 = branch.solve(0.0)?;
        let series = crate::ab::AbSeries::compute(
            crate::ab::SeriesParams {
                order: series_order,
            },
            root0.a,
            root0.b,
        )?;
        let ab_series = series.eval(p.g);
        let a_alone = crate::ab::a_alone(p.g);
        let (sq, sl, failed) = run_shooting(p, &qs, methods, shooting, on_failure)?;
        let mut pts = Vec::with_capacity(points);
        let mut errs: Vec<[Option<f64>; 5]> = Vec::with_capacity(points);
        for (i, &q) in qs.iter().enumerate() {
            let x = q / p.cutoff;
            let x4 = x * x * x * x;
            let ue = ex.u(q);
            let u_sq = sq.as_ref().map(|s| s.u[i]);
            let u_sl = sl.as_ref().map(|s| s.u[i]);
            let u_tp = ab_roots.map(|(a, b)| two_point_u(a, b, x));
            let u_ts = two_point_u(ab_series.0, ab_series.1, x);
            let u_sm = two_point_u(a_alone, 0.0, x);
            errs.push([
                u_sq.and_then(|u| rel(u, ue)),
                u_sl.and_then(|u| rel(u, ue)),
                u_tp.and_then(|u| rel(u, ue)),
                rel(u_ts, ue),
                rel(u_sm, ue),
            ]);
            pts.push(ComparisonPoint {
                q,
                exact: ex.gamma(q),
                routes: Routes {
                    shoot_q: u_sq.filter(|u| u.is_finite()).map(|u| x4 * u),
                    shoot_log: u_sl.map(|u| x4 * u),
                    two_point: u_tp.map(|u| x4 * u),
                    two_point_series: x4 * u_ts,
                    small_q: x4 * u_sm,
                },
            });
        }
        let col = |k: usize| max_opt(errs.iter().map(|e| e[k]));
        Ok(Comparison {
            closure: "first",
            g: p.g,
            cutoff: p.cutoff,
            gamma_at_cutoff: ex.gamma_at_cutoff(),
            ab_roots,
            ab_series,
            series_order,
            a_alone,
            points: pts,
            max_rel_err: Routes {
                shoot_q: sq.as_ref().and(col(0)),
                shoot_log: sl.as_ref().and(col(1)),
                two_point: col(2),
                two_point_series: col(3).unwrap_or(f64::NAN),
                small_q: col(4).unwrap_or(f64::NAN),
            },
            shooting_gamma_at_cutoff: PerSolver {
                shoot_q: sq.as_ref().map(|s| s.gamma_at_cutoff),
                shoot_log: sl.as_ref().map(|s| s.gamma_at_cutoff),
            },
            seconds: PerSolver {
                shoot_q: sq.as_ref().map(|s| s.seconds),
                shoot_log: sl.as_ref().map(|s| s.seconds),
            },
            failed,
        })
    }
}

/// q_min in (0, Λ), at least 2 points, a valid series order.
fn check_grid(p: ContinuumParams, q_min: f64, points: usize, series_order: usize) -> Result<()> {
    check_q_grid(p, q_min, points)?;
    crate::ab::SeriesParams {
        order: series_order,
    }
    .validate()
}

/// q_min in (0, Λ) and at least 2 points, as many as fit in memory
/// ([`crate::sysinfo::BYTES_PER_POINT`] each): the grid every continuum table is put on.
pub(crate) fn check_q_grid(p: ContinuumParams, q_min: f64, points: usize) -> Result<()> {
    if !(q_min.is_finite() && q_min > 0.0 && q_min < p.cutoff) {
        return Err(Error::bad(
            Param::QMin,
            q_min,
            Range::OpenBelow {
                other: Param::Cutoff,
                bound: p.cutoff,
            },
        ));
    }
    if points < 2 {
        return Err(Error::bad(Param::Points, points, Range::AtLeast(2)));
    }
    crate::sysinfo::check_fits(Param::Points, points, |m| {
        m as u128 * crate::sysinfo::BYTES_PER_POINT
    })
}

/// The shooting solvers `methods` asks for, each `None` when not asked for or (with
/// [`OnFailure::Record`]) failed, the failures listed.
type Shots = (
    Option<shooting::ShootingSolution>,
    Option<shooting::ShootingSolution>,
    Vec<Failed>,
);

fn run_shooting(
    p: ContinuumParams,
    qs: &[f64],
    methods: Methods,
    shooting: shooting::ShootingParams,
    on_failure: OnFailure,
) -> Result<Shots> {
    let mut failed = Vec::new();
    let mut keep = |r: Result<shooting::ShootingSolution>| match (r, on_failure) {
        (Ok(s), _) => Ok(Some(s)),
        (Err(Error::NotConverged { method, reached }), OnFailure::Record) => {
            failed.push(Failed {
                method,
                why: reached.to_string(),
                reached,
            });
            Ok(None)
        }
        (Err(e), _) => Err(e),
    };
    let sq = if methods.shoot_q {
        keep(shooting::shoot_q(p, qs, shooting))?
    } else {
        None
    };
    let sl = if methods.shoot_log {
        keep(shooting::shoot_log(p, qs, shooting))?
    } else {
        None
    };
    Ok((sq, sl, failed))
}
