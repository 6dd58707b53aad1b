//! How a measured quantity trends with the lattice size N: a weighted linear least-squares fit
//! of y(N) to a law, y = a + b/N (a finite limit), y = a + b/N + c/N² (the same limit with the
//! next finite-size correction) or y = a + b ln N (no limit), its χ² with the points' own error
//! bars, and the value it extrapolates to with an error from the fit's covariance.
//!
//! The fit solves the normal equations (at most 3×3, by nalgebra's Cholesky). Whether a law
//! fits is judged by χ²/dof and the probability of a χ² at least as large (statrs' χ²
//! distribution); where χ²/dof > 1 the error of an extrapolation is scaled by √(χ²/dof) (the
//! Birge ratio), so that a law that fits badly does not also claim a small error.

use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use statrs::distribution::{ChiSquared, ContinuousCDF};

/// The functions of N a trend is linear in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Law {
    /// y = a + b/N: y tends to a.
    InverseN,
    /// y = a + b/N + c/N²: y tends to a.
    InverseN2,
    /// y = a + b ln N: y grows (or falls) without bound.
    LnN,
}

impl Law {
    /// The basis functions at N (the first is 1).
    pub fn basis(self, n: f64) -> Vec<f64> {
        match self {
            Law::InverseN => vec![1.0, 1.0 / n],
            Law::InverseN2 => vec![1.0, 1.0 / n, 1.0 / (n * n)],
            Law::LnN => vec![1.0, n.ln()],
        }
    }

    /// The basis at N = ∞ where the law has a limit (all terms but the constant vanish).
    pub fn basis_at_infinity(self) -> Option<Vec<f64>> {
        match self {
            Law::InverseN => Some(vec![1.0, 0.0]),
            Law::InverseN2 => Some(vec![1.0, 0.0, 0.0]),
            Law::LnN => None,
        }
    }

    /// A short name: "1/N", "1/N + 1/N²" or "ln N".
    pub fn name(self) -> &'static str {
        match self {
            Law::InverseN => "1/N",
            Law::InverseN2 => "1/N + 1/N²",
            Law::LnN => "ln N",
        }
    }
}

/// A fitted linear model y = Σ_k coef_k f_k.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LinearFit {
    /// The coefficients, in the order of the basis.
    pub coef: Vec<f64>,
    /// Their covariance from the points' errors (not scaled by χ²).
    pub cov: Vec<Vec<f64>>,
    /// Σ ((y − fit)/σ)².
    pub chi2: f64,
    /// Points − coefficients.
    pub dof: usize,
}

impl LinearFit {
    /// χ²/dof (NaN with no degree of freedom).
    pub fn chi2_per_dof(&self) -> f64 {
        if self.dof == 0 {
            f64::NAN
        } else {
            self.chi2 / self.dof as f64
        }
    }

    /// P(χ²_dof ≥ χ²): small when the model does not describe the points within their errors
    /// (NaN with no degree of freedom).
    pub fn p_value(&self) -> f64 {
        match ChiSquared::new(self.dof as f64) {
            Ok(d) if self.dof > 0 => 1.0 - d.cdf(self.chi2),
            _ => f64::NAN,
        }
    }

    /// The model at the basis values `f`, with its error from the covariance alone.
    pub fn at(&self, f: &[f64]) -> (f64, f64) {
        let y = self.coef.iter().zip(f).map(|(c, v)| c * v).sum();
        let mut var = 0.0;
        for (i, fi) in f.iter().enumerate() {
            for (j, fj) in f.iter().enumerate() {
                var += fi * self.cov[i][j] * fj;
            }
        }
        (y, var.max(0.0).sqrt())
    }

    /// [`LinearFit::at`] with the error scaled by √(χ²/dof) where that exceeds 1.
    pub fn at_scaled(&self, f: &[f64]) -> (f64, f64) {
        let (y, e) = self.at(f);
        let r = self.chi2_per_dof();
        (
            y,
            if r.is_finite() && r > 1.0 {
                e * r.sqrt()
            } else {
                e
            },
        )
    }
}

/// Weighted least squares of y_i ± σ_i on the rows `f_i` of basis values. `None` with fewer
/// points than coefficients, rows of unequal length, a σ that is not positive and finite, or a
/// basis that the points do not determine (a singular normal matrix).
pub fn fit_linear(rows: &[Vec<f64>], y: &[f64], sigma: &[f64]) -> Option<LinearFit> {
    let k = rows.len();
    let p = rows.first()?.len();
    if p == 0 || k < p || y.len() != k || sigma.len() != k || rows.iter().any(|r| r.len() != p) {
        return None;
    }
    if sigma.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
        return None;
    }
    // Each row divided by its σ: the normal matrix is AᵀA of the scaled rows.
    let a = DMatrix::from_fn(k, p, |i, j| rows[i][j] / sigma[i]);
    let b = DVector::from_fn(k, |i, _| y[i] / sigma[i]);
    let ata = a.transpose() * &a;
    // Equilibrate so the pivot test is scale-free (a basis of 1/N² is small next to 1).
    let d: Vec<f64> = (0..p).map(|j| ata[(j, j)].sqrt()).collect();
    if d.iter().any(|v| !(v.is_finite() && *v > 0.0)) {
        return None;
    }
    let scaled = DMatrix::from_fn(p, p, |i, j| ata[(i, j)] / (d[i] * d[j]));
    let chol = nalgebra::Cholesky::new(scaled)?;
    let l = chol.l();
    let min_pivot = (0..p).map(|j| l[(j, j)]).fold(f64::INFINITY, f64::min);
    if min_pivot < 1e-7 {
        return None;
    }
    let inv_scaled = chol.inverse();
    let cov_m = DMatrix::from_fn(p, p, |i, j| inv_scaled[(i, j)] / (d[i] * d[j]));
    let coef_v = &cov_m * (a.transpose() * &b);
    let resid = &a * &coef_v - &b;
    Some(LinearFit {
        coef: coef_v.iter().copied().collect(),
        cov: (0..p)
            .map(|i| (0..p).map(|j| cov_m[(i, j)]).collect())
            .collect(),
        chi2: resid.norm_squared(),
        dof: k - p,
    })
}

/// The straight line y = a + b·x through (x_i, y_i ± σ_i) ([`fit_linear`] on the rows [1, x]).
pub fn fit_line(x: &[f64], y: &[f64], sigma: &[f64]) -> Option<LinearFit> {
    let rows: Vec<Vec<f64>> = x.iter().map(|&v| vec![1.0, v]).collect();
    fit_linear(&rows, y, sigma)
}

/// The fit of y against a law, with the value it gives at `n_at`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrendFit {
    /// The law.
    pub law: Law,
    /// The fitted model.
    pub fit: LinearFit,
    /// N the fit is evaluated at (∞ for a law's limit).
    pub n_at: f64,
    /// The fitted y at `n_at`, with its error scaled by the Birge ratio ([`LinearFit::at_scaled`]).
    pub value: f64,
    /// That error.
    pub value_err: f64,
}

/// Fit y(N) ± σ to `law` and evaluate at `n_at` (`f64::INFINITY`: the law's limit, `None` for
/// [`Law::LnN`]). `None` as [`fit_linear`].
pub fn fit_trend(law: Law, ns: &[f64], y: &[f64], sigma: &[f64], n_at: f64) -> Option<TrendFit> {
    let rows: Vec<Vec<f64>> = ns.iter().map(|&n| law.basis(n)).collect();
    let fit = fit_linear(&rows, y, sigma)?;
    let f_at = if n_at.is_infinite() {
        law.basis_at_infinity()?
    } else {
        law.basis(n_at)
    };
    let (value, value_err) = fit.at_scaled(&f_at);
    Some(TrendFit {
        law,
        fit,
        n_at,
        value,
        value_err,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_points_give_the_line_through_them() {
        let f = fit_line(&[1.0, 3.0], &[5.0, 1.0], &[0.1, 0.2]).unwrap();
        assert!((f.coef[0] - 7.0).abs() < 1e-13 && (f.coef[1] + 2.0).abs() < 1e-13);
        assert_eq!(f.dof, 0);
        assert!(f.chi2 < 1e-20 && f.chi2_per_dof().is_nan() && f.p_value().is_nan());
    }

    #[test]
    fn degenerate_input_is_refused() {
        assert!(fit_line(&[1.0], &[1.0], &[1.0]).is_none());
        assert!(fit_line(&[2.0, 2.0, 2.0], &[1.0, 2.0, 3.0], &[1.0; 3]).is_none());
        assert!(fit_line(&[1.0, 2.0], &[1.0, 2.0], &[1.0, 0.0]).is_none());
        assert!(fit_line(&[1.0, 2.0], &[1.0, 2.0], &[1.0, f64::NAN]).is_none());
        assert!(fit_trend(Law::LnN, &[4.0, 8.0], &[1.0, 2.0], &[1.0; 2], f64::INFINITY).is_none());
        // Three coefficients from two points.
        assert!(fit_trend(Law::InverseN2, &[4.0, 8.0], &[1.0, 2.0], &[1.0; 2], 9.0).is_none());
    }
}
