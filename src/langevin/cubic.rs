//! The cubic term of `eq:fvk fourier dmnless`, N_n = ½ Σ_{l1≠n} Σ_{l2,l3} V ξ_l1 ξ_l2 ξ_l3, by the
//! pseudo-spectral route of THEORY.md §5 and by the direct triple sum (the oracle).
//!
//! With [a, b] = a_xx b_yy + a_yy b_xx − 2a_xy b_xy, P = [ξ, ξ], Φ_m = P_m/|m|⁴ (Φ₀ = 0), the term
//! is N = ½[ξ, Φ] restricted to the mode set. On a real grid of M ≥ 4N + 1 points per axis the
//! products alias nothing into the modes that are kept, so the result equals the truncated
//! triple sum to rounding. Eight real 2-D transforms a call; each is pruned to the spectral
//! columns that can be nonzero (|k_y| ≤ N for ξ and N, ≤ 2N for P and Φ), which is about half of
//! the column transforms.

use crate::modes::{cross, ModeSet};
use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

type C = Complex<f64>;

/// A spectral field on the half spectrum: index kx_mod_M · (M/2 + 1) + ky, ky ∈ [0, M/2].
pub type Spectrum = Vec<C>;

/// The pseudo-spectral evaluator with its plans and scratch.
pub struct Cubic {
    n: i64,
    m: usize,
    half: usize,
    /// Half-spectrum indices and wave vectors of the mode set's modes with ky > 0 or
    /// (ky = 0, kx > 0): the independent half.
    pub(crate) half_modes: Vec<(usize, i64, i64)>,
    /// Whether each half-spectrum index is in the mode set (either half).
    in_set: Vec<bool>,
    r2c: Arc<dyn RealToComplex<f64>>,
    c2r: Arc<dyn ComplexToReal<f64>>,
    cf: Arc<dyn Fft<f64>>,
    ci: Arc<dyn Fft<f64>>,
    /// ξ_xx, ξ_yy, ξ_xy and one Φ derivative on the real grid.
    real: [Vec<f64>; 4],
    phi: Spectrum,
    /// −k_x², −k_y², −k_x k_y and 1/|k|⁴ (0 at k = 0) per half-spectrum index.
    dxx: Vec<f64>,
    dyy: Vec<f64>,
    dxy: Vec<f64>,
    inv_k4: Vec<f64>,
    work: Vec<f64>,
    spec: Spectrum,
    cols: Vec<C>,
    row_c: Vec<C>,
    row_r: Vec<f64>,
    scratch_r: Vec<C>,
    scratch_c: Vec<C>,
}

impl std::fmt::Debug for Cubic {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Cubic {{ n: {}, m: {} }}", self.n, self.m)
    }
}

impl Cubic {
    /// Plans for the mode set `modes` on the smallest even 2·3·5·7-smooth grid ≥ 4N + 1.
    pub fn new(modes: &ModeSet) -> Self {
        let n = modes.n as i64;
        let m = crate::fft2::fft_len(4 * modes.n + 1);
        let half = m / 2 + 1;
        let mut rp = RealFftPlanner::<f64>::new();
        let r2c = rp.plan_fft_forward(m);
        let c2r = rp.plan_fft_inverse(m);
        let mut cp = FftPlanner::new();
        let cf = cp.plan_fft_forward(m);
        let ci = cp.plan_fft_inverse(m);
        let zero = C::new(0.0, 0.0);
        let mut in_set = vec![false; m * half];
        let mut half_modes = Vec::new();
        for kx in -n..=n {
            for ky in 0..=n {
                if modes.contains(kx, ky) {
                    let i = (kx.rem_euclid(m as i64) as usize) * half + ky as usize;
                    in_set[i] = true;
                    if ky > 0 || kx > 0 {
                        half_modes.push((i, kx, ky));
                    }
                }
            }
        }
        let sr = r2c.get_scratch_len().max(c2r.get_scratch_len());
        let waves: Vec<(f64, f64)> = (0..m * half)
            .map(|i| {
                let (ix, ky) = (i / half, i % half);
                let kx = if ix > m / 2 {
                    ix as i64 - m as i64
                } else {
                    ix as i64
                };
                (kx as f64, ky as f64)
            })
            .collect();
        let sc = cf
            .get_inplace_scratch_len()
            .max(ci.get_inplace_scratch_len());
        Cubic {
            n,
            m,
            half,
            half_modes,
            in_set,
            r2c,
            c2r,
            cf,
            ci,
            real: [
                vec![0.0; m * m],
                vec![0.0; m * m],
                vec![0.0; m * m],
                vec![0.0; m * m],
            ],
            phi: vec![zero; m * half],
            dxx: Vec::new(),
            dyy: Vec::new(),
            dxy: Vec::new(),
            inv_k4: Vec::new(),
            work: vec![0.0; m * m],
            spec: vec![zero; m * half],
            cols: vec![zero; m * half],
            row_c: vec![zero; half],
            row_r: vec![0.0; m],
            scratch_r: vec![zero; sr],
            scratch_c: vec![zero; sc],
        }
        .with_waves(&waves)
    }

    fn with_waves(mut self, waves: &[(f64, f64)]) -> Self {
        self.dxx = waves.iter().map(|w| -w.0 * w.0).collect();
        self.dyy = waves.iter().map(|w| -w.1 * w.1).collect();
        self.dxy = waves.iter().map(|w| -w.0 * w.1).collect();
        self.inv_k4 = waves
            .iter()
            .map(|w| {
                let k2 = w.0 * w.0 + w.1 * w.1;
                if k2 > 0.0 {
                    1.0 / (k2 * k2)
                } else {
                    0.0
                }
            })
            .collect();
        self
    }

    /// Grid points per axis.
    pub fn grid(&self) -> usize {
        self.m
    }

    /// Length of a [`Spectrum`].
    pub fn spectrum_len(&self) -> usize {
        self.m * self.half
    }

    /// The independent half of the mode set (k_y > 0, or k_y = 0 and k_x > 0) as (half-spectrum
    /// index, k_x, k_y), in the order in which checkpoints store ξ.
    pub fn half_modes(&self) -> &[(usize, i64, i64)] {
        &self.half_modes
    }

    /// Half-spectrum index of (kx, ky), ky ≥ 0.
    pub fn index(&self, kx: i64, ky: i64) -> usize {
        (kx.rem_euclid(self.m as i64) as usize) * self.half + ky as usize
    }

    /// Real field from the spectrum `self.spec` whose columns ky > kmax are zero:
    /// f(x, y) = Σ_k s_k e^{ik·r} (unnormalised inverse).
    fn inverse(&mut self, kmax: usize, dst: usize) {
        let (m, half) = (self.m, self.half);
        let kc = kmax.min(half - 1) + 1;
        for ky in 0..kc {
            for x in 0..m {
                self.cols[ky * m + x] = self.spec[x * half + ky];
            }
        }
        // One call over all needed columns: rustfft transforms each length-M chunk.
        self.ci
            .process_with_scratch(&mut self.cols[..kc * m], &mut self.scratch_c);
        let zero = C::new(0.0, 0.0);
        for x in 0..m {
            for ky in 0..half {
                self.row_c[ky] = if ky <= kmax {
                    self.cols[ky * m + x]
                } else {
                    zero
                };
            }
            // realfft rejects a nonzero imaginary DC (and Nyquist) part, even from rounding.
            self.row_c[0].im = 0.0;
            self.row_c[half - 1].im = 0.0;
            let out = &mut self.real[dst][x * m..(x + 1) * m];
            self.c2r
                .process_with_scratch(&mut self.row_c, out, &mut self.scratch_r)
                .expect("lengths fixed at construction");
        }
    }

    /// Spectrum of the real field in `self.work`, normalised (1/M²), kept for |kx|, ky ≤ kmax and
    /// written to `self.spec` (other entries zero).
    fn forward(&mut self, kmax: usize) {
        let (m, half) = (self.m, self.half);
        for x in 0..m {
            self.row_r.copy_from_slice(&self.work[x * m..(x + 1) * m]);
            self.r2c
                .process_with_scratch(&mut self.row_r, &mut self.row_c, &mut self.scratch_r)
                .expect("lengths fixed at construction");
            for ky in 0..=kmax.min(half - 1) {
                self.cols[ky * m + x] = self.row_c[ky];
            }
        }
        let zero = C::new(0.0, 0.0);
        self.spec.iter_mut().for_each(|s| *s = zero);
        let norm = 1.0 / (m * m) as f64;
        let k = kmax as i64;
        let kc = kmax.min(half - 1) + 1;
        self.cf
            .process_with_scratch(&mut self.cols[..kc * m], &mut self.scratch_c);
        for ky in 0..kc {
            for kx in -k..=k {
                let ix = kx.rem_euclid(m as i64) as usize;
                self.spec[ix * half + ky] = self.cols[ky * m + ix] * norm;
            }
        }
    }

    /// Put −k_a k_b · `xi` into `self.spec` for the derivative ∂_a∂_b (a, b ∈ {x, y}).
    fn derivative(&mut self, xi: &[C], which: usize) {
        let f = match which {
            0 => &self.dxx,
            1 => &self.dyy,
            _ => &self.dxy,
        };
        for ((s, x), f) in self.spec.iter_mut().zip(xi).zip(f) {
            *s = x * f;
        }
    }

    /// N(ξ) of `eq:fvk fourier dmnless` into `out` (both half spectra; `out` is zero off the
    /// mode set).
    pub fn eval(&mut self, xi: &[C], out: &mut [C]) {
        let n = self.n as usize;
        let m2 = self.m * self.m;
        for d in 0..3 {
            self.derivative(xi, d);
            self.inverse(n, d);
        }
        // P = [ξ, ξ] = 2(ξ_xx ξ_yy − ξ_xy²).
        for i in 0..m2 {
            let (a, b, c) = (self.real[0][i], self.real[1][i], self.real[2][i]);
            self.work[i] = 2.0 * (a * b - c * c);
        }
        self.forward(2 * n);
        for (s, w) in self.spec.iter_mut().zip(&self.inv_k4) {
            *s *= w;
        }
        self.phi.copy_from_slice(&self.spec);
        // Q = [ξ, Φ] = ξ_xx Φ_yy + ξ_yy Φ_xx − 2 ξ_xy Φ_xy, one Φ derivative at a time in slot 3.
        self.work.iter_mut().for_each(|w| *w = 0.0);
        for (d, partner, factor) in [(1usize, 0usize, 1.0), (0, 1, 1.0), (2, 2, -2.0)] {
            let phi = std::mem::take(&mut self.phi);
            self.derivative(&phi, d);
            self.phi = phi;
            self.inverse(2 * n, 3);
            for i in 0..m2 {
                self.work[i] += factor * self.real[partner][i] * self.real[3][i];
            }
        }
        self.forward(n);
        for ((o, s), &keep) in out.iter_mut().zip(&self.spec).zip(&self.in_set) {
            *o = if keep { s * 0.5 } else { C::new(0.0, 0.0) };
        }
    }
}

/// The direct triple sum of the cubic term (O(K³) for K modes): the oracle for [`Cubic`].
/// `xi(kx, ky)` gives ξ at any mode (both halves).
pub fn triple_sum(modes: &ModeSet, xi: &dyn Fn(i64, i64) -> C) -> Vec<((i64, i64), C)> {
    let all = modes.modes();
    let mut out = Vec::with_capacity(all.len());
    for &n in &all {
        let mut s = C::new(0.0, 0.0);
        for &l1 in &all {
            if l1 == n {
                continue;
            }
            let d = ((n.0 - l1.0).pow(2) + (n.1 - l1.1).pow(2)) as f64;
            let c1 = (cross(n, l1) as f64).powi(2) / (d * d);
            let x1 = xi(l1.0, l1.1);
            for &l2 in &all {
                let l3 = (n.0 - l1.0 - l2.0, n.1 - l1.1 - l2.1);
                if !modes.contains(l3.0, l3.1) {
                    continue;
                }
                let c23 = (cross(l2, l3) as f64).powi(2);
                s += x1 * xi(l2.0, l2.1) * xi(l3.0, l3.1) * (c1 * c23);
            }
        }
        out.push((n, s * 0.5));
    }
    out
}
