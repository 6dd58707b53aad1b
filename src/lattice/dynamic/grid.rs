//! The time representation of the dynamic closure: where R_n(t), C_n(t) and the bubbles live, and
//! how they go to frequency and back. Two kinds behind one trait ([`TimeGrid`]):
//!
//! - [`LogGrid`], the fast one: nodes uniform near 0 and geometric beyond, in t from 0 to many
//!   times the slowest relaxation time and in ω from 0 to far above the fastest rate, so a few
//!   hundred nodes span the N⁴ range of rates; the transforms are the Filon matrices of
//!   [`super::filon`], applied to blocks of functions as matrix products;
//! - [`UniformGrid`], the dense oracle: t_j = jh, the trapezoid rule in t and ω, by FFT.
//!
//! Functions are stored row by row (`rows × len`, row-major): one row per mode or per stress
//! momentum.

use super::filon;
use nalgebra::{DMatrix, DMatrixView, DMatrixViewMut};
use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

type C = Complex<f64>;

/// A time grid with its frequency grid and transforms. Every grid starts at t = 0 and ω = 0.
pub trait TimeGrid: Send + Sync {
    /// The time nodes, t₀ = 0.
    fn times(&self) -> &[f64];
    /// The frequency nodes, ω₀ = 0.
    fn freqs(&self) -> &[f64];
    /// F(ω) = ∫_0^∞ f(t) e^{iωt} dt of each row of `f` (`rows × nt`) into `re`, `im`
    /// (`rows × nω`).
    fn forward(&self, f: &[f64], rows: usize, re: &mut [f64], im: &mut [f64]);
    /// Only the real part of [`TimeGrid::forward`]: ∫_0^∞ f(t) cos ωt dt.
    fn forward_cos(&self, f: &[f64], rows: usize, re: &mut [f64]);
    /// ∫_0^∞ F(ω) cos ωt dω of each row of `fw` (`rows × nω`) into `out` (`rows × nt`). For a
    /// causal f, f(t) = (2/π)·this of Re F; for an even one, f(t) = (1/π)·this of F.
    fn cosine(&self, fw: &[f64], rows: usize, out: &mut [f64]);
    /// ∫_0^∞ f(t) dt of one row.
    fn integral(&self, f: &[f64]) -> f64;
}

/// How far the log grids reach, in units of the rates they must resolve (Γ_min, Γ_max).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Span {
    /// Points per decade of the geometric part (both grids).
    pub per_decade: f64,
    /// The time grid turns geometric at `t_switch/Γ_max` …
    pub t_switch: f64,
    /// … and ends at `t_end/Γ_min` (C_n has decayed by e^{-t_end} there).
    pub t_end: f64,
    /// The frequency grid turns geometric at `w_switch·Γ_min` …
    pub w_switch: f64,
    /// … and ends at `w_end·Γ_max`, where an exact 1/ω² tail takes over.
    pub w_end: f64,
}

impl Default for Span {
    /// 15 points per decade: S_n within 1.2e-5 of the dense route at N = 2 and within 1.1e-5
    /// of 30 points per decade at disk N = 16 and 24 (quintic pieces); the ends keep the
    /// truncation far below that (e^{-40} in t; the 1/ω⁴ rest of the tail at 300 Γ_max is
    /// ~(1/300)³).
    fn default() -> Self {
        Span {
            per_decade: 15.0,
            t_switch: 0.5,
            t_end: 40.0,
            w_switch: 0.5,
            w_end: 300.0,
        }
    }
}

/// Nodes 0, h, 2h, … up to `switch`, then geometric with ratio r = 10^{1/per_decade} past
/// `end`, where h is the geometric part's first spacing (switch·(r − 1)) rounded so the uniform
/// part ends exactly at `switch`.
pub fn nodes(switch: f64, per_decade: f64, end: f64) -> Vec<f64> {
    let r = 10f64.powf(1.0 / per_decade);
    let n0 = (1.0 / (r - 1.0)).ceil().max(filon::DEG as f64) as usize;
    let h0 = switch / n0 as f64;
    let mut x: Vec<f64> = (0..n0).map(|j| j as f64 * h0).collect();
    let mut v = switch;
    while v < end * r {
        x.push(v);
        v *= r;
    }
    x
}

/// The multi-scale grid: Filon matrices between a log time grid and a log frequency grid.
pub struct LogGrid {
    t: Vec<f64>,
    w: Vec<f64>,
    /// Re and Im of ∫ · e^{iωt} dt, nω × nt (column-major for the products).
    fre: DMatrix<f64>,
    fim: DMatrix<f64>,
    /// ∫ · cos ωt dω with the 1/ω² tail, nt × nω.
    cos: DMatrix<f64>,
}

impl std::fmt::Debug for LogGrid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "LogGrid {{ nt: {}, nw: {} }}",
            self.t.len(),
            self.w.len()
        )
    }
}

impl LogGrid {
    /// The grid resolving rates between `gmin` and `gmax` with `span`.
    pub fn new(gmin: f64, gmax: f64, span: Span) -> Self {
        let t = nodes(span.t_switch / gmax, span.per_decade, span.t_end / gmin);
        let w = nodes(span.w_switch * gmin, span.per_decade, span.w_end * gmax);
        let (nt, nw) = (t.len(), w.len());
        let e = filon::matrix(&t, &w);
        let fre = DMatrix::from_fn(nw, nt, |i, j| e[i * nt + j].re);
        let fim = DMatrix::from_fn(nw, nt, |i, j| e[i * nt + j].im);
        let c = filon::matrix(&w, &t);
        let wk = w[nw - 1];
        let cos = DMatrix::from_fn(nt, nw, |i, j| {
            c[i * nw + j].re
                + if j == nw - 1 {
                    filon::tail_weight(wk, t[i])
                } else {
                    0.0
                }
        });
        LogGrid {
            t,
            w,
            fre,
            fim,
            cos,
        }
    }

    /// Bytes the grid's matrices hold.
    pub fn matrix_bytes(&self) -> usize {
        8 * (3 * self.t.len() * self.w.len())
    }
}

/// out (rows × n_out, row-major) = f (rows × n_in, row-major) · Mᵀ, M n_out × n_in: in
/// column-major terms out_cm (n_out × rows) = M · f_cm (n_in × rows).
fn apply(m: &DMatrix<f64>, f: &[f64], rows: usize, out: &mut [f64]) {
    let (n_out, n_in) = m.shape();
    let fv = DMatrixView::from_slice(&f[..rows * n_in], n_in, rows);
    let mut ov = DMatrixViewMut::from_slice(&mut out[..rows * n_out], n_out, rows);
    ov.gemm(1.0, m, &fv, 0.0);
}

impl TimeGrid for LogGrid {
    fn times(&self) -> &[f64] {
        &self.t
    }
    fn freqs(&self) -> &[f64] {
        &self.w
    }
    fn forward(&self, f: &[f64], rows: usize, re: &mut [f64], im: &mut [f64]) {
        apply(&self.fre, f, rows, re);
        apply(&self.fim, f, rows, im);
    }
    fn forward_cos(&self, f: &[f64], rows: usize, re: &mut [f64]) {
        apply(&self.fre, f, rows, re);
    }
    fn cosine(&self, fw: &[f64], rows: usize, out: &mut [f64]) {
        apply(&self.cos, fw, rows, out);
    }
    fn integral(&self, f: &[f64]) -> f64 {
        // Row ω = 0 of the forward matrix: the interpolant's quadrature weights.
        (0..self.t.len()).map(|j| self.fre[(0, j)] * f[j]).sum()
    }
}

/// The dense grid t_j = jh (j < T), ω_k = kπ/(Th) (k ≤ T): trapezoid rules in both, by FFTs of
/// length 2T, so that the discrete forward and cosine transforms are exact inverses.
pub struct UniformGrid {
    h: f64,
    t: Vec<f64>,
    w: Vec<f64>,
    fft: Arc<dyn Fft<f64>>,
}

impl std::fmt::Debug for UniformGrid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "UniformGrid {{ h: {}, T: {} }}", self.h, self.t.len())
    }
}

impl UniformGrid {
    /// `len` points of step `h`.
    pub fn new(h: f64, len: usize) -> Self {
        let t = (0..len).map(|j| j as f64 * h).collect();
        let w = (0..=len)
            .map(|k| k as f64 * std::f64::consts::PI / (len as f64 * h))
            .collect();
        // rustfft's inverse is Σ_j x_j e^{+2πijk/L}: the sign of ∫ f e^{iωt} dt.
        let fft = FftPlanner::new().plan_fft_inverse(2 * len);
        UniformGrid { h, t, w, fft }
    }

    /// The step h.
    pub fn step(&self) -> f64 {
        self.h
    }

    /// Σ_j x_j e^{iπjk/T} for two real rows packed as x = a + ib.
    fn transform_pair(&self, a: &[f64], b: Option<&[f64]>) -> Vec<C> {
        let l = 2 * self.t.len();
        let mut buf = vec![C::new(0.0, 0.0); l];
        for (j, z) in buf.iter_mut().enumerate().take(a.len()) {
            *z = C::new(a[j], b.map_or(0.0, |b| b[j]));
        }
        self.fft.process(&mut buf);
        buf
    }
}

impl TimeGrid for UniformGrid {
    fn times(&self) -> &[f64] {
        &self.t
    }
    fn freqs(&self) -> &[f64] {
        &self.w
    }
    fn forward(&self, f: &[f64], rows: usize, re: &mut [f64], im: &mut [f64]) {
        let (nt, nw) = (self.t.len(), self.w.len());
        let l = 2 * nt;
        for r in 0..rows {
            let row = &f[r * nt..(r + 1) * nt];
            let z = self.transform_pair(row, None);
            for k in 0..nw {
                re[r * nw + k] = self.h * (z[k].re - 0.5 * row[0]);
                im[r * nw + k] = self.h * z[k].im;
            }
            debug_assert_eq!(z.len(), l);
        }
    }
    fn forward_cos(&self, f: &[f64], rows: usize, re: &mut [f64]) {
        let (nt, nw) = (self.t.len(), self.w.len());
        let mut r = 0;
        while r < rows {
            let a = &f[r * nt..(r + 1) * nt];
            let b = (r + 1 < rows).then(|| &f[(r + 1) * nt..(r + 2) * nt]);
            let z = self.transform_pair(a, b);
            // Both rows real: Z(k) = A(k) + iB(k), A(−k) = conj A(k): Re A = Re(Z(k) + Z(−k))/2,
            // Re B = Im(Z(k) + Z(−k))/2.
            let l = 2 * nt;
            for k in 0..nw {
                let zm = z[(l - k) % l];
                re[r * nw + k] = self.h * (0.5 * (z[k].re + zm.re) - 0.5 * a[0]);
                if let Some(b) = b {
                    re[(r + 1) * nw + k] = self.h * (0.5 * (z[k].im + zm.im) - 0.5 * b[0]);
                }
            }
            r += 2;
        }
    }
    fn cosine(&self, fw: &[f64], rows: usize, out: &mut [f64]) {
        // Δω [F_0/2 + Σ_{k<T} F_k cos(ω_k t_j) + F_T cos(πj)/2], the Hermitian-even sequence of
        // length 2T: X_k = X_{2T−k} = F_k, whose transform is twice the bracket.
        let (nt, nw) = (self.t.len(), self.w.len());
        let l = 2 * nt;
        let dw = self.w[1];
        let mut r = 0;
        while r < rows {
            let a = &fw[r * nw..(r + 1) * nw];
            let b = (r + 1 < rows).then(|| &fw[(r + 1) * nw..(r + 2) * nw]);
            let mut buf = vec![C::new(0.0, 0.0); l];
            for k in 0..nw {
                let z = C::new(a[k], b.map_or(0.0, |b| b[k]));
                buf[k] = z;
                if k > 0 && k < nt {
                    buf[l - k] = z;
                }
            }
            self.fft.process(&mut buf);
            for j in 0..nt {
                out[r * nt + j] = 0.5 * dw * buf[j].re;
                if b.is_some() {
                    out[(r + 1) * nt + j] = 0.5 * dw * buf[j].im;
                }
            }
            r += 2;
        }
    }
    fn integral(&self, f: &[f64]) -> f64 {
        self.h * (f.iter().sum::<f64>() - 0.5 * f[0])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_exponentials(g: &dyn TimeGrid, rates: &[f64], tol: f64) {
        let (t, w) = (g.times(), g.freqs());
        let (nt, nw) = (t.len(), w.len());
        let rows = rates.len();
        let f: Vec<f64> = rates
            .iter()
            .flat_map(|&a| t.iter().map(move |&x| (-a * x).exp()))
            .collect();
        let (mut re, mut im) = (vec![0.0; rows * nw], vec![0.0; rows * nw]);
        g.forward(&f, rows, &mut re, &mut im);
        let mut rc = vec![0.0; rows * nw];
        g.forward_cos(&f, rows, &mut rc);
        for (r, &a) in rates.iter().enumerate() {
            for k in 0..nw {
                let exact = C::new(1.0, 0.0) / C::new(a, -w[k]);
                let got = C::new(re[r * nw + k], im[r * nw + k]);
                assert!(
                    (got / exact - 1.0).norm() < tol,
                    "rate {a} ω {}: {got} vs {exact}",
                    w[k]
                );
                assert!((rc[r * nw + k] - got.re).abs() <= 1e-12 * exact.norm());
            }
        }
        // Back: f(t) = (2/π) ∫ Re F cos ωt dω with the exact Re F = a/(a² + ω²).
        let fw: Vec<f64> = rates
            .iter()
            .flat_map(|&a| w.iter().map(move |&x| a / (a * a + x * x)))
            .collect();
        let mut back = vec![0.0; rows * nt];
        g.cosine(&fw, rows, &mut back);
        for r in 0..rows {
            for j in 1..nt {
                let got = 2.0 / std::f64::consts::PI * back[r * nt + j];
                assert!(
                    (got - f[r * nt + j]).abs() < tol,
                    "rate {} t {}",
                    rates[r],
                    t[j]
                );
            }
        }
    }

    #[test]
    fn the_log_grid_transforms_exponentials_of_every_rate_in_its_range() {
        let span = Span {
            per_decade: 20.0,
            ..Span::default()
        };
        let g = LogGrid::new(1.0, 1e4, span);
        check_exponentials(&g, &[1.0, 10.0, 317.0, 1e4], 1e-5);
        // The default density: the quintic pieces' error grows like (r − 1)^6.
        let g = LogGrid::new(1.0, 1e4, Span::default());
        check_exponentials(&g, &[1.0, 10.0, 317.0, 1e4], 5e-5);
    }

    #[test]
    fn the_uniform_grid_is_its_own_inverse() {
        let g = UniformGrid::new(0.01, 512);
        let f: Vec<f64> = (0..2 * 512)
            .map(|i| ((i % 512) as f64 * 0.013).sin() + (i / 512) as f64)
            .collect();
        let nw = g.freqs().len();
        let mut re = vec![0.0; 2 * nw];
        g.forward_cos(&f, 2, &mut re);
        let mut back = vec![0.0; 2 * 512];
        g.cosine(&re, 2, &mut back);
        for j in 0..2 * 512 {
            let got = 2.0 / std::f64::consts::PI * back[j];
            assert!((got - f[j]).abs() < 1e-12, "{j}: {got} vs {}", f[j]);
        }
    }
}
