//! Shared pieces of the 2-D FFTs: the transform length both the lattice operator
//! ([`crate::lattice::fft`]) and the simulator's pseudo-spectral cubic term use, and a planned
//! complex 2-D transform ([`Plan2`]) for the screened closure's operators.

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

type C = Complex<f64>;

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

/// A complex L×L transform planned once, with its scratch: the forward transform takes a grid
/// `[x][y]` (row-major) to its spectrum in the transposed layout `[k_y][k_x]`, the inverse takes
/// that layout back (unnormalised, as rustfft). Rows known to be zero are skipped in the first
/// pass.
pub struct Plan2 {
    l: usize,
    fwd: Arc<dyn Fft<f64>>,
    inv: Arc<dyn Fft<f64>>,
    scratch: Vec<C>,
}

impl std::fmt::Debug for Plan2 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Plan2 {{ l: {} }}", self.l)
    }
}

/// `dst[j][i] = src[i][j]` for L×L grids, in 32×32 blocks.
pub fn transpose(src: &[C], dst: &mut [C], l: usize) {
    transpose_columns(src, dst, l, l);
}

/// `dst[j][i] = src[i][j]` for the first `cols` columns j of an L×L grid.
pub fn transpose_columns(src: &[C], dst: &mut [C], l: usize, cols: usize) {
    transpose_block(src, dst, l, 0..l, cols);
}

/// `dst[j][i] = src[i][j]` for the rows i in `rows` and the first `cols` columns j.
fn transpose_block(src: &[C], dst: &mut [C], l: usize, rows: std::ops::Range<usize>, cols: usize) {
    const B: usize = 32;
    for ib in rows.clone().step_by(B) {
        for jb in (0..cols).step_by(B) {
            for i in ib..(ib + B).min(rows.end) {
                for j in jb..(jb + B).min(cols) {
                    dst[j * l + i] = src[i * l + j];
                }
            }
        }
    }
}

impl Plan2 {
    /// Plans for side `l`.
    pub fn new(l: usize) -> Self {
        let mut planner = FftPlanner::new();
        let fwd = planner.plan_fft_forward(l);
        let inv = planner.plan_fft_inverse(l);
        let len = fwd
            .get_inplace_scratch_len()
            .max(inv.get_inplace_scratch_len());
        Plan2 {
            l,
            fwd,
            inv,
            scratch: vec![C::new(0.0, 0.0); len],
        }
    }

    /// The side L.
    pub fn len(&self) -> usize {
        self.l
    }

    /// Whether L = 0 (never for a planned grid).
    pub fn is_empty(&self) -> bool {
        self.l == 0
    }

    /// Forward transform of `buf` (`[x][y]`, overwritten) into `out` (`[k_y][k_x]`). Only the
    /// rows `x` in `rows` (indices into the first axis) may be nonzero.
    pub fn forward(&mut self, buf: &mut [C], out: &mut [C], rows: impl Iterator<Item = usize>) {
        let l = self.l;
        for r in rows {
            self.fwd
                .process_with_scratch(&mut buf[r * l..(r + 1) * l], &mut self.scratch);
        }
        transpose(buf, out, l);
        self.fwd.process_with_scratch(out, &mut self.scratch);
    }

    /// [`Plan2::forward`] for a grid that is zero outside the rows |x| ≤ `b` (wrapped: rows
    /// 0..=b and L−b..L), computing only the rows k_y ≤ L/2 of the spectrum (the rest of `out`
    /// is left as it was): enough when the spectrum is even in k_y. The zero rows are neither
    /// transformed nor read.
    pub fn forward_half(&mut self, buf: &mut [C], out: &mut [C], b: usize) {
        let l = self.l;
        let h = l / 2 + 1;
        let b = b.min((l - 1) / 2);
        // Two calls, each over consecutive rows (rustfft transforms a buffer in chunks of L).
        self.fwd
            .process_with_scratch(&mut buf[..(b + 1) * l], &mut self.scratch);
        if b > 0 {
            self.fwd
                .process_with_scratch(&mut buf[(l - b) * l..], &mut self.scratch);
        }
        transpose_block(buf, out, l, 0..b + 1, h);
        transpose_block(buf, out, l, l - b..l, h);
        for j in 0..h {
            out[j * l + b + 1..j * l + l - b]
                .iter_mut()
                .for_each(|z| *z = C::new(0.0, 0.0));
        }
        self.fwd
            .process_with_scratch(&mut out[..h * l], &mut self.scratch);
    }

    /// Inverse of [`Plan2::forward`], unnormalised: `spec` (`[k_y][k_x]`, overwritten) into
    /// `out` (`[x][y]`).
    pub fn inverse(&mut self, spec: &mut [C], out: &mut [C]) {
        self.inv.process_with_scratch(spec, &mut self.scratch);
        transpose(spec, out, self.l);
        self.inv.process_with_scratch(out, &mut self.scratch);
    }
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
