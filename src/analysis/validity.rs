//! How far a simulation's S_n is from the first-order SCE's |n|²/(2Γ_n), by bands of |n|:
//! the excess S/S_SCE − 1 (inverse-variance mean over the distinct symmetry orbits of a band,
//! standard errors between runs) and the band's mean nonlinear fraction φ = 1 − g|n|⁴/Γ_n,
//! the variable on which the 0-D analogue ([`crate::zero_d`]) is set beside it.

use crate::langevin::{orbit, Moments};
use crate::modes::ModeSet;
use serde::Serialize;

/// One band of |n|.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Band {
    /// Lower edge (inclusive).
    pub n_lo: f64,
    /// Upper edge (exclusive; the last band includes n_max).
    pub n_hi: f64,
    /// S/S_SCE − 1, inverse-variance mean over the band's orbits.
    pub excess: f64,
    /// Its standard error.
    pub excess_err: f64,
    /// Mean of 1 − g|n|⁴/Γ_n over the band's orbits.
    pub phi: f64,
    /// Distinct orbits in the band.
    pub orbits: usize,
}

/// The bands of docs/benchmarks.md (6, 10, 15, 20, 25 and n_max at N = 20) scaled to N, below
/// them 1–2, 2–3 and 3 to the first scaled edge where that edge lies above 3.
pub fn band_edges(n: usize, n_max: f64) -> Vec<f64> {
    let mut edges = vec![1.0, 2.0, 3.0];
    for e in [6.0, 10.0, 15.0, 20.0, 25.0] {
        let x = e * n as f64 / 20.0;
        if x > 3.0 + 1e-9 && x < n_max - 1e-9 {
            edges.push(x);
        }
    }
    edges.push(n_max + 1e-9);
    edges.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    edges
}

/// Inverse-variance mean of (value, error) pairs with error > 0, and its standard error.
fn weighted(points: &[(f64, f64)]) -> Option<(f64, f64)> {
    let (mut sw, mut swx) = (0.0, 0.0);
    for &(x, e) in points {
        if e > 0.0 && x.is_finite() {
            sw += 1.0 / (e * e);
            swx += x / (e * e);
        }
    }
    (sw > 0.0).then(|| (swx / sw, sw.sqrt().recip()))
}

/// The bands of one simulation and the excess over every orbit with |n| ≥ 2: `m` its
/// moments, `sce` the lattice SCE Γ of its mode set (on [`ModeSet::index`]).
pub fn bands(m: &Moments, sce: &[f64], ms: &ModeSet, g: f64) -> (Vec<Band>, Option<(f64, f64)>) {
    // One representative per orbit: (|n|, excess, error, φ).
    let reps: Vec<(f64, f64, f64, f64)> = m
        .modes
        .iter()
        .enumerate()
        .filter(|&(_, &(x, y))| orbit(x, y)[0] == (x, y))
        .map(|(j, &(x, y))| {
            let n2 = (x * x + y * y) as f64;
            let gamma = sce[ms.index(x, y)];
            let s_sce = n2 / (2.0 * gamma);
            (
                n2.sqrt(),
                m.s[j] / s_sce - 1.0,
                m.s_err[j] / s_sce,
                1.0 - g * n2 * n2 / gamma,
            )
        })
        .collect();
    let edges = band_edges(ms.n, ms.n_max());
    let mut out = Vec::new();
    for w in edges.windows(2) {
        let inside: Vec<&(f64, f64, f64, f64)> = reps
            .iter()
            .filter(|r| r.0 >= w[0] - 1e-9 && r.0 < w[1])
            .collect();
        if inside.is_empty() {
            continue;
        }
        let pts: Vec<(f64, f64)> = inside.iter().map(|r| (r.1, r.2)).collect();
        let Some((excess, excess_err)) = weighted(&pts) else {
            continue;
        };
        out.push(Band {
            n_lo: w[0],
            n_hi: w[1].min(ms.n_max()),
            excess,
            excess_err,
            phi: inside.iter().map(|r| r.3).sum::<f64>() / inside.len() as f64,
            orbits: inside.len(),
        });
    }
    let all: Vec<(f64, f64)> = reps
        .iter()
        .filter(|r| r.0 >= 2.0)
        .map(|r| (r.1, r.2))
        .collect();
    (out, weighted(&all))
}

/// The sheet's bands against the 0-D curves at the same φ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VersusZeroD {
    /// Bands compared (|n| ≥ 3, φ > 0).
    pub bands: usize,
    /// Of these, how many lie above the complex 0-D curve by more than 2 standard errors.
    pub above_complex: usize,
    /// How many lie below it by more than 2 standard errors.
    pub below_complex: usize,
    /// Mean of excess − complex 0-D excess at the band's φ.
    pub mean_minus_complex: f64,
    /// Mean of excess − real 0-D excess at the band's φ.
    pub mean_minus_real: f64,
    /// Mean ratio excess / complex 0-D excess (bands where the latter exceeds 0.5 %).
    pub mean_ratio_complex: f64,
}

/// Every band with |n| ≥ 3 of `bands` against [`crate::zero_d::at_phi`].
pub fn versus_zero_d<'a>(bands: impl Iterator<Item = &'a Band>) -> Option<VersusZeroD> {
    use crate::zero_d::{at_phi, Field};
    let (mut k, mut above, mut below) = (0usize, 0usize, 0usize);
    let (mut dc, mut dr, mut ratio, mut nr) = (0.0, 0.0, 0.0, 0usize);
    for b in bands.filter(|b| b.n_lo >= 3.0 - 1e-9 && b.phi > 0.0) {
        let c = at_phi(Field::Complex, b.phi.min(1.0)).excess;
        let r = at_phi(Field::Real, b.phi.min(1.0)).excess;
        k += 1;
        dc += b.excess - c;
        dr += b.excess - r;
        if b.excess - c > 2.0 * b.excess_err {
            above += 1;
        } else if c - b.excess > 2.0 * b.excess_err {
            below += 1;
        }
        if c > 0.005 {
            ratio += b.excess / c;
            nr += 1;
        }
    }
    (k > 0).then(|| VersusZeroD {
        bands: k,
        above_complex: above,
        below_complex: below,
        mean_minus_complex: dc / k as f64,
        mean_minus_real: dr / k as f64,
        mean_ratio_complex: if nr > 0 { ratio / nr as f64 } else { f64::NAN },
    })
}
