//! The continuum of the thermal sheet: the first-order SCE with white noise (THEORY.md §10),
//! derived in docs/theory.md ("The continuum with white noise"). In lattice units (q = |n|,
//! cut-off Λ = n_max) the integral equation is
//!
//! ```text
//! Γ(q) = g q⁴ + (3π/8) [ ∫₀^q k⁵/Γ(k) dk + q⁴ ∫_q^Λ k/Γ(k) dk ],
//! ```
//!
//! equivalently the ODE Γ″ = 3Γ′/q − (3π/2) q⁴/Γ with Γ(0) = 0 and Γ′(Λ) = 4gΛ³. Unlike the
//! conserved equation (THEORY.md §3) it is not autonomous in q⁴, and no first integral of that
//! kind exists. What it has is a scaling symmetry (q → cq, Γ → c³Γ) and an exact scale-free
//! solution Γ = A q³, A = √(π/2), at gΛ = G* = (3/4)√(π/2). Writing Γ = A q³ W(t), t = ln q + τ,
//! turns the ODE into the autonomous
//!
//! ```text
//! Ẅ + 2Ẇ − 3W + 3/W = 0,
//! ```
//!
//! whose fixed point W = 1 has one unstable direction, e^{λt} with λ = √7 − 1. Every solution
//! with Γ(0) = 0 leaves the fixed point along it, so all of them are shifts of two universal
//! curves W₊ (W − 1 ~ +e^{λt}) and W₋ (~ −e^{λt}) and of W = 1 itself: the whole family of g and
//! Λ is the one number τ, fixed by Γ′(Λ) = 4gΛ³, i.e. (A/4)(3W(τ) + Ẇ(τ)) = gΛ. W₊ serves
//! gΛ > G* (it grows to W ≈ K e^t: the linear regime Γ → g q⁴), W₋ serves 0 ≤ gΛ < G* (it falls
//! and would reach a movable singularity just past the point where gΛ = 0).
//!
//! The two curves are integrated once per process (classical RK4 with h = 2⁻¹⁰ (global error ~1e-12) from t = −15,
//! where the start on the unstable direction to second order is exact to 1e-32, to t = 20,
//! beyond which W₊ = K e^t + (3/4K) e^{−t} to 1e-34) and interpolated by quintic Hermite
//! polynomials (the second and third derivatives come from the ODE). The tests check the result
//! against the integral equation by quadrature, the boundary condition, the scale-free solution
//! and the lattice.

use std::f64::consts::PI;
use std::sync::OnceLock;

/// A = √(π/2): Γ ≈ A q³ as q → 0 for every g (lattice units), the first order's η = 1.
pub const Q3_AMPLITUDE: f64 = 1.253_314_137_315_500_3;

/// G* = (3/4)√(π/2): at gΛ = G* the solution is Γ = A q³ on all of [0, Λ].
pub const G_STAR: f64 = 0.75 * Q3_AMPLITUDE;

/// The unstable rate of the fixed point W = 1: λ² + 2λ − 6 = 0.
fn lambda() -> f64 {
    7f64.sqrt() - 1.0
}

/// Second-order coefficient of the unstable direction, W = 1 + σy + D y² (y = e^{λt}, σ = ±1):
/// from ε̈ + 2ε̇ − 6ε = −3ε², D(4λ² + 4λ − 6) = −3.
fn second_order() -> f64 {
    let l = lambda();
    -3.0 / (4.0 * l * l + 4.0 * l - 6.0)
}

/// Where the tables start and W₊'s ends, and their step.
const T_START: f64 = -15.0;
const T_END: f64 = 20.0;
const H: f64 = 1.0 / 1024.0;

/// Ẅ = −2Ẇ + 3W − 3/W in terms of ε = W − 1: −2Ẇ + 3ε(2 + ε)/(1 + ε).
#[inline]
fn accel(e: f64, v: f64) -> f64 {
    -2.0 * v + 3.0 * e * (2.0 + e) / (1.0 + e)
}

/// d³W/dt³ = −2Ẅ + 3Ẇ + 3Ẇ/W².
#[inline]
fn jerk(e: f64, v: f64) -> f64 {
    let w = 1.0 + e;
    -2.0 * accel(e, v) + 3.0 * v + 3.0 * v / (w * w)
}

/// One universal curve on the node grid t_i = T_START + i·h. It stores ε = W − 1, not W: near
/// the fixed point W − 1 starts at 2e-11, and W itself would carry it to only 5 digits (the
/// rounding of W near 1 would shift the curve in t by ~4e-5).
#[derive(Debug)]
struct Table {
    sigma: f64,
    h: f64,
    /// ε = W − 1 at the nodes.
    w: Vec<f64>,
    /// Ẇ at the nodes.
    v: Vec<f64>,
}

impl Table {
    /// Integrate the branch σ = ±1 from T_START: W₊ to T_END, W₋ to one node past the point
    /// where 3W + Ẇ = 0 (gΛ = 0), beyond which no coupling g ≥ 0 needs it.
    fn build(sigma: f64, h: f64) -> Self {
        let (l, d) = (lambda(), second_order());
        let y = (l * T_START).exp();
        let mut w = vec![sigma * y + d * y * y];
        let mut v = vec![sigma * l * y + 2.0 * l * d * y * y];
        let nodes = ((T_END - T_START) / h).round() as usize;
        let f = |w: f64, v: f64| (v, accel(w, v));
        for _ in 0..nodes {
            let (w0, v0) = (*w.last().unwrap(), *v.last().unwrap());
            let k1 = f(w0, v0);
            let k2 = f(w0 + 0.5 * h * k1.0, v0 + 0.5 * h * k1.1);
            let k3 = f(w0 + 0.5 * h * k2.0, v0 + 0.5 * h * k2.1);
            let k4 = f(w0 + h * k3.0, v0 + h * k3.1);
            w.push(w0 + h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0));
            v.push(v0 + h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1));
            if sigma < 0.0 && 3.0 * (1.0 + w0) + v0 < 0.0 {
                break;
            }
        }
        Table { sigma, h, w, v }
    }

    fn t_last(&self) -> f64 {
        T_START + (self.w.len() - 1) as f64 * self.h
    }

    /// (W, Ẇ) at t: the asymptotics below T_START (and for W₊ beyond T_END), quintic Hermite
    /// between the nodes.
    fn eval(&self, t: f64) -> (f64, f64) {
        if t <= T_START {
            let (l, d) = (lambda(), second_order());
            let y = (l * t).exp();
            return (
                1.0 + self.sigma * y + d * y * y,
                self.sigma * l * y + 2.0 * l * d * y * y,
            );
        }
        let last = self.w.len() - 1;
        if t >= self.t_last() && self.sigma > 0.0 {
            // W = K e^t + a e^{−t}, a = 3/(4K); K from the last node: W + Ẇ = 2K e^t.
            let k = self.k_plus();
            let a = 0.75 / k;
            let (e, ei) = (t.exp(), (-t).exp());
            return (k * e + a * ei, k * e - a * ei);
        }
        let x = ((t - T_START) / self.h).clamp(0.0, last as f64);
        let i = (x.floor() as usize).min(last - 1);
        let s = x - i as f64;
        let (w0, v0, w1, v1) = (self.w[i], self.v[i], self.w[i + 1], self.v[i + 1]);
        let (a0, a1) = (accel(w0, v0), accel(w1, v1));
        let (j0, j1) = (jerk(w0, v0), jerk(w1, v1));
        (
            1.0 + hermite5(s, self.h, [w0, v0, a0], [w1, v1, a1]),
            hermite5(s, self.h, [v0, a0, j0], [v1, a1, j1]),
        )
    }

    /// K of W₊ ≈ K e^t at large t.
    fn k_plus(&self) -> f64 {
        let last = self.w.len() - 1;
        0.5 * (1.0 + self.w[last] + self.v[last]) * (-self.t_last()).exp()
    }

    /// (3W + Ẇ)/4 · A = gΛ at the shift t (the boundary condition Γ′(Λ) = 4gΛ³).
    fn coupling_at(&self, t: f64) -> f64 {
        let (w, v) = self.eval(t);
        0.25 * Q3_AMPLITUDE * (3.0 * w + v)
    }

    /// The shift τ with [`Table::coupling_at`](τ) = `big_g`, for a `big_g` on this branch's
    /// side of G* (monotone: increasing on W₊, decreasing on W₋).
    fn shift_for(&self, big_g: f64) -> f64 {
        let (l, d) = (lambda(), second_order());
        let at = |i: usize| 0.25 * Q3_AMPLITUDE * (3.0 * (1.0 + self.w[i]) + self.v[i]);
        let up = self.sigma > 0.0;
        let last = self.w.len() - 1;
        // Before the table: G − G* = (A/4)[(3 + λ)σy + (3 + 2λ)D y²], y = e^{λτ}.
        let before = if up { big_g <= at(0) } else { big_g >= at(0) };
        if before {
            let (b, c) = (
                0.25 * Q3_AMPLITUDE * (3.0 + l) * self.sigma,
                0.25 * Q3_AMPLITUDE * (3.0 + 2.0 * l) * d,
            );
            let r = big_g - G_STAR;
            // The root with y → 0 as r → 0, written without cancellation.
            let y = 2.0 * r / (b + (b * b + 4.0 * c * r).max(0.0).sqrt() * b.signum());
            return y.max(f64::MIN_POSITIVE).ln() / l;
        }
        if up && big_g >= at(last) {
            // A(K x + a/(2x)) = G with x = e^τ, a = 3/(4K): K x² − (G/A) x + 3/(8K) = 0.
            let k = self.k_plus();
            let r = big_g / Q3_AMPLITUDE;
            let x = (r + (r * r - 1.5).max(0.0).sqrt()) / (2.0 * k);
            return x.ln();
        }
        // Bisection on the nodes, then on the interpolant within one interval.
        let inside = |i: usize| if up { at(i) <= big_g } else { at(i) >= big_g };
        let (mut lo, mut hi) = (0usize, last);
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if inside(mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let (mut a, mut b) = (T_START + lo as f64 * self.h, T_START + hi as f64 * self.h);
        for _ in 0..60 {
            let m = 0.5 * (a + b);
            let below = if up {
                self.coupling_at(m) <= big_g
            } else {
                self.coupling_at(m) >= big_g
            };
            if below {
                a = m;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    }
}

/// Quintic Hermite interpolation on [0, h] at s·h from (y, y′, y″) at both ends; returns y.
#[inline]
fn hermite5(s: f64, h: f64, p0: [f64; 3], p1: [f64; 3]) -> f64 {
    let (s2, s3) = (s * s, s * s * s);
    let (s4, s5) = (s3 * s, s3 * s2);
    let h0 = 1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5;
    let h1 = s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5;
    let h2 = 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5;
    let h3 = 10.0 * s3 - 15.0 * s4 + 6.0 * s5;
    let h4 = -4.0 * s3 + 7.0 * s4 - 3.0 * s5;
    let h5 = 0.5 * s3 - s4 + 0.5 * s5;
    h0 * p0[0]
        + h1 * h * p0[1]
        + h2 * h * h * p0[2]
        + h3 * p1[0]
        + h4 * h * p1[1]
        + h5 * h * h * p1[2]
}

fn tables() -> &'static (Table, Table) {
    static T: OnceLock<(Table, Table)> = OnceLock::new();
    T.get_or_init(|| (Table::build(1.0, H), Table::build(-1.0, H)))
}

/// Which universal curve a solution is a shift of.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum WhiteBranch {
    /// gΛ > G*: W₊, rising to the linear regime.
    Rising,
    /// gΛ = G* (to rounding): W = 1, Γ = A q³.
    ScaleFree,
    /// 0 ≤ gΛ < G*: W₋, bending down near the cut-off.
    Falling,
}

/// The white-noise continuum Γ(q) for one (g, Λ), in lattice units: Γ(q) = A q³ W(ln(q/Λ) + τ).
///
/// ```
/// use fvk_sce::continuum::white::{WhiteGamma, G_STAR, Q3_AMPLITUDE};
/// // At gΛ = G* the solution is the scale-free A q³ exactly.
/// let w = WhiteGamma::new(G_STAR / 10.0, 10.0);
/// assert!((w.gamma(3.0) / (Q3_AMPLITUDE * 27.0) - 1.0).abs() < 1e-14);
/// // Γ′(Λ) = 4gΛ³ for every g.
/// let w = WhiteGamma::new(0.05, 20.0);
/// assert!((w.dgamma(20.0) / (4.0 * 0.05 * 8000.0) - 1.0).abs() < 1e-10);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct WhiteGamma {
    /// Coupling g ≥ 0.
    pub g: f64,
    /// Cut-off Λ > 0 (n_max on the lattice).
    pub cutoff: f64,
    /// The branch.
    pub branch: WhiteBranch,
    /// The shift τ (−∞ on the scale-free branch).
    pub tau: f64,
}

impl WhiteGamma {
    /// The solution for coupling `g ≥ 0` and cut-off `cutoff > 0` (assumed validated, as for
    /// [`super::ExactGamma::new`]).
    pub fn new(g: f64, cutoff: f64) -> Self {
        let big_g = g * cutoff;
        let (plus, minus) = tables();
        let (branch, tau) = if (big_g - G_STAR).abs() <= 4.0 * f64::EPSILON * G_STAR {
            (WhiteBranch::ScaleFree, f64::NEG_INFINITY)
        } else if big_g > G_STAR {
            (WhiteBranch::Rising, plus.shift_for(big_g))
        } else {
            (WhiteBranch::Falling, minus.shift_for(big_g))
        };
        WhiteGamma {
            g,
            cutoff,
            branch,
            tau,
        }
    }

    /// The one parameter of the family, gΛ.
    pub fn coupling(&self) -> f64 {
        self.g * self.cutoff
    }

    /// (W, Ẇ) at q.
    fn w(&self, q: f64) -> (f64, f64) {
        let t = (q / self.cutoff).ln() + self.tau;
        let (plus, minus) = tables();
        match self.branch {
            WhiteBranch::ScaleFree => (1.0, 0.0),
            WhiteBranch::Rising => plus.eval(t),
            WhiteBranch::Falling => minus.eval(t),
        }
    }

    /// W(q) = Γ(q)/(A q³): 1 at small q for every g, ≈ g q/A in the linear regime.
    pub fn w_of(&self, q: f64) -> f64 {
        self.w(q).0
    }

    /// Γ(q) for 0 ≤ q ≤ Λ.
    pub fn gamma(&self, q: f64) -> f64 {
        if q <= 0.0 {
            return 0.0;
        }
        Q3_AMPLITUDE * q * q * q * self.w(q).0
    }

    /// ln Γ(q) for 0 < q ≤ Λ (no underflow at tiny q).
    pub fn ln_gamma(&self, q: f64) -> f64 {
        Q3_AMPLITUDE.ln() + 3.0 * q.ln() + self.w(q).0.ln()
    }

    /// Γ′(q) = A q² (3W + Ẇ).
    pub fn dgamma(&self, q: f64) -> f64 {
        let (w, v) = self.w(q);
        Q3_AMPLITUDE * q * q * (3.0 * w + v)
    }

    /// The local exponent z(q) = d ln Γ/d ln q = 3 + Ẇ/W: 3 in the nonlinear regime, 4 in the
    /// linear one. S = 1/(2Γ) ~ q^{−z}, so the roughness exponent is ζ = (z − 2)/2.
    pub fn exponent(&self, q: f64) -> f64 {
        let (w, v) = self.w(q);
        3.0 + v / w
    }

    /// The continuum structure factor S(q) = 1/(2Γ(q)) (white noise: w = 1).
    pub fn structure_factor(&self, q: f64) -> f64 {
        0.5 / self.gamma(q)
    }

    /// Γ(Λ).
    pub fn gamma_at_cutoff(&self) -> f64 {
        self.gamma(self.cutoff)
    }
}

/// The crossover curve of the linear regime's onset (gΛ → ∞): z as a function of g·q alone,
/// z = 3 + Ẇ₊/W₊ at t = ln(g q/(A K)) with K the growth constant of W₊. Every solution with
/// gΛ ≫ G* follows it away from the cut-off.
pub fn universal_exponent(gq: f64) -> f64 {
    let (plus, _) = tables();
    let t = (gq / (Q3_AMPLITUDE * plus.k_plus())).ln();
    let (w, v) = plus.eval(t);
    3.0 + v / w
}

/// K of W₊ ≈ K e^t (the growth constant, ≈ 1.438), fixed by the universal curve.
pub fn growth_constant() -> f64 {
    tables().0.k_plus()
}

/// The angular integral of THEORY.md §3 by the midpoint rule on `points` nodes (spectrally
/// accurate for a smooth periodic integrand): ∫₀^{2π} (qk sin θ)⁴/(q² + k² − 2qk cos θ)² dθ, which is
/// (3π/4) min(q, k)⁴ exactly. A check the white continuum's derivation rests on.
pub fn angular_integral(q: f64, k: f64, points: usize) -> f64 {
    let h = 2.0 * PI / points as f64;
    // Midpoint nodes: θ = 0, where the integrand is 0/0 at q = k, is never evaluated.
    (0..points)
        .map(|i| {
            let th = (i as f64 + 0.5) * h;
            let s = q * k * th.sin();
            // q² + k² − 2qk cos θ without the cancellation near θ = 0 at q ≈ k.
            let d = (q - k).powi(2) + 4.0 * q * k * (0.5 * th).sin().powi(2);
            s.powi(4) / (d * d)
        })
        .sum::<f64>()
        * h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tables_converge_like_rk4_and_halving_the_step_changes_little() {
        // RK4's global error scales as h⁴: the difference between h and h/2 is 15/16 of the
        // error at h, so it bounds the tables' error (from below by 1/16 of it at h/2).
        for sigma in [1.0, -1.0] {
            let (a, b) = (Table::build(sigma, H), Table::build(sigma, H / 2.0));
            let mut worst: f64 = 0.0;
            let end = a.t_last().min(b.t_last()) - 0.01;
            let mut t = -10.0;
            while t < end {
                let (wa, wb) = (a.eval(t).0, b.eval(t).0);
                worst = worst.max((wa / wb - 1.0).abs());
                t += 0.0137;
            }
            // Measured: 2.6e-12 on W₋ (its steep end), less on W₊; 1.4e-11 on W₊ with h = 2⁻⁹.
            assert!(worst < 5e-12, "sigma {sigma}: {worst:e}");
        }
    }
}
