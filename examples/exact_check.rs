//! Prints u(q) = Γ/x⁴, Γ′ and erfcx for the mpmath cross-check recorded in docs/benchmarks.md.
fn main() {
    for &g in &[0.0, 1e-12, 0.1, 0.9, 20.0, 1e3, 1e6] {
        let s = fvk_sce::continuum::ExactGamma::new(g, 1.0);
        for &q in &[
            1.0,
            1.0 - 1e-12,
            1.0 - 1e-6,
            0.999,
            0.9,
            0.7,
            0.5,
            1e-3,
            1e-20,
            1e-80,
            1e-300,
        ] {
            println!(
                "{g:e} {q:e} {:e} {:e} {:e}",
                s.u(q),
                s.dgamma(q) / (q * q * q),
                s.z(q)
            );
        }
    }
}
