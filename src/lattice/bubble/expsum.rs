//! Π by an exponential sum and FFTs (THEORY.md §9): 1/(Γ_a + Γ_b) = ∫₀^∞ e^{−tΓ_a} e^{−tΓ_b} dt,
//! the integral replaced by a sum of exponentials ([`ExpSum`]) with a measured relative
//! accuracy, and the cross product expanded into separable terms,
//!
//! ```text
//! (a×b)⁴ = (a×m)⁴ = (a_x m_y − a_y m_x)⁴ = Σ_κ C(4,κ) (−1)^κ m_x^κ m_y^{4−κ} · a_x^{4−κ} a_y^κ,
//! ```
//!
//! so that Π(m) = Σ_κ C(4,κ)(−1)^κ m_x^κ m_y^{4−κ} Σ_k [(a_x^{4−κ} a_y^κ S_a e^{−t_kΓ_a}) ⋆
//! (w_k e^{−t_kΓ_b})](m): linear convolutions accumulated in frequency space (the m weights are
//! the same for every k), so the inverse transforms are done once per Π.
//!
//! What keeps the count of transforms small:
//! - the symmetry x ↔ y of S and Γ makes the κ = 3, 4 convolutions the κ = 1, 0 ones at the
//!   transposed m: per exponential three a-side arrays and the b-side one, two complex
//!   transforms (real arrays in pairs, U₀ + iU₁ and U₂ + iV, separated by the symmetry of real
//!   spectra);
//! - the exponentials with t x_max ≤ τ, about ln(1/ε)/h of them, are replaced by one polynomial
//!   in x (Chebyshev interpolation, [`ExpSum::poly`]); (Γ_a + Γ_b)^j expanded binomially gives
//!   J + 1 separable terms for all of them;
//! - an exponential with large t only sees the modes with t Γ_a ≤ ln(4/ε): the pairs it drops
//!   carry less than ε/4 of their 1/(Γ_a+Γ_b), since the dropped part of the integral is
//!   e^{−t x}/x ≤ (ε/4)/x once t max(Γ_a, Γ_b) ≥ ln(4/ε). That box shrinks like t^{−1/4}, so
//!   these terms are transformed on smaller grids (levels of about half the area each).

use super::{index, side};
use crate::fft2::{fft_len, Plan2};
use crate::model::Model;
use crate::modes::ModeSet;
use rustfft::num_complex::Complex;
use serde::Serialize;

type C = Complex<f64>;

/// The relative accuracy of Π the FFT route is built for by default.
pub const DEFAULT_RTOL: f64 = 1e-10;

/// The polynomial region of the exponential sum: the terms with t x_max ≤ τ.
const TAU: f64 = 1.0;

/// 1/x ≈ Σ_k w_k e^{−t_k x} + p(λx) on [x_min, x_max]. The exponentials come from the
/// trapezoidal rule in s = ln t for 1/x = ∫ e^{s − x e^s} ds, whose relative error is periodic
/// in ln x with period h; by Poisson summation its discretisation part is at most
/// 2 Σ_j |Γ(1 + 2πij/h)| ≈ 2 √(y/sinh y), y = 2π²/h, and its two truncated tails are bounded
/// directly; each is held to rtol/4. The terms with t_k x_max ≤ τ are then replaced by their sum's
/// Chebyshev interpolant p of degree J in y = λx ∈ [0, τ], λ = τ/x_max (its error bound
/// 4.4(1+h)τ(τ/4)^{J+1}/(J+1)! relative to 1/x held to rtol/4). The total is measured
/// ([`ExpSum::rel_err`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExpSum {
    /// Nodes t_k of the exponentials kept, decreasing.
    pub t: Vec<f64>,
    /// Their weights w_k = h t_k.
    pub w: Vec<f64>,
    /// Monomial coefficients c_j of p(y) = Σ_j c_j y^j.
    pub poly: Vec<f64>,
    /// λ = τ/x_max.
    pub lambda: f64,
    /// Trapezoid nodes p replaces.
    pub replaced: usize,
    /// The range it was built for.
    pub x_min: f64,
    /// The range it was built for.
    pub x_max: f64,
    /// Step h in ln t.
    pub step: f64,
    /// The measured max_x |x·(Σ w_k e^{−t_k x} + p(λx)) − 1| over [x_min, x_max] (16 points per
    /// period h of ln x).
    pub rel_err: f64,
}

impl ExpSum {
    /// The sum for 0 < x_min ≤ x_max and relative accuracy 0 < rtol < 1.
    pub fn new(x_min: f64, x_max: f64, rtol: f64) -> Self {
        let target = rtol / 4.0;
        // 2√(2y) e^{−y/2} = target by fixed point (a contraction: dy/dy' = 1/y'), then checked
        // with the exact sinh.
        let mut y: f64 = 40.0;
        for _ in 0..60 {
            y = 2.0 * (2.0 * (2.0 * y).sqrt() / target).ln();
        }
        while 2.0 * (y / y.sinh()).sqrt() > target {
            y *= 1.01;
        }
        let h = 2.0 * std::f64::consts::PI.powi(2) / y;
        // Lower tail: Σ_{s_k < s_lo} h x e^{s_k} ≤ (1 + h) x_max e^{s_lo}.
        let s_lo = (target / ((1.0 + h) * x_max)).ln();
        // Upper tail: with u = x e^s ≥ U beyond s_hi, Σ h u e^{−u} ≤ 2hU e^{−U}.
        let mut u: f64 = (h / target).ln().max(1.0);
        for _ in 0..60 {
            u = (2.0 * h * u / target).ln().max(1.0);
        }
        let s_hi = (u / x_min).ln();
        let q = ((s_hi - s_lo) / h).floor() as usize + 1;
        let nodes: Vec<f64> = (0..q).map(|k| (s_hi - k as f64 * h).exp()).collect();
        let lambda = TAU / x_max;
        let (mut t, mut w, mut small) = (Vec::new(), Vec::new(), Vec::new());
        for &tk in &nodes {
            if tk <= lambda {
                small.push((tk / lambda, h * tk));
            } else {
                t.push(tk);
                w.push(h * tk);
            }
        }
        let poly = if small.is_empty() {
            Vec::new()
        } else {
            let mut j = 1usize;
            let bound = |j: usize| {
                let mut b = 4.4 * (1.0 + h) * TAU;
                for i in 1..=j + 1 {
                    b *= TAU / 4.0 / i as f64;
                }
                b
            };
            while bound(j) > target {
                j += 1;
            }
            // φ(y) = Σ w_k e^{−(t_k/λ) y} on [0, τ].
            chebyshev_monomials(|y| small.iter().map(|(r, w)| w * (-r * y).exp()).sum(), j)
        };
        let mut es = ExpSum {
            t,
            w,
            poly,
            lambda,
            replaced: small.len(),
            x_min,
            x_max,
            step: h,
            rel_err: 0.0,
        };
        let span = (x_max / x_min).ln();
        let points = (16.0 * span / h).ceil() as usize + 17;
        es.rel_err = (0..points)
            .map(|i| {
                let x = x_min * (span * i as f64 / (points - 1) as f64).exp();
                (x * es.eval(x) - 1.0).abs()
            })
            .fold(0.0, f64::max);
        es
    }

    /// Σ_k w_k e^{−t_k x} + p(λx).
    pub fn eval(&self, x: f64) -> f64 {
        let y = self.lambda * x;
        let p = self.poly.iter().rev().fold(0.0, |acc, c| acc * y + c);
        p + self
            .t
            .iter()
            .zip(&self.w)
            .map(|(t, w)| w * (-t * x).exp())
            .sum::<f64>()
    }

    /// Exponentials kept.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// Whether no exponential is kept (everything in the polynomial).
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }
}

/// Monomial coefficients in y of the degree-`deg` Chebyshev interpolant of `f` on [0, τ]:
/// coefficients a_j from the values at the Chebyshev points, then Σ a_j T_j(2y/τ − 1) expanded
/// by the recurrence T_{j+1} = 2uT_j − T_{j−1} (benign here: a_j decays like (τ/4)^j/j!).
fn chebyshev_monomials(f: impl Fn(f64) -> f64, deg: usize) -> Vec<f64> {
    let np = deg + 1;
    let pi = std::f64::consts::PI;
    let theta: Vec<f64> = (0..np).map(|i| pi * (i as f64 + 0.5) / np as f64).collect();
    let vals: Vec<f64> = theta
        .iter()
        .map(|th| f(0.5 * TAU * (1.0 + th.cos())))
        .collect();
    let a: Vec<f64> = (0..np)
        .map(|j| {
            let s: f64 = theta
                .iter()
                .zip(&vals)
                .map(|(th, v)| v * (j as f64 * th).cos())
                .sum();
            s * if j == 0 { 1.0 } else { 2.0 } / np as f64
        })
        .collect();
    // u = (2/τ) y − 1 as a polynomial in y; T_j(u) as coefficient vectors.
    let mut out = vec![0.0; np];
    let mut t_prev = vec![1.0];
    let mut t_cur = vec![-1.0, 2.0 / TAU];
    out[0] += a[0];
    if np > 1 {
        for (o, c) in out.iter_mut().zip(&t_cur) {
            *o += a[1] * c;
        }
    }
    for aj in a.iter().skip(2) {
        let mut next = vec![0.0; t_cur.len() + 1];
        for (i, c) in t_cur.iter().enumerate() {
            next[i] += -2.0 * c;
            next[i + 1] += 4.0 / TAU * c;
        }
        for (i, c) in t_prev.iter().enumerate() {
            next[i] -= c;
        }
        for (o, c) in out.iter_mut().zip(&next) {
            *o += aj * c;
        }
        t_prev = std::mem::replace(&mut t_cur, next);
    }
    out
}

/// What the last evaluation of the FFT route used.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExpSumStats {
    /// Exponentials kept.
    pub exponentials: usize,
    /// Trapezoid nodes replaced by the polynomial.
    pub replaced: usize,
    /// Its degree J (J + 1 separable terms).
    pub degree: usize,
    /// The exponential sum's measured relative accuracy.
    pub rel_err: f64,
    /// Exponentials dropped because no mode is inside their support.
    pub dropped: usize,
    /// (half-width, separable terms) per level that had terms.
    pub levels: Vec<(usize, usize)>,
}

struct Level {
    half: usize,
    plan: Plan2,
}

/// The FFT route's plans and scratch for one mode set.
pub struct ExpSumFft {
    n: usize,
    rtol: f64,
    modes: Vec<(i64, i64)>,
    levels: Vec<Level>,
    src: Vec<C>,
    spec: [Vec<C>; 2],
    /// Three real accumulators (κ = 0, 1, 2) on the quadrant of (L/2 + 1)² frequencies.
    acc: Vec<f64>,
    /// Per mode: S_a, Γ_a, and one term's (u_a, v_a) for the modes of a box.
    s: Vec<f64>,
    g: Vec<f64>,
    uv: Vec<(f64, f64)>,
    /// Per level, the indices (into `modes`) of the modes inside its box.
    inside: Vec<Vec<usize>>,
    /// The sum and its terms, kept while Γ stays near the Γ it was planned for.
    plan: Option<TermPlan>,
    /// What the last [`ExpSumFft::compute`] used.
    pub last: Option<ExpSumStats>,
}

impl std::fmt::Debug for ExpSumFft {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "ExpSumFft {{ n: {}, rtol: {:e}, levels: {:?} }}",
            self.n,
            self.rtol,
            self.levels.iter().map(|l| l.half).collect::<Vec<_>>()
        )
    }
}

/// Half-widths of the levels: N, then about 1/√2 of the previous, down to 2.
fn level_halves(n: usize) -> Vec<usize> {
    let mut v = vec![n];
    while *v.last().unwrap() > 2 {
        let h = *v.last().unwrap();
        let next = ((h as f64) / std::f64::consts::SQRT_2).ceil() as usize;
        v.push(next.min(h - 1).max(2));
    }
    v
}

/// Bytes the route allocates for half-width N (the level-0 grid's buffers, which the smaller
/// levels reuse).
pub fn memory_bytes(n: usize) -> u128 {
    let l = fft_len(4 * n + 1) as u128;
    16 * 3 * l * l + 8 * 3 * (l / 2 + 1).pow(2)
}

/// The exponential sum and its terms distributed over the levels, planned for one Γ.
struct TermPlan {
    es: ExpSum,
    per_level: Vec<Vec<Term>>,
    /// Coefficients of V_i (the polynomial part's b side), per i.
    vcoef: Vec<Vec<f64>>,
    dropped: usize,
    /// Γ per mode when planned.
    built: Vec<f64>,
}

impl TermPlan {
    /// Valid for every Γ within a factor 2 of `g` (per mode): the sum covers
    /// [Γ_min, 4Γ_max] ⊃ [2Γ_min/2, 2·2Γ_max], the supports are taken at Γ/2.
    fn new(
        modes: &[(i64, i64)],
        g: &[f64],
        (gmin, gmax): (f64, f64),
        eps: f64,
        levels: &[Level],
    ) -> Self {
        let n = levels[0].half;
        let es = ExpSum::new(gmin, 4.0 * gmax, eps / 2.0);
        // Support of an exponential: the modes with t Γ_a ≤ D; per ring |a|_∞ = r the
        // smallest Γ, halved for the margin.
        let d = (4.0 / eps).ln();
        let mut ring_min = vec![f64::INFINITY; n + 1];
        for (j, &(x, y)) in modes.iter().enumerate() {
            let r = x.unsigned_abs().max(y.unsigned_abs()) as usize;
            ring_min[r] = ring_min[r].min(0.5 * g[j]);
        }
        let halves: Vec<usize> = levels.iter().map(|l| l.half).collect();
        let mut per_level: Vec<Vec<Term>> = halves.iter().map(|_| Vec::new()).collect();
        per_level[0].extend((0..es.poly.len()).map(Term::Poly));
        let mut dropped = 0;
        for (k, &t) in es.t.iter().enumerate() {
            match (1..=n).filter(|&r| ring_min[r] * t <= d).max() {
                None => dropped += 1,
                Some(r) => {
                    let lv = halves.iter().rposition(|&h| h >= r).unwrap_or(0);
                    per_level[lv].push(Term::Exp(k));
                }
            }
        }
        // The polynomial part Σ_j c_j (y_a + y_b)^j, y = λΓ, is Σ_i y_a^i V_i(y_b) with
        // V_i(y) = Σ_p c_{i+p} C(i+p, i) y^p.
        let deg = es.poly.len().saturating_sub(1);
        let binom = |a: usize, b: usize| -> f64 {
            (0..b).fold(1.0, |acc, i| acc * (a - i) as f64 / (i + 1) as f64)
        };
        let vcoef = (0..es.poly.len())
            .map(|i| {
                (0..=deg - i)
                    .map(|p| es.poly[i + p] * binom(i + p, i))
                    .collect()
            })
            .collect();
        TermPlan {
            es,
            per_level,
            vcoef,
            dropped,
            built: g.to_vec(),
        }
    }
}

/// Separable terms of one level.
enum Term {
    /// The i-th term of the polynomial part.
    Poly(usize),
    /// The k-th kept exponential.
    Exp(usize),
}

impl ExpSumFft {
    /// Plans for `modes` and relative accuracy `rtol` of Π.
    pub fn new(modes: &ModeSet, rtol: f64) -> Self {
        let n = modes.n;
        let levels: Vec<Level> = level_halves(n)
            .into_iter()
            .map(|half| Level {
                half,
                plan: Plan2::new(fft_len(4 * half + 1)),
            })
            .collect();
        let l0 = levels[0].plan.len();
        let zero = C::new(0.0, 0.0);
        let ms = modes.modes();
        let inside = levels
            .iter()
            .map(|lv| {
                let h = lv.half as i64;
                (0..ms.len())
                    .filter(|&j| ms[j].0.abs() <= h && ms[j].1.abs() <= h)
                    .collect()
            })
            .collect();
        ExpSumFft {
            n,
            rtol,
            levels,
            src: vec![zero; l0 * l0],
            spec: [vec![zero; l0 * l0], vec![zero; l0 * l0]],
            acc: vec![0.0; 3 * (l0 / 2 + 1).pow(2)],
            s: vec![0.0; ms.len()],
            g: vec![0.0; ms.len()],
            uv: vec![(0.0, 0.0); ms.len()],
            inside,
            modes: ms,
            plan: None,
            last: None,
        }
    }

    /// The relative accuracy asked.
    pub fn rtol(&self) -> f64 {
        self.rtol
    }

    /// Write Π of `gamma` (with the lattice symmetries) into `pi` (the (4N+1)² m grid), to
    /// relative accuracy `rtol` before rounding. Near the corners of the m plane, where only
    /// pairs with small cross products remain, the rounding of the separable expansion
    /// dominates instead: it is a few 1e-16 of |m|⁴ + Π(m), the screened propagator's
    /// denominator, not of Π itself.
    pub fn compute(&mut self, model: &Model, gamma: &[f64], pi: &mut [f64]) {
        let ms = &model.modes;
        let n = self.n;
        debug_assert_eq!(pi.len(), side(n).pow(2));
        let (mut gmin, mut gmax) = (f64::INFINITY, 0.0f64);
        for (j, &(x, y)) in self.modes.iter().enumerate() {
            let gi = gamma[ms.index(x, y)];
            self.g[j] = gi;
            self.s[j] = model.weight(x, y) / (2.0 * gi);
            gmin = gmin.min(gi);
            gmax = gmax.max(gi);
        }
        // The sum and the terms' levels are kept while every Γ stays within a factor 2 of the
        // Γ they were planned for, so that the operator is one smooth function of Γ during an
        // iteration (replanned every call, the node set and the levels would jump by ~rtol as
        // Γ moves, and an iteration asked for rtol would stall there).
        let fresh = self.plan.as_ref().is_some_and(|p| {
            p.built
                .iter()
                .zip(&self.g)
                .all(|(b, g)| *g >= 0.5 * b && *g <= 2.0 * b)
        });
        if !fresh {
            self.plan = Some(TermPlan::new(
                &self.modes,
                &self.g,
                (gmin, gmax),
                self.rtol,
                &self.levels,
            ));
        }
        let plan = self.plan.as_ref().unwrap();
        let (es, per_level, vcoef) = (&plan.es, &plan.per_level, &plan.vcoef);
        let halves: Vec<usize> = self.levels.iter().map(|l| l.half).collect();
        pi.iter_mut().for_each(|p| *p = 0.0);
        let mut stats_levels = Vec::new();
        let zero = C::new(0.0, 0.0);
        for lv in 0..self.levels.len() {
            if per_level[lv].is_empty() {
                continue;
            }
            stats_levels.push((halves[lv], per_level[lv].len()));
            let half = halves[lv] as i64;
            let l = self.levels[lv].plan.len();
            // The spectra are real and even (U₀, U₂, V) or odd (U₁) in each of k_x, k_y: a
            // quadrant of (L/2 + 1)² frequencies holds them.
            let q = l / 2 + 1;
            self.acc[..3 * q * q].iter_mut().for_each(|z| *z = 0.0);
            let wrap = |x: i64| x.rem_euclid(l as i64) as usize;
            let rows: Vec<usize> = (-half..=half).map(wrap).collect();
            let inside = &self.inside[lv];
            for r in &rows {
                self.src[r * l..(r + 1) * l]
                    .iter_mut()
                    .for_each(|z| *z = zero);
            }
            for term in &per_level[lv] {
                // (u_a, v_a) of this term for every mode inside the level's box; V is scaled
                // by σ to the size of U₂ before they share a transform (their ratio can be
                // 1e17, and the smaller would drown in the larger's rounding).
                let (mut u2max, mut vmax) = (0.0f64, 0.0f64);
                for (slot, &j) in inside.iter().enumerate() {
                    let (s, g) = (self.s[j], self.g[j]);
                    self.uv[slot] = match *term {
                        Term::Exp(k) => {
                            let e = (-es.t[k] * g).exp();
                            (s * e, es.w[k] * e)
                        }
                        Term::Poly(i) => {
                            let y = es.lambda * g;
                            let v = vcoef[i].iter().rev().fold(0.0, |acc, c| acc * y + c);
                            (s * y.powi(i as i32), v)
                        }
                    };
                    let (x, y) = self.modes[j];
                    let (u, v) = self.uv[slot];
                    u2max = u2max.max((u * (x * x * y * y) as f64).abs());
                    vmax = vmax.max(v.abs());
                }
                let sigma = if vmax > 0.0 && u2max > 0.0 {
                    u2max / vmax
                } else {
                    1.0
                };
                for pass in 0..2 {
                    for (slot, &j) in inside.iter().enumerate() {
                        let (x, y) = self.modes[j];
                        let (u, v) = self.uv[slot];
                        let (fx, fy) = (x as f64, y as f64);
                        // U_κ = a_x^{4−κ} a_y^κ u, paired as (U₀, U₁) and (U₂, V).
                        let z = if pass == 0 {
                            C::new(fx.powi(4) * u, fx.powi(3) * fy * u)
                        } else {
                            C::new(fx * fx * fy * fy * u, sigma * v)
                        };
                        self.src[wrap(x) * l + wrap(y)] = z;
                    }
                    self.levels[lv].plan.forward_half(
                        &mut self.src[..l * l],
                        &mut self.spec[pass][..l * l],
                        halves[lv],
                    );
                    // The first pass overwrote the box's rows: zero them for the next fill.
                    for r in &rows {
                        self.src[r * l..(r + 1) * l]
                            .iter_mut()
                            .for_each(|z| *z = zero);
                    }
                }
                // Û₀ + iÛ₁ and Û₂ + iV̂ with all four real: accumulate Û_κ V̂.
                let (s0, s1) = (&self.spec[0], &self.spec[1]);
                let (a0, rest) = self.acc.split_at_mut(q * q);
                let (a1, a2) = rest.split_at_mut(q * q);
                let inv_sigma = 1.0 / sigma;
                for ky in 0..q {
                    let (r0, r1) = (&s0[ky * l..ky * l + q], &s1[ky * l..ky * l + q]);
                    let o = ky * q;
                    for kx in 0..q {
                        let v = r1[kx].im * inv_sigma;
                        a0[o + kx] += r0[kx].re * v;
                        a1[o + kx] += r0[kx].im * v;
                        a2[o + kx] += r1[kx].re * v;
                    }
                }
            }
            // Back to m space: (conv₀, conv₁) in one transform, conv₂ in another, the spectra
            // unfolded from the quadrant (κ = 1 is odd in k_x and k_y); the κ = 4, 3
            // convolutions are κ = 0, 1 at the transposed m.
            let fold = |k: usize| if k < q { (k, 1.0) } else { (l - k, -1.0) };
            for pass in 0..2 {
                let spec = &mut self.spec[pass];
                for ky in 0..l {
                    let (fy, sy) = fold(ky);
                    for kx in 0..l {
                        let (fx, sx) = fold(kx);
                        let i = fy * q + fx;
                        spec[ky * l + kx] = if pass == 0 {
                            C::new(self.acc[i], sx * sy * self.acc[q * q + i])
                        } else {
                            C::new(self.acc[2 * q * q + i], 0.0)
                        };
                    }
                }
            }
            let norm = 1.0 / (l * l) as f64;
            let h2 = 2 * half;
            let [spec0, spec1] = &mut self.spec;
            let plan = &mut self.levels[lv].plan;
            plan.inverse(&mut spec0[..l * l], &mut self.src[..l * l]);
            plan.inverse(&mut spec1[..l * l], &mut spec0[..l * l]);
            let (c01, c2) = (&self.src, &self.spec[0]);
            for mx in -h2..=h2 {
                for my in -h2..=h2 {
                    let z = c01[wrap(mx) * l + wrap(my)];
                    let zt = c01[wrap(my) * l + wrap(mx)];
                    let (fx, fy) = (mx as f64, my as f64);
                    let val = fy.powi(4) * z.re - 4.0 * fx * fy.powi(3) * z.im
                        + 6.0 * fx * fx * fy * fy * c2[wrap(mx) * l + wrap(my)].re
                        - 4.0 * fx.powi(3) * fy * zt.im
                        + fx.powi(4) * zt.re;
                    pi[index(n, mx, my)] += val * norm;
                }
            }
            // The inverse left the level's grid nonzero: clear it for the next level's fills.
            self.src[..l * l].iter_mut().for_each(|z| *z = zero);
        }
        self.last = Some(ExpSumStats {
            exponentials: es.len(),
            replaced: es.replaced,
            degree: es.poly.len().saturating_sub(1),
            rel_err: es.rel_err,
            dropped: plan.dropped,
            levels: stats_levels,
        });
    }
}
