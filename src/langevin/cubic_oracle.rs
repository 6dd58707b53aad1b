//! The direct sums of the cubic term and of the quartic energy, O(K³) for K modes: the
//! oracles the pseudo-spectral [`super::Cubic`] is tested against.

use crate::modes::{cross, ModeSet};
use rustfft::num_complex::Complex;

type C = Complex<f64>;

/// The direct triple sum of the cubic term (O(K³) for K modes): the oracle for [`super::Cubic`].
/// `xi(kx, ky)` gives ξ at any mode (both halves).
pub fn triple_sum(modes: &ModeSet, xi: &dyn Fn(i64, i64) -> C) -> Vec<((i64, i64), C)> {
    let all = modes.modes();
    let mut out = Vec::with_capacity(all.len());
    for &n in &all {
        let mut s = C::new(0.0, 0.0);
        for &l1 in &all {
            if l1 == n {
                continue;
            }
            let d = ((n.0 - l1.0).pow(2) + (n.1 - l1.1).pow(2)) as f64;
            let c1 = (cross(n, l1) as f64).powi(2) / (d * d);
            let x1 = xi(l1.0, l1.1);
            for &l2 in &all {
                let l3 = (n.0 - l1.0 - l2.0, n.1 - l1.1 - l2.1);
                if !modes.contains(l3.0, l3.1) {
                    continue;
                }
                let c23 = (cross(l2, l3) as f64).powi(2);
                s += x1 * xi(l2.0, l2.1) * xi(l3.0, l3.1) * (c1 * c23);
            }
        }
        out.push((n, s * 0.5));
    }
    out
}

/// The direct quadruple sum of the quartic energy (O(K³) for K modes): the oracle for
/// [`super::Cubic::eval_with_energy`], written without P:
/// E₄ = ⅛ Σ_{a,b,c; d = −a−b−c in the set; a + b ≠ 0} |a×b|²|c×d|² ξ_a ξ_b ξ_c ξ_d / |a + b|⁴.
/// `xi(kx, ky)` gives ξ at any mode (both halves).
pub fn quartic_sum(modes: &ModeSet, xi: &dyn Fn(i64, i64) -> C) -> f64 {
    let all = modes.modes();
    let mut s = C::new(0.0, 0.0);
    for &a in &all {
        let xa = xi(a.0, a.1);
        for &b in &all {
            let m = (a.0 + b.0, a.1 + b.1);
            if m == (0, 0) {
                continue;
            }
            let m2 = (m.0 * m.0 + m.1 * m.1) as f64;
            let ab = (cross(a, b) as f64).powi(2) / (m2 * m2);
            let xab = xa * xi(b.0, b.1) * ab;
            for &c in &all {
                let d = (-m.0 - c.0, -m.1 - c.1);
                if !modes.contains(d.0, d.1) {
                    continue;
                }
                s += xab * xi(c.0, c.1) * xi(d.0, d.1) * (cross(c, d) as f64).powi(2);
            }
        }
    }
    s.re / 8.0
}
