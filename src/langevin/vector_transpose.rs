//! The square transposes of the wide register types ([`super::Avx32`], [`super::Avx512x32`]
//! and their f64 peers), by shuffles within registers: the cubic term turns its column blocks
//! into row values with them. Moves only, so they give the bits of
//! [`super::transpose_in_memory`], which the narrow builds use.

use super::{Avx32, Avx512x32, Avx512x64, Avx64};
use std::arch::x86_64::*;

/// 16 × 16 f32 by AVX-512 shuffles: pairs of lanes, then quads, then 128-bit quarters
/// twice.
#[inline(always)]
pub(super) unsafe fn transpose_512x32(rows: &mut [Avx512x32]) {
    assert_eq!(rows.len(), 16, "16 rows of 16 lanes");
    // (No closures here: they would not inherit the build's instruction set.)
    let mut r = [_mm512_setzero_ps(); 16];
    for (v, row) in r.iter_mut().zip(rows.iter()) {
        *v = row.0[0];
    }
    let mut t = r;
    for (i, v) in t.iter_mut().enumerate() {
        let (a, b) = (r[i & !1], r[i | 1]);
        *v = if i % 2 == 0 {
            _mm512_unpacklo_ps(a, b)
        } else {
            _mm512_unpackhi_ps(a, b)
        };
    }
    // u[4g + 2h + k] = unpack{lo,hi: k}_pd(t[4g + h], t[4g + h + 2]).
    let mut u = r;
    for (i, v) in u.iter_mut().enumerate() {
        let (g, h, k) = (i / 4, (i / 2) % 2, i % 2);
        let (a, b) = (
            _mm512_castps_pd(t[4 * g + h]),
            _mm512_castps_pd(t[4 * g + h + 2]),
        );
        *v = _mm512_castpd_ps(if k == 0 {
            _mm512_unpacklo_pd(a, b)
        } else {
            _mm512_unpackhi_pd(a, b)
        });
    }
    // v[8g + 4k + j] = shuffle_f32x4(u[8g + j], u[8g + j + 4], k ? 0xdd : 0x88).
    let mut v = r;
    for (i, x) in v.iter_mut().enumerate() {
        let (g, k, j) = (i / 8, (i / 4) % 2, i % 4);
        let (a, b) = (u[8 * g + j], u[8 * g + j + 4]);
        *x = if k == 0 {
            _mm512_shuffle_f32x4::<0x88>(a, b)
        } else {
            _mm512_shuffle_f32x4::<0xdd>(a, b)
        };
    }
    // w[8k + j] = shuffle_f32x4(v[j], v[j + 8], k ? 0xdd : 0x88).
    for (i, row) in rows.iter_mut().enumerate() {
        let (k, j) = (i / 8, i % 8);
        let (a, b) = (v[j], v[j + 8]);
        row.0[0] = if k == 0 {
            _mm512_shuffle_f32x4::<0x88>(a, b)
        } else {
            _mm512_shuffle_f32x4::<0xdd>(a, b)
        };
    }
}

/// 8 × 8 f64 by AVX-512 shuffles: pairs of lanes, then 128-bit quarters twice.
#[inline(always)]
pub(super) unsafe fn transpose_512x64(rows: &mut [Avx512x64]) {
    assert_eq!(rows.len(), 8, "8 rows of 8 lanes");
    let mut r = [_mm512_setzero_pd(); 8];
    for (v, row) in r.iter_mut().zip(rows.iter()) {
        *v = row.0[0];
    }
    let mut t = r;
    for (i, v) in t.iter_mut().enumerate() {
        let (a, b) = (r[i & !1], r[i | 1]);
        *v = if i % 2 == 0 {
            _mm512_unpacklo_pd(a, b)
        } else {
            _mm512_unpackhi_pd(a, b)
        };
    }
    // u[4g + 2k + h] = shuffle_f64x2(t[4g + h], t[4g + h + 2], k ? 0xdd : 0x88).
    let mut u = r;
    for (i, v) in u.iter_mut().enumerate() {
        let (g, k, h) = (i / 4, (i / 2) % 2, i % 2);
        let (a, b) = (t[4 * g + h], t[4 * g + h + 2]);
        *v = if k == 0 {
            _mm512_shuffle_f64x2::<0x88>(a, b)
        } else {
            _mm512_shuffle_f64x2::<0xdd>(a, b)
        };
    }
    for (i, row) in rows.iter_mut().enumerate() {
        let (k, j) = (i / 4, i % 4);
        let (a, b) = (u[j], u[j + 4]);
        row.0[0] = if k == 0 {
            _mm512_shuffle_f64x2::<0x88>(a, b)
        } else {
            _mm512_shuffle_f64x2::<0xdd>(a, b)
        };
    }
}

/// 8 × 8 f32 within AVX registers `r` (rows), in place.
#[inline(always)]
unsafe fn t8x8_ps(r: &mut [__m256; 8]) {
    let mut t = *r;
    for (i, v) in t.iter_mut().enumerate() {
        let (a, b) = (r[i & !1], r[i | 1]);
        *v = if i % 2 == 0 {
            _mm256_unpacklo_ps(a, b)
        } else {
            _mm256_unpackhi_ps(a, b)
        };
    }
    // s[4g + 2h + k] = shuffle_ps(t[4g + h], t[4g + h + 2], k ? 0xee : 0x44).
    let mut s = t;
    for (i, v) in s.iter_mut().enumerate() {
        let (g, h, k) = (i / 4, (i / 2) % 2, i % 2);
        let (a, b) = (t[4 * g + h], t[4 * g + h + 2]);
        *v = if k == 0 {
            _mm256_shuffle_ps::<0x44>(a, b)
        } else {
            _mm256_shuffle_ps::<0xee>(a, b)
        };
    }
    for (i, row) in r.iter_mut().enumerate() {
        let (k, j) = (i / 4, i % 4);
        *row = if k == 0 {
            _mm256_permute2f128_ps::<0x20>(s[j], s[j + 4])
        } else {
            _mm256_permute2f128_ps::<0x31>(s[j], s[j + 4])
        };
    }
}

/// 4 × 4 f64 within AVX registers `r` (rows), in place.
#[inline(always)]
unsafe fn t4x4_pd(r: &mut [__m256d; 4]) {
    let mut t = *r;
    for (i, v) in t.iter_mut().enumerate() {
        let (a, b) = (r[i & !1], r[i | 1]);
        *v = if i % 2 == 0 {
            _mm256_unpacklo_pd(a, b)
        } else {
            _mm256_unpackhi_pd(a, b)
        };
    }
    for (i, row) in r.iter_mut().enumerate() {
        let (k, j) = (i / 2, i % 2);
        *row = if k == 0 {
            _mm256_permute2f128_pd::<0x20>(t[j], t[j + 2])
        } else {
            _mm256_permute2f128_pd::<0x31>(t[j], t[j + 2])
        };
    }
}

/// 16 × 16 f32 in two AVX registers a row: four 8 × 8 tiles, the off-diagonal two swapped.
#[inline(always)]
pub(super) unsafe fn transpose_avx32(rows: &mut [Avx32]) {
    assert_eq!(rows.len(), 16, "16 rows of 16 lanes");
    let mut q = [[_mm256_setzero_ps(); 8]; 4];
    for (t, tile) in q.iter_mut().enumerate() {
        for (i, v) in tile.iter_mut().enumerate() {
            *v = rows[8 * (t / 2) + i].0[t % 2];
        }
    }
    for tile in &mut q {
        t8x8_ps(tile);
    }
    // Tile (row block R, column block C) = q[2R + C] goes to (C, R).
    for (i, row) in rows.iter_mut().enumerate() {
        let (rb, j) = (i / 8, i % 8);
        row.0 = [q[rb][j], q[2 + rb][j]];
    }
}

/// 8 × 8 f64 in two AVX registers a row: four 4 × 4 tiles, the off-diagonal two swapped.
#[inline(always)]
pub(super) unsafe fn transpose_avx64(rows: &mut [Avx64]) {
    assert_eq!(rows.len(), 8, "8 rows of 8 lanes");
    let mut q = [[_mm256_setzero_pd(); 4]; 4];
    for (t, tile) in q.iter_mut().enumerate() {
        for (i, v) in tile.iter_mut().enumerate() {
            *v = rows[4 * (t / 2) + i].0[t % 2];
        }
    }
    for tile in &mut q {
        t4x4_pd(tile);
    }
    for (i, row) in rows.iter_mut().enumerate() {
        let (rb, j) = (i / 4, i % 4);
        row.0 = [q[rb][j], q[2 + rb][j]];
    }
}
