//! Stabilised Leimkuhler–Matthews steps (`rock`, `exp-rock`): s Chebyshev stages per step, s
//! chosen from a measured spectral radius, so the step is not limited by the drift's stiffness.
//!
//! The step is SK-ROCK (Abdulle, Almuslimani, Vilmart, SIAM/ASA JUQ 6, 937 (2018)) without
//! damping (η = 0: ω₀ = 1, ω₁ = 1/s², every T_j(ω₀) = 1), on a diagonally preconditioned drift
//! F = P·f, f = −g|n|⁴ξ − N(ξ), with the noise Q (variance w(n)·h·P per mode) and the
//! Leimkuhler–Matthews sample of the next step's noise:
//!
//! ```text
//! x_k = y_k + Q_k/(2s)                                   (the sample)
//! K₁  = x_k + (h/s²) F(x_k) + Q_k/(2s)
//! K_j = (2h/s²) F(K_{j−1}) + 2K_{j−1} − K_{j−2},  K₀ = y_k,  j = 2 … s
//! y_{k+1} = K_s
//! ```
//!
//! On a linear mode f = −λξ (p = hPλ) this is y_{k+1} = R y_k + S Q_k with R = T_s(1 − p/s²)
//! and S = (1 − p/(2s²)) U_{s−1}(1 − p/s²)/s, and the Pell identity T² − (x² − 1)U² = 1 makes
//! Var x = |S|²w hP/(1 − R²) + w hP/(4s²) = w/(2λ) exactly, for every p in (0, 2s²): the
//! stationary variance is exact at any stable step (tests/langevin.rs). Without the sample's
//! Q_k/(2s) (plain SK-ROCK) it is (1 − p/(2s²)) of it; with damping η > 0 the stability
//! polynomial no longer satisfies the identity and the variance has holes where U_{s−1}
//! vanishes (0.11 of the exact at p ≈ 5 for η = 0.05, docs/benchmarks.md), which is why η = 0.
//! For s = 1 the step is Leimkuhler–Matthews itself.
//!
//! * `rock`: P = 1, the physical mobility; the stages cover the spectrum of −hJ, s ≈ √(hλ_max/2).
//! * `exp-rock`: P per mode from the SCE Γ_n such that T_s(1 − hPΓ/s²) = e^{−hΓ}
//!   (`set_stages`): a lone mode of rate Γ then has the exact OU transition and
//!   variance for every s, s = 1 is exp-lm (exp-lm is lm preconditioned by
//!   P = (1 − e^{−hΓ})/(hΓ)), and hPΓ < π²/8 however large hΓ, so the preconditioned spectrum
//!   stays bounded (by about the largest eigenvalue of −J over Γ): a few stages for any step.
//!   Modes with hΓ ≪ 1 keep the physical mobility; faster ones relax at their exact rate on
//!   the diagonal, with the off-diagonal coupling slowed by P.
//!
//! The stage count: s = ⌈√(1.25 ρ/2)⌉ with ρ the spectral radius of (hP)^{1/2}(−J)(hP)^{1/2}
//! (similar to −hPJ; J symmetric, the drift being a gradient), from 12 power iterations with
//! J·v by a one-sided directional difference of `Cubic::eval` (its error is of relative order
//! 1e-3, the step's). Estimated before the first step, at steps 1, 2, 4, … up to [`PERIOD`] (the
//! stiffness grows as the field does), then every [`PERIOD`] steps; the estimate depends only on
//! the state, and the stage count in force travels in the checkpoint ([`RockState`]), so a
//! resumed run continues bit for bit.

use super::rng::Rng;
use rustfft::num_complex::Complex;
use serde::{Deserialize, Serialize};

type C = Complex<f64>;

/// Steps between two estimates of the spectral radius (after the first [`PERIOD`] steps).
pub const PERIOD: u64 = 128;
/// Power iterations per estimate.
pub const ITERATIONS: usize = 12;
/// The stages cover `SAFETY` × the estimated radius: power iteration approaches it from below.
pub const SAFETY: f64 = 1.25;
/// The most stages a step takes (the radius of a field about to blow up can be anything).
pub const MAX_STAGES: usize = 200;

/// The stage count in force and the last radius estimate, as a checkpoint keeps them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct RockState {
    /// Stages of the current step.
    pub stages: u32,
    /// The last estimate of ρ(−hPJ), as f64 bits.
    pub rho: u64,
}

/// The stages for a spectral radius ρ of −hPJ: the smallest s with 2s² ≥ `SAFETY`·ρ.
pub fn stages_for(rho: f64) -> usize {
    if !(rho.is_finite() && rho > 0.0) {
        return if rho.is_finite() { 1 } else { MAX_STAGES };
    }
    ((SAFETY * rho / 2.0).sqrt().ceil() as usize).clamp(1, MAX_STAGES)
}

/// One run's stabilised stepper: per-mode constants, stage buffers, the radius estimate.
#[derive(Debug)]
pub(crate) struct Rock {
    /// Half-spectrum index of each independent mode, and its k_y = 0 partner (or usize::MAX).
    idx: Vec<usize>,
    partner: Vec<usize>,
    /// g|n|⁴ per independent mode.
    lin: Vec<f64>,
    /// hΓ_n per mode for `exp-rock` (P is matched to the stage count), else empty (P = 1).
    h_gamma: Vec<f64>,
    /// w(n) per mode.
    weight: Vec<f64>,
    /// h·P per mode.
    hp: Vec<f64>,
    /// √(hP) (the symmetric form of the power iteration).
    sqrt_hp: Vec<f64>,
    /// √(w hP/2): Q's standard deviation per real component.
    amp: Vec<f64>,
    stages: usize,
    rho: f64,
    /// Steps done (the estimate's schedule).
    step: u64,
    dt: f64,
    /// Whether the stage count in force came from a checkpoint or an estimate.
    known: bool,
    km1: Vec<C>,
    km2: Vec<C>,
    /// The power iteration's vector per mode and its perturbed field.
    u: Vec<C>,
    pert: Vec<C>,
    nl0: Vec<C>,
}

impl Rock {
    /// The constants for modes (idx, partner, |n|², w(n)) with step `dt` and linear part
    /// `gamma` (the SCE Γ_n for `exp-rock`; `None` for `rock`, P = 1).
    pub(crate) fn new(
        idx: Vec<usize>,
        partner: Vec<usize>,
        n2_w: &[(f64, f64)],
        g: f64,
        dt: f64,
        gamma: Option<&[f64]>,
        len: usize,
    ) -> Self {
        let z = C::new(0.0, 0.0);
        let k = n2_w.len();
        let mut r = Rock {
            idx,
            partner,
            lin: n2_w.iter().map(|&(n2, _)| g * n2 * n2).collect(),
            h_gamma: gamma.map_or(Vec::new(), |gm| gm.iter().map(|&l| l * dt).collect()),
            weight: n2_w.iter().map(|&(_, w)| w).collect(),
            sqrt_hp: vec![0.0; k],
            hp: vec![dt; k],
            amp: vec![0.0; k],
            stages: 1,
            rho: 0.0,
            step: 0,
            dt,
            known: false,
            km1: vec![z; len],
            km2: vec![z; len],
            u: vec![z; n2_w.len()],
            pert: vec![z; len],
            nl0: vec![z; len],
        };
        r.set_stages(1, dt);
        r
    }

    /// Set the stage count, and the preconditioner and noise that go with it. For `exp-rock`,
    /// hPΓ = s²(1 − cos(arccos(e^{−hΓ})/s)), the point where T_s(1 − hPΓ/s²) = e^{−hΓ}: the
    /// lone mode's transition is then the exact OU one for every s (s = 1: hP = (1 − e^{−hΓ})/Γ,
    /// exp-lm's), and hPΓ ≤ s²(1 − cos(π/(2s))) < π²/8 however large hΓ.
    fn set_stages(&mut self, s: usize, dt: f64) {
        self.stages = s;
        let sf = s as f64;
        for j in 0..self.hp.len() {
            if let Some(&hg) = self.h_gamma.get(j) {
                if hg > 0.0 {
                    let pt = if s == 1 {
                        -(-hg).exp_m1()
                    } else {
                        // 1 − cos θ = 2 sin²(θ/2), accurate for small θ.
                        2.0 * sf * sf * ((-hg).exp().acos() / (2.0 * sf)).sin().powi(2)
                    };
                    self.hp[j] = pt / hg * dt;
                }
            }
            self.sqrt_hp[j] = self.hp[j].sqrt();
            self.amp[j] = (self.weight[j] * self.hp[j] / 2.0).sqrt();
        }
    }

    /// Stages of the next step.
    pub(crate) fn stages(&self) -> usize {
        self.stages
    }

    /// The last estimate of ρ(−hPJ).
    pub(crate) fn rho(&self) -> f64 {
        self.rho
    }

    /// Continue from a run's step and stored stage count (`None`: estimate before the next
    /// step).
    pub(crate) fn load(&mut self, step: u64, st: Option<RockState>) {
        self.step = step;
        match st {
            Some(r) => {
                self.set_stages((r.stages as usize).clamp(1, MAX_STAGES), self.dt);
                self.rho = f64::from_bits(r.rho);
                self.known = true;
            }
            None => self.known = false,
        }
    }

    /// What a checkpoint keeps.
    pub(crate) fn state(&self) -> RockState {
        RockState {
            stages: self.stages as u32,
            rho: self.rho.to_bits(),
        }
    }

    fn due(&self) -> bool {
        let k = self.step;
        !self.known || k.is_multiple_of(PERIOD) || (k < PERIOD && k.is_power_of_two())
    }

    /// The independent modes' values `x` into the half spectrum `v`, the k_y = 0 partners
    /// their conjugates.
    pub(crate) fn spread(&self, x: &[C], v: &mut [C]) {
        for (&i, &x) in self.idx.iter().zip(x) {
            v[i] = x;
        }
        self.mirror(v);
    }

    /// The independent modes' values of the half spectrum `v` into `x`.
    pub(crate) fn gather(&self, v: &[C], x: &mut [C]) {
        for (&i, x) in self.idx.iter().zip(x) {
            *x = v[i];
        }
    }

    fn mirror(&self, v: &mut [C]) {
        for (j, &p) in self.partner.iter().enumerate() {
            if p != usize::MAX {
                v[p] = v[self.idx[j]].conj();
            }
        }
    }

    /// ρ of (hP)^{1/2}(−J)(hP)^{1/2} at the field `xi` by power iteration from a fixed start
    /// (so the estimate is a function of the field alone), and the stage count from it.
    fn estimate(&mut self, cubic: &mut dyn FnMut(&[C], &mut [C]), xi: &[C], linear: bool) {
        let norm = |v: &[C]| v.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
        let mut start = Rng::new(0x05ee_d0f5_ca1e);
        for u in self.u.iter_mut() {
            *u = C::new(start.normal(), start.normal());
        }
        let base: f64 = self
            .idx
            .iter()
            .map(|&i| xi[i].norm_sqr())
            .sum::<f64>()
            .sqrt();
        if !linear {
            cubic(xi, &mut self.nl0);
        }
        self.pert.copy_from_slice(xi);
        let mut rho = 0.0;
        for _ in 0..ITERATIONS {
            let un = norm(&self.u);
            if un == 0.0 || !un.is_finite() {
                break;
            }
            // v = (hP)^{1/2} u; ε‖v‖ = 1e-3 ‖ξ‖ (1e-6 absolute at ξ = 0, where N(εv)/ε = O(ε²)).
            let vn = self
                .u
                .iter()
                .zip(&self.sqrt_hp)
                .map(|(u, s)| (u * s).norm_sqr())
                .sum::<f64>()
                .sqrt();
            let eps = if base > 0.0 { 1e-3 * base } else { 1e-6 } / vn;
            if !linear {
                for (j, &i) in self.idx.iter().enumerate() {
                    self.pert[i] = xi[i] + self.u[j] * (self.sqrt_hp[j] * eps);
                }
                let mut pert = std::mem::take(&mut self.pert);
                self.mirror(&mut pert);
                cubic(&pert, &mut self.km1);
                self.pert = pert;
            }
            // u' = (hP)^{1/2}(−J)v, −Jv = g|n|⁴v + (N(ξ + εv) − N(ξ))/ε.
            for (j, &i) in self.idx.iter().enumerate() {
                let v = self.u[j] * self.sqrt_hp[j];
                let dn = if linear {
                    C::new(0.0, 0.0)
                } else {
                    (self.km1[i] - self.nl0[i]) / eps
                };
                self.u[j] = (v * self.lin[j] + dn) * self.sqrt_hp[j];
            }
            let n1 = norm(&self.u);
            rho = n1 / un;
            if !(n1 > 0.0 && n1.is_finite()) {
                break;
            }
            for u in self.u.iter_mut() {
                *u /= n1;
            }
        }
        self.rho = rho;
        let s = stages_for(rho);
        if s != self.stages {
            self.set_stages(s, self.dt);
        }
        self.known = true;
    }

    /// One step: `xi` holds y_k and receives y_{k+1}; `point` receives the sample x_k and
    /// `noise` Q_k/s per independent mode (so that x_k = y_k + noise/2, as for lm). `nl` is
    /// scratch for the cubic term. Returns false on blow-up (non-finite or |ξ| > 1e6).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn step(
        &mut self,
        cubic: &mut dyn FnMut(&[C], &mut [C]),
        xi: &mut [C],
        point: &mut [C],
        noise: &mut [C],
        nl: &mut [C],
        rng: &mut Rng,
        linear: bool,
    ) -> bool {
        if self.due() {
            self.estimate(cubic, xi, linear);
        }
        self.step += 1;
        let s = self.stages;
        let inv_s = 1.0 / s as f64;
        let c1 = inv_s * inv_s;
        // Q per mode; `noise` holds Q/s, so that x = y + noise/2 as for lm.
        for (j, &i) in self.idx.iter().enumerate() {
            noise[j] = C::new(rng.normal(), rng.normal()) * (self.amp[j] * inv_s);
            point[i] = xi[i] + noise[j] * 0.5;
        }
        self.mirror(point);
        if !linear {
            cubic(point, nl);
        }
        // K₁ = y + (h/s²)P f(x) + Q/s (x = y + Q/(2s): the drift at the sample); K₀ = y.
        for (j, &i) in self.idx.iter().enumerate() {
            let x = point[i];
            let f = -(x * self.lin[j]) - if linear { C::new(0.0, 0.0) } else { nl[i] };
            self.km2[i] = xi[i];
            self.km1[i] = xi[i] + f * (self.hp[j] * c1) + noise[j];
        }
        let mut km1 = std::mem::take(&mut self.km1);
        let mut km2 = std::mem::take(&mut self.km2);
        for _ in 2..=s {
            self.mirror(&mut km1);
            if !linear {
                cubic(&km1, nl);
            }
            // K_j = (2h/s²)P f(K_{j−1}) + 2K_{j−1} − K_{j−2}, written over K_{j−2}.
            for (j, &i) in self.idx.iter().enumerate() {
                let k = km1[i];
                let f = -(k * self.lin[j]) - if linear { C::new(0.0, 0.0) } else { nl[i] };
                km2[i] = f * (2.0 * self.hp[j] * c1) + k * 2.0 - km2[i];
            }
            std::mem::swap(&mut km1, &mut km2);
        }
        let mut ok = true;
        for &i in &self.idx {
            let v = km1[i];
            ok &= v.re.is_finite() && v.im.is_finite() && v.norm_sqr() < 1e12;
            xi[i] = v;
        }
        self.km1 = km1;
        self.km2 = km2;
        self.mirror(xi);
        ok
    }
}
