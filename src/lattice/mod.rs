//! The discrete self-consistency equation on the integer lattice (`eq:disc integ equ`):
//!
//! ```text
//! Γ_n = g|n|⁴ + ½ Σ_{l ≠ n, l ≠ 0} |l|² |n×l|⁴ / (Γ_l |n − l|⁴),   n, l in the mode set,
//! ```
//!
//! solved per lattice point (no isotropy assumed). [`naive`] is the O(N⁴) oracle, [`fft`] the
//! exact O(N² log N) operator from the kernel's angular harmonics 0, ±2, ±4 (THEORY.md §2),
//! [`solve`] the iterations; the validation of the continuum along rays is
//! [`crate::analysis::rays`].

pub mod fft;
pub mod naive;
pub mod solve;

use crate::error::{Error, Param, Range, Result};
use crate::modes::ModeSet;

/// A lattice problem: coupling and mode set.
#[derive(Debug, Clone, PartialEq)]
pub struct LatticeProblem {
    /// Coupling g ≥ 0.
    pub g: f64,
    /// The modes.
    pub modes: ModeSet,
}

impl LatticeProblem {
    /// Validate g (finite, 0 ≤ g ≤ [`G_MAX`]).
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `g`.
    pub fn new(g: f64, modes: ModeSet) -> Result<Self> {
        if !(g.is_finite() && g >= 0.0) {
            return Err(Error::bad(Param::G, g, Range::FiniteAtLeast(0.0)));
        }
        if g > G_MAX {
            return Err(Error::bad(Param::G, g, Range::Representable { max: G_MAX }));
        }
        Ok(LatticeProblem { g, modes })
    }

    /// The continuum prediction n_max⁴ Γ(|n|/n_max) (THEORY.md §3, §6) on the grid, 0 off the
    /// mode set: the starting guess of the iterations and the reference of
    /// [`crate::analysis::rays`].
    pub fn continuum_gamma(&self) -> Vec<f64> {
        let ex = crate::continuum::ExactGamma::new(self.g, 1.0);
        let nm = self.modes.n_max();
        let mut v = vec![0.0; self.modes.side() * self.modes.side()];
        for (nx, ny) in self.modes.modes() {
            let r = ((nx * nx + ny * ny) as f64).sqrt();
            v[self.modes.index(nx, ny)] = nm.powi(4) * ex.gamma(r / nm);
        }
        v
    }
}

/// The largest coupling the lattice solves, for every N ≤ 16384 alike. At large g,
/// Γ_n ≈ g|n|⁴ ≤ g·n_max⁴ with n_max⁴ ≤ 2.9e17, and the sum's F_l = |l|²/Γ_l ≈ 1/(g|l|²) must
/// stay a normal double (≥ 2.2e-308): g ≤ 1e150 keeps both with a wide margin, while at
/// g = 1e300 Γ overflows from N ≈ 60 on. (Until the exact Γ handled z₁² overflow, its
/// starting guess was ∞ above g ≈ 1.03e154 and the iteration sat at residual 1.)
pub const G_MAX: f64 = 1e150;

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

/// Everything `fvk-sce lattice` reports.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LatticeReport {
    /// Coupling.
    pub g: f64,
    /// Half-width N.
    pub n: usize,
    /// Mode set.
    pub modes: crate::modes::ModeKind,
    /// n_max.
    pub n_max: f64,
    /// Operator applications.
    pub sweeps: usize,
    /// Final residual.
    pub residual: f64,
    /// Solve time, seconds.
    pub seconds: f64,
    /// Γ as `gamma[N+nx][N+ny]`, 0 off the mode set.
    pub gamma: Vec<Vec<f64>>,
    /// Rays.
    pub angles: Vec<crate::analysis::rays::Ray>,
    /// Largest |S/S_continuum − 1| on the rays.
    pub max_rel_dev: f64,
    /// Largest |Γ/continuum − 1| over all modes.
    pub max_rel_dev_all_modes: f64,
    /// The iteration used.
    pub iteration: solve::Iteration,
}

/// Γ_n of the SCE for g on `modes` with the default tolerance (1e-12): the linear part of the
/// exponential integrator, the simulator's stability and burn-in estimates, and its S_sce.
///
/// # Errors
/// As [`solve::solve`].
pub fn sce_gamma(g: f64, modes: &ModeSet) -> Result<Vec<f64>> {
    let problem = LatticeProblem::new(g, modes.clone())?;
    let mut op = fft::FftOperator::new(&problem);
    Ok(solve::solve(
        &problem,
        &mut op,
        solve::LatticeParams::default(),
        std::time::Instant::now(),
    )?
    .gamma)
}

/// The paper's four angles.
pub const PAPER_ANGLES: [f64; 4] = [0.0, 15.0, 30.0, 45.0];

/// Solve the lattice problem with the FFT operator and compare it with the continuum along the
/// paper's rays. The memory need is checked before anything is allocated.
///
/// ```
/// use fvk_sce::{lattice, modes::ModeKind};
/// let r = lattice::run(0.1, ModeKind::Disk, 8, Default::default()).unwrap();
/// assert!(r.residual <= 1e-12 && r.max_rel_dev_all_modes < 0.05);
/// ```
///
/// # Errors
/// [`Error::Invalid`] for bad g, N, tol, or an N whose memory would exceed 80 % of the
/// machine; solver errors.
pub fn run(
    g: f64,
    kind: crate::modes::ModeKind,
    n: usize,
    params: solve::LatticeParams,
) -> Result<LatticeReport> {
    run_observed(g, kind, n, params, &crate::observe::Quiet)
}

/// [`run`], reporting the iteration's sweeps to `obs`.
///
/// # Errors
/// As [`run`].
pub fn run_observed(
    g: f64,
    kind: crate::modes::ModeKind,
    n: usize,
    params: solve::LatticeParams,
    obs: &dyn crate::observe::Observe,
) -> Result<LatticeReport> {
    let start = std::time::Instant::now();
    let modes = ModeSet::new(kind, n)?;
    let problem = LatticeProblem::new(g, modes)?;
    params.validate()?;
    let need = solve_memory_bytes(n, params.depth);
    let have = crate::sysinfo::memory_budget();
    if need > have {
        let mut nmax = n;
        while nmax > 1 && solve_memory_bytes(nmax, params.depth) > have {
            nmax = nmax * 9 / 10;
        }
        return Err(Error::bad(
            Param::N,
            n,
            Range::Memory {
                need_gib: crate::sysinfo::gib(need),
                have_gib: crate::sysinfo::gib(crate::sysinfo::machine_memory()),
                max: nmax,
            },
        ));
    }
    let mut op = fft::FftOperator::new(&problem);
    let sol = solve::solve_observed(&problem, &mut op, params, start, obs)?;
    let cmp = crate::analysis::rays::compare(&problem, &sol, &PAPER_ANGLES)?;
    let side = problem.modes.side();
    Ok(LatticeReport {
        g,
        n,
        modes: kind,
        n_max: problem.modes.n_max(),
        sweeps: sol.sweeps,
        residual: sol.residual,
        seconds: sol.seconds,
        gamma: sol.gamma.chunks(side).map(|c| c.to_vec()).collect(),
        angles: cmp.angles,
        max_rel_dev: cmp.max_rel_dev,
        max_rel_dev_all_modes: cmp.max_rel_dev_all_modes,
        iteration: params.iteration,
    })
}

/// The fitted (A, B) per ray over a range of g: the data of "A(θ), B(θ) against g".
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AbScan {
    /// Half-width N.
    pub n: usize,
    /// Mode set.
    pub modes: crate::modes::ModeKind,
    /// Couplings.
    pub g: Vec<f64>,
    /// Angles, degrees.
    pub degrees: Vec<f64>,
    /// `a[angle][g]`: fitted A.
    #[serde(rename = "A")]
    pub a: Vec<Vec<f64>>,
    /// `b[angle][g]`: fitted B.
    #[serde(rename = "B")]
    pub b: Vec<Vec<f64>>,
    /// The branch's A(g) (NaN beyond the fold).
    #[serde(rename = "A_theory")]
    pub a_theory: Vec<f64>,
    /// The branch's B(g).
    #[serde(rename = "B_theory")]
    pub b_theory: Vec<f64>,
}

/// Solve the lattice at every g and fit each of the paper's rays.
///
/// # Errors
/// As [`run`]; N ≤ 2 has too few points per ray to fit.
pub fn ab_scan(gs: &[f64], kind: crate::modes::ModeKind, n: usize) -> Result<AbScan> {
    let branch = crate::ab::Branch::new()?;
    let mut a = vec![Vec::new(); PAPER_ANGLES.len()];
    let mut b = vec![Vec::new(); PAPER_ANGLES.len()];
    for &g in gs {
        let r = run(g, kind, n, solve::LatticeParams::default())?;
        for (k, ray) in r.angles.iter().enumerate() {
            let f = ray
                .fit
                .ok_or_else(|| Error::bad(Param::N, n, Range::Fit { min: 3 }))?;
            a[k].push(f.a);
            b[k].push(f.b);
        }
    }
    let theory: Vec<(f64, f64)> = gs
        .iter()
        .map(|&g| branch.solve(g).map_or((f64::NAN, f64::NAN), |p| (p.a, p.b)))
        .collect();
    Ok(AbScan {
        n,
        modes: kind,
        g: gs.to_vec(),
        degrees: PAPER_ANGLES.to_vec(),
        a,
        b,
        a_theory: theory.iter().map(|t| t.0).collect(),
        b_theory: theory.iter().map(|t| t.1).collect(),
    })
}
