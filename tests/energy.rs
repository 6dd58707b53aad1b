//! The energy E = E₂ + E₄ of THEORY.md §9 beside the cubic term (src/langevin/cubic.rs): E₄
//! against the direct quadruple sum, its gradient against the cubic term by central finite
//! differences in the real coordinates of a complex mode (the factor 2 of (∂_x + i∂_y)E₄ = 2N_n
//! that the Boltzmann weight exp(−2E) rests on), and the f32 route beside the f64 one.

use fvk_sce::langevin::cubic::{quartic_sum, triple_sum, Cubic};
use fvk_sce::langevin::rng::Rng;
use fvk_sce::modes::{ModeKind, ModeSet};
use rustfft::num_complex::Complex;

type C = Complex<f64>;

/// A random real field on the mode set as a map (independent half, conjugate other half).
fn random_field(ms: &ModeSet, seed: u64, amp: f64) -> std::collections::HashMap<(i64, i64), C> {
    let mut rng = Rng::new(seed);
    let mut map = std::collections::HashMap::new();
    for (x, y) in ms.modes() {
        if y > 0 || (y == 0 && x > 0) {
            let v = C::new(rng.normal(), rng.normal()) * amp;
            map.insert((x, y), v);
            map.insert((-x, -y), v.conj());
        }
    }
    map
}

/// The half spectrum the cubic term reads (k_y ≥ 0, both k_x signs on k_y = 0).
fn spectrum(cubic: &Cubic, ms: &ModeSet, f: &std::collections::HashMap<(i64, i64), C>) -> Vec<C> {
    let mut xi = vec![C::new(0.0, 0.0); cubic.spectrum_len()];
    for (x, y) in ms.modes() {
        if y >= 0 {
            xi[cubic.index(x, y)] = f[&(x, y)];
        }
    }
    xi
}

#[test]
fn the_quartic_energy_equals_the_direct_quadruple_sum() {
    for kind in [ModeKind::Square, ModeKind::Disk] {
        for n in [1usize, 2, 3, 4] {
            let ms = ModeSet::new(kind, n).unwrap();
            let f = random_field(&ms, 11 + n as u64, 1.0);
            let mut cubic = Cubic::new(&ms);
            let xi = spectrum(&cubic, &ms, &f);
            let mut out = vec![C::new(0.0, 0.0); xi.len()];
            let e4 = cubic.eval_with_energy(&xi, &mut out);
            let direct = quartic_sum(&ms, &|x, y| f.get(&(x, y)).copied().unwrap_or_default());
            assert!(e4 > 0.0, "{kind:?} N={n}: E4 = {e4}");
            assert!(
                (e4 / direct - 1.0).abs() < 1e-12,
                "{kind:?} N={n}: {e4} vs {direct}"
            );
            // The energy route leaves N(ξ) as `eval` gives it, bit for bit.
            let mut plain = vec![C::new(0.0, 0.0); xi.len()];
            cubic.eval(&xi, &mut plain);
            assert_eq!(out, plain);
        }
    }
}

#[test]
fn the_cubic_term_is_half_the_gradient_of_the_quartic_energy() {
    // For ξ_n = x + iy, ξ_{−n} = x − iy: ∂E₄/∂x = 2 Re N_n and ∂E₄/∂y = 2 Im N_n, derived from
    // N_n = ∂E₄/∂ξ_{−n} with ξ_n, ξ_{−n} independent (docs/theory.md, "The thermal sheet's
    // energy"). Central differences with step h have error O(h²) ≈ 1e-8 relative here.
    for kind in [ModeKind::Square, ModeKind::Disk] {
        let ms = ModeSet::new(kind, 3).unwrap();
        let f = random_field(&ms, 5, 0.7);
        let mut cubic = Cubic::new(&ms);
        let xi = spectrum(&cubic, &ms, &f);
        let mut nl = vec![C::new(0.0, 0.0); xi.len()];
        cubic.eval(&xi, &mut nl);
        // The cubic term itself is checked against the triple sum in tests/langevin.rs; here
        // only that the one used is that sum.
        let direct = triple_sum(&ms, &|x, y| f.get(&(x, y)).copied().unwrap_or_default());
        let scale = direct.iter().map(|(_, v)| v.norm()).fold(0.0, f64::max);
        let h = 1e-5;
        let mut out = vec![C::new(0.0, 0.0); xi.len()];
        let mut energy = |g: &std::collections::HashMap<(i64, i64), C>| {
            cubic.eval_with_energy(&spectrum(&Cubic::new(&ms), &ms, g), &mut out)
        };
        let mut checked = 0;
        for &(x, y) in [(1, 0), (2, 0), (-3, 0), (0, 1), (1, 2), (-2, 3), (3, 1)].iter() {
            if !ms.contains(x, y) {
                continue;
            }
            let (x, y) = if y > 0 || (y == 0 && x > 0) {
                (x, y)
            } else {
                (-x, -y)
            };
            let mut grad = C::new(0.0, 0.0);
            for (k, dir) in [C::new(1.0, 0.0), C::new(0.0, 1.0)].into_iter().enumerate() {
                let shifted = |s: f64| {
                    let mut g = f.clone();
                    let v = g[&(x, y)] + dir * s;
                    g.insert((x, y), v);
                    g.insert((-x, -y), v.conj());
                    g
                };
                let d = (energy(&shifted(h)) - energy(&shifted(-h))) / (2.0 * h);
                if k == 0 {
                    grad.re = d;
                } else {
                    grad.im = d;
                }
            }
            let n_n = nl[cubic_index(&ms, x, y)];
            let want = direct.iter().find(|(m, _)| *m == (x, y)).unwrap().1;
            assert!((n_n - want).norm() < 1e-12 * scale);
            assert!(
                (grad - n_n * 2.0).norm() < 1e-7 * scale,
                "{kind:?} ({x},{y}): ∇E₄ = {grad}, 2N = {}",
                n_n * 2.0
            );
            // And not N itself: the factor is 2, not 1.
            assert!((grad - n_n).norm() > 0.3 * n_n.norm());
            checked += 1;
        }
        assert!(checked >= 5, "{kind:?}: {checked} modes");
    }
}

fn cubic_index(ms: &ModeSet, x: i64, y: i64) -> usize {
    Cubic::new(ms).index(x, y)
}

#[test]
fn the_f32_energy_follows_the_f64_one() {
    let ms = ModeSet::new(ModeKind::Square, 4).unwrap();
    let f = random_field(&ms, 3, 1.0);
    let mut c64 = Cubic::<f64>::new(&ms);
    let mut c32 = Cubic::<f32>::with_precision(&ms);
    let xi = spectrum(&c64, &ms, &f);
    let mut out = vec![C::new(0.0, 0.0); xi.len()];
    let (e64, e32) = (
        c64.eval_with_energy(&xi, &mut out),
        c32.eval_with_energy(&xi, &mut out),
    );
    assert!((e32 / e64 - 1.0).abs() < 1e-5, "{e32} vs {e64}");
}
