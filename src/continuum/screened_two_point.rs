//! The two-point approximation of the screened continuum (conserved noise, docs/theory.md
//! "The screened two-point approximation"): the paper's `eq:ODE sol` with the screened small-q law,
//!
//! ```text
//! Γ(q) ≈ q⁴ √C (A − ln q)^β (1 + Bq),   β = 2/(4 + d_c)   (Λ = 1),
//! ```
//!
//! β from the law Γ ≈ q⁴ α [ln(1/q) + t₀]^{2/(4+d_c)}, C and A its amplitude and shift, B the
//! paper's correction at q = Λ. The first order fixes A, B from Γ′(Λ) = 4g and its ODE at Λ; the
//! screened equation has no ODE (T is a 2-D integral), so the three constants are fixed by
//! collocation: the screened equation Γ = T(Γ) holds exactly at q/Λ = 1 (the boundary), 1/2 and
//! 1/8 (the lattice's band [1/8, 3/4] spanned evenly in ln q). Newton on (ln C, A, B) with a
//! forward-difference Jacobian, each residual one sweep of [`ScreenedMap`] (a grid to q = 1e-3:
//! T at q ≥ 1/8 depends on Γ below it only through integrals that converge like q⁴ there).

use super::screened::{ScreenedGamma, ScreenedMap, ScreenedProblem};
use crate::error::{Error, Param, Range, Reached, Result};
use crate::model::Noise;
use serde::Serialize;

/// Where the screened equation is imposed, in q/Λ.
pub const COLLOCATION: [f64; 3] = [1.0, 0.5, 0.125];

/// The collocation map's grid: its smallest q (C, A, B within 1e-7 relative of a grid to 1e-6, g = 0 and 0.5).
const MAP_Q_MIN: f64 = 1e-3;
/// Newton stops when max |ln T − ln Γ| at the collocation points is below this.
const NEWTON_TOL: f64 = 1e-10;
/// Newton's iteration cap.
const NEWTON_CAP: usize = 40;
/// The name errors give this solver.
pub const METHOD: &str = "screened two-point Newton";

/// The constants of the screened two-point approximation at one g.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScreenedTwoPoint {
    /// Coupling g.
    pub g: f64,
    /// Out-of-plane components d_c.
    pub components: f64,
    /// The small-q exponent β = 2/(4 + d_c) of (A − ln q).
    pub beta: f64,
    /// The amplitude C (the first order's is 3π/4 with β = 1/2).
    pub c: f64,
    /// The shift A.
    pub a: f64,
    /// The correction B at q = Λ.
    pub b: f64,
}

impl ScreenedTwoPoint {
    /// ln Γ at ln q = `t` ≤ 0 (Λ = 1).
    pub fn ln_gamma(&self, t: f64) -> f64 {
        4.0 * t + 0.5 * self.c.ln() + self.beta * (self.a - t).ln() + (self.b * t.exp()).ln_1p()
    }

    /// Γ(q) with cut-off `cutoff`: Γ_Λ(q) = Γ₁(q/Λ) (conserved noise is self-similar).
    pub fn gamma(&self, q: f64, cutoff: f64) -> f64 {
        self.ln_gamma((q / cutoff).ln()).exp()
    }
}

/// A root of the collocation equations with what Newton reached.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScreenedRoot {
    /// The constants.
    pub constants: ScreenedTwoPoint,
    /// max |ln T − ln Γ| at the collocation points.
    pub residual: f64,
    /// det of the Jacobian in (ln C, A, B) at the root: its sign flips at a fold.
    pub det_jacobian: f64,
    /// Newton iterations.
    pub iterations: usize,
}

/// The screened constants against g: one collocation map, reused for every g.
pub struct ScreenedBranch {
    map: ScreenedMap,
    components: f64,
    beta: f64,
    ln_q: [f64; 3],
}

impl ScreenedBranch {
    /// The branch for `components` out-of-plane fields (conserved noise).
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `--components` when d_c < 1 or not finite.
    pub fn new(components: f64) -> Result<Self> {
        let mut p = ScreenedProblem::new(0.0, Noise::Conserved);
        p.components = components;
        p.q_min = MAP_Q_MIN;
        Ok(ScreenedBranch {
            map: ScreenedMap::new(p)?,
            components,
            beta: 2.0 / (4.0 + components),
            ln_q: COLLOCATION.map(f64::ln),
        })
    }

    fn constants(&self, g: f64, x: &[f64; 3]) -> ScreenedTwoPoint {
        ScreenedTwoPoint {
            g,
            components: self.components,
            beta: self.beta,
            c: x[0].exp(),
            a: x[1],
            b: x[2],
        }
    }

    /// The collocation residuals of the constants `x` = (ln C, A, B) at coupling `g`.
    fn residual(&self, g: f64, x: &[f64; 3]) -> Option<[f64; 3]> {
        if !(x[1] > 0.0 && x[2] > -1.0 && x.iter().all(|v| v.is_finite()) && g.is_finite()) {
            return None;
        }
        let tp = self.constants(g, x);
        let r = self.map.residual_at(g, &|t| tp.ln_gamma(t), &self.ln_q);
        let out = [r[0], r[1], r[2]];
        out.iter().all(|v| v.is_finite()).then_some(out)
    }

    /// Damped Newton on `eval` from `y`, with a forward-difference Jacobian: the root, its
    /// residual, det J and the iterations; `None` where it stalls.
    #[allow(clippy::type_complexity)]
    fn newton(
        eval: &dyn Fn(&[f64; 3]) -> Option<[f64; 3]>,
        mut y: [f64; 3],
    ) -> std::result::Result<([f64; 3], f64, f64, usize), ([f64; 3], Option<f64>)> {
        let norm = |r: &[f64; 3]| r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let Some(mut r) = eval(&y) else {
            return Err((y, None));
        };
        for it in 0..=NEWTON_CAP {
            let mut j = nalgebra::Matrix3::zeros();
            for k in 0..3 {
                let mut yp = y;
                let h = 1e-6 * (1.0 + y[k].abs());
                yp[k] += h;
                let Some(rp) = eval(&yp) else {
                    return Err((y, None));
                };
                for i in 0..3 {
                    j[(i, k)] = (rp[i] - r[i]) / h;
                }
            }
            if norm(&r) <= NEWTON_TOL {
                return Ok((y, norm(&r), j.determinant(), it));
            }
            let Some(d) = j.lu().solve(&nalgebra::Vector3::from(r)) else {
                return Err((y, None));
            };
            let mut lam = 1.0;
            loop {
                let yn = [y[0] - lam * d[0], y[1] - lam * d[1], y[2] - lam * d[2]];
                if let Some(rn) = eval(&yn) {
                    if norm(&rn) < norm(&r) {
                        y = yn;
                        r = rn;
                        break;
                    }
                }
                lam *= 0.5;
                if lam < 1e-3 {
                    return Err((y, Some(lam * d.norm())));
                }
            }
        }
        Err((y, None))
    }

    fn failure(g: f64, a: f64, b: f64, last_step: Option<f64>) -> Error {
        Error::not_converged(METHOD, Reached::Newton { a, b, g, last_step })
    }

    /// The root at `g` by damped Newton from `start` (default: the g = 0 neighbourhood,
    /// C = 1.4, A = 0.1 + g/2, B = −0.2).
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `--g` for g < 0 or not finite; [`Error::NotConverged`] when
    /// Newton stalls (beyond the fold there is no root).
    pub fn solve(&self, g: f64, start: Option<&ScreenedTwoPoint>) -> Result<ScreenedRoot> {
        if !(g.is_finite() && g >= 0.0) {
            return Err(Error::bad(Param::G, g, Range::FiniteAtLeast(0.0)));
        }
        let y0 = match start {
            Some(s) => [s.c.ln(), s.a, s.b],
            None => [1.4f64.ln(), 0.1 + 0.5 * g, -0.2],
        };
        match Self::newton(&|x| self.residual(g, x), y0) {
            Ok((x, residual, det_jacobian, iterations)) => Ok(ScreenedRoot {
                constants: self.constants(g, &x),
                residual,
                det_jacobian,
                iterations,
            }),
            Err((x, last)) => Err(Self::failure(g, x[1], x[2], last)),
        }
    }

    /// The root with A fixed and g free, from `start`: on the branch g(A) is smooth through
    /// the fold, where the root in g ceases to exist. Its `det_jacobian` (of the equations in
    /// (ln C, A, B) at this g) is NaN: [`ScreenedBranch::fold`] computes it once, for the fold.
    ///
    /// # Errors
    /// [`Error::NotConverged`] when Newton stalls.
    pub fn solve_at_a(&self, a: f64, start: &ScreenedTwoPoint) -> Result<ScreenedRoot> {
        let eval = |y: &[f64; 3]| self.residual(y[2], &[y[0], a, y[1]]);
        match Self::newton(&eval, [start.c.ln(), start.b, start.g]) {
            Ok((y, residual, _, iterations)) => {
                let x = [y[0], a, y[1]];
                Ok(ScreenedRoot {
                    constants: self.constants(y[2], &x),
                    residual,
                    det_jacobian: f64::NAN,
                    iterations,
                })
            }
            Err((y, last)) => Err(Self::failure(y[2], a, y[1], last)),
        }
    }

    /// The root at `g` from `start` (or the default start), else from each fit of the form
    /// through the screened continuum's own Γ at this g and d_c ([`super::screened_fit`]),
    /// solved here on the map's grid only when the first Newton fails. The default start is
    /// made near g = 0 at d_c = 1; with many components the roots lie elsewhere, or nowhere.
    ///
    /// # Errors
    /// As [`ScreenedBranch::solve`]; [`Reached::NoCollocationRoot`] when no start converges;
    /// the screened continuum's own failure.
    pub fn solve_or_fit(&self, g: f64, start: Option<&ScreenedTwoPoint>) -> Result<ScreenedRoot> {
        match self.solve(g, start) {
            Err(Error::NotConverged { .. }) => {
                let mut p = ScreenedProblem::new(g, Noise::Conserved);
                p.components = self.components;
                p.q_min = MAP_Q_MIN;
                let sol = ScreenedGamma::solve(p)?;
                self.root_from_fits(g, &|t| sol.ln_gamma(t.exp()))
            }
            other => other,
        }
    }

    /// The root at `g` from each fit of the form through exp(`ln_gamma`(ln q)).
    fn root_from_fits(&self, g: f64, ln_gamma: &dyn Fn(f64) -> f64) -> Result<ScreenedRoot> {
        let fits = super::screened_fit::fits(g, self.components, ln_gamma);
        fits.iter()
            .find_map(|f| self.solve(g, Some(f)).ok())
            .ok_or_else(|| {
                Error::not_converged(
                    METHOD,
                    Reached::NoCollocationRoot {
                        g,
                        components: self.components,
                        representable: !fits.is_empty(),
                    },
                )
            })
    }

    /// The root at g = 0.7, continued from g = 0 in eight steps.
    fn climb_from_zero(&self) -> Result<ScreenedRoot> {
        let mut last = self.solve(0.0, None)?;
        for k in 1..=8 {
            last = self.solve(0.7 * k as f64 / 8.0, Some(&last.constants))?;
        }
        Ok(last)
    }

    /// Where the branch does not reach down to g = 0 (d_c ≳ 4.5: the form cannot pass through
    /// the screened Γ there): a root at g = 0.5 (else 0.3, 0.7, 0.1), continued up to g = 0.7
    /// in steps of 0.05 while roots exist.
    fn climb_from_middle(&self) -> Result<ScreenedRoot> {
        let mut first_error = None;
        for g0 in [0.5, 0.3, 0.7, 0.1] {
            match self.solve_or_fit(g0, None) {
                Ok(mut last) => {
                    let mut g = g0;
                    while g < 0.7 {
                        g = (g + 0.05).min(0.7);
                        match self.solve(g, Some(&last.constants)) {
                            Ok(r) => last = r,
                            Err(_) => break,
                        }
                    }
                    return Ok(last);
                }
                Err(e) => {
                    first_error.get_or_insert(e);
                }
            }
        }
        Err(first_error.expect("four couplings tried"))
    }

    /// The fold where the branch from g = 0 ends: the maximum of g(A), bracketed by steps of
    /// 0.02 in A from the root at g = 0.7 (where the branch does not reach g = 0, from the
    /// highest root below 0.7 that continuation from g = 0.5 finds) and refined by golden
    /// section to 1e-6 in A (g to ~1e-12 there, where g(A) is flat).
    ///
    /// # Errors
    /// [`Error::NotConverged`] when a root on the way is not found or no maximum is bracketed
    /// by A = 3.
    pub fn fold(&self) -> Result<ScreenedRoot> {
        let last = match self.climb_from_zero() {
            Ok(r) => r,
            Err(_) => self.climb_from_middle()?,
        };
        let mut pts = vec![last];
        while pts.len() < 3 || pts[pts.len() - 1].constants.g > pts[pts.len() - 2].constants.g {
            let prev = pts[pts.len() - 1];
            if prev.constants.a > 3.0 {
                return Err(Self::failure(
                    prev.constants.g,
                    prev.constants.a,
                    prev.constants.b,
                    None,
                ));
            }
            pts.push(self.solve_at_a(prev.constants.a + 0.02, &prev.constants)?);
        }
        let k = pts.len();
        let (mut lo, mut hi) = (pts[k - 3], pts[k - 1]);
        let phi = 0.5 * (5f64.sqrt() - 1.0);
        let mut x1 = self.solve_at_a(
            hi.constants.a - phi * (hi.constants.a - lo.constants.a),
            &pts[k - 2].constants,
        )?;
        let mut x2 = self.solve_at_a(
            lo.constants.a + phi * (hi.constants.a - lo.constants.a),
            &x1.constants,
        )?;
        while hi.constants.a - lo.constants.a > 1e-6 {
            if x1.constants.g > x2.constants.g {
                hi = x2;
                x2 = x1;
                x1 = self.solve_at_a(
                    hi.constants.a - phi * (hi.constants.a - lo.constants.a),
                    &x2.constants,
                )?;
            } else {
                lo = x1;
                x1 = x2;
                x2 = self.solve_at_a(
                    lo.constants.a + phi * (hi.constants.a - lo.constants.a),
                    &x1.constants,
                )?;
            }
        }
        let mut top = if x1.constants.g > x2.constants.g {
            x1
        } else {
            x2
        };
        // The determinant only at the fold, not at every step of the search that found it.
        let c = top.constants;
        top.det_jacobian = Self::newton(&|x| self.residual(c.g, x), [c.c.ln(), c.a, c.b])
            .map(|r| r.2)
            .unwrap_or(f64::NAN);
        Ok(top)
    }

    /// The roots at increasing `gs` (sorted here), each Newton started from the previous root;
    /// an entry is the error where there is none (past the fold).
    pub fn trace(&self, gs: &[f64]) -> Vec<(f64, Result<ScreenedRoot>)> {
        let mut order: Vec<f64> = gs.to_vec();
        order.sort_by(f64::total_cmp);
        let mut last: Option<ScreenedTwoPoint> = None;
        order
            .into_iter()
            .map(|g| {
                let r = self.solve_or_fit(g, last.as_ref());
                if let Ok(root) = &r {
                    last = Some(root.constants);
                }
                (g, r)
            })
            .collect()
    }
}

/// The screened two-point approximation of `g` on its own: Newton from the default start, and
/// where that stalls continued from g = 0 in steps of ≤ 0.25.
///
/// # Errors
/// As [`ScreenedBranch::solve`] (past the fold, g ≈ 0.883 at d_c = 1, there is no root).
pub fn screened_two_point(g: f64, components: f64) -> Result<ScreenedTwoPoint> {
    let br = ScreenedBranch::new(components)?;
    if let Ok(r) = br.solve(g, None) {
        return Ok(r.constants);
    }
    let steps = (g / 0.25).ceil().max(1.0) as usize;
    let mut last = None;
    for k in 1..=steps {
        let gk = g * k as f64 / steps as f64;
        last = Some(br.solve(gk, last.as_ref())?.constants);
    }
    Ok(last.expect("at least one step"))
}

/// [`screened_two_point`] beside the screened continuum solution `sol` of the same g and d_c:
/// where Newton stalls from its own starts, it starts from the form fitted through `sol`
/// ([`super::screened_fit`]). Where there is no root, why, in words: past the branch's fold
/// (found only then), or a Γ the form cannot represent.
///
/// # Errors
/// The reason there is no two-point form here.
pub fn screened_two_point_beside(
    g: f64,
    components: f64,
    sol: &ScreenedGamma,
) -> std::result::Result<ScreenedTwoPoint, String> {
    let first = match screened_two_point(g, components) {
        Ok(tp) => return Ok(tp),
        Err(e @ Error::Invalid { .. }) => return Err(e.to_string()),
        Err(e) => e,
    };
    let br = ScreenedBranch::new(components).map_err(|e| e.to_string())?;
    match br.root_from_fits(g, &|t| sol.ln_gamma(t.exp())) {
        Ok(r) => Ok(r.constants),
        // The form passes through this Γ but the equations have no root: past the fold is the
        // telling reason where it holds (the fold only now: it costs seconds).
        Err(Error::NotConverged {
            reached:
                reached @ Reached::NoCollocationRoot {
                    representable: true,
                    ..
                },
            ..
        }) => match br.fold() {
            Ok(f) if g > f.constants.g => Err(format!(
                "g = {} is past the branch's fold at g = {:.6} (d_c = {})",
                crate::error::Short(g),
                f.constants.g,
                crate::error::Short(components)
            )),
            _ => Err(reached.to_string()),
        },
        Err(Error::NotConverged { reached, .. }) => Err(reached.to_string()),
        Err(_) => Err(first.to_string()),
    }
}

/// max over `points` log-spaced q ∈ [`q_min`, 1] of |approximation/solution − 1|.
pub fn max_rel_err(tp: &ScreenedTwoPoint, sol: &ScreenedGamma, q_min: f64, points: usize) -> f64 {
    super::log_grid(q_min, 1.0, points)
        .into_iter()
        .map(|q| (tp.gamma(q, 1.0) / sol.gamma(q) - 1.0).abs())
        .fold(0.0, f64::max)
}

/// One row of `ab --closure screened`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ScreenedAbRow {
    /// Coupling g.
    pub g: f64,
    /// The amplitude C.
    #[serde(rename = "C")]
    pub c: f64,
    /// The shift A.
    #[serde(rename = "A")]
    pub a: f64,
    /// The correction B.
    #[serde(rename = "B")]
    pub b: f64,
    /// Newton's last max |ln T − ln Γ| at the collocation points.
    pub residual: f64,
    /// max over q ∈ [1e-6, 1] (200 log-spaced points, as `continuum`) of |approximation/solution − 1| against the screened
    /// continuum solution.
    pub max_rel_err: f64,
    /// The first order's A on its branch (`None` past its fold, g > 0.912).
    #[serde(rename = "A_first")]
    pub a_first: Option<f64>,
    /// The first order's B.
    #[serde(rename = "B_first")]
    pub b_first: Option<f64>,
    /// The paper's two-point form with the first order's A, B against the exact first order, on
    /// the same grid (`None` past its fold).
    pub max_rel_err_first: Option<f64>,
}

/// `ab --closure screened`: the screened constants at each g, their error against the screened
/// continuum, the first order's beside them, and the fold.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScreenedAbTable {
    /// Always "screened".
    pub closure: &'static str,
    /// Out-of-plane components d_c.
    pub components: f64,
    /// The exponent β = 2/(4 + d_c).
    pub beta: f64,
    /// Where the equation is imposed, q/Λ.
    pub collocation: [f64; 3],
    /// One row per g, in the order given.
    pub points: Vec<ScreenedAbRow>,
    /// The fold where the branch from g = 0 ends.
    pub fold: ScreenedTwoPoint,
    /// Wall time, seconds.
    pub seconds: f64,
}

impl ScreenedAbTable {
    /// The table at `gs` (each ≥ 0 and below the fold) for `components`.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a bad g or d_c; [`Error::BeyondBranch`] for a g past the fold;
    /// [`Error::NotConverged`] from Newton or the continuum solver.
    pub fn compute(gs: &[f64], components: f64) -> Result<Self> {
        let start = std::time::Instant::now();
        for &g in gs {
            if !(g.is_finite() && g >= 0.0) {
                return Err(Error::bad(Param::G, g, Range::FiniteAtLeast(0.0)));
            }
        }
        let br = ScreenedBranch::new(components)?;
        let fold = match br.fold() {
            Ok(f) => f.constants,
            Err(e) => {
                // No fold found: an asked g's own failure says more than the search's.
                for &g in gs {
                    br.solve_or_fit(g, None)?;
                }
                return Err(e);
            }
        };
        if let Some(&g) = gs.iter().find(|&&g| g > fold.g) {
            return Err(Error::BeyondBranch {
                g,
                g_min: 0.0,
                g_max: fold.g,
                end: "upper fold",
                g_end: fold.g,
            });
        }
        let first = crate::ab::Branch::new()?;
        let mut rows = Vec::new();
        for (g, root) in br.trace(gs) {
            let root = root?;
            let tp = root.constants;
            let mut p = ScreenedProblem::new(g, Noise::Conserved);
            p.components = components;
            let sol = ScreenedGamma::solve(p)?;
            let f = first.solve(g).ok();
            rows.push(ScreenedAbRow {
                g,
                c: tp.c,
                a: tp.a,
                b: tp.b,
                residual: root.residual,
                max_rel_err: max_rel_err(&tp, &sol, 1e-6, 200),
                a_first: f.map(|f| f.a),
                b_first: f.map(|f| f.b),
                max_rel_err_first: f.map(|f| {
                    let ex = super::ExactGamma::new(g, 1.0);
                    super::log_grid(1e-6, 1.0, 200)
                        .into_iter()
                        .map(|q| {
                            (q.powi(4) * super::two_point_u(f.a, f.b, q) / ex.gamma(q) - 1.0).abs()
                        })
                        .fold(0.0, f64::max)
                }),
            });
        }
        let points = gs
            .iter()
            .map(|&g| {
                *rows
                    .iter()
                    .find(|r| r.g.to_bits() == g.to_bits())
                    .expect("traced every g")
            })
            .collect();
        Ok(ScreenedAbTable {
            closure: "screened",
            components,
            beta: br.beta,
            collocation: COLLOCATION,
            points,
            fold,
            seconds: start.elapsed().as_secs_f64(),
        })
    }
}
