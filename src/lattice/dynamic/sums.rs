//! The momentum sums of the dynamic closure at every time node (THEORY.md §11):
//!
//! ```text
//! Π^R(m,t) = Σ_{a+b=m} |a×b|⁴ R_a(t) C_b(t),     Π^C(m,t) = 2 Σ_{a+b=m} |a×b|⁴ C_a(t) C_b(t),
//! σ_n(t)   = Σ_m |n×m|⁴ [C_{n−m}(t) w(m,t) − ¼ R_{n−m}(t) W^C(m,t)],
//! Σ^K_n(t) = ¼ Σ_m |n×m|⁴ C_{n−m}(t) W^C(m,t),
//! ```
//!
//! over ordered pairs of modes a, b and stress momenta m with n − m a mode. [`DirectSums`] walks
//! every pair (the oracle, O(M²) a time node); [`FftSums`] uses the separable form
//! (a×b)⁴ = Σ_k c_k a_x^{4−k} a_y^k · b_x^k b_y^{4−k} (c_k = C(4,k)(−1)^k): five convolutions a
//! sum, by 2-D FFTs of side L ≥ 4N + 1 (no wrap-around onto the outputs, as in
//! [`crate::lattice::fft`]), two real grids packed into each complex transform.
//!
//! Functions of time are stored row by row: `[mode][t]` for R, C, σ, Σ^K and `[m][t]` for the
//! stress functions, m indexing [`Geometry::stress`].

use crate::fft2::{fft_len, Plan2};
use crate::modes::{cross, ModeSet};
use rustfft::num_complex::Complex;

type C = Complex<f64>;

/// c_k = C(4,k)(−1)^k of (a×b)⁴ = Σ_k c_k a_x^{4−k} a_y^k b_x^k b_y^{4−k}.
const BINOM: [f64; 5] = [1.0, -4.0, 6.0, -4.0, 1.0];

/// The modes and the stress momenta of a mode set.
#[derive(Debug, Clone)]
pub struct Geometry {
    /// Half-width N.
    pub n: usize,
    /// The modes, in the order of [`ModeSet::modes`].
    pub modes: Vec<(i64, i64)>,
    /// Every nonzero m = a + b of two modes (also every n − l), sorted.
    pub stress: Vec<(i64, i64)>,
    /// |m|⁴ per stress momentum.
    pub m4: Vec<f64>,
    /// Index of a mode in `modes` on the (2N+1)² grid (usize::MAX off the set).
    mode_at: Vec<usize>,
    /// Index of a stress momentum in `stress` on the (4N+1)² grid (usize::MAX where none).
    stress_at: Vec<usize>,
}

impl Geometry {
    /// The geometry of `modes`.
    pub fn new(modes: &ModeSet) -> Self {
        let n = modes.n;
        let list = modes.modes();
        let side = 2 * n + 1;
        let mut mode_at = vec![usize::MAX; side * side];
        for (i, &(x, y)) in list.iter().enumerate() {
            mode_at[modes.index(x, y)] = i;
        }
        let sside = 4 * n + 1;
        let h = 2 * n as i64;
        let mut seen = vec![false; sside * sside];
        for &a in &list {
            for &b in &list {
                let (x, y) = (a.0 + b.0, a.1 + b.1);
                if (x, y) != (0, 0) {
                    seen[((x + h) * sside as i64 + (y + h)) as usize] = true;
                }
            }
        }
        let mut stress = Vec::new();
        let mut stress_at = vec![usize::MAX; sside * sside];
        for x in -h..=h {
            for y in -h..=h {
                let i = ((x + h) * sside as i64 + (y + h)) as usize;
                if seen[i] {
                    stress_at[i] = stress.len();
                    stress.push((x, y));
                }
            }
        }
        let m4 = stress
            .iter()
            .map(|&(x, y)| ((x * x + y * y) as f64).powi(2))
            .collect();
        Geometry {
            n,
            modes: list,
            stress,
            m4,
            mode_at,
            stress_at,
        }
    }

    /// Index of mode (x, y) in `modes`, if it is one.
    pub fn mode(&self, x: i64, y: i64) -> Option<usize> {
        let n = self.n as i64;
        if x.abs() > n || y.abs() > n {
            return None;
        }
        let i = self.mode_at[((x + n) * (2 * n + 1) + (y + n)) as usize];
        (i != usize::MAX).then_some(i)
    }

    /// Index of stress momentum (x, y) in `stress`, if it is one.
    pub fn stress_index(&self, x: i64, y: i64) -> Option<usize> {
        let h = 2 * self.n as i64;
        if x.abs() > h || y.abs() > h {
            return None;
        }
        let i = self.stress_at[((x + h) * (4 * self.n + 1) as i64 + (y + h)) as usize];
        (i != usize::MAX).then_some(i)
    }
}

/// The two sums of the closure at every time node of a block of `nt` nodes.
pub trait MomentumSums {
    /// Π^R (into `pir`) and Π^C (into `pic`), `[m][t]`, from R and C (`[mode][t]`).
    fn bubbles(&mut self, r: &[f64], c: &[f64], nt: usize, pir: &mut [f64], pic: &mut [f64]);
    /// σ (into `sig`) and Σ^K (into `sk`), `[mode][t]`, from R, C and the stress functions
    /// w = W^R − δ/|m|⁴ and W^C (`[m][t]`).
    #[allow(clippy::too_many_arguments)]
    fn self_energies(
        &mut self,
        r: &[f64],
        c: &[f64],
        w: &[f64],
        wc: &[f64],
        nt: usize,
        sig: &mut [f64],
        sk: &mut [f64],
    );
}

/// Every pair, term by term: the oracle of [`FftSums`].
#[derive(Debug, Clone)]
pub struct DirectSums {
    /// Per mode a: (b, m, (a×b)⁴) for every mode b with a×b ≠ 0.
    bub: Vec<Vec<(usize, usize, f64)>>,
    /// Per mode n: (m, l = n − m, (n×m)⁴) for every mode l ≠ n with n×m ≠ 0.
    sig: Vec<Vec<(usize, usize, f64)>>,
    mm: usize,
}

impl DirectSums {
    /// The pair lists of `geo`.
    pub fn new(geo: &Geometry) -> Self {
        let bub = geo
            .modes
            .iter()
            .map(|&a| {
                geo.modes
                    .iter()
                    .enumerate()
                    .filter_map(|(ib, &b)| {
                        let w = (cross(a, b) as f64).powi(4);
                        let m = geo.stress_index(a.0 + b.0, a.1 + b.1)?;
                        (w != 0.0).then_some((ib, m, w))
                    })
                    .collect()
            })
            .collect();
        let sig = geo
            .modes
            .iter()
            .map(|&n| {
                geo.modes
                    .iter()
                    .enumerate()
                    .filter_map(|(il, &l)| {
                        let m = (n.0 - l.0, n.1 - l.1);
                        let w = (cross(n, m) as f64).powi(4);
                        let im = geo.stress_index(m.0, m.1)?;
                        (w != 0.0).then_some((im, il, w))
                    })
                    .collect()
            })
            .collect();
        DirectSums {
            bub,
            sig,
            mm: geo.stress.len(),
        }
    }
}

impl MomentumSums for DirectSums {
    fn bubbles(&mut self, r: &[f64], c: &[f64], nt: usize, pir: &mut [f64], pic: &mut [f64]) {
        pir[..self.mm * nt].iter_mut().for_each(|x| *x = 0.0);
        pic[..self.mm * nt].iter_mut().for_each(|x| *x = 0.0);
        for (a, list) in self.bub.iter().enumerate() {
            let (ra, ca) = (&r[a * nt..(a + 1) * nt], &c[a * nt..(a + 1) * nt]);
            for &(b, m, w) in list {
                let cb = &c[b * nt..(b + 1) * nt];
                let (pr, pc) = (
                    &mut pir[m * nt..(m + 1) * nt],
                    &mut pic[m * nt..(m + 1) * nt],
                );
                for j in 0..nt {
                    pr[j] += w * ra[j] * cb[j];
                    pc[j] += 2.0 * w * ca[j] * cb[j];
                }
            }
        }
    }

    fn self_energies(
        &mut self,
        r: &[f64],
        c: &[f64],
        w: &[f64],
        wc: &[f64],
        nt: usize,
        sig: &mut [f64],
        sk: &mut [f64],
    ) {
        for (n, list) in self.sig.iter().enumerate() {
            let (s, k) = (
                &mut sig[n * nt..(n + 1) * nt],
                &mut sk[n * nt..(n + 1) * nt],
            );
            s.iter_mut().for_each(|x| *x = 0.0);
            k.iter_mut().for_each(|x| *x = 0.0);
            for &(m, l, x) in list {
                let (rl, cl) = (&r[l * nt..(l + 1) * nt], &c[l * nt..(l + 1) * nt]);
                let (wm, wcm) = (&w[m * nt..(m + 1) * nt], &wc[m * nt..(m + 1) * nt]);
                for j in 0..nt {
                    s[j] += x * (cl[j] * wm[j] - 0.25 * rl[j] * wcm[j]);
                    k[j] += 0.25 * x * cl[j] * wcm[j];
                }
            }
        }
    }
}

/// The sums by 2-D FFTs, one time node at a time.
pub struct FftSums {
    plan: Plan2,
    l: usize,
    n: usize,
    /// Wrapped grid index per mode and per stress momentum.
    mode_cell: Vec<usize>,
    stress_cell: Vec<usize>,
    /// Per mode: the monomials a_x^{4−k} a_y^k (k = 0..4); per stress momentum m_x^k m_y^{4−k}.
    mode_mono: Vec<[f64; 5]>,
    stress_mono: Vec<[f64; 5]>,
    buf: Vec<C>,
    spec: Vec<Vec<C>>,
    acc: Vec<C>,
    out: Vec<C>,
}

impl std::fmt::Debug for FftSums {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "FftSums {{ l: {} }}", self.l)
    }
}

/// Bytes [`FftSums`] allocates for half-width N: 14 complex L² grids.
pub fn fft_sums_bytes(n: usize) -> u128 {
    let l = fft_len(4 * n + 1) as u128;
    14 * 16 * l * l
}

impl FftSums {
    /// Plans for `geo`.
    pub fn new(geo: &Geometry) -> Self {
        let n = geo.n;
        let l = fft_len(4 * n + 1);
        let li = l as i64;
        let cell = |x: i64, y: i64| (x.rem_euclid(li) * li + y.rem_euclid(li)) as usize;
        let mono = |x: f64, y: f64| {
            let mut v = [0.0; 5];
            for (k, m) in v.iter_mut().enumerate() {
                *m = x.powi(4 - k as i32) * y.powi(k as i32);
            }
            v
        };
        let zero = C::new(0.0, 0.0);
        FftSums {
            plan: Plan2::new(l),
            l,
            n,
            mode_cell: geo.modes.iter().map(|&(x, y)| cell(x, y)).collect(),
            stress_cell: geo.stress.iter().map(|&(x, y)| cell(x, y)).collect(),
            mode_mono: geo
                .modes
                .iter()
                .map(|&(x, y)| mono(x as f64, y as f64))
                .collect(),
            // m_x^k m_y^{4−k} = mono(m_y, m_x)[k]
            stress_mono: geo
                .stress
                .iter()
                .map(|&(x, y)| mono(y as f64, x as f64))
                .collect(),
            buf: vec![zero; l * l],
            spec: vec![vec![zero; l * l]; 11],
            acc: vec![zero; l * l],
            out: vec![zero; l * l],
        }
    }

    /// Rows |x| ≤ b of the wrapped grid: the only ones a forward transform must do.
    fn rows(l: usize, b: usize) -> impl Iterator<Item = usize> {
        (0..=b).chain(l - b..l)
    }

    /// The spectra P, Q of two real grids packed as z = p + iq, whose transform is Z: at
    /// spectral index i (with −i at `neg`), P = (Z + conj Z₋)/2, Q = (Z − conj Z₋)/(2i).
    #[inline]
    fn unpack(z: C, zm: C) -> (C, C) {
        let zc = zm.conj();
        ((z + zc) * 0.5, (z - zc) * C::new(0.0, -0.5))
    }

    fn neg_index(l: usize, i: usize) -> usize {
        let (ky, kx) = (i / l, i % l);
        ((l - ky) % l) * l + (l - kx) % l
    }
}

impl MomentumSums for FftSums {
    fn bubbles(&mut self, r: &[f64], c: &[f64], nt: usize, pir: &mut [f64], pic: &mut [f64]) {
        let (l, n) = (self.l, self.n);
        let norm = 1.0 / (l * l) as f64;
        let zero = C::new(0.0, 0.0);
        for j in 0..nt {
            // spec[k] ← transform of h_k + i f_k, h_k = a_x^k a_y^{4−k} C_a = mono[4−k]·C,
            // f_k = a_x^{4−k} a_y^k R_a = mono[k]·R.
            for k in 0..5 {
                self.buf.iter_mut().for_each(|z| *z = zero);
                for (a, &cell) in self.mode_cell.iter().enumerate() {
                    let mo = &self.mode_mono[a];
                    self.buf[cell] = C::new(mo[4 - k] * c[a * nt + j], mo[k] * r[a * nt + j]);
                }
                let (buf, spec) = (&mut self.buf, &mut self.spec[k]);
                self.plan.forward(buf, spec, Self::rows(l, n));
            }
            for i in 0..l * l {
                let im = Self::neg_index(l, i);
                let mut h = [zero; 5];
                let mut f = [zero; 5];
                for k in 0..5 {
                    let (hk, fk) = Self::unpack(self.spec[k][i], self.spec[k][im]);
                    h[k] = hk;
                    f[k] = fk;
                }
                let mut prr = zero;
                let mut pcc = zero;
                for k in 0..5 {
                    prr += f[k] * h[k] * BINOM[k];
                    pcc += h[4 - k] * h[k] * (2.0 * BINOM[k]);
                }
                // Both sums are real in space: pack them as Π^R + iΠ^C.
                self.acc[i] = prr + C::new(0.0, 1.0) * pcc;
            }
            self.plan.inverse(&mut self.acc, &mut self.out);
            for (m, &cell) in self.stress_cell.iter().enumerate() {
                pir[m * nt + j] = self.out[cell].re * norm;
                pic[m * nt + j] = self.out[cell].im * norm;
            }
        }
    }

    fn self_energies(
        &mut self,
        r: &[f64],
        c: &[f64],
        w: &[f64],
        wc: &[f64],
        nt: usize,
        sig: &mut [f64],
        sk: &mut [f64],
    ) {
        let (l, n) = (self.l, self.n);
        let norm = 1.0 / (l * l) as f64;
        let zero = C::new(0.0, 0.0);
        for j in 0..nt {
            self.buf.iter_mut().for_each(|z| *z = zero);
            for (a, &cell) in self.mode_cell.iter().enumerate() {
                self.buf[cell] = C::new(c[a * nt + j], r[a * nt + j]);
            }
            self.plan
                .forward(&mut self.buf, &mut self.spec[5], Self::rows(l, n));
            // spec[k] ← transform of u_k + i v_k: m_x^k m_y^{4−k} times w and W^C.
            for k in 0..5 {
                self.buf.iter_mut().for_each(|z| *z = zero);
                for (m, &cell) in self.stress_cell.iter().enumerate() {
                    let mo = self.stress_mono[m][k];
                    self.buf[cell] = C::new(mo * w[m * nt + j], mo * wc[m * nt + j]);
                }
                let (buf, spec) = (&mut self.buf, &mut self.spec[k]);
                self.plan.forward(buf, spec, Self::rows(l, 2 * n));
            }
            let (lo, hi) = self.spec.split_at_mut(6);
            for i in 0..l * l {
                let im = Self::neg_index(l, i);
                let (cs, rs) = Self::unpack(lo[5][i], lo[5][im]);
                for k in 0..5 {
                    let (us, vs) = Self::unpack(lo[k][i], lo[k][im]);
                    let a = us * cs - vs * rs * 0.25;
                    let b = vs * cs;
                    hi[k][i] = a + C::new(0.0, 1.0) * b;
                }
            }
            for (a, _) in self.mode_cell.iter().enumerate() {
                sig[a * nt + j] = 0.0;
                sk[a * nt + j] = 0.0;
            }
            for (k, &binom) in BINOM.iter().enumerate() {
                let mut spec = std::mem::take(&mut self.spec[6 + k]);
                self.plan.inverse(&mut spec, &mut self.out);
                self.spec[6 + k] = spec;
                for (a, &cell) in self.mode_cell.iter().enumerate() {
                    // (n×m)⁴ = Σ_k c_k n_x^{4−k} n_y^k · m_y^{4−k} m_x^k
                    let coef = binom * self.mode_mono[a][k] * norm;
                    sig[a * nt + j] += coef * self.out[cell].re;
                    sk[a * nt + j] += 0.25 * coef * self.out[cell].im;
                }
            }
        }
    }
}
