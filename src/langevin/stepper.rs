//! One run's integrator: the per-mode constants of Euler, exp, lm and exp-lm, the noise on the
//! independent half-modes, and the k_y = 0 mirror. Built once per run; a step allocates nothing.
//!
//! * Euler–Maruyama (the paper's): ξ += dt(−g|n|⁴ξ − N) + |n|√dt (a + ib)/√2 (with white noise
//!   1 in place of |n|, and likewise |n|² → 1 in every amplitude below).
//! * Exponential (`exp`): the linear part is the SCE Γ_n of the same mode set (from the lattice
//!   solver; g|n|⁴ in the linear model), integrated exactly as an Ornstein–Uhlenbeck process, and
//!   the remainder (Γ − g|n|⁴)ξ − N explicitly: ξ ← e^{−Γdt}ξ + ((1 − e^{−Γdt})/Γ)·R +
//!   |n|√((1 − e^{−2Γdt})/(2Γ)) (a + ib)/√2. In the linear model it is exact for any dt.
//! * Leimkuhler–Matthews (`lm`, `exp-lm`): the same drift steps, but the noise of step k enters
//!   half in step k and half in step k + 1, x_{k+1} = x_k + dt f(x_k) + (σ√dt/2)(ζ_k + ζ_{k+1}).
//!   Stored as y_k = x_k − σ√dt ζ_k/2 (so a checkpoint holds one field and resumes exactly), the
//!   drift is evaluated at x_k = y_k + σ√dt ζ_k/2 and the statistics are taken on x_k. For a
//!   linear SDE dx = Jx dt + σ dW its stationary covariance C satisfies
//!   JC + CJ + σσᵀ = (dt/4)[J, [J, C]] + O(dt²), against Euler's −dt·JCJ: the first-order error
//!   is left only where C and J do not commute, and a single mode is exact at any stable dt.
//!   `exp-lm` does the same around the exact OU part: x_k = y_k + c ζ_k,
//!   y_{k+1} = e^{−Γdt}x_k + φ₁·R(x_k) + c ζ_k with c² = |n|²(1 − e^{−Γdt})/(8Γ) per component,
//!   which makes a lone OU mode exact for any dt. Same cost per step as Euler.
//!
//! * `rock`, `exp-rock`: s Chebyshev stages per step with the Leimkuhler–Matthews sample, s
//!   from a measured spectral radius ([`super::rock`], where the step is).
//!
//! The field is stored on the independent modes alone, those with k_y > 0 or (k_y = 0, k_x > 0),
//! in the order of [`Cubic::half_modes`], so that a step's loops run over contiguous arrays; the
//! cubic term takes the k_y = 0 column's k_x < 0 half as their conjugates (copied, never
//! averaged: averaging halves the noise variance there, THEORY.md §1). The stabilised steps keep
//! a half spectrum too, mirrored after every step.

use super::checkpoint::RunState;
use super::config::{Integrator, Precision, SimConfig};
use super::cubic::Cubic;
use super::rng::Rng;
use super::rock::Rock;
use crate::modes::ModeSet;
use rustfft::num_complex::Complex;

type C = Complex<f64>;

/// The cubic term in the configuration's precision (shared with the sampler,
/// [`super::mala`]).
pub(super) enum CubicTerm {
    F64(Cubic<f64>),
    F32(Cubic<f32>),
}

impl CubicTerm {
    /// The term of `precision` on the mode set `ms`.
    pub(super) fn new(precision: Precision, ms: &ModeSet) -> Self {
        match precision {
            Precision::F64 => CubicTerm::F64(Cubic::new(ms)),
            Precision::F32 => CubicTerm::F32(Cubic::with_precision(ms)),
        }
    }

    pub(super) fn eval(&mut self, xi: &[C], out: &mut [C]) {
        match self {
            CubicTerm::F64(c) => c.eval(xi, out),
            CubicTerm::F32(c) => c.eval(xi, out),
        }
    }

    /// N(ξ) of a field on the independent modes, in their order ([`Cubic::eval_modes`]).
    pub(super) fn eval_modes(&mut self, x: &[C], out: &mut [C]) {
        match self {
            CubicTerm::F64(c) => c.eval_modes(x, out),
            CubicTerm::F32(c) => c.eval_modes(x, out),
        }
    }

    /// N(ξ) into `out` and E₄(ξ) ([`Cubic::eval_with_energy`]).
    pub(super) fn eval_with_energy(&mut self, xi: &[C], out: &mut [C]) -> f64 {
        match self {
            CubicTerm::F64(c) => c.eval_with_energy(xi, out),
            CubicTerm::F32(c) => c.eval_with_energy(xi, out),
        }
    }

    pub(super) fn half_modes(&self) -> &[(usize, i64, i64)] {
        match self {
            CubicTerm::F64(c) => c.half_modes(),
            CubicTerm::F32(c) => c.half_modes(),
        }
    }

    pub(super) fn index(&self, kx: i64, ky: i64) -> usize {
        match self {
            CubicTerm::F64(c) => c.index(kx, ky),
            CubicTerm::F32(c) => c.index(kx, ky),
        }
    }

    pub(super) fn spectrum_len(&self) -> usize {
        match self {
            CubicTerm::F64(c) => c.spectrum_len(),
            CubicTerm::F32(c) => c.spectrum_len(),
        }
    }
}

impl std::fmt::Debug for CubicTerm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CubicTerm::F64(c) => c.fmt(f),
            CubicTerm::F32(c) => c.fmt(f),
        }
    }
}

/// An integrator for one run of a [`super::LangevinSim`], with its FFT plans and scratch.
pub struct Stepper {
    cubic: CubicTerm,
    lin: Vec<f64>,
    decay: Vec<f64>,
    phi1: Vec<f64>,
    amp: Vec<f64>,
    /// The state per independent mode (for Lm y_k = x_k − noise_k/2), the sample (for Lm the
    /// point x_k = y_k + noise/2 at which the drift is evaluated) and N there: kept on the
    /// independent modes alone, so that a step reads and writes them in order.
    state: Vec<C>,
    sample: Vec<C>,
    nl: Vec<C>,
    /// Lm: this step's noise per independent mode.
    noise: Vec<C>,
    /// The stabilised steps' field, sample and scratch on the half spectrum (empty for the
    /// other integrators).
    xi: Vec<C>,
    point: Vec<C>,
    nl_full: Vec<C>,
    linear: bool,
    dt: f64,
    g: f64,
    integrator: Integrator,
    /// The stabilised steps' constants and stage buffers (rock, exp-rock).
    rock: Option<Rock>,
}

impl std::fmt::Debug for Stepper {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Stepper {{ {:?}, {:?} }}", self.integrator, self.cubic)
    }
}

impl Stepper {
    /// The integrator of `cfg` on mode set `ms` (the configuration's), with the field at zero;
    /// `gamma` is the linear part per independent mode (g|n|⁴, or the SCE Γ_n for exp and
    /// exp-lm), as [`super::LangevinSim::linear_part`] plans it. The ensemble builds one per
    /// run ([`super::LangevinSim::stepper`]); the stepper knows nothing of the ensemble.
    pub fn new(cfg: &SimConfig, ms: &ModeSet, gamma: &[f64]) -> Self {
        let cubic = CubicTerm::new(cfg.precision, ms);
        let modes = cubic.half_modes().to_vec();
        let dt = cfg.dt;
        let mut s = Stepper {
            lin: modes
                .iter()
                .map(|&(_, x, y)| cfg.g * ((x * x + y * y) as f64).powi(2))
                .collect(),
            decay: Vec::new(),
            phi1: Vec::new(),
            amp: Vec::new(),
            state: vec![C::new(0.0, 0.0); modes.len()],
            sample: vec![C::new(0.0, 0.0); modes.len()],
            nl: vec![C::new(0.0, 0.0); modes.len()],
            noise: vec![C::new(0.0, 0.0); modes.len()],
            xi: Vec::new(),
            point: Vec::new(),
            nl_full: Vec::new(),
            linear: cfg.linear,
            dt,
            g: cfg.g,
            integrator: cfg.integrator,
            rock: None,
            cubic,
        };
        for (j, &(_, x, y)) in modes.iter().enumerate() {
            // The noise's variance per step is w(n)·dt: w = |n|² conserved, 1 white.
            let n2 = cfg.noise.weight((x * x + y * y) as f64);
            match cfg.integrator {
                // A sampler configuration is advanced by `MalaChain`; a stepper built from one
                // steps as Euler (the sampler's proposal without the acceptance).
                Integrator::Euler | Integrator::Lm | Integrator::Mala | Integrator::MalaExp => {
                    s.decay.push(1.0);
                    s.phi1.push(dt);
                    s.amp.push((n2 * dt / 2.0).sqrt());
                }
                Integrator::Exp => {
                    let gm = gamma[j];
                    let e = (-gm * dt).exp();
                    // (1 − e^{−Γdt})/Γ and (1 − e^{−2Γdt})/(2Γ) via exp_m1 for small Γdt.
                    s.decay.push(e);
                    s.phi1.push(-(-gm * dt).exp_m1() / gm);
                    s.amp
                        .push((n2 * -(-2.0 * gm * dt).exp_m1() / (2.0 * gm) / 2.0).sqrt());
                }
                Integrator::Rock | Integrator::ExpRock => {}
                Integrator::ExpLm => {
                    // With x = y + c·ζ and y' = a·x + c·ζ (a = e^{−Γdt}), Var x = 2c²/(1 − a) per
                    // component; c² = |n|²(1 − a)/(8Γ) makes it the exact |n|²/(4Γ). `amp` is 2c.
                    let gm = gamma[j];
                    s.decay.push((-gm * dt).exp());
                    s.phi1.push(-(-gm * dt).exp_m1() / gm);
                    s.amp.push((n2 * -(-gm * dt).exp_m1() / (2.0 * gm)).sqrt());
                }
            }
        }
        if cfg.integrator.stabilised() {
            let len = s.cubic.spectrum_len();
            s.xi = vec![C::new(0.0, 0.0); len];
            s.point = vec![C::new(0.0, 0.0); len];
            s.nl_full = vec![C::new(0.0, 0.0); len];
            let n2_w: Vec<(f64, f64)> = modes
                .iter()
                .map(|&(_, x, y)| {
                    let n2 = (x * x + y * y) as f64;
                    (n2, cfg.noise.weight(n2))
                })
                .collect();
            let exp = cfg.integrator.exponential().then_some(gamma);
            // Half-spectrum index of each independent mode, and of the conjugate partner of
            // the k_y = 0 ones (else usize::MAX).
            let partner = modes
                .iter()
                .map(|&(_, x, y)| {
                    if y == 0 {
                        s.cubic.index(-x, 0)
                    } else {
                        usize::MAX
                    }
                })
                .collect();
            s.rock = Some(Rock::new(
                modes.iter().map(|m| m.0).collect(),
                partner,
                &n2_w,
                cfg.g,
                dt,
                exp,
                s.xi.len(),
            ));
            return s;
        }
        if cfg.integrator.exponential() {
            // The remainder is (Γ − g|n|⁴)ξ − N: store Γ − g|n|⁴ in `lin` with the opposite sign.
            for (j, l) in s.lin.iter_mut().enumerate() {
                *l -= gamma[j];
            }
        }
        s
    }

    /// Number of independent modes.
    pub fn modes(&self) -> usize {
        self.state.len()
    }

    /// Take the field of a run's state.
    pub fn load(&mut self, st: &RunState) {
        for (x, &(re, im)) in self.state.iter_mut().zip(&st.xi) {
            *x = C::new(f64::from_bits(re), f64::from_bits(im));
        }
        if let Some(r) = self.rock.as_mut() {
            r.spread(&self.state, &mut self.xi);
            r.load(st.step, st.rock);
        }
    }

    /// Put the field into a run's state.
    pub fn store(&self, st: &mut RunState) {
        st.xi = self
            .state
            .iter()
            .map(|x| (x.re.to_bits(), x.im.to_bits()))
            .collect();
        st.rock = self.rock.as_ref().map(|r| r.state());
    }

    /// The stabilised steps' stage count and last spectral-radius estimate of −hPJ
    /// ([`super::rock`]); `None` for the other integrators.
    pub fn stages(&self) -> Option<(usize, f64)> {
        self.rock.as_ref().map(|r| (r.stages(), r.rho()))
    }

    /// The sample of independent mode `j` after a step: the state, or for Lm the point x_k of
    /// the step just taken (its y_k is not a sample of the process).
    #[inline]
    pub fn observed(&self, j: usize) -> C {
        self.samples()[j]
    }

    /// The samples of all independent modes after a step ([`Self::observed`]).
    #[inline]
    pub fn samples(&self) -> &[C] {
        if self.integrator.split_noise() {
            &self.sample
        } else {
            &self.state
        }
    }

    /// The pair the correlator takes after a step: (sample x_k, x_k) for Euler and exp; for
    /// Lm and exp-lm (sample x_k, state y_k = x_k − noise_k/2). In the linear model
    /// y_{k+1} = ρ y_k + (1 + ρ)c ζ_k, so Re⟨x_{k+j} conj y_k⟩ = ρ^j Var y exactly, while the
    /// samples' own correlation is ρ^{j−1}(1 + ρ)/2 · Var x for j ≥ 1: an offset of
    /// (1 − ρ)/(2ρ) ≈ Γdt/2 that the cross-correlation, normalised at lag 0, does not have.
    #[inline]
    pub fn observed_pair(&self, j: usize) -> (C, C) {
        if self.integrator.split_noise() {
            let x = self.sample[j];
            (x, x - self.noise[j] * 0.5)
        } else {
            (self.state[j], self.state[j])
        }
    }

    /// The state ξ_n of independent mode `j` (for Lm the stored y_k, not a sample).
    pub fn state(&self, j: usize) -> C {
        self.state[j]
    }

    /// |D_n|² per independent mode at the current state, D_n = −g|n|⁴ξ_n − N_n(ξ) the drift of
    /// `eq:fvk fourier dmnless` (for Lm at the stored y_k). For the Euler chain's exact identity
    /// (S_n − C_n(dt))/dt = |n|²/2 + (dt/2)⟨|D_n|²⟩ (THEORY.md §7). Costs one cubic evaluation.
    pub fn drift_sq(&mut self) -> Vec<f64> {
        let mut nl = vec![C::new(0.0, 0.0); self.state.len()];
        if !self.linear {
            self.cubic.eval_modes(&self.state, &mut nl);
        }
        let gamma = self.lin_g();
        (self.state.iter().zip(&nl).zip(&gamma))
            .map(|((&x, &nl), &g)| (x * (-g) - nl).norm_sqr())
            .collect()
    }

    /// g|n|⁴ per independent mode (what `lin` holds before the exponential integrators'
    /// shift).
    fn lin_g(&self) -> Vec<f64> {
        let m = self.cubic.half_modes();
        let g = self.g;
        m.iter()
            .map(|&(_, x, y)| g * ((x * x + y * y) as f64).powi(2))
            .collect()
    }

    /// One Leimkuhler–Matthews step in the variables y_k = x_k − noise_k/2:
    /// x_k = y_k + noise_k/2, y_{k+1} = x_k + dt f(x_k) + noise_k/2 (Lm), or with the linear
    /// part Γ exact, y_{k+1} = e^{−Γdt}x_k + φ₁·((Γ − g|n|⁴)x_k − N(x_k)) + noise_k/2 (ExpLm).
    fn step_lm(&mut self, rng: &mut Rng) -> bool {
        let (noise, sample, state, amp) =
            (&mut self.noise, &mut self.sample, &self.state, &self.amp);
        rng.normal_pairs(state.len(), |j, a, b| {
            noise[j] = C::new(a, b) * amp[j];
            sample[j] = state[j] + noise[j] * 0.5;
        });
        if !self.linear {
            // In the linear model `nl` stays zero.
            self.cubic.eval_modes(&self.sample, &mut self.nl);
        }
        let mut ok = true;
        for (((y, &x), (&nl, &noise)), ((&decay, &lin), &phi1)) in
            (self.state.iter_mut().zip(&self.sample))
                .zip(self.nl.iter().zip(&self.noise))
                .zip(self.decay.iter().zip(&self.lin).zip(&self.phi1))
        {
            let new = x * decay + (x * (-lin) - nl) * phi1 + noise * 0.5;
            ok &= new.re.is_finite() && new.im.is_finite() && new.norm_sqr() < 1e12;
            *y = new;
        }
        ok
    }

    /// One step. Returns false on blow-up (non-finite or |ξ| > 1e6).
    pub fn step(&mut self, rng: &mut Rng) -> bool {
        if let Some(r) = self.rock.as_mut() {
            let cubic = &mut self.cubic;
            let ok = r.step(
                &mut |a, b| cubic.eval(a, b),
                &mut self.xi,
                &mut self.point,
                &mut self.noise,
                &mut self.nl_full,
                rng,
                self.linear,
            );
            r.gather(&self.xi, &mut self.state);
            r.gather(&self.point, &mut self.sample);
            return ok;
        }
        if self.integrator.split_noise() {
            return self.step_lm(rng);
        }
        if !self.linear {
            self.cubic.eval_modes(&self.state, &mut self.nl);
        }
        let mut ok = true;
        let (state, nl, lin, decay, phi1, amp) = (
            &mut self.state,
            &self.nl,
            &self.lin,
            &self.decay,
            &self.phi1,
            &self.amp,
        );
        let (integrator, dt) = (self.integrator, self.dt);
        rng.normal_pairs(state.len(), |j, a, b| {
            let (x, nl) = (state[j], nl[j]);
            let noise = C::new(a, b) * amp[j];
            let new = match integrator {
                // −g|n|⁴ξ − N
                Integrator::Euler | Integrator::Mala | Integrator::MalaExp => {
                    x + (x * (-lin[j]) - nl) * dt + noise
                }
                // e^{−Γdt}ξ + φ₁((Γ − g|n|⁴)ξ − N) + noise; lin holds g|n|⁴ − Γ.
                Integrator::Exp => x * decay[j] + (x * (-lin[j]) - nl) * phi1[j] + noise,
                Integrator::Lm | Integrator::ExpLm => unreachable!("split-noise steps in step_lm"),
                Integrator::Rock | Integrator::ExpRock => unreachable!("stabilised steps in rock"),
            };
            ok &= new.re.is_finite() && new.im.is_finite() && new.norm_sqr() < 1e12;
            state[j] = new;
        });
        ok
    }
}
