//! Complex Fourier transforms of L sequences at once, one sequence per SIMD lane: the cubic
//! term's transforms along both axes ([`super::cubic`]), whose rows and columns are
//! independent sequences.
//!
//! Why our own transform: rustfft transforms one sequence at a time and spends much of its
//! work shuffling a sequence's values between lanes (a third of its instructions at M = 84 are
//! transposes and helpers); here lane l of every value belongs to sequence l, so every
//! butterfly is plain vertical arithmetic, as wide as the processor's registers (a value of
//! L lanes is 64 bytes: one AVX-512 register, two AVX2 ones, four SSE2 ones), with no
//! shuffles at all.
//!
//! The algorithm is the Stockham autosort form of the mixed-radix decimation in frequency
//! (radices 4, 2, 3, 5, 7 with dedicated butterflies, any other prime by its direct sum), the
//! largest radix last so that its stage has no twiddles. The arithmetic of a lane does not
//! depend on the lanes' count or on the instruction set that runs it (Rust neither fuses a
//! multiply and an add nor reorders sums), so every build gives the same bits on every
//! processor: `cubic::tests::build_tests`. Transforms are unnormalised, forward e^{−2πi jk/n},
//! inverse e^{+2πi jk/n}, as rustfft's.

use super::float::SpectralFloat;
use super::vector::Vector;

/// L complex numbers, lane l the l-th sequence's: 128 bytes, L = 64 / size_of::<T>().
#[derive(Clone, Copy, Debug)]
#[repr(C, align(64))]
pub(crate) struct Z<T, const L: usize> {
    pub re: [T; L],
    pub im: [T; L],
}

/// Lanes per value in precision `T`: 16 in f32, 8 in f64.
pub(crate) const fn lanes_of<T>() -> usize {
    64 / std::mem::size_of::<T>()
}

/// One Stockham stage: radix `p` on sequences of the current length p·m, at stride s.
#[derive(Debug)]
struct Stage<T> {
    p: usize,
    m: usize,
    s: usize,
    /// Forward twiddles e^{−2πi rq/(pm)}, index q·(p − 1) + r − 1 (r ≥ 1).
    tw: Vec<(T, T)>,
    /// The radix's own constants: for odd p, (cos, sin) of 2π jr/p at (j − 1)·h + r − 1,
    /// j, r = 1..=h = (p − 1)/2; for a prime without its own butterfly, e^{−2πi k/p}, k < p.
    c: Vec<(T, T)>,
}

/// A plan for transforms of length n, both directions.
#[derive(Debug)]
pub(crate) struct LanePlan<T> {
    n: usize,
    stages: Vec<Stage<T>>,
}

/// n's factors in the order the stages take them: 4s, then a 2, then odd primes rising.
fn radices(n: usize) -> Vec<usize> {
    let mut x = n;
    let mut out = Vec::new();
    while x.is_multiple_of(4) {
        out.push(4);
        x /= 4;
    }
    if x.is_multiple_of(2) {
        out.push(2);
        x /= 2;
    }
    let mut p = 3;
    while x > 1 {
        while x.is_multiple_of(p) {
            out.push(p);
            x /= p;
        }
        p += 2;
    }
    out
}

impl<T: SpectralFloat> LanePlan<T> {
    /// The plan for length `n` ≥ 2; the constants are computed in f64 and rounded once.
    pub fn new(n: usize) -> Self {
        assert!(n >= 2, "lane transform of length {n}");
        let tau = std::f64::consts::TAU;
        let mut stages = Vec::new();
        let (mut len, mut s) = (n, 1);
        for p in radices(n) {
            let m = len / p;
            let mut tw = Vec::with_capacity(m * (p - 1));
            for q in 0..m {
                for r in 1..p {
                    let a = tau * (r * q) as f64 / len as f64;
                    tw.push((T::of(a.cos()), T::of(-a.sin())));
                }
            }
            let c = if matches!(p, 3 | 5 | 7) {
                let h = (p - 1) / 2;
                let mut c = Vec::with_capacity(h * h);
                for j in 1..=h {
                    for r in 1..=h {
                        let a = tau * (j * r) as f64 / p as f64;
                        c.push((T::of(a.cos()), T::of(a.sin())));
                    }
                }
                c
            } else if p > 7 {
                (0..p)
                    .map(|k| {
                        let a = tau * k as f64 / p as f64;
                        (T::of(a.cos()), T::of(-a.sin()))
                    })
                    .collect()
            } else {
                Vec::new()
            };
            stages.push(Stage { p, m, s, tw, c });
            len = m;
            s *= p;
        }
        LanePlan { n, stages }
    }

    /// Which of the two buffers [`Self::process`] reads its input from (0 or 1): the stages
    /// alternate between them and the result is always left in buffer 0.
    pub fn input_slot(&self) -> usize {
        self.stages.len() % 2
    }

    /// Transforms the L sequences held in `bufs[self.input_slot()]` (n values each), the
    /// inverse direction if `INV`; the result is in `bufs[0]`, the other buffer is scratch.
    #[inline(always)]
    pub fn process<V: Vector<T = T>, const L: usize, const INV: bool>(
        &self,
        bufs: &mut [&mut [Z<T, L>]; 2],
    ) {
        self.process_band::<V, L, INV>(bufs, self.n);
    }

    /// The inputs [`Self::process_band`] does not read when those on k ∈ [kc, n − kc] are
    /// zero: the second and third quarters n/4 ≤ k < 3n/4 if the first stage is radix 4 and
    /// the band holds them (its butterflies then have two inputs, not four), else none. The
    /// band's other values are read and must be written (zeros).
    pub fn unread(&self, kc: usize) -> std::ops::Range<usize> {
        let st = &self.stages[0];
        if st.p == 4 && kc <= st.m {
            st.m..3 * st.m
        } else {
            0..0
        }
    }

    /// [`Self::process`] of inputs that are zero on k ∈ [kc, n − kc], leaving the inputs
    /// [`Self::unread`] names unread (the caller need not write them).
    #[inline(always)]
    pub fn process_band<V: Vector<T = T>, const L: usize, const INV: bool>(
        &self,
        bufs: &mut [&mut [Z<T, L>]; 2],
        kc: usize,
    ) {
        let band = !self.unread(kc).is_empty();
        debug_assert_eq!(
            std::mem::size_of::<V>(),
            64,
            "a vector is 64 bytes of lanes"
        );
        let n = self.n;
        assert!(bufs[0].len() >= n && bufs[1].len() >= n, "lane buffers");
        let mut from = self.input_slot();
        for (i, st) in self.stages.iter().enumerate() {
            let [a, b] = bufs;
            let (x, y): (&[Z<T, L>], &mut [Z<T, L>]) = if from == 0 {
                (&a[..n], &mut b[..n])
            } else {
                (&b[..n], &mut a[..n])
            };
            match st.p {
                4 if i == 0 && band => stage4_band::<V, L, INV>(st, x, y),
                2 => stage2::<V, L, INV>(st, x, y),
                4 => stage4::<V, L, INV>(st, x, y),
                3 => stage_odd::<V, L, 3, INV>(st, x, y),
                5 => stage_odd::<V, L, 5, INV>(st, x, y),
                7 => stage_odd::<V, L, 7, INV>(st, x, y),
                _ => stage_any::<V, L, INV>(st, x, y),
            }
            from = 1 - from;
        }
    }
}

/// A complex value of lanes in registers (also the row passes' unit, `cubic_rows.rs`).
#[derive(Clone, Copy)]
pub(crate) struct Cx<V> {
    pub re: V,
    pub im: V,
}

impl<V: Vector> Cx<V> {
    /// Loads a value of L lanes.
    #[inline(always)]
    pub fn load<const L: usize>(z: &Z<V::T, L>) -> Self {
        // SAFETY: a Z is 2 × 64 bytes; the build that runs this has V's instruction set.
        unsafe {
            Cx {
                re: V::load(z.re.as_ptr()),
                im: V::load(z.im.as_ptr()),
            }
        }
    }
    /// Stores a value of L lanes.
    #[inline(always)]
    pub fn store<const L: usize>(self, z: &mut Z<V::T, L>) {
        // SAFETY: as for load.
        unsafe {
            self.re.store(z.re.as_mut_ptr());
            self.im.store(z.im.as_mut_ptr());
        }
    }
    #[inline(always)]
    fn add(self, b: Self) -> Self {
        Cx {
            re: self.re.add(b.re),
            im: self.im.add(b.im),
        }
    }
    #[inline(always)]
    fn sub(self, b: Self) -> Self {
        Cx {
            re: self.re.sub(b.re),
            im: self.im.sub(b.im),
        }
    }
    /// a − i·b (`plus` false) or a + i·b.
    #[inline(always)]
    fn add_i(self, b: Self, plus: bool) -> Self {
        if plus {
            Cx {
                re: self.re.sub(b.im),
                im: self.im.add(b.re),
            }
        } else {
            Cx {
                re: self.re.add(b.im),
                im: self.im.sub(b.re),
            }
        }
    }
    /// Times w, or unchanged if there is none.
    #[inline(always)]
    fn twiddled(self, w: Option<(V, V)>) -> Self {
        match w {
            Some((wr, wi)) => Cx {
                re: self.re.mul(wr).sub(self.im.mul(wi)),
                im: self.re.mul(wi).add(self.im.mul(wr)),
            },
            None => self,
        }
    }
}

impl<T: SpectralFloat> Stage<T> {
    /// The odd radix's (cos, sin) of 2π jr/P in every lane, h = (P − 1)/2.
    #[inline(always)]
    fn c_at<V: Vector<T = T>>(&self, j: usize, r: usize, h: usize) -> (V, V) {
        let (cs, sn) = self.c[(j - 1) * h + r - 1];
        (V::splat(cs), V::splat(sn))
    }
    /// Output r's twiddle at butterfly q, in the direction asked (None: it is 1).
    #[inline(always)]
    fn w<V: Vector<T = T>, const INV: bool>(&self, q: usize, r: usize) -> Option<(V, V)> {
        if q == 0 || r == 0 {
            return None;
        }
        let (wr, wi) = self.tw[q * (self.p - 1) + r - 1];
        Some((
            V::splat(wr),
            V::splat(if INV { T::zero() - wi } else { wi }),
        ))
    }
}

#[inline(always)]
fn stage2<V: Vector, const L: usize, const INV: bool>(
    st: &Stage<V::T>,
    x: &[Z<V::T, L>],
    y: &mut [Z<V::T, L>],
) {
    let (m, s) = (st.m, st.s);
    for q in 0..m {
        let w1 = st.w::<V, INV>(q, 1);
        for k in 0..s {
            let a0 = Cx::<V>::load(&x[k + s * q]);
            let a1 = Cx::<V>::load(&x[k + s * (q + m)]);
            a0.add(a1).store(&mut y[k + s * 2 * q]);
            a0.sub(a1).twiddled(w1).store(&mut y[k + s * (2 * q + 1)]);
        }
    }
}

#[inline(always)]
fn stage4<V: Vector, const L: usize, const INV: bool>(
    st: &Stage<V::T>,
    x: &[Z<V::T, L>],
    y: &mut [Z<V::T, L>],
) {
    let (m, s) = (st.m, st.s);
    for q in 0..m {
        let (w1, w2, w3) = (
            st.w::<V, INV>(q, 1),
            st.w::<V, INV>(q, 2),
            st.w::<V, INV>(q, 3),
        );
        for k in 0..s {
            let a0 = Cx::<V>::load(&x[k + s * q]);
            let a1 = Cx::<V>::load(&x[k + s * (q + m)]);
            let a2 = Cx::<V>::load(&x[k + s * (q + 2 * m)]);
            let a3 = Cx::<V>::load(&x[k + s * (q + 3 * m)]);
            let (t0, t1) = (a0.add(a2), a0.sub(a2));
            let (t2, t3) = (a1.add(a3), a1.sub(a3));
            let o = k + s * 4 * q;
            t0.add(t2).store(&mut y[o]);
            // Forward b1 = t1 − i t3, b3 = t1 + i t3; inverse the other way.
            t1.add_i(t3, INV).twiddled(w1).store(&mut y[o + s]);
            t0.sub(t2).twiddled(w2).store(&mut y[o + 2 * s]);
            t1.add_i(t3, !INV).twiddled(w3).store(&mut y[o + 3 * s]);
        }
    }
}

/// The first radix-4 stage (stride 1) of inputs zero in its second and third quarters: each
/// butterfly reads a₀ and a₃ only (b₀ = a₀ + a₃, b₂ = a₀ − a₃, b₁, b₃ = a₀ ± i a₃, + forward).
#[inline(always)]
fn stage4_band<V: Vector, const L: usize, const INV: bool>(
    st: &Stage<V::T>,
    x: &[Z<V::T, L>],
    y: &mut [Z<V::T, L>],
) {
    let m = st.m;
    debug_assert_eq!(st.s, 1, "the first stage");
    for q in 0..m {
        let (w1, w2, w3) = (
            st.w::<V, INV>(q, 1),
            st.w::<V, INV>(q, 2),
            st.w::<V, INV>(q, 3),
        );
        let a0 = Cx::<V>::load(&x[q]);
        let a3 = Cx::<V>::load(&x[q + 3 * m]);
        let o = 4 * q;
        a0.add(a3).store(&mut y[o]);
        a0.add_i(a3, !INV).twiddled(w1).store(&mut y[o + 1]);
        a0.sub(a3).twiddled(w2).store(&mut y[o + 2]);
        a0.add_i(a3, INV).twiddled(w3).store(&mut y[o + 3]);
    }
}

/// An odd radix P by its symmetric form: t_j = a_j + a_{P−j}, u_j = a_j − a_{P−j};
/// b_r, b_{P−r} = a_0 + Σ t_j cos θ_jr ∓ i Σ u_j sin θ_jr (− forward).
#[inline(always)]
fn stage_odd<V: Vector, const L: usize, const P: usize, const INV: bool>(
    st: &Stage<V::T>,
    x: &[Z<V::T, L>],
    y: &mut [Z<V::T, L>],
) {
    // Loops rather than closures throughout: a closure is compiled without the build's
    // instruction set unless it is inlined, and these are too many to count on that.
    let (m, s) = (st.m, st.s);
    let h = (P - 1) / 2;
    let zero = V::splat(V::T::of(0.0));
    let nil = Cx { re: zero, im: zero };
    for q in 0..m {
        let mut w: [Option<(V, V)>; P] = [None; P];
        for (r, v) in w.iter_mut().enumerate() {
            *v = st.w::<V, INV>(q, r);
        }
        for k in 0..s {
            let (mut a, mut t, mut u) = ([nil; P], [nil; P], [nil; P]);
            for (j, v) in a.iter_mut().enumerate() {
                *v = Cx::load(&x[k + s * (q + j * m)]);
            }
            for j in 0..P {
                t[j] = a[j].add(a[(P - j) % P]);
                u[j] = a[j].sub(a[(P - j) % P]);
            }
            let o = k + s * P * q;
            let mut b0 = a[0];
            for tj in &t[1..=h] {
                b0 = b0.add(*tj);
            }
            b0.store(&mut y[o]);
            for r in 1..=h {
                let mut cr = a[0];
                let (cs, sn) = st.c_at::<V>(1, r, h);
                let mut sr = Cx {
                    re: u[1].re.mul(sn),
                    im: u[1].im.mul(sn),
                };
                cr = cr.add(Cx {
                    re: t[1].re.mul(cs),
                    im: t[1].im.mul(cs),
                });
                for j in 2..=h {
                    let (cs, sn) = st.c_at::<V>(j, r, h);
                    cr = cr.add(Cx {
                        re: t[j].re.mul(cs),
                        im: t[j].im.mul(cs),
                    });
                    sr = sr.add(Cx {
                        re: u[j].re.mul(sn),
                        im: u[j].im.mul(sn),
                    });
                }
                // Forward: b_r = c − i·s, b_{P−r} = c + i·s; inverse the other way.
                cr.add_i(sr, INV).twiddled(w[r]).store(&mut y[o + r * s]);
                cr.add_i(sr, !INV)
                    .twiddled(w[P - r])
                    .store(&mut y[o + (P - r) * s]);
            }
        }
    }
}

/// Any other prime radix by its direct sum (grids of `Cubic::with_grid` only).
fn stage_any<V: Vector, const L: usize, const INV: bool>(
    st: &Stage<V::T>,
    x: &[Z<V::T, L>],
    y: &mut [Z<V::T, L>],
) {
    let (p, m, s) = (st.p, st.m, st.s);
    let zero = V::T::of(0.0);
    for q in 0..m {
        for k in 0..s {
            for r in 0..p {
                let mut b = Cx {
                    re: V::splat(zero),
                    im: V::splat(zero),
                };
                for j in 0..p {
                    let (wr, wi) = st.c[(j * r) % p];
                    let wi = if INV { zero - wi } else { wi };
                    let v = Cx::<V>::load(&x[k + s * (q + j * m)]);
                    b = b.add(v.twiddled(Some((V::splat(wr), V::splat(wi)))));
                }
                b.twiddled(st.w::<V, INV>(q, r))
                    .store(&mut y[k + s * (p * q + r)]);
            }
        }
    }
}

/// Views 128-byte blocks as values of L lanes in precision T (L = [`lanes_of`]`::<T>()`).
pub(crate) fn view_mut<T: SpectralFloat, const L: usize>(v: &mut [Block]) -> &mut [Z<T, L>] {
    assert_eq!(
        std::mem::size_of::<Z<T, L>>(),
        128,
        "L = 64 / size_of::<T>()"
    );
    // SAFETY: Z<T, L> is repr(C, align(64)) of 2L T's, 128 bytes (asserted), as Block is; every
    // bit pattern is a valid f32 or f64.
    unsafe { std::slice::from_raw_parts_mut(v.as_mut_ptr().cast(), v.len()) }
}

/// [`view_mut`], shared.
pub(crate) fn view<T: SpectralFloat, const L: usize>(v: &[Block]) -> &[Z<T, L>] {
    assert_eq!(
        std::mem::size_of::<Z<T, L>>(),
        128,
        "L = 64 / size_of::<T>()"
    );
    // SAFETY: as for view_mut.
    unsafe { std::slice::from_raw_parts(v.as_ptr().cast(), v.len()) }
}

/// Views 128-byte blocks as a flat slice of T: block z's lane l is at 2Lz + l (real part) and
/// 2Lz + L + l (imaginary part), L = [`lanes_of`]`::<T>()`, the layout of [`Z`].
pub(crate) fn flat_mut<T: SpectralFloat>(v: &mut [Block]) -> &mut [T] {
    let per = 128 / std::mem::size_of::<T>();
    // SAFETY: a Block is 128 bytes of plain data, 64-byte aligned, so it holds `per` T's
    // exactly; every bit pattern is a valid f32 or f64.
    unsafe { std::slice::from_raw_parts_mut(v.as_mut_ptr().cast(), v.len() * per) }
}

/// [`flat_mut`], shared.
pub(crate) fn flat<T: SpectralFloat>(v: &[Block]) -> &[T] {
    let per = 128 / std::mem::size_of::<T>();
    // SAFETY: as for flat_mut.
    unsafe { std::slice::from_raw_parts(v.as_ptr().cast(), v.len() * per) }
}

/// The storage of one lane value, whatever the precision: 128 bytes, 64-byte aligned.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(64))]
pub(crate) struct Block(pub [u64; 16]);

/// `len` zeroed blocks.
pub(crate) fn blocks(len: usize) -> Vec<Block> {
    vec![Block([0; 16]); len]
}

#[cfg(test)]
mod tests {
    use super::*;
    use rustfft::num_complex::Complex;

    /// The direct sum in f64, for each lane.
    fn dft(x: &[Complex<f64>], inv: bool) -> Vec<Complex<f64>> {
        let n = x.len();
        let sg = if inv { 1.0 } else { -1.0 };
        (0..n)
            .map(|k| {
                x.iter()
                    .enumerate()
                    .map(|(j, v)| {
                        let a = sg * std::f64::consts::TAU * ((j * k) % n) as f64 / n as f64;
                        v * Complex::new(a.cos(), a.sin())
                    })
                    .sum()
            })
            .collect()
    }

    fn check<T: SpectralFloat, const L: usize>(n: usize, tol: f64) {
        let plan = LanePlan::<T>::new(n);
        let mut st = 0x9e3779b97f4a7c15u64;
        let mut rnd = || {
            st ^= st << 13;
            st ^= st >> 7;
            st ^= st << 17;
            (st >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let input: Vec<Vec<Complex<f64>>> = (0..L)
            .map(|_| (0..n).map(|_| Complex::new(rnd(), rnd())).collect())
            .collect();
        for inv in [false, true] {
            let (mut a, mut b) = (blocks(n), blocks(n));
            {
                let slot = plan.input_slot();
                let buf = view_mut::<T, L>(if slot == 0 { &mut a } else { &mut b });
                for (l, seq) in input.iter().enumerate() {
                    for (j, v) in seq.iter().enumerate() {
                        buf[j].re[l] = T::of(v.re);
                        buf[j].im[l] = T::of(v.im);
                    }
                }
            }
            let mut bufs = [view_mut::<T, L>(&mut a), view_mut::<T, L>(&mut b)];
            if inv {
                plan.process::<crate::langevin::vector::Plain<T, L>, L, true>(&mut bufs);
            } else {
                plan.process::<crate::langevin::vector::Plain<T, L>, L, false>(&mut bufs);
            }
            let out = &bufs[0];
            for (l, seq) in input.iter().enumerate() {
                let want = dft(seq, inv);
                let scale = (n as f64).sqrt();
                for (k, w) in want.iter().enumerate() {
                    let got = Complex::new(out[k].re[l].wide(), out[k].im[l].wide());
                    assert!(
                        (got - w).norm() <= tol * scale,
                        "n = {n}, lane {l}, k = {k}, inverse {inv}: {got} against {w}"
                    );
                }
            }
        }
    }

    #[test]
    fn lanes_transform_as_the_direct_sum() {
        // The grids of the cubic term (2s, 3s, one 7), and 5 and 11 of other grids.
        for n in [2, 4, 6, 12, 18, 24, 30, 36, 54, 60, 84, 88, 144, 162, 168] {
            check::<f64, 8>(n, 1e-14);
            check::<f32, 16>(n, 3e-6);
        }
    }
}
