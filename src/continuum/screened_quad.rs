//! The quadrature rules of the screened continuum ([`super::screened`]) on
//! [`crate::numeric::gauss_legendre`]'s nodes: the radial rules (geometric panels in ln r,
//! substitutions that smooth the square-root edges where the disk |k| ≤ 1 starts cutting the
//! angular range), and a quintic interpolant on a uniform grid with its stencils (fixed points
//! located once). The geometry depends only on the grid, so it is built once per solve.

use std::f64::consts::PI;

/// A 1-D rule: nodes and weights.
#[derive(Debug, Clone, Default)]
pub struct Rule {
    /// Nodes.
    pub x: Vec<f64>,
    /// Weights.
    pub w: Vec<f64>,
}

impl Rule {
    /// Append the Gauss rule `gl` mapped onto [a, b] through the map s ↦ (x(s), x′(s)) of
    /// [0, 1] (the identity for a plain panel).
    fn push_mapped(&mut self, gl: &(Vec<f64>, Vec<f64>), map: &impl Fn(f64) -> (f64, f64)) {
        for (&t, &w) in gl.0.iter().zip(&gl.1) {
            let (x, dx) = map(0.5 * (t + 1.0));
            self.x.push(x);
            self.w.push(0.5 * w * dx);
        }
    }

    /// Plain Gauss panels on [a, b]: geometric ones of ratio ≤ `ratio` when b/a is larger
    /// (integrands that vary on the scale of r itself), else one panel.
    pub fn push_interval(&mut self, gl: &(Vec<f64>, Vec<f64>), a: f64, b: f64, ratio: f64) {
        if b <= a {
            return;
        }
        let k = if a > 0.0 {
            ((b / a).ln() / ratio.ln()).ceil().max(1.0) as usize
        } else {
            1
        };
        if k == 1 {
            self.push_mapped(gl, &|s| (a + (b - a) * s, b - a));
            return;
        }
        let f = (b / a).powf(1.0 / k as f64);
        let mut lo = a;
        for i in 0..k {
            let hi = if i + 1 == k { b } else { lo * f };
            let (l, h) = (lo, hi);
            self.push_mapped(gl, &|s| (l + (h - l) * s, h - l));
            lo = hi;
        }
    }

    /// Gauss panels on [a, b] in s with r = a + (b − a)s²: smooth where the integrand starts
    /// like √(r − a) (the angular range opening at the disk's edge). Split at `kink` if inside.
    pub fn push_sqrt_start(&mut self, gl: &(Vec<f64>, Vec<f64>), a: f64, b: f64, kink: f64) {
        if b <= a {
            return;
        }
        let span = b - a;
        let mut cuts = vec![0.0];
        if kink > a && kink < b {
            cuts.push(((kink - a) / span).sqrt());
        }
        cuts.push(1.0);
        for c in cuts.windows(2) {
            let (s0, s1) = (c[0], c[1]);
            for p in 0..2 {
                let lo = s0 + (s1 - s0) * p as f64 / 2.0;
                let hi = s0 + (s1 - s0) * (p + 1) as f64 / 2.0;
                self.push_mapped(gl, &|u| {
                    let s = lo + (hi - lo) * u;
                    (a + span * s * s, 2.0 * span * s * (hi - lo))
                });
            }
        }
    }

    /// Gauss panels on [1 − q, 1 + q] in τ with r = 1 − q cos τ: smooth at both ends, where
    /// the angular range closes like a square root. Split at `kink` if inside.
    pub fn push_cos_band(&mut self, gl: &(Vec<f64>, Vec<f64>), q: f64, kink: f64, panels: usize) {
        let mut cuts = vec![0.0];
        let (lo, hi) = (1.0 - q, 1.0 + q);
        if kink > lo && kink < hi {
            cuts.push(((1.0 - kink) / q).clamp(-1.0, 1.0).acos());
        }
        cuts.push(PI);
        for c in cuts.windows(2) {
            for p in 0..panels {
                let t0 = c[0] + (c[1] - c[0]) * p as f64 / panels as f64;
                let t1 = c[0] + (c[1] - c[0]) * (p + 1) as f64 / panels as f64;
                self.push_mapped(gl, &|u| {
                    let t = t0 + (t1 - t0) * u;
                    (1.0 - q * t.cos(), q * t.sin() * (t1 - t0))
                });
            }
        }
    }
}

/// The half-angle range of the disk: for |p| = p and |r| = r, the set of angles θ between them
/// with |p − r| ≤ 1 is |θ| ≤ θ_max; returns θ_max (0 if empty, π if all).
pub fn angle_max(p: f64, r: f64) -> f64 {
    let c = (p * p + r * r - 1.0) / (2.0 * p * r);
    if c <= -1.0 {
        PI
    } else if c >= 1.0 {
        0.0
    } else {
        c.acos()
    }
}

/// |p − r| at angle θ between them, without cancellation near θ = 0, p ≈ r.
#[inline]
pub fn distance(p: f64, r: f64, sin_half: f64) -> f64 {
    ((p - r) * (p - r) + 4.0 * p * r * sin_half * sin_half).sqrt()
}

/// A function tabulated on the uniform grid t_i = t0 + i h: cubic Lagrange inside, linear
/// extrapolation (with the end slope) outside.
#[derive(Debug, Clone)]
pub struct Uniform {
    /// First node.
    pub t0: f64,
    /// Step.
    pub h: f64,
    /// Values.
    pub y: Vec<f64>,
}

impl Uniform {
    /// The node t_i.
    pub fn node(&self, i: usize) -> f64 {
        self.t0 + i as f64 * self.h
    }

    /// The slope below the grid: the chord over the first e-fold (a chord over one step would
    /// feed a node-to-node wobble of the iterate back into the extrapolation and grow it).
    pub fn start_slope(&self) -> f64 {
        let k = ((1.0 / self.h).round() as usize).clamp(1, self.y.len() - 1);
        (self.y[k] - self.y[0]) / (k as f64 * self.h)
    }

    /// The interpolant at t: quintic Lagrange on the six nearest nodes (the error goes as h⁶;
    /// a cubic's h⁴ left 2e-5 at q = 1 with 20 points per e-fold, where Γ bends sharply).
    #[inline]
    pub fn at(&self, t: f64) -> f64 {
        self.read(&self.stencil(t))
    }

    /// Where [`Uniform::at`] reads this grid at t: fixed by t, the first node, the step and the
    /// length, so a point a solver reads every sweep is located once (locating it, a division,
    /// a floor and a clamp, costs more than forming the six weights again).
    pub fn stencil(&self, t: f64) -> Stencil {
        let n = self.y.len();
        let x = (t - self.t0) / self.h;
        if x <= 0.0 {
            return Stencil::Below(t - self.t0);
        }
        let last = (n - 1) as f64;
        if x >= last {
            return Stencil::Above(x - last);
        }
        let i = (x.floor() as usize).clamp(2, n - 4);
        Stencil::Inside {
            i: (i - 2) as u32,
            s: x - i as f64,
        }
    }

    /// The interpolant where `st` ([`Uniform::stencil`] of a grid of this shape) points.
    /// [`Uniform::at`] is this at t's stencil, so a stored stencil reads the same bits.
    #[inline]
    pub fn read(&self, st: &Stencil) -> f64 {
        match *st {
            Stencil::Below(dt) => self.y[0] + self.start_slope() * dt,
            Stencil::Above(dx) => {
                let n = self.y.len();
                let s = (self.y[n - 1] - self.y[n - 2]) / self.h;
                self.y[n - 1] + s * dx * self.h
            }
            Stencil::Inside { i, s } => {
                const DEN: [f64; 6] = [-120.0, 24.0, -12.0, 12.0, -24.0, 120.0];
                let y = &self.y[i as usize..i as usize + 6];
                // Lagrange on the nodes −2 … 3 at s.
                let d = [s + 2.0, s + 1.0, s, s - 1.0, s - 2.0, s - 3.0];
                let mut total = 0.0;
                for k in 0..6 {
                    let mut p = 1.0;
                    for (j, dj) in d.iter().enumerate() {
                        if j != k {
                            p *= dj;
                        }
                    }
                    total += y[k] * p / DEN[k];
                }
                total
            }
        }
    }

    /// The nodes [`Uniform::read`] reads for `st`.
    pub fn nodes(&self, st: &Stencil) -> Vec<usize> {
        let n = self.y.len();
        match *st {
            Stencil::Below(_) => {
                let k = ((1.0 / self.h).round() as usize).clamp(1, n - 1);
                vec![0, k]
            }
            Stencil::Above(_) => vec![n - 2, n - 1],
            Stencil::Inside { i, .. } => (i as usize..i as usize + 6).collect(),
        }
    }
}

/// A point of a [`Uniform`] grid located once ([`Uniform::stencil`]): below the grid (t − t₀,
/// extrapolated with the start slope), above it (in steps past the last node, with the end
/// slope), or inside, with the first of its six nodes and its offset there (16 bytes: a
/// screened solve holds one per quadrature point).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Stencil {
    /// At or below the first node: t − t₀ (≤ 0).
    Below(f64),
    /// Steps past the last node (≥ 0).
    Above(f64),
    /// Inside: the first of its six nodes and the position past the third.
    Inside {
        /// The first of the six nodes.
        i: u32,
        /// The offset from the third node, in steps (in [0, 1) but in the end cells).
        s: f64,
    },
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numeric::gauss_legendre;

    #[test]
    fn a_stencil_reads_the_bits_the_interpolant_computes() {
        let u = Uniform {
            t0: -3.0,
            h: 0.25,
            y: (0..13)
                .map(|i| (0.37 * i as f64).sin() + 0.1 * i as f64)
                .collect(),
        };
        // Below, on and between nodes, near both ends, above.
        for t in [-3.7, -3.0, -2.9, -2.5, -1.234_567, -0.3, -0.01, 0.0, 0.4] {
            let st = u.stencil(t);
            assert_eq!(u.read(&st).to_bits(), u.at(t).to_bits(), "t = {t}");
            // Poisoning every node it does not name leaves the value as it was.
            let keep = u.nodes(&st);
            let mut v = u.clone();
            for (i, y) in v.y.iter_mut().enumerate() {
                if !keep.contains(&i) {
                    *y = f64::NAN;
                }
            }
            assert_eq!(v.read(&st).to_bits(), u.at(t).to_bits(), "t = {t}");
        }
        // Quintic: exact on a polynomial of degree 5 inside the grid.
        let p = |t: f64| 1.0 + t - 0.5 * t.powi(3) + 0.1 * t.powi(5);
        let u = Uniform {
            t0: -3.0,
            h: 0.25,
            y: (0..13).map(|i| p(-3.0 + 0.25 * i as f64)).collect(),
        };
        assert!((u.at(-1.1) - p(-1.1)).abs() < 1e-13);
        // A solve holds one per quadrature point (millions at q_min = 1e-30).
        assert!(std::mem::size_of::<Stencil>() <= 16);
    }

    #[test]
    fn the_substituted_rules_integrate_square_root_edges() {
        let gl = gauss_legendre(8);
        let mut r = Rule::default();
        r.push_sqrt_start(&gl, 0.3, 1.0, 0.5);
        let s: f64 =
            r.x.iter()
                .zip(&r.w)
                .map(|(x, w)| w * (x - 0.3).sqrt())
                .sum();
        assert!((s - 2.0 / 3.0 * 0.7f64.powf(1.5)).abs() < 1e-14, "{s}");
        let mut r = Rule::default();
        r.push_cos_band(&gl, 0.4, 0.9, 2);
        let f = |m: f64| (m - 0.6).sqrt() * (1.4 - m).sqrt();
        let s: f64 = r.x.iter().zip(&r.w).map(|(x, w)| w * f(*x)).sum();
        // ∫ √((m − a)(b − m)) over [a, b] = π (b − a)²/8.
        assert!((s - PI * 0.64 / 8.0).abs() < 1e-13, "{s}");
    }
}
