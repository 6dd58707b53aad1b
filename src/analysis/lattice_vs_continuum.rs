//! A lattice solution next to the continuum: every mode's Γ_n with the continuum's
//! n_max⁴ Γ(|n|/n_max) (THEORY.md §3, §6), the continuum's S along a ray and each ray's fitted
//! S_n form as curves. The lattice figures, the heat map and the lattice CSV read these.

use super::lattice_report::LatticeReport;
use crate::continuum::ExactGamma;
use crate::fit::s_form;
use crate::modes::ModeKind;

/// The fitted (A, B) per ray over a range of g (a [`super::lattice_report::ab_scan`] result), at the
/// path the figures read it from.
pub use super::lattice_report::AbScan;

/// One mode of the lattice solution beside the continuum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeCell {
    /// n_x.
    pub nx: i64,
    /// n_y.
    pub ny: i64,
    /// |n|.
    pub n: f64,
    /// Γ_n of the lattice SCE.
    pub gamma: f64,
    /// The continuum's n_max⁴ Γ(|n|/n_max).
    pub gamma_continuum: f64,
}

/// One ray: the lattice's S_n and the S_n form fitted on it.
#[derive(Debug, Clone, PartialEq)]
pub struct RayCurve {
    /// Angle, degrees.
    pub degrees: f64,
    /// |n| of the points.
    pub n: Vec<f64>,
    /// S_n = |n|²/(2Γ_n).
    pub s: Vec<f64>,
    /// (|n|, `eq:S_n` with the fitted A, B) at the same |n|; `None` without a fit.
    pub fit: Option<Vec<(f64, f64)>>,
}

/// Everything the lattice figures and the lattice CSV draw.
#[derive(Debug, Clone, PartialEq)]
pub struct LatticeFigure {
    /// Coupling.
    pub g: f64,
    /// Half-width N.
    pub n: usize,
    /// Mode set.
    pub modes: ModeKind,
    /// n_max.
    pub n_max: f64,
    /// Every mode of the set, n_x outer, n_y inner, from −N to N.
    pub cells: Vec<ModeCell>,
    /// The paper's rays.
    pub rays: Vec<RayCurve>,
    /// The continuum's S = n²/(2 n_max⁴ Γ(n/n_max)) on 201 log-spaced n from 1 to n_max.
    pub continuum_s: Vec<(f64, f64)>,
}

impl LatticeFigure {
    /// Evaluate the continuum (closed form) on the report's modes and the fits on its rays.
    pub fn from_report(r: &LatticeReport) -> Self {
        let ex = ExactGamma::new(r.g, 1.0);
        let n = r.n as i64;
        let mut cells = Vec::new();
        for nx in -n..=n {
            for ny in -n..=n {
                let gm = r.gamma[(nx + n) as usize][(ny + n) as usize];
                if gm <= 0.0 {
                    continue;
                }
                let m = ((nx * nx + ny * ny) as f64).sqrt();
                cells.push(ModeCell {
                    nx,
                    ny,
                    n: m,
                    gamma: gm,
                    gamma_continuum: r.n_max.powi(4) * ex.gamma(m / r.n_max),
                });
            }
        }
        let rays = r
            .angles
            .iter()
            .map(|ray| RayCurve {
                degrees: ray.degrees,
                n: ray.n.clone(),
                s: ray.s.clone(),
                fit: ray.fit.map(|f| {
                    ray.n
                        .iter()
                        .map(|&m| (m, s_form(f.a, f.b, m, r.n_max)))
                        .collect()
                }),
            })
            .collect();
        let continuum_s = (0..=200)
            .map(|i| {
                let m = (r.n_max.ln() * i as f64 / 200.0).exp();
                (m, m * m / (2.0 * r.n_max.powi(4) * ex.gamma(m / r.n_max)))
            })
            .collect();
        LatticeFigure {
            g: r.g,
            n: r.n,
            modes: r.modes,
            n_max: r.n_max,
            cells,
            rays,
            continuum_s,
        }
    }
}
