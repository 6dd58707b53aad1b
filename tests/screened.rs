//! The response-screened SCE (THEORY.md §9) against independent routes: the bubble Π against
//! the Lyapunov equation of the linearised sheet in a static stress (solved densely, nalgebra),
//! the fast pair sum and the exponential-sum FFT route against every ordered pair, the white-noise
//! bubble against the equilibrium one, the FFT operator against its O(N⁴) direct sum, Π → 0
//! against the first order, and the iteration's failure.

use fvk_sce::lattice::bubble::{self, ExpSum, ExpSumFft, PairSum, Route};
use fvk_sce::lattice::fft::FftOperator;
use fvk_sce::lattice::screened::ScreenedOperator;
use fvk_sce::lattice::screened_naive::NaiveScreenedOperator;
use fvk_sce::lattice::solve::{solve, solve_from, LatticeParams};
use fvk_sce::lattice::{sce_gamma, solve_with, Closure, Operator};
use fvk_sce::model::{Model, Noise};
use fvk_sce::modes::{cross, ModeKind, ModeSet};
use fvk_sce::observe::Quiet;
use nalgebra::{DMatrix, DVector};
use rustfft::num_complex::Complex;
use std::time::Instant;

type C = Complex<f64>;

/// A fixed-seed LCG: reproducible pseudo-random numbers in [0, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn model(g: f64, kind: ModeKind, n: usize, noise: Noise) -> Model {
    Model::with_noise(g, ModeSet::new(kind, n).unwrap(), noise).unwrap()
}

/// Random Γ in [0.5, 20) with only Γ_{−n} = Γ_n (a real field needs that much).
fn random_gamma(m: &Model, rng: &mut Lcg) -> Vec<f64> {
    let ms = &m.modes;
    let mut g = vec![0.0; ms.side() * ms.side()];
    for (x, y) in ms.modes() {
        if (x, y) < (-x, -y) {
            continue;
        }
        let v = 0.5 + 19.5 * rng.next();
        g[ms.index(x, y)] = v;
        g[ms.index(-x, -y)] = v;
    }
    g
}

/// Random Γ_n = |n|⁴ r_n, r_n in [0.5, 3), as a solution scales (Γ ∝ |n|⁴ up to logarithms,
/// THEORY.md §3), with the square's symmetries: the fast routes' assumption. Unscaled random
/// Γ would make Π/|m|⁴ ~ N⁸ and the kernels vanish, a case no solution produces.
fn random_lattice_gamma(m: &Model, rng: &mut Lcg) -> Vec<f64> {
    let mut g = random_symmetric_gamma(m, rng);
    for (x, y) in m.modes.modes() {
        let n2 = (x * x + y * y) as f64;
        let i = m.modes.index(x, y);
        g[i] = n2 * n2 * (0.5 + 2.5 * (g[i] - 0.5) / 19.5);
    }
    g
}

/// Random Γ with the square's symmetries (the fast routes' assumption): drawn on 0 ≤ y ≤ x and
/// copied to the orbit.
fn random_symmetric_gamma(m: &Model, rng: &mut Lcg) -> Vec<f64> {
    let ms = &m.modes;
    let mut g = vec![0.0; ms.side() * ms.side()];
    for (x, y) in ms.modes() {
        if !(0 <= y && y <= x) {
            continue;
        }
        let v = 0.5 + 19.5 * rng.next();
        for (u, w) in [
            (x, y),
            (-x, -y),
            (-y, x),
            (y, -x),
            (y, x),
            (-y, -x),
            (x, -y),
            (-x, y),
        ] {
            g[ms.index(u, w)] = v;
        }
    }
    g
}

// ---------------------------------------------------------------------------------------------
// The bubble as the linear response of the linearised sheet (THEORY.md §9)
// ---------------------------------------------------------------------------------------------

/// The linearised sheet in real coordinates: for each mode pair ±n one representative n
/// (x > 0, or x = 0 < y) with ξ_n = p + iq, ξ_{−n} = p − iq; the state (p, q) per pair.
struct Sheet {
    modes: Vec<(i64, i64)>,
    reps: Vec<(i64, i64)>,
    d: usize,
}

impl Sheet {
    fn new(m: &Model) -> Self {
        let modes = m.modes.modes();
        let reps: Vec<(i64, i64)> = modes
            .iter()
            .copied()
            .filter(|&(x, y)| x > 0 || (x == 0 && y > 0))
            .collect();
        let d = 2 * reps.len();
        Sheet { modes, reps, d }
    }

    /// ξ_l as a complex linear functional of the real state.
    fn alpha(&self, l: (i64, i64)) -> Vec<C> {
        let mut a = vec![C::new(0.0, 0.0); self.d];
        if let Some(k) = self.reps.iter().position(|&r| r == l) {
            a[2 * k] = C::new(1.0, 0.0);
            a[2 * k + 1] = C::new(0.0, 1.0);
        } else {
            let k = self.reps.iter().position(|&r| r == (-l.0, -l.1)).unwrap();
            a[2 * k] = C::new(1.0, 0.0);
            a[2 * k + 1] = C::new(0.0, -1.0);
        }
        a
    }

    /// The drift matrix of dξ_n = −Γ_n ξ_n − ½ Σ_{l≠n} |n×l|² Φ_{n−l} ξ_l (the cubic term of
    /// `eq:fvk fourier dmnless` with the pair l₂, l₃ replaced by a given stress Φ_m =
    /// P_m/|m|⁴), with Γ from `gamma` (`with_rates`) and Φ_{m0} = φ, Φ_{−m0} = conj φ.
    fn drift(
        &self,
        m: &Model,
        gamma: &[f64],
        with_rates: bool,
        m0: (i64, i64),
        phi: C,
    ) -> DMatrix<f64> {
        let mut a = DMatrix::zeros(self.d, self.d);
        for (k, &n) in self.reps.iter().enumerate() {
            let mut row = vec![C::new(0.0, 0.0); self.d];
            let mut add = |l: (i64, i64), c: C| {
                for (r, al) in row.iter_mut().zip(self.alpha(l)) {
                    *r += c * al;
                }
            };
            if with_rates {
                add(n, C::new(-gamma[m.modes.index(n.0, n.1)], 0.0));
            }
            for &l in &self.modes {
                let mm = (n.0 - l.0, n.1 - l.1);
                let f = if mm == m0 {
                    phi
                } else if mm == (-m0.0, -m0.1) {
                    phi.conj()
                } else {
                    continue;
                };
                add(l, -0.5 * (cross(n, l) as f64).powi(2) * f);
            }
            for j in 0..self.d {
                a[(2 * k, j)] = row[j].re;
                a[(2 * k + 1, j)] = row[j].im;
            }
        }
        a
    }

    /// The noise covariance rate: ⟨|η_n|²⟩ = w_n split evenly over p and q.
    fn noise(&self, m: &Model) -> DMatrix<f64> {
        let mut q = DMatrix::zeros(self.d, self.d);
        for (k, &(x, y)) in self.reps.iter().enumerate() {
            q[(2 * k, 2 * k)] = m.weight(x, y) / 2.0;
            q[(2 * k + 1, 2 * k + 1)] = m.weight(x, y) / 2.0;
        }
        q
    }

    /// ⟨P_m⟩ = Σ_{a+b=m} |a×b|² ⟨ξ_a ξ_b⟩ for the covariance `c` of the real state.
    fn p_mean(&self, c: &DMatrix<f64>, m0: (i64, i64)) -> C {
        let cc = c.map(|v| C::new(v, 0.0));
        let mut sum = C::new(0.0, 0.0);
        for &a in &self.modes {
            let b = (m0.0 - a.0, m0.1 - a.1);
            if !self.modes.contains(&b) {
                continue;
            }
            let (aa, ab) = (
                DVector::from_vec(self.alpha(a)),
                DVector::from_vec(self.alpha(b)),
            );
            sum += (cross(a, b) as f64).powi(2) * (aa.transpose() * &cc * ab)[(0, 0)];
        }
        sum
    }
}

/// The Lyapunov operator C ↦ A C + C Aᵀ in Kronecker form, I⊗A + A⊗I acting on the
/// column-major vec C, LU-factored: dense, nothing assumed of A.
struct Lyapunov {
    d: usize,
    lu: nalgebra::LU<f64, nalgebra::Dyn, nalgebra::Dyn>,
}

impl Lyapunov {
    fn new(a: &DMatrix<f64>) -> Self {
        let d = a.nrows();
        let mut k = DMatrix::zeros(d * d, d * d);
        // C[i, j] sits at i + d j; (A C)[i, j] = Σ_l A[i, l] C[l, j],
        // (C Aᵀ)[i, j] = Σ_l C[i, l] A[j, l].
        for j in 0..d {
            for i in 0..d {
                for l in 0..d {
                    k[(i + d * j, l + d * j)] += a[(i, l)];
                    k[(i + d * j, i + d * l)] += a[(j, l)];
                }
            }
        }
        Lyapunov { d, lu: k.lu() }
    }

    /// C with A C + C Aᵀ + R = 0.
    fn solve(&self, r: &DMatrix<f64>) -> DMatrix<f64> {
        let rhs = DVector::from_iterator(self.d * self.d, r.iter().map(|v| -v));
        let v = self
            .lu
            .solve(&rhs)
            .expect("the Lyapunov operator is regular");
        DMatrix::from_column_slice(self.d, self.d, v.as_slice())
    }
}

/// The stationary covariance of dX = A X dt + noise with covariance rate Q.
fn lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> DMatrix<f64> {
    Lyapunov::new(a).solve(q)
}

/// δ⟨P_m0⟩/φ for each m0 from the derivative of the Lyapunov equation in Φ: with A = A₀ + A₁
/// (A₁ linear in Φ) and C = C₀ + C₁ + …, A₀C₁ + C₁A₀ᵀ + A₁C₀ + C₀A₁ᵀ = 0.
fn linear_response(m: &Model, gamma: &[f64], m0s: &[(i64, i64)], phi: C) -> Vec<C> {
    let sh = Sheet::new(m);
    // m0 = (0, 0) is never a difference n − l of the drift's sum (l ≠ n): no stress.
    let a0 = sh.drift(m, gamma, true, (0, 0), C::new(0.0, 0.0));
    let op = Lyapunov::new(&a0);
    let c0 = op.solve(&sh.noise(m));
    m0s.iter()
        .map(|&m0| {
            let a1 = sh.drift(m, gamma, false, m0, phi);
            let c1 = op.solve(&(&a1 * &c0 + &c0 * a1.transpose()));
            sh.p_mean(&c1, m0) / phi
        })
        .collect()
}

#[test]
fn the_bubble_is_the_linear_response_of_the_stress_source_to_a_static_stress() {
    // δ⟨P_m⟩ = −Π(m) Φ_m for the linearised sheet (OU modes at rates Γ_a, noise w_a), with Γ
    // random apart from Γ_{−n} = Γ_n, for a complex Φ (the response is complex-linear in Φ_m,
    // Φ_{−m} does not enter).
    let mut rng = Lcg(19);
    for (kind, n) in [(ModeKind::Square, 2), (ModeKind::Disk, 3)] {
        for noise in [Noise::Conserved, Noise::White] {
            let m = model(0.1, kind, n, noise);
            let gamma = random_gamma(&m, &mut rng);
            let pi = bubble::pair_sum_direct(&m, &gamma);
            let m0s = [(1, 0), (1, 1), (2, 1), (0, 3), (-3, 1), (2, 2)];
            let resp = linear_response(&m, &gamma, &m0s, C::new(0.6, -0.8));
            for (&m0, &got) in m0s.iter().zip(&resp) {
                let want = -pi[bubble::index(n, m0.0, m0.1)];
                assert!(want < 0.0, "{kind:?} {m0:?}: some pair has a×b ≠ 0");
                assert!(
                    (got.re / want - 1.0).abs() < 1e-12 && (got.im / want).abs() < 1e-12,
                    "{kind:?} N={n} {noise:?} m={m0:?}: Lyapunov {got} vs −Π {want}"
                );
            }
        }
    }
}

#[test]
fn the_lyapunov_linear_response_is_the_derivative_of_the_stressed_sheets_covariance() {
    // The derivative equation above against the stressed sheet itself: the full Lyapunov
    // equation at Φ = ±εφ, ±2εφ, differentiated by Richardson's central difference (P_m is
    // odd in Φ, so the error is O(ε⁴)).
    let mut rng = Lcg(7);
    let m = model(0.3, ModeKind::Square, 2, Noise::Conserved);
    let gamma = random_gamma(&m, &mut rng);
    let sh = Sheet::new(&m);
    let (m0, phi) = ((2, 1), C::new(0.6, -0.8));
    let p_at = |e: f64| {
        let a = sh.drift(&m, &gamma, true, m0, phi * e);
        sh.p_mean(&lyapunov(&a, &sh.noise(&m)), m0)
    };
    let eps = 1e-3;
    let d1 = (p_at(eps) - p_at(-eps)) / (2.0 * eps);
    let d2 = (p_at(2.0 * eps) - p_at(-2.0 * eps)) / (4.0 * eps);
    let rich = (d1 * 4.0 - d2) / 3.0 / phi;
    let lin = linear_response(&m, &gamma, &[m0], phi)[0];
    assert!((rich - lin).norm() < 1e-8 * lin.norm(), "{rich} vs {lin}");
    // The stressed sheet is not linear in Φ (the plain difference carries the O(ε²) term
    // Richardson removes), so the agreement above is that of a derivative, not an identity.
    assert!((d1 / phi - lin).norm() > 10.0 * (rich - lin).norm());
}

#[test]
fn the_cubic_term_is_the_gradient_of_e4_with_its_eighth() {
    // THEORY.md §9: E₄ = ⅛ Σ_{m≠0} |P_m|²/|m|⁴, P_m = Σ_{a+b=m} |a×b|² ξ_a ξ_b, and the cubic
    // term of §1 (the paper's triple sum, `langevin::cubic::triple_sum`) is ∂E₄/∂ξ_{−n} =
    // ½(∂_p + i∂_q)E₄ for ξ_n = p + iq. E₄ is quartic in each coordinate, so the central
    // difference with one Richardson step is exact but for rounding.
    let mut rng = Lcg(17);
    for (kind, n) in [(ModeKind::Square, 2), (ModeKind::Disk, 3)] {
        let ms = ModeSet::new(kind, n).unwrap();
        let modes = ms.modes();
        let mut xi = std::collections::HashMap::new();
        for &(x, y) in &modes {
            if (x, y) > (-x, -y) {
                let z = C::new(rng.next() - 0.5, rng.next() - 0.5);
                xi.insert((x, y), z);
                xi.insert((-x, -y), z.conj());
            }
        }
        let e4 = |f: &std::collections::HashMap<(i64, i64), C>| {
            let mut p = std::collections::HashMap::new();
            for &a in &modes {
                for &b in &modes {
                    let w = (cross(a, b) as f64).powi(2);
                    *p.entry((a.0 + b.0, a.1 + b.1)).or_insert(C::new(0.0, 0.0)) +=
                        f[&a] * f[&b] * w;
                }
            }
            p.iter()
                .filter(|(m, _)| **m != (0, 0))
                .map(|(m, pm)| pm.norm_sqr() / ((m.0 * m.0 + m.1 * m.1) as f64).powi(2))
                .sum::<f64>()
                / 8.0
        };
        let cubic = fvk_sce::langevin::cubic::triple_sum(&ms, &|x, y| xi[&(x, y)]);
        for ((x, y), want) in cubic {
            if (x, y) < (-x, -y) {
                continue;
            }
            let shifted = |dp: f64, dq: f64| {
                let mut f = xi.clone();
                let z = f[&(x, y)] + C::new(dp, dq);
                f.insert((x, y), z);
                f.insert((-x, -y), z.conj());
                e4(&f)
            };
            let h = 1e-2;
            let d = |dir: C| {
                let c1 = (shifted(h * dir.re, h * dir.im) - shifted(-h * dir.re, -h * dir.im))
                    / (2.0 * h);
                let c2 = (shifted(2.0 * h * dir.re, 2.0 * h * dir.im)
                    - shifted(-2.0 * h * dir.re, -2.0 * h * dir.im))
                    / (4.0 * h);
                (4.0 * c1 - c2) / 3.0
            };
            let got = C::new(d(C::new(1.0, 0.0)), d(C::new(0.0, 1.0))) * 0.5;
            assert!(
                (got - want).norm() <= 1e-11 * want.norm(),
                "{kind:?} ({x},{y}): ∂E₄ {got} vs cubic term {want}"
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The routes of Π against each other
// ---------------------------------------------------------------------------------------------

#[test]
fn white_noise_bubble_is_the_equilibrium_bubble() {
    // THEORY.md §10: with S = 1/(2Γ), S_a/(Γ_a+Γ_b) symmetrised over the pair is S_a S_b.
    let mut rng = Lcg(10);
    for kind in [ModeKind::Square, ModeKind::Disk] {
        let m = model(0.2, kind, 4, Noise::White);
        let gamma = random_gamma(&m, &mut rng);
        let pi = bubble::pair_sum_direct(&m, &gamma);
        let ms = &m.modes;
        let mut eq = vec![0.0; pi.len()];
        for a in ms.modes() {
            for b in ms.modes() {
                let (sa, sb) = (
                    0.5 / gamma[ms.index(a.0, a.1)],
                    0.5 / gamma[ms.index(b.0, b.1)],
                );
                eq[bubble::index(4, a.0 + b.0, a.1 + b.1)] +=
                    (cross(a, b) as f64).powi(4) * sa * sb;
            }
        }
        for (p, e) in pi.iter().zip(&eq) {
            assert!((p - e).abs() <= 1e-13 * e.abs(), "{kind:?}: {p} vs {e}");
        }
    }
}

#[test]
fn the_fast_pair_sum_equals_every_ordered_pair() {
    let mut rng = Lcg(11);
    for kind in [ModeKind::Square, ModeKind::Disk] {
        for n in 1..=7 {
            for noise in [Noise::Conserved, Noise::White] {
                let m = model(0.1, kind, n, noise);
                let gamma = random_symmetric_gamma(&m, &mut rng);
                let want = bubble::pair_sum_direct(&m, &gamma);
                let mut got = vec![f64::NAN; want.len()];
                PairSum::new(&m.modes).compute(&m, &gamma, &mut got);
                for (g, w) in got.iter().zip(&want) {
                    assert!(
                        (g - w).abs() <= 1e-13 * w.abs(),
                        "{kind:?} N={n}: {g} vs {w}"
                    );
                }
            }
        }
    }
}

#[test]
fn the_exponential_sum_meets_its_stated_accuracy_between_its_sample_points() {
    // Points off the sum's own measuring grid (random in ln x), over ranges like the lattice's.
    let mut rng = Lcg(12);
    for (lo, hi) in [(1.0, 1.0), (0.3, 1e3), (2.0, 4e9), (1e-3, 1e12)] {
        for rtol in [1e-6, 1e-10, 1e-13] {
            let es = ExpSum::new(lo, hi, rtol);
            assert!(
                es.rel_err <= rtol,
                "[{lo}, {hi}] {rtol}: measured {}",
                es.rel_err
            );
            for _ in 0..400 {
                let x = lo * (hi / lo).powf(rng.next());
                let e = (x * es.eval(x) - 1.0).abs();
                assert!(e <= rtol, "[{lo}, {hi}] {rtol} at {x}: {e}");
            }
        }
    }
}

#[test]
fn the_fft_route_matches_the_pair_sum_within_its_stated_accuracy() {
    // Relative to the screened propagator's denominator |m|⁴ + Π everywhere, and relative to
    // Π itself for |m|_∞ ≤ N. Beyond, towards the corners of the m plane, the pairs a + b = m
    // left are nearly parallel to m: (a×m)⁴ ≪ |a|⁴|m|⁴, and the separable expansion's terms
    // cancel to that ratio, so rounding, not the exponential sum, sets the relative error of Π
    // there (while Π ≪ |m|⁴ keeps the propagator exact).
    let mut rng = Lcg(13);
    for kind in [ModeKind::Square, ModeKind::Disk] {
        for (n, noise) in [
            (6, Noise::Conserved),
            (10, Noise::Conserved),
            (8, Noise::White),
        ] {
            let m = model(0.1, kind, n, noise);
            for gamma in [sce_gamma(&m).unwrap(), random_lattice_gamma(&m, &mut rng)] {
                let want = bubble::pair_sum_direct(&m, &gamma);
                for rtol in [1e-6, 1e-10] {
                    let mut got = vec![f64::NAN; want.len()];
                    let mut route = ExpSumFft::new(&m.modes, rtol);
                    route.compute(&m, &gamma, &mut got);
                    let stated = route.last.as_ref().unwrap().rel_err;
                    assert!(stated <= rtol / 2.0);
                    let h = 2 * n as i64;
                    for mx in -h..=h {
                        for my in -h..=h {
                            let i = bubble::index(n, mx, my);
                            let m4 = ((mx * mx + my * my) as f64).powi(2);
                            let err = (got[i] - want[i]).abs();
                            assert!(
                                err <= rtol * (m4 + want[i]),
                                "{kind:?} N={n} ({mx},{my}): {} vs {}",
                                got[i],
                                want[i]
                            );
                            if mx.abs().max(my.abs()) <= n as i64 {
                                assert!(err <= rtol * want[i], "({mx},{my}) rel {}", err / want[i]);
                            }
                        }
                    }
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The screened operator and its solution
// ---------------------------------------------------------------------------------------------

#[test]
fn the_screened_operator_with_no_bubble_is_the_first_order_operator_exactly() {
    // Π scaled to 0 through the test hook: σ = 1 − ρ = 0, so the screening's correction is the
    // transform of zeros and the first order's value is left bit for bit.
    let mut rng = Lcg(14);
    for kind in [ModeKind::Square, ModeKind::Disk] {
        for n in [1, 4, 9] {
            for noise in [Noise::Conserved, Noise::White] {
                let m = model(0.37, kind, n, noise);
                let gamma = random_lattice_gamma(&m, &mut rng);
                let (mut a, mut b) = (vec![0.0; gamma.len()], vec![1.0; gamma.len()]);
                FftOperator::new(&m).apply(&gamma, &mut a);
                ScreenedOperator::new(&m)
                    .with_pi_scale(0.0)
                    .apply(&gamma, &mut b);
                assert_eq!(a, b, "{kind:?} N={n} {noise:?}");
            }
        }
    }
}

#[test]
fn with_no_bubble_the_screened_iteration_finds_the_first_order_solution_exactly() {
    for kind in [ModeKind::Square, ModeKind::Disk] {
        let m = model(0.1, kind, 8, Noise::Conserved);
        let first = sce_gamma(&m).unwrap();
        let mut op = ScreenedOperator::new(&m).with_pi_scale(0.0);
        let s = solve(&m, &mut op, LatticeParams::default(), Instant::now()).unwrap();
        assert_eq!(s.gamma, first, "{kind:?}");
        // And with the bubble the solution moves: the check above is not vacuous.
        let screened = fvk_sce::lattice::sce_gamma_with(&m, Closure::Screened).unwrap();
        let i = m.modes.index(1, 0);
        assert!(
            screened[i] < 0.9 * first[i],
            "{} vs {}",
            screened[i],
            first[i]
        );
    }
}

#[test]
fn the_screened_fft_operator_equals_its_direct_sum_on_both_routes() {
    let mut rng = Lcg(15);
    for kind in [ModeKind::Square, ModeKind::Disk] {
        for n in 1..=6 {
            for noise in [Noise::Conserved, Noise::White] {
                let m = model(0.2, kind, n, noise);
                let gamma = random_lattice_gamma(&m, &mut rng);
                let mut want = vec![0.0; gamma.len()];
                NaiveScreenedOperator::new(&m).apply(&gamma, &mut want);
                // Rounding (six transforms) for the pair sum; the asked accuracy of Π for the
                // FFT route.
                for (route, tol) in [(Route::Pairs, 1e-12), (Route::Fft, 1e-10)] {
                    let mut got = vec![0.0; gamma.len()];
                    ScreenedOperator::with_route(&m, route, 1e-12).apply(&gamma, &mut got);
                    for (x, y) in m.modes.modes() {
                        let i = m.modes.index(x, y);
                        assert!(
                            (got[i] / want[i] - 1.0).abs() < tol,
                            "{kind:?} N={n} {route:?} ({x},{y}): {} vs {}",
                            got[i],
                            want[i]
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn the_screened_solution_satisfies_its_equation_by_the_direct_sum() {
    for kind in [ModeKind::Square, ModeKind::Disk] {
        for noise in [Noise::Conserved, Noise::White] {
            let m = model(0.1, kind, 6, noise);
            let s = solve_with(
                &m,
                Closure::Screened,
                LatticeParams::default(),
                Instant::now(),
                &Quiet,
            )
            .unwrap();
            assert_eq!(s.closure, Closure::Screened);
            assert!(s.start_sweeps > 0 && s.residual <= 1e-12);
            let mut t = vec![0.0; s.gamma.len()];
            NaiveScreenedOperator::new(&m).apply(&s.gamma, &mut t);
            for (x, y) in m.modes.modes() {
                let i = m.modes.index(x, y);
                assert!(
                    (t[i] / s.gamma[i] - 1.0).abs() < 1e-11,
                    "{kind:?} {noise:?} ({x},{y})"
                );
            }
        }
    }
}

#[test]
fn the_screened_equation_itself_has_the_lattice_symmetries() {
    // Solved with the direct sum, which assumes no symmetry, from a start that has none.
    let mut rng = Lcg(16);
    for kind in [ModeKind::Square, ModeKind::Disk] {
        let m = model(0.1, kind, 4, Noise::Conserved);
        let start: Vec<f64> = sce_gamma(&m)
            .unwrap()
            .iter()
            .map(|g| g * (1.0 + 0.2 * rng.next()))
            .collect();
        let mut op = NaiveScreenedOperator::new(&m);
        let s = solve_from(
            &m,
            &mut op,
            LatticeParams::default(),
            &start,
            Instant::now(),
            &Quiet,
        )
        .unwrap();
        let at = |x: i64, y: i64| s.gamma[m.modes.index(x, y)];
        for (x, y) in m.modes.modes() {
            for (u, v) in [(-x, -y), (-y, x), (x, -y), (y, x)] {
                assert!(
                    (at(u, v) / at(x, y) - 1.0).abs() < 1e-11,
                    "{kind:?} ({x},{y})"
                );
            }
        }
    }
}

#[test]
fn both_routes_of_the_bubble_give_the_same_screened_solution() {
    let m = model(0.1, ModeKind::Square, 12, Noise::Conserved);
    let solve_by = |route| {
        let mut op = ScreenedOperator::with_route(&m, route, 1e-12);
        let first = sce_gamma(&m).unwrap();
        let p = LatticeParams::default();
        solve_from(&m, &mut op, p, &first, Instant::now(), &Quiet)
            .unwrap()
            .gamma
    };
    let (a, b) = (solve_by(Route::Pairs), solve_by(Route::Fft));
    for (x, y) in m.modes.modes() {
        let i = m.modes.index(x, y);
        assert!((a[i] / b[i] - 1.0).abs() < 1e-11, "({x},{y})");
    }
}

#[test]
fn a_tolerance_below_rounding_names_the_screened_iteration_and_what_it_reached() {
    let m = model(0.1, ModeKind::Square, 6, Noise::Conserved);
    let p = LatticeParams {
        tol: 1e-19,
        to_rounding: false,
        ..Default::default()
    };
    // The first order cannot reach 1e-19 either: start the screened iteration by hand.
    let first = sce_gamma(&m).unwrap();
    let mut op = ScreenedOperator::new(&m);
    let e = solve_from(&m, &mut op, p, &first, Instant::now(), &Quiet).unwrap_err();
    assert_eq!(e.exit_code(), 1);
    let msg = e.to_string();
    assert!(
        msg.contains("screened lattice iteration") && msg.contains("residual"),
        "{msg}"
    );
}

#[test]
fn the_first_order_closure_is_the_unchanged_default() {
    let m = model(0.1, ModeKind::Disk, 7, Noise::Conserved);
    assert_eq!(Closure::default(), Closure::First);
    assert_eq!(
        fvk_sce::lattice::sce_gamma_with(&m, Closure::First).unwrap(),
        sce_gamma(&m).unwrap()
    );
    assert_eq!(
        serde_json::to_string(&Closure::Screened).unwrap(),
        "\"screened\""
    );
}

// ---------------------------------------------------------------------------------------------
// The command
// ---------------------------------------------------------------------------------------------

fn lattice_json(args: &[&str]) -> serde_json::Value {
    let out = assert_cmd::Command::cargo_bin("fvk-sce")
        .unwrap()
        .args(["lattice", "--g", "0.1", "--n", "6", "--json"])
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

#[test]
fn lattice_closure_screened_reports_its_closure_and_its_start() {
    let first = lattice_json(&[]);
    let screened = lattice_json(&["--closure", "screened"]);
    assert_eq!(first["closure"], "first");
    assert_eq!(first["start_sweeps"], 0);
    assert_eq!(screened["closure"], "screened");
    assert!(screened["start_sweeps"].as_u64().unwrap() > 0);
    // Screening lowers the self-energy: Γ₁ (mode (1, 0), grid index [N+1][N]) drops.
    let g1 = |v: &serde_json::Value| v["gamma"][7][6].as_f64().unwrap();
    assert!(
        g1(&screened) < g1(&first),
        "{} vs {}",
        g1(&screened),
        g1(&first)
    );
}

#[test]
fn an_unknown_closure_is_refused_with_the_valid_names_and_exit_code_2() {
    let out = assert_cmd::Command::cargo_bin("fvk-sce")
        .unwrap()
        .args(["lattice", "--g", "0.1", "--n", "4", "--closure", "second"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--closure") && err.contains("first, screened"),
        "{err}"
    );
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
}
