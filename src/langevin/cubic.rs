//! The cubic term of `eq:fvk fourier dmnless`, N_n = ½ Σ_{l1≠n} Σ_{l2,l3} V ξ_l1 ξ_l2 ξ_l3, by the
//! pseudo-spectral route of THEORY.md §5 and by the direct triple sum (the oracle).
//!
//! With [a, b] = a_xx b_yy + a_yy b_xx − 2a_xy b_xy, P = [ξ, ξ], Φ_m = P_m/|m|⁴ (Φ₀ = 0), the term
//! is N = ½[ξ, Φ] restricted to the mode set. On a real grid of M ≥ 4N + 1 points per axis the
//! products alias nothing into the modes that are kept, so the result equals the truncated
//! triple sum to rounding. Eight real 2-D transforms a call, each pruned to the spectral
//! columns that can be nonzero (|k_y| ≤ N for ξ and N, ≤ 2N for P and Φ).
//!
//! How the work is laid out, because it sets the speed: every transform, along either axis,
//! is our own, L sequences at a time, one per SIMD lane (`lanes.rs`), so every butterfly is
//! vertical arithmetic with no shuffles. Spectra live in column blocks: L columns k_y side by
//! side in the lanes, M values along k_x, so the transforms along k_x take a block as it is.
//! Along k_y two real grid rows travel as one complex row (row x in the real part, row x + M/2
//! in the imaginary part), so every transform is a complex one with no real-to-complex pre- and
//! post-processing, and L such row pairs are transformed at once (`cubic_rows.rs` packs,
//! multiplies and unpacks them); between the two axes an L × L tile of each block is
//! transposed in registers. The real-space work is fused into the row pass: for each group of
//! row pairs the three derivatives are brought to real space, the product (P, or the bracket
//! [ξ, Φ]) is formed while the rows are in L1 and transformed back at once, so no real-space
//! field but ξ's three derivatives is ever stored. Where an input is zero on the middle half of
//! a transform (ξ's |k_x|, k_y > N on grids M ≥ 4N + 4) its first radix-4 stage reads only the
//! other half, and that half is not written.
//!
//! The transforms and products run in the precision `T` (f64, or f32 with twice the lanes per
//! instruction); the field and the result are f64 either way. The evaluation is compiled three
//! times, for baseline x86-64, AVX2 and AVX-512, and the widest the processor has is used
//! (`float.rs`); all three give the same bits (Rust neither fuses nor reorders floating-point
//! operations, the lanes are independent and the transposes only move values), so a seeded
//! run does not depend on the processor.

pub use super::float::SpectralFloat;
use super::float::{build_for, Build};
use super::lanes::{self, blocks, lanes_of, view, view_mut, Block, Cx, LanePlan};
use super::vector::Vector;
use crate::modes::ModeSet;
use rustfft::num_complex::Complex;

type C = Complex<f64>;

/// A spectral field on the half spectrum: index kx_mod_M · (M/2 + 1) + ky, ky ∈ [0, M/2].
pub type Spectrum = Vec<C>;

/// The grid of the cubic term at half-width `n`: the smallest even M ≥ 4N + 2 whose factors are
/// 2s and 3s and at most one 7. Any M ≥ 4N + 1 gives the same N(ξ) to rounding; the rule is
/// speed, measured with rustfft's transforms (6.4, AVX2; docs/benchmarks.md): the smallest 2·3·5·7-smooth
/// size, which the lattice solver uses, made the cubic term 26 % slower at N = 12 (M = 50
/// against 54) and 25 % at N = 32 (140 against 144), in f64 and f32 alike; at N = 20, 84 beat 90
/// and 96 in both.
pub fn grid_for(n: usize) -> usize {
    let fits = |m: usize| {
        let mut x = m;
        for p in [2, 3] {
            while x.is_multiple_of(p) {
                x /= p;
            }
        }
        x == 1 || x == 7
    };
    (4 * n + 2..)
        .step_by(2)
        .find(|&m| fits(m))
        .expect("2^k is always reached")
}

/// The pseudo-spectral evaluator with its plans and scratch, in precision `T`.
pub struct Cubic<T: SpectralFloat = f64> {
    n: i64,
    m: usize,
    half: usize,
    /// Half-spectrum indices and wave vectors of the mode set's modes with ky > 0 or
    /// (ky = 0, kx > 0): the independent half.
    pub(crate) half_modes: Vec<(usize, i64, i64)>,
    /// Positions in the column blocks are offsets of the real part in the blocks viewed flat
    /// (`lanes::flat`; the imaginary part is L further). (half-spectrum index, offset) of every
    /// mode of the set on the half spectrum (both k_y = 0 halves): where the result is read.
    in_set: Vec<(usize, usize)>,
    /// (half-spectrum index, offset) of the box |k_x|, k_y ≤ N: what is read of ξ.
    inputs: Vec<(usize, usize)>,
    /// Where [`Cubic::eval_modes`] writes and reads: each independent mode's offset
    /// (`half_modes`' order), and (mode, offset) of the conjugate partner (−k_x, 0) of each
    /// k_y = 0 mode.
    mode_at: Vec<usize>,
    mirror_at: Vec<(usize, usize)>,
    /// Whether `xs` may hold values off the mode set (a whole box was read): then
    /// [`Cubic::eval_modes`], which writes the set only, clears it first.
    box_read: bool,
    /// Lane values per column block: M, and L of padding that the last row group's spare
    /// lanes read.
    stride: usize,
    /// Column blocks of L columns k_y: `nb1` cover k_y ≤ N, `nb2` cover k_y ≤ 2N.
    nb1: usize,
    nb2: usize,
    /// Per column block, −k_y² (real parts) and k_y (imaginary parts) of its lanes.
    kyv: Vec<Block>,
    /// 1/(2M²|k|⁴) in both parts on |k_x|, k_y ≤ 2N (0 at k = 0 and outside), column
    /// blocks; the 2 undoes the factor 2 that unpacking a row pair leaves.
    inv_k4: Vec<Block>,
    /// ξ in column blocks (k_y ≤ N; zero off the box).
    xs: Vec<Block>,
    /// The three derivatives' column blocks (derivative d's block b at (d·nb2 + b)·stride),
    /// and a second set that the transforms along k_x alternate with (`LanePlan::process`).
    dcols: [Vec<Block>; 2],
    /// The product's column blocks being assembled row group by row group (then Φ), and the
    /// second set.
    acc: [Vec<Block>; 2],
    /// The transform of length M, L sequences at a time, along both axes.
    plan: LanePlan<T>,
    /// ξ_xx, ξ_yy, ξ_xy on the real grid, group by group of row pairs (M values of L lanes per
    /// group; lane l of group g is the complex row x + i·(x + M/2), x = gL + l).
    real: [Vec<Block>; 3],
    /// One group's Φ_xx, Φ_yy, Φ_xy on the real grid (pass 2).
    phi_rows: [Vec<Block>; 3],
    /// One group's product, and the scratch of the row transforms.
    work_rows: Vec<Block>,
    scratch_rows: Vec<Block>,
    /// The instruction set the evaluation is compiled for: the widest the processor has
    /// (`float::build_for`). Every build gives the same bits.
    build: Build,
}

impl<T: SpectralFloat> std::fmt::Debug for Cubic<T> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "Cubic {{ n: {}, m: {}, {} }}",
            self.n,
            self.m,
            std::any::type_name::<T>()
        )
    }
}

impl Cubic<f64> {
    /// Plans for the mode set `modes` in f64 on the grid of [`grid_for`].
    pub fn new(modes: &ModeSet) -> Self {
        Self::with_precision(modes)
    }
}

impl<T: SpectralFloat> Cubic<T> {
    /// Plans for the mode set `modes` in precision `T` on the grid of [`grid_for`].
    pub fn with_precision(modes: &ModeSet) -> Self {
        Self::with_grid(modes, grid_for(modes.n))
    }

    /// Plans on an M × M grid, M even and ≥ 4N + 1 (raised to that if smaller): any such grid
    /// gives the same N(ξ) to rounding; the choice is speed only (benches/langevin.rs).
    pub fn with_grid(modes: &ModeSet, m: usize) -> Self {
        let n = modes.n as i64;
        let m = m.max(4 * modes.n + 2).next_multiple_of(2);
        let half = m / 2 + 1;
        let l = lanes_of::<T>();
        let stride = m + l;
        // Offset of (kx, ky) in the column blocks viewed flat: lane ky % L of lane value
        // (ky / L)·stride + kx mod M.
        let at = |kx: i64, ky: i64| {
            let (b, lane) = (ky as usize / l, ky as usize % l);
            2 * l * (b * stride + kx.rem_euclid(m as i64) as usize) + lane
        };
        let hidx = |kx: i64, ky: i64| kx.rem_euclid(m as i64) as usize * half + ky as usize;
        let mut in_set = Vec::new();
        let mut inputs = Vec::new();
        let mut half_modes = Vec::new();
        let (mut mode_at, mut mirror_at) = (Vec::new(), Vec::new());
        for kx in -n..=n {
            for ky in 0..=n {
                let f = at(kx, ky);
                inputs.push((hidx(kx, ky), f));
                if modes.contains(kx, ky) {
                    in_set.push((hidx(kx, ky), f));
                    if ky > 0 || kx > 0 {
                        if ky == 0 {
                            mirror_at.push((half_modes.len(), at(-kx, 0)));
                        }
                        half_modes.push((hidx(kx, ky), kx, ky));
                        mode_at.push(f);
                    }
                }
            }
        }
        // Columns k_y ≤ 2N hold everything that can be nonzero (2N < M/2).
        let kc = (2 * n as usize + 1).min(half);
        let (nb1, nb2) = ((n as usize + 1).div_ceil(l), kc.div_ceil(l));
        let mut kyv = blocks(nb2);
        let mut inv_k4 = blocks(nb2 * stride);
        fill_tables::<T>(&mut kyv, &mut inv_k4, m, n, kc, stride);
        let groups = (m / 2).div_ceil(l);
        Cubic {
            n,
            m,
            half,
            half_modes,
            in_set,
            inputs,
            mode_at,
            mirror_at,
            box_read: false,
            stride,
            nb1,
            nb2,
            kyv,
            inv_k4,
            xs: blocks(nb1 * stride),
            dcols: [blocks(3 * nb2 * stride), blocks(3 * nb2 * stride)],
            acc: [blocks(nb2 * stride), blocks(nb2 * stride)],
            plan: LanePlan::new(m),
            real: [blocks(groups * m), blocks(groups * m), blocks(groups * m)],
            phi_rows: [blocks(m), blocks(m), blocks(m)],
            work_rows: blocks(m),
            scratch_rows: blocks(m),
            build: build_for(),
        }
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

    /// The three derivatives −k_a k_b·`src` of the first `nb` column blocks of `src` (ξ, zero
    /// for |k_x| > N, or Φ in `acc[0]`) transformed along k_x (unnormalised inverse) into
    /// `dcols[0]`.
    #[inline(always)]
    fn derivatives<V: Vector<T = T>, const L: usize>(&mut self, from_phi: bool, nb: usize) {
        let (m, st, nb2) = (self.m, self.stride, self.nb2);
        let slot = self.plan.input_slot();
        // ξ's band |k_x| > N is zero: where the transform does not read it, it is not written.
        let kc = if from_phi { m } else { self.n as usize + 1 };
        let unread = self.plan.unread(kc);
        let [d0, d1] = &mut self.dcols;
        let src = if from_phi {
            view::<T, L>(&self.acc[0])
        } else {
            view::<T, L>(&self.xs)
        };
        let kyv = view::<T, L>(&self.kyv);
        {
            let dst = view_mut::<T, L>(if slot == 0 { &mut *d0 } else { &mut *d1 });
            for b in 0..nb {
                let k = Cx::<V>::load(&kyv[b]);
                for p in 0..m {
                    if unread.contains(&p) {
                        continue;
                    }
                    let kx = if p > m / 2 {
                        p as f64 - m as f64
                    } else {
                        p as f64
                    };
                    let (fxx, mkx) = (V::splat(T::of(-kx * kx)), V::splat(T::of(-kx)));
                    let fxy = mkx.mul(k.im);
                    let v = Cx::<V>::load(&src[b * st + p]);
                    for (d, f) in [fxx, k.re, fxy].into_iter().enumerate() {
                        Cx {
                            re: v.re.mul(f),
                            im: v.im.mul(f),
                        }
                        .store(&mut dst[(d * nb2 + b) * st + p]);
                    }
                }
            }
        }
        let (a, c) = (view_mut::<T, L>(d0), view_mut::<T, L>(d1));
        for d in 0..3 {
            for b in 0..nb {
                let o = (d * nb2 + b) * st;
                let mut bufs = [&mut a[o..o + m], &mut c[o..o + m]];
                self.plan.process_band::<V, L, true>(&mut bufs, kc);
            }
        }
    }

    /// The first `nb` column blocks of the product (in `acc[input slot]`) transformed along
    /// k_x (forward) into `acc[0]`.
    #[inline(always)]
    fn product_to_spectrum<V: Vector<T = T>, const L: usize>(&mut self, nb: usize) {
        let (m, st) = (self.m, self.stride);
        let [a0, a1] = &mut self.acc;
        let (a, c) = (view_mut::<T, L>(a0), view_mut::<T, L>(a1));
        for b in 0..nb {
            let o = b * st;
            let mut bufs = [&mut a[o..o + m], &mut c[o..o + m]];
            self.plan.process::<V, L, false>(&mut bufs);
        }
    }

    /// The transforms of one [`Self::eval`] and nothing else (no derivatives, no products, no
    /// packing) on whatever the buffers hold: the floor the cubic term and a step are measured
    /// against in benches/langevin.rs.
    pub fn transforms_only(&mut self) {
        match lanes_of::<T>() {
            16 => self.transforms_only_build::<16>(),
            _ => self.transforms_only_build::<8>(),
        }
    }

    fn transforms_only_build<const L: usize>(&mut self) {
        #[cfg(target_arch = "x86_64")]
        match self.build {
            // SAFETY: `build` names an instruction set the processor was found to have.
            Build::Avx512 => return unsafe { self.transforms_only_avx512::<L>() },
            // SAFETY: as above.
            Build::Avx2 => return unsafe { self.transforms_only_avx2::<L>() },
            Build::Baseline => {}
        }
        self.transforms_only_in::<T::Base, L>()
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn transforms_only_avx2<const L: usize>(&mut self) {
        self.transforms_only_in::<T::Avx2, L>()
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f")]
    fn transforms_only_avx512<const L: usize>(&mut self) {
        self.transforms_only_in::<T::Avx512, L>()
    }

    #[inline(always)]
    fn transforms_only_in<V: Vector<T = T>, const L: usize>(&mut self) {
        let (m, st) = (self.m, self.stride);
        for (nin, nout) in [(self.nb1, self.nb2), (self.nb2, self.nb1)] {
            {
                let [d0, d1] = &mut self.dcols;
                let (a, c) = (view_mut::<T, L>(d0), view_mut::<T, L>(d1));
                for blk in 0..3 * nin {
                    let o = blk * st;
                    let mut bufs = [&mut a[o..o + m], &mut c[o..o + m]];
                    self.plan.process::<V, L, true>(&mut bufs);
                }
            }
            for _ in 0..self.groups() {
                for _ in 0..3 {
                    let mut bufs = [
                        &mut lanes::view_mut::<T, L>(&mut self.work_rows)[..m],
                        &mut lanes::view_mut::<T, L>(&mut self.scratch_rows)[..m],
                    ];
                    self.plan.process::<V, L, true>(&mut bufs);
                }
                let mut bufs = [
                    &mut lanes::view_mut::<T, L>(&mut self.work_rows)[..m],
                    &mut lanes::view_mut::<T, L>(&mut self.scratch_rows)[..m],
                ];
                self.plan.process::<V, L, false>(&mut bufs);
            }
            self.product_to_spectrum::<V, L>(nout);
        }
    }

    /// N(ξ) of `eq:fvk fourier dmnless` into `out` (both half spectra; `out` is zero off the
    /// mode set).
    pub fn eval(&mut self, xi: &[C], out: &mut [C]) {
        self.read_box(xi);
        self.dispatch(false);
        self.write_set(out);
    }

    /// N(ξ) of a field given on the independent modes alone (`x[j]` is ξ of
    /// `half_modes()[j]`; the k_y = 0 partners are its conjugates, the rest of the box zero)
    /// into `out[j]`, the same order: what the time steppers keep, so neither side gathers
    /// from a whole spectrum. The same bits as [`Cubic::eval`] on the spectrum these stand for.
    pub fn eval_modes(&mut self, x: &[C], out: &mut [C]) {
        let l = lanes_of::<T>();
        let xs = lanes::flat_mut::<T>(&mut self.xs);
        if std::mem::take(&mut self.box_read) {
            xs.fill(T::of(0.0));
        }
        for (v, &f) in x.iter().zip(&self.mode_at) {
            (xs[f], xs[f + l]) = (T::of(v.re), T::of(v.im));
        }
        for &(j, f) in &self.mirror_at {
            (xs[f], xs[f + l]) = (T::of(x[j].re), T::of(-x[j].im));
        }
        self.dispatch(false);
        let (acc, norm) = (lanes::flat::<T>(&self.acc[0]), self.norm());
        for (o, &f) in out.iter_mut().zip(&self.mode_at) {
            *o = C::new(acc[f].wide(), acc[f + l].wide()) * norm;
        }
    }

    /// N(ξ) into `out` as [`Cubic::eval`], and the quartic energy it is the gradient of,
    /// E₄ = ⅛ Σ_{m≠0} |P_m|²/|m|⁴ (THEORY.md §9), from the same P_m: N_n = ∂E₄/∂ξ_{−n} with ξ_n
    /// and ξ_{−n} taken as independent, so for ξ_n = x + iy (and ξ_{−n} = x − iy)
    /// (∂_x + i∂_y)E₄ = 2N_n (tests/energy.rs checks both by finite differences). With
    /// E₂ = Σ_{n in one half} g|n|⁴|ξ_n|², white noise (variance 1 per mode) has the stationary
    /// law exp(−2(E₂ + E₄)). Costs one pass over Φ's columns more than `eval`.
    pub fn eval_with_energy(&mut self, xi: &[C], out: &mut [C]) -> f64 {
        self.read_box(xi);
        let e4 = self.dispatch(true);
        self.write_set(out);
        e4
    }

    /// ξ on the box |k_x|, k_y ≤ N of the half spectrum `xi` into the column blocks.
    fn read_box(&mut self, xi: &[C]) {
        let (xs, l) = (lanes::flat_mut::<T>(&mut self.xs), lanes_of::<T>());
        for &(h, f) in &self.inputs {
            (xs[f], xs[f + l]) = (T::of(xi[h].re), T::of(xi[h].im));
        }
        self.box_read = true;
    }

    /// The result on the mode set into the half spectrum `out`, zero elsewhere.
    fn write_set(&self, out: &mut [C]) {
        out.fill(C::new(0.0, 0.0));
        let (acc, l, norm) = (lanes::flat::<T>(&self.acc[0]), lanes_of::<T>(), self.norm());
        for &(h, f) in &self.in_set {
            out[h] = C::new(acc[f].wide(), acc[f + l].wide()) * norm;
        }
    }

    /// What the transformed bracket is multiplied by: ½ of the term, 1/M² of the forward
    /// transform, ½ of the row-pair unpacking.
    fn norm(&self) -> f64 {
        0.25 / (self.m * self.m) as f64
    }

    /// [`Self::evaluate`] with the lanes of the precision, in the build [`Self::build`] names.
    /// Only the width of the compiled loops differs: Rust neither fuses a multiply and an add
    /// nor reorders sums, so every build gives the same bits.
    fn dispatch(&mut self, energy: bool) -> f64 {
        match lanes_of::<T>() {
            16 => self.dispatch_in::<16>(energy),
            _ => self.dispatch_in::<8>(energy),
        }
    }

    fn dispatch_in<const L: usize>(&mut self, energy: bool) -> f64 {
        #[cfg(target_arch = "x86_64")]
        match self.build {
            // SAFETY: `build` names an instruction set the processor was found to have.
            Build::Avx512 => return unsafe { self.evaluate_avx512::<L>(energy) },
            // SAFETY: as above.
            Build::Avx2 => return unsafe { self.evaluate_avx2::<L>(energy) },
            Build::Baseline => {}
        }
        self.evaluate::<T::Base, L>(energy)
    }

    /// [`Self::evaluate`] compiled for AVX2, with everything it inlines (the transforms
    /// along both axes too).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn evaluate_avx2<const L: usize>(&mut self, energy: bool) -> f64 {
        self.evaluate::<T::Avx2, L>(energy)
    }

    /// [`Self::evaluate`] compiled for AVX-512: a value of L lanes is one register.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f")]
    fn evaluate_avx512<const L: usize>(&mut self, energy: bool) -> f64 {
        self.evaluate::<T::Avx512, L>(energy)
    }

    /// The body of [`Cubic::eval`], from ξ in `xs` to the result in `acc[0]`; with `energy`,
    /// E₄ is summed while Φ is formed (else 0).
    /// V, L: the registers and lanes of the transforms, L = [`lanes_of`]`::<T>()`.
    #[inline(always)]
    fn evaluate<V: Vector<T = T>, const L: usize>(&mut self, energy: bool) -> f64 {
        let n = self.n as usize;
        let (m, st) = (self.m, self.stride);
        let (k1, k2) = (n + 1, (2 * n + 1).min(self.half));
        // Pass 1: ξ_xx, ξ_yy, ξ_xy along k_x, then to real space group by group of row pairs,
        // kept; P = 2(ξ_xx ξ_yy − ξ_xy²) formed and transformed along k_y, then along k_x.
        self.derivatives::<V, L>(false, self.nb1);
        self.rows_pass1::<V, L>(k1, k2);
        self.product_to_spectrum::<V, L>(self.nb2);
        // Φ = P̂/(M²|k|⁴) on |k_x|, k_y ≤ 2N, in place of P̂.
        let mut e4 = 0.0;
        let acc = view_mut::<T, L>(&mut self.acc[0]);
        if energy {
            // acc = 2M²·P_m and inv_k4 = 1/(2M²|m|⁴), so |P_m|²/|m|⁴ = |acc|²·inv_k4/(2M²);
            // the columns k_y > 0 stand for ±m (weight 2), k_y = 0 holds each m once. Summed
            // column by column, k_x fastest.
            let w = view::<T, L>(&self.inv_k4);
            for ky in 0..k2 {
                let (b, lane) = (ky / L, ky % L);
                let weight = if ky == 0 { 1.0 } else { 2.0 };
                for p in 0..m {
                    let (a, w) = (&acc[b * st + p], w[b * st + p].re[lane].wide());
                    e4 += weight * (a.re[lane].wide().powi(2) + a.im[lane].wide().powi(2)) * w;
                }
            }
            e4 /= 16.0 * (m * m) as f64;
        }
        for (a, w) in acc[..self.nb2 * st]
            .iter_mut()
            .zip(view::<T, L>(&self.inv_k4))
        {
            let (v, w) = (Cx::<V>::load(a), Cx::<V>::load(w));
            Cx {
                re: v.re.mul(w.re),
                im: v.im.mul(w.im),
            }
            .store(a);
        }
        // Pass 2: Φ's derivatives along k_x, then to real space, the bracket [ξ, Φ] = ξ_xx Φ_yy
        // + ξ_yy Φ_xx − 2 ξ_xy Φ_xy with pass 1's rows, transformed back along k_y, then k_x.
        self.derivatives::<V, L>(true, self.nb2);
        self.rows_pass2::<V, L>(k2, k1);
        self.product_to_spectrum::<V, L>(self.nb1);
        e4
    }
}

/// The per-block constants of [`Cubic`]: −k_y² and k_y of each lane (`kyv`), and
/// 1/(2M²|k|⁴) on |k_x|, k_y ≤ 2N (`inv_k4`), in column blocks of L = [`lanes_of`] lanes.
fn fill_tables<T: SpectralFloat>(
    kyv: &mut [Block],
    inv_k4: &mut [Block],
    m: usize,
    n: i64,
    kc: usize,
    stride: usize,
) {
    match lanes_of::<T>() {
        16 => fill_tables_in::<T, 16>(kyv, inv_k4, m, n, kc, stride),
        _ => fill_tables_in::<T, 8>(kyv, inv_k4, m, n, kc, stride),
    }
}

fn fill_tables_in<T: SpectralFloat, const L: usize>(
    kyv: &mut [Block],
    inv_k4: &mut [Block],
    m: usize,
    n: i64,
    kc: usize,
    stride: usize,
) {
    let (kyv, inv) = (view_mut::<T, L>(kyv), view_mut::<T, L>(inv_k4));
    let norm = 0.5 / (m * m) as f64;
    for ky in 0..kc {
        let (b, lane) = (ky / L, ky % L);
        let y = ky as f64;
        kyv[b].re[lane] = T::of(-y * y);
        kyv[b].im[lane] = T::of(y);
        for p in 0..m {
            let kx = if p > m / 2 {
                p as i64 - m as i64
            } else {
                p as i64
            };
            let x = kx as f64;
            let k2 = x * x + y * y;
            if k2 > 0.0 && kx.abs() <= 2 * n && ky as i64 <= 2 * n {
                let w = T::of(norm / (k2 * k2));
                inv[b * stride + p].re[lane] = w;
                inv[b * stride + p].im[lane] = w;
            }
        }
    }
}

#[path = "cubic_oracle.rs"]
mod oracle;
pub use oracle::{quartic_sum, triple_sum};

#[path = "cubic_rows.rs"]
mod rows;
#[cfg(test)]
#[path = "cubic_tests.rs"]
mod tests;
