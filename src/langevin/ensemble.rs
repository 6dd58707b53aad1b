//! The ensemble driver: a [`LangevinSim`] is planned once per simulation (mode set, the SCE
//! Γ_n it needs, the linear part), then runs are advanced in parallel (rayon) chunk by chunk,
//! each with its own [`Stepper`] built once; between chunks the whole ensemble is checkpointed.
//! Run k uses the seed's generator jumped k times, so results do not depend on the thread
//! count, and a resumed run continues bit for bit.

use super::advice::step_limit;
use super::autocorr::Watch;
use super::chain::Chain;
use super::checkpoint::{check_resume, Checkpoint, RunState};
use super::config::{SimConfig, CORR_LAGS_RANGE};
use super::correlator::MultiTau;
use super::cubic::Cubic;
use super::mala::MalaChain;
use super::rng::Rng;
use super::stats::BATCHES;
use super::stepper::Stepper;
use crate::error::{Error, Param, Range, Reached, Result};
use crate::modes::{ModeKind, ModeSet};
use rayon::prelude::*;
use rustfft::num_complex::Complex;
use std::time::Instant;

type C = Complex<f64>;

/// The crate's one observer trait ([`Observe::advance`] is the simulator's report), here under
/// its old path `langevin::Observe`.
pub use crate::observe::{Observe, Quiet};

/// A simulation planned once: its configuration (validated), mode set, independent modes, the
/// SCE Γ_n of the mode set where the run needs it, and the integrator's linear part.
#[derive(Debug, Clone)]
pub struct LangevinSim {
    cfg: SimConfig,
    ms: ModeSet,
    /// (half-spectrum index, kx, ky) of each independent mode.
    half_modes: Vec<(usize, i64, i64)>,
    /// The SCE Γ on the mode set's full index ([`ModeSet::index`]), when known.
    sce: Option<Vec<f64>>,
    /// The linear part per independent mode: g|n|⁴, or the SCE Γ_n for exp and exp-lm (and
    /// the sampler's preconditioner).
    gamma: Vec<f64>,
    /// The orbits whose S estimators' autocorrelation each run records, if any.
    watch: Option<Watch>,
    /// Positions of the independent modes whose C_n(t) the correlator records
    /// ([`super::stats::correlated_positions`]: the orbits of the ray modes).
    corr_pos: Vec<usize>,
}

impl LangevinSim {
    /// Plan `cfg`. `sce` is the lattice SCE Γ of the mode set (as [`crate::lattice::sce_gamma`]
    /// returns it) when the caller has it already; without it the plan solves it if the run
    /// needs it (exp and exp-lm, or `sce_start`, with the cubic term).
    ///
    /// # Errors
    /// Invalid configuration, or one too large for this machine's memory
    /// ([`SimConfig::check_memory`]); lattice solver errors; an `sce` of the wrong length.
    pub fn new(cfg: &SimConfig, sce: Option<Vec<f64>>) -> Result<Self> {
        cfg.validate()?;
        cfg.check_memory(None)?;
        let ms = ModeSet::new(cfg.modes, cfg.n)?;
        let half_modes = Cubic::new(&ms).half_modes;
        let needs_sce = !cfg.linear
            && (cfg.integrator.exponential() || cfg.integrator.sampler() || cfg.sce_start);
        let sce = match sce {
            Some(s) if s.len() != ms.side() * ms.side() => {
                return Err(Error::bad(
                    Param::Sce,
                    s.len(),
                    Range::PerMode {
                        len: ms.side().pow(2),
                    },
                ))
            }
            Some(s) => Some(s),
            None if needs_sce => Some(crate::lattice::sce_gamma(&cfg.model()?)?),
            None => None,
        };
        let gamma = half_modes
            .iter()
            .map(|&(_, x, y)| match &sce {
                Some(s)
                    if needs_sce && (cfg.integrator.exponential() || cfg.integrator.sampler()) =>
                {
                    s[ms.index(x, y)]
                }
                _ => cfg.g * ((x * x + y * y) as f64).powi(2),
            })
            .collect();
        let modes: Vec<(i64, i64)> = half_modes.iter().map(|&(_, x, y)| (x, y)).collect();
        let corr_pos = super::stats::correlated_positions(&ms, &modes);
        Ok(LangevinSim {
            cfg: cfg.clone(),
            ms,
            half_modes,
            sce,
            gamma,
            watch: None,
            corr_pos,
        })
    }

    /// Record in every run the autocorrelation of the S estimators of the paper's ray modes'
    /// orbits ([`super::autocorr`]) with a multiple-tau correlator of `lags` lags per level:
    /// the integrated autocorrelation times and effective samples. `sample` always does; a
    /// Langevin run does when asked (the comparison of the two in docs/benchmarks.md).
    ///
    /// # Errors
    /// `lags` odd or outside [`CORR_LAGS_RANGE`]; records too large for this machine's memory
    /// ([`SimConfig::check_memory`]).
    pub fn with_autocorr(mut self, lags: usize) -> Result<Self> {
        check_autocorr_lags(lags)?;
        self.cfg.check_memory(Some(lags))?;
        let modes = self.modes();
        let orbit_of = super::stats::orbit_positions(&modes);
        let mut orbits = Vec::new();
        let mut positions: Vec<Vec<usize>> = Vec::new();
        let mut offset = Vec::new();
        for deg in crate::lattice::PAPER_ANGLES {
            for (x, y) in self.ms.ray(deg) {
                let (x, y) = if y > 0 || (y == 0 && x > 0) {
                    (x, y)
                } else {
                    (-x, -y)
                };
                let Some(j) = modes.iter().position(|&m| m == (x, y)) else {
                    continue;
                };
                let mut pos = orbit_of[j].clone();
                pos.sort_unstable();
                if positions.contains(&pos) {
                    continue;
                }
                let n2 = (x * x + y * y) as f64;
                let rate = match &self.sce {
                    Some(s) if !self.cfg.linear => s[self.ms.index(x, y)],
                    _ => self.cfg.g * n2 * n2,
                };
                let s = self.cfg.noise.s_of_gamma(n2, rate);
                offset.push(if s.is_finite() { s } else { 0.0 });
                orbits.push((x, y));
                positions.push(pos);
            }
        }
        self.watch = Some(Watch {
            lags,
            orbits,
            positions,
            offset,
        });
        Ok(self)
    }

    /// The watched orbits, if the plan records autocorrelations.
    pub fn watch(&self) -> Option<&Watch> {
        self.watch.as_ref()
    }

    /// The configuration.
    pub fn config(&self) -> &SimConfig {
        &self.cfg
    }

    /// The mode set.
    pub fn mode_set(&self) -> &ModeSet {
        &self.ms
    }

    /// (kx, ky) of each independent mode, in the order of the run states.
    pub fn modes(&self) -> Vec<(i64, i64)> {
        self.half_modes.iter().map(|&(_, x, y)| (x, y)).collect()
    }

    /// The linear part per independent mode (g|n|⁴, or the SCE Γ_n for exp and exp-lm).
    pub fn linear_part(&self) -> &[f64] {
        &self.gamma
    }

    /// A run's integrator for this plan, with the field at zero.
    pub fn stepper(&self) -> Stepper {
        Stepper::new(&self.cfg, &self.ms, &self.gamma)
    }

    /// A run's sampler for this plan (an [`super::Integrator::Mala`] configuration), with the
    /// field at zero.
    pub fn mala_chain(&self) -> MalaChain {
        MalaChain::new(&self.cfg, &self.ms, &self.gamma)
    }

    /// The SCE Γ on the mode set's full index, if the plan holds it.
    pub fn sce(&self) -> Option<&[f64]> {
        self.sce.as_deref()
    }

    /// ⟨|ξ_n|²⟩ of the start per independent mode: w(n)/(2Γ_n) with the SCE Γ (g|n|⁴ in the
    /// linear model) for `sce_start`, else 0 (w = |n|² conserved, 1 white).
    fn start_variance(&self) -> Vec<f64> {
        if !self.cfg.sce_start {
            return vec![0.0; self.half_modes.len()];
        }
        self.half_modes
            .iter()
            .map(|&(_, x, y)| {
                let n2 = (x * x + y * y) as f64;
                let rate = match &self.sce {
                    Some(s) if !self.cfg.linear => s[self.ms.index(x, y)],
                    _ => self.cfg.g * n2.powi(2),
                };
                self.cfg.noise.s_of_gamma(n2, rate)
            })
            .collect()
    }

    /// A run's state before its first step, with its stream `rng`.
    fn fresh_state(&self, mut rng: Rng, start_var: &[f64]) -> RunState {
        let cfg = &self.cfg;
        let modes = start_var.len();
        let xi = if cfg.sce_start {
            start_var
                .iter()
                .map(|&v| {
                    let a = (v / 2.0).sqrt();
                    ((rng.normal() * a).to_bits(), (rng.normal() * a).to_bits())
                })
                .collect()
        } else {
            vec![(0, 0); modes]
        };
        RunState {
            step: 0,
            xi,
            rng,
            sums: vec![vec![0f64.to_bits(); modes]; BATCHES],
            counts: vec![0; BATCHES],
            corr: cfg.corr_lags.map(|p| MultiTau::new(p, self.corr_pos.len())),
            mh: None,
            acf: self.watch.as_ref().map(Watch::record),
            rock: None,
        }
    }

    /// The checkpoint before the first step.
    pub fn start(&self) -> Checkpoint {
        let var = self.start_variance();
        // Run k's stream is the seed's jumped first_run + k times: one jump from the last.
        let mut rng = Rng::stream(self.cfg.seed, self.cfg.first_run);
        let runs = (0..self.cfg.runs)
            .map(|_| {
                let st = self.fresh_state(rng.clone(), &var);
                rng.jump();
                st
            })
            .collect();
        Checkpoint {
            version: super::checkpoint::CHECKPOINT_VERSION,
            config: self.cfg.clone(),
            runs,
        }
    }

    /// Whether `ck` can continue this plan: every field checked ([`Checkpoint::validate`]),
    /// then the same configuration, correlator and autocorrelation record. Errors name `resume`
    /// = `name` (the file): [`LangevinSim::run`] checks again, naming no file.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `resume`.
    pub fn accepts(&self, ck: &Checkpoint, name: &str) -> Result<()> {
        check_resume(
            ck,
            &self.cfg,
            self.half_modes.len(),
            self.corr_pos.len(),
            name,
        )?;
        let watched = self.watch.as_ref().map(|w| &w.orbits);
        if ck
            .runs
            .iter()
            .any(|r| r.acf.as_ref().map(|a| &a.orbits) != watched)
        {
            return Err(Error::bad(Param::Resume, name, Range::SameAutocorr));
        }
        Ok(())
    }

    /// Run (or continue, from `resume`) the ensemble, checkpointing every `every` steps through
    /// `save`. Returns the finished checkpoint and the steps per second summed over the runs.
    ///
    /// # Errors
    /// A `resume` of another configuration; blow-up (with the step and a dt to try); errors of
    /// `save`.
    pub fn run(
        &self,
        resume: Option<Checkpoint>,
        every: u64,
        obs: &dyn Observe,
        save: &mut dyn FnMut(&Checkpoint) -> Result<()>,
    ) -> Result<(Checkpoint, f64)> {
        if self.cfg.integrator.sampler() {
            self.run_chains(resume, every, obs, save, || self.mala_chain())
        } else {
            self.run_chains(resume, every, obs, save, || self.stepper())
        }
    }

    /// [`LangevinSim::run`] with one chain of type `S` per run, built by `chain`.
    fn run_chains<S: Chain>(
        &self,
        resume: Option<Checkpoint>,
        every: u64,
        obs: &dyn Observe,
        save: &mut dyn FnMut(&Checkpoint) -> Result<()>,
        chain: impl Fn() -> S,
    ) -> Result<(Checkpoint, f64)> {
        let cfg = &self.cfg;
        let mut ck = match resume {
            Some(c) => {
                self.accepts(&c, "(the checkpoint)")?;
                c
            }
            None => self.start(),
        };
        let mut steppers: Vec<S> = (0..cfg.runs).map(|_| chain()).collect();
        let start = Instant::now();
        let done0: u64 = ck.runs.iter().map(|r| r.step).sum();
        let every = every.max(1);
        while ck.runs.iter().any(|r| r.step < cfg.steps) {
            // Every run finishes its chunk and the first failure in run order is reported, so
            // the error does not depend on which thread failed first.
            ck.runs
                .par_iter_mut()
                .zip(steppers.par_iter_mut())
                .map(|(st, sp)| self.advance(sp, st, every, obs))
                .collect::<Vec<Result<()>>>()
                .into_iter()
                .collect::<Result<Vec<()>>>()?;
            save(&ck)?;
            if obs.interrupted() {
                return Err(Error::Interrupted);
            }
        }
        let done: u64 = ck.runs.iter().map(|r| r.step).sum::<u64>() - done0;
        let secs = start.elapsed().as_secs_f64();
        let rate = if secs > 0.0 {
            done as f64 / secs
        } else {
            f64::NAN
        };
        Ok((ck, rate))
    }

    /// The error for a blow-up at `step`.
    fn blow_up(&self, step: u64) -> Error {
        // The plan holds the SCE Γ only where the run needed it; the advice needs it too.
        let solved;
        let sce = match (&self.sce, self.cfg.linear) {
            (Some(s), _) => Some(s.as_slice()),
            (None, false) => {
                solved = self
                    .cfg
                    .model()
                    .and_then(|m| crate::lattice::sce_gamma(&m))
                    .ok();
                solved.as_deref()
            }
            (None, true) => None,
        };
        let limit = step_limit(&self.cfg, sce);
        let integrator = match self.cfg.integrator {
            super::config::Integrator::Euler => "Euler",
            other => other.name(),
        };
        Error::not_converged(
            "Langevin integration",
            Reached::BlowUp {
                step,
                dt: self.cfg.dt,
                integrator,
                limit,
            },
        )
    }

    /// Advance one run by up to `chunk` steps.
    fn advance<S: Chain>(
        &self,
        sp: &mut S,
        st: &mut RunState,
        chunk: u64,
        obs: &dyn Observe,
    ) -> Result<()> {
        let cfg = &self.cfg;
        sp.load(st);
        let end = (st.step + chunk).min(cfg.steps);
        let mut sums: Vec<Vec<f64>> = st
            .sums
            .iter()
            .map(|b| b.iter().map(|&x| f64::from_bits(x)).collect())
            .collect();
        let modes = sp.modes();
        let mut sample: Vec<C> = vec![C::new(0.0, 0.0); modes];
        let mut partner: Vec<C> = vec![C::new(0.0, 0.0); modes];
        let all_pos: Vec<usize> = (0..modes).collect();
        let mut signals: Vec<C> =
            vec![C::new(0.0, 0.0); self.watch.as_ref().map_or(0, |w| w.orbits.len())];
        let mut since = 0u64;
        while st.step < end {
            if !sp.step(&mut st.rng) {
                return Err(self.blow_up(st.step + 1));
            }
            st.step += 1;
            if st.step > cfg.burn_in {
                let b = batch_of(cfg, st.step);
                sp.add_norms(&mut sums[b]);
                if let Some(c) = st.corr.as_mut() {
                    // A checkpoint written before the correlator kept to the ray orbits
                    // correlates every mode: it goes on doing so.
                    let pos = if c.modes() == modes {
                        &all_pos
                    } else {
                        &self.corr_pos
                    };
                    for (k, &j) in pos.iter().enumerate() {
                        let (x, y) = sp.observed_pair(j);
                        sample[k] = x;
                        partner[k] = y;
                    }
                    c.push(&sample[..pos.len()], &partner[..pos.len()]);
                }
                st.counts[b] += 1;
                if let (Some(w), Some(a)) = (&self.watch, st.acf.as_mut()) {
                    w.signals(|j| sp.observed(j), &mut signals);
                    a.corr.push(&signals, &signals);
                }
                sp.sampled();
            }
            since += 1;
            if since == 1000 {
                obs.advance(since);
                since = 0;
                // Stop here: the chunk is stored as far as it got, and saved by the caller.
                if obs.interrupted() {
                    break;
                }
            }
        }
        obs.advance(since);
        // A checkpoint holds no values waiting for the correlator's block (MultiTau::flush).
        if let Some(c) = st.corr.as_mut() {
            c.flush();
        }
        sp.store(st);
        st.sums = sums
            .iter()
            .map(|b| b.iter().map(|x| x.to_bits()).collect())
            .collect();
        Ok(())
    }
}

/// The lags per level of [`LangevinSim::with_autocorr`]: even, within [`CORR_LAGS_RANGE`].
///
/// # Errors
/// [`Error::Invalid`] naming `lags`.
pub fn check_autocorr_lags(lags: usize) -> Result<()> {
    let (lo, hi) = CORR_LAGS_RANGE;
    if lags < lo || lags > hi || !lags.is_multiple_of(2) {
        return Err(Error::bad(Param::Lags, lags, Range::EvenBetween { lo, hi }));
    }
    Ok(())
}

/// Which batch the sample at `step` (> burn-in) falls in.
fn batch_of(cfg: &SimConfig, step: u64) -> usize {
    let span = cfg.steps - cfg.burn_in;
    (((step - cfg.burn_in - 1) as u128 * BATCHES as u128 / span as u128) as usize).min(BATCHES - 1)
}

/// Run (or continue) the ensemble of `cfg`, checkpointing every `every` steps through `save`:
/// [`LangevinSim::new`] (solving the SCE if the run needs it) and [`LangevinSim::run`].
///
/// ```
/// use fvk_sce::langevin::{moments, simulate, Integrator, Quiet, SimConfig};
/// let cfg = SimConfig { g: 0.5, n: 2, modes: fvk_sce::modes::ModeKind::Square, dt: 0.05,
///     steps: 20_000, burn_in: 1_000, runs: 2, seed: 1, integrator: Integrator::Exp,
///     linear: true, first_run: 0, sce_start: false, corr_lags: None,
///     precision: Default::default(), noise: Default::default() };
/// let (ck, _) = simulate(&cfg, None, 10_000, &Quiet, &mut |_| Ok(())).unwrap();
/// let m = moments(&ck).unwrap();
/// // Linear limit: S_n = 1/(2g|n|²) = 1 at |n| = 1.
/// let i = m.modes.iter().position(|&k| k == (1, 0)).unwrap();
/// assert!((m.s[i] - 1.0).abs() < 6.0 * m.s_err[i]);
/// ```
///
/// # Errors
/// Invalid configuration; blow-up (with the step and a dt to try); errors of `save`.
pub fn simulate(
    cfg: &SimConfig,
    resume: Option<Checkpoint>,
    every: u64,
    obs: &dyn Observe,
    save: &mut dyn FnMut(&Checkpoint) -> Result<()>,
) -> Result<(Checkpoint, f64)> {
    LangevinSim::new(cfg, None)?.run(resume, every, obs, save)
}

/// The default burn-in: 20 relaxation times of the slowest mode, 20/Γ₁ with Γ₁ = `gamma1`, the
/// SCE Γ at |n| = 1 (THEORY.md §1 warns the |n| = 1 modes relax several times slower than
/// 1/Γ₁), capped at half the run.
pub fn burn_in_for(gamma1: f64, dt: f64, steps: u64) -> u64 {
    let want = (20.0 / (gamma1 * dt)).ceil();
    (want.min((steps / 2) as f64)) as u64
}

/// [`burn_in_for`] with Γ₁ from a lattice solve of the mode set.
///
/// # Errors
/// Lattice solver errors.
pub fn default_burn_in(g: f64, modes: ModeKind, n: usize, dt: f64, steps: u64) -> Result<u64> {
    let ms = ModeSet::new(modes, n)?;
    let sol_gamma = crate::lattice::sce_gamma(&crate::model::Model::new(g, ms.clone())?)?;
    Ok(burn_in_for(sol_gamma[ms.index(1, 0)], dt, steps))
}
