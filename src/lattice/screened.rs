//! The response-screened self-energy (THEORY.md §9, checked in docs/theory.md):
//!
//! ```text
//! T(Γ)_n = g|n|⁴ + ½ Σ_{m≠0} F_{n−m} (n×m)⁴ / (|m|⁴ + Π(m)),   F_l = w_l/Γ_l,
//! ```
//!
//! i.e. the first order's stress propagator 1/|m|⁴ screened to 1/(|m|⁴ + Π(m)) by the bubble
//! Π of [`super::bubble`]. The kernel is the first order's (n×m)⁴/|m|⁴ times the factor
//! ρ(m) = |m|⁴/(|m|⁴ + Π(m)), so it keeps the angular harmonics 0, ±2, ±4 of
//! [`super::fft`] (THEORY.md §2), but ρ is not constant and changes with Γ: every sweep
//! re-tabulates the three kernels ρ, ρe₂, ρe₄ and transforms them (the real F and the real ρ
//! share one complex transform), then three inverse transforms give C₀, C₂, C₄ and
//!
//! ```text
//! Σ_m F_{n−m} (n×m)⁴ ρ(m)/|m|⁴ = (1/16)[6|n|⁴ C₀ + 2 Re(n̄⁴ C₄) − 8|n|² Re(n̄² C₂)].
//! ```
//!
//! Six 2-D transforms a sweep besides Π. [`super::screened_naive`] is the O(N⁴) oracle.

use super::bubble::{self, Bubble, Route};
use super::{LatticeProblem, Operator};
use crate::fft2::{fft_len, Plan2};
use rustfft::num_complex::Complex;

type C = Complex<f64>;

/// The name errors give the screened iteration.
pub const METHOD: &str = "screened lattice iteration";

/// The screened operator: the bubble's route, the FFT plan and scratch, Π of the last sweep.
pub struct ScreenedOperator {
    model: LatticeProblem,
    n: i64,
    l: usize,
    modes: Vec<(i64, i64)>,
    plan: Plan2,
    bubble: Bubble,
    pi: Vec<f64>,
    pi_scale: f64,
    src: Vec<C>,
    spec0: Vec<C>,
    spec2: Vec<C>,
    spec4: Vec<C>,
}

impl std::fmt::Debug for ScreenedOperator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "ScreenedOperator {{ n: {}, l: {}, route: {:?} }}",
            self.n,
            self.l,
            self.bubble.route()
        )
    }
}

/// Bytes the screened operator allocates for half-width N with Π by `route` (four L×L complex
/// arrays, the m grid, the route's own).
pub fn memory_bytes(n: usize, route: Route) -> u128 {
    let l = fft_len(4 * n + 1) as u128;
    4 * 16 * l * l + 8 * (bubble::side(n) as u128).pow(2) + Bubble::memory_bytes(n, route)
}

impl ScreenedOperator {
    /// The operator for `problem` with Π by the faster route at its N ([`Route::for_n`]) and
    /// the FFT route's default accuracy ([`bubble::DEFAULT_RTOL`]).
    pub fn new(problem: &LatticeProblem) -> Self {
        Self::with_route(problem, Route::for_n(problem.modes.n), bubble::DEFAULT_RTOL)
    }

    /// The operator with Π by `route` (the FFT route to relative accuracy `rtol`).
    pub fn with_route(problem: &LatticeProblem, route: Route, rtol: f64) -> Self {
        let n = problem.modes.n;
        let l = fft_len(4 * n + 1);
        let zero = C::new(0.0, 0.0);
        ScreenedOperator {
            model: problem.clone(),
            n: n as i64,
            l,
            modes: problem.modes.modes(),
            plan: Plan2::new(l),
            bubble: Bubble::new(&problem.modes, route, rtol),
            pi: vec![0.0; bubble::side(n).pow(2)],
            pi_scale: 1.0,
            src: vec![zero; l * l],
            spec0: vec![zero; l * l],
            spec2: vec![zero; l * l],
            spec4: vec![zero; l * l],
        }
    }

    /// Scale Π by `s` before it screens: a hook for checks (s = 0 is the first order, through
    /// this operator's own transforms).
    pub fn with_pi_scale(mut self, s: f64) -> Self {
        self.pi_scale = s;
        self
    }

    /// Π of the last [`Operator::apply`] on the (4N+1)² m grid ([`bubble::index`]), scaled.
    pub fn pi(&self) -> &[f64] {
        &self.pi
    }

    /// The bubble's route and state (for the FFT route, what its last evaluation used).
    pub fn bubble(&self) -> &Bubble {
        &self.bubble
    }

    fn wrap(&self, x: i64, y: i64) -> usize {
        let l = self.l as i64;
        (x.rem_euclid(l) * l + y.rem_euclid(l)) as usize
    }
}

impl Operator for ScreenedOperator {
    fn apply(&mut self, gamma: &[f64], out: &mut [f64]) {
        let zero = C::new(0.0, 0.0);
        let (n, l) = (self.n, self.l);
        let side = (2 * n + 1) as usize;
        let idx = |x: i64, y: i64| (x + n) as usize * side + (y + n) as usize;
        self.bubble.compute(&self.model, gamma, &mut self.pi);
        let s = self.pi_scale;
        self.pi.iter_mut().for_each(|p| *p *= s);
        let norm = 1.0 / (l * l) as f64;
        let rows: Vec<usize> = (-2 * n..=2 * n)
            .map(|x| x.rem_euclid(l as i64) as usize)
            .collect();
        // F (real part) and ρ/L² (imaginary part) in one transform, then ρe₂, ρe₄.
        for k in [0, 2, 4] {
            self.src.iter_mut().for_each(|z| *z = zero);
            if k == 0 {
                for &(x, y) in &self.modes {
                    let f = self.model.weight(x, y) / gamma[idx(x, y)];
                    let w = self.wrap(x, y);
                    self.src[w].re = f;
                }
            }
            for mx in -2 * n..=2 * n {
                for my in -2 * n..=2 * n {
                    if (mx, my) == (0, 0) {
                        continue;
                    }
                    let m2 = (mx * mx + my * my) as f64;
                    let m4 = m2 * m2;
                    let rho = m4 / (m4 + self.pi[bubble::index(self.n as usize, mx, my)]);
                    let w = self.wrap(mx, my);
                    if k == 0 {
                        self.src[w].im = rho * norm;
                    } else {
                        let e = (C::new(mx as f64, my as f64) / m2.sqrt()).powi(k);
                        self.src[w] = e * (rho * norm);
                    }
                }
            }
            let dst = match k {
                0 => &mut self.spec0,
                2 => &mut self.spec2,
                _ => &mut self.spec4,
            };
            self.plan.forward(&mut self.src, dst, rows.iter().copied());
        }
        // Separate F̂ and ρ̂ (spectra of real arrays: X̂(k) = conj X̂(−k)) and form the
        // products: F̂ρ̂ into `src`, F̂·(ρe₂)^ and F̂·(ρe₄)^ in place.
        for ky in 0..l {
            let nky = (l - ky) % l;
            for kx in 0..l {
                let i = ky * l + kx;
                let ni = nky * l + (l - kx) % l;
                let (z, zn) = (self.spec0[i], self.spec0[ni].conj());
                let f = (z + zn) * 0.5;
                let r = (z - zn) * C::new(0.0, -0.5);
                self.src[i] = f * r;
                self.spec2[i] *= f;
                self.spec4[i] *= f;
            }
        }
        self.plan.inverse(&mut self.src, &mut self.spec0);
        self.plan.inverse(&mut self.spec2, &mut self.src);
        self.plan.inverse(&mut self.spec4, &mut self.spec2);
        out.iter_mut().for_each(|x| *x = 0.0);
        for &(x, y) in &self.modes {
            let w = self.wrap(x, y);
            let nn = C::new(x as f64, y as f64);
            let n2 = nn.norm_sqr();
            let (c0, c2, c4) = (self.spec0[w].re, self.src[w], self.spec2[w]);
            let nb = nn.conj();
            let nb2 = nb * nb;
            let s =
                (6.0 * n2 * n2 * c0 + 2.0 * (nb2 * nb2 * c4).re - 8.0 * n2 * (nb2 * c2).re) / 16.0;
            out[idx(x, y)] = self.model.g * n2 * n2 + 0.5 * s;
        }
    }

    fn closure(&self) -> super::Closure {
        super::Closure::Screened
    }
}
