//! The dynamic screened closure (THEORY.md §11; derived again in docs/theory.md, "The dynamic
//! closure"): the one-loop self-energy with the screened stress and the full R_n(t), C_n(t), the
//! next-to-leading order of the 2PI 1/d_c expansion in Martin–Siggia–Rose form. Its unknowns are
//! functions of time per mode:
//!
//! ```text
//! R_n(ω) = 1/(−iω + g|n|⁴ + Σ^R_n(ω)),   C_n(ω) = |R_n(ω)|² (D_n + Σ^K_n(ω)),
//! ```
//!
//! with the bubbles and self-energies of [`sums`], solved on a [`grid::TimeGrid`] by [`sweep`]
//! from the screened closure's exponentials. S_n = C_n(0); the initial rate D_n/(2S_n) holds for
//! any C (the Itô identity, THEORY.md §7), and 1/τ_n with τ_n = ∫C_n dt/S_n says how far C_n is
//! from one exponential.
//!
//! Two routes: [`solve`] (the multi-scale [`grid::LogGrid`] with the FFT sums [`sums::FftSums`],
//! for the sheets the simulations reach) and [`solve_dense`] (a uniform grid with every pair
//! summed, [`sums::DirectSums`]: the oracle at N ≤ 4). [`Approximation`] switches parts of the
//! map off, for the checks that pin its factors: no screening gives the first order, the
//! adiabatic limit the screened closure.

pub mod filon;
pub mod grid;
pub mod sums;
pub mod sweep;

use crate::error::{Error, Param, Range, Reached, Result};
use crate::model::Model;
use crate::observe::Observe;
use grid::{LogGrid, Span, TimeGrid, UniformGrid};
use serde::Serialize;
use std::time::Instant;
use sums::{DirectSums, FftSums, Geometry, MomentumSums};

/// The name errors give the iteration.
pub const METHOD: &str = "dynamic closure iteration";

/// Which terms of the map are kept: the full closure, or the limits that pin its factors.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Approximation {
    /// The whole closure.
    #[default]
    Dynamic,
    /// W^R = δ(t)/(|m|⁴ + Π^R(m, ω = 0)), no W^C: the screened closure (THEORY.md §9).
    Adiabatic,
    /// W^R = δ(t)/|m|⁴, no W^C: the first order.
    FirstOrder,
}

/// How the dynamic closure is solved.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DynamicParams {
    /// The log grids' reach and density ([`LogGrid`]; the dense route ignores it).
    #[serde(skip)]
    pub span: Span,
    /// Stop when a sweep changes no R_n(t) by more than `tol` and no C_n(t)/S_n by more than
    /// `tol`.
    pub tol: f64,
    /// Sweep cap.
    pub max_sweeps: usize,
    /// Weight of the new iterate in the damped map G(x) = (1 − a)x + a·T(x) that Anderson
    /// mixing accelerates.
    pub mixing: f64,
    /// Anderson depth (0: the damped iteration alone).
    pub depth: usize,
    /// Which terms are kept.
    pub approximation: Approximation,
}

impl Default for DynamicParams {
    /// tol 1e-9 (S_n is then settled to ~1e-10, far below the grids' 1e-6), 300 sweeps, mixing
    /// 0.7 (the plain map overshoots by ~30 % at small N; 0.7 converges in ~20 sweeps there).
    fn default() -> Self {
        DynamicParams {
            span: Span::default(),
            tol: 1e-9,
            max_sweeps: 300,
            mixing: 0.7,
            depth: 6,
            approximation: Approximation::Dynamic,
        }
    }
}

impl DynamicParams {
    /// Check the ranges.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the parameter.
    pub fn validate(&self) -> Result<()> {
        if !(self.tol.is_finite() && self.tol > 0.0 && self.tol < 1.0) {
            return Err(Error::bad(
                Param::Tol,
                self.tol,
                Range::Open { lo: 0.0, hi: 1.0 },
            ));
        }
        Ok(())
    }
}

/// A solved dynamic closure: per mode (in [`crate::modes::ModeSet::modes`] order) the statics,
/// the rates and the functions of time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DynamicSolution {
    /// The modes.
    pub modes: Vec<(i64, i64)>,
    /// S_n = C_n(0).
    pub s: Vec<f64>,
    /// The initial decay rate −C_n'(0⁺)/S_n = D_n/(2S_n).
    pub initial_rate: Vec<f64>,
    /// 1/τ_n, τ_n = ∫_0^∞ C_n dt / S_n.
    pub inv_tau: Vec<f64>,
    /// ln 2 / t½ with C_n(t½) = S_n/2.
    pub half_rate: Vec<f64>,
    /// The time nodes.
    pub times: Vec<f64>,
    /// R_n(t), `[mode][t]`.
    #[serde(skip)]
    pub r: Vec<f64>,
    /// C_n(t), `[mode][t]`.
    #[serde(skip)]
    pub c: Vec<f64>,
    /// Sweeps done.
    pub sweeps: usize,
    /// Sweeps of the screened solve it started from.
    pub start_sweeps: usize,
    /// The returned iterate's change (the stopping measure of [`DynamicParams::tol`]): the last
    /// sweep's, or the smallest reached where rounding stalled the iteration above `tol`
    /// ([`ROUNDING_FLOOR`]).
    pub residual: f64,
    /// Wall-clock seconds, the start's screened solve included.
    pub seconds: f64,
    /// Time and frequency nodes.
    pub nt: usize,
    /// Frequency nodes.
    pub nw: usize,
}

impl DynamicSolution {
    /// C_n(t)/S_n of mode `i` (its row).
    pub fn c_row(&self, i: usize) -> &[f64] {
        let nt = self.times.len();
        &self.c[i * nt..(i + 1) * nt]
    }

    /// R_n(t) of mode `i`.
    pub fn r_row(&self, i: usize) -> &[f64] {
        let nt = self.times.len();
        &self.r[i * nt..(i + 1) * nt]
    }

    /// |n|² τ_n/(2S_n) − 1 for conserved noise, D_n τ_n/(2S_n) − 1 in general: 0 exactly when
    /// C_n is one exponential (THEORY.md §7).
    pub fn non_exponentiality(&self, i: usize) -> f64 {
        self.initial_rate[i] / self.inv_tau[i] - 1.0
    }
}

/// The per-mode constants of `model`.
fn coefficients(
    model: &Model,
    geo: &Geometry,
    components: f64,
    ap: Approximation,
) -> sweep::Coefficients {
    let n2: Vec<f64> = geo
        .modes
        .iter()
        .map(|&(x, y)| (x * x + y * y) as f64)
        .collect();
    sweep::Coefficients {
        linear: n2.iter().map(|&q| model.g * q * q).collect(),
        noise: n2.iter().map(|&q| model.noise.weight(q)).collect(),
        components,
        approximation: ap,
    }
}

/// The closure solved on `grid` with `sums`, from the exponentials of the rates `start` (per
/// mode): R = e^{−Γt}, C = D/(2Γ) e^{−Γt}.
///
/// # Errors
/// [`Error::NotConverged`] naming [`METHOD`] when a sweep is not finite, the cap is hit, or
/// the change stalls for [`STALL_SWEEPS`] sweeps above [`ROUNDING_FLOOR`] (each with the
/// smallest change reached). A stall at or below the floor returns the best iterate.
#[allow(clippy::too_many_arguments)]
pub fn solve_on(
    model: &Model,
    components: f64,
    grid: &dyn TimeGrid,
    sums: &mut dyn MomentumSums,
    geo: &Geometry,
    start: &[f64],
    params: &DynamicParams,
    clock: Instant,
    obs: &dyn Observe,
) -> Result<DynamicSolution> {
    params.validate()?;
    let coef = coefficients(model, geo, components, params.approximation);
    let t = grid.times().to_vec();
    let nt = t.len();
    let m = geo.modes.len();
    let mut r = vec![0.0; m * nt];
    let mut c = vec![0.0; m * nt];
    for i in 0..m {
        let s = coef.noise[i] / (2.0 * start[i]);
        for j in 0..nt {
            r[i * nt + j] = (-start[i] * t[j]).exp();
            c[i * nt + j] = s * r[i * nt + j];
        }
    }
    let mut ws = sweep::Workspace::new(geo, grid);
    let (mut r1, mut c1) = (vec![0.0; m * nt], vec![0.0; m * nt]);
    let a = params.mixing;
    // Anderson on x = (R, C/S⁰) with S⁰ the start's S per mode, so every entry is O(1).
    let scale: Vec<f64> = (0..m).map(|i| c[i * nt]).collect();
    let mut anderson = crate::numeric::Anderson::new(params.depth);
    // The smallest change so far and the sweep's output that gave it: where rounding keeps the
    // change above `tol` (it wanders between 2e-9 and 3e-8 from sweep ~10 on for white noise at
    // g = 0.01, N = 48), that iterate is the answer.
    let (mut best, mut best_k) = (f64::INFINITY, 0);
    let (mut best_r, mut best_c) = (Vec::new(), Vec::new());
    for k in 1..=params.max_sweeps {
        if obs.interrupted() {
            return Err(Error::Interrupted);
        }
        sweep::sweep(geo, &coef, grid, sums, &mut ws, &r, &c, &mut r1, &mut c1);
        let mut change: f64 = 0.0;
        for i in 0..m {
            let s = c1[i * nt];
            for j in 0..nt {
                let q = i * nt + j;
                change = change
                    .max((r1[q] - r[q]).abs())
                    .max((c1[q] - c[q]).abs() / s);
            }
        }
        obs.sweep(k, change);
        if !change.is_finite() {
            return Err(Error::not_converged(
                METHOD,
                Reached::NonFinite { sweep: k },
            ));
        }
        if change <= params.tol {
            return Ok(finish(geo, &coef, grid, t, r1, c1, k, change, clock));
        }
        if change < best {
            (best, best_k) = (change, k);
            best_r.clone_from(&r1);
            best_c.clone_from(&c1);
        } else if k - best_k >= STALL_SWEEPS {
            if best <= ROUNDING_FLOOR {
                return Ok(finish(geo, &coef, grid, t, best_r, best_c, k, best, clock));
            }
            return Err(Error::not_converged(
                METHOD,
                Reached::Residual {
                    value: best,
                    sweeps: k,
                },
            ));
        }
        if params.depth > 0 {
            let len = m * nt;
            let mut f = nalgebra::DVector::zeros(2 * len);
            let mut gx = nalgebra::DVector::zeros(2 * len);
            for (i, &s0) in scale.iter().enumerate() {
                for j in 0..nt {
                    let q = i * nt + j;
                    let (dr, dc) = (r1[q] - r[q], (c1[q] - c[q]) / s0);
                    f[q] = dr;
                    f[len + q] = dc;
                    gx[q] = r[q] + a * dr;
                    gx[len + q] = c[q] / s0 + a * dc;
                }
            }
            let next = anderson.next(&f, &gx);
            for (i, &s0) in scale.iter().enumerate() {
                for j in 0..nt {
                    let q = i * nt + j;
                    r[q] = next[q];
                    c[q] = next[len + q] * s0;
                }
            }
            continue;
        }
        for q in 0..m * nt {
            r[q] += a * (r1[q] - r[q]);
            c[q] += a * (c1[q] - c[q]);
        }
    }
    Err(Error::not_converged(
        METHOD,
        Reached::Residual {
            value: best,
            sweeps: params.max_sweeps,
        },
    ))
}

/// Sweeps without a new smallest change after which the iteration stops: at its best iterate
/// if that change is at most [`ROUNDING_FLOOR`], else with [`Error::NotConverged`] naming it.
pub const STALL_SWEEPS: usize = 20;

/// The largest smallest change accepted when rounding keeps the iteration from `tol`: a tenth
/// of the log grids' own error (~1e-6 in S_n), so accepting it moves no digit the grids can
/// vouch for.
pub const ROUNDING_FLOOR: f64 = 1e-7;

#[allow(clippy::too_many_arguments)]
fn finish(
    geo: &Geometry,
    coef: &sweep::Coefficients,
    grid: &dyn TimeGrid,
    t: Vec<f64>,
    r: Vec<f64>,
    c: Vec<f64>,
    sweeps: usize,
    residual: f64,
    clock: Instant,
) -> DynamicSolution {
    let nt = t.len();
    let m = geo.modes.len();
    let mut s = vec![0.0; m];
    let mut initial = vec![0.0; m];
    let mut inv_tau = vec![0.0; m];
    let mut half = vec![0.0; m];
    for i in 0..m {
        let row = &c[i * nt..(i + 1) * nt];
        s[i] = row[0];
        initial[i] = coef.noise[i] / (2.0 * s[i]);
        inv_tau[i] = s[i] / grid.integral(row);
        half[i] = std::f64::consts::LN_2 / half_time(&t, row);
    }
    DynamicSolution {
        modes: geo.modes.clone(),
        s,
        initial_rate: initial,
        inv_tau,
        half_rate: half,
        nw: grid.freqs().len(),
        nt,
        times: t,
        r,
        c,
        sweeps,
        start_sweeps: 0,
        residual,
        seconds: clock.elapsed().as_secs_f64(),
    }
}

/// The first t with C(t) = C(0)/2, ln C interpolated linearly between nodes.
fn half_time(t: &[f64], c: &[f64]) -> f64 {
    let target = 0.5 * c[0];
    for j in 1..t.len() {
        if c[j] <= target {
            let (a, b) = (c[j - 1].ln(), c[j].ln());
            let f = (a - target.ln()) / (a - b);
            return t[j - 1] + f * (t[j] - t[j - 1]);
        }
    }
    f64::INFINITY
}

/// The screened closure's Γ per mode of `geo`: the start of the iteration and the rates its
/// grid must resolve.
fn screened_start(model: &Model, components: f64, geo: &Geometry) -> Result<(Vec<f64>, usize)> {
    let sol = super::solve_with_components(
        model,
        super::Closure::Screened,
        super::solve::LatticeParams::default(),
        components,
        Instant::now(),
        &crate::observe::Quiet,
    )?;
    let gamma = geo
        .modes
        .iter()
        .map(|&(x, y)| sol.gamma[model.modes.index(x, y)])
        .collect();
    Ok((gamma, sol.sweeps + sol.start_sweeps))
}

/// The rates the log grid must resolve: the smallest and largest of `start`.
fn rate_range(start: &[f64]) -> (f64, f64) {
    start
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(a, b), &g| (a.min(g), b.max(g)))
}

/// Bytes a dynamic solve of half-width N needs at the default grid density: the FFT sums, the
/// sweep's workspace, the grid's matrices for a grid of [`estimated_nodes`] and the Anderson
/// history at the default depth (two vectors of (R, C) per stored step), beside four (R, C)
/// of the iteration and the best iterate kept for a stall at rounding.
pub fn memory_bytes(n: usize) -> u128 {
    let side = (2 * n + 1) as u128;
    let (m, mm) = (side * side, (4 * n as u128 + 1).pow(2));
    let k = estimated_nodes(n) as u128;
    let depth = DynamicParams::default().depth as u128;
    sums::fft_sums_bytes(n)
        + sweep::workspace_bytes(m as usize, mm as usize, k as usize, k as usize)
        + 24 * k * k
        + 8 * 2 * m * k * (2 * depth + 5)
}

/// An upper estimate of the nodes per grid at half-width N: rates spanning at most
/// 10·n_max⁴ (g|n|⁴ against Γ₁ ≳ 0.1) over the default span's reach.
pub fn estimated_nodes(n: usize) -> usize {
    let s = Span::default();
    let nmax = (2.0f64).sqrt() * n.max(1) as f64;
    let ratio = 10.0 * nmax.powi(4) * s.w_end / s.w_switch;
    (s.per_decade * ratio.log10()).ceil() as usize + 2 * s.per_decade as usize
}

/// The dynamic closure of `model` with d_c = `components`, on the multi-scale grid with the FFT
/// sums, from the screened closure's solution.
///
/// # Errors
/// As [`solve_on`], and the screened solve's errors.
pub fn solve(
    model: &Model,
    components: f64,
    params: &DynamicParams,
    obs: &dyn Observe,
) -> Result<DynamicSolution> {
    let clock = Instant::now();
    let geo = Geometry::new(&model.modes);
    let (start, start_sweeps) = screened_start(model, components, &geo)?;
    let (lo, hi) = rate_range(&start);
    let grid = LogGrid::new(lo, hi, params.span);
    let mut sums = FftSums::new(&geo);
    let mut sol = solve_on(
        model, components, &grid, &mut sums, &geo, &start, params, clock, obs,
    )?;
    sol.start_sweeps = start_sweeps;
    Ok(sol)
}

/// The dense route: a uniform grid of step `h_rel`/max Γ reaching 40/min Γ (rates of the
/// screened start), every pair summed. O(M² T) a sweep: the oracle at N ≤ 4.
///
/// # Errors
/// As [`solve_on`].
pub fn solve_dense(
    model: &Model,
    components: f64,
    h_rel: f64,
    params: &DynamicParams,
) -> Result<DynamicSolution> {
    let clock = Instant::now();
    let geo = Geometry::new(&model.modes);
    let (start, _) = screened_start(model, components, &geo)?;
    let (lo, hi) = rate_range(&start);
    let h = h_rel / hi;
    let len = (params.span.t_end / lo / h).ceil() as usize;
    let grid = UniformGrid::new(h, len);
    let mut sums = DirectSums::new(&geo);
    solve_on(
        model,
        components,
        &grid,
        &mut sums,
        &geo,
        &start,
        params,
        clock,
        &crate::observe::Quiet,
    )
}
