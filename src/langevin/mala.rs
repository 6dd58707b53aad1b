//! The Metropolis-adjusted Langevin sampler (MALA) of the thermal sheet's Boltzmann weight
//! exp(−2E), E = E₂ + E₄ (THEORY.md §9, §10; docs/theory.md "The thermal sheet's energy"): the
//! exact stationary law of the white-noise equation, sampled with no step bias.
//!
//! Proposal ([`Integrator::Mala`]): the Euler step of the white-noise Langevin equation with a
//! per-mode time step,
//! ξ'_n = ξ_n − dt_n F_n(ξ) + √(dt_n/2)(a + ib), F_n = g|n|⁴ξ_n + N_n(ξ) = ∂E/∂ξ_{−n},
//! dt_n = ε/Γ_n with Γ_n the white first-order SCE (g|n|⁴ in the linear model): a diagonal
//! preconditioner (the mass matrix of MALA) that gives every mode the same step ε in units of
//! its own relaxation time, where the physical dynamics must take dt ≲ 1/max Γ for all.
//! In real coordinates this is x' = x − (h/2)∂_x U + √h ζ for U = 2E with h = dt_n/2, since
//! (∂_x + i∂_y)E = 2F_n. Acceptance: the exact Metropolis–Hastings ratio
//! min(1, e^{−2E(ξ') + 2E(ξ)} q(ξ|ξ')/q(ξ'|ξ)), q(ξ'|ξ) ∝ exp(−Σ_n |ξ'_n − μ_n(ξ)|²/dt_n),
//! μ_n(ξ) = ξ_n − dt_n F_n(ξ). The energy comes from the same transforms as the gradient
//! ([`super::cubic::Cubic::eval_with_energy`]): one cubic evaluation per proposal, reused as the
//! next step's drift when accepted.
//!
//! [`Integrator::MalaExp`] proposes the exponential integrator's step over the same dt_n
//! instead: the Ornstein–Uhlenbeck part around Γ_n exact, μ_n = e^{−ε}ξ_n +
//! ((1 − e^{−ε})/Γ_n)((Γ_n − g|n|⁴)ξ_n − N_n), variance (1 − e^{−2ε})/(2Γ_n). The Gaussian
//! with rates Γ_n is then proposed exactly (in the linear model every proposal is accepted, at
//! any ε), and the acceptance sees only what the SCE's Gaussian misses of exp(−2E).
//!
//! The random stream per step is fixed (two normals per independent mode, then one uniform,
//! accepted or not), so a run resumes bit for bit; the energy and gradient are recomputed from
//! the stored field on load (deterministic).

use super::chain::Chain;
use super::checkpoint::{MhCounts, RunState};
use super::config::{Integrator, SimConfig};
use super::rng::Rng;
use super::stepper::CubicTerm;
use crate::modes::ModeSet;
use rustfft::num_complex::Complex;

type C = Complex<f64>;

/// One run's MALA chain, with its FFT plans and scratch; a step allocates nothing.
pub struct MalaChain {
    cubic: CubicTerm,
    /// Half-spectrum index of each independent mode.
    idx: Vec<usize>,
    /// The conjugate partner's index for k_y = 0 modes (else usize::MAX).
    partner: Vec<usize>,
    /// g|n|⁴ per independent mode.
    lin: Vec<f64>,
    /// The proposal's mean μ_n(ξ) = a_n ξ_n + b_n (s_n ξ_n − N_n(ξ)).
    a: Vec<f64>,
    b: Vec<f64>,
    s: Vec<f64>,
    /// E|ξ'_n − μ_n|²: the proposal's variance per complex mode.
    v: Vec<f64>,
    /// √(v_n/2): its standard deviation per real component.
    sd: Vec<f64>,
    xi: Vec<C>,
    nl: Vec<C>,
    /// E(ξ) of the current state.
    energy: f64,
    prop: Vec<C>,
    nl_prop: Vec<C>,
    linear: bool,
    last_accepted: bool,
    counts: MhCounts,
}

impl std::fmt::Debug for MalaChain {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "MalaChain {{ {:?}, {} modes }}",
            self.cubic,
            self.idx.len()
        )
    }
}

impl MalaChain {
    /// The sampler of `cfg` (an [`super::Integrator::Mala`] configuration; `cfg.dt` is ε) on
    /// the mode set `ms`, with `gamma` the preconditioner Γ_n per independent mode (the SCE's,
    /// as [`super::LangevinSim::linear_part`] plans it), the field at zero.
    pub fn new(cfg: &SimConfig, ms: &ModeSet, gamma: &[f64]) -> Self {
        let cubic = CubicTerm::new(cfg.precision, ms);
        let modes = cubic.half_modes().to_vec();
        let len = cubic.spectrum_len();
        let lin: Vec<f64> = modes
            .iter()
            .map(|&(_, x, y)| cfg.g * ((x * x + y * y) as f64).powi(2))
            .collect();
        let eps = cfg.dt;
        let (mut a, mut b, mut s, mut v) = (vec![], vec![], vec![], vec![]);
        for (&gm, &l) in gamma.iter().zip(&lin) {
            if cfg.integrator == Integrator::MalaExp {
                // The OU part around Γ_n exact over dt_n = ε/Γ_n: decay e^{−ε}, the remainder
                // (Γ_n − g|n|⁴)ξ − N through φ₁ = (1 − e^{−ε})/Γ_n, variance (1 − e^{−2ε})/(2Γ_n).
                a.push((-eps).exp());
                b.push(-(-eps).exp_m1() / gm);
                s.push(gm - l);
                v.push(-(-2.0 * eps).exp_m1() / (2.0 * gm));
            } else {
                // Euler over dt_n = ε/Γ_n: μ = ξ − dt_n(g|n|⁴ξ + N), variance dt_n.
                a.push(1.0);
                b.push(eps / gm);
                s.push(-l);
                v.push(eps / gm);
            }
        }
        let mut c = MalaChain {
            idx: modes.iter().map(|m| m.0).collect(),
            partner: modes
                .iter()
                .map(|&(_, x, y)| {
                    if y == 0 {
                        cubic.index(-x, 0)
                    } else {
                        usize::MAX
                    }
                })
                .collect(),
            lin,
            sd: v.iter().map(|d| (d / 2.0).sqrt()).collect(),
            a,
            b,
            s,
            v,
            xi: vec![C::new(0.0, 0.0); len],
            nl: vec![C::new(0.0, 0.0); len],
            energy: 0.0,
            prop: vec![C::new(0.0, 0.0); len],
            nl_prop: vec![C::new(0.0, 0.0); len],
            linear: cfg.linear,
            last_accepted: false,
            counts: MhCounts::default(),
            cubic,
        };
        c.refresh();
        c
    }

    /// E and N at the current state.
    fn refresh(&mut self) {
        let e4 = if self.linear {
            0.0
        } else {
            self.cubic.eval_with_energy(&self.xi, &mut self.nl)
        };
        self.energy = self.quadratic(&self.xi) + e4;
    }

    /// E₂ = Σ_{one half} g|n|⁴|ξ_n|² of a field.
    fn quadratic(&self, f: &[C]) -> f64 {
        self.idx
            .iter()
            .zip(&self.lin)
            .map(|(&i, l)| l * f[i].norm_sqr())
            .sum()
    }

    /// E(ξ) of the current state.
    pub fn energy(&self) -> f64 {
        self.energy
    }

    /// Proposals and acceptances counted so far (after the burn-in).
    pub fn counts(&self) -> MhCounts {
        self.counts
    }
}

impl Chain for MalaChain {
    fn modes(&self) -> usize {
        self.idx.len()
    }

    fn load(&mut self, st: &RunState) {
        for (j, &(re, im)) in st.xi.iter().enumerate() {
            let i = self.idx[j];
            self.xi[i] = C::new(f64::from_bits(re), f64::from_bits(im));
            if self.partner[j] != usize::MAX {
                self.xi[self.partner[j]] = self.xi[i].conj();
            }
        }
        self.counts = st.mh.unwrap_or_default();
        self.refresh();
    }

    fn store(&self, st: &mut RunState) {
        st.xi = self
            .idx
            .iter()
            .map(|&i| (self.xi[i].re.to_bits(), self.xi[i].im.to_bits()))
            .collect();
        st.mh = Some(self.counts);
    }

    fn step(&mut self, rng: &mut Rng) -> bool {
        // Forward: ξ' = μ(ξ) + sd·z, so |ξ' − μ(ξ)|²/v = |z|²/2.
        let mut forward = 0.0;
        for j in 0..self.idx.len() {
            let i = self.idx[j];
            let z = C::new(rng.normal(), rng.normal());
            forward += 0.5 * z.norm_sqr();
            let x = self.xi[i];
            let mu = x * self.a[j] + (x * self.s[j] - self.nl[i]) * self.b[j];
            self.prop[i] = mu + z * self.sd[j];
            if self.partner[j] != usize::MAX {
                self.prop[self.partner[j]] = self.prop[i].conj();
            }
        }
        let e4 = if self.linear {
            0.0
        } else {
            self.cubic.eval_with_energy(&self.prop, &mut self.nl_prop)
        };
        let energy = self.quadratic(&self.prop) + e4;
        // Reverse: |ξ − μ(ξ')|²/v.
        let mut reverse = 0.0;
        for j in 0..self.idx.len() {
            let i = self.idx[j];
            let y = self.prop[i];
            let mu = y * self.a[j] + (y * self.s[j] - self.nl_prop[i]) * self.b[j];
            reverse += (self.xi[i] - mu).norm_sqr() / self.v[j];
        }
        let log_alpha = -2.0 * (energy - self.energy) - reverse + forward;
        let u = rng.uniform();
        // A non-finite proposal (log α NaN or −∞) is rejected.
        self.last_accepted = u.ln() < log_alpha;
        if self.last_accepted {
            std::mem::swap(&mut self.xi, &mut self.prop);
            std::mem::swap(&mut self.nl, &mut self.nl_prop);
            self.energy = energy;
        }
        self.energy.is_finite()
    }

    #[inline]
    fn observed(&self, j: usize) -> C {
        self.xi[self.idx[j]]
    }

    #[inline]
    fn observed_pair(&self, j: usize) -> (C, C) {
        let x = self.xi[self.idx[j]];
        (x, x)
    }

    fn sampled(&mut self) {
        self.counts.proposed += 1;
        self.counts.accepted += u64::from(self.last_accepted);
    }
}
