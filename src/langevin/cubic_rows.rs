//! The cubic term's passes along k_y, L row pairs at a time ([`super::lanes`]): lane l of
//! group g holds the row pair x = gL + l and x + M/2 as one complex row z = A + iB (A, B the
//! two rows' half spectra: z_k = A_k + iB_k, z_{M−k} = conj(A_k − iB_k)), so that the lanes of a
//! group read and write contiguous runs of each column and the packing, the transforms, the
//! products and the unpacking all run on whole registers. The last group of the M/2 pairs may
//! be partly empty: its spare lanes read whatever follows (the column buffer is padded for it),
//! are transformed and multiplied like the others, and are never written back.

use super::lanes::{view, view_mut, Cx, LanePlan, Z};
use super::{Cubic, SpectralFloat};
use crate::langevin::vector::Vector;
use rustfft::num_complex::Complex;

/// L complex numbers from `src[at..at + L]` as real and imaginary parts.
#[inline(always)]
fn load_run<V: Vector>(src: &[Complex<V::T>], at: usize, lanes: usize) -> Cx<V> {
    let run = &src[at..at + lanes];
    // SAFETY: `run` holds L complex numbers, 2 × 64 bytes (Complex is repr(C) of re, im).
    let (re, im) = unsafe { V::load_complex(run.as_ptr().cast()) };
    Cx { re, im }
}

/// Row pair group `g`'s values of columns 0..kc of `src` (a column-layout spectrum transformed
/// along k_x) packed into `dst` (M values of L lanes), zero between kc and M − kc; z_0's
/// imaginary parts dropped (the column k_y = 0 is Hermitian in k_x).
#[inline(always)]
fn pack<V: Vector, const L: usize>(
    src: &[Complex<V::T>],
    m: usize,
    kc: usize,
    g: usize,
    dst: &mut [Z<V::T, L>],
) {
    let x0 = g * L;
    for k in 0..kc {
        let a = load_run::<V>(src, k * m + x0, L);
        let b = load_run::<V>(src, k * m + m / 2 + x0, L);
        if k == 0 {
            Cx { re: a.re, im: b.re }.store(&mut dst[0]);
        } else {
            let up = Cx {
                re: a.re.sub(b.im),
                im: a.im.add(b.re),
            };
            let down = Cx {
                re: a.re.add(b.im),
                im: b.re.sub(a.im),
            };
            up.store(&mut dst[k]);
            down.store(&mut dst[m - k]);
        }
    }
    let zero = V::splat(V::T::of(0.0));
    for v in &mut dst[kc..=m - kc] {
        Cx { re: zero, im: zero }.store(v);
    }
}

/// Stores L complex numbers at `dst[at..]`, or only the first `pairs` of them.
#[inline(always)]
fn store_run<V: Vector, const L: usize>(
    c: Cx<V>,
    dst: &mut [Complex<V::T>],
    at: usize,
    pairs: usize,
) {
    if pairs == L {
        let run = &mut dst[at..at + L];
        // SAFETY: `run` holds L complex numbers, 2 × 64 bytes.
        unsafe { V::store_complex(c.re, c.im, run.as_mut_ptr().cast()) };
    } else {
        let zero = V::T::of(0.0);
        let mut tmp = [Complex::new(zero, zero); L];
        // SAFETY: as above, for `tmp`.
        unsafe { V::store_complex(c.re, c.im, tmp.as_mut_ptr().cast()) };
        dst[at..at + pairs].copy_from_slice(&tmp[..pairs]);
    }
}

/// The transformed packed rows `z` of group `g` back to columns 0..kc of `dst`, each value
/// twice the row's: 2A_k = Z_k + conj Z_{M−k}, 2B_k = −i(Z_k − conj Z_{M−k}); only the group's
/// `pairs` real pairs are written.
#[inline(always)]
fn unpack<V: Vector, const L: usize>(
    z: &[Z<V::T, L>],
    m: usize,
    kc: usize,
    g: usize,
    pairs: usize,
    dst: &mut [Complex<V::T>],
) {
    let x0 = g * L;
    let zero = V::splat(V::T::of(0.0));
    for k in 0..kc {
        let (zk, zm) = (Cx::<V>::load(&z[k]), Cx::<V>::load(&z[(m - k) % m]));
        let a = Cx {
            re: zk.re.add(zm.re),
            im: zk.im.sub(zm.im),
        };
        let b = Cx {
            re: zk.im.add(zm.im),
            im: zero.sub(zk.re.sub(zm.re)),
        };
        store_run::<V, L>(a, dst, k * m + x0, pairs);
        store_run::<V, L>(b, dst, k * m + m / 2 + x0, pairs);
    }
}

/// Derivative spectrum `src` (column layout) of row pair group `g` to real space in `dst`: packed
/// into the buffer the plan reads first, transformed back along k_y (the result in `dst`).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn to_real<V: Vector, const L: usize>(
    plan: &LanePlan<V::T>,
    src: &[Complex<V::T>],
    m: usize,
    kc: usize,
    g: usize,
    dst: &mut [Z<V::T, L>],
    scratch: &mut [Z<V::T, L>],
) {
    let mut bufs = [&mut dst[..m], &mut scratch[..m]];
    pack::<V, L>(src, m, kc, g, bufs[plan.input_slot()]);
    plan.process::<V, L, true>(&mut bufs);
}

/// The product `at(i)` of group `g`'s real rows, i < M, transformed along k_y and unpacked into
/// columns 0..kout of `acc` (the group's `pairs` real pairs).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn to_spectrum<V: Vector, const L: usize>(
    plan: &LanePlan<V::T>,
    work: &mut [Z<V::T, L>],
    scratch: &mut [Z<V::T, L>],
    m: usize,
    kout: usize,
    g: usize,
    pairs: usize,
    acc: &mut [Complex<V::T>],
    at: impl Fn(usize) -> Cx<V>,
) {
    let mut bufs = [&mut work[..m], &mut scratch[..m]];
    for (i, o) in bufs[plan.input_slot()].iter_mut().enumerate() {
        at(i).store(o);
    }
    plan.process::<V, L, false>(&mut bufs);
    unpack::<V, L>(bufs[0], m, kout, g, pairs, acc);
}

impl<T: SpectralFloat> Cubic<T> {
    /// How many groups of L row pairs cover the M/2 pairs.
    pub(super) fn groups(&self) -> usize {
        (self.m / 2).div_ceil(super::lanes::lanes_of::<T>())
    }

    /// Pass 1 along k_y: ξ's three derivatives (in `self.cols`, columns 0..kc) to real space,
    /// kept in `self.real`; P = 2(ξ_xx ξ_yy − ξ_xy²) formed there and its spectrum, columns
    /// 0..kout, into `self.acc`.
    #[inline(always)]
    pub(super) fn rows_pass1<V: Vector<T = T>, const L: usize>(&mut self, kc: usize, kout: usize) {
        let (m, len) = (self.m, self.fac[0].len());
        let two = V::splat(T::of(2.0));
        for g in 0..self.groups() {
            let pairs = (m / 2 - g * L).min(L);
            for d in 0..3 {
                to_real::<V, L>(
                    &self.plan_rows,
                    &self.cols[d * len..],
                    m,
                    kc,
                    g,
                    &mut view_mut::<T, L>(&mut self.real[d])[g * m..(g + 1) * m],
                    view_mut::<T, L>(&mut self.scratch_rows),
                );
            }
            let [a, b, c] = [0, 1, 2].map(|d| &view::<T, L>(&self.real[d])[g * m..(g + 1) * m]);
            to_spectrum::<V, L>(
                &self.plan_rows,
                view_mut::<T, L>(&mut self.work_rows),
                view_mut::<T, L>(&mut self.scratch_rows),
                m,
                kout,
                g,
                pairs,
                &mut self.acc,
                |i| {
                    let (a, b, c) = (
                        Cx::<V>::load(&a[i]),
                        Cx::<V>::load(&b[i]),
                        Cx::<V>::load(&c[i]),
                    );
                    Cx {
                        re: two.mul(a.re.mul(b.re).sub(c.re.mul(c.re))),
                        im: two.mul(a.im.mul(b.im).sub(c.im.mul(c.im))),
                    }
                },
            );
        }
    }

    /// Pass 2 along k_y: Φ's three derivatives (in `self.cols`, columns 0..kc) to real space,
    /// the bracket [ξ, Φ] = ξ_xx Φ_yy + ξ_yy Φ_xx − 2 ξ_xy Φ_xy with pass 1's rows, and its
    /// spectrum, columns 0..kout, into `self.acc`.
    #[inline(always)]
    pub(super) fn rows_pass2<V: Vector<T = T>, const L: usize>(&mut self, kc: usize, kout: usize) {
        let (m, len) = (self.m, self.fac[0].len());
        let two = V::splat(T::of(2.0));
        for g in 0..self.groups() {
            let pairs = (m / 2 - g * L).min(L);
            for d in 0..3 {
                to_real::<V, L>(
                    &self.plan_rows,
                    &self.cols[d * len..],
                    m,
                    kc,
                    g,
                    view_mut::<T, L>(&mut self.phi_rows[d]),
                    view_mut::<T, L>(&mut self.scratch_rows),
                );
            }
            let [xx, yy, xy] = [0, 1, 2].map(|d| &view::<T, L>(&self.real[d])[g * m..(g + 1) * m]);
            let [fxx, fyy, fxy] = [0, 1, 2].map(|d| &view::<T, L>(&self.phi_rows[d])[..m]);
            to_spectrum::<V, L>(
                &self.plan_rows,
                view_mut::<T, L>(&mut self.work_rows),
                view_mut::<T, L>(&mut self.scratch_rows),
                m,
                kout,
                g,
                pairs,
                &mut self.acc,
                |i| {
                    let (a, b, c) = (
                        Cx::<V>::load(&fxx[i]),
                        Cx::<V>::load(&fyy[i]),
                        Cx::<V>::load(&fxy[i]),
                    );
                    let (p, q, r) = (
                        Cx::<V>::load(&xx[i]),
                        Cx::<V>::load(&yy[i]),
                        Cx::<V>::load(&xy[i]),
                    );
                    Cx {
                        re: p
                            .re
                            .mul(b.re)
                            .add(q.re.mul(a.re))
                            .sub(two.mul(r.re).mul(c.re)),
                        im: p
                            .im
                            .mul(b.im)
                            .add(q.im.mul(a.im))
                            .sub(two.mul(r.im).mul(c.im)),
                    }
                },
            );
        }
    }
}
