//! The model every solver shares: the coupling g, the noise and the mode set (THEORY.md §1, §10),
//! one plain value validated once. The lattice SCE, both closures, the simulator, the sampler,
//! the validity map and the analysis take it by reference, so "the same configuration" is one
//! comparison.

use crate::error::{Error, Param, Range, Result};
use crate::modes::ModeSet;
use serde::{Deserialize, Serialize};

/// The forcing's spectrum: ⟨η_n(t) conj η_n(t')⟩ = w(n) δ(t − t') with w(n) = |n|² (conserved,
/// the paper's) or 1 (white: the thermal sheet, whose stationary law is ∝ exp(−2E), THEORY.md
/// §10).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Noise {
    /// w(n) = |n|²: the paper's conserved noise.
    #[default]
    Conserved,
    /// w(n) = 1: white (thermal) noise.
    White,
}

impl Noise {
    /// The noise strength w(n) of a mode with |n|² = `n2`.
    #[inline]
    pub fn weight(self, n2: f64) -> f64 {
        match self {
            Noise::Conserved => n2,
            Noise::White => 1.0,
        }
    }

    /// The SCE's structure factor S_n = w(n)/(2Γ_n) (`eq:2pt 0 order` for conserved noise).
    #[inline]
    pub fn s_of_gamma(self, n2: f64, gamma: f64) -> f64 {
        self.weight(n2) / (2.0 * gamma)
    }

    /// "conserved" or "white", as serialised.
    pub fn name(self) -> &'static str {
        match self {
            Noise::Conserved => "conserved",
            Noise::White => "white",
        }
    }

    /// Whether this is the paper's conserved noise (which configurations leave out of their
    /// JSON, so that those made before the choice existed keep their serialised form).
    pub fn is_conserved(&self) -> bool {
        *self == Noise::Conserved
    }
}

/// The largest coupling the lattice solves, for every N ≤ 16384 alike. At large g,
/// Γ_n ≈ g|n|⁴ ≤ g·n_max⁴ with n_max⁴ ≤ 2.9e17, and the sum's F_l = w_l/Γ_l ≥ 1/(g|l|⁴) must
/// stay a normal double (≥ 2.2e-308): g ≤ 1e150 keeps both with a wide margin, while at
/// g = 1e300 Γ overflows from N ≈ 60 on.
pub const G_MAX: f64 = 1e150;

/// Coupling, noise and mode set.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// Coupling g ≥ 0.
    pub g: f64,
    /// The modes.
    pub modes: ModeSet,
    /// The forcing's spectrum.
    pub noise: Noise,
}

impl Model {
    /// The paper's model (conserved noise) with g validated (finite, 0 ≤ g ≤ [`G_MAX`]).
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `g`.
    pub fn new(g: f64, modes: ModeSet) -> Result<Self> {
        Self::with_noise(g, modes, Noise::Conserved)
    }

    /// [`Model::new`] on the mode set of `kind` and half-width `n`.
    ///
    /// # Errors
    /// An invalid g or N.
    pub fn of(g: f64, kind: crate::modes::ModeKind, n: usize) -> Result<Self> {
        Self::new(g, ModeSet::new(kind, n)?)
    }

    /// [`Model::new`] with the given noise.
    ///
    /// # Errors
    /// As [`Model::new`].
    pub fn with_noise(g: f64, modes: ModeSet, noise: Noise) -> Result<Self> {
        if !(g.is_finite() && g >= 0.0) {
            return Err(Error::bad(Param::G, g, Range::FiniteAtLeast(0.0)));
        }
        if g > G_MAX {
            return Err(Error::bad(Param::G, g, Range::Representable { max: G_MAX }));
        }
        Ok(Model { g, modes, noise })
    }

    /// w(n) of mode (x, y).
    #[inline]
    pub fn weight(&self, x: i64, y: i64) -> f64 {
        self.noise.weight((x * x + y * y) as f64)
    }

    /// The linear model's exact S_n = w(n)/(2g|n|⁴) (an Ornstein–Uhlenbeck process per mode).
    pub fn linear_s(&self, x: i64, y: i64) -> f64 {
        let n2 = (x * x + y * y) as f64;
        self.noise.weight(n2) / (2.0 * self.g * n2 * n2)
    }
}
