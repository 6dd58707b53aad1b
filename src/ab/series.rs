//! Exact Taylor series of A(g), B(g) at g = 0 (`eq:A power series`, `eq:B power series`) to any
//! order, by power-series arithmetic, and the radius of convergence read off the coefficients.
//!
//! Substituting A = Σ Aₙgⁿ, B = Σ Bₙgⁿ into `eq:A,B 1` and `eq:A,B 2`, the coefficient of gⁿ is
//! linear in (Aₙ, Bₙ) with the g = 0 Jacobian J₀ (the term c₁g√A only brings in √A up to order
//! n − 1). So each order is one 2×2 solve: evaluate the order-n coefficients of both equations
//! with Aₙ = Bₙ = 0, which gives the residual r, then (Aₙ, Bₙ) = −J₀⁻¹ r. Only the new
//! coefficient of each product is computed per order, so order K costs O(K²).

use super::{derivatives, residual, C1};
use crate::error::{Error, Param, Range, Reached, Result};
use serde::Serialize;

/// Highest series order the tool accepts. The coefficients grow like |g_c|⁻ⁿ with
/// |g_c| ≈ 0.559, so f64 would overflow only near n ≈ 1200; 1000 leaves room.
pub const MAX_ORDER: usize = 1000;

/// What to compute.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeriesParams {
    /// Highest order K (coefficients A₀ … A_K).
    pub order: usize,
}

impl Default for SeriesParams {
    /// Order 4, as in the paper (its series stop at O(g⁴), so the coefficients shown are A₀…A₃;
    /// order 4 keeps one more term).
    fn default() -> Self {
        SeriesParams { order: 4 }
    }
}

impl SeriesParams {
    /// Check 1 ≤ order ≤ [`MAX_ORDER`].
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `order` and its range.
    pub fn validate(&self) -> Result<()> {
        if self.order == 0 || self.order > MAX_ORDER {
            return Err(Error::bad(
                Param::Order,
                self.order,
                Range::Between {
                    lo: 1,
                    hi: MAX_ORDER as u64,
                },
            ));
        }
        Ok(())
    }
}

/// Taylor coefficients of A(g) and B(g) at g = 0, with the estimated radius of convergence.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AbSeries {
    /// A₀ … A_K.
    #[serde(rename = "A")]
    pub a: Vec<f64>,
    /// B₀ … B_K.
    #[serde(rename = "B")]
    pub b: Vec<f64>,
    /// Radius of convergence estimated from the coefficients (Domb–Sykes) up to order
    /// `radius_order`; `None` if the estimate has not settled there.
    pub radius: Option<f64>,
    /// Highest coefficient used for `radius`: max(order, [`RADIUS_ORDER`]). The ratios only
    /// reach their asymptotic form past order ~30 (the estimate is 0.136 at order 20 and within
    /// 2e-4 of the fold's |g| = 0.5593 at order 40), so the estimate does not depend on the
    /// order asked for.
    pub radius_order: usize,
}

/// Lowest order used for the radius estimate.
pub const RADIUS_ORDER: usize = 100;

impl AbSeries {
    /// Compute the series to `params.order`, starting from the physical root (a0, b0) at g = 0.
    ///
    /// # Errors
    /// [`Error::Invalid`] for an order outside its range; [`Error::NotConverged`] if
    /// (a0, b0) is not a regular root at g = 0.
    pub fn compute(params: SeriesParams, a0: f64, b0: f64) -> Result<Self> {
        params.validate()?;
        let r = residual(a0, b0, 0.0);
        let d = derivatives(a0, b0, 0.0);
        if r[0].abs().max(r[1].abs()) > 1e-12 || d.det.abs() < 1e-12 || a0 <= 0.0 {
            // The caller should start from the physical root at g = 0 (`Branch::solve(0.0)`).
            return Err(Error::not_converged(
                "(A, B) series",
                Reached::BadStart {
                    a0,
                    b0,
                    residual: [r[0], r[1]],
                    det: d.det,
                },
            ));
        }
        let k = params.order.max(RADIUS_ORDER);
        let mut s = Products::new(k, a0, b0);
        // J0 = ∂(F1, F2)/∂(A, B) at g = 0.
        let (j11, j12, j21, j22) = (d.f1[0], d.f1[1], d.f2[0], d.f2[1]);
        for n in 1..=k {
            s.set(n, 0.0, 0.0);
            let (r1, r2) = s.residual(n);
            // (Aₙ, Bₙ) = −J0⁻¹ (r1, r2)
            let an = -(j22 * r1 - j12 * r2) / d.det;
            let bn = -(-j21 * r1 + j11 * r2) / d.det;
            s.set(n, an, bn);
        }
        let radius = domb_sykes(&s.a);
        let m = params.order + 1;
        s.a.truncate(m);
        s.b.truncate(m);
        Ok(AbSeries {
            a: s.a,
            b: s.b,
            radius,
            radius_order: k,
        })
    }

    /// Σ Aₙgⁿ and Σ Bₙgⁿ (Horner).
    pub fn eval(&self, g: f64) -> (f64, f64) {
        let h = |c: &[f64]| c.iter().rev().fold(0.0, |acc, &x| acc * g + x);
        (h(&self.a), h(&self.b))
    }

    /// The series truncated to order `order` (≤ its own), evaluated at g.
    pub fn eval_to(&self, order: usize, g: f64) -> (f64, f64) {
        let m = (order + 1).min(self.a.len());
        let h = |c: &[f64]| c[..m].iter().rev().fold(0.0, |acc, &x| acc * g + x);
        (h(&self.a), h(&self.b))
    }
}

/// Coefficients of A, B and of every product in F1, F2, built order by order.
struct Products {
    a: Vec<f64>,
    b: Vec<f64>,
    /// √A
    s: Vec<f64>,
    aa: Vec<f64>,
    ab: Vec<f64>,
    bb: Vec<f64>,
    aab: Vec<f64>,
    abb: Vec<f64>,
    aabb: Vec<f64>,
}

/// Coefficient n of the Cauchy product x·y, from coefficients 0..=n of both.
fn cauchy(x: &[f64], y: &[f64], n: usize) -> f64 {
    (0..=n).map(|i| x[i] * y[n - i]).sum()
}

impl Products {
    fn new(k: usize, a0: f64, b0: f64) -> Self {
        let z = || vec![0.0; k + 1];
        let mut p = Products {
            a: z(),
            b: z(),
            s: z(),
            aa: z(),
            ab: z(),
            bb: z(),
            aab: z(),
            abb: z(),
            aabb: z(),
        };
        p.s[0] = a0.sqrt();
        p.set(0, a0, b0);
        p
    }

    /// Set Aₙ, Bₙ and refresh coefficient n of every product (lower ones are final).
    fn set(&mut self, n: usize, an: f64, bn: f64) {
        self.a[n] = an;
        self.b[n] = bn;
        self.aa[n] = cauchy(&self.a, &self.a, n);
        self.ab[n] = cauchy(&self.a, &self.b, n);
        self.bb[n] = cauchy(&self.b, &self.b, n);
        self.aab[n] = cauchy(&self.aa, &self.b, n);
        self.abb[n] = cauchy(&self.a, &self.bb, n);
        self.aabb[n] = cauchy(&self.aa, &self.bb, n);
        if n >= 1 {
            // (√A)² = A: sₙ = (Aₙ − Σ_{k=1}^{n−1} s_k s_{n−k}) / (2 s₀)
            let inner: f64 = (1..n).map(|i| self.s[i] * self.s[n - i]).sum();
            self.s[n] = (an - inner) / (2.0 * self.s[0]);
        }
    }

    /// Coefficient n ≥ 1 of F1 and F2 with the current coefficients.
    fn residual(&self, n: usize) -> (f64, f64) {
        // F1 = 8A − 1 + 10AB − B − c₁ g √A
        let f1 = 8.0 * self.a[n] + 10.0 * self.ab[n] - self.b[n] - C1 * self.s[n - 1];
        // F2 = 1 + 2B + 20AB − 20A²B + B² + 12AB² − 20A²B²
        let f2 = 2.0 * self.b[n] + 20.0 * self.ab[n] - 20.0 * self.aab[n]
            + self.bb[n]
            + 12.0 * self.abb[n]
            - 20.0 * self.aabb[n];
        (f1, f2)
    }
}

/// Domb–Sykes estimate of the radius of convergence. For a dominant algebraic singularity at g_c,
/// cₙ/cₙ₋₁ = (1/g_c)(1 − (1 + α)/n + O(1/n²)): a smooth function of 1/n. Extrapolating the last
/// three ratios to 1/n = 0 by a quadratic in 1/n (Lagrange) gives 1/g_c; the radius is |g_c|.
/// The estimate is kept only if the same extrapolation one and two orders lower agrees to 1e-3
/// (otherwise the ratios are not yet asymptotic and the number would mean nothing).
fn domb_sykes(c: &[f64]) -> Option<f64> {
    let at = |k: usize| -> Option<f64> {
        if k < 4 {
            return None;
        }
        let pts: Vec<(f64, f64)> = (k - 2..=k)
            .map(|n| (1.0 / n as f64, c[n] / c[n - 1]))
            .collect();
        // Lagrange interpolation at x = 0.
        let inv: f64 = (0..3)
            .map(|i| {
                let w: f64 = (0..3)
                    .filter(|&j| j != i)
                    .map(|j| pts[j].0 / (pts[j].0 - pts[i].0))
                    .product();
                w * pts[i].1
            })
            .sum();
        // A normal double: finite and not zero (1/subnormal would overflow anyway).
        inv.is_normal().then(|| 1.0 / inv.abs())
    };
    let k = c.len() - 1;
    let r = at(k)?;
    let settled = (1..=2).all(|d| k >= d && at(k - d).is_some_and(|x| (x / r - 1.0).abs() < 1e-3));
    settled.then_some(r)
}
