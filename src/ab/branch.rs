//! The physical branch of the (A, B) system: pseudo-arclength continuation from the root at g = 0
//! in both directions, the two folds where it ends (F = 0 with det J = 0, by Newton on the
//! augmented 3×3 system), and fast evaluation of A(g), B(g) at any g between them.
//!
//! The branch is tabulated once ([`Branch::new`]); an evaluation then starts Newton from the
//! nearest node (with the tangent predictor, or the square-root predictor next to a fold) and
//! accepts the root only if it lies on this branch: A > 0, det J of the physical sign (det J
//! changes sign exactly at the folds, where the branch meets the other one), and inside the
//! bracketing nodes' box. Other real roots of the system are therefore never returned.

use super::{derivatives, residual, AbPoint};
use crate::error::{Error, Param, Range, Reached, Result};
use nalgebra::{Matrix2, Matrix3, Vector2, Vector3};
use serde::Serialize;

/// Starting guess for the root at g = 0 (THEORY.md §4: A ≈ 0.1374, B ≈ −0.2654).
const G0_GUESS: (f64, f64) = (0.1374, -0.2654);
/// Largest arclength step of the continuation in (A, B, g).
const H_MAX: f64 = 0.02;
/// Smallest arclength step before the continuation gives up.
const H_MIN: f64 = 1e-12;
/// Continuation steps allowed on each side before giving up.
const MAX_STEPS: usize = 20_000;

/// A fold (turning point) of the branch: F = 0 and det J = 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Fold {
    /// Coupling at the fold.
    pub g: f64,
    /// A at the fold.
    pub a: f64,
    /// B at the fold.
    pub b: f64,
    /// Newton iterations on the augmented system.
    pub iterations: usize,
    /// max(|F1|, |F2|, |det J|) at the returned point.
    pub residual: f64,
}

/// How the branch was built.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BranchStats {
    /// Accepted continuation steps (both directions).
    pub steps: usize,
    /// Rejected (halved) steps.
    pub rejected: usize,
    /// Nodes kept for evaluation, folds included.
    pub nodes: usize,
}

#[derive(Debug, Clone, Copy)]
struct Node {
    g: f64,
    a: f64,
    b: f64,
    /// dA/dg and dB/dg (NaN at a fold).
    da: f64,
    db: f64,
    fold: bool,
}

/// The tabulated physical branch, from the fold at negative g to the fold at positive g.
#[derive(Debug, Clone)]
pub struct Branch {
    nodes: Vec<Node>,
    lower: Fold,
    upper: Fold,
    det_sign: f64,
    stats: BranchStats,
}

/// Newton on F(A, B; g) = 0 at fixed g. Returns the point and the iteration count, or `None` if
/// it did not settle to rounding within the iteration cap.
fn newton_fixed_g(g: f64, a0: f64, b0: f64, max_iter: usize) -> Option<(f64, f64, usize)> {
    let (mut a, mut b) = (a0, b0);
    let mut last = f64::INFINITY;
    for it in 1..=max_iter {
        if a.is_nan() || a <= 0.0 || !b.is_finite() {
            return None;
        }
        let f = residual(a, b, g);
        let d = derivatives(a, b, g);
        let j = Matrix2::new(d.f1[0], d.f1[1], d.f2[0], d.f2[1]);
        let step = j.lu().solve(&Vector2::new(f[0], f[1]))?;
        a -= step[0];
        b -= step[1];
        // Componentwise, so that a small A (near the lower fold, A ≈ 0.002) is also resolved to
        // rounding and not only to rounding relative to |B|.
        let settled = step[0].abs() <= 4.0 * f64::EPSILON * a.abs()
            && step[1].abs() <= 4.0 * f64::EPSILON * b.abs();
        // Quadratic convergence stops at the rounding floor, which near a fold lies well above
        // 4 ulps (J is nearly singular): once a step fails to halve while the residual is at
        // rounding level, the iterate is as good as double precision allows.
        let size = step[0].abs().max(step[1].abs());
        let stalled = it > 1 && size >= 0.5 * last;
        last = size;
        if settled || stalled {
            let f = residual(a, b, g);
            let r = f[0].abs().max(f[1].abs());
            if settled || r <= 1e-15 {
                return (a > 0.0 && r <= 1e-13).then_some((a, b, it));
            }
        }
    }
    None
}

/// Unit tangent of the solution curve in (A, B, g): the cross product of the rows of the 2×3
/// Jacobian, (−F1_g F2_B, F1_g F2_A, det J). Its g component is det J, so folds are where it
/// vanishes.
fn tangent(a: f64, b: f64, g: f64) -> Vector3<f64> {
    let d = derivatives(a, b, g);
    let t = Vector3::new(-d.f1[2] * d.f2[1], d.f1[2] * d.f2[0], d.det);
    t / t.norm()
}

/// (F1, F2, D) and their Jacobian in the variables (s, B, g) with s = √A, where D is the
/// Jacobian determinant in (s, B). With s the system is polynomial (F1 = 8s² − 1 + (10s² − 1)B −
/// c₁gs), so it stays well conditioned at the lower fold where A ≈ 0.002 and √A's derivatives
/// are large. D = 2s·det J vanishes exactly where det J does (s > 0).
fn fold_system(sv: f64, b: f64, g: f64) -> (Vector3<f64>, Matrix3<f64>) {
    use super::C1;
    let a = sv * sv;
    let f = residual(a, b, g);
    let d = derivatives(a, b, g);
    let f1s = 16.0 * sv + 20.0 * sv * b - C1 * g;
    let f1b = 10.0 * a - 1.0;
    let f1g = -C1 * sv;
    let (f2a, f2b) = (d.f2[0], d.f2[1]);
    let f2s = 2.0 * sv * f2a;
    let f2aa = -40.0 * b - 40.0 * b * b;
    let f2ab = (20.0 - 40.0 * a) + 2.0 * (12.0 - 40.0 * a) * b;
    let f2bb = 2.0 * (1.0 + 12.0 * a - 20.0 * a * a);
    let f2ss = 2.0 * f2a + 4.0 * a * f2aa;
    let f2sb = 2.0 * sv * f2ab;
    let det = f1s * f2b - f1b * f2s;
    let det_s = (16.0 + 20.0 * b) * f2b + f1s * f2sb - 20.0 * sv * f2s - f1b * f2ss;
    let det_b = 20.0 * sv * f2b + f1s * f2bb - f1b * f2sb;
    let det_g = -C1 * f2b;
    (
        Vector3::new(f[0], f[1], det),
        Matrix3::new(f1s, f1b, f1g, f2s, f2b, 0.0, det_s, det_b, det_g),
    )
}

/// Newton on the augmented system (F1, F2, det J) = 0 in (√A, B, g): the fold, to rounding.
fn polish_fold(a0: f64, b0: f64, g0: f64) -> Result<Fold> {
    let mut x = Vector3::new(a0.sqrt(), b0, g0);
    let mut last = f64::INFINITY;
    let mut stalled = 0;
    for it in 1..=60 {
        if x[0].is_nan() || x[0] <= 0.0 {
            break;
        }
        let (rhs, j) = fold_system(x[0], x[1], x[2]);
        let Some(step) = j.lu().solve(&rhs) else {
            break;
        };
        x -= step;
        let settled = (0..3).all(|i| step[i].abs() <= 4.0 * f64::EPSILON * x[i].abs());
        // Rounding can keep the last steps a few ulps above the threshold; once they stop
        // shrinking the point is as good as double precision allows.
        stalled = if step.amax() >= 0.5 * last && step.amax() < 1e-12 {
            stalled + 1
        } else {
            0
        };
        last = step.amax();
        if settled || stalled >= 3 {
            let (a, b, g) = (x[0] * x[0], x[1], x[2]);
            let f = residual(a, b, g);
            let det = derivatives(a, b, g).det;
            return Ok(Fold {
                g,
                a,
                b,
                iterations: it,
                residual: f[0].abs().max(f[1].abs()).max(det.abs()),
            });
        }
    }
    // Not expected: the fold is a regular root of the augmented system.
    Err(Error::not_converged(
        "fold Newton (F = 0, det J = 0)",
        Reached::Newton {
            a: a0,
            b: b0,
            g: g0,
            last_step: Some(last),
        },
    ))
}

/// Continue the branch from (a, b, 0) in the direction of increasing (dir = +1) or decreasing
/// (dir = −1) g until det J changes sign; return the nodes passed and the fold.
fn continue_to_fold(
    a: f64,
    b: f64,
    dir: f64,
    stats: &mut BranchStats,
) -> Result<(Vec<Node>, Fold)> {
    let mut x = Vector3::new(a, b, 0.0);
    let mut t = tangent(a, b, 0.0);
    if t[2] * dir < 0.0 {
        t = -t;
    }
    let mut nodes = Vec::new();
    let mut h = H_MAX / 4.0;
    for _ in 0..MAX_STEPS {
        let xp = x + t * h;
        // Corrector: F = 0 and t·(x − xp) = 0 (pseudo-arclength).
        let mut y = xp;
        let mut ok = false;
        for it in 1..=8 {
            if y[0].is_nan() || y[0] <= 0.0 {
                break;
            }
            let f = residual(y[0], y[1], y[2]);
            let d = derivatives(y[0], y[1], y[2]);
            let j = Matrix3::new(
                d.f1[0], d.f1[1], d.f1[2], d.f2[0], d.f2[1], d.f2[2], t[0], t[1], t[2],
            );
            let rhs = Vector3::new(f[0], f[1], t.dot(&(y - xp)));
            let Some(step) = j.lu().solve(&rhs) else {
                break;
            };
            y -= step;
            if step.amax() <= 1e-14 * y.amax() {
                ok = y[0] > 0.0;
                if it > 4 {
                    h *= 0.7;
                }
                break;
            }
        }
        if !ok {
            stats.rejected += 1;
            h *= 0.5;
            if h < H_MIN {
                // Not expected: the branch is smooth between its folds.
                return Err(Error::not_converged(
                    "(A, B) branch continuation",
                    Reached::StepSize {
                        h,
                        a: x[0],
                        b: x[1],
                        g: x[2],
                    },
                ));
            }
            continue;
        }
        stats.steps += 1;
        let mut tn = tangent(y[0], y[1], y[2]);
        if tn.dot(&t) < 0.0 {
            tn = -tn;
        }
        if tn[2] * dir <= 0.0 {
            // det J changed sign between x and y: the fold lies in between.
            let mid = (x + y) * 0.5;
            let fold = polish_fold(mid[0], mid[1], mid[2])?;
            return Ok((nodes, fold));
        }
        nodes.push(Node {
            g: y[2],
            a: y[0],
            b: y[1],
            da: tn[0] / tn[2],
            db: tn[1] / tn[2],
            fold: false,
        });
        x = y;
        t = tn;
        h = (h * 1.3).min(H_MAX);
    }
    // Not expected: the branch has a fold on each side.
    Err(Error::not_converged(
        "(A, B) branch continuation",
        Reached::NoFold {
            steps: MAX_STEPS,
            a: x[0],
            b: x[1],
            g: x[2],
        },
    ))
}

impl Branch {
    /// Build the branch: solve at g = 0 from (0.1374, −0.2654), continue both ways to the folds.
    ///
    /// # Errors
    /// [`Error::NotConverged`] if any Newton solve fails (not expected for these equations).
    pub fn new() -> Result<Self> {
        let (a0, b0, _) = newton_fixed_g(0.0, G0_GUESS.0, G0_GUESS.1, 50).ok_or_else(|| {
            Error::not_converged(
                "(A, B) Newton at g = 0",
                Reached::Newton {
                    a: G0_GUESS.0,
                    b: G0_GUESS.1,
                    g: 0.0,
                    last_step: None,
                },
            )
        })?;
        let d0 = derivatives(a0, b0, 0.0);
        let mut stats = BranchStats {
            steps: 0,
            rejected: 0,
            nodes: 0,
        };
        let (lower_nodes, lower) = continue_to_fold(a0, b0, -1.0, &mut stats)?;
        let (upper_nodes, upper) = continue_to_fold(a0, b0, 1.0, &mut stats)?;
        let fold_node = |f: &Fold| Node {
            g: f.g,
            a: f.a,
            b: f.b,
            da: f64::NAN,
            db: f64::NAN,
            fold: true,
        };
        let mut nodes = Vec::with_capacity(lower_nodes.len() + upper_nodes.len() + 3);
        nodes.push(fold_node(&lower));
        nodes.extend(lower_nodes.into_iter().rev());
        nodes.push(Node {
            g: 0.0,
            a: a0,
            b: b0,
            da: -d0.f1[2] * d0.f2[1] / d0.det,
            db: d0.f1[2] * d0.f2[0] / d0.det,
            fold: false,
        });
        nodes.extend(upper_nodes);
        nodes.push(fold_node(&upper));
        // The last continuation node can overshoot the polished fold by rounding; keep g sorted.
        nodes.dedup_by(|later, earlier| later.g <= earlier.g && !later.fold);
        stats.nodes = nodes.len();
        Ok(Branch {
            nodes,
            lower,
            upper,
            det_sign: d0.det.signum(),
            stats,
        })
    }

    /// The fold at positive g, where the branch ends (the paper's "roughly 0.912").
    pub fn upper_fold(&self) -> Fold {
        self.upper
    }

    /// The fold at negative g, the other end of the branch.
    pub fn lower_fold(&self) -> Fold {
        self.lower
    }

    /// Continuation statistics.
    pub fn stats(&self) -> BranchStats {
        self.stats
    }

    /// The tabulated nodes (g, A, B), folds included, sorted by g.
    pub fn nodes(&self) -> Vec<AbPoint> {
        self.nodes
            .iter()
            .map(|n| AbPoint {
                g: n.g,
                a: n.a,
                b: n.b,
            })
            .collect()
    }

    /// The sign of det J on the branch between its folds.
    pub fn det_sign(&self) -> f64 {
        self.det_sign
    }

    fn beyond(&self, g: f64, upper: bool) -> Error {
        let (end, g_end) = if upper {
            ("upper fold", self.upper.g)
        } else {
            ("lower fold", self.lower.g)
        };
        Error::BeyondBranch {
            g,
            g_min: self.lower.g,
            g_max: self.upper.g,
            end,
            g_end,
        }
    }

    /// A(g), B(g) on the physical branch.
    ///
    /// # Errors
    /// [`Error::Invalid`] for a non-finite g, [`Error::BeyondBranch`] for g outside
    /// [g_lower_fold, g_upper_fold], [`Error::NotConverged`] if Newton cannot stay on the branch
    /// (not expected).
    pub fn solve(&self, g: f64) -> Result<AbPoint> {
        if !g.is_finite() {
            return Err(Error::bad(
                Param::G,
                g,
                Range::OnBranch {
                    lo: self.lower.g,
                    hi: self.upper.g,
                },
            ));
        }
        let tol_end = |gf: f64| 4.0 * f64::EPSILON * gf.abs();
        if g > self.upper.g {
            if g - self.upper.g <= tol_end(self.upper.g) {
                return Ok(self.fold_point(true));
            }
            return Err(self.beyond(g, true));
        }
        if g < self.lower.g {
            if self.lower.g - g <= tol_end(self.lower.g) {
                return Ok(self.fold_point(false));
            }
            return Err(self.beyond(g, false));
        }
        let i = self
            .nodes
            .partition_point(|n| n.g <= g)
            .clamp(1, self.nodes.len() - 1);
        let (lo, hi) = (self.nodes[i - 1], self.nodes[i]);
        if lo.fold && g - lo.g <= tol_end(lo.g) {
            return Ok(self.fold_point(false));
        }
        if hi.fold && hi.g - g <= tol_end(hi.g) {
            return Ok(self.fold_point(true));
        }
        let (a0, b0) = guess(lo, hi, g);
        if let Some((a, b, _)) = newton_fixed_g(g, a0, b0, 40) {
            if self.accept(a, b, g, lo, hi) {
                return Ok(AbPoint { g, a, b });
            }
        }
        self.substepped(g, lo, hi)
    }

    /// Exactly `iterations` Newton steps from the same predictor [`Branch::solve`] starts from,
    /// with no convergence or branch test: the error after k steps, for work-precision studies.
    /// Returns `None` outside the branch or if an iterate leaves A > 0.
    pub fn newton_steps(&self, g: f64, iterations: usize) -> Option<AbPoint> {
        if !(g.is_finite() && g > self.lower.g && g < self.upper.g) {
            return None;
        }
        let i = self
            .nodes
            .partition_point(|n| n.g <= g)
            .clamp(1, self.nodes.len() - 1);
        let (mut a, mut b) = guess(self.nodes[i - 1], self.nodes[i], g);
        for _ in 0..iterations {
            if a.is_nan() || a <= 0.0 {
                return None;
            }
            let f = residual(a, b, g);
            let d = derivatives(a, b, g);
            let step = Matrix2::new(d.f1[0], d.f1[1], d.f2[0], d.f2[1])
                .lu()
                .solve(&Vector2::new(f[0], f[1]))?;
            a -= step[0];
            b -= step[1];
        }
        Some(AbPoint { g, a, b })
    }

    fn fold_point(&self, upper: bool) -> AbPoint {
        let f = if upper { self.upper } else { self.lower };
        AbPoint {
            g: f.g,
            a: f.a,
            b: f.b,
        }
    }

    /// The root belongs to this branch: A > 0, det J of the branch's sign, and inside the box of
    /// the bracketing nodes widened on every side by the chord between them (≤ 0.02; the other
    /// real branches are ≥ 0.05 away except at the folds, where the det J sign separates them).
    /// The widening must be the whole chord, not a fraction of each component's span: where A or
    /// B has an extremum inside the interval that component's span is nearly zero.
    fn accept(&self, a: f64, b: f64, g: f64, lo: Node, hi: Node) -> bool {
        let det = derivatives(a, b, g).det;
        let det_ok = det * self.det_sign > 0.0 || det.abs() <= 1e-10;
        let chord = (hi.a - lo.a).abs().max((hi.b - lo.b).abs()) + 1e-12;
        let within = |x: f64, p: f64, q: f64| x >= p.min(q) - chord && x <= p.max(q) + chord;
        a > 0.0 && det_ok && within(a, lo.a, hi.a) && within(b, lo.b, hi.b)
    }

    /// Fallback: natural continuation in g from the interior node of the bracket in ever smaller
    /// substeps, each Newton-corrected and checked.
    fn substepped(&self, g: f64, lo: Node, hi: Node) -> Result<AbPoint> {
        let base = if lo.fold { hi } else { lo };
        for m in [8usize, 64, 512] {
            let (mut a, mut b, mut gc) = (base.a, base.b, base.g);
            let mut ok = true;
            for j in 1..=m {
                let gj = base.g + (g - base.g) * j as f64 / m as f64;
                let d = derivatives(a, b, gc);
                let (da, db) = (-d.f1[2] * d.f2[1] / d.det, d.f1[2] * d.f2[0] / d.det);
                match newton_fixed_g(gj, a + da * (gj - gc), b + db * (gj - gc), 40) {
                    Some((an, bn, _)) if self.accept(an, bn, gj, lo, hi) => {
                        (a, b, gc) = (an, bn, gj);
                    }
                    _ => {
                        ok = false;
                        break;
                    }
                }
            }
            if ok {
                return Ok(AbPoint { g, a, b });
            }
        }
        // Not expected: Newton stays on the branch between two nodes.
        Err(Error::not_converged(
            "(A, B) Newton on the physical branch",
            Reached::NoRoot {
                g,
                lo: lo.g,
                hi: hi.g,
            },
        ))
    }
}

/// Newton start for g in [lo.g, hi.g]: tangent predictor from the nearer node, or the
/// square-root predictor X_f + (X_i − X_f)·√((g − g_f)/(g_i − g_f)) next to a fold, since there
/// X − X_f ∝ σ and g − g_f ∝ σ².
fn guess(lo: Node, hi: Node, g: f64) -> (f64, f64) {
    let (near, far) = if (g - lo.g).abs() <= (hi.g - g).abs() {
        (lo, hi)
    } else {
        (hi, lo)
    };
    if near.fold || far.fold {
        let (f, i) = if near.fold { (near, far) } else { (far, near) };
        let s = ((g - f.g) / (i.g - f.g)).max(0.0).sqrt();
        return (f.a + (i.a - f.a) * s, f.b + (i.b - f.b) * s);
    }
    (
        near.a + near.da * (g - near.g),
        near.b + near.db * (g - near.g),
    )
}
