//! What the dynamics figures and the rate-or-shape verdict read from a run's correlations
//! ([`super::dynamics::Correlations`]): decay panels, rate panels, and the bulk and outer
//! bands' mean rates over Γ_n. Split from `dynamics.rs`, which computes the correlations;
//! its public names are re-exported there.

use super::dynamics::{Correlations, ModeCorrelation};
use serde::Serialize;

/// The decay of C_n(t)/S_n against Γ_n t for chosen modes of one run: what the figure "C_n(t)
/// against the SCE's e^{−Γ_n t}" draws.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DecayPanel {
    /// Coupling.
    pub g: f64,
    /// Per mode: (|n|, points (Γ_n t, C/S) with C > 0).
    pub curves: Vec<(f64, Vec<(f64, f64)>)>,
}

/// The modes on the 0° ray with |n| in `wanted`, scaled by their own SCE Γ_n: t → Γ_n t and
/// C → C/C(0), up to Γ_n t = `x_max`.
pub fn decay_panel(g: f64, c: &Correlations, wanted: &[f64], x_max: f64) -> DecayPanel {
    let curves = c
        .modes
        .iter()
        .filter(|m| m.angle.abs() < 1e-9 && wanted.iter().any(|w| (w - m.abs_n).abs() < 1e-9))
        .map(|m| {
            let pts = c
                .lags
                .iter()
                .zip(&m.c)
                .map(|(t, v)| (t * m.gamma_sce, v / m.c[0]))
                .filter(|&(x, y)| x <= x_max && y > 0.0)
                .collect();
            (m.abs_n, pts)
        })
        .collect();
    DecayPanel { g, curves }
}

/// The three measured rates over Γ_n against |n| for one run, each point (|n|, ratio, error),
/// one per distinct mode (a mode on two rays counts once).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RatePanel {
    /// Coupling.
    pub g: f64,
    /// gamma_half/Γ_n.
    pub half: Vec<(f64, f64, f64)>,
    /// gamma_initial/Γ_n.
    pub initial: Vec<(f64, f64, f64)>,
    /// 1/(tau Γ_n).
    pub inv_tau: Vec<(f64, f64, f64)>,
    /// gamma_half over the screened closure's Γ_n (empty without it).
    pub half_screened: Vec<(f64, f64, f64)>,
}

/// Distinct modes of the rays, in order of |n|.
fn distinct(c: &Correlations) -> Vec<&ModeCorrelation> {
    let mut seen = std::collections::HashSet::new();
    let mut v: Vec<&ModeCorrelation> = c.modes.iter().filter(|m| seen.insert(m.n)).collect();
    v.sort_by(|a, b| a.abs_n.total_cmp(&b.abs_n));
    v
}

/// The rate ratios of every distinct ray mode of one run.
pub fn rate_panel(g: f64, c: &Correlations) -> RatePanel {
    let mut p = RatePanel {
        g,
        half: vec![],
        initial: vec![],
        inv_tau: vec![],
        half_screened: vec![],
    };
    for m in distinct(c) {
        let gs = m.gamma_sce;
        if let (Some(h), Some(gsc)) = (m.gamma_half, m.gamma_screened) {
            p.half_screened
                .push((m.abs_n, h / gsc, m.gamma_half_err.unwrap_or(0.0) / gsc));
        }
        p.initial.push((
            m.abs_n,
            m.gamma_initial / gs,
            m.gamma_initial_err.unwrap_or(0.0) / gs,
        ));
        if let Some(h) = m.gamma_half {
            p.half
                .push((m.abs_n, h / gs, m.gamma_half_err.unwrap_or(0.0) / gs));
        }
        if let Some(t) = m.tau {
            // d(1/τ) = dτ/τ²
            p.inv_tau.push((
                m.abs_n,
                1.0 / (t * gs),
                m.tau_err.unwrap_or(0.0) / (t * t * gs),
            ));
        }
    }
    p
}

/// A weighted mean with its standard error.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Mean {
    /// Inverse-variance-weighted mean.
    pub mean: f64,
    /// Its standard error.
    pub err: f64,
    /// Points averaged.
    pub count: usize,
}

/// Inverse-variance mean of (value, error) pairs with error > 0; `None` if there are none.
fn weighted(points: impl Iterator<Item = (f64, f64)>) -> Option<Mean> {
    let (mut sw, mut swx, mut count) = (0.0, 0.0, 0usize);
    for (x, e) in points {
        if e > 0.0 && x.is_finite() {
            sw += 1.0 / (e * e);
            swx += x / (e * e);
            count += 1;
        }
    }
    (count > 0).then(|| Mean {
        mean: swx / sw,
        err: sw.sqrt().recip(),
        count,
    })
}

/// Rate against shape over a range of |n|: the weighted means of the three rates over Γ_n and
/// of nonexp over the distinct ray modes in the range, and the largest |nonexp| with its mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RateShape {
    /// Lower end of |n| (inclusive).
    pub n_lo: f64,
    /// Upper end of |n| (exclusive).
    pub n_hi: f64,
    /// gamma_initial/Γ_n.
    pub initial_over_sce: Option<Mean>,
    /// gamma_half/Γ_n.
    pub half_over_sce: Option<Mean>,
    /// gamma_half over the screened closure's Γ_n (`None` without it).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub half_over_screened: Option<Mean>,
    /// 1/(tau Γ_n).
    pub inv_tau_over_sce: Option<Mean>,
    /// nonexp.
    pub nonexp: Option<Mean>,
    /// (|n|, nonexp, error) of the mode with the largest |nonexp|.
    pub nonexp_extreme: Option<(f64, f64, f64)>,
}

/// Rate against shape for one run, in two ranges of |n|: the bulk, 2 ≤ |n| < n_max/2, and the
/// outer modes, |n| ≥ n_max/2 (the square's corners among them), where the decay's shape departs
/// most and the step's bias is largest.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RateOrShape {
    /// Coupling.
    pub g: f64,
    /// 2 ≤ |n| < n_max/2.
    pub bulk: RateShape,
    /// |n| ≥ n_max/2.
    pub outer: RateShape,
}

/// [`RateShape`] of the distinct ray modes with n_lo ≤ |n| < n_hi.
fn rate_shape(c: &Correlations, n_lo: f64, n_hi: f64) -> RateShape {
    let modes: Vec<&ModeCorrelation> = distinct(c)
        .into_iter()
        .filter(|m| m.abs_n >= n_lo && m.abs_n < n_hi)
        .collect();
    let ratio = |v: Option<f64>, e: Option<f64>, gs: f64| v.zip(e).map(|(v, e)| (v / gs, e / gs));
    RateShape {
        n_lo,
        n_hi,
        initial_over_sce: weighted(
            modes
                .iter()
                .filter_map(|m| ratio(Some(m.gamma_initial), m.gamma_initial_err, m.gamma_sce)),
        ),
        half_over_sce: weighted(
            modes
                .iter()
                .filter_map(|m| ratio(m.gamma_half, m.gamma_half_err, m.gamma_sce)),
        ),
        half_over_screened: weighted(modes.iter().filter_map(|m| {
            m.gamma_screened
                .and_then(|gs| ratio(m.gamma_half, m.gamma_half_err, gs))
        })),
        inv_tau_over_sce: weighted(modes.iter().filter_map(|m| {
            m.tau
                .zip(m.tau_err)
                .map(|(t, e)| (1.0 / (t * m.gamma_sce), e / (t * t * m.gamma_sce)))
        })),
        nonexp: weighted(modes.iter().filter_map(|m| m.nonexp.zip(m.nonexp_err))),
        nonexp_extreme: modes
            .iter()
            .filter_map(|m| m.nonexp.zip(m.nonexp_err).map(|(v, e)| (m.abs_n, v, e)))
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs())),
    }
}

/// [`RateOrShape`] of one run's correlations on a mode set with largest |n| = `n_max`.
pub fn rate_or_shape(g: f64, c: &Correlations, n_max: f64) -> RateOrShape {
    RateOrShape {
        g,
        bulk: rate_shape(c, 2.0, n_max / 2.0),
        outer: rate_shape(c, n_max / 2.0, n_max + 1.0),
    }
}

/// What the dynamics figures and the rate-or-shape verdict read, for several runs of one mode
/// set (largest |n| `n_max`): a decay panel for each run whose g is in `decay_g` (modes |n| in
/// `decay_n` on the 0° ray), a rate panel and a [`RateOrShape`] for every run.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DynamicsFigures {
    /// C_n(t)/S_n against Γ_n t.
    pub decays: Vec<DecayPanel>,
    /// The measured rates over Γ_n.
    pub rates: Vec<RatePanel>,
    /// Rate or shape, per run.
    pub rate_or_shape: Vec<RateOrShape>,
}

/// [`DynamicsFigures`] of `(g, correlations)` pairs; `decay_g = None` draws every run's decay.
pub fn figures(
    runs: &[(f64, &Correlations)],
    n_max: f64,
    decay_g: Option<&[f64]>,
    decay_n: &[f64],
) -> DynamicsFigures {
    let mut f = DynamicsFigures {
        decays: vec![],
        rates: vec![],
        rate_or_shape: vec![],
    };
    for &(g, c) in runs {
        if decay_g.is_none_or(|gs| gs.iter().any(|x| (x - g).abs() < 1e-12)) {
            f.decays.push(decay_panel(g, c, decay_n, 6.0));
        }
        f.rates.push(rate_panel(g, c));
        f.rate_or_shape.push(rate_or_shape(g, c, n_max));
    }
    f
}
