//! `eq:disc integ equ` in O(N² log N) a sweep, exactly (to rounding), from THEORY.md §2.
//!
//! With m = n − l and F_l = w_l/Γ_l (w_l = |l|² for conserved noise, 1 for white; F = 0 off the
//! mode set and at l = 0) the sum is
//! Σ_{m≠0} F_{n−m} (n×m)⁴/|m|⁴. Writing vectors as complex numbers, n×m = Im(n̄m) and
//! (Im z)⁴ = (z⁴ − 4z³z̄ + 6z²z̄² − 4zz̄³ + z̄⁴)/16, so with e_k(m) = e^{ikθ_m}:
//!
//! ```text
//! Σ = (1/16) [ 6|n|⁴ C₀ + 2 Re(n̄⁴ C₄) − 8|n|² Re(n̄² C₂) ],   C_k = Σ_{m≠0} F_{n−m} e_k(m),
//! ```
//!
//! and C₀ = Σ F − F_n. C₂, C₄ are linear convolutions of F with fixed kernels on [−2N, 2N]²,
//! computed by complex 2-D FFTs of a periodic length L ≥ 4N + 1 (no wrap-around for outputs in
//! [−N, N]²); the kernels are transformed once in [`FftOperator::new`]. Three 2-D FFTs a sweep,
//! no allocation after construction.

use super::{LatticeProblem, Operator};
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

type C = Complex<f64>;

use crate::fft2::fft_len;

/// Bytes the operator allocates for half-width N: six L×L complex arrays.
pub fn memory_bytes(n: usize) -> u128 {
    let l = fft_len(4 * n + 1) as u128;
    6 * 16 * l * l
}

/// The FFT operator with its plans, kernel spectra and scratch.
pub struct FftOperator {
    g: f64,
    noise: crate::model::Noise,
    n: i64,
    l: usize,
    modes: Vec<(i64, i64)>,
    side: usize,
    fwd: Arc<dyn Fft<f64>>,
    inv: Arc<dyn Fft<f64>>,
    /// Kernel spectra of e₂ and e₄ (transposed frequency layout), each scaled by 1/L².
    h2: Vec<C>,
    h4: Vec<C>,
    f: Vec<C>,
    tmp: Vec<C>,
    c2: Vec<C>,
    c4: Vec<C>,
    scratch: Vec<C>,
    /// The relative rounding of the last apply (see [`Operator::rounding`]).
    rounding: f64,
    /// Per grid index, the absolute rounding of the last apply's T_n (0 off the modes).
    scale: Vec<f64>,
}

impl std::fmt::Debug for FftOperator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "FftOperator {{ n: {}, l: {} }}", self.n, self.l)
    }
}

fn transpose(src: &[C], dst: &mut [C], l: usize) {
    const B: usize = 32;
    for ib in (0..l).step_by(B) {
        for jb in (0..l).step_by(B) {
            for i in ib..(ib + B).min(l) {
                for j in jb..(jb + B).min(l) {
                    dst[j * l + i] = src[i * l + j];
                }
            }
        }
    }
}

impl FftOperator {
    /// Plan the FFTs and transform the kernels for `problem`.
    pub fn new(problem: &LatticeProblem) -> Self {
        let n = problem.modes.n as i64;
        let l = fft_len(4 * problem.modes.n + 1);
        let mut planner = FftPlanner::new();
        let fwd = planner.plan_fft_forward(l);
        let inv = planner.plan_fft_inverse(l);
        let scratch_len = fwd
            .get_inplace_scratch_len()
            .max(inv.get_inplace_scratch_len());
        let zero = C::new(0.0, 0.0);
        let mut op = FftOperator {
            g: problem.g,
            noise: problem.noise,
            n,
            l,
            modes: problem.modes.modes(),
            side: problem.modes.side(),
            fwd,
            inv,
            h2: vec![zero; l * l],
            h4: vec![zero; l * l],
            f: vec![zero; l * l],
            tmp: vec![zero; l * l],
            c2: vec![zero; l * l],
            c4: vec![zero; l * l],
            scratch: vec![zero; scratch_len],
            rounding: 0.0,
            scale: vec![0.0; problem.modes.side() * problem.modes.side()],
        };
        let norm = 1.0 / (l * l) as f64;
        for (k, which) in [(2, 0), (4, 1)] {
            let mut buf = vec![zero; l * l];
            for mx in -2 * n..=2 * n {
                for my in -2 * n..=2 * n {
                    if (mx, my) == (0, 0) {
                        continue;
                    }
                    let z = C::new(mx as f64, my as f64);
                    let e = (z / z.norm()).powi(k);
                    buf[op.wrap(mx, my)] = e * norm;
                }
            }
            op.forward(&mut buf);
            if which == 0 {
                op.h2.copy_from_slice(&op.tmp);
            } else {
                op.h4.copy_from_slice(&op.tmp);
            }
        }
        op
    }

    /// Per index of the (2N+1)² grid, the absolute rounding of the last apply's T_n (0 off the
    /// modes): what [`Operator::rounding`] divides by T_n, and what an operator built on this
    /// one adds its own part to.
    pub fn rounding_scale(&self) -> &[f64] {
        &self.scale
    }

    /// FFT length per axis.
    pub fn len(&self) -> usize {
        self.l
    }

    /// Whether the grid is empty (never: L ≥ 5).
    pub fn is_empty(&self) -> bool {
        self.l == 0
    }

    fn wrap(&self, x: i64, y: i64) -> usize {
        let l = self.l as i64;
        (x.rem_euclid(l) * l + y.rem_euclid(l)) as usize
    }

    /// Forward 2-D FFT of `buf` (row-major [x][y]); result in `self.tmp` as [k_y][k_x].
    fn forward(&mut self, buf: &mut [C]) {
        self.fwd.process_with_scratch(buf, &mut self.scratch);
        transpose(buf, &mut self.tmp, self.l);
        self.fwd
            .process_with_scratch(&mut self.tmp, &mut self.scratch);
    }

    /// Inverse of [`Self::forward`] (unnormalised): `spec` as [k_y][k_x] in, `out` as [x][y].
    fn inverse(
        inv: &Arc<dyn Fft<f64>>,
        spec: &mut [C],
        out: &mut [C],
        scratch: &mut [C],
        l: usize,
    ) {
        inv.process_with_scratch(spec, scratch);
        transpose(spec, out, l);
        inv.process_with_scratch(out, scratch);
    }
}

impl Operator for FftOperator {
    fn rounding(&self) -> f64 {
        self.rounding
    }

    fn apply(&mut self, gamma: &[f64], out: &mut [f64]) {
        let zero = C::new(0.0, 0.0);
        self.f.iter_mut().for_each(|x| *x = zero);
        let n = self.n;
        let side = self.side as i64;
        let idx = |x: i64, y: i64| ((x + n) * side + (y + n)) as usize;
        let mut total = 0.0;
        for i in 0..self.modes.len() {
            let (x, y) = self.modes[i];
            let fl = self.noise.weight((x * x + y * y) as f64) / gamma[idx(x, y)];
            total += fl;
            let w = self.wrap(x, y);
            self.f[w] = C::new(fl, 0.0);
        }
        let mut f = std::mem::take(&mut self.f);
        self.forward(&mut f);
        self.f = f;
        for i in 0..self.tmp.len() {
            self.c2[i] = self.tmp[i] * self.h2[i];
            self.c4[i] = self.tmp[i] * self.h4[i];
        }
        // f and tmp are free again: use them as outputs of the inverse transforms.
        Self::inverse(
            &self.inv,
            &mut self.c2,
            &mut self.f,
            &mut self.scratch,
            self.l,
        );
        Self::inverse(
            &self.inv,
            &mut self.c4,
            &mut self.tmp,
            &mut self.scratch,
            self.l,
        );
        out.iter_mut().for_each(|x| *x = 0.0);
        // A transform's rounding is ~ε log₂(L²) of its largest output (the convolutions C₂, C₄;
        // C₀ is a plain sum), and the combination below multiplies it by |n|⁴: where T_n is
        // much smaller than |n|⁴ max|C| (white noise, Γ ~ |n|³), rounding is relatively large.
        let (mut m2, mut m4) = (0.0f64, 0.0f64);
        for &(x, y) in &self.modes {
            let w = self.wrap(x, y);
            m2 = m2.max(self.f[w].norm());
            m4 = m4.max(self.tmp[w].norm());
        }
        let eps = f64::EPSILON * 2.0 * (self.l as f64).log2();
        self.rounding = 0.0;
        for &(x, y) in &self.modes {
            let w = self.wrap(x, y);
            let nn = C::new(x as f64, y as f64);
            let n2 = nn.norm_sqr();
            let fl = self.noise.weight(n2) / gamma[idx(x, y)];
            let c0 = total - fl;
            let (c2, c4) = (self.f[w], self.tmp[w]);
            let nb = nn.conj();
            let nb2 = nb * nb;
            let s =
                (6.0 * n2 * n2 * c0 + 2.0 * (nb2 * nb2 * c4).re - 8.0 * n2 * (nb2 * c2).re) / 16.0;
            out[idx(x, y)] = self.g * n2 * n2 + 0.5 * s;
            let scale = eps * n2 * n2 * (8.0 * m2 + 2.0 * m4) / 32.0;
            self.scale[idx(x, y)] = scale;
            self.rounding = self.rounding.max(scale / out[idx(x, y)]);
        }
    }
}
