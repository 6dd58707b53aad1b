//! The lattice solution against the continuum along rays (THEORY.md §6), with the paper's S_n
//! form (`eq:S_n`) fitted on each ray and f(θ) = B_fit/B_theory as in the paper's footnote.
//!
//! S_n = |n|²/(2Γ_n) (`eq:2pt 0 order`); the continuum's is |n|²/(2 n_max⁴ Γ(|n|/n_max)). With
//! white noise S_n = 1/(2Γ_n) against the white continuum, and no fit (the form is conserved
//! noise's).

use crate::error::Result;
use crate::fit::{fit_s_form, Fit};
use crate::lattice::solve::LatticeSolution;
use crate::lattice::LatticeProblem;
use crate::theory::Theory;
use serde::Serialize;

/// One ray of the comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Ray {
    /// Angle, degrees.
    pub degrees: f64,
    /// Lattice points on the ray.
    pub modes: Vec<(i64, i64)>,
    /// |n| of each.
    pub n: Vec<f64>,
    /// S_n = |n|²/(2Γ_n) from the lattice solution.
    #[serde(rename = "S")]
    pub s: Vec<f64>,
    /// The continuum's S at the same |n|.
    #[serde(rename = "S_continuum")]
    pub s_continuum: Vec<f64>,
    /// S/S_continuum − 1.
    pub rel_dev: Vec<f64>,
    /// The S_n form fitted on this ray (`None` with fewer than 3 points, N ≤ 2, and for white
    /// noise, whose S does not have the form: then absent from the JSON).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fit: Option<Fit>,
    /// f(θ) = B_fit / B_theory with B_theory the paper's eq:B theory (series to g³), as in the
    /// paper's footnote; absent where `fit` is.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub f_theta: Option<f64>,
}

/// The comparison of a solution with the continuum along rays at `degrees`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RayComparison {
    /// One entry per angle.
    pub angles: Vec<Ray>,
    /// Largest |rel_dev| over all rays.
    pub max_rel_dev: f64,
    /// Largest |Γ_n / continuum − 1| over the whole mode set.
    pub max_rel_dev_all_modes: f64,
}

/// [`compare_with`] with a theory built for this call.
///
/// # Errors
/// As [`Theory::new`] and [`compare_with`].
pub fn compare(
    problem: &LatticeProblem,
    sol: &LatticeSolution,
    degrees: &[f64],
) -> Result<RayComparison> {
    compare_with(problem, sol, degrees, &Theory::new()?)
}

/// Compare `sol` with the continuum along the rays at `degrees`, and fit each ray from the
/// theory's (A, B) at g; f(θ) divides by the theory's `eq:B theory`.
///
/// # Errors
/// Fit errors (rays with fewer than 3 points).
pub fn compare_with(
    problem: &LatticeProblem,
    sol: &LatticeSolution,
    degrees: &[f64],
    theory: &Theory,
) -> Result<RayComparison> {
    let ms = &problem.modes;
    let nm = ms.n_max();
    let cont = problem.continuum_gamma();
    let (a0, b0) = theory.fit_start(problem.g);
    let b_theory = theory.b_theory(problem.g);
    let mut angles = Vec::new();
    let mut max_dev: f64 = 0.0;
    for &deg in degrees {
        let modes = ms.ray(deg);
        let mut n = Vec::new();
        let mut s = Vec::new();
        let mut sc = Vec::new();
        let mut dev = Vec::new();
        for &(x, y) in &modes {
            let n2 = (x * x + y * y) as f64;
            let i = ms.index(x, y);
            let noise = problem.noise;
            let (si, sci) = (
                noise.s_of_gamma(n2, sol.gamma[i]),
                noise.s_of_gamma(n2, cont[i]),
            );
            n.push(n2.sqrt());
            s.push(si);
            sc.push(sci);
            dev.push(si / sci - 1.0);
            max_dev = max_dev.max((si / sci - 1.0).abs());
        }
        // eq:S_n is the conserved noise's form (S → |n|²/(2g|n|⁴) at large |n|, the paper's
        // A and B): white noise's S has another shape (THEORY.md §10), and fitting it there
        // would print numbers that mean nothing, so the white rays have no fit.
        let fit = if n.len() >= 3 && problem.noise.is_conserved() {
            Some(fit_s_form(&n, &s, nm, a0, b0)?)
        } else {
            None
        };
        angles.push(Ray {
            degrees: deg,
            modes,
            n,
            s,
            s_continuum: sc,
            rel_dev: dev,
            f_theta: fit.map(|f| f.b / b_theory),
            fit,
        });
    }
    let all = ms
        .modes()
        .iter()
        .map(|&(x, y)| {
            let i = ms.index(x, y);
            (sol.gamma[i] / cont[i] - 1.0).abs()
        })
        .fold(0.0, f64::max);
    Ok(RayComparison {
        angles,
        max_rel_dev: max_dev,
        max_rel_dev_all_modes: all,
    })
}
