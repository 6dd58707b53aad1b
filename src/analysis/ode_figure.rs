//! The data of the paper's figure `fig:ODE Sol`: the paper's downward shooting in q against the
//! two-point form `eq:ODE sol` with (A, B) from the Taylor series, beside the exact Γ. Figure
//! data comparing solvers, so it lives here and takes the command's [`Theory`] for the g = 0 root
//! of its series instead of tracing a branch of its own.

use crate::ab::{AbSeries, SeriesParams};
use crate::continuum::{shooting, two_point_u, ContinuumParams, ExactGamma};
use crate::error::{Error, Param, Range, Result};
use crate::theory::Theory;
use serde::Serialize;

/// One curve of [`OdeFigure`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OdeCurve {
    /// Coupling.
    pub g: f64,
    /// q/Λ (linear grid).
    pub q: Vec<f64>,
    /// Γ from the paper's shooting (`shoot_q`).
    pub numerical: Vec<f64>,
    /// `eq:ODE sol` with (A, B) from the series.
    pub theory: Vec<f64>,
    /// The exact Γ.
    pub exact: Vec<f64>,
}

impl OdeCurve {
    /// Largest |Γ_theory/Γ_exact − 1| of the curve (`eq:ODE sol` with the series' (A, B)
    /// against the closed form), over the points where Γ_exact > 0.
    pub fn theory_error(&self) -> f64 {
        self.theory
            .iter()
            .zip(&self.exact)
            .filter(|(_, e)| **e > 0.0)
            .map(|(t, e)| (t / e - 1.0).abs())
            .fold(0.0, f64::max)
    }
}

/// The data of the paper's figure `fig:ODE Sol`: Γ(q) by the paper's shooting and by the
/// two-point form with the series of order `series_order`, on a linear grid, for several g
/// (Λ = 1).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OdeFigure {
    /// One curve per g.
    pub curves: Vec<OdeCurve>,
    /// Order of the (A, B) series.
    pub series_order: usize,
    /// Draw every k-th theory point as a marker.
    pub marker_stride: usize,
}

impl OdeFigure {
    /// Compute the curves on `n` points q = 1/n … 1, the series about `theory`'s g = 0 root.
    ///
    /// # Errors
    /// [`Error::Invalid`] for `n < 2`, a g that is not finite and ≥ 0, or a series order outside
    /// 1 ..= 1000; the shooting solver's errors.
    pub fn compute(theory: &Theory, gs: &[f64], n: usize, series_order: usize) -> Result<Self> {
        if n < 2 {
            return Err(Error::bad(Param::Points, n, Range::AtLeast(2)));
        }
        // Every g's curve holds its q grid, the shot and the theory on it.
        let curves = gs.len().max(1) as u128;
        crate::sysinfo::check_fits(Param::Points, n, |m| {
            m as u128 * curves * crate::sysinfo::BYTES_PER_POINT
        })?;
        let root0 = theory.root0();
        let series = AbSeries::compute(
            SeriesParams {
                order: series_order,
            },
            root0.a,
            root0.b,
        )?;
        let qs: Vec<f64> = (1..=n).map(|i| i as f64 / n as f64).collect();
        let mut curves = Vec::new();
        for &g in gs {
            let p = ContinuumParams::new(g, 1.0)?;
            let s = shooting::shoot_q(p, &qs, shooting::ShootingParams::default())?;
            let (a, b) = series.eval(g);
            let ex = ExactGamma::new(g, 1.0);
            curves.push(OdeCurve {
                g,
                q: qs.clone(),
                numerical: (0..qs.len()).map(|i| s.gamma(i, 1.0)).collect(),
                theory: qs
                    .iter()
                    .map(|&x| x.powi(4) * two_point_u(a, b, x))
                    .collect(),
                exact: qs.iter().map(|&x| ex.gamma(x)).collect(),
            });
        }
        Ok(OdeFigure {
            curves,
            series_order,
            marker_stride: (n / 20).max(1),
        })
    }
}
