//! What the thermal-sheet examples share: the protocol of `sample` (MALA with the exponential
//! proposal) for the exact S_n of the square box at half-width `n` and coupling `g`.

/// The dimensionless step ε and the proposals per run for exact sampling at (g, N), divided by
/// `scale` (10 with `--quick`): acceptance near one half or above, ε smaller as the number of
/// coordinates (2 per mode) and the nonlinearity grow; the proposals give every band of |n|
/// ≥ 2 an error of a few tenths of a per cent over 6 runs (docs: the thermal sheet).
pub fn sample_protocol(g: f64, n: usize, scale: u64) -> (f64, u64) {
    let eps = match (n, g >= 1.0) {
        (4, false) => 0.25,
        (8, false) => 0.15,
        (_, false) => 0.1,
        (4, true) => 1.0,
        (8, true) => 0.6,
        _ => 0.4,
    };
    let steps = match n {
        4 => 400_000,
        8 => 150_000,
        _ => 100_000,
    };
    (eps, steps / scale)
}
