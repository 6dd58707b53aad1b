//! The 2-D rules of the screened continuum ([`super::screened`]): for every node of Γ's grid
//! the kernel's rule over m, for every node of P's grid the bubble's rule over a, each a radial
//! Gauss rule × an angular one, with every point located on the grid its integrand reads
//! ([`Stencil`]). The geometry depends only on the grid, so it is built once per solve and a
//! sweep only forms sums.

use super::screened_quad::{angle_max, distance, Rule, Stencil, Uniform};
use crate::numeric::gauss_legendre;
use rayon::prelude::*;

/// Geometric panels of ratio 4 in the radial rules (integrands vary on the scale of r).
const RATIO: f64 = 4.0;
/// Below r = r_0·1e-4 the radial integrands (∝ r³ there) contribute < 1e-12 relative.
const TAIL: f64 = 1e-4;

/// A flat 2-D rule: radial nodes, each with a run of angular nodes, every point where an
/// integrand reads a grid located on it once ([`Stencil`]): the interpolation weights are fixed
/// by the geometry, so a sweep only forms their sums.
#[derive(Debug, Default)]
pub(super) struct Rule2 {
    /// ln r and the radial weight of each radial node.
    pub(super) ln_r: Vec<f64>,
    pub(super) wr: Vec<f64>,
    /// Each radial node on the grid its integrand reads at r (`locate_r` of [`Rule2::build`]).
    pub(super) at_r: Vec<Stencil>,
    /// Where each radial node's angular nodes start in `ln_d`, `wa` (one extra at the end).
    pub(super) start: Vec<usize>,
    /// ln of the distance |p − r|, it on Γ's grid, and the angular weight 2 sin⁴θ dθ.
    pub(super) ln_d: Vec<f64>,
    pub(super) at_d: Vec<Stencil>,
    pub(super) wa: Vec<f64>,
}

impl Rule2 {
    /// The rule of a point at radius `p`: `radial` in r, each node's angular range from
    /// [`angle_max`] with `gl_for(r)`'s Gauss nodes; the distances located on Γ's grid `t`, the
    /// radial nodes by `locate_r` (of ln r).
    fn build<'a>(
        p: f64,
        radial: &Rule,
        gl_for: &dyn Fn(f64) -> &'a (Vec<f64>, Vec<f64>),
        t: &Uniform,
        locate_r: &dyn Fn(f64) -> Stencil,
    ) -> Self {
        let mut s = Rule2::default();
        for (&r, &w) in radial.x.iter().zip(&radial.w) {
            let th = angle_max(p, r);
            if th <= 0.0 {
                continue;
            }
            s.ln_r.push(r.ln());
            s.at_r.push(locate_r(r.ln()));
            s.wr.push(w);
            s.start.push(s.ln_d.len());
            let gl = gl_for(r);
            for (&x, &wx) in gl.0.iter().zip(&gl.1) {
                let t_ang = 0.5 * th * (x + 1.0);
                let d = distance(p, r, (0.5 * t_ang).sin()).min(1.0);
                let ln_d = d.max(1e-300).ln();
                s.ln_d.push(ln_d);
                s.at_d.push(t.stencil(ln_d));
                s.wa.push(th * wx * t_ang.sin().powi(4));
            }
        }
        s.start.push(s.ln_d.len());
        s
    }
}

/// Angular Gauss rules: 16 nodes, 32 where the two radii are within a factor 4 (the kink of
/// the integrand where the distance vanishes).
struct Angular {
    coarse: (Vec<f64>, Vec<f64>),
    fine: (Vec<f64>, Vec<f64>),
}

impl Angular {
    fn new() -> Self {
        Angular {
            coarse: gauss_legendre(16),
            fine: gauss_legendre(32),
        }
    }

    fn for_pair(&self, p: f64, r: f64) -> &(Vec<f64>, Vec<f64>) {
        if r > p / 4.0 && r < 4.0 * p {
            &self.fine
        } else {
            &self.coarse
        }
    }
}

/// The radial rule of the screening integral at q: m from q·[`TAIL`] to 1 + q.
fn correction_radial(gl: &(Vec<f64>, Vec<f64>), q: f64) -> Rule {
    let mut r = Rule::default();
    let band = 1.0 - q;
    r.push_interval(gl, q * TAIL, q.min(band.max(0.0)).max(q * TAIL), RATIO);
    if band > q {
        r.push_interval(gl, q, band, RATIO);
    }
    r.push_cos_band(gl, q, q, 3);
    r
}

/// The radial rule of P(m): a from m·[`TAIL`] to 1 (the pair's partner inside the disk).
fn bubble_radial(gl: &(Vec<f64>, Vec<f64>), m: f64) -> Rule {
    let mut r = Rule::default();
    if m < 1.0 {
        let edge = 1.0 - m;
        let lo = m * TAIL;
        r.push_interval(gl, lo, m.min(edge), RATIO);
        if edge > m {
            r.push_interval(gl, m, edge, RATIO);
        }
        r.push_sqrt_start(gl, edge, 1.0, m);
    } else {
        r.push_sqrt_start(gl, m - 1.0, 1.0, 2.0);
    }
    r
}

/// The grids and rules of one solve.
pub(super) struct Setup {
    /// ln Γ's grid in ln q (values unused).
    pub(super) t: Uniform,
    /// P's grid in ln m (values 0).
    pub(super) m: Uniform,
    /// The kernel's rule at each node of `t`.
    pub(super) corr: Vec<Rule2>,
    /// The bubble's rule at each node of `m` (empty at m = 2).
    pub(super) bub: Vec<Rule2>,
}

impl Setup {
    /// The grids from below `q_min` (an e-fold below) to q = 1 with `per_efold` points per
    /// e-fold, m to 2 on the same step, and every node's rule.
    pub(super) fn new(q_min: f64, per_efold: usize) -> Self {
        let t0 = q_min.ln() - 1.0;
        let n = ((-t0) * per_efold as f64).ceil() as usize + 1;
        let h = -t0 / (n - 1) as f64;
        let (mt0, mt1) = (t0 - 1.0, 2f64.ln());
        let nm = ((mt1 - mt0) / h).ceil() as usize + 1;
        let mh = (mt1 - mt0) / (nm - 1) as f64;
        let gl = gauss_legendre(8);
        let ang = Angular::new();
        let t = Uniform {
            t0,
            h,
            y: vec![0.0; n],
        };
        let m = Uniform {
            t0: mt0,
            h: mh,
            y: vec![0.0; nm],
        };
        // The kernel reads ρ at m, the bubble Γ at a (clamped to the cut-off).
        let corr = (0..n)
            .into_par_iter()
            .map(|i| {
                let q = t.node(i).exp().min(1.0);
                let radial = correction_radial(&gl, q);
                Rule2::build(q, &radial, &|r| ang.for_pair(q, r), &t, &|lm| m.stencil(lm))
            })
            .collect();
        let bub = (0..nm)
            .into_par_iter()
            .map(|j| {
                let mm = m.node(j).exp().min(2.0);
                if mm >= 2.0 {
                    return Rule2::default();
                }
                let radial = bubble_radial(&gl, mm);
                let at_a = |la: f64| t.stencil(la.min(0.0));
                Rule2::build(mm, &radial, &|r| ang.for_pair(mm, r), &t, &at_a)
            })
            .collect();
        Setup { t, m, corr, bub }
    }
}
