//! The screened two-point form q⁴√C(A − ln q)^β(1 + Bq) passed exactly through a given Γ at the
//! collocation points ([`super::screened_two_point::COLLOCATION`]): Newton's start where the
//! default one (made near g = 0 at d_c = 1) lies outside its basin, and the test of whether the
//! form can represent that Γ at all. With many components (d_c ≳ 4.5 at g = 0, most g at
//! d_c = 10) the screened continuum's Γ has no such fit with A > 0 and B > −1, and then the
//! collocation equations have no root either.
//!
//! With t_i = ln q_i and y_i = ln Γ(q_i), subtracting the equation at q = 1 (t = 0) from the
//! others removes ln C; the one at q = 1/2 then gives B in closed form for each A, and the one at
//! q = 1/8 is a single equation F(A) = 0, bracketed on a logarithmic scan of A and bisected.

use super::screened_two_point::{ScreenedTwoPoint, COLLOCATION};

/// A values scanned for a sign change of F: 10⁻⁶ … 10⁶, 20 per decade.
const SCAN: (f64, f64, usize) = (1e-6, 1e6, 240);

/// Every fit of the form with β = 2/(4 + d_c) through exp(`ln_gamma`(ln q)) at the collocation
/// points with A > 0 and B > −1, smallest A first (empty where the form cannot pass through
/// those three values).
pub fn fits(g: f64, components: f64, ln_gamma: &dyn Fn(f64) -> f64) -> Vec<ScreenedTwoPoint> {
    let beta = 2.0 / (4.0 + components);
    let t = COLLOCATION.map(f64::ln);
    let y = t.map(ln_gamma);
    if !(beta.is_finite() && y.iter().all(|v| v.is_finite())) {
        return Vec::new();
    }
    // ln Γ − 4t − ln Γ(1) at q_1 and q_2, and the part of each the log factor takes for a given A.
    let lhs = [y[1] - 4.0 * t[1] - y[0], y[2] - 4.0 * t[2] - y[0]];
    let e = t.map(f64::exp);
    let b_of = |a: f64| {
        // ln((1 + B e₁)/(1 + B)) = r  ⇒  B = (eʳ − 1)/(e₁ − eʳ).
        let r = lhs[0] - beta * ((a - t[1]) / a).ln();
        let x = r.exp();
        (x - 1.0) / (e[1] - x)
    };
    let f = |a: f64| {
        let b = b_of(a);
        if !(b > -1.0 && b.is_finite()) {
            return None;
        }
        let v = beta * ((a - t[2]) / a).ln() + ((1.0 + b * e[2]) / (1.0 + b)).ln() - lhs[1];
        v.is_finite().then_some(v)
    };
    let (lo, hi, n) = SCAN;
    let at = |k: usize| lo * (hi / lo).powf(k as f64 / n as f64);
    let mut out = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    for k in 0..=n {
        let a = at(k);
        let Some(v) = f(a) else {
            prev = None;
            continue;
        };
        if let Some((a0, v0)) = prev {
            if v0 == 0.0 || v0.signum() != v.signum() {
                if let Some(root) = bisect(&f, a0, a, v0) {
                    let b = b_of(root);
                    // ½ ln C from the equation at q = 1: y₀ = ½ ln C + β ln A + ln(1 + B).
                    let half_ln_c = y[0] - beta * root.ln() - b.ln_1p();
                    out.push(ScreenedTwoPoint {
                        g,
                        components,
                        beta,
                        c: (2.0 * half_ln_c).exp(),
                        a: root,
                        b,
                    });
                }
            }
        }
        prev = Some((a, v));
    }
    out
}

/// The root of `f` in [a0, a1] (f(a0) = v0 and f(a1) of opposite signs) by bisection in ln A.
fn bisect(f: &dyn Fn(f64) -> Option<f64>, mut a0: f64, mut a1: f64, mut v0: f64) -> Option<f64> {
    for _ in 0..200 {
        let m = (a0 * a1).sqrt();
        if m <= a0 || m >= a1 {
            break;
        }
        let v = f(m)?;
        if v == 0.0 {
            return Some(m);
        }
        if v.signum() == v0.signum() {
            a0 = m;
            v0 = v;
        } else {
            a1 = m;
        }
    }
    Some((a0 * a1).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_form_is_recovered_from_its_own_values() {
        let tp = ScreenedTwoPoint {
            g: 0.3,
            components: 5.0,
            beta: 2.0 / 9.0,
            c: 0.66,
            a: 0.287,
            b: -0.19,
        };
        let found = fits(0.3, 5.0, &|t| tp.ln_gamma(t));
        assert!(
            found.iter().any(|f| (f.a / tp.a - 1.0).abs() < 1e-9
                && (f.b / tp.b - 1.0).abs() < 1e-9
                && (f.c / tp.c - 1.0).abs() < 1e-9),
            "{found:?}"
        );
    }
}
