//! The thermal sheet's regimes (white noise, THEORY.md §10, docs/theory.md "The continuum with
//! white noise"): the local roughness exponent ζ = (z − 2)/2, z = −d ln S/d ln|n|, of the first-order
//! SCE along the 0° ray of the white lattice beside the white continuum, for several g, and the
//! universal crossover curve ζ(g|n|) between the nonlinear regime (ζ = 1/2 at first order) and
//! the linear one (ζ = 1), against the companion paper's criteria (Steinbock & Katzav,
//! arXiv:2304.03603: linear for g ≫ 1, nonlinear for g ≪ 2/n_max); the closures (first order and
//! the screened one, the lattice SCSA) against the exact S_n of a `sample` run band by band
//! ([`ClosureCheck`]), and the local exponent η(|n|) of a lattice solution ([`local_eta`]).

use super::jackknife::jackknife_many;
use super::Curve;
use crate::continuum::white::{universal_exponent, WhiteGamma};
use crate::error::{Error, Param, Range, Result};
use crate::model::{Model, Noise};
use crate::modes::{ModeKind, ModeSet};
use serde::Serialize;

/// ζ from a local exponent z of Γ (S = 1/(2Γ) ~ |n|^{−z}, S ~ |n|^{−(2 + 2ζ)}).
fn zeta(z: f64) -> f64 {
    0.5 * (z - 2.0)
}

/// One coupling of [`ThermalRegimes`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RegimeCurve {
    /// Coupling g.
    pub g: f64,
    /// g·n_max, the white continuum's one parameter (G* = 0.94 is its scale-free point).
    pub g_nmax: f64,
    /// The white continuum's ζ(|n|) on a log grid from 1 to n_max.
    pub continuum: Curve,
    /// The lattice's ζ between consecutive points of the 0° ray, at their geometric mean |n|.
    pub lattice: Curve,
    /// The same lattice points against g|n|.
    pub lattice_vs_gn: Curve,
}

/// The data of the regimes figure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ThermalRegimes {
    /// Half-width N.
    pub n: usize,
    /// Mode set.
    pub modes: ModeKind,
    /// n_max (the continuum's cut-off).
    pub n_max: f64,
    /// One entry per g.
    pub curves: Vec<RegimeCurve>,
    /// The universal crossover ζ(g|n|) of the continuum for g n_max ≫ G*.
    pub universal: Curve,
    /// g|n| where the universal curve has ζ = 3/4, midway between the regimes.
    pub crossover_gn: f64,
}

impl ThermalRegimes {
    /// Solve the white lattice SCE of (`kind`, `n`) for each of `gs` and read the local exponent
    /// along the 0° ray beside the white continuum with cut-off n_max.
    ///
    /// # Errors
    /// An empty or invalid list of g, invalid N, lattice solver errors.
    pub fn compute(gs: &[f64], n: usize, kind: ModeKind) -> Result<Self> {
        if gs.is_empty() {
            return Err(Error::bad(Param::G, "(none)", Range::NonEmpty));
        }
        let ms = ModeSet::new(kind, n)?;
        let n_max = ms.n_max();
        let mut curves = Vec::new();
        for &g in gs {
            let model = Model::with_noise(g, ms.clone(), Noise::White)?;
            let gamma = crate::lattice::sce_gamma(&model)?;
            let ray = ms.ray(0.0);
            let mut lattice = Vec::new();
            let mut vs_gn = Vec::new();
            for w in ray.windows(2) {
                let (a, b) = (w[0], w[1]);
                let (ra, rb) = (
                    ((a.0 * a.0 + a.1 * a.1) as f64).sqrt(),
                    ((b.0 * b.0 + b.1 * b.1) as f64).sqrt(),
                );
                let (ga, gb) = (gamma[ms.index(a.0, a.1)], gamma[ms.index(b.0, b.1)]);
                let z = (gb / ga).ln() / (rb / ra).ln();
                let at = (ra * rb).sqrt();
                lattice.push((at, zeta(z)));
                vs_gn.push((g * at, zeta(z)));
            }
            let wc = WhiteGamma::new(g, n_max);
            let continuum = crate::continuum::log_grid(1.0, n_max, 121)
                .into_iter()
                .map(|q| (q, zeta(wc.exponent(q))))
                .collect();
            curves.push(RegimeCurve {
                g,
                g_nmax: g * n_max,
                continuum,
                lattice,
                lattice_vs_gn: vs_gn,
            });
        }
        let universal = crate::continuum::log_grid(1e-3, 1e3, 121)
            .into_iter()
            .map(|x| (x, zeta(universal_exponent(x))))
            .collect();
        // ζ = 3/4 ⇔ z = 3.5, by bisection in ln(g|n|) on the monotone universal curve.
        let (mut lo, mut hi) = (1e-3f64, 1e3f64);
        for _ in 0..200 {
            let mid = (lo * hi).sqrt();
            if universal_exponent(mid) < 3.5 {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Ok(ThermalRegimes {
            n,
            modes: kind,
            n_max,
            curves,
            universal,
            crossover_gn: (lo * hi).sqrt(),
        })
    }
}

/// One band of |n| of a [`ClosureCheck`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClosureBand {
    /// Lower edge (inclusive).
    pub n_lo: f64,
    /// Upper edge (exclusive; the last band includes n_max).
    pub n_hi: f64,
    /// Distinct orbits in the band.
    pub orbits: usize,
    /// The first-order SCE's miss S_SCE/S_exact − 1: the mean over the band's independent
    /// modes (S_exact orbit-averaged).
    pub first_order: f64,
    /// Its jackknife error between the exact run's units ([`super::jackknife`]).
    pub first_order_err: f64,
    /// The screened closure's (the lattice SCSA, THEORY.md §9–10) miss, same definition;
    /// `None` when [`ClosureCheck::new`] was not handed its Γ_n.
    pub screened: Option<f64>,
    /// Its jackknife error.
    pub screened_err: Option<f64>,
    /// Degrees of freedom of both errors (units − 1).
    pub dof: usize,
}

/// The closures of the thermal sheet against its exact S_n (a `sample` run), band by band.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClosureCheck {
    /// Coupling.
    pub g: f64,
    /// Half-width N.
    pub n: usize,
    /// Mode set.
    pub modes: ModeKind,
    /// The bands (the validity map's edges, [`super::validity::band_edges`]).
    pub bands: Vec<ClosureBand>,
    /// The first order's miss over every independent mode with |n| ≥ 2, and its error.
    pub first_order_all: Option<(f64, f64)>,
    /// The screened closure's, when given.
    pub screened_all: Option<(f64, f64)>,
    /// Degrees of freedom of the errors (units − 1).
    pub dof: usize,
}

impl ClosureCheck {
    /// Compare closures with the exact S_n of a white-noise sample on `ms` at coupling `g`,
    /// given as its units `u` ([`crate::langevin::stats::units`]: runs, or a single run's
    /// batches): `first_order` the first-order SCE's Γ on [`ModeSet::index`] (as
    /// [`crate::lattice::sce_gamma`] gives it), `screened` the screened closure's, if known.
    /// Each closure's S is 1/(2Γ_n). The miss of a band is a nonlinear function of the run means
    /// (a mean of S_pred/S), so its error is the delete-one jackknife between units — the
    /// crate's one error rule — not an inverse-variance mean over orbits (which share the run's
    /// slow modes and would understate it).
    pub fn new(
        u: &crate::langevin::stats::Units,
        ms: &ModeSet,
        g: f64,
        first_order: &[f64],
        screened: Option<&[f64]>,
    ) -> Self {
        let edges = super::validity::band_edges(ms.n, ms.n_max());
        let nb = edges.len() - 1;
        let radius: Vec<f64> = u
            .modes
            .iter()
            .map(|&(x, y)| ((x * x + y * y) as f64).sqrt())
            .collect();
        let member: Vec<Option<usize>> = radius
            .iter()
            .map(|&r| edges.windows(2).position(|w| r >= w[0] - 1e-9 && r < w[1]))
            .collect();
        let s_of = |gamma: &[f64]| -> Vec<f64> {
            u.modes
                .iter()
                .map(|&(x, y)| 0.5 / gamma[ms.index(x, y)])
                .collect()
        };
        // Orbit-averaged units: the stationary S is constant on orbits, so this only removes
        // noise; the jackknife still runs over the units.
        let units = u.orbit_averaged();
        // Band means of S_pred/m − 1 over the independent modes, then over |n| ≥ 2.
        let stat = |pred: &[f64], m: &[f64]| -> Vec<Option<f64>> {
            let (mut sum, mut cnt) = (vec![0.0; nb + 1], vec![0usize; nb + 1]);
            for (j, &b) in member.iter().enumerate() {
                let e = pred[j] / m[j] - 1.0;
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
        let s_first = s_of(first_order);
        let first = jackknife_many(&units, nb + 1, |m| stat(&s_first, m));
        let second = screened.map(|gm| {
            let s_scr = s_of(gm);
            jackknife_many(&units, nb + 1, |m| stat(&s_scr, m))
        });
        let scr = |b: usize| second.as_ref().and_then(|v| v[b]);
        let mut bands = Vec::new();
        for (b, w) in edges.windows(2).enumerate() {
            let Some(f) = first[b] else { continue };
            let mut orbits: Vec<(i64, i64)> = (0..u.modes.len())
                .filter(|&j| member[j] == Some(b))
                .map(|j| crate::langevin::orbit(u.modes[j].0, u.modes[j].1)[0])
                .collect();
            orbits.sort_unstable();
            orbits.dedup();
            bands.push(ClosureBand {
                n_lo: w[0],
                n_hi: w[1].min(ms.n_max()),
                orbits: orbits.len(),
                first_order: f.value,
                first_order_err: f.err,
                screened: scr(b).map(|e| e.value),
                screened_err: scr(b).map(|e| e.err),
                dof: f.dof,
            });
        }
        ClosureCheck {
            g,
            n: ms.n,
            modes: ms.kind,
            bands,
            first_order_all: first[nb].map(|e| (e.value, e.err)),
            screened_all: scr(nb).map(|e| (e.value, e.err)),
            dof: u.dof(),
        }
    }
}

/// The local exponent of a lattice S_n = 1/(2Γ_n) along a ray: η(|n|) = 4 + d ln S/d ln|n|
/// (THEORY.md §10's convention, S ~ |n|^{−(4−η)}: η = 0 linear, 1 at first order, 0.821 in the
/// continuum SCSA), between consecutive points of the ray at `degrees`, placed at their
/// geometric mean |n|. Γ is on [`ModeSet::index`].
pub fn local_eta(ms: &ModeSet, gamma: &[f64], degrees: f64) -> Curve {
    ms.ray(degrees)
        .windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let ra = ((a.0 * a.0 + a.1 * a.1) as f64).sqrt();
            let rb = ((b.0 * b.0 + b.1 * b.1) as f64).sqrt();
            let (ga, gb) = (gamma[ms.index(a.0, a.1)], gamma[ms.index(b.0, b.1)]);
            // d ln S = −d ln Γ.
            ((ra * rb).sqrt(), 4.0 - (gb / ga).ln() / (rb / ra).ln())
        })
        .collect()
}

/// The continuum SCSA's η (Le Doussal & Radzihovsky 1992; THEORY.md §10), S ~ q^{−(4−η)}.
pub const ETA_SCSA: f64 = 0.821;
/// Fourier Monte Carlo's η and its error (Tröster, arXiv:1303.3726).
pub const ETA_FMC: (f64, f64) = (0.795, 0.010);
/// The first order's η (Γ ~ q³ in the nonlinear regime, `continuum::white`).
pub const ETA_FIRST: f64 = 1.0;

/// One lattice solution's local exponent ([`local_eta`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EtaCurve {
    /// Coupling.
    pub g: f64,
    /// Half-width N.
    pub n: usize,
    /// The closure solved.
    pub closure: crate::lattice::Closure,
    /// g·n_max (the first-order continuum is scale-free, η = 1 exactly, at g·n_max = G* =
    /// 0.94).
    pub g_nmax: f64,
    /// η(|n|) along the ray.
    pub eta: Curve,
}

/// The thermal sheet's exponent on the lattice: η(|n|) of white-noise solutions for several
/// (closure, g, N), beside the published values.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ThermalExponent {
    /// Mode set.
    pub modes: ModeKind,
    /// The ray's angle, degrees.
    pub degrees: f64,
    /// One per solve.
    pub curves: Vec<EtaCurve>,
    /// [`ETA_SCSA`].
    pub eta_scsa: f64,
    /// [`ETA_FMC`].
    pub eta_fmc: (f64, f64),
    /// [`ETA_FIRST`].
    pub eta_first: f64,
}

impl ThermalExponent {
    /// An empty set of curves on `kind` along the ray at `degrees`.
    pub fn new(kind: ModeKind, degrees: f64) -> Self {
        ThermalExponent {
            modes: kind,
            degrees,
            curves: Vec::new(),
            eta_scsa: ETA_SCSA,
            eta_fmc: ETA_FMC,
            eta_first: ETA_FIRST,
        }
    }

    /// Solve the white lattice SCE with `closure` at (g, N) and add its η(|n|); returns the
    /// solution's Γ for a caller that also wants it.
    ///
    /// # Errors
    /// Invalid g or N; lattice solver errors.
    pub fn add(&mut self, g: f64, n: usize, closure: crate::lattice::Closure) -> Result<Vec<f64>> {
        let ms = ModeSet::new(self.modes, n)?;
        let model = Model::with_noise(g, ms.clone(), Noise::White)?;
        // 1e-10: a local slope needs far less than the default 1e-12, which at white noise and
        // large N gives way to the iteration's rounding anyway (~1e-11 at N = 128–256), and
        // the study's published η(|n|) were computed at this tolerance.
        let params = crate::lattice::solve::LatticeParams {
            tol: 1e-10,
            ..Default::default()
        };
        let gamma = crate::lattice::solve_with(
            &model,
            closure,
            params,
            std::time::Instant::now(),
            &crate::observe::Quiet,
        )?
        .gamma;
        self.curves.push(EtaCurve {
            g,
            n,
            closure,
            g_nmax: g * ms.n_max(),
            eta: local_eta(&ms, &gamma, self.degrees),
        });
        Ok(gamma)
    }
}
