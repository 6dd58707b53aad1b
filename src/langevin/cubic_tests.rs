//! The cubic term's own tests: its wider builds against the baseline build, its grid rule, the
//! evaluation on the independent modes against the one on the half spectrum.

use super::C;

/// Whether two complex values are the same bits in both parts.
fn same(a: C, b: C) -> bool {
    a.re.to_bits() == b.re.to_bits() && a.im.to_bits() == b.im.to_bits()
}

mod build_tests {
    use super::super::*;
    use super::same;
    use crate::langevin::rng::Rng;

    use crate::langevin::float::Build;

    /// N(ξ) of a random ξ in the baseline build and in every wider build the processor has
    /// (AVX2, AVX-512): the same bits, in both precisions.
    fn same_bits<T: SpectralFloat>() {
        for (kind, n) in [
            (crate::modes::ModeKind::Square, 5),
            (crate::modes::ModeKind::Disk, 20),
        ] {
            let ms = ModeSet::new(kind, n).unwrap();
            let mut cubic = Cubic::<T>::with_precision(&ms);
            let mut rng = Rng::new(11);
            let mut xi = vec![C::new(0.0, 0.0); cubic.spectrum_len()];
            for &(h, _, _) in cubic.half_modes() {
                xi[h] = C::new(rng.normal(), rng.normal());
            }
            let mut base = xi.clone();
            cubic.build = Build::Baseline;
            let e_base = cubic.eval_with_energy(&xi, &mut base);
            assert!(base.iter().any(|v| v.norm() > 0.0));
            for build in Build::available() {
                cubic.build = build;
                let mut a = xi.clone();
                let ea = cubic.eval_with_energy(&xi, &mut a);
                assert_eq!(
                    ea.to_bits(),
                    e_base.to_bits(),
                    "{kind:?} N = {n}: energy ({build:?})"
                );
                for (i, (x, y)) in a.iter().zip(&base).enumerate() {
                    assert!(
                        same(*x, *y),
                        "{kind:?} N = {n}, entry {i}: {x} against {y} ({build:?})"
                    );
                }
            }
        }
    }

    #[test]
    fn every_build_gives_the_baseline_bits() {
        same_bits::<f64>();
        same_bits::<f32>();
    }
}

mod grid_tests {
    use super::super::grid_for;

    #[test]
    fn grids_dealias_and_follow_the_rule() {
        // 4N + 2 itself when it fits; the next fitting size otherwise.
        assert_eq!(grid_for(4), 18);
        assert_eq!(grid_for(12), 54);
        assert_eq!(grid_for(20), 84);
        assert_eq!(grid_for(32), 144);
        for n in 1..200 {
            let m = grid_for(n);
            assert!(m > 4 * n && m.is_multiple_of(2), "N = {n}: {m}");
        }
    }
}

mod mode_tests {
    use super::super::*;
    use super::same;
    use crate::langevin::rng::Rng;
    use crate::modes::ModeKind;

    /// `eval_modes` on the independent modes against `eval` on the half spectrum they stand
    /// for (the k_y = 0 partners conjugated, zero elsewhere): the same bits, also after an
    /// `eval` of a spectrum that is nonzero off the set (which `eval_modes` must not see).
    fn modes_as_spectrum<T: SpectralFloat>() {
        for (kind, n) in [(ModeKind::Square, 5), (ModeKind::Disk, 12)] {
            let ms = ModeSet::new(kind, n).unwrap();
            let mut cubic = Cubic::<T>::with_precision(&ms);
            let mut rng = Rng::new(5);
            let modes = cubic.half_modes().to_vec();
            let x: Vec<C> = modes
                .iter()
                .map(|_| C::new(rng.normal(), rng.normal()))
                .collect();
            let mut xi = vec![C::new(0.0, 0.0); cubic.spectrum_len()];
            for (&(h, kx, ky), v) in modes.iter().zip(&x) {
                xi[h] = *v;
                if ky == 0 {
                    xi[cubic.index(-kx, 0)] = v.conj();
                }
            }
            let mut full = vec![C::new(0.0, 0.0); xi.len()];
            cubic.eval(&xi, &mut full);
            // A spectrum with values on the whole box, off the set too.
            let junk: Vec<C> = (0..xi.len())
                .map(|_| C::new(rng.normal(), rng.normal()))
                .collect();
            let mut scratch = vec![C::new(0.0, 0.0); xi.len()];
            cubic.eval(&junk, &mut scratch);
            let mut out = vec![C::new(0.0, 0.0); modes.len()];
            cubic.eval_modes(&x, &mut out);
            assert!(out.iter().any(|v| v.norm() > 0.0));
            for (j, (&(h, kx, ky), o)) in modes.iter().zip(&out).enumerate() {
                assert!(
                    same(*o, full[h]),
                    "{kind:?} N = {n}, mode {j} ({kx}, {ky}): {o} against {}",
                    full[h]
                );
            }
        }
    }

    #[test]
    fn eval_modes_gives_the_bits_of_eval() {
        modes_as_spectrum::<f64>();
        modes_as_spectrum::<f32>();
    }
}
