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
