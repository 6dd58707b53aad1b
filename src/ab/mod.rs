//! The constants A(g), B(g) of the paper's two-point approximation (`eq:ODE sol`): the equations
//! `eq:A,B 1` and `eq:A,B 2`, their derivatives, the physical branch with its two folds
//! ([`branch`]), the exact Taylor series at g = 0 ([`series`]) and the small-q constant
//! "A alone" (`eq:A alone`).
//!
//! Written out, with c₁ = 16/√(3π):
//!
//! ```text
//! F1(A, B; g) = (8A − 1) + (10A − 1)B − c₁ g √A                        (eq:A,B 1)
//! F2(A, B)    = (1 + 8A + B + 12AB − 20A²B)(1 + B) − 8A
//!             = 1 + (2 + 20A − 20A²) B + (1 + 12A − 20A²) B²           (eq:A,B 2)
//! ```
//!
//! F2 is quadratic in B and F1 is linear in g, so the solution set is also the explicit curve
//! A ↦ (B₊(A), g(A)) ([`explicit_branch_point`]); the tests use that as an independent route to the
//! roots the Newton continuation finds.

pub mod branch;
pub mod series;

pub use branch::{Branch, Fold};
pub use series::{AbSeries, SeriesParams};

use serde::Serialize;

/// c₁ = 16/√(3π), the coefficient of g√A in `eq:A,B 1`.
pub const C1: f64 = 5.211_760_126_964_479;

/// Low part of c₁ in double-double: c₁ = C1 + C1_LO to ~1e-32 (from mpmath at 50 digits).
const C1_LO: f64 = 2.849_686_004_323_866e-16;

/// Residuals (F1, F2) of `eq:A,B 1` and `eq:A,B 2` at (A, B; g), evaluated in double-double
/// arithmetic and rounded once. The terms of F1 are O(1) and cancel to 0 at a root, so a plain
/// f64 evaluation carries an absolute error ~1e-16; near the lower fold (where the relative
/// condition number |dA/dg|/A reaches 1e3 and more) that alone would cost 1e-12 in A. With the
/// residual exact to rounding, Newton converges to the root of the system for the given doubles.
/// Requires A ≥ 0.
pub fn residual(a: f64, b: f64, g: f64) -> [f64; 2] {
    use dd::Dd;
    let (a, bb, g) = (Dd::from(a), Dd::from(b), Dd::from(g));
    let one = Dd::from(1.0);
    let sqrt_a = Dd::sqrt_of(a.hi);
    let c1 = Dd { hi: C1, lo: C1_LO };
    let f1 = a * 8.0 - one + (a * 10.0 - one) * bb - c1 * g * sqrt_a;
    let aa = a * a;
    let f2 =
        one + (Dd::from(2.0) + a * 20.0 - aa * 20.0) * bb + (one + a * 12.0 - aa * 20.0) * bb * bb;
    [f1.to_f64(), f2.to_f64()]
}

/// Double-double arithmetic (an unevaluated sum hi + lo with |lo| ≤ ulp(hi)/2), just enough for
/// [`residual`]: Knuth's two-sum and the FMA two-product.
mod dd {
    use std::ops::{Add, Mul, Sub};

    #[derive(Debug, Clone, Copy)]
    pub struct Dd {
        pub hi: f64,
        pub lo: f64,
    }

    fn two_sum(a: f64, b: f64) -> (f64, f64) {
        let s = a + b;
        let bb = s - a;
        (s, (a - (s - bb)) + (b - bb))
    }

    fn quick(hi: f64, lo: f64) -> Dd {
        let s = hi + lo;
        Dd {
            hi: s,
            lo: lo - (s - hi),
        }
    }

    impl From<f64> for Dd {
        fn from(x: f64) -> Self {
            Dd { hi: x, lo: 0.0 }
        }
    }

    impl Dd {
        /// √x for a double x ≥ 0: s + (x − s²)/(2s), with x − s² exact by FMA.
        pub fn sqrt_of(x: f64) -> Dd {
            let s = x.sqrt();
            // s = √x ≥ 0: s <= 0 is s = 0.
            if s <= 0.0 {
                return Dd::from(0.0);
            }
            let r = -s.mul_add(s, -x);
            quick(s, r / (2.0 * s))
        }

        pub fn to_f64(self) -> f64 {
            self.hi + self.lo
        }
    }

    impl Add for Dd {
        type Output = Dd;
        fn add(self, o: Dd) -> Dd {
            let (s, e) = two_sum(self.hi, o.hi);
            quick(s, e + self.lo + o.lo)
        }
    }

    impl Sub for Dd {
        type Output = Dd;
        fn sub(self, o: Dd) -> Dd {
            self + Dd {
                hi: -o.hi,
                lo: -o.lo,
            }
        }
    }

    impl Mul for Dd {
        type Output = Dd;
        fn mul(self, o: Dd) -> Dd {
            let p = self.hi * o.hi;
            let e = self.hi.mul_add(o.hi, -p);
            quick(p, e + self.hi * o.lo + self.lo * o.hi)
        }
    }

    impl Mul<f64> for Dd {
        type Output = Dd;
        fn mul(self, o: f64) -> Dd {
            self * Dd::from(o)
        }
    }
}

/// Residuals (F1, F2) in plain f64 arithmetic (the reference form of the equations; tests
/// compare it with [`residual`]). Requires A ≥ 0.
pub fn residual_f64(a: f64, b: f64, g: f64) -> [f64; 2] {
    let f1 = (8.0 * a - 1.0) + (10.0 * a - 1.0) * b - C1 * g * a.sqrt();
    let f2 = 1.0 + (2.0 + 20.0 * a - 20.0 * a * a) * b + (1.0 + 12.0 * a - 20.0 * a * a) * b * b;
    [f1, f2]
}

/// First and second derivatives of (F1, F2) at a point, in the order the continuation and the
/// fold solver need them.
#[derive(Debug, Clone, Copy)]
pub struct Derivatives {
    /// ∂F1/∂A, ∂F1/∂B, ∂F1/∂g.
    pub f1: [f64; 3],
    /// ∂F2/∂A, ∂F2/∂B, ∂F2/∂g (= 0).
    pub f2: [f64; 3],
    /// det J = ∂F1/∂A ∂F2/∂B − ∂F1/∂B ∂F2/∂A, the Jacobian in (A, B) at fixed g.
    pub det: f64,
    /// ∂(det J)/∂A, ∂(det J)/∂B, ∂(det J)/∂g.
    pub det_grad: [f64; 3],
}

/// Analytic derivatives of the (A, B) system at (A, B; g), A > 0.
pub fn derivatives(a: f64, b: f64, g: f64) -> Derivatives {
    let sa = a.sqrt();
    let f1a = 8.0 + 10.0 * b - C1 * g / (2.0 * sa);
    let f1b = 10.0 * a - 1.0;
    let f1g = -C1 * sa;
    let f1aa = C1 * g / (4.0 * a * sa);
    let f1ab = 10.0;
    let f1ag = -C1 / (2.0 * sa);

    let f2a = (20.0 - 40.0 * a) * b + (12.0 - 40.0 * a) * b * b;
    let f2b = (2.0 + 20.0 * a - 20.0 * a * a) + 2.0 * (1.0 + 12.0 * a - 20.0 * a * a) * b;
    let f2aa = -40.0 * b - 40.0 * b * b;
    let f2ab = (20.0 - 40.0 * a) + 2.0 * (12.0 - 40.0 * a) * b;
    let f2bb = 2.0 * (1.0 + 12.0 * a - 20.0 * a * a);

    let det = f1a * f2b - f1b * f2a;
    // F1_BB = 0 and F2 does not depend on g.
    let det_a = f1aa * f2b + f1a * f2ab - f1ab * f2a - f1b * f2aa;
    let det_b = f1ab * f2b + f1a * f2bb - f1b * f2ab;
    let det_g = f1ag * f2b;
    Derivatives {
        f1: [f1a, f1b, f1g],
        f2: [f2a, f2b, 0.0],
        det,
        det_grad: [det_a, det_b, det_g],
    }
}

/// "A alone" (`eq:A alone`): the constant of the small-q form `eq:Gamma small q expnsn` matched to
/// the boundary condition `eq:large q BC` without B,
/// A = 1/8 + (2/(3π)) g² + (g/√(6π)) √(1 + (8/(3π)) g²).
pub fn a_alone(g: f64) -> f64 {
    use std::f64::consts::PI;
    0.125
        + 2.0 / (3.0 * PI) * g * g
        + g / (6.0 * PI).sqrt() * (1.0 + 8.0 / (3.0 * PI) * g * g).sqrt()
}

/// The solution set of `eq:A,B 2` and `eq:A,B 1` parametrised by A: B₊(A), the root of the
/// quadratic F2 that passes through the physical point at g = 0, and the g that makes F1 vanish.
///
/// B₊ = −2 / (b + √(b² − 4c)) with b = 2 + 20A − 20A², c = 1 + 12A − 20A² (the stable form of
/// (−b + √(b² − 4c)) / 2c), and g = ((8A − 1) + (10A − 1)B₊) / (c₁√A). Returns `None` where the
/// discriminant is negative or A ≤ 0.
pub fn explicit_branch_point(a: f64) -> Option<AbPoint> {
    if a.is_nan() || a <= 0.0 {
        return None;
    }
    let bq = 2.0 + 20.0 * a - 20.0 * a * a;
    let cq = 1.0 + 12.0 * a - 20.0 * a * a;
    let disc = bq * bq - 4.0 * cq;
    let denom = bq + disc.sqrt();
    // A zero (or subnormal) denominator gives no finite B.
    if disc < 0.0 || denom.abs() < f64::MIN_POSITIVE {
        return None;
    }
    let b = -2.0 / denom;
    let g = ((8.0 * a - 1.0) + (10.0 * a - 1.0) * b) / (C1 * a.sqrt());
    Some(AbPoint { g, a, b })
}

/// One point (g, A, B) of the solution set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AbPoint {
    /// Coupling g.
    pub g: f64,
    /// A(g).
    pub a: f64,
    /// B(g).
    pub b: f64,
}

/// One row of the `ab` table: the roots on the physical branch, the Taylor series at the chosen
/// order, and "A alone".
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AbRow {
    /// Coupling g.
    pub g: f64,
    /// A from the roots of `eq:A,B 1`, `eq:A,B 2` on the physical branch.
    #[serde(rename = "A")]
    pub a: f64,
    /// B from the roots.
    #[serde(rename = "B")]
    pub b: f64,
    /// A from its Taylor series at g = 0 (`eq:A power series`) to the table's order.
    #[serde(rename = "A_series")]
    pub a_series: f64,
    /// B from its Taylor series (`eq:B power series`).
    #[serde(rename = "B_series")]
    pub b_series: f64,
    /// `eq:A alone`.
    #[serde(rename = "A_alone")]
    pub a_alone: f64,
}

/// The `ab` table for a list of couplings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AbTable {
    /// One row per requested g, in the order given.
    pub points: Vec<AbRow>,
    /// Order of the series columns.
    pub series_order: usize,
    /// g at the upper fold, where the branch ends.
    pub g_fold: f64,
}

impl AbTable {
    /// Roots, series and "A alone" at every g.
    ///
    /// # Errors
    /// The first g that is not finite or lies beyond the branch ([`crate::Error::Invalid`],
    /// [`crate::Error::BeyondBranch`]); an order outside its range.
    pub fn compute(branch: &Branch, gs: &[f64], order: usize) -> crate::Result<Self> {
        let root0 = branch.solve(0.0)?;
        let series = AbSeries::compute(SeriesParams { order }, root0.a, root0.b)?;
        let points = gs
            .iter()
            .map(|&g| {
                let p = branch.solve(g)?;
                let (a_series, b_series) = series.eval(g);
                Ok(AbRow {
                    g,
                    a: p.a,
                    b: p.b,
                    a_series,
                    b_series,
                    a_alone: a_alone(g),
                })
            })
            .collect::<crate::Result<Vec<_>>>()?;
        Ok(AbTable {
            points,
            series_order: order,
            g_fold: branch.upper_fold().g,
        })
    }
}

/// The curves of the paper's figure "A and B as functions of g" (`fig:A B plot`): the branch up
/// to its fold and the series at a low and a high order, sampled on the same g grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AbFigure {
    /// Branch roots, from g = 0 to the fold (inclusive).
    pub branch: Vec<AbPoint>,
    /// The series at `low_order` on the same g.
    pub series_low: Vec<AbPoint>,
    /// The series at `high_order` on the same g.
    pub series_high: Vec<AbPoint>,
    /// Order of `series_low` (the paper's is 4).
    pub low_order: usize,
    /// Order of `series_high`.
    pub high_order: usize,
    /// The upper fold.
    pub fold: Fold,
    /// The series' estimated radius of convergence.
    pub radius: Option<f64>,
}

impl AbFigure {
    /// Sample `n` points from g = 0 to the fold.
    ///
    /// # Errors
    /// As [`AbTable::compute`]; `n < 2` is [`crate::Error::Invalid`].
    pub fn compute(
        branch: &Branch,
        n: usize,
        low_order: usize,
        high_order: usize,
    ) -> crate::Result<Self> {
        if n < 2 {
            return Err(crate::Error::bad(
                crate::error::Param::Points,
                n,
                crate::error::Range::AtLeast(2),
            ));
        }
        crate::sysinfo::check_fits(crate::error::Param::Points, n, |m| {
            m as u128 * crate::sysinfo::BYTES_PER_POINT
        })?;
        let fold = branch.upper_fold();
        let root0 = branch.solve(0.0)?;
        let order = low_order.max(high_order);
        let series = AbSeries::compute(SeriesParams { order }, root0.a, root0.b)?;
        let mut out = AbFigure {
            branch: Vec::with_capacity(n),
            series_low: Vec::with_capacity(n),
            series_high: Vec::with_capacity(n),
            low_order,
            high_order,
            fold,
            radius: series.radius,
        };
        for i in 0..n {
            // Denser near the fold, where A(g) turns vertical: g = g_f (1 − (1 − i/(n−1))²).
            let u = 1.0 - i as f64 / (n - 1) as f64;
            let g = fold.g * (1.0 - u * u);
            let p = branch.solve(g)?;
            out.branch.push(p);
            let (a, b) = series.eval_to(low_order, g);
            out.series_low.push(AbPoint { g, a, b });
            let (a, b) = series.eval_to(high_order, g);
            out.series_high.push(AbPoint { g, a, b });
        }
        Ok(out)
    }
}

/// Where a truncated series agrees with the roots: the interval around g = 0 on which both
/// |A_series − A|/|A| and |B_series − B|/|B| stay at or below `tol`, measured on a grid of step
/// 0.001 against [`Branch::solve`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SeriesTrust {
    /// Relative tolerance.
    pub tol: f64,
    /// Smallest grid g (≤ 0) down to which the series stays within `tol`.
    pub g_min: f64,
    /// Largest grid g (≥ 0) up to which the series stays within `tol`.
    pub g_max: f64,
}

impl SeriesTrust {
    /// Measure the interval for the series truncated at `order`.
    ///
    /// # Errors
    /// Solver errors from [`Branch::solve`] (not expected on the grid, which stays inside the
    /// branch).
    pub fn measure(
        branch: &Branch,
        series: &AbSeries,
        order: usize,
        tol: f64,
    ) -> crate::Result<Self> {
        let err = |g: f64| -> crate::Result<f64> {
            let p = branch.solve(g)?;
            let (a, b) = series.eval_to(order, g);
            Ok(((a - p.a) / p.a).abs().max(((b - p.b) / p.b).abs()))
        };
        let walk = |end: f64| -> crate::Result<f64> {
            let step = 1e-3 * end.signum();
            let mut last = 0.0;
            let mut i = 1;
            loop {
                let g = i as f64 * step;
                if g.abs() > end.abs() || err(g)? > tol {
                    return Ok(last);
                }
                last = g;
                i += 1;
            }
        };
        Ok(SeriesTrust {
            tol,
            g_min: walk(branch.lower_fold().g)?,
            g_max: walk(branch.upper_fold().g)?,
        })
    }
}
