//! The cubic term's own tests: its AVX2 build against the baseline build, its grid rule.

mod build_tests {
    use super::super::*;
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
                        x.re.to_bits() == y.re.to_bits() && x.im.to_bits() == y.im.to_bits(),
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
