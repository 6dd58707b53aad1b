//! Statistics of a finished ensemble: S_n with standard errors, averaged over symmetry orbits,
//! and the stationarity check.

use super::checkpoint::{Checkpoint, RunState};
use crate::error::Result;
use crate::modes::ModeSet;

/// Batches per run for the batch-means error bar when there is a single run.
pub(crate) const BATCHES: usize = 10;

/// S_n and its standard error on the independent half-modes.
#[derive(Debug, Clone, PartialEq)]
pub struct Moments {
    /// (kx, ky) of each independent mode.
    pub modes: Vec<(i64, i64)>,
    /// S_n: the mean of |ξ_m|² over the modes m of n's orbit under the square's symmetry group
    /// (rotations by 90° and reflections, which map both mode sets and the equation onto
    /// themselves, so the stationary S is constant on orbits). Up to 8 modes share one value,
    /// 4 independent ones since S_{−n} = S_n is the same variable.
    pub s: Vec<f64>,
    /// Its standard error (between runs, or between the 10 batches of a single run, of the
    /// orbit means: correlations within an orbit are accounted for).
    pub s_err: Vec<f64>,
    /// The mode's own mean |ξ_n|², not averaged over its orbit.
    pub s_mode: Vec<f64>,
    /// Its standard error.
    pub s_mode_err: Vec<f64>,
    /// Number of independent modes in each mode's orbit (2 or 4).
    pub orbit_size: Vec<usize>,
    /// Degrees of freedom of the errors: units − 1 ([`Units::dof`]).
    pub dof: usize,
}

/// The independent modes (k_y > 0, or k_y = 0 and k_x > 0) of the orbit of (x, y) under the
/// symmetry group of the square, each orbit member m represented by whichever of ±m is
/// independent.
pub fn orbit(x: i64, y: i64) -> Vec<(i64, i64)> {
    let canon = |(a, b): (i64, i64)| {
        if b > 0 || (b == 0 && a > 0) {
            (a, b)
        } else {
            (-a, -b)
        }
    };
    let mut o: Vec<(i64, i64)> = [
        (x, y),
        (-x, y),
        (x, -y),
        (-x, -y),
        (y, x),
        (-y, x),
        (y, -x),
        (-y, -x),
    ]
    .into_iter()
    .map(canon)
    .collect();
    o.sort_unstable();
    o.dedup();
    o
}

/// For each independent mode, the positions (in `modes`) of its orbit's members.
pub(crate) fn orbit_positions(modes: &[(i64, i64)]) -> Vec<Vec<usize>> {
    let position: std::collections::HashMap<(i64, i64), usize> =
        modes.iter().enumerate().map(|(j, &m)| (m, j)).collect();
    modes
        .iter()
        .map(|&(x, y)| orbit(x, y).iter().map(|m| position[m]).collect())
        .collect()
}

/// Positions (among `modes`, the independent modes in the simulator's order) of every member
/// of the orbits of the paper's ray modes, increasing: the modes whose C_n(t) the correlator
/// records. The analysis reads correlations on the rays only (orbit-averaged,
/// [`crate::analysis::dynamics`]), so correlating the other modes was most of the correlator's
/// cost for nothing: the ray orbits are 232 of the 840 independent modes at N = 20, 84 of 144 at
/// N = 8 (measured from a checkpoint).
pub fn correlated_positions(ms: &ModeSet, modes: &[(i64, i64)]) -> Vec<usize> {
    let position: std::collections::HashMap<(i64, i64), usize> =
        modes.iter().enumerate().map(|(j, &m)| (m, j)).collect();
    let mut out: Vec<usize> = crate::lattice::PAPER_ANGLES
        .iter()
        .flat_map(|&deg| ms.ray(deg))
        .flat_map(|(x, y)| orbit(x, y))
        .filter_map(|m| position.get(&m).copied())
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}

/// The independent modes of a configuration's mode set, in the simulator's order.
pub(crate) fn independent_modes(ck: &Checkpoint) -> Result<Vec<(i64, i64)>> {
    Ok(independent_of(&ModeSet::new(ck.config.modes, ck.config.n)?))
}

/// The independent modes (k_y > 0, or k_y = 0 and k_x > 0) of `ms` in the simulator's order
/// (that of [`super::cubic::Cubic`]'s half spectrum: k_x outer, k_y inner), without building the transforms.
pub fn independent_of(ms: &ModeSet) -> Vec<(i64, i64)> {
    let n = ms.n as i64;
    let mut out = Vec::new();
    for kx in -n..=n {
        for ky in 0..=n {
            if ms.contains(kx, ky) && (ky > 0 || kx > 0) {
                out.push((kx, ky));
            }
        }
    }
    out
}

/// What the independent units of an ensemble are.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum UnitKind {
    /// Independent runs (two or more).
    Runs,
    /// The 10 consecutive batches of a single run: independent only when a batch is
    /// much longer than the slowest mode's correlation time.
    Batches,
}

/// The independent units of a finished ensemble: for every run (or every batch of a single
/// run) the mean |ξ_j|² of each independent mode j. Every error bar is the scatter of its
/// statistic between these ([`crate::analysis::jackknife`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Units {
    /// (kx, ky) of each independent mode.
    pub modes: Vec<(i64, i64)>,
    /// `values[unit][mode]`.
    pub values: Vec<Vec<f64>>,
    /// Runs or batches.
    pub kind: UnitKind,
}

impl Units {
    /// Degrees of freedom of an error between the units: units − 1.
    pub fn dof(&self) -> usize {
        self.values.len().saturating_sub(1)
    }

    /// The units with each mode's value replaced by its orbit's mean (the stationary S is
    /// constant on orbits of the square's symmetry group).
    pub fn orbit_averaged(&self) -> Vec<Vec<f64>> {
        let orbits = orbit_positions(&self.modes);
        self.values.iter().map(|v| orbit_mean(&orbits, v)).collect()
    }
}

/// The units of a finished checkpoint: one per run, or the batches of a single run.
///
/// # Errors
/// An invalid mode set in the checkpoint's configuration.
pub fn units(ck: &Checkpoint) -> Result<Units> {
    let modes = independent_modes(ck)?;
    let k = modes.len();
    let mut values: Vec<Vec<f64>> = Vec::new();
    for r in &ck.runs {
        if ck.runs.len() == 1 {
            values.extend((0..BATCHES).filter(|&b| r.counts[b] > 0).map(|b| {
                r.sums[b]
                    .iter()
                    .map(|&x| f64::from_bits(x) / r.counts[b] as f64)
                    .collect::<Vec<f64>>()
            }));
        } else {
            let total: u64 = r.counts.iter().sum();
            let mut m = vec![0.0; k];
            for batch in &r.sums {
                for (mj, &x) in m.iter_mut().zip(batch) {
                    *mj += f64::from_bits(x);
                }
            }
            values.push(m.iter().map(|x| x / total.max(1) as f64).collect());
        }
    }
    let kind = if ck.runs.len() == 1 {
        UnitKind::Batches
    } else {
        UnitKind::Runs
    };
    Ok(Units {
        modes,
        values,
        kind,
    })
}

/// Mean and standard error of S_n from a finished checkpoint ([`units`], then
/// [`moments_of`]).
///
/// # Errors
/// An invalid mode set in the checkpoint's configuration.
pub fn moments(ck: &Checkpoint) -> Result<Moments> {
    Ok(moments_of(&units(ck)?))
}

/// Mean and standard error between the units of S_n, orbit-averaged and per mode.
pub fn moments_of(u: &Units) -> Moments {
    let k = u.modes.len();
    let orbits = orbit_positions(&u.modes);
    let symmetric = u.orbit_averaged();
    let (s_mode, s_mode_err) = mean_and_error(&u.values, k);
    let (s, s_err) = mean_and_error(&symmetric, k);
    Moments {
        modes: u.modes.clone(),
        s,
        s_err,
        s_mode,
        s_mode_err,
        orbit_size: orbits.iter().map(Vec::len).collect(),
        dof: u.dof(),
    }
}

/// Each mode's value replaced by the mean over its orbit.
pub(crate) fn orbit_mean(orbits: &[Vec<usize>], v: &[f64]) -> Vec<f64> {
    orbits
        .iter()
        .map(|o| o.iter().map(|&i| v[i]).sum::<f64>() / o.len() as f64)
        .collect()
}

/// Per-coordinate mean of the samples and its standard error.
pub(crate) fn mean_and_error(samples: &[Vec<f64>], k: usize) -> (Vec<f64>, Vec<f64>) {
    let c = samples.len() as f64;
    (0..k)
        .map(|j| {
            let mean = samples.iter().map(|v| v[j]).sum::<f64>() / c;
            let var =
                samples.iter().map(|v| (v[j] - mean).powi(2)).sum::<f64>() / (c - 1.0).max(1.0);
            (mean, (var / c).sqrt())
        })
        .unzip()
}

/// Stationarity check (THEORY.md §1): the mode-averaged relative drift
/// D_k = mean_n(S_n(first half)/S_n(second half)) − 1 of each run k, and mean(D)/(sd(D)/√R): one
/// t-statistic with R − 1 degrees of freedom. `None` with one run.
pub fn stationarity(ck: &Checkpoint) -> Option<f64> {
    let runs = ck.runs.len();
    if runs < 2 {
        return None;
    }
    let k = ck.runs[0].xi.len();
    let half = |r: &RunState, bs: std::ops::Range<usize>| -> Vec<f64> {
        let c: u64 = bs.clone().map(|b| r.counts[b]).sum();
        (0..k)
            .map(|j| {
                bs.clone()
                    .map(|b| f64::from_bits(r.sums[b][j]))
                    .sum::<f64>()
                    / c.max(1) as f64
            })
            .collect()
    };
    let d: Vec<f64> = ck
        .runs
        .iter()
        .map(|r| {
            let (a, b) = (half(r, 0..BATCHES / 2), half(r, BATCHES / 2..BATCHES));
            a.iter().zip(&b).map(|(x, y)| x / y - 1.0).sum::<f64>() / k as f64
        })
        .collect();
    let m = d.iter().sum::<f64>() / runs as f64;
    let var = d.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (runs as f64 - 1.0);
    let se = (var / runs as f64).sqrt();
    (se > 0.0).then(|| (m / se).abs())
}
