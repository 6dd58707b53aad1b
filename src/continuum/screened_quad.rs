//! The quadrature rules of the screened continuum ([`super::screened`]): Gauss–Legendre nodes,
//! the radial rules (geometric panels in ln r, substitutions that smooth the square-root edges
//! where the disk |k| ≤ 1 starts cutting the angular range), and a cubic interpolant on a
//! uniform grid. The geometry depends only on the grid, so it is built once per solve.

use std::f64::consts::PI;

/// Gauss–Legendre nodes and weights on [−1, 1] (Newton on the Legendre recurrence).
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    for i in 0..n.div_ceil(2) {
        let mut z = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, z);
            for k in 2..=n {
                let p2 = ((2 * k - 1) as f64 * z * p1 - (k - 1) as f64 * p0) / k as f64;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 0 { 1.0 } else { p1 };
            let pm = if n == 1 { 1.0 } else { p0 };
            dp = n as f64 * (z * pn - pm) / (z * z - 1.0);
            let dz = pn / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        x[i] = -z;
        x[n - 1 - i] = z;
        w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
        w[n - 1 - i] = w[i];
    }
    (x, w)
}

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
        let n = self.y.len();
        let x = (t - self.t0) / self.h;
        if x <= 0.0 {
            return self.y[0] + self.start_slope() * (t - self.t0);
        }
        let last = (n - 1) as f64;
        if x >= last {
            let s = (self.y[n - 1] - self.y[n - 2]) / self.h;
            return self.y[n - 1] + s * (x - last) * self.h;
        }
        let i = (x.floor() as usize).clamp(2, n - 4);
        let s = x - i as f64;
        let y = &self.y[i - 2..i + 4];
        // Lagrange on the nodes −2 … 3 at s.
        let d = [s + 2.0, s + 1.0, s, s - 1.0, s - 2.0, s - 3.0];
        let den = [-120.0, 24.0, -12.0, 12.0, -24.0, 120.0];
        let mut total = 0.0;
        for k in 0..6 {
            let mut p = 1.0;
            for (j, dj) in d.iter().enumerate() {
                if j != k {
                    p *= dj;
                }
            }
            total += y[k] * p / den[k];
        }
        total
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_legendre_integrates_polynomials_of_degree_2n_minus_1() {
        let (x, w) = gauss_legendre(8);
        let s: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(14)).sum();
        assert!((s - 2.0 / 15.0).abs() < 1e-15, "{s}");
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
