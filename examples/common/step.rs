//! The configuration a single step is timed in, shared by the step benchmarks
//! (benches/langevin.rs) and the instruction count of examples/step_profile.rs, so the two
//! measure the same step: the report's g = 0.1 at dt = 1e-6, one run from the SCE start, no
//! burn-in, conserved noise.

use fvk_sce::langevin::{Integrator, Precision, SimConfig};
use fvk_sce::modes::ModeKind;

/// One run of `steps` steps at half-width `n` (square box) with `integrator` and `precision`.
pub fn step_config(
    n: usize,
    integrator: Integrator,
    precision: Precision,
    steps: u64,
) -> SimConfig {
    SimConfig {
        g: 0.1,
        n,
        modes: ModeKind::Square,
        dt: 1e-6,
        steps,
        burn_in: 0,
        runs: 1,
        seed: 1,
        integrator,
        linear: false,
        first_run: 0,
        sce_start: true,
        corr_lags: None,
        precision,
        noise: Default::default(),
    }
}
