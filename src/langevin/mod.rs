//! The Langevin equation itself (`eq:fvk fourier dmnless`), simulated pseudo-spectrally:
//! dξ_n/dt = −g|n|⁴ξ_n − N_n(ξ) + η_n with ⟨η_n η_n'⟩ = w(n) δ_{n,−n'} δ(t − t'), w = |n|²
//! (conserved, the paper's) or 1 (white, whose stationary law exp(−2E) the sampler [`mala`]
//! draws from exactly).
//!
//! | file | owns |
//! |---|---|
//! | [`config`] | [`Integrator`], [`Precision`], [`SimConfig`] and its validation |
//! | [`cubic`] | the pseudo-spectral cubic term N_n and its triple-sum oracle |
//! | `pairs` | the cubic term's precisions ([`cubic::SpectralFloat`]); moving two grid rows in and out of its packed rows (scalar; SSE2 for f32) |
//! | [`rng`] | xoshiro256++ streams and normals |
//! | [`stepper`] | one run's integrator (Euler, exp, lm, exp-lm, rock, exp-rock) |
//! | [`rock`] | the stabilised steps: Chebyshev stages, the spectral-radius estimate |
//! | [`mala`] | the Metropolis-adjusted sampler of exp(−2E) (white noise, `sample`) |
//! | [`chain`] | [`chain::Chain`]: what the ensemble advances (a stepper or the sampler) |
//! | [`autocorr`] | integrated autocorrelation times of the S estimators |
//! | [`ensemble`] | [`LangevinSim`]: planned once, runs in parallel, checkpoints |
//! | [`checkpoint`] | [`RunState`], [`Checkpoint`], [`merge`] |
//! | [`validate`] | the one check of a checkpoint's every field, made by every reader |
//! | [`correlator`] | the multiple-tau correlator of C_n(t) |
//! | [`stats`] | S_n with errors over symmetry orbits, the stationarity check |
//! | [`advice`] | the step limit after a blow-up, and the advised steps from the SCE stiffness |
//!
//! What a finished run means physically (rays, fits, the SCE beside it, decay rates) is
//! analysis: [`crate::analysis::simulation`] and [`crate::analysis::dynamics`].

pub mod advice;
pub mod autocorr;
pub mod chain;
pub mod checkpoint;
pub mod config;
pub mod correlator;
pub mod cubic;
pub mod ensemble;
mod float;
mod lanes;
pub mod mala;
pub mod rng;
pub mod rock;
pub mod stats;
pub mod stepper;
pub mod validate;
#[doc(hidden)]
pub mod vector;

pub use checkpoint::{merge, Checkpoint, RunState};
pub use config::{Integrator, Precision, SimConfig};
pub use ensemble::{burn_in_for, default_burn_in, simulate, LangevinSim, Observe, Quiet};
pub use stats::{moments, orbit, stationarity, Moments};

/// The paths of version 0.1 (`langevin::sim::…`), kept so that scripts and examples written
/// against them still build.
pub mod sim {
    pub use super::checkpoint::{merge, Checkpoint, RunState};
    pub use super::config::{Integrator, Precision, SimConfig};
    pub use super::ensemble::{default_burn_in, simulate, Observe, Quiet};
    pub use super::stats::{moments, orbit, Moments};
}
