//! What the thermal-sheet examples share: the protocol of `sample` (MALA with the exponential
//! proposal) for the exact S_n of the square box at half-width `n` and coupling `g`.

/// The dimensionless step ε and the proposals per run for exact sampling at (g, N), divided by
/// `scale` (10 with `--quick`): acceptance near one half or above, ε smaller as the number of
/// coordinates (2 per mode) and the nonlinearity grow; the proposals give every band of |n|
/// ≥ 2 an error of a few tenths of a per cent over 6 runs (docs: the thermal sheet). Beyond
/// N = 12, ε = 0.06 (N ≤ 16) and 0.04 at g < 1 keep the acceptance near one half (0.53 and 0.52
/// at g = 0.01 in short runs); τ_int of S_1 stays a few tens of proposals there, so the same
/// 100,000 proposals still give errors of a few tenths of a per cent. At N = 64 (four times the
/// coordinates of N = 32) ε = 0.025 at g < 1 (acceptance 0.62 at g = 0.01 in a short run; 0.035
/// gave 0.44); ε = 0.4 at g ≥ 1 still gives 0.80.
pub fn sample_protocol(g: f64, n: usize, scale: u64) -> (f64, u64) {
    let eps = match (n, g >= 1.0) {
        (4, false) => 0.25,
        (8, false) => 0.15,
        (..=12, false) => 0.1,
        (..=16, false) => 0.06,
        (..=32, false) => 0.04,
        (_, false) => 0.025,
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
