//! Shared pieces of the 2-D FFTs: the transform length both the lattice operator
//! ([`crate::lattice::fft`]) and the simulator's pseudo-spectral cubic term use.

/// Smallest L ≥ `min` whose prime factors are 2, 3, 5, 7 (fast sizes for rustfft), preferring
/// even L (realfft's even-length transforms are faster; DEPENDENCIES.md: 81×81 ≈ 44 µs against
/// 96×96 ≈ 39 µs).
pub fn fft_len(min: usize) -> usize {
    let smooth = |mut x: usize| {
        for p in [2, 3, 5, 7] {
            while x.is_multiple_of(p) {
                x /= p;
            }
        }
        x == 1
    };
    (min..)
        .find(|&x| x.is_multiple_of(2) && smooth(x))
        .unwrap_or(min)
}

#[cfg(test)]
mod tests {
    use super::fft_len;

    #[test]
    fn fft_len_is_even_smooth_and_minimal() {
        assert_eq!(fft_len(17), 18);
        assert_eq!(fft_len(81), 84);
        assert_eq!(fft_len(97), 98);
        assert_eq!(fft_len(2), 2);
    }
}
