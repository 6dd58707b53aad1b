//! The response-screened self-energy (THEORY.md §9, checked in docs/theory.md):
//!
//! ```text
//! T(Γ)_n = g|n|⁴ + ½ Σ_{m≠0} F_{n−m} (n×m)⁴ / (|m|⁴ + Π(m)),   F_l = w_l/Γ_l,
//! ```
//!
//! i.e. the first order's stress propagator 1/|m|⁴ screened to 1/(|m|⁴ + Π(m)) by the bubble
//! Π of [`super::bubble`]. The kernel is the first order's (n×m)⁴/|m|⁴ times the factor
//! ρ(m) = |m|⁴/(|m|⁴ + Π(m)) = 1 − σ(m), so it keeps the angular harmonics 0, ±2, ±4 of
//! [`super::fft`] (THEORY.md §2), but σ is not constant and changes with Γ. The operator is the
//! first order's ([`super::fft::FftOperator`], three transforms) minus the screening's part:
//! every sweep re-tabulates the three kernels σ, σe₂, σe₄ and transforms them and F, then three
//! inverse transforms give D₀, D₂, D₄ and
//!
//! ```text
//! Σ_m F_{n−m} (n×m)⁴ σ(m)/|m|⁴ = (1/16)[6|n|⁴ D₀ + 2 Re(n̄⁴ D₄) − 8|n|² Re(n̄² D₂)].
//! ```
//!
//! Carrying σ rather than ρ through the transforms keeps their rounding that of the smaller
//! term and makes Π = 0 the first order exactly; F and σ get transforms of their own because
//! packed into one (F + iσ), F's rounding leaked into σ̂ and put an error of ~4e-13 on the
//! correction (measured at N = 24 against its direct sum), which stalled the iteration above
//! 1e-12 at N = 256. Ten 2-D transforms a sweep besides Π.
//! [`super::screened_naive`] is the O(N⁴) oracle.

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
    first: super::fft::FftOperator,
    bubble: Bubble,
    pi: Vec<f64>,
    pi_scale: f64,
    /// On the m grid: |m|⁴, e₂ = (m/|m|)², e₄, and σ = (1 − ρ)/L² of the last sweep.
    m4: Vec<f64>,
    e2: Vec<C>,
    e4: Vec<C>,
    sigma: Vec<f64>,
    src: Vec<C>,
    spec_f: Vec<C>,
    spec0: Vec<C>,
    spec2: Vec<C>,
    spec4: Vec<C>,
    /// The relative rounding of the last apply (see [`Operator::rounding`]).
    rounding: f64,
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

/// Bytes the screened operator allocates for half-width N with Π by `route` (its five L×L
/// complex arrays and the first order's operator, five tables on the m grid, the route's own).
pub fn memory_bytes(n: usize, route: Route) -> u128 {
    let l = fft_len(4 * n + 1) as u128;
    5 * 16 * l * l
        + super::fft::memory_bytes(n)
        + 7 * 8 * (bubble::side(n) as u128).pow(2)
        + Bubble::memory_bytes(n, route)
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
        let h = 2 * n as i64;
        let (mut m4, mut e2, mut e4) = (Vec::new(), Vec::new(), Vec::new());
        for mx in -h..=h {
            for my in -h..=h {
                let z = C::new(mx as f64, my as f64);
                let r2 = z.norm_sqr();
                let e = if r2 > 0.0 { z / r2.sqrt() } else { zero };
                m4.push(r2 * r2);
                e2.push(e * e);
                e4.push((e * e) * (e * e));
            }
        }
        ScreenedOperator {
            model: problem.clone(),
            n: n as i64,
            l,
            modes: problem.modes.modes(),
            plan: Plan2::new(l),
            first: super::fft::FftOperator::new(problem),
            bubble: Bubble::new(&problem.modes, route, rtol),
            pi: vec![0.0; bubble::side(n).pow(2)],
            pi_scale: 1.0,
            sigma: vec![0.0; m4.len()],
            m4,
            e2,
            e4,
            src: vec![zero; l * l],
            spec_f: vec![zero; l * l],
            spec0: vec![zero; l * l],
            spec2: vec![zero; l * l],
            spec4: vec![zero; l * l],
            rounding: 0.0,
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
        // The first order, then the screening's correction subtracted: the transforms only
        // carry 1 − ρ = Π/(|m|⁴ + Π), so their rounding is that of the smaller term, and Π = 0
        // is the first-order operator exactly.
        self.first.apply(gamma, out);
        self.bubble.compute(&self.model, gamma, &mut self.pi);
        let s = self.pi_scale;
        let norm = 1.0 / (l * l) as f64;
        for (k, (p, m4)) in self.sigma.iter_mut().zip(self.pi.iter().zip(&self.m4)) {
            let pi = p * s;
            *k = if *m4 > 0.0 {
                pi / (m4 + pi) * norm
            } else {
                0.0
            };
        }
        let h = 2 * n;
        let rows: Vec<usize> = (-h..=h).map(|x| x.rem_euclid(l as i64) as usize).collect();
        // F, σ = (1 − ρ)/L², σe₂, σe₄, each in its own transform.
        for k in [1, 0, 2, 4] {
            self.src.iter_mut().for_each(|z| *z = zero);
            if k == 1 {
                for &(x, y) in &self.modes {
                    let f = self.model.weight(x, y) / gamma[idx(x, y)];
                    let w = self.wrap(x, y);
                    self.src[w].re = f;
                }
            } else {
                let hw = (2 * h + 1) as usize;
                for mx in -h..=h {
                    for my in -h..=h {
                        let j = (mx + h) as usize * hw + (my + h) as usize;
                        let sg = self.sigma[j];
                        let w = self.wrap(mx, my);
                        self.src[w] = match k {
                            0 => C::new(sg, 0.0),
                            2 => self.e2[j] * sg,
                            _ => self.e4[j] * sg,
                        };
                    }
                }
            }
            let dst = match k {
                1 => &mut self.spec_f,
                0 => &mut self.spec0,
                2 => &mut self.spec2,
                _ => &mut self.spec4,
            };
            self.plan.forward(&mut self.src, dst, rows.iter().copied());
        }
        for (i, f) in self.spec_f.iter().enumerate() {
            self.spec0[i] *= f;
            self.spec2[i] *= f;
            self.spec4[i] *= f;
        }
        self.plan.inverse(&mut self.spec0, &mut self.src);
        self.plan.inverse(&mut self.spec2, &mut self.spec0);
        self.plan.inverse(&mut self.spec4, &mut self.spec2);
        let (dd0, dd2, dd4) = (&self.src, &self.spec0, &self.spec2);
        // The rounding of each D_k is that of its transforms, ~ε log₂(L²) of its largest value,
        // multiplied by |n|⁴ below (as in the first order's operator, whose own part adds).
        let (mut m0, mut m2, mut m4) = (0.0f64, 0.0f64, 0.0f64);
        for &(x, y) in &self.modes {
            let w = self.wrap(x, y);
            m0 = m0.max(dd0[w].re.abs());
            m2 = m2.max(dd2[w].norm());
            m4 = m4.max(dd4[w].norm());
        }
        let eps = f64::EPSILON * 2.0 * (self.l as f64).log2();
        let first = self.first.rounding_scale();
        self.rounding = 0.0;
        for &(x, y) in &self.modes {
            let w = self.wrap(x, y);
            let nn = C::new(x as f64, y as f64);
            let n2 = nn.norm_sqr();
            let (d0, d2, d4) = (dd0[w].re, dd2[w], dd4[w]);
            let nb = nn.conj();
            let nb2 = nb * nb;
            let d =
                (6.0 * n2 * n2 * d0 + 2.0 * (nb2 * nb2 * d4).re - 8.0 * n2 * (nb2 * d2).re) / 16.0;
            out[idx(x, y)] -= 0.5 * d;
            let scale = first[idx(x, y)] + eps * n2 * n2 * (6.0 * m0 + 8.0 * m2 + 2.0 * m4) / 32.0;
            self.rounding = self.rounding.max(scale / out[idx(x, y)]);
        }
    }

    fn rounding(&self) -> f64 {
        self.rounding
    }

    fn closure(&self) -> super::Closure {
        super::Closure::Screened
    }
}
