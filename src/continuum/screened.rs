//! The continuum limit of the response-screened SCE (THEORY.md §9; derived in docs/theory.md,
//! "The screened continuum"), for conserved and white noise and d_c out-of-plane components.
//! With Λ = 1, S(k) = w(k)/(2Γ(k)) (w = k² conserved, 1 white) and ρ = 1/(1 + P):
//!
//! ```text
//! Γ(q) = q⁴ [ g + ∫_{|m|≤1+q} d²m ρ(m) sin⁴φ S(|q−m|) ],
//! P(m) = Π(m)/m⁴ = d_c ∫_{|a|≤1, |m−a|≤1} d²a a⁴ sin⁴α S(a) / (Γ(a) + Γ(|m−a|)),
//! ```
//!
//! φ the angle between q and m (the first integral runs over |q − m| ≤ 1), α that between a
//! and m. Only the bare kernel's angular integral closes ((3π/4) min(q,k)⁴, THEORY.md §3): it
//! is the first order's, used when the screening is off. Screened, both integrals are radial
//! Gauss panels × Gauss–Legendre in angle (the private `screened_quad` and `screened_geometry`),
//! the kernel kept in one piece (first order minus the screening's part cancels to a few per
//! cent where P is large). Γ lives on a uniform grid in ln q, P on one in ln m up to m = 2; the
//! iteration is Anderson ([`crate::numeric::Anderson`]) on the damped fixed point in ln Γ from
//! the first order's solution ([`super::ExactGamma`], white noise [`super::WhiteGamma`]). The
//! geometry of every 2-D rule (nodes, weights, the distances |q − m|, |m − a| and where each
//! falls on the grids) is fixed by the grid and built once; a sweep only forms the sums.
//!
//! Conserved noise is self-similar in Λ: Γ_Λ(q) = Γ₁(q/Λ) in the convention of
//! [`super::ExactGamma`], and on the disk lattice Γ_n ≈ n_max⁴ Γ(|n|/n_max). White noise is
//! not: as at first order only gΛ enters, Γ_Λ(q) = Λ³ Γ₁(q/Λ) at coupling gΛ (lattice units).

use super::screened_geometry::Setup;
use super::screened_quad::{Stencil, Uniform};
use crate::error::{Error, Param, Range, Reached, Result};
use crate::model::Noise;
use crate::numeric::{gauss_legendre, Anderson};
use rayon::prelude::*;
use serde::Serialize;
use std::f64::consts::PI;

/// The name errors give this solver.
pub const METHOD: &str = "screened continuum iteration";

/// Anderson's history depth: the plain damped sweep slows to a crawl (over 400 sweeps at white
/// noise with d_c = 6), where this converges in tens.
const ANDERSON_DEPTH: usize = 6;

/// One screened continuum problem (cut-off Λ = 1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScreenedProblem {
    /// Coupling g ≥ 0 (for white noise: gΛ).
    pub g: f64,
    /// The noise.
    pub noise: Noise,
    /// Out-of-plane components d_c ≥ 1 (Π carries the factor d_c).
    pub components: f64,
    /// The factor on Π (≥ 0): 1 is the screened SCE, 0 the first order (a check).
    pub screening: f64,
    /// The grid's smallest q (0 < q_min < 1).
    pub q_min: f64,
    /// Grid points per e-fold of q.
    pub per_efold: usize,
    /// Stop when max |ln T(Γ) − ln Γ| ≤ tol.
    pub tol: f64,
    /// Sweep cap.
    pub max_sweeps: usize,
}

impl ScreenedProblem {
    /// The screened SCE at coupling `g` with `noise`, one component, on the default grid
    /// (q_min = 1e-6, 16 points per e-fold, tol 1e-10).
    pub fn new(g: f64, noise: Noise) -> Self {
        ScreenedProblem {
            g,
            noise,
            components: 1.0,
            screening: 1.0,
            q_min: 1e-6,
            per_efold: 16,
            tol: 1e-10,
            max_sweeps: 400,
        }
    }

    /// Check every field.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the field.
    pub fn validate(&self) -> Result<()> {
        if !(self.g.is_finite() && self.g >= 0.0) {
            return Err(Error::bad(Param::G, self.g, Range::FiniteAtLeast(0.0)));
        }
        if !(self.components.is_finite() && self.components >= 1.0) {
            return Err(Error::bad(
                Param::Components,
                self.components,
                Range::FiniteAtLeast(1.0),
            ));
        }
        if !(self.screening.is_finite() && self.screening >= 0.0) {
            return Err(Error::bad(
                Param::Closure,
                self.screening,
                Range::FiniteAtLeast(0.0),
            ));
        }
        if !(self.q_min > 0.0 && self.q_min < 1.0) {
            return Err(Error::bad(
                Param::QMin,
                self.q_min,
                Range::Open { lo: 0.0, hi: 1.0 },
            ));
        }
        if !(self.tol > 0.0 && self.tol < 1.0) {
            return Err(Error::bad(
                Param::Tol,
                self.tol,
                Range::Open { lo: 0.0, hi: 1.0 },
            ));
        }
        if self.per_efold < 4 {
            return Err(Error::bad(Param::Points, self.per_efold, Range::AtLeast(4)));
        }
        Ok(())
    }
}

/// The screened continuum solution.
#[derive(Debug, Clone, Serialize)]
pub struct ScreenedGamma {
    /// The problem solved.
    pub problem: ScreenedProblem,
    /// Sweeps of the iteration.
    pub sweeps: usize,
    /// The last max |ln T(Γ) − ln Γ|.
    pub residual: f64,
    /// ln Γ on the grid in ln q.
    #[serde(skip)]
    ln_gamma: Uniform,
    /// P(m) = Π(m)/m⁴ on the grid in ln m (of the solution).
    #[serde(skip)]
    p: Uniform,
}

/// ln S at ln k from ln Γ there.
#[inline]
fn ln_s(noise: Noise, ln_k: f64, ln_g: f64) -> f64 {
    let w = match noise {
        Noise::Conserved => 2.0 * ln_k,
        Noise::White => 0.0,
    };
    w - std::f64::consts::LN_2 - ln_g
}

/// P(m) on the m grid for ln Γ `lg`.
fn bubble(p: &ScreenedProblem, s: &Setup, lg: &Uniform) -> Vec<f64> {
    s.bub
        .par_iter()
        .map(|r| {
            let mut total = 0.0;
            for i in 0..r.ln_r.len() {
                let la = r.ln_r[i];
                let lga = lg.read(&r.at_r[i]);
                let ga = lga.exp();
                let pre = r.wr[i] * (5.0 * la + ln_s(p.noise, la, lga)).exp();
                let mut inner = 0.0;
                for k in r.start[i]..r.start[i + 1] {
                    inner += r.wa[k] / (ga + lg.read(&r.at_d[k]).exp());
                }
                total += pre * inner;
            }
            p.components * total
        })
        .collect()
}

/// T(Γ) as ln T on the q grid at `nodes` (every node when `None`, NaN at the others): with
/// `rho` (the table of [`rho_of`]) the screened kernel by the 2-D rule, without it the first
/// order with its exact angular integral.
fn apply(
    p: &ScreenedProblem,
    s: &Setup,
    lg: &Uniform,
    rho: Option<&Uniform>,
    nodes: Option<&[usize]>,
) -> Vec<f64> {
    let n = lg.y.len();
    let value: Box<dyn Fn(usize) -> f64 + Sync> = match rho {
        Some(rho) => Box::new(move |i| {
            // The screened kernel in one piece: first order minus the screening's part
            // would cancel to a few per cent where P is large (white noise, P ~ m^{2η−2}).
            let r = &s.corr[i];
            let mut total = 0.0;
            for j in 0..r.ln_r.len() {
                let lm = r.ln_r[j];
                let mut a = 0.0;
                for k in r.start[j]..r.start[j + 1] {
                    let lk = r.ln_d[k];
                    a += r.wa[k] * ln_s(p.noise, lk, lg.read(&r.at_d[k])).exp();
                }
                total += r.wr[j] * (lm - rho.read(&r.at_r[j]).max(0.0)).exp() * a;
            }
            4.0 * lg.node(i) + (p.g + total).ln()
        }),
        None => {
            let (inner, outer) = first_order_integrals(p.noise, lg);
            Box::new(move |i| 4.0 * lg.node(i) + (p.g + 0.75 * PI * (inner[i] + outer[i])).ln())
        }
    };
    match nodes {
        None => (0..n).into_par_iter().map(&value).collect(),
        Some(nodes) => {
            let mut out = vec![f64::NAN; n];
            let vs: Vec<f64> = nodes.par_iter().map(|&i| value(i)).collect();
            for (&i, v) in nodes.iter().zip(vs) {
                out[i] = v;
            }
            out
        }
    }
}

/// The first order's two radial integrals on the grid, cumulative: ∫_{−∞}^t e^{4(s−t)} f and
/// ∫_t^0 f with f = e^{2t} S(e^t) (T = q⁴[g + (3π/4)(inner + outer)]).
fn first_order_integrals(noise: Noise, lg: &Uniform) -> (Vec<f64>, Vec<f64>) {
    let n = lg.y.len();
    let h = lg.h;
    let gl = gauss_legendre(6);
    let f = |t: f64| (2.0 * t + ln_s(noise, t, lg.at(t))).exp();
    let panel = |a: f64, w: &dyn Fn(f64) -> f64| -> f64 {
        gl.0.iter()
            .zip(&gl.1)
            .map(|(&x, &wx)| {
                let t = a + 0.5 * h * (x + 1.0);
                0.5 * h * wx * w(t) * f(t)
            })
            .sum()
    };
    let mut outer = vec![0.0; n];
    for i in (0..n - 1).rev() {
        outer[i] = outer[i + 1] + panel(lg.node(i), &|_| 1.0);
    }
    let mut inner = vec![0.0; n];
    let slope =
        2.0 + match noise {
            Noise::Conserved => 2.0,
            Noise::White => 0.0,
        } - lg.start_slope();
    inner[0] = f(lg.node(0)) / (4.0 + slope).max(0.5);
    for i in 0..n - 1 {
        let t1 = lg.node(i + 1);
        inner[i + 1] = (-4.0 * h).exp() * inner[i] + panel(lg.node(i), &|t| (4.0 * (t - t1)).exp());
    }
    (inner, outer)
}

/// One application of the map to ln Γ `lg`, the bubble then the kernel (screened) or the
/// first order's kernel alone: ln T at `nodes` (all when `None`, as [`apply`]).
fn transform(p: &ScreenedProblem, s: &Setup, lg: &Uniform, nodes: Option<&[usize]>) -> Vec<f64> {
    if p.screening > 0.0 {
        let pm = bubble(p, s, lg);
        apply(p, s, lg, Some(&rho_of(p, &s.m, &pm)), nodes)
    } else {
        apply(p, s, lg, None, nodes)
    }
}

/// ln(1 + P) on the m grid (ρ = 1/(1 + P) = e^{−table}), Π scaled by the screening factor.
fn rho_of(p: &ScreenedProblem, m: &Uniform, pm: &[f64]) -> Uniform {
    Uniform {
        t0: m.t0,
        h: m.h,
        y: pm
            .iter()
            .map(|&x| (x * p.screening).max(0.0).ln_1p())
            .collect(),
    }
}

/// The screened map T on trial functions: one bubble and one kernel sweep on the grid of a
/// problem, its geometry built once. What the two-point approximation's collocation evaluates
/// (Γ there is a closed form, not a grid solution).
pub struct ScreenedMap {
    problem: ScreenedProblem,
    setup: Setup,
}

impl ScreenedMap {
    /// The map of `p` (its g, noise, components, screening and grid; tol and sweeps unused).
    ///
    /// # Errors
    /// [`Error::Invalid`] for a bad field.
    pub fn new(p: ScreenedProblem) -> Result<Self> {
        p.validate()?;
        Ok(ScreenedMap {
            setup: Setup::new(p.q_min, p.per_efold),
            problem: p,
        })
    }

    /// The ln q of the grid's nodes, from below q_min up to 0.
    pub fn ln_q(&self) -> Vec<f64> {
        (0..self.setup.t.y.len())
            .map(|i| self.setup.t.node(i))
            .collect()
    }

    /// ln T(Γ) − ln Γ at each of `ln_q` (≤ 0; interpolated between nodes) for
    /// Γ = exp(`ln_gamma`(ln q)) at coupling `g` (the map's own g is not used). The bubble needs
    /// Γ everywhere, the kernel only at the nodes the interpolation reads: six per point.
    pub fn residual_at(&self, g: f64, ln_gamma: &dyn Fn(f64) -> f64, ln_q: &[f64]) -> Vec<f64> {
        let grid = &self.setup.t;
        let at: Vec<Stencil> = ln_q.iter().map(|&t| grid.stencil(t.min(0.0))).collect();
        let mut nodes: Vec<usize> = at.iter().flat_map(|st| grid.nodes(st)).collect();
        nodes.sort_unstable();
        nodes.dedup();
        let r = Uniform {
            y: self.residual_g(g, ln_gamma, Some(&nodes)),
            ..grid.clone()
        };
        at.iter().map(|st| r.read(st)).collect()
    }

    /// ln T(Γ) − ln Γ at every node for Γ = exp(`ln_gamma`(ln q)).
    pub fn residual(&self, ln_gamma: &dyn Fn(f64) -> f64) -> Vec<f64> {
        self.residual_g(self.problem.g, ln_gamma, None)
    }

    fn residual_g(
        &self,
        g: f64,
        ln_gamma: &dyn Fn(f64) -> f64,
        nodes: Option<&[usize]>,
    ) -> Vec<f64> {
        let p = &ScreenedProblem { g, ..self.problem };
        let mut lg = self.setup.t.clone();
        for i in 0..lg.y.len() {
            lg.y[i] = ln_gamma(lg.node(i));
        }
        let lt = transform(p, &self.setup, &lg, nodes);
        lt.iter().zip(&lg.y).map(|(t, x)| t - x).collect()
    }
}

impl ScreenedGamma {
    /// Solve `p` from the first order's solution: Anderson acceleration of the damped fixed
    /// point ln Γ ← ln Γ + ½(ln T(Γ) − ln Γ).
    ///
    /// # Errors
    /// [`Error::Invalid`] for a bad field; [`Error::NotConverged`] naming [`METHOD`] when the
    /// sweep cap is reached (seen with white noise at g = 0 and d_c ≥ 8, where the amplitude
    /// collapses) or the iterate turns non-finite.
    pub fn solve(p: ScreenedProblem) -> Result<Self> {
        p.validate()?;
        let setup = Setup::new(p.q_min, p.per_efold);
        let mut lg = setup.t.clone();
        match p.noise {
            Noise::Conserved => {
                let ex = super::ExactGamma::new(p.g, 1.0);
                for i in 0..lg.y.len() {
                    lg.y[i] = ex.ln_gamma(lg.node(i).exp().min(1.0));
                }
            }
            Noise::White => {
                let w = super::WhiteGamma::new(p.g, 1.0);
                for i in 0..lg.y.len() {
                    lg.y[i] = w.ln_gamma(lg.node(i).exp().min(1.0));
                }
            }
        }
        let mut residual = f64::INFINITY;
        let mut anderson = Anderson::new(ANDERSON_DEPTH);
        for sweep in 1..=p.max_sweeps {
            let lt = transform(&p, &setup, &lg, None);
            residual = lt
                .iter()
                .zip(&lg.y)
                .map(|(a, b)| (a - b).abs())
                .fold(
                    0.0,
                    |m: f64, x| if x.is_nan() { f64::NAN } else { m.max(x) },
                );
            if !residual.is_finite() {
                return Err(Error::not_converged(METHOD, Reached::NonFinite { sweep }));
            }
            if residual <= p.tol {
                for (x, t) in lg.y.iter_mut().zip(&lt) {
                    *x += 0.5 * (t - *x);
                }
                let mut pu = setup.m.clone();
                if p.screening > 0.0 {
                    pu.y = bubble(&p, &setup, &lg)
                        .iter()
                        .map(|x| x * p.screening)
                        .collect();
                }
                return Ok(ScreenedGamma {
                    problem: p,
                    sweeps: sweep,
                    residual,
                    ln_gamma: lg,
                    p: pu,
                });
            }
            // The damped map G(x) = x + ½(ln T − x) and its residual G(x) − x.
            let x = nalgebra::DVector::from_column_slice(&lg.y);
            let gx = nalgebra::DVector::from_iterator(
                lt.len(),
                lt.iter().zip(&lg.y).map(|(t, x)| x + 0.5 * (t - x)),
            );
            lg.y = anderson.next(&(&gx - &x), &gx).as_slice().to_vec();
        }
        Err(Error::not_converged(
            METHOD,
            Reached::Residual {
                value: residual,
                sweeps: p.max_sweeps,
            },
        ))
    }

    /// ln Γ(q), 0 < q ≤ 1 (cubic in ln q on the grid; linear in ln q below it).
    pub fn ln_gamma(&self, q: f64) -> f64 {
        self.ln_gamma.at(q.ln().min(0.0))
    }

    /// Γ(q), 0 < q ≤ 1.
    pub fn gamma(&self, q: f64) -> f64 {
        self.ln_gamma(q).exp()
    }

    /// u(q) = Γ(q)/q⁴.
    pub fn u(&self, q: f64) -> f64 {
        (self.ln_gamma(q) - 4.0 * q.ln()).exp()
    }

    /// The local exponent d ln Γ/d ln q (4 − η at small q for white noise).
    pub fn exponent(&self, q: f64) -> f64 {
        let t = q.ln().min(0.0);
        let d = 0.5 * self.ln_gamma.h;
        let (a, b) = ((t - d).max(self.ln_gamma.t0), (t + d).min(0.0));
        (self.ln_gamma.at(b) - self.ln_gamma.at(a)) / (b - a)
    }

    /// P(m) = Π(m)/m⁴ of the solution, 0 < m ≤ 2 (0 for the first order).
    pub fn screening(&self, m: f64) -> f64 {
        self.p.at(m.ln().min(2f64.ln())).max(0.0)
    }

    /// The grid's smallest q.
    pub fn q_min(&self) -> f64 {
        self.ln_gamma.t0.exp()
    }

    /// The grid: (ln q, ln Γ) at its nodes.
    pub fn nodes(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        (0..self.ln_gamma.y.len()).map(|i| (self.ln_gamma.node(i), self.ln_gamma.y[i]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The collocation map evaluates the kernel only at the nodes the interpolation reads: its
    /// residuals are the bits of the whole grid's residual interpolated there (screened, and
    /// the first order's exact-angle kernel), at the collocation points and between nodes.
    #[test]
    fn the_residual_at_a_few_points_is_the_whole_grids_interpolated() {
        for screening in [1.0, 0.0] {
            let mut p = ScreenedProblem::new(0.3, Noise::Conserved);
            p.q_min = 1e-2;
            p.per_efold = 8;
            p.screening = screening;
            let map = ScreenedMap::new(p).unwrap();
            let trial = |t: f64| 4.0 * t + 0.4 * (0.2 - t).ln() + 0.3;
            let ln_q = [0.0, 0.5f64.ln(), 0.125f64.ln(), -0.777, -3.3];
            let all = Uniform {
                y: map.residual(&trial),
                ..map.setup.t.clone()
            };
            let few = map.residual_at(0.3, &trial, &ln_q);
            for (t, r) in ln_q.iter().zip(&few) {
                assert!(r.is_finite());
                assert_eq!(r.to_bits(), all.at(*t).to_bits(), "ln q = {t}");
            }
        }
    }
}
