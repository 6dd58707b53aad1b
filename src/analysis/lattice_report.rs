//! What `fvk-sce lattice` reports: the lattice SCE solved ([`crate::lattice`]) and read against
//! the continuum along the paper's rays ([`super::rays`]), and the fitted (A, B) per ray over a
//! range of g. The solver module stays below this one: it knows nothing of rays or fits.

use crate::error::{Error, Param, Range, Result};
use crate::lattice::{solve, Closure, LatticeProblem, PAPER_ANGLES};
use crate::modes::ModeSet;
use crate::theory::Theory;

/// Everything `fvk-sce lattice` reports.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct LatticeReport {
    /// Coupling.
    pub g: f64,
    /// Half-width N.
    pub n: usize,
    /// Mode set.
    pub modes: crate::modes::ModeKind,
    /// The noise.
    pub noise: crate::model::Noise,
    /// The closure solved (THEORY.md §9 for "screened").
    pub closure: Closure,
    /// Out-of-plane components d_c of the screened closure (absent from the JSON when 1).
    #[serde(skip_serializing_if = "is_one")]
    pub components: f64,
    /// n_max.
    pub n_max: f64,
    /// Operator applications.
    pub sweeps: usize,
    /// Sweeps of the first-order solve the screened closure started from (0 for the first order).
    pub start_sweeps: usize,
    /// Final residual.
    pub residual: f64,
    /// The residual the solve stopped at or below: the tolerance, or the iteration's rounding
    /// where that was larger and the tolerance was not asked for exactly.
    pub target: f64,
    /// Whether that was the rounding (above the tolerance).
    pub at_rounding: bool,
    /// Solve time, seconds.
    pub seconds: f64,
    /// Γ as `gamma[N+nx][N+ny]`, 0 off the mode set (the dynamic closure's initial rate
    /// D_n/(2S_n)).
    pub gamma: Vec<Vec<f64>>,
    /// S_n = D_n/(2Γ_n) in the layout of `gamma` (the dynamic closure's C_n(0)).
    #[serde(rename = "S")]
    pub s: Vec<Vec<f64>>,
    /// The dynamic closure's rates per mode (absent for the other closures).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rates: Option<Rates>,
    /// The dynamic closure's C_n(t) and R_n(t) for the modes asked for.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub traces: Vec<Trace>,
    /// The dynamic closure's whole solution.
    #[serde(skip)]
    pub dynamic: Option<Box<crate::lattice::dynamic::DynamicSolution>>,
    /// Rays.
    pub angles: Vec<crate::analysis::rays::Ray>,
    /// Largest |S/S_continuum − 1| on the rays.
    pub max_rel_dev: f64,
    /// Largest |Γ/continuum − 1| over all modes.
    pub max_rel_dev_all_modes: f64,
    /// The iteration used.
    pub iteration: solve::Iteration,
}

/// Solve the lattice problem with the FFT operator and compare it with the continuum along the
/// paper's rays. The memory need is checked before anything is allocated.
///
/// ```
/// use fvk_sce::{analysis::lattice_report, model::Model, modes::{ModeKind, ModeSet}};
/// let model = Model::new(0.1, ModeSet::new(ModeKind::Disk, 8).unwrap()).unwrap();
/// let r = lattice_report::run(&model, Default::default()).unwrap();
/// assert!(r.residual <= 1e-12 && r.max_rel_dev_all_modes < 0.05);
/// ```
///
/// # Errors
/// [`Error::Invalid`] for bad tol, or an N whose memory would exceed 80 % of the machine;
/// solver errors.
pub fn run(model: &LatticeProblem, params: solve::LatticeParams) -> Result<LatticeReport> {
    run_with(
        model,
        Closure::First,
        params,
        &Theory::new()?,
        &crate::observe::Quiet,
    )
}

/// [`run`] for `closure` with the command's [`Theory`] (built once), reporting the iteration's
/// sweeps to `obs` (for the screened closure, the first order's sweeps and then its own).
///
/// # Errors
/// As [`run`]; a screened iteration that fails names itself and what it reached.
pub fn run_with(
    model: &LatticeProblem,
    closure: Closure,
    params: solve::LatticeParams,
    theory: &Theory,
    obs: &dyn crate::observe::Observe,
) -> Result<LatticeReport> {
    run_with_components(model, closure, params, 1.0, theory, obs)
}

/// [`run_with`] with d_c = `components` out-of-plane components (the screened closure's bubble
/// carries d_c, [`crate::lattice::solve_with_components`]).
///
/// # Errors
/// As [`run_with`]; a bad d_c names `components`.
pub fn run_with_components(
    model: &LatticeProblem,
    closure: Closure,
    params: solve::LatticeParams,
    components: f64,
    theory: &Theory,
    obs: &dyn crate::observe::Observe,
) -> Result<LatticeReport> {
    let start = std::time::Instant::now();
    params.validate()?;
    let n = model.modes.n;
    let sol =
        crate::lattice::solve_with_components(model, closure, params, components, start, obs)?;
    let cmp = super::rays::compare_with(model, &sol, &PAPER_ANGLES, theory)?;
    let side = model.modes.side();
    Ok(LatticeReport {
        g: model.g,
        n,
        modes: model.modes.kind,
        noise: model.noise,
        closure: sol.closure,
        components,
        n_max: model.modes.n_max(),
        sweeps: sol.sweeps,
        start_sweeps: sol.start_sweeps,
        residual: sol.residual,
        target: sol.target,
        at_rounding: sol.closure != Closure::Dynamic && sol.target > params.tol,
        seconds: sol.seconds,
        gamma: sol.gamma.chunks(side).map(|c| c.to_vec()).collect(),
        s: s_grid(model, &sol.gamma),
        rates: sol.dynamic.as_deref().map(|d| Rates {
            initial: mode_grid(model, d, |i| d.initial_rate[i]),
            inv_tau: mode_grid(model, d, |i| d.inv_tau[i]),
            half: mode_grid(model, d, |i| d.half_rate[i]),
            non_exponentiality: mode_grid(model, d, |i| d.non_exponentiality(i)),
        }),
        traces: Vec::new(),
        dynamic: sol.dynamic,
        angles: cmp.angles,
        max_rel_dev: cmp.max_rel_dev,
        max_rel_dev_all_modes: cmp.max_rel_dev_all_modes,
        iteration: params.iteration,
    })
}

/// The dynamic closure's rates, each in the layout of [`LatticeReport::gamma`] (0 off the
/// mode set).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Rates {
    /// The initial rate −C_n'(0⁺)/S_n = D_n/(2S_n).
    pub initial: Vec<Vec<f64>>,
    /// 1/τ_n, τ_n = ∫_0^∞ C_n dt / S_n.
    pub inv_tau: Vec<Vec<f64>>,
    /// ln 2/t½, C_n(t½) = S_n/2.
    pub half: Vec<Vec<f64>>,
    /// initial/inv_tau − 1 = D_n τ_n/(2S_n) − 1 (THEORY.md §7): 0 for one exponential.
    pub non_exponentiality: Vec<Vec<f64>>,
}

/// C_n(t) and R_n(t) of one mode on the dynamic closure's time grid.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Trace {
    /// The mode (nx, ny).
    pub n: (i64, i64),
    /// Times.
    pub t: Vec<f64>,
    /// C_n(t).
    #[serde(rename = "C")]
    pub c: Vec<f64>,
    /// R_n(t).
    #[serde(rename = "R")]
    pub r: Vec<f64>,
}

/// The grid of S_n = D_n/(2Γ_n) (0 off the mode set) in rows of `side`.
fn s_grid(model: &LatticeProblem, gamma: &[f64]) -> Vec<Vec<f64>> {
    let ms = &model.modes;
    let mut s = vec![0.0; gamma.len()];
    for (x, y) in ms.modes() {
        let i = ms.index(x, y);
        s[i] = model.weight(x, y) / (2.0 * gamma[i]);
    }
    s.chunks(ms.side()).map(|c| c.to_vec()).collect()
}

/// Per-mode values of the dynamic solution on the report's grid.
fn mode_grid(
    model: &LatticeProblem,
    d: &crate::lattice::dynamic::DynamicSolution,
    f: impl Fn(usize) -> f64,
) -> Vec<Vec<f64>> {
    let ms = &model.modes;
    let mut v = vec![0.0; ms.side() * ms.side()];
    for (i, &(x, y)) in d.modes.iter().enumerate() {
        v[ms.index(x, y)] = f(i);
    }
    v.chunks(ms.side()).map(|c| c.to_vec()).collect()
}

impl LatticeReport {
    /// The dynamic closure's C_n(t), R_n(t) for `modes` from its solution.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `trace` for a mode outside the mode set, or for any mode if
    /// the closure is not the dynamic one.
    pub fn with_traces(mut self, modes: &[(i64, i64)]) -> Result<Self> {
        let Some(d) = self.dynamic.take() else {
            return match modes.first() {
                Some(n) => Err(Error::bad(
                    Param::Trace,
                    format!("{},{}", n.0, n.1),
                    Range::DynamicOnly,
                )),
                None => Ok(self),
            };
        };
        for &n in modes {
            let i = d.modes.iter().position(|&m| m == n).ok_or_else(|| {
                Error::bad(Param::Trace, format!("{},{}", n.0, n.1), Range::InModeSet)
            })?;
            self.traces.push(Trace {
                n,
                t: d.times.clone(),
                c: d.c_row(i).to_vec(),
                r: d.r_row(i).to_vec(),
            });
        }
        self.dynamic = Some(d);
        Ok(self)
    }
}

fn is_one(x: &f64) -> bool {
    x.to_bits() == 1f64.to_bits()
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

/// Solve the lattice at every g and fit each of the paper's rays, with the command's `theory`.
///
/// # Errors
/// As [`run`]; N ≤ 2 has too few points per ray to fit.
pub fn ab_scan(
    gs: &[f64],
    kind: crate::modes::ModeKind,
    n: usize,
    theory: &Theory,
) -> Result<AbScan> {
    let ms = ModeSet::new(kind, n)?;
    let mut a = vec![Vec::new(); PAPER_ANGLES.len()];
    let mut b = vec![Vec::new(); PAPER_ANGLES.len()];
    for &g in gs {
        let model = LatticeProblem::new(g, ms.clone())?;
        let r = run_with(
            &model,
            Closure::First,
            solve::LatticeParams::default(),
            theory,
            &crate::observe::Quiet,
        )?;
        for (k, ray) in r.angles.iter().enumerate() {
            let f = ray
                .fit
                .ok_or_else(|| Error::bad(Param::N, n, Range::Fit { min: 3 }))?;
            a[k].push(f.a);
            b[k].push(f.b);
        }
    }
    let ab: Vec<(f64, f64)> = gs.iter().map(|&g| theory.ab_or_nan(g)).collect();
    Ok(AbScan {
        n,
        modes: kind,
        g: gs.to_vec(),
        degrees: PAPER_ANGLES.to_vec(),
        a,
        b,
        a_theory: ab.iter().map(|t| t.0).collect(),
        b_theory: ab.iter().map(|t| t.1).collect(),
    })
}
