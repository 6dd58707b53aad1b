//! The first-order theory a command compares against, built once per command and passed by
//! reference: the physical branch of `eq:A,B 1`, `eq:A,B 2` (its A(g), B(g), falling back to
//! "A alone", B = 0 beyond the fold where a fit needs a start), the paper's `eq:B theory`
//! (the series to g³ at the g = 0 root), the S-form prediction `eq:S_n`, and the paper's
//! footnote values of f(θ).

use crate::ab::{AbPoint, AbSeries, Branch, SeriesParams};
use crate::error::Result;

/// The paper's angles of the rays, degrees (the simulation's figures and its footnote).
pub use crate::lattice::PAPER_ANGLES;

/// The paper's footnote: f(θ) = B_fit(θ)/B_theory found by its simulation at the angles
/// [`PAPER_ANGLES`] (0°, 15°, 30°, 45°).
pub const PAPER_F_THETA: [f64; 4] = [-0.40, 1.35, 2.75, 3.40];

/// Order of the paper's `eq:B theory` series (to g³), the B_theory of f(θ) = B_fit/B_theory.
pub const B_THEORY_ORDER: usize = 3;

/// The theory of one command: the branch, its g = 0 root and the paper's series of B.
#[derive(Debug, Clone)]
pub struct Theory {
    branch: Branch,
    root0: AbPoint,
    b_series: AbSeries,
}

impl Theory {
    /// Tabulate the branch and the order-3 series at its g = 0 root.
    ///
    /// # Errors
    /// As [`Branch::new`], [`Branch::solve`] and [`AbSeries::compute`].
    pub fn new() -> Result<Self> {
        let branch = Branch::new()?;
        let root0 = branch.solve(0.0)?;
        let b_series = AbSeries::compute(
            SeriesParams {
                order: B_THEORY_ORDER,
            },
            root0.a,
            root0.b,
        )?;
        Ok(Theory {
            branch,
            root0,
            b_series,
        })
    }

    /// The tabulated branch (for solvers that take one).
    pub fn branch(&self) -> &Branch {
        &self.branch
    }

    /// The root at g = 0.
    pub fn root0(&self) -> AbPoint {
        self.root0
    }

    /// (A, B) on the branch at g.
    ///
    /// # Errors
    /// As [`Branch::solve`] (g beyond the folds).
    pub fn ab(&self, g: f64) -> Result<AbPoint> {
        self.branch.solve(g)
    }

    /// (A, B) on the branch, (NaN, NaN) beyond the fold: the theory columns of a scan.
    pub fn ab_or_nan(&self, g: f64) -> (f64, f64) {
        self.branch
            .solve(g)
            .map_or((f64::NAN, f64::NAN), |p| (p.a, p.b))
    }

    /// The start of an S_n fit: (A, B) on the branch, or ("A alone", 0) beyond the fold.
    pub fn fit_start(&self, g: f64) -> (f64, f64) {
        self.branch
            .solve(g)
            .map(|p| (p.a, p.b))
            .unwrap_or((crate::ab::a_alone(g), 0.0))
    }

    /// The paper's B_theory (`eq:B theory`, the series to g³), the denominator of f(θ).
    pub fn b_theory(&self, g: f64) -> f64 {
        self.b_series.eval(g).1
    }

    /// The S-form prediction `eq:S_n` with (A, B) from the branch at g.
    ///
    /// # Errors
    /// As [`Theory::ab`].
    pub fn s_form(&self, g: f64, n: f64, n_max: f64) -> Result<f64> {
        let p = self.ab(g)?;
        Ok(crate::fit::s_form(p.a, p.b, n, n_max))
    }

    /// `eq:S_n` at g on `points + 1` log-spaced n from 1 to `n_max`, as (n, S), with (A, B)
    /// solved once.
    ///
    /// # Errors
    /// As [`Theory::ab`].
    pub fn s_form_curve(&self, g: f64, n_max: f64, points: usize) -> Result<Vec<(f64, f64)>> {
        let p = self.ab(g)?;
        Ok((0..=points)
            .map(|i| {
                let n = (n_max.ln() * i as f64 / points as f64).exp();
                (n, crate::fit::s_form(p.a, p.b, n, n_max))
            })
            .collect())
    }

    /// A(g), B(g) on `points + 1` equally spaced g from 0 to min(`g_max`, upper fold), as
    /// (g, A, B); points where the branch has no root are left out.
    pub fn ab_curve(&self, g_max: f64, points: usize) -> Vec<(f64, f64, f64)> {
        let hi = g_max.min(self.branch.upper_fold().g);
        (0..=points)
            .map(|i| hi * i as f64 / points as f64)
            .filter_map(|g| self.branch.solve(g).ok().map(|p| (g, p.a, p.b)))
            .collect()
    }
}
