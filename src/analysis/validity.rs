//! How far a simulation's S_n is from a closure's prediction (the first-order SCE's
//! w(n)/(2Γ_n) unless told otherwise), by bands of |n|: the excess S/S_pred − 1, the mean over
//! the band's independent modes, with its error from the scatter between runs
//! ([`super::jackknife`]; the statistic is linear in the run means, so the jackknife is the
//! between-run standard error), and the band's mean nonlinear fraction φ = 1 − g|n|⁴/Γ_n, the
//! variable on which the 0-D analogue ([`crate::zero_d`]) is set beside it.
//!
//! Not an inverse-variance mean over the band's orbits with the orbits taken as independent:
//! they are not (they share the run's slow modes), and weights from errors estimated on a few
//! runs favour the orbits that fluctuated low. Both make such band errors several times too small
//! (docs/guide/accuracy-and-speed.md, "Error bars that hold").

use super::jackknife::{jackknife_many, t_quantile, Estimate};
use crate::langevin::orbit;
use crate::langevin::stats::Units;
use crate::model::Model;
use crate::modes::ModeSet;
use serde::Serialize;

/// One band of |n|.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Band {
    /// Lower edge (inclusive).
    pub n_lo: f64,
    /// Upper edge (exclusive; the last band includes n_max).
    pub n_hi: f64,
    /// S/S_pred − 1, the mean over the band's independent modes.
    pub excess: f64,
    /// Its standard error between runs.
    pub excess_err: f64,
    /// Degrees of freedom of `excess_err` (runs − 1).
    pub dof: usize,
    /// Mean of 1 − g|n|⁴/Γ_n over the band's independent modes.
    pub phi: f64,
    /// Distinct symmetry orbits in the band.
    pub orbits: usize,
    /// S/S_screened − 1 against the screened closure (THEORY.md §9), the same mean and rule;
    /// `None` when no screened prediction was given ([`with_screened`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub excess_screened: Option<f64>,
    /// Its standard error between runs (dof as `dof`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub excess_screened_err: Option<f64>,
}

/// A closure's prediction for each independent mode of a run: S_pred and φ = 1 − g|n|⁴/Γ.
#[derive(Debug, Clone, PartialEq)]
pub struct Prediction {
    /// S_pred per mode.
    pub s: Vec<f64>,
    /// φ per mode.
    pub phi: Vec<f64>,
}

impl Prediction {
    /// From a Γ on the mode set's full index ([`ModeSet::index`]): S = w(n)/(2Γ_n).
    pub fn from_gamma(model: &Model, modes: &[(i64, i64)], gamma: &[f64]) -> Self {
        let ms = &model.modes;
        let (s, phi) = modes
            .iter()
            .map(|&(x, y)| {
                let n2 = (x * x + y * y) as f64;
                let gm = gamma[ms.index(x, y)];
                (model.noise.s_of_gamma(n2, gm), 1.0 - model.g * n2 * n2 / gm)
            })
            .unzip();
        Prediction { s, phi }
    }

    /// The linear model's exact S = w(n)/(2g|n|⁴), φ = 0.
    pub fn linear(model: &Model, modes: &[(i64, i64)]) -> Self {
        Prediction {
            s: modes.iter().map(|&(x, y)| model.linear_s(x, y)).collect(),
            phi: vec![0.0; modes.len()],
        }
    }
}

/// The bands of docs/benchmarks.md (6, 10, 15, 20, 25 and n_max at N = 20) scaled to N, below
/// them 1–2, 2–3 and 3 to the first scaled edge where that edge lies above 3.
pub fn band_edges(n: usize, n_max: f64) -> Vec<f64> {
    // The fixed edges only up to n_max: at N = 2 the band from 2 is the last one (on the disk
    // it holds |n| = 2 = n_max alone).
    let mut edges: Vec<f64> = [1.0, 2.0, 3.0]
        .into_iter()
        .filter(|&e| e <= n_max + 1e-9)
        .collect();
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

/// Which band of `edges` holds |n| = `r` (upper edges exclusive, the last one holds n_max).
fn band_of(edges: &[f64], r: f64) -> Option<usize> {
    edges.windows(2).position(|w| r >= w[0] - 1e-9 && r < w[1])
}

/// The bands of one simulation against `pred`, and the excess over every mode with |n| ≥ 2:
/// `u` its units ([`crate::langevin::stats::units`]), `pred` the prediction for `u.modes`.
pub fn bands(u: &Units, pred: &Prediction, ms: &ModeSet) -> (Vec<Band>, Option<Estimate>) {
    let edges = band_edges(ms.n, ms.n_max());
    let nb = edges.len() - 1;
    let radius: Vec<f64> = u
        .modes
        .iter()
        .map(|&(x, y)| ((x * x + y * y) as f64).sqrt())
        .collect();
    let member: Vec<Option<usize>> = radius.iter().map(|&r| band_of(&edges, r)).collect();
    // The statistic of a mean vector m (per mode): band means of m/S_pred − 1, then |n| ≥ 2.
    let stat = |m: &[f64]| -> Vec<Option<f64>> {
        let (mut sum, mut cnt) = (vec![0.0; nb + 1], vec![0usize; nb + 1]);
        for (j, &b) in member.iter().enumerate() {
            let e = m[j] / pred.s[j] - 1.0;
            if let Some(b) = b {
                sum[b] += e;
                cnt[b] += 1;
            }
            if radius[j] >= 2.0 - 1e-9 {
                sum[nb] += e;
                cnt[nb] += 1;
            }
        }
        sum.iter()
            .zip(&cnt)
            .map(|(s, &c)| (c > 0).then(|| s / c as f64))
            .collect()
    };
    let est = jackknife_many(&u.values, nb + 1, stat);
    let mut out = Vec::new();
    for (b, w) in edges.windows(2).enumerate() {
        let Some(e) = est[b] else { continue };
        let inside: Vec<usize> = (0..u.modes.len())
            .filter(|&j| member[j] == Some(b))
            .collect();
        let mut orbits: Vec<(i64, i64)> = inside
            .iter()
            .map(|&j| orbit(u.modes[j].0, u.modes[j].1)[0])
            .collect();
        orbits.sort_unstable();
        orbits.dedup();
        out.push(Band {
            n_lo: w[0],
            n_hi: w[1].min(ms.n_max()),
            excess: e.value,
            excess_err: e.err,
            dof: e.dof,
            phi: inside.iter().map(|&j| pred.phi[j]).sum::<f64>() / inside.len() as f64,
            orbits: orbits.len(),
            excess_screened: None,
            excess_screened_err: None,
        });
    }
    (out, est[nb])
}

/// Adds the excess against a second prediction (the screened closure's) to `bands` of the same
/// run ([`bands`] with `first`'s band edges): each band's `excess_screened(_err)`, by the same
/// rule; returns the excess over every mode with |n| ≥ 2. `bands`' φ stays the first order's,
/// the variable of the collapse figure.
pub fn with_screened(
    bands_first: &mut [Band],
    u: &Units,
    screened: &Prediction,
    ms: &ModeSet,
) -> Option<Estimate> {
    let (second, all) = bands(u, screened, ms);
    for b in bands_first.iter_mut() {
        if let Some(s) = second.iter().find(|s| (s.n_lo - b.n_lo).abs() < 1e-9) {
            b.excess_screened = Some(s.excess);
            b.excess_screened_err = Some(s.excess_err);
        }
    }
    all
}

/// The sheet's bands against the 0-D curves at the same φ.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VersusZeroD {
    /// Bands compared (|n| ≥ 3, φ > 0).
    pub bands: usize,
    /// Of these, how many lie above the complex 0-D curve by more than the two-sided 95 %
    /// Student-t quantile of their errors (t₀.₉₇₅ with the band's dof: 3.18 at dof 3).
    pub above_complex: usize,
    /// How many lie below it by as much.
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
        let t = t_quantile(0.95, b.dof);
        if b.excess - c > t * b.excess_err {
            above += 1;
        } else if c - b.excess > t * b.excess_err {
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
