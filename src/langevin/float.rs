//! The precisions the cubic term is evaluated in ([`SpectralFloat`]: f64, and f32 where the
//! transforms do twice the lanes per instruction) and the instruction sets its evaluation is
//! compiled for ([`Build`]), chosen at run time from what the processor has.

use super::vector::Vector;
use rustfft::FftNum;

/// The floating-point types the cubic term can be evaluated in (f64 and f32).
pub trait SpectralFloat: FftNum {
    /// 64 bytes of lanes in the baseline build's registers.
    #[doc(hidden)]
    type Base: Vector<T = Self>;
    /// 64 bytes of lanes in AVX2 registers.
    #[doc(hidden)]
    type Avx2: Vector<T = Self>;
    /// 64 bytes of lanes in an AVX-512 register.
    #[doc(hidden)]
    type Avx512: Vector<T = Self>;
    /// From f64 (rounded for f32).
    fn of(x: f64) -> Self;
    /// To f64 (exact).
    fn wide(self) -> f64;
}

#[cfg(target_arch = "x86_64")]
use super::vector::{Avx32, Avx512x32, Avx512x64, Avx64, Sse32, Sse64};
#[cfg(not(target_arch = "x86_64"))]
type Sse32 = super::vector::Plain<f32, 16>;
#[cfg(not(target_arch = "x86_64"))]
type Sse64 = super::vector::Plain<f64, 8>;
#[cfg(not(target_arch = "x86_64"))]
type Avx32 = Sse32;
#[cfg(not(target_arch = "x86_64"))]
type Avx64 = Sse64;
#[cfg(not(target_arch = "x86_64"))]
type Avx512x32 = Sse32;
#[cfg(not(target_arch = "x86_64"))]
type Avx512x64 = Sse64;

impl SpectralFloat for f64 {
    type Base = Sse64;
    type Avx2 = Avx64;
    type Avx512 = Avx512x64;
    #[inline]
    fn of(x: f64) -> Self {
        x
    }
    #[inline]
    fn wide(self) -> f64 {
        self
    }
}

impl SpectralFloat for f32 {
    type Base = Sse32;
    type Avx2 = Avx32;
    type Avx512 = Avx512x32;
    #[inline]
    fn of(x: f64) -> Self {
        x as f32
    }
    #[inline]
    fn wide(self) -> f64 {
        self as f64
    }
}

/// The instruction set [`super::cubic::Cubic`]'s evaluation runs compiled for. The code is the
/// same in each (plain loops over the lanes of [`super::lanes`]); only the register width the
/// compiler gives it differs, and since Rust neither fuses a multiply and an add nor reorders
/// sums, so do the bits not (`cubic::tests::build_tests`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Build {
    /// The target's baseline (SSE2 on x86-64): a value of L lanes is four registers.
    Baseline,
    /// AVX2: two registers.
    Avx2,
    /// AVX-512 (the F subset): one register.
    Avx512,
}

impl Build {
    /// The builds this processor can run, narrowest first.
    pub(crate) fn available() -> Vec<Build> {
        let mut out = vec![Build::Baseline];
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") {
                out.push(Build::Avx2);
            }
            if std::arch::is_x86_feature_detected!("avx512f") {
                out.push(Build::Avx512);
            }
        }
        out
    }
}

/// The widest build the processor has.
pub(crate) fn build_for() -> Build {
    *Build::available()
        .last()
        .expect("the baseline is always there")
}
