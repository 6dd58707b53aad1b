//! Π by the pair sum, fast: 1/8 of the m plane (the rest by the square's symmetry), each
//! unordered pair {a, b} once as |a×m|⁴ (S_a + S_b)/(Γ_a + Γ_b) (a×b = a×m for b = m − a), and
//! for fixed a_x a contiguous inner loop over a_y: the b row is stored reversed, so b_y = m_y − a_y
//! also runs forward in memory, and the cross product is linear in a_y. About M²/16 terms.

use super::index;
use crate::model::Model;
use crate::modes::{ModeKind, ModeSet};

/// The pair sum's tables: S and Γ on the mode grid, row by row, and the same rows reversed.
#[derive(Debug, Clone)]
pub struct PairSum {
    n: i64,
    /// Row half-extent h(x): the modes of row x are |y| ≤ h(x).
    h: Vec<i64>,
    s: Vec<f64>,
    g: Vec<f64>,
    s_rev: Vec<f64>,
    g_rev: Vec<f64>,
}

impl PairSum {
    /// Tables for `modes`.
    pub fn new(modes: &ModeSet) -> Self {
        let n = modes.n as i64;
        let h = (-n..=n)
            .map(|x| match modes.kind {
                ModeKind::Square => n,
                // The largest y with x² + y² ≤ N², exactly in integers.
                ModeKind::Disk => {
                    let mut y = (((n * n - x * x) as f64).sqrt()) as i64;
                    while y * y > n * n - x * x {
                        y -= 1;
                    }
                    while (y + 1) * (y + 1) <= n * n - x * x {
                        y += 1;
                    }
                    y
                }
            })
            .collect();
        let len = modes.side() * modes.side();
        PairSum {
            n,
            h,
            s: vec![0.0; len],
            g: vec![1.0; len],
            s_rev: vec![0.0; len],
            g_rev: vec![1.0; len],
        }
    }

    /// Write Π of `gamma` into `pi` (the (4N+1)² m grid). `gamma` must have the lattice
    /// symmetries (it is computed on 1/8 of the plane).
    pub fn compute(&mut self, model: &Model, gamma: &[f64], pi: &mut [f64]) {
        let n = self.n;
        let side = (2 * n + 1) as usize;
        let ms = &model.modes;
        // S_0 = 0 and Γ_0 = 1: the zero mode's pairs have a×m = 0 and drop out without a 0·∞.
        for (x, y) in ms.modes() {
            let i = ms.index(x, y);
            let (s, g) = (model.weight(x, y) / (2.0 * gamma[i]), gamma[i]);
            self.s[i] = s;
            self.g[i] = g;
            let r = (x + n) as usize * side + (n - y) as usize;
            self.s_rev[r] = s;
            self.g_rev[r] = g;
        }
        debug_assert_eq!(pi.len(), super::side(n as usize).pow(2));
        pi.iter_mut().for_each(|p| *p = 0.0);
        let hx = |x: i64| self.h[(x + n) as usize];
        for mx in 0..=2 * n {
            for my in 0..=mx {
                if (mx, my) == (0, 0) {
                    continue;
                }
                let mut acc = 0.0;
                // Unordered pairs: a_x < b_x, or a_x = b_x and a_y < b_y (a = b has a×b = 0).
                for ax in (mx - n).max(-n)..=mx.div_euclid(2) {
                    let bx = mx - ax;
                    let (ha, hb) = (hx(ax), hx(bx));
                    let lo = (-ha).max(my - hb);
                    let mut hi = ha.min(my + hb);
                    if 2 * ax == mx {
                        hi = hi.min((my - 1).div_euclid(2));
                    }
                    if hi < lo {
                        continue;
                    }
                    let ra = (ax + n) as usize * side + (lo + n) as usize;
                    // b_y = m_y − a_y is stored at column N − b_y = N − m_y + a_y.
                    let rb = (bx + n) as usize * side + (n - my + lo) as usize;
                    let len = (hi - lo + 1) as usize;
                    acc += row_sum(
                        &self.s[ra..ra + len],
                        &self.g[ra..ra + len],
                        &self.s_rev[rb..rb + len],
                        &self.g_rev[rb..rb + len],
                        (ax * my - lo * mx) as f64,
                        mx as f64,
                    );
                }
                let nn = n as usize;
                for (u, v) in [
                    (mx, my),
                    (-mx, -my),
                    (-my, mx),
                    (my, -mx),
                    (my, mx),
                    (-my, -mx),
                    (mx, -my),
                    (-mx, my),
                ] {
                    pi[index(nn, u, v)] = acc;
                }
            }
        }
    }
}

/// Σ_i c_i⁴ (sa_i + sb_i)/(ga_i + gb_i) with c_i = c0 − i·dc, in four independent lanes so that
/// the loop vectorises (a single running sum would fix the order of the additions).
#[inline(always)]
fn row_sum_lanes(sa: &[f64], ga: &[f64], sb: &[f64], gb: &[f64], c0: f64, dc: f64) -> f64 {
    const W: usize = 4;
    let mut acc = [0.0f64; W];
    let mut c = [c0, c0 - dc, c0 - 2.0 * dc, c0 - 3.0 * dc];
    let step = W as f64 * dc;
    let quads = sa
        .chunks_exact(W)
        .zip(ga.chunks_exact(W))
        .zip(sb.chunks_exact(W).zip(gb.chunks_exact(W)));
    for ((sa, ga), (sb, gb)) in quads {
        let (sa, ga): (&[f64; W], &[f64; W]) = (sa.try_into().unwrap(), ga.try_into().unwrap());
        let (sb, gb): (&[f64; W], &[f64; W]) = (sb.try_into().unwrap(), gb.try_into().unwrap());
        for j in 0..W {
            let c2 = c[j] * c[j];
            acc[j] += c2 * c2 * (sa[j] + sb[j]) / (ga[j] + gb[j]);
            c[j] -= step;
        }
    }
    let done = sa.len() / W * W;
    let mut tail = 0.0;
    for (j, i) in (done..sa.len()).enumerate() {
        let c2 = c[j] * c[j];
        tail += c2 * c2 * (sa[i] + sb[i]) / (ga[i] + gb[i]);
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

/// [`row_sum_lanes`] in AVX2 registers, lane for lane the same arithmetic (no FMA), so both
/// paths give the same bits.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn row_sum_avx2(sa: &[f64], ga: &[f64], sb: &[f64], gb: &[f64], c0: f64, dc: f64) -> f64 {
    use std::arch::x86_64::*;
    let len = sa.len();
    assert!(ga.len() == len && sb.len() == len && gb.len() == len);
    let mut acc = _mm256_setzero_pd();
    let mut c = _mm256_setr_pd(c0, c0 - dc, c0 - 2.0 * dc, c0 - 3.0 * dc);
    let step = _mm256_set1_pd(4.0 * dc);
    let mut i = 0;
    while i + 4 <= len {
        // SAFETY: i + 4 ≤ len for all four slices (asserted above).
        let (s, g) = unsafe {
            (
                _mm256_add_pd(
                    _mm256_loadu_pd(sa.as_ptr().add(i)),
                    _mm256_loadu_pd(sb.as_ptr().add(i)),
                ),
                _mm256_add_pd(
                    _mm256_loadu_pd(ga.as_ptr().add(i)),
                    _mm256_loadu_pd(gb.as_ptr().add(i)),
                ),
            )
        };
        let c2 = _mm256_mul_pd(c, c);
        let c4 = _mm256_mul_pd(c2, c2);
        acc = _mm256_add_pd(acc, _mm256_div_pd(_mm256_mul_pd(c4, s), g));
        c = _mm256_sub_pd(c, step);
        i += 4;
    }
    let mut lanes = [0.0f64; 4];
    let mut cl = [0.0f64; 4];
    // SAFETY: both arrays hold four doubles.
    unsafe {
        _mm256_storeu_pd(lanes.as_mut_ptr(), acc);
        _mm256_storeu_pd(cl.as_mut_ptr(), c);
    }
    let mut tail = 0.0;
    for (j, k) in (i..len).enumerate() {
        let c2 = cl[j] * cl[j];
        tail += c2 * c2 * (sa[k] + sb[k]) / (ga[k] + gb[k]);
    }
    (lanes[0] + lanes[1]) + (lanes[2] + lanes[3]) + tail
}

/// [`row_sum_lanes`], compiled for AVX2 when the processor has it (4 doubles a division
/// instead of 2; the build targets baseline x86-64), no FMA so both paths round alike.
fn row_sum(sa: &[f64], ga: &[f64], sb: &[f64], gb: &[f64], c0: f64, dc: f64) -> f64 {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the feature was detected at run time.
            return unsafe { row_sum_avx2(sa, ga, sb, gb, c0, dc) };
        }
    }
    row_sum_lanes(sa, ga, sb, gb, c0, dc)
}
