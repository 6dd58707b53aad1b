//! # fvk-sce
//!
//! Numerics for the self-consistent expansion (SCE) of the overdamped dynamic Föppl–von Kármán
//! equation for a thin sheet under conserved random forcing ("Structure of fluctuating thin
//! sheets under random forcing"). The paper's equations map onto this crate as follows:
//!
//! | paper label | what it is | where |
//! |---|---|---|
//! | `eq:A,B 1`, `eq:A,B 2` | the (A, B) system of the two-point approximation | [`ab::residual`], [`ab::Branch`] |
//! | `fig:A B plot`, "roughly 0.912" | the physical branch and its fold | [`ab::Branch::upper_fold`] |
//! | `eq:A power series`, `eq:B power series` | Taylor series of A(g), B(g) | [`ab::AbSeries`] |
//! | `eq:A alone` | the small-q constant | [`ab::a_alone`] |
//! | g = 2π/(12(1−ν²))·√(αh⁵E/D) | the coupling from material constants | [`coupling::Material`] |
//! | `eq:cont integ equ` | the continuum integral equation for Γ(q) | [`continuum::residual`] (its residual) |
//! | `eq:ODE`, `eq:small q BC`, `eq:large q BC` | the equivalent ODE and its boundary conditions | [`continuum::shooting`] |
//! | THEORY.md §3 | the exact continuum solution | [`continuum::ExactGamma`] |
//! | `eq:ODE sol`, `eq:Gamma small q expnsn` | the two-point and small-q forms of Γ(q) | [`continuum::two_point_u`], [`continuum::Comparison`] |
//! | `eq:disc integ equ` | the SCE on the integer lattice | [`lattice::LatticeProblem`], [`lattice::fft::FftOperator`] (fast), [`lattice::naive::NaiveOperator`] (oracle), [`lattice::solve`] |
//! | `eq:2pt 0 order`, `eq:S_n` | the structure factor S_n = \|n\|²/(2Γ_n) and the paper's S_n form fitted per ray | [`fit`] ([`fit::s_form`], [`fit::fit_s_form`]), [`analysis::rays`] |
//! | `eq:fvk fourier dmnless` | the Langevin equation, simulated pseudo-spectrally | [`langevin`] ([`langevin::cubic`], [`langevin::LangevinSim`]) |
//! | `eq:A theory`, `eq:B theory` | the paper's A and B to order g³ | [`theory::Theory`] |
//! | `fig:A B plot`, `fig:ODE Sol`, `fig:S_n theory` | the paper's theory figures | [`output::plot`] (`ab_figure`, `ode_figure`, `structure_theory`) |
//! | `fig:S_n Experimental`, `fig:A B comparisons` | the paper's simulation figures | [`analysis::simulation::SimResult`], [`output::plot`] (`sim_structure_panels`, `sim_ab_panels`) |
//! | f(θ) (the paper's footnote) | B_fit/B_theory per ray | [`theory::PAPER_F_THETA`] |
//! | THEORY.md §7 | the time correlation C_n(t) and its rates | [`langevin::correlator::MultiTau`], [`analysis::dynamics`] |
//! | THEORY.md §9 | the response-screened SCE: the bubble Π and the screened self-energy | [`lattice::Closure`], [`lattice::bubble`], [`lattice::screened`] (fast), [`lattice::screened_naive`] (oracle), [`lattice::solve_with`] |
//! | THEORY.md §9, §10 | the screened SCE's continuum (both noises, d_c components; white noise = the SCSA) | [`continuum::screened`], [`continuum::screened_table`] |
//! | THEORY.md §8 | the 0-D analogue of the SCE's closure | [`zero_d`]; the validity map [`validity`], [`analysis::validity`] |
//! | THEORY.md §9 | the energy E₂ + E₄ whose gradient is the drift | [`langevin::cubic::Cubic::eval_with_energy`] |
//! | THEORY.md §10 | the thermal sheet (white noise): its continuum, its exact law exp(−2E) sampled, its regimes | [`continuum::white`], [`langevin::mala`], [`analysis::sampling`], [`analysis::thermal`] |
//! | `eq:FP SCE`, `eq:FP moments`, `eq:FP operator` | the Fokker–Planck derivation of the SCE (appendix) | not computed: the SCE it derives is `eq:disc integ equ` |
//! | `eq:fvk dynamic`, `eq:fvk airy`, `eq:fvk fourier`, `eq:cont integ equ dif` | the dimensional model and intermediate forms | not computed: [`coupling`] maps the constants onto g |
//!
//! Errors carry numbers, not command-line advice ([`error`]: [`error::Param`], [`error::Range`],
//! [`error::Reached`]); progress goes through one observer trait ([`observe::Observe`]).
//!
//! Data flows one way: parameters → solver → result struct → [`output`] (table, JSON, SVG).
//! Solvers never print.
//!
//! ```
//! let branch = fvk_sce::ab::Branch::new().unwrap();
//! let p = branch.solve(0.1).unwrap();
//! // The paper's series: A ≈ 0.137 + 0.336g + 0.243g², B ≈ −0.265 + 0.360g − 0.395g².
//! assert!((p.a - 0.1736).abs() < 1e-3 && (p.b + 0.2329).abs() < 1e-3);
//! assert!((branch.upper_fold().g - 0.912).abs() < 1e-3);
//! ```
#![warn(missing_docs)]
#![deny(clippy::float_cmp)]

pub mod ab;
pub mod analysis;
pub mod continuum;
pub mod coupling;
pub mod error;
pub mod fft2;
pub mod fit;
pub mod langevin;
pub mod lattice;
pub mod model;
pub mod modes;
pub mod numeric;
pub mod observe;
pub mod output;
pub mod report;
pub mod sim_cache;
pub mod sysinfo;
pub mod theory;
pub mod validity;
pub mod zero_d;

pub use error::{Error, Result};
