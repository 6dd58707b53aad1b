//! How a measured quantity trends with the lattice size N: a weighted straight-line fit
//! y = a + b·x(N) with x = 1/N (a finite limit) or x = ln N (no limit), its χ² with the points'
//! own error bars, and the value it extrapolates to with an error from the fit's covariance.
//!
//! The fit is ordinary weighted least squares, solved in closed form (the 2×2 normal
//! equations). Whether a law fits is judged by χ²/dof and the probability of a χ² at least as
//! large (statrs' χ² distribution); where χ²/dof > 1 the errors of the extrapolation are scaled
//! by √(χ²/dof) (the Birge ratio), so that a law that fits badly does not also claim a small
//! error.

use serde::Serialize;
use statrs::distribution::{ChiSquared, ContinuousCDF};

/// The variable a trend is linear in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Law {
    /// y = a + b/N: y tends to a.
    InverseN,
    /// y = a + b ln N: y grows (or falls) without bound.
    LnN,
}

impl Law {
    /// x(N).
    pub fn x(self, n: f64) -> f64 {
        match self {
            Law::InverseN => 1.0 / n,
            Law::LnN => n.ln(),
        }
    }

    /// A short name: "1/N" or "ln N".
    pub fn name(self) -> &'static str {
        match self {
            Law::InverseN => "1/N",
            Law::LnN => "ln N",
        }
    }
}

/// A fitted line y = a + b·x.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LineFit {
    /// Intercept.
    pub a: f64,
    /// Slope.
    pub b: f64,
    /// Var(a), Var(b), Cov(a, b) from the points' errors (not scaled by χ²).
    pub var_a: f64,
    /// Var(b).
    pub var_b: f64,
    /// Cov(a, b).
    pub cov_ab: f64,
    /// Σ ((y − a − b x)/σ)².
    pub chi2: f64,
    /// Points − 2.
    pub dof: usize,
}

impl LineFit {
    /// χ²/dof (NaN with no degree of freedom).
    pub fn chi2_per_dof(&self) -> f64 {
        if self.dof == 0 {
            f64::NAN
        } else {
            self.chi2 / self.dof as f64
        }
    }

    /// P(χ²_dof ≥ χ²): small when the line does not describe the points within their errors
    /// (NaN with no degree of freedom).
    pub fn p_value(&self) -> f64 {
        match ChiSquared::new(self.dof as f64) {
            Ok(d) if self.dof > 0 => 1.0 - d.cdf(self.chi2),
            _ => f64::NAN,
        }
    }

    /// The line at x with its error from the covariance alone.
    pub fn at(&self, x: f64) -> (f64, f64) {
        let var = self.var_a + x * x * self.var_b + 2.0 * x * self.cov_ab;
        (self.a + self.b * x, var.max(0.0).sqrt())
    }

    /// [`LineFit::at`] with the error scaled by √(χ²/dof) where that exceeds 1.
    pub fn at_scaled(&self, x: f64) -> (f64, f64) {
        let (y, e) = self.at(x);
        let r = self.chi2_per_dof();
        (y, if r.is_finite() && r > 1.0 { e * r.sqrt() } else { e })
    }
}

/// The weighted least-squares line through (x_i, y_i ± σ_i). `None` with fewer than two
/// points, a σ that is not positive and finite, or all x equal.
pub fn fit_line(x: &[f64], y: &[f64], sigma: &[f64]) -> Option<LineFit> {
    let k = x.len();
    if k < 2 || y.len() != k || sigma.len() != k {
        return None;
    }
    if sigma.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
        return None;
    }
    if x.iter().all(|&v| v == x[0]) {
        return None;
    }
    let (mut s, mut sx, mut sy) = (0.0, 0.0, 0.0);
    for i in 0..k {
        let w = 1.0 / (sigma[i] * sigma[i]);
        s += w;
        sx += w * x[i];
        sy += w * y[i];
    }
    // Centred sums: Σw(x − x̄)² without the cancellation of s·Σwx² − (Σwx)².
    let xm = sx / s;
    let (mut sdd, mut sdy) = (0.0, 0.0);
    for i in 0..k {
        let w = 1.0 / (sigma[i] * sigma[i]);
        let d = x[i] - xm;
        sdd += w * d * d;
        sdy += w * d * y[i];
    }
    if sdd <= 0.0 || !sdd.is_finite() {
        return None;
    }
    let b = sdy / sdd;
    let a = sy / s - b * xm;
    let var_b = 1.0 / sdd;
    let var_a = 1.0 / s + xm * xm / sdd;
    let cov_ab = -xm / sdd;
    let chi2 = (0..k)
        .map(|i| ((y[i] - a - b * x[i]) / sigma[i]).powi(2))
        .sum();
    Some(LineFit {
        a,
        b,
        var_a,
        var_b,
        cov_ab,
        chi2,
        dof: k - 2,
    })
}

/// The fit of y against `law`'s x(N), with the value it gives at `n_at` (∞ allowed for
/// [`Law::InverseN`]: the intercept).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TrendFit {
    /// The law.
    pub law: Law,
    /// The line in x(N).
    pub line: LineFit,
    /// N the fit is evaluated at.
    pub n_at: f64,
    /// The fitted y at `n_at`, with its error scaled by the Birge ratio ([`LineFit::at_scaled`]).
    pub value: f64,
    /// That error.
    pub value_err: f64,
}

/// Fit y(N) ± σ against `law` and evaluate at `n_at` (`f64::INFINITY` means x = 0 for
/// [`Law::InverseN`]; for [`Law::LnN`] it gives `None`). `None` as [`fit_line`].
pub fn fit_trend(law: Law, ns: &[f64], y: &[f64], sigma: &[f64], n_at: f64) -> Option<TrendFit> {
    let x: Vec<f64> = ns.iter().map(|&n| law.x(n)).collect();
    let line = fit_line(&x, y, sigma)?;
    let x_at = if n_at.is_infinite() {
        match law {
            Law::InverseN => 0.0,
            Law::LnN => return None,
        }
    } else {
        law.x(n_at)
    };
    let (value, value_err) = line.at_scaled(x_at);
    Some(TrendFit {
        law,
        line,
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
        assert!((f.a - 7.0).abs() < 1e-13 && (f.b + 2.0).abs() < 1e-13);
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
    }
}
