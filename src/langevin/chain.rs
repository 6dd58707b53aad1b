//! What the ensemble advances: one run's Markov chain. The Langevin integrators ([`Stepper`])
//! and the Metropolis-adjusted sampler ([`super::mala::MalaChain`]) both implement [`Chain`], so
//! they share the ensemble's parallel runs, checkpoints, resume, merge and statistics
//! ([`super::LangevinSim::run`] is generic over it, monomorphised per chain).

use super::checkpoint::RunState;
use super::rng::Rng;
use super::stepper::Stepper;
use rustfft::num_complex::Complex;

type C = Complex<f64>;

/// One run's chain: a state on the independent half-modes, advanced one step at a time from the
/// run's own generator, stored into and loaded from a [`RunState`] bit for bit.
pub trait Chain: Send {
    /// Number of independent modes.
    fn modes(&self) -> usize;
    /// Take the state (and whatever the chain keeps of its own) from a run's state.
    fn load(&mut self, st: &RunState);
    /// Put the state (and whatever the chain keeps of its own) into a run's state.
    fn store(&self, st: &mut RunState);
    /// One step; false on blow-up.
    fn step(&mut self, rng: &mut Rng) -> bool;
    /// The sample of independent mode `j` after a step.
    fn observed(&self, j: usize) -> C;
    /// The pair the time correlator takes after a step (sample, partner).
    fn observed_pair(&self, j: usize) -> (C, C);
    /// Adds |sample|² of every independent mode to `sums` (one per mode).
    fn add_norms(&self, sums: &mut [f64]) {
        for (j, s) in sums.iter_mut().enumerate() {
            *s += self.observed(j).norm_sqr();
        }
    }
    /// Called after each step past the burn-in (the sampler counts its acceptances here).
    fn sampled(&mut self) {}
}

impl Chain for Stepper {
    #[inline]
    fn modes(&self) -> usize {
        Stepper::modes(self)
    }
    fn load(&mut self, st: &RunState) {
        Stepper::load(self, st)
    }
    fn store(&self, st: &mut RunState) {
        Stepper::store(self, st)
    }
    #[inline]
    fn step(&mut self, rng: &mut Rng) -> bool {
        Stepper::step(self, rng)
    }
    #[inline]
    fn observed(&self, j: usize) -> C {
        Stepper::observed(self, j)
    }
    #[inline]
    fn observed_pair(&self, j: usize) -> (C, C) {
        Stepper::observed_pair(self, j)
    }
    #[inline]
    fn add_norms(&self, sums: &mut [f64]) {
        for (s, x) in sums.iter_mut().zip(self.samples()) {
            *s += x.norm_sqr();
        }
    }
}
