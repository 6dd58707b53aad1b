//! The screened continuum on a user's grid beside the first order's exact solution: what
//! `continuum --closure screened` prints. Conserved noise uses the paper's convention
//! Γ_Λ(q) = Γ₁(q/Λ) ([`super::ExactGamma`]); white noise is in lattice units,
//! Γ_Λ(q) = Λ³ Γ₁(q/Λ) at coupling gΛ ([`super::WhiteGamma`]), since only gΛ enters.

use super::screened::{ScreenedGamma, ScreenedProblem};
use super::{log_grid, ContinuumParams, ExactGamma, WhiteGamma};
use crate::error::{Error, Param, Range, Result};
use crate::model::Noise;
use serde::Serialize;

/// The smallest q_min/Λ of `continuum --closure screened`: the solver's grid and each node's
/// radial rule both grow like ln(Λ/q_min), so its memory grows like the square of that.
pub const SCREENED_Q_MIN: f64 = 1e-30;

/// One grid point: the first order's exact Γ and the screened one.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScreenedPoint {
    /// q.
    pub q: f64,
    /// The first order's exact Γ(q).
    pub exact: f64,
    /// The screened continuum's Γ(q).
    pub screened: f64,
    /// P = Π/m⁴ of the screened solution at m = q/Λ (the screening's strength there).
    pub screening: f64,
    /// The screened two-point approximation (conserved noise, g below its fold; else `None`).
    pub screened_two_point: Option<f64>,
}

/// The largest relative errors over the grid.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScreenedMaxRelErr {
    /// |screened two-point/screened − 1| (`None` where the approximation is not defined).
    pub screened_two_point: Option<f64>,
}

/// The screened continuum on a grid, with the first order beside it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScreenedComparison {
    /// Always "screened".
    pub closure: &'static str,
    /// The noise.
    pub noise: Noise,
    /// Out-of-plane components d_c.
    pub components: f64,
    /// Coupling.
    pub g: f64,
    /// Cut-off Λ.
    pub cutoff: f64,
    /// The screened Γ(Λ).
    pub gamma_at_cutoff: f64,
    /// The first order's exact Γ(Λ).
    pub exact_gamma_at_cutoff: f64,
    /// The local exponent d ln Γ/d ln q of the screened solution at the grid's smallest q
    /// (white noise: 4 − η there).
    pub exponent_at_q_min: f64,
    /// Sweeps of the screened iteration.
    pub sweeps: usize,
    /// Its last residual max |ln T − ln Γ|.
    pub residual: f64,
    /// Every grid point.
    pub points: Vec<ScreenedPoint>,
    /// max over the grid of |screened/exact − 1|: how far the screening moves Γ.
    pub max_rel_diff: f64,
    /// The approximations' largest errors against the screened solution.
    pub max_rel_err: ScreenedMaxRelErr,
    /// The constants of the screened two-point approximation (`None` where it is not defined:
    /// see `two_point_absent`).
    pub two_point: Option<super::screened_two_point::ScreenedTwoPoint>,
    /// Why there is no two-point approximation here (white noise, g past the branch's fold, or
    /// a Γ the form cannot represent); absent when there is one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub two_point_absent: Option<String>,
    /// Wall time of the screened solve and the two-point constants, seconds.
    pub seconds: f64,
}

impl ScreenedComparison {
    /// Solve the screened continuum for `p` with `noise` and `components`, and tabulate it on
    /// `points` log-spaced q from `q_min` to Λ.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a bad grid or d_c; the solver's [`Error::NotConverged`].
    pub fn compute(
        p: ContinuumParams,
        noise: Noise,
        components: f64,
        q_min: f64,
        points: usize,
    ) -> Result<Self> {
        super::check_q_grid(p, q_min, points)?;
        let lam = p.cutoff;
        // The solver's grid and each node's radial rule both grow like ln(Λ/q_min): memory
        // like its square (1.7 GB and 32 s at 1e-100), so the depth is bounded.
        if q_min / lam < SCREENED_Q_MIN {
            return Err(Error::bad(
                Param::QMin,
                q_min,
                Range::Open {
                    lo: SCREENED_Q_MIN * lam,
                    hi: lam,
                },
            ));
        }
        let g1 = match noise {
            Noise::Conserved => p.g,
            Noise::White => p.g * lam,
        };
        if !g1.is_finite() {
            return Err(Error::bad(Param::G, p.g, Range::Finite));
        }
        let mut prob = ScreenedProblem::new(g1, noise);
        prob.components = components;
        prob.q_min = prob.q_min.min(q_min / lam);
        let t = std::time::Instant::now();
        let s = ScreenedGamma::solve(prob)?;
        // The two-point form is the conserved noise's (white noise's Γ is a power law, the SCSA);
        // past the fold there is none.
        let two_point = match noise {
            Noise::Conserved => {
                super::screened_two_point::screened_two_point_beside(p.g, components, &s)
            }
            Noise::White => Err("white noise (the form is the conserved noise's: white \
                 noise's Γ is a power law at small q)"
                .into()),
        };
        let (two_point, two_point_absent) = match two_point {
            Ok(tp) => (Some(tp), None),
            Err(why) => (None, Some(why)),
        };
        let seconds = t.elapsed().as_secs_f64();
        let scale = match noise {
            Noise::Conserved => 1.0,
            Noise::White => lam.powi(3),
        };
        let exact: Box<dyn Fn(f64) -> f64> = match noise {
            Noise::Conserved => {
                let ex = ExactGamma::new(p.g, lam);
                Box::new(move |q| ex.gamma(q))
            }
            Noise::White => {
                let w = WhiteGamma::new(p.g, lam);
                Box::new(move |q| w.gamma(q))
            }
        };
        let pts: Vec<ScreenedPoint> = log_grid(q_min, lam, points)
            .into_iter()
            .map(|q| {
                let x = (q / lam).min(1.0);
                ScreenedPoint {
                    q,
                    exact: exact(q),
                    screened: scale * s.gamma(x),
                    screening: s.screening(x),
                    screened_two_point: two_point.map(|tp| tp.gamma(q, lam)),
                }
            })
            .collect();
        let max_rel_diff = pts
            .iter()
            .filter(|p| p.exact > 0.0)
            .map(|p| (p.screened / p.exact - 1.0).abs())
            .fold(0.0, f64::max);
        let max_rel_err = ScreenedMaxRelErr {
            screened_two_point: two_point.map(|_| {
                pts.iter()
                    .filter_map(|p| p.screened_two_point.map(|a| (a / p.screened - 1.0).abs()))
                    .fold(0.0, f64::max)
            }),
        };
        Ok(ScreenedComparison {
            closure: "screened",
            noise,
            components,
            g: p.g,
            cutoff: lam,
            gamma_at_cutoff: scale * s.gamma(1.0),
            exact_gamma_at_cutoff: exact(lam),
            exponent_at_q_min: s.exponent(q_min / lam),
            sweeps: s.sweeps,
            residual: s.residual,
            points: pts,
            max_rel_diff,
            max_rel_err,
            two_point,
            two_point_absent,
            seconds,
        })
    }
}
