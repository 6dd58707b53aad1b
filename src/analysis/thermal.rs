//! The thermal sheet's regimes (white noise, THEORY.md §10, docs/theory.md "The continuum with
//! white noise"): the local roughness exponent ζ = (z − 2)/2, z = −d ln S/d ln|n|, of the first-order
//! SCE along the 0° ray of the white lattice beside the white continuum, for several g, and the
//! universal crossover curve ζ(g|n|) between the nonlinear regime (ζ = 1/2 at first order) and
//! the linear one (ζ = 1), against the companion paper's criteria (Steinbock & Katzav,
//! arXiv:2304.03603: linear for g ≫ 1, nonlinear for g ≪ 2/n_max).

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
    /// The first-order SCE's miss S_SCE/S_exact − 1: inverse-variance mean over the band's
    /// orbits.
    pub first_order: f64,
    /// Its standard error (from the exact S's).
    pub first_order_err: f64,
    /// The screened closure's (the lattice SCSA, THEORY.md §9–10) miss, same definition. Not
    /// computed here: the screened solver comes from the screened-SCE work; `None` until
    /// [`ClosureCheck::new`] is handed its Γ_n.
    pub screened: Option<f64>,
    /// Its standard error.
    pub screened_err: Option<f64>,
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
    /// The first order's miss over every orbit with |n| ≥ 2, and its error.
    pub first_order_all: Option<(f64, f64)>,
    /// The screened closure's, when given.
    pub screened_all: Option<(f64, f64)>,
}

/// One orbit's |n| and each closure's (miss, error).
type OrbitMiss = (f64, (f64, f64), Option<(f64, f64)>);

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

impl ClosureCheck {
    /// Compare closures with the exact orbit means `m` (of a white-noise sample on `ms` at
    /// coupling `g`): `first_order` the first-order SCE's Γ on [`ModeSet::index`] (as
    /// [`crate::lattice::sce_gamma`] gives it), `screened` the screened closure's, if known.
    /// Each closure's S is 1/(2Γ_n).
    pub fn new(
        m: &crate::langevin::Moments,
        ms: &ModeSet,
        g: f64,
        first_order: &[f64],
        screened: Option<&[f64]>,
    ) -> Self {
        // One representative per orbit: (|n|, miss and error of each closure).
        let miss = |gamma: &[f64], j: usize, x: i64, y: i64| {
            let s = 0.5 / gamma[ms.index(x, y)];
            (s / m.s[j] - 1.0, s / m.s[j] * m.s_err[j] / m.s[j])
        };
        let reps: Vec<OrbitMiss> = m
            .modes
            .iter()
            .enumerate()
            .filter(|&(_, &(x, y))| crate::langevin::orbit(x, y)[0] == (x, y))
            .map(|(j, &(x, y))| {
                (
                    ((x * x + y * y) as f64).sqrt(),
                    miss(first_order, j, x, y),
                    screened.map(|s| miss(s, j, x, y)),
                )
            })
            .collect();
        let edges = super::validity::band_edges(ms.n, ms.n_max());
        let mut bands = Vec::new();
        for w in edges.windows(2) {
            let inside: Vec<_> = reps
                .iter()
                .filter(|r| r.0 >= w[0] - 1e-9 && r.0 < w[1])
                .collect();
            let f: Vec<(f64, f64)> = inside.iter().map(|r| r.1).collect();
            let Some((first, first_err)) = weighted(&f) else {
                continue;
            };
            let s: Option<Vec<(f64, f64)>> = inside.iter().map(|r| r.2).collect();
            let sc = s.as_deref().and_then(weighted);
            bands.push(ClosureBand {
                n_lo: w[0],
                n_hi: w[1].min(ms.n_max()),
                orbits: inside.len(),
                first_order: first,
                first_order_err: first_err,
                screened: sc.map(|p| p.0),
                screened_err: sc.map(|p| p.1),
            });
        }
        let beyond: Vec<_> = reps.iter().filter(|r| r.0 >= 2.0).collect();
        let f: Vec<(f64, f64)> = beyond.iter().map(|r| r.1).collect();
        let s: Option<Vec<(f64, f64)>> = beyond.iter().map(|r| r.2).collect();
        ClosureCheck {
            g,
            n: ms.n,
            modes: ms.kind,
            bands,
            first_order_all: weighted(&f),
            screened_all: s.as_deref().and_then(weighted),
        }
    }
}
