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

/// The L × L tile of lane values `src[at..at + L]` transposed: lane l of the result's value i
/// is lane i of `src[at + l]`, for both parts. The values are column blocks (lanes over k_y,
/// values over x), the result row values (lanes over x, one value per k_y).
#[inline(always)]
fn tile<V: Vector, const L: usize>(src: &[Z<V::T, L>], at: usize) -> ([V; L], [V; L]) {
    let run = &src[at..at + L];
    // Loops, not closures, which would not inherit the build's instruction set.
    let zero = V::splat(V::T::of(0.0));
    let (mut re, mut im) = ([zero; L], [zero; L]);
    for (i, z) in run.iter().enumerate() {
        let v = Cx::<V>::load(z);
        (re[i], im[i]) = (v.re, v.im);
    }
    // SAFETY: L rows of L lanes; the build that runs this has V's instruction set.
    unsafe {
        V::transpose(&mut re);
        V::transpose(&mut im);
    }
    (re, im)
}

/// Row pair group `g`'s values of columns 0..kc of `src` (a derivative's column blocks at
/// stride `st`, transformed along k_x) packed into `dst` (M values of L lanes), zero between
/// kc and M − kc but for the values `unread` (which the transform does not read);
/// z_0's imaginary parts dropped (the column k_y = 0 is Hermitian in k_x).
#[inline(always)]
fn pack<V: Vector, const L: usize>(
    src: &[Z<V::T, L>],
    (m, st): (usize, usize),
    (kc, unread): (usize, std::ops::Range<usize>),
    g: usize,
    dst: &mut [Z<V::T, L>],
) {
    let x0 = g * L;
    for b in 0..kc.div_ceil(L) {
        let (ar, ai) = tile::<V, L>(src, b * st + x0);
        let (br, bi) = tile::<V, L>(src, b * st + m / 2 + x0);
        for l in 0..L.min(kc - b * L) {
            let k = b * L + l;
            let (a, b) = (
                Cx {
                    re: ar[l],
                    im: ai[l],
                },
                Cx {
                    re: br[l],
                    im: bi[l],
                },
            );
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
    }
    let zero = V::splat(V::T::of(0.0));
    for (k, v) in dst.iter_mut().enumerate().take(m - kc + 1).skip(kc) {
        if !unread.contains(&k) {
            Cx { re: zero, im: zero }.store(v);
        }
    }
}

/// The transformed packed rows `z` of group `g` back to columns 0..kc of `dst` (column blocks
/// at stride `st`), each value twice the row's: 2A_k = Z_k + conj Z_{M−k}, 2B_k = −i(Z_k −
/// conj Z_{M−k}); only the group's `pairs` real pairs are written, and the lanes of columns
/// ≥ kc get zeros. `t` is the four tiles' scratch (the caller's, so that it is not cleared,
/// 4 KB in f32, for every block).
#[inline(always)]
fn unpack<V: Vector, const L: usize>(
    z: &[Z<V::T, L>],
    (m, st): (usize, usize),
    kc: usize,
    (g, pairs): (usize, usize),
    dst: &mut [Z<V::T, L>],
    t: &mut [[V; L]; 4],
) {
    let x0 = g * L;
    let zero = V::splat(V::T::of(0.0));
    for b in 0..kc.div_ceil(L) {
        let filled = L.min(kc - b * L);
        if filled < L {
            for part in t.iter_mut() {
                part[filled..].fill(zero);
            }
        }
        // Four tiles filled at the same lane: an index reads plainer than a four-way zip.
        #[allow(clippy::needless_range_loop)]
        for l in 0..filled {
            let k = b * L + l;
            let (zk, zm) = (Cx::<V>::load(&z[k]), Cx::<V>::load(&z[(m - k) % m]));
            t[0][l] = zk.re.add(zm.re);
            t[1][l] = zk.im.sub(zm.im);
            t[2][l] = zk.im.add(zm.im);
            t[3][l] = zero.sub(zk.re.sub(zm.re));
        }
        for part in t.iter_mut() {
            // SAFETY: L rows of L lanes; the build that runs this has V's instruction set.
            unsafe { V::transpose(part) };
        }
        for i in 0..pairs {
            Cx {
                re: t[0][i],
                im: t[1][i],
            }
            .store(&mut dst[b * st + x0 + i]);
            Cx {
                re: t[2][i],
                im: t[3][i],
            }
            .store(&mut dst[b * st + m / 2 + x0 + i]);
        }
    }
}

/// A derivative's column blocks `src` of row pair group `g` to real space in `dst`: packed
/// into the buffer the plan reads first, transformed back along k_y (the result in `dst`).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn to_real<V: Vector, const L: usize>(
    plan: &LanePlan<V::T>,
    src: &[Z<V::T, L>],
    (m, st): (usize, usize),
    kc: usize,
    g: usize,
    dst: &mut [Z<V::T, L>],
    scratch: &mut [Z<V::T, L>],
) {
    let mut bufs = [&mut dst[..m], &mut scratch[..m]];
    pack::<V, L>(
        src,
        (m, st),
        (kc, plan.unread(kc)),
        g,
        bufs[plan.input_slot()],
    );
    plan.process_band::<V, L, true>(&mut bufs, kc);
}

/// The product of group `g`'s real rows, written by the caller into `bufs[plan.input_slot()]`
/// (a loop there, not a closure here: a closure would be compiled without the build's
/// instruction set unless inlined), transformed along k_y and unpacked into columns 0..kout of
/// the column blocks `acc` (the group's `pairs` real pairs); `t` is [`unpack`]'s scratch.
#[inline(always)]
fn to_spectrum<V: Vector, const L: usize>(
    plan: &LanePlan<V::T>,
    bufs: &mut [&mut [Z<V::T, L>]; 2],
    (m, st): (usize, usize),
    kout: usize,
    (g, pairs): (usize, usize),
    (acc, t): (&mut [Z<V::T, L>], &mut [[V; L]; 4]),
) {
    plan.process::<V, L, false>(bufs);
    unpack::<V, L>(bufs[0], (m, st), kout, (g, pairs), acc, t);
}

impl<T: SpectralFloat> Cubic<T> {
    /// How many groups of L row pairs cover the M/2 pairs.
    pub(super) fn groups(&self) -> usize {
        (self.m / 2).div_ceil(super::lanes::lanes_of::<T>())
    }

    /// Pass 1 along k_y: ξ's three derivatives (in `self.dcols[0]`, columns 0..kc) to real
    /// space, kept in `self.real`; P = 2(ξ_xx ξ_yy − ξ_xy²) formed there and its spectrum,
    /// columns 0..kout, into the column blocks the transforms along k_x read first.
    #[inline(always)]
    pub(super) fn rows_pass1<V: Vector<T = T>, const L: usize>(&mut self, kc: usize, kout: usize) {
        let (m, st, per) = (self.m, self.stride, self.nb2 * self.stride);
        let slot = self.plan.input_slot();
        let two = V::splat(T::of(2.0));
        let mut tiles = [[V::splat(T::of(0.0)); L]; 4];
        for g in 0..self.groups() {
            let pairs = (m / 2 - g * L).min(L);
            for d in 0..3 {
                to_real::<V, L>(
                    &self.plan,
                    &view::<T, L>(&self.dcols[0])[d * per..],
                    (m, st),
                    kc,
                    g,
                    &mut view_mut::<T, L>(&mut self.real[d])[g * m..(g + 1) * m],
                    view_mut::<T, L>(&mut self.scratch_rows),
                );
            }
            let [a, b, c] = [0, 1, 2].map(|d| &view::<T, L>(&self.real[d])[g * m..(g + 1) * m]);
            let mut bufs = [
                &mut view_mut::<T, L>(&mut self.work_rows)[..m],
                &mut view_mut::<T, L>(&mut self.scratch_rows)[..m],
            ];
            for (i, o) in bufs[slot].iter_mut().enumerate() {
                let (a, b, c) = (
                    Cx::<V>::load(&a[i]),
                    Cx::<V>::load(&b[i]),
                    Cx::<V>::load(&c[i]),
                );
                Cx {
                    re: two.mul(a.re.mul(b.re).sub(c.re.mul(c.re))),
                    im: two.mul(a.im.mul(b.im).sub(c.im.mul(c.im))),
                }
                .store(o);
            }
            to_spectrum::<V, L>(
                &self.plan,
                &mut bufs,
                (m, st),
                kout,
                (g, pairs),
                (view_mut::<T, L>(&mut self.acc[slot]), &mut tiles),
            );
        }
    }

    /// Pass 2 along k_y: Φ's three derivatives (in `self.dcols[0]`, columns 0..kc) to real
    /// space, the bracket [ξ, Φ] = ξ_xx Φ_yy + ξ_yy Φ_xx − 2 ξ_xy Φ_xy with pass 1's rows,
    /// and its spectrum, columns 0..kout, into the blocks the transforms along k_x read first.
    #[inline(always)]
    pub(super) fn rows_pass2<V: Vector<T = T>, const L: usize>(&mut self, kc: usize, kout: usize) {
        let (m, st, per) = (self.m, self.stride, self.nb2 * self.stride);
        let slot = self.plan.input_slot();
        let two = V::splat(T::of(2.0));
        let mut tiles = [[V::splat(T::of(0.0)); L]; 4];
        for g in 0..self.groups() {
            let pairs = (m / 2 - g * L).min(L);
            for d in 0..3 {
                to_real::<V, L>(
                    &self.plan,
                    &view::<T, L>(&self.dcols[0])[d * per..],
                    (m, st),
                    kc,
                    g,
                    view_mut::<T, L>(&mut self.phi_rows[d]),
                    view_mut::<T, L>(&mut self.scratch_rows),
                );
            }
            let [xx, yy, xy] = [0, 1, 2].map(|d| &view::<T, L>(&self.real[d])[g * m..(g + 1) * m]);
            let [fxx, fyy, fxy] = [0, 1, 2].map(|d| &view::<T, L>(&self.phi_rows[d])[..m]);
            let mut bufs = [
                &mut view_mut::<T, L>(&mut self.work_rows)[..m],
                &mut view_mut::<T, L>(&mut self.scratch_rows)[..m],
            ];
            for (i, o) in bufs[slot].iter_mut().enumerate() {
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
                .store(o);
            }
            to_spectrum::<V, L>(
                &self.plan,
                &mut bufs,
                (m, st),
                kout,
                (g, pairs),
                (view_mut::<T, L>(&mut self.acc[slot]), &mut tiles),
            );
        }
    }
}
