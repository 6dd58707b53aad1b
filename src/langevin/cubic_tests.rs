//! The cubic term's own tests: its AVX2 build against the baseline build, its grid rule.

mod build_tests {
    use super::super::*;
    use crate::langevin::rng::Rng;

    /// N(ξ) of a random ξ in the baseline build and in the AVX2 build (where the processor has
    /// it): the same bits, in both precisions.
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
            let (mut a, mut b) = (xi.clone(), xi.clone());
            let ea = cubic.eval_with_energy(&xi, &mut a);
            let was = cubic.avx2;
            cubic.avx2 = false;
            let eb = cubic.eval_with_energy(&xi, &mut b);
            assert!(a.iter().any(|v| v.norm() > 0.0));
            assert_eq!(
                ea.to_bits(),
                eb.to_bits(),
                "{kind:?} N = {n}: energy (AVX2 {was})"
            );
            for (i, (x, y)) in a.iter().zip(&b).enumerate() {
                assert!(
                    x.re.to_bits() == y.re.to_bits() && x.im.to_bits() == y.im.to_bits(),
                    "{kind:?} N = {n}, entry {i}: {x} against {y} (AVX2 {was})"
                );
            }
        }
    }

    #[test]
    fn the_avx2_build_gives_the_baseline_bits() {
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
