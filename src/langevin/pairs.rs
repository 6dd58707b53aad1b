//! The precisions of the cubic term ([`SpectralFloat`]) and the kernels that differ between
//! them: moving two grid rows between the cubic term's column layout and one packed complex row
//! ([`super::cubic`]: rows x and x + 1 travel as z = A + iB). Going in, the row pair's half
//! spectra A_k, B_k (k < kc) sit at `src[k·M]`, `src[k·M + 1]` and become z_k = A_k + iB_k and
//! z_{M−k} = conj(A_k − iB_k); coming out, z's transform gives back 2A_k = Z_k + conj Z_{M−k} and
//! 2B_k = −i(Z_k − conj Z_{M−k}) at the same two places.
//!
//! Each value read is one add or subtract away from where it is written, so these loops cost
//! what their loads and stores cost. The scalar versions (the baseline build, and f32 off
//! x86_64) move one number an instruction; on x86_64 one pair A_k, B_k is a single 128-bit
//! register in f32, so the SSE2 versions (part of every x86_64 processor) move four, and a
//! single 256-bit register in f64, so the AVX2 versions (the AVX2 build only) move four, with
//! the same adds and subtracts and therefore the same bits.

use rustfft::num_complex::Complex;
use rustfft::FftNum;

/// The floating-point types the cubic term can be evaluated in (f64 and f32).
pub trait SpectralFloat: FftNum {
    /// From f64 (rounded for f32).
    fn of(x: f64) -> Self;
    /// To f64 (exact).
    fn wide(self) -> f64;
    /// Two grid rows' half spectra (`src[k·M]`, `src[k·M + 1]`, k < kc) packed into one complex
    /// row `dst` of length M, as the row transforms along k_y take them.
    #[inline(always)]
    fn pack_pair(src: &[Complex<Self>], m: usize, kc: usize, dst: &mut [Complex<Self>]) {
        pack(src, m, kc, dst)
    }
    /// The transformed packed row `z` back to the two rows' values, each times 2, at
    /// `dst[k·M]`, `dst[k·M + 1]` for k < kc.
    #[inline(always)]
    fn unpack_pair(z: &[Complex<Self>], m: usize, kc: usize, dst: &mut [Complex<Self>]) {
        unpack(z, m, kc, dst)
    }
    /// [`Self::pack_pair`] for the AVX2 build (the same bits).
    ///
    /// # Safety
    /// The processor has AVX2.
    #[inline(always)]
    unsafe fn pack_pair_avx2(
        src: &[Complex<Self>],
        m: usize,
        kc: usize,
        dst: &mut [Complex<Self>],
    ) {
        Self::pack_pair(src, m, kc, dst)
    }
    /// [`Self::unpack_pair`] for the AVX2 build (the same bits).
    ///
    /// # Safety
    /// The processor has AVX2.
    #[inline(always)]
    unsafe fn unpack_pair_avx2(
        z: &[Complex<Self>],
        m: usize,
        kc: usize,
        dst: &mut [Complex<Self>],
    ) {
        Self::unpack_pair(z, m, kc, dst)
    }
}

impl SpectralFloat for f64 {
    #[inline]
    fn of(x: f64) -> Self {
        x
    }
    #[inline]
    fn wide(self) -> f64 {
        self
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    unsafe fn pack_pair_avx2(src: &[Complex<f64>], m: usize, kc: usize, dst: &mut [Complex<f64>]) {
        // SAFETY: the caller's processor has AVX2.
        unsafe { pack_f64_avx2(src, m, kc, dst) }
    }
    #[cfg(target_arch = "x86_64")]
    #[inline(always)]
    unsafe fn unpack_pair_avx2(z: &[Complex<f64>], m: usize, kc: usize, dst: &mut [Complex<f64>]) {
        // SAFETY: the caller's processor has AVX2.
        unsafe { unpack_f64_avx2(z, m, kc, dst) }
    }
}

impl SpectralFloat for f32 {
    #[inline]
    fn of(x: f64) -> Self {
        x as f32
    }
    #[inline]
    fn wide(self) -> f64 {
        self as f64
    }
    #[cfg(target_arch = "x86_64")]
    #[inline]
    fn pack_pair(src: &[Complex<f32>], m: usize, kc: usize, dst: &mut [Complex<f32>]) {
        pack_f32(src, m, kc, dst)
    }
    #[cfg(target_arch = "x86_64")]
    #[inline]
    fn unpack_pair(z: &[Complex<f32>], m: usize, kc: usize, dst: &mut [Complex<f32>]) {
        unpack_f32(z, m, kc, dst)
    }
}

/// Whether [`super::cubic::Cubic`] evaluates in its AVX2 build: on a processor with AVX2, in
/// either precision (an f64 step at N = 20 takes ~9 % less time, f32 about a third less around
/// the transforms; the bits are the same, `cubic::tests::build_tests`). An AVX-512 build gained
/// nothing more on a Zen 5 (within 2 %), so there is none.
pub(crate) fn avx2_for() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// The lengths [`pack`] relies on: kc ≥ 1, `dst` one row, the mirrored writes above the direct
/// ones (2kc ≤ M + 1), and `src` reaching column kc − 1's second row.
fn check_pack(src: usize, m: usize, kc: usize, dst: usize) {
    assert!(
        kc >= 1 && dst == m && 2 * kc <= m + 1 && src > (kc - 1) * m + 1,
        "row pair: kc = {kc}, M = {m}, source {src}, row {dst}"
    );
}

/// The lengths [`unpack`] relies on: `z` one row, kc ≤ M, `dst` reaching column kc − 1's
/// second row.
fn check_unpack(z: usize, m: usize, kc: usize, dst: usize) {
    assert!(
        z == m && (1..=m).contains(&kc) && dst > (kc - 1) * m + 1,
        "row pair: kc = {kc}, M = {m}, row {z}, destination {dst}"
    );
}

/// Packs columns 0..kc of rows x, x + 1 (`src` starts at row x of column 0) into the complex
/// row `dst` (length M), zero between kc and M − kc. The imaginary part of z_0 is dropped: the
/// k_y = 0 column is Hermitian in k_x, so it is rounding.
#[inline(always)]
pub(crate) fn pack<T: FftNum>(src: &[Complex<T>], m: usize, kc: usize, dst: &mut [Complex<T>]) {
    check_pack(src.len(), m, kc, dst.len());
    let (lo, hi) = dst.split_at_mut(kc);
    // Column k's two values open the k-th chunk (the last one is at least 2 long); dst[M − k]
    // for k = 1, 2, … is `hi` from its end. Iterators, not indices: bounds checks on the
    // strided reads and mirrored writes made the loop twice as long.
    let mut chunks = src.chunks(m);
    let c0 = chunks.next().expect("kc ≥ 1");
    lo[0] = Complex::new(c0[0].re, c0[1].re);
    for ((c, up), down) in chunks.zip(&mut lo[1..]).zip(hi.iter_mut().rev()) {
        if let [a, b, ..] = *c {
            *up = Complex::new(a.re - b.im, a.im + b.re);
            *down = Complex::new(a.re + b.im, b.re - a.im);
        }
    }
    hi[..=m - 2 * kc].fill(Complex::new(T::zero(), T::zero()));
}

/// Unpacks the transformed row `z` (length M) into columns 0..kc of rows x, x + 1 (`dst`
/// starts at row x of column 0), each value twice the row's: 2A_k, 2B_k.
#[inline(always)]
pub(crate) fn unpack<T: FftNum>(z: &[Complex<T>], m: usize, kc: usize, dst: &mut [Complex<T>]) {
    check_unpack(z.len(), m, kc, dst.len());
    // Z_{M−k} for k = 0, 1, …: Z_0, then z from its end.
    let mirror = std::iter::once(&z[0]).chain(z[1..].iter().rev());
    for ((c, &zk), zm) in dst.chunks_mut(m).zip(&z[..kc]).zip(mirror) {
        let zm = zm.conj();
        let (s, d) = (zk + zm, zk - zm);
        if let [a, b, ..] = c {
            *a = s;
            *b = Complex::new(d.im, -d.re);
        }
    }
}

/// [`pack`] for f32 in SSE2: one load of A_k, B_k, two shuffles, one sign flip and one add
/// give z_k and z_{M−k} together.
#[cfg(target_arch = "x86_64")]
#[inline]
pub(crate) fn pack_f32(src: &[Complex<f32>], m: usize, kc: usize, dst: &mut [Complex<f32>]) {
    use std::arch::x86_64::*;
    check_pack(src.len(), m, kc, dst.len());
    dst[0] = Complex::new(src[0].re, src[1].re);
    let s = src.as_ptr().cast::<f32>();
    // A Complex<f32> is 8 bytes: each output is one 64-bit store.
    let d = dst.as_mut_ptr().cast::<f64>();
    // The signs of (B.im, B.re, B.im, A.im) in z_k = (A.re − B.im, A.im + B.re) and
    // z_{M−k} = (A.re + B.im, B.re − A.im).
    // SAFETY: SSE2 is part of x86_64.
    let sign = unsafe { _mm_castsi128_ps(_mm_setr_epi32(i32::MIN, 0, 0, i32::MIN)) };
    for k in 1..kc {
        // SAFETY: SSE2 is part of x86_64; check_pack gives k·M + 1 < src.len() and
        // k < M − k < M = dst.len(); the loads and stores are unaligned ones.
        unsafe {
            let v = _mm_loadu_ps(s.add(2 * k * m)); // A.re A.im B.re B.im
            let l = _mm_shuffle_ps::<0b10_00_01_00>(v, v); // A.re A.im A.re B.re
            let r = _mm_shuffle_ps::<0b01_11_10_11>(v, v); // B.im B.re B.im A.im
            let o = _mm_castps_pd(_mm_add_ps(l, _mm_xor_ps(r, sign)));
            d.add(k).write_unaligned(_mm_cvtsd_f64(o));
            d.add(m - k)
                .write_unaligned(_mm_cvtsd_f64(_mm_unpackhi_pd(o, o)));
        }
    }
    dst[kc..=m - kc].fill(Complex::new(0.0, 0.0));
}

/// [`unpack`] for f32 in SSE2: Z_k and Z_{M−k} in one register, two shuffles, one sign flip
/// and one add give 2A_k, 2B_k, stored together (they are adjacent).
#[cfg(target_arch = "x86_64")]
#[inline]
pub(crate) fn unpack_f32(z: &[Complex<f32>], m: usize, kc: usize, dst: &mut [Complex<f32>]) {
    use std::arch::x86_64::*;
    check_unpack(z.len(), m, kc, dst.len());
    let zp = z.as_ptr().cast::<f64>();
    let d = dst.as_mut_ptr().cast::<f32>();
    // With Z_k = (p, q), Z_{M−k} = (r, t): 2A_k = (p + r, q − t), 2B_k = (q + t, r − p); the
    // signs of (r, t, t, p).
    // SAFETY: SSE2 is part of x86_64.
    let sign = unsafe { _mm_castsi128_ps(_mm_setr_epi32(0, i32::MIN, 0, i32::MIN)) };
    for k in 0..kc {
        // SAFETY: SSE2 is part of x86_64; check_unpack gives k, (M − k) mod M < M = z.len()
        // and k·M + 1 < dst.len(); the loads and the store are unaligned ones.
        unsafe {
            let zk = zp.add(k).read_unaligned();
            let zm = zp.add((m - k) % m).read_unaligned();
            let v = _mm_castpd_ps(_mm_setr_pd(zk, zm)); // p q r t
            let l = _mm_shuffle_ps::<0b10_01_01_00>(v, v); // p q q r
            let r = _mm_shuffle_ps::<0b00_11_11_10>(v, v); // r t t p
            _mm_storeu_ps(d.add(2 * k * m), _mm_add_ps(l, _mm_xor_ps(r, sign)));
        }
    }
}

/// [`pack`] for f64 in AVX2: one load of A_k, B_k, two permutes, one sign flip and one add
/// give z_k and z_{M−k} together (x − y is x + (−y) in IEEE arithmetic, so the same bits).
///
/// # Safety
/// The processor has AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn pack_f64_avx2(src: &[Complex<f64>], m: usize, kc: usize, dst: &mut [Complex<f64>]) {
    use std::arch::x86_64::*;
    check_pack(src.len(), m, kc, dst.len());
    dst[0] = Complex::new(src[0].re, src[1].re);
    let s = src.as_ptr().cast::<f64>();
    let d = dst.as_mut_ptr().cast::<f64>();
    // The signs of (B.im, B.re, B.im, A.im) in z_k = (A.re − B.im, A.im + B.re) and
    // z_{M−k} = (A.re + B.im, B.re − A.im).
    let sign = _mm256_setr_pd(-0.0, 0.0, 0.0, -0.0);
    for k in 1..kc {
        // SAFETY: check_pack gives k·M + 1 < src.len() and k < M − k < M = dst.len(); the
        // loads and stores are unaligned ones.
        unsafe {
            let v = _mm256_loadu_pd(s.add(2 * k * m)); // A.re A.im B.re B.im
            let l = _mm256_permute4x64_pd::<0b10_00_01_00>(v); // A.re A.im A.re B.re
            let r = _mm256_permute4x64_pd::<0b01_11_10_11>(v); // B.im B.re B.im A.im
            let o = _mm256_add_pd(l, _mm256_xor_pd(r, sign));
            _mm_storeu_pd(d.add(2 * k), _mm256_castpd256_pd128(o));
            _mm_storeu_pd(d.add(2 * (m - k)), _mm256_extractf128_pd::<1>(o));
        }
    }
    dst[kc..=m - kc].fill(Complex::new(0.0, 0.0));
}

/// [`unpack`] for f64 in AVX2: Z_k and Z_{M−k} in one register, two permutes, two sign flips
/// and one add give 2A_k, 2B_k as [`unpack`] forms them (2B_k's real part −(p − r), not r − p,
/// so that a zero keeps its sign), stored together (they are adjacent).
///
/// # Safety
/// The processor has AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline]
unsafe fn unpack_f64_avx2(z: &[Complex<f64>], m: usize, kc: usize, dst: &mut [Complex<f64>]) {
    use std::arch::x86_64::*;
    check_unpack(z.len(), m, kc, dst.len());
    let zp = z.as_ptr().cast::<f64>();
    let d = dst.as_mut_ptr().cast::<f64>();
    // With Z_k = (p, q), Z_{M−k} = (r, t): 2A_k = (p + r, q + (−t)), 2B_k = (q − (−t), −(p − r)).
    let flip_b = _mm256_setr_pd(0.0, -0.0, 0.0, -0.0);
    let flip_out = _mm256_setr_pd(0.0, 0.0, 0.0, -0.0);
    for k in 0..kc {
        // SAFETY: check_unpack gives k, (M − k) mod M < M = z.len() and k·M + 1 < dst.len();
        // the loads and the store are unaligned ones.
        unsafe {
            let v = _mm256_loadu2_m128d(zp.add(2 * ((m - k) % m)), zp.add(2 * k)); // p q r t
            let a = _mm256_permute4x64_pd::<0b00_01_01_00>(v); // p q q p
            let b = _mm256_permute4x64_pd::<0b10_11_11_10>(v); // r t t r
            let o = _mm256_add_pd(a, _mm256_xor_pd(b, flip_b)); // p+r q−t q+t p−r
            _mm256_storeu_pd(d.add(2 * k * m), _mm256_xor_pd(o, flip_out));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A column layout of `kc` columns × M rows with distinct values, f32-exact.
    fn columns(m: usize, kc: usize) -> Vec<Complex<f32>> {
        (0..kc * m)
            .map(|e| Complex::new((e % 97) as f32 * 0.25 - 7.0, (e % 89) as f32 * 0.5 - 11.0))
            .collect()
    }

    #[test]
    fn a_packed_pair_is_a_plus_i_b_and_its_mirror() {
        // Against the definition, z_k = A_k + iB_k and z_{M−k} = conj(A_k − iB_k), written as
        // complex arithmetic rather than by components.
        let (m, kc) = (18, 9);
        let src = columns(m, kc);
        for x in [0, 6, m - 2] {
            let (a, b) = (|k: usize| src[k * m + x], |k: usize| src[k * m + x + 1]);
            let i = Complex::new(0.0f32, 1.0);
            let mut want = vec![Complex::new(0.0f32, 0.0); m];
            want[0] = Complex::new(a(0).re, b(0).re);
            for k in 1..kc {
                want[k] = a(k) + i * b(k);
                want[m - k] = (a(k) - i * b(k)).conj();
            }
            let mut got = vec![Complex::new(f32::NAN, f32::NAN); m];
            pack(&src[x..], m, kc, &mut got);
            assert_eq!(got, want, "scalar, x = {x}");
            #[cfg(target_arch = "x86_64")]
            {
                let mut simd = vec![Complex::new(f32::NAN, f32::NAN); m];
                pack_f32(&src[x..], m, kc, &mut simd);
                assert_eq!(simd, want, "sse2, x = {x}");
            }
        }
    }

    #[test]
    fn unpacking_undoes_packing_times_two() {
        // z of two rows' spectra, unpacked, gives back twice the spectra (the k = 0 column's
        // imaginary parts excepted, which packing drops): the identity the cubic term's
        // normalisation assumes. Here z stands for its own transform (the map is linear and
        // commutes with the transform along k_y).
        let (m, kc) = (18, 9);
        let src = columns(m, kc);
        for x in [0, 4, m - 2] {
            let mut z = vec![Complex::new(0.0f32, 0.0); m];
            pack(&src[x..], m, kc, &mut z);
            let mut back = vec![Complex::new(f32::NAN, f32::NAN); kc * m];
            unpack(&z, m, kc, &mut back[x..]);
            for k in 0..kc {
                for r in [x, x + 1] {
                    let (got, mut want) = (back[k * m + r], src[k * m + r] * 2.0);
                    if k == 0 {
                        want.im = 0.0;
                    }
                    assert_eq!(got, want, "k = {k}, row {r}");
                }
            }
            #[cfg(target_arch = "x86_64")]
            {
                let mut simd = vec![Complex::new(f32::NAN, f32::NAN); kc * m];
                unpack_f32(&z, m, kc, &mut simd[x..]);
                for k in 0..kc {
                    for r in [x, x + 1] {
                        let (s, b) = (simd[k * m + r], back[k * m + r]);
                        // Equal as numbers; r − p against −(p − r) may differ in the sign of 0.
                        assert!(s == b, "sse2, k = {k}, row {r}: {s} against {b}");
                    }
                }
            }
        }
    }
}
