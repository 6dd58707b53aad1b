//! The register types the lane transforms ([`super::lanes`]) compute in: one value of 64 bytes
//! (16 f32 or 8 f64 lanes) as one AVX-512 register, two AVX2 ones or four SSE2 ones, with the
//! same lane-wise add, subtract and multiply in each, so every build gives the same bits, and
//! the square transposes between the cubic term's two axes (moves only).
//! Written with the intrinsics rather than left to the compiler's vectoriser, which split the
//! butterflies' temporaries into scalars and shuffled them back (a transform ran 3.6–6× slower).

use super::float::SpectralFloat;

/// 64 bytes of lanes of `T` and the lane-wise arithmetic the transforms use.
pub trait Vector: Copy {
    /// The lanes' type.
    type T: SpectralFloat;
    /// Loads 64 bytes from `p`.
    ///
    /// # Safety
    /// `p` points at 64 readable bytes, and the processor has the vector's instruction set.
    unsafe fn load(p: *const Self::T) -> Self;
    /// Stores 64 bytes at `p`.
    ///
    /// # Safety
    /// `p` points at 64 writable bytes, and the processor has the vector's instruction set.
    unsafe fn store(self, p: *mut Self::T);
    /// `x` in every lane.
    fn splat(x: Self::T) -> Self;
    /// Lane-wise a + b.
    fn add(self, b: Self) -> Self;
    /// Lane-wise a − b.
    fn sub(self, b: Self) -> Self;
    /// Lane-wise a·b.
    fn mul(self, b: Self) -> Self;
    /// Loads 2 × 64 bytes of complex numbers (re, im, re, im, …) from `p` as their real and
    /// imaginary parts, lane l the l-th number.
    ///
    /// # Safety
    /// `p` points at 128 readable bytes, and the processor has the vector's instruction set.
    unsafe fn load_complex(p: *const Self::T) -> (Self, Self);
    /// Stores real and imaginary parts as 2 × 64 bytes of complex numbers at `p`.
    ///
    /// # Safety
    /// `p` points at 128 writable bytes, and the processor has the vector's instruction set.
    unsafe fn store_complex(re: Self, im: Self, p: *mut Self::T);
    /// Transposes the square tile `rows` (as many rows as a vector has lanes): lane j of row i
    /// becomes lane i of row j. Moves only, so every build gives the same bits.
    ///
    /// # Safety
    /// `rows.len()` is the vector's lane count, and the processor has its instruction set.
    unsafe fn transpose(rows: &mut [Self]);
}

/// [`Vector::transpose`] through memory, for any vector type: the fallback of the narrow
/// builds, and the reference the wide ones are tested against (they must give its bits).
///
/// # Safety
/// As for [`Vector::transpose`].
#[inline(always)]
pub unsafe fn transpose_in_memory<V: Vector>(rows: &mut [V]) {
    let l = rows.len();
    debug_assert_eq!(l * std::mem::size_of::<V::T>(), 64, "a row per lane");
    let zero = V::T::of(0.0);
    let (mut a, mut b) = ([zero; 256], [zero; 256]);
    for (i, r) in rows.iter().enumerate() {
        // SAFETY: row i's 64 bytes fit at i·l in the 256 values of `a` (l ≤ 16).
        unsafe { r.store(a.as_mut_ptr().add(i * l)) };
    }
    for i in 0..l {
        for j in 0..l {
            b[j * l + i] = a[i * l + j];
        }
    }
    for (i, r) in rows.iter_mut().enumerate() {
        // SAFETY: as above, for `b`.
        *r = unsafe { V::load(b.as_ptr().add(i * l)) };
    }
}

/// Lanes in a plain array, for targets without the x86-64 registers (the compiler vectorises
/// what it can).
#[derive(Clone, Copy)]
pub struct Plain<T, const L: usize>([T; L]);

impl<T: SpectralFloat, const L: usize> Vector for Plain<T, L> {
    type T = T;
    #[inline(always)]
    unsafe fn load(p: *const T) -> Self {
        // SAFETY: the caller's p holds L values of T (64 bytes).
        Plain(std::array::from_fn(|i| unsafe { p.add(i).read() }))
    }
    #[inline(always)]
    unsafe fn store(self, p: *mut T) {
        for (i, v) in self.0.iter().enumerate() {
            // SAFETY: as for load.
            unsafe { p.add(i).write(*v) };
        }
    }
    #[inline(always)]
    fn splat(x: T) -> Self {
        Plain([x; L])
    }
    #[inline(always)]
    fn add(self, b: Self) -> Self {
        Plain(std::array::from_fn(|i| self.0[i] + b.0[i]))
    }
    #[inline(always)]
    fn sub(self, b: Self) -> Self {
        Plain(std::array::from_fn(|i| self.0[i] - b.0[i]))
    }
    #[inline(always)]
    fn mul(self, b: Self) -> Self {
        Plain(std::array::from_fn(|i| self.0[i] * b.0[i]))
    }
    #[inline(always)]
    unsafe fn load_complex(p: *const T) -> (Self, Self) {
        // SAFETY: the caller's p holds 2L values.
        unsafe {
            (
                Plain(std::array::from_fn(|i| p.add(2 * i).read())),
                Plain(std::array::from_fn(|i| p.add(2 * i + 1).read())),
            )
        }
    }
    #[inline(always)]
    unsafe fn store_complex(re: Self, im: Self, p: *mut T) {
        for i in 0..L {
            // SAFETY: as for load_complex.
            unsafe {
                p.add(2 * i).write(re.0[i]);
                p.add(2 * i + 1).write(im.0[i]);
            }
        }
    }
    #[inline(always)]
    unsafe fn transpose(rows: &mut [Self]) {
        // SAFETY: the caller's contract.
        unsafe { transpose_in_memory(rows) }
    }
}

#[cfg(target_arch = "x86_64")]
pub use x86::*;

#[cfg(target_arch = "x86_64")]
#[path = "vector_transpose.rs"]
mod transpose;

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Vector;
    use std::arch::x86_64::*;

    /// `$name`: `$n` registers `$reg` of `$w` lanes of `$t` each; the intrinsics are only
    /// called from code compiled for their instruction set (the cubic term's builds).
    macro_rules! vector {
        ($name:ident, $t:ty, $reg:ty, $n:literal, $w:literal, $load:ident, $store:ident,
         $set1:ident, $add:ident, $sub:ident, $mul:ident, $split:ident, $merge:ident,
         $transpose:ident) => {
            #[derive(Clone, Copy)]
            pub struct $name(pub(super) [$reg; $n]);

            impl Vector for $name {
                type T = $t;
                #[inline(always)]
                unsafe fn load(p: *const $t) -> Self {
                    // SAFETY: the caller's p holds 64 bytes and the processor has the set.
                    let mut r = [unsafe { $set1(0.0) }; $n];
                    for (i, v) in r.iter_mut().enumerate() {
                        // SAFETY: as above.
                        *v = unsafe { $load(p.add(i * $w)) };
                    }
                    $name(r)
                }
                #[inline(always)]
                unsafe fn store(self, p: *mut $t) {
                    for (i, r) in self.0.iter().enumerate() {
                        // SAFETY: as for load.
                        unsafe { $store(p.add(i * $w), *r) };
                    }
                }
                #[inline(always)]
                fn splat(x: $t) -> Self {
                    // SAFETY: only reached in a build for the set (see the macro's text).
                    $name([unsafe { $set1(x) }; $n])
                }
                #[inline(always)]
                fn add(self, b: Self) -> Self {
                    // SAFETY: as for splat.
                    let mut r = self.0;
                    for (v, w) in r.iter_mut().zip(b.0) {
                        // SAFETY: as above.
                        *v = unsafe { $add(*v, w) };
                    }
                    $name(r)
                }
                #[inline(always)]
                fn sub(self, b: Self) -> Self {
                    // SAFETY: as for splat.
                    let mut r = self.0;
                    for (v, w) in r.iter_mut().zip(b.0) {
                        // SAFETY: as above.
                        *v = unsafe { $sub(*v, w) };
                    }
                    $name(r)
                }
                #[inline(always)]
                fn mul(self, b: Self) -> Self {
                    // SAFETY: as for splat.
                    let mut r = self.0;
                    for (v, w) in r.iter_mut().zip(b.0) {
                        // SAFETY: as above.
                        *v = unsafe { $mul(*v, w) };
                    }
                    $name(r)
                }
                #[inline(always)]
                unsafe fn load_complex(p: *const $t) -> (Self, Self) {
                    let mut re = [unsafe { $set1(0.0) }; $n];
                    let mut im = re;
                    for i in 0..$n {
                        // SAFETY: the caller's p holds 2 × 64 bytes.
                        unsafe {
                            let a = $load(p.add(2 * i * $w));
                            let b = $load(p.add((2 * i + 1) * $w));
                            (re[i], im[i]) = $split(a, b);
                        }
                    }
                    ($name(re), $name(im))
                }
                #[inline(always)]
                unsafe fn store_complex(re: Self, im: Self, p: *mut $t) {
                    for i in 0..$n {
                        // SAFETY: as for load_complex.
                        unsafe {
                            let (a, b) = $merge(re.0[i], im.0[i]);
                            $store(p.add(2 * i * $w), a);
                            $store(p.add((2 * i + 1) * $w), b);
                        }
                    }
                }
                #[inline(always)]
                unsafe fn transpose(rows: &mut [Self]) {
                    // SAFETY: the caller's contract.
                    unsafe { $transpose(rows) }
                }
            }
        };
    }

    use super::transpose_in_memory as in_memory;

    use super::transpose::{transpose_512x32, transpose_512x64, transpose_avx32, transpose_avx64};

    // Two registers of interleaved complex numbers to their real and imaginary parts and
    // back: shuffles only, which move values without changing them.
    #[inline(always)]
    unsafe fn split_sse32(a: __m128, b: __m128) -> (__m128, __m128) {
        (
            _mm_shuffle_ps::<0b10_00_10_00>(a, b),
            _mm_shuffle_ps::<0b11_01_11_01>(a, b),
        )
    }
    #[inline(always)]
    unsafe fn merge_sse32(re: __m128, im: __m128) -> (__m128, __m128) {
        (_mm_unpacklo_ps(re, im), _mm_unpackhi_ps(re, im))
    }
    #[inline(always)]
    unsafe fn split_sse64(a: __m128d, b: __m128d) -> (__m128d, __m128d) {
        (_mm_unpacklo_pd(a, b), _mm_unpackhi_pd(a, b))
    }
    #[inline(always)]
    unsafe fn merge_sse64(re: __m128d, im: __m128d) -> (__m128d, __m128d) {
        (_mm_unpacklo_pd(re, im), _mm_unpackhi_pd(re, im))
    }
    #[inline(always)]
    unsafe fn split_avx32(a: __m256, b: __m256) -> (__m256, __m256) {
        // Within 128-bit halves, then the 64-bit quarters into order.
        let re = _mm256_shuffle_ps::<0b10_00_10_00>(a, b);
        let im = _mm256_shuffle_ps::<0b11_01_11_01>(a, b);
        let fix = |v: __m256| {
            _mm256_castpd_ps(_mm256_permute4x64_pd::<0b11_01_10_00>(_mm256_castps_pd(v)))
        };
        (fix(re), fix(im))
    }
    #[inline(always)]
    unsafe fn merge_avx32(re: __m256, im: __m256) -> (__m256, __m256) {
        let lo = _mm256_unpacklo_ps(re, im);
        let hi = _mm256_unpackhi_ps(re, im);
        (
            _mm256_permute2f128_ps::<0x20>(lo, hi),
            _mm256_permute2f128_ps::<0x31>(lo, hi),
        )
    }
    #[inline(always)]
    unsafe fn split_avx64(a: __m256d, b: __m256d) -> (__m256d, __m256d) {
        let re = _mm256_unpacklo_pd(a, b);
        let im = _mm256_unpackhi_pd(a, b);
        (
            _mm256_permute4x64_pd::<0b11_01_10_00>(re),
            _mm256_permute4x64_pd::<0b11_01_10_00>(im),
        )
    }
    #[inline(always)]
    unsafe fn merge_avx64(re: __m256d, im: __m256d) -> (__m256d, __m256d) {
        let lo = _mm256_unpacklo_pd(re, im);
        let hi = _mm256_unpackhi_pd(re, im);
        (
            _mm256_permute2f128_pd::<0x20>(lo, hi),
            _mm256_permute2f128_pd::<0x31>(lo, hi),
        )
    }
    #[inline(always)]
    unsafe fn split_512x32(a: __m512, b: __m512) -> (__m512, __m512) {
        let even = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
        let odd = _mm512_setr_epi32(1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31);
        (
            _mm512_permutex2var_ps(a, even, b),
            _mm512_permutex2var_ps(a, odd, b),
        )
    }
    #[inline(always)]
    unsafe fn merge_512x32(re: __m512, im: __m512) -> (__m512, __m512) {
        let lo = _mm512_setr_epi32(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23);
        let hi = _mm512_setr_epi32(8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31);
        (
            _mm512_permutex2var_ps(re, lo, im),
            _mm512_permutex2var_ps(re, hi, im),
        )
    }
    #[inline(always)]
    unsafe fn split_512x64(a: __m512d, b: __m512d) -> (__m512d, __m512d) {
        let even = _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14);
        let odd = _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15);
        (
            _mm512_permutex2var_pd(a, even, b),
            _mm512_permutex2var_pd(a, odd, b),
        )
    }
    #[inline(always)]
    unsafe fn merge_512x64(re: __m512d, im: __m512d) -> (__m512d, __m512d) {
        let lo = _mm512_setr_epi64(0, 8, 1, 9, 2, 10, 3, 11);
        let hi = _mm512_setr_epi64(4, 12, 5, 13, 6, 14, 7, 15);
        (
            _mm512_permutex2var_pd(re, lo, im),
            _mm512_permutex2var_pd(re, hi, im),
        )
    }

    vector!(
        Sse32,
        f32,
        __m128,
        4,
        4,
        _mm_loadu_ps,
        _mm_storeu_ps,
        _mm_set1_ps,
        _mm_add_ps,
        _mm_sub_ps,
        _mm_mul_ps,
        split_sse32,
        merge_sse32,
        in_memory
    );
    vector!(
        Sse64,
        f64,
        __m128d,
        4,
        2,
        _mm_loadu_pd,
        _mm_storeu_pd,
        _mm_set1_pd,
        _mm_add_pd,
        _mm_sub_pd,
        _mm_mul_pd,
        split_sse64,
        merge_sse64,
        in_memory
    );
    vector!(
        Avx32,
        f32,
        __m256,
        2,
        8,
        _mm256_loadu_ps,
        _mm256_storeu_ps,
        _mm256_set1_ps,
        _mm256_add_ps,
        _mm256_sub_ps,
        _mm256_mul_ps,
        split_avx32,
        merge_avx32,
        transpose_avx32
    );
    vector!(
        Avx64,
        f64,
        __m256d,
        2,
        4,
        _mm256_loadu_pd,
        _mm256_storeu_pd,
        _mm256_set1_pd,
        _mm256_add_pd,
        _mm256_sub_pd,
        _mm256_mul_pd,
        split_avx64,
        merge_avx64,
        transpose_avx64
    );
    vector!(
        Avx512x32,
        f32,
        __m512,
        1,
        16,
        _mm512_loadu_ps,
        _mm512_storeu_ps,
        _mm512_set1_ps,
        _mm512_add_ps,
        _mm512_sub_ps,
        _mm512_mul_ps,
        split_512x32,
        merge_512x32,
        transpose_512x32
    );
    vector!(
        Avx512x64,
        f64,
        __m512d,
        1,
        8,
        _mm512_loadu_pd,
        _mm512_storeu_pd,
        _mm512_set1_pd,
        _mm512_add_pd,
        _mm512_sub_pd,
        _mm512_mul_pd,
        split_512x64,
        merge_512x64,
        transpose_512x64
    );
}
