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
//!
//! The closure ([`Closure`]) is a choice of self-energy inside the same iteration: the first
//! order above, or the response-screened SCE of THEORY.md §9 ([`screened`], its oracle
//! [`screened_naive`], the bubble Π in [`bubble`]), whose stress propagator 1/|n−l|⁴ becomes
//! 1/(|n−l|⁴ + Π(n−l)).

pub mod bubble;
pub mod dynamic;
pub mod fft;
pub mod naive;
pub mod screened;
pub mod screened_naive;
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

/// The map T(Γ)_n = g|n|⁴ + ½ Σ …, the right-hand side of `eq:disc integ equ` (or of the
/// screened SCE, THEORY.md §9).
pub trait Operator {
    /// Write T(Γ) into `out` (both on the (2N+1)² grid, entries off the mode set ignored in
    /// `gamma` and set to 0 in `out`).
    fn apply(&mut self, gamma: &[f64], out: &mut [f64]);

    /// An estimate of the largest relative rounding error of the last [`Operator::apply`] over
    /// the modes: what a residual max_n |T(Γ)_n/Γ_n − 1| cannot go below, whatever the
    /// iteration does. 0 for operators that do not estimate it (the direct sums).
    fn rounding(&self) -> f64 {
        0.0
    }

    /// The closure whose right-hand side this is (the iteration's name in errors and its
    /// solution say it).
    fn closure(&self) -> Closure {
        Closure::First
    }
}

/// Which closure of the SCE: the self-energy the lattice iteration uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Closure {
    /// The paper's first order, `eq:disc integ equ`.
    #[default]
    First,
    /// The response-screened SCE (THEORY.md §9): the stress propagator screened by the sheet's
    /// linear response, 1/|m|⁴ → 1/(|m|⁴ + Π(m)).
    Screened,
    /// The dynamic screened closure (THEORY.md §11, [`dynamic`]): the screening and the noise
    /// with their full time dependence; its Γ_n is the initial rate D_n/(2S_n).
    Dynamic,
}

impl Closure {
    /// "first" or "screened", as serialised.
    pub fn name(self) -> &'static str {
        match self {
            Closure::First => "first",
            Closure::Screened => "screened",
            Closure::Dynamic => "dynamic",
        }
    }
}

pub use crate::sysinfo::machine_memory;

/// Bytes a solve of half-width N needs: the FFT operator's arrays plus the iteration's vectors
/// (Anderson history of depth `depth`, Γ, T), all O(N²).
pub fn solve_memory_bytes(n: usize, depth: usize) -> u128 {
    let side = (2 * n + 1) as u128;
    fft::memory_bytes(n) + side * side * 8 * (2 * depth as u128 + 6)
}

/// [`solve_memory_bytes`] for `closure` (the screened one also holds its own operator while the
/// first order's start is solved).
pub fn solve_memory_bytes_with(n: usize, depth: usize, closure: Closure) -> u128 {
    let first = solve_memory_bytes(n, depth);
    match closure {
        Closure::First => first,
        Closure::Screened => first + screened::memory_bytes(n, bubble::Route::for_n(n)),
        Closure::Dynamic => {
            first + screened::memory_bytes(n, bubble::Route::for_n(n)) + dynamic::memory_bytes(n)
        }
    }
}

/// Refuse a solve of half-width `n` whose [`solve_memory_bytes_with`] exceeds this machine's
/// budget ([`crate::sysinfo::check_fits`]), before anything of that size is allocated: every
/// lattice solve goes through it (the `lattice` command, the simulator's SCE, the analysis of a
/// merged checkpoint).
///
/// # Errors
/// [`crate::Error::Invalid`] naming `n`, with the largest N that fits.
pub fn check_memory(n: usize, depth: usize, closure: Closure) -> Result<()> {
    crate::sysinfo::check_fits(crate::error::Param::N, n, |m| {
        solve_memory_bytes_with(m, depth, closure)
    })
}

/// The tolerance of the first-order solve the screened closure starts from (or the asked one,
/// if looser).
pub const START_TOL: f64 = 1e-10;

/// The SCE of `model` with `closure`, solved by the one iteration of [`solve`]: the first order
/// from the continuum guess; the screened closure from the first order's solution to
/// [`START_TOL`] (its sweeps are [`solve::LatticeSolution::start_sweeps`]), with Π by the faster
/// route at this N and, on the FFT route, to the relative accuracy `params.tol` (at least
/// 1e-14).
///
/// # Errors
/// As [`solve::solve`]; a screened failure names the screened iteration.
pub fn solve_with(
    model: &LatticeProblem,
    closure: Closure,
    params: solve::LatticeParams,
    start: std::time::Instant,
    obs: &dyn crate::observe::Observe,
) -> Result<solve::LatticeSolution> {
    solve_with_components(model, closure, params, 1.0, start, obs)
}

/// [`solve_with`] with d_c = `components` out-of-plane components: the screened closure's
/// bubble Π carries the factor d_c (docs/theory.md, "The screened continuum"); the first order
/// does not depend on it.
///
/// # Errors
/// As [`solve_with`]; [`crate::Error::Invalid`] naming `components` unless it is finite and
/// ≥ 1.
pub fn solve_with_components(
    model: &LatticeProblem,
    closure: Closure,
    params: solve::LatticeParams,
    components: f64,
    start: std::time::Instant,
    obs: &dyn crate::observe::Observe,
) -> Result<solve::LatticeSolution> {
    if !(components.is_finite() && components >= 1.0) {
        return Err(crate::Error::bad(
            crate::error::Param::Components,
            components,
            crate::error::Range::FiniteAtLeast(1.0),
        ));
    }
    params.validate()?;
    check_memory(model.modes.n, params.depth, closure)?;
    if closure == Closure::Dynamic {
        return dynamic_solution(model, params, components, start, obs);
    }
    let mut op = fft::FftOperator::new(model);
    if closure == Closure::First {
        return solve::solve_observed(model, &mut op, params, start, obs);
    }
    // The start need not be exact (the screened fixed point lies ~10 % away): 1e-10 saves a
    // few first-order sweeps, and a tolerance the screened iteration cannot reach is then its
    // own failure, not the start's.
    let start_params = solve::LatticeParams {
        tol: params.tol.max(START_TOL),
        ..params
    };
    let first = solve::solve_observed(model, &mut op, start_params, start, obs)?;
    drop(op);
    let mut op = screened::ScreenedOperator::with_route(
        model,
        bubble::Route::for_n(model.modes.n),
        params.tol.max(1e-14),
    )
    .with_pi_scale(components);
    let collapsed = |ratio: Option<f64>, rounding: Option<f64>, sweep: usize| {
        crate::Error::not_converged(
            screened::METHOD,
            crate::error::Reached::Collapsed {
                noise: model.noise,
                g: model.g,
                components,
                ratio,
                rounding,
                sweep,
            },
        )
    };
    // A rounding floor or a non-finite Γ in the screened iteration is its collapse (the
    // baseline iteration collapses the same way as Anderson's).
    use crate::error::Reached;
    let mut sol = match solve::solve_from(model, &mut op, params, &first.gamma, start, obs) {
        Ok(s) => s,
        Err(crate::Error::NotConverged {
            reached: Reached::RoundingFloor {
                rounding, sweep, ..
            },
            ..
        }) => return Err(collapsed(None, Some(rounding), sweep)),
        Err(crate::Error::NotConverged {
            reached: Reached::NonFinite { sweep },
            ..
        }) => return Err(collapsed(None, None, sweep)),
        Err(e) => return Err(e),
    };
    sol.start_sweeps = first.sweeps;
    // Where the screening's equation is nearly scale-free (small g, many components) Γ can
    // drift down uniformly, its residual and rounding staying small: a Γ this far below the
    // first order's is no solution (healthy ones stay above 2.8e-3 of it: N = 8, 16, d_c ≤ 10).
    let ratio = first
        .gamma
        .iter()
        .zip(&sol.gamma)
        .filter(|(f, _)| **f > 0.0)
        .map(|(f, s)| s / f)
        .fold(f64::INFINITY, |m, r| {
            if r.is_nan() || m.is_nan() {
                f64::NAN
            } else {
                m.min(r)
            }
        });
    if ratio.is_nan() || ratio < COLLAPSE_RATIO {
        return Err(collapsed(
            ratio.is_finite().then_some(ratio),
            Some(op.rounding()),
            sol.sweeps,
        ));
    }
    Ok(sol)
}

/// The dynamic closure as a lattice solution: Γ_n is its initial rate D_n/(2S_n) (so S_n =
/// D_n/(2Γ_n) holds as for the other closures), the whole solution beside it. `params.tol`
/// bounds its sweep's change (default [`dynamic::DynamicParams`]'s 1e-9 when the default
/// 1e-12 is passed with `to_rounding`).
fn dynamic_solution(
    model: &LatticeProblem,
    params: solve::LatticeParams,
    components: f64,
    start: std::time::Instant,
    obs: &dyn crate::observe::Observe,
) -> Result<solve::LatticeSolution> {
    let mut dp = dynamic::DynamicParams::default();
    if !params.to_rounding {
        dp.tol = params.tol;
    }
    let sol = dynamic::solve(model, components, &dp, obs)?;
    let ms = &model.modes;
    let mut gamma = vec![0.0; ms.side() * ms.side()];
    for (i, &(x, y)) in sol.modes.iter().enumerate() {
        gamma[ms.index(x, y)] = sol.initial_rate[i];
    }
    Ok(solve::LatticeSolution {
        gamma,
        sweeps: sol.sweeps,
        residual: sol.residual,
        target: dp.tol,
        history: Vec::new(),
        seconds: start.elapsed().as_secs_f64(),
        closure: Closure::Dynamic,
        start_sweeps: sol.start_sweeps,
        dynamic: Some(Box::new(sol)),
    })
}
/// The smallest Γ/Γ_first a screened solution may have (below it Γ has collapsed).
pub const COLLAPSE_RATIO: f64 = 1e-8;

/// Γ_n of `model` with `closure` and the default tolerance (1e-12); `Closure::First` is
/// [`sce_gamma`].
///
/// # Errors
/// As [`solve_with`].
pub fn sce_gamma_with(model: &LatticeProblem, closure: Closure) -> Result<Vec<f64>> {
    Ok(solve_with(
        model,
        closure,
        solve::LatticeParams::default(),
        std::time::Instant::now(),
        &crate::observe::Quiet,
    )?
    .gamma)
}

/// Γ_n of the SCE of `model` with the default tolerance (1e-12): the linear part of the
/// exponential integrator, the simulator's stability and burn-in estimates, and its S_sce.
///
/// # Errors
/// As [`solve::solve`].
pub fn sce_gamma(model: &LatticeProblem) -> Result<Vec<f64>> {
    let params = solve::LatticeParams::default();
    check_memory(model.modes.n, params.depth, Closure::First)?;
    let mut op = fft::FftOperator::new(model);
    Ok(solve::solve(model, &mut op, params, std::time::Instant::now())?.gamma)
}

/// The paper's four angles.
pub const PAPER_ANGLES: [f64; 4] = [0.0, 15.0, 30.0, 45.0];
