//! The discrete self-consistency equation on the integer lattice (`eq:disc integ equ`):
//!
//! ```text
//! Γ_n = g|n|⁴ + ½ Σ_{l ≠ n, l ≠ 0} |l|² |n×l|⁴ / (Γ_l |n − l|⁴),   n, l in the mode set,
//! ```
//!
//! solved per lattice point (no isotropy assumed). [`naive`] is the O(N⁴) oracle, [`fft`] the
//! exact O(N² log N) operator from the kernel's angular harmonics 0, ±2, ±4 (THEORY.md §2),
//! [`solve`] the iterations. The noise enters only through F_l = w_l/Γ_l (w = |l|² conserved, 1
//! white, [`crate::model::Noise`]). The validation of the continuum along rays is
//! [`crate::analysis::rays`], the command's whole report [`crate::analysis::lattice_report`].

pub mod fft;
pub mod naive;
pub mod solve;

use crate::error::Result;

/// A lattice problem: coupling, mode set and noise ([`crate::model::Model`]; `new(g, modes)` is
/// the paper's conserved noise).
pub use crate::model::Model as LatticeProblem;

impl LatticeProblem {
    /// The continuum prediction on the grid, 0 off the mode set: the starting guess of the
    /// iterations and the reference of [`crate::analysis::rays`]. Conserved noise:
    /// n_max⁴ Γ(|n|/n_max) of the exact solution (THEORY.md §3, §6); white noise: the white
    /// continuum in lattice units with cut-off n_max ([`crate::continuum::WhiteGamma`]).
    pub fn continuum_gamma(&self) -> Vec<f64> {
        let nm = self.modes.n_max();
        let gamma: Box<dyn Fn(f64) -> f64> = match self.noise {
            crate::model::Noise::Conserved => {
                let ex = crate::continuum::ExactGamma::new(self.g, 1.0);
                Box::new(move |r| nm.powi(4) * ex.gamma(r / nm))
            }
            crate::model::Noise::White => {
                let w = crate::continuum::WhiteGamma::new(self.g, nm);
                Box::new(move |r| w.gamma(r))
            }
        };
        let mut v = vec![0.0; self.modes.side() * self.modes.side()];
        for (nx, ny) in self.modes.modes() {
            let r = ((nx * nx + ny * ny) as f64).sqrt();
            v[self.modes.index(nx, ny)] = gamma(r);
        }
        v
    }
}

pub use crate::model::G_MAX;

/// The map T(Γ)_n = g|n|⁴ + ½ Σ …, the right-hand side of `eq:disc integ equ`.
pub trait Operator {
    /// Write T(Γ) into `out` (both on the (2N+1)² grid, entries off the mode set ignored in
    /// `gamma` and set to 0 in `out`).
    fn apply(&mut self, gamma: &[f64], out: &mut [f64]);
}

pub use crate::sysinfo::machine_memory;

/// Bytes a solve of half-width N needs: the FFT operator's arrays plus the iteration's vectors
/// (Anderson history of depth `depth`, Γ, T), all O(N²).
pub fn solve_memory_bytes(n: usize, depth: usize) -> u128 {
    let side = (2 * n + 1) as u128;
    fft::memory_bytes(n) + side * side * 8 * (2 * depth as u128 + 6)
}

/// Γ_n of the SCE of `model` with the default tolerance (1e-12): the linear part of the
/// exponential integrator, the simulator's stability and burn-in estimates, and its S_sce.
///
/// # Errors
/// As [`solve::solve`].
pub fn sce_gamma(model: &LatticeProblem) -> Result<Vec<f64>> {
    let mut op = fft::FftOperator::new(model);
    Ok(solve::solve(
        model,
        &mut op,
        solve::LatticeParams::default(),
        std::time::Instant::now(),
    )?
    .gamma)
}

/// The paper's four angles.
pub const PAPER_ANGLES: [f64; 4] = [0.0, 15.0, 30.0, 45.0];
