//! The zero-dimensional analogue of the first-order SCE (THEORY.md §8): one mode with a cubic
//! drift, dx = −(a x + b x³) dt + dW (real) or dξ = −(a ξ + b|ξ|²ξ) dt + dW (complex,
//! ⟨|dW|²⟩ = dt), where the Gaussian (Hartree-type) closure that the SCE makes for the sheet can
//! be compared with the exact stationary answer.
//!
//! * Exact: the stationary density is ∝ exp(−2V/σ²) with V = a x²/2 + b x⁴/4 and σ² the noise
//!   variance per component (1 real, ½ complex), so ⟨x²⟩ = ∫x² e^{−ax² − bx⁴/2} / ∫e^{…} (real)
//!   and ⟨|ξ|²⟩ = ∫r³ e^{−2ar² − br⁴} / ∫r e^{…} (complex): one-dimensional quadratures.
//! * Closure: Γ = a + 3b⟨x²⟩ (real; Wick ⟨x⁴⟩ = 3⟨x²⟩²) or Γ = a + 2b⟨|ξ|²⟩ (complex;
//!   ⟨|ξ|⁴⟩ = 2⟨|ξ|²⟩²), with ⟨x²⟩ = 1/(2Γ): Γ = (a + √(a² + 6b))/2 or (a + √(a² + 4b))/2.
//! * The nonlinear fraction φ = 1 − a/Γ (0 linear, 1 purely cubic) is the variable the sheet's
//!   modes are compared on: φ_n = 1 − g|n|⁴/Γ_n.
//!
//! Limits that the tests check: at a = 0 the real ratio exact/closure is √12·Γ(3/4)/Γ(1/4)
//! = 1.1708 and the complex one 2/√π = 1.1284; for b → 0 both go to 1 (the closure is exact to
//! first order in b, so the excess is O(φ²)).

use crate::error::{Error, Param, Range, Result};
use crate::langevin::rng::Rng;
use serde::Serialize;

/// Real (x ∈ ℝ) or complex (ξ ∈ ℂ, two components) mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Field {
    /// dx = −(a x + b x³) dt + dW.
    Real,
    /// dξ = −(a ξ + b|ξ|²ξ) dt + dW with ⟨|dW|²⟩ = dt.
    Complex,
}

/// One point of the comparison.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ZeroDPoint {
    /// Linear coefficient a ≥ 0.
    pub a: f64,
    /// Cubic coefficient b > 0.
    pub b: f64,
    /// The closure's nonlinear fraction 1 − a/Γ.
    pub phi: f64,
    /// Exact ⟨x²⟩ (real) or ⟨|ξ|²⟩ (complex), by quadrature.
    pub exact: f64,
    /// The closure's 1/(2Γ).
    pub closure: f64,
    /// exact/closure − 1.
    pub excess: f64,
}

/// The closure's Γ for (a, b).
pub fn closure_gamma(field: Field, a: f64, b: f64) -> f64 {
    let w = match field {
        Field::Real => 6.0,
        Field::Complex => 4.0,
    };
    // (a + √(a² + wb))/2 without cancellation for a < 0 is not needed: a ≥ 0 here.
    0.5 * (a + (a * a + w * b).sqrt())
}

/// Exact stationary ⟨x²⟩ (real) or ⟨|ξ|²⟩ (complex) for a ≥ 0, b ≥ 0, not both 0.
///
/// Composite 16-point Gauss–Legendre on [0, R] in the radial variable u (x, or r = |ξ|), R
/// where the exponent reaches −80: the integrands are entire, so 64 panels give ~1e-15.
pub fn exact_moment(field: Field, a: f64, b: f64) -> f64 {
    // Weight e^{−(ca u² + cb u⁴)} u^den, numerator u^num.
    let (ca, cb, num, den) = match field {
        Field::Real => (a, 0.5 * b, 2, 0),
        Field::Complex => (2.0 * a, b, 3, 1),
    };
    // u² where ca u² + cb u⁴ = 80.
    let u2 = if cb > 0.0 {
        2.0 * 80.0 / (ca + (ca * ca + 4.0 * 80.0 * cb).sqrt())
    } else {
        80.0 / ca
    };
    let r = u2.sqrt();
    let (nodes, weights) = crate::numeric::gauss_legendre(16);
    let panels = 64;
    let h = r / panels as f64;
    let (mut sn, mut sd) = (0.0, 0.0);
    for k in 0..panels {
        let mid = (k as f64 + 0.5) * h;
        // Nodes from +1 down to −1: the order these sums have always had.
        for (x, w) in nodes.iter().zip(&weights).rev() {
            let u = mid + 0.5 * h * x;
            let e = (-(ca * u * u + cb * u.powi(4))).exp() * w;
            sn += e * u.powi(num);
            sd += e * u.powi(den);
        }
    }
    sn / sd
}

/// The point of the curve at (a, b).
pub fn point(field: Field, a: f64, b: f64) -> ZeroDPoint {
    let g = closure_gamma(field, a, b);
    let exact = exact_moment(field, a, b);
    let closure = 0.5 / g;
    ZeroDPoint {
        a,
        b,
        phi: 1.0 - a / g,
        exact,
        closure,
        excess: exact / closure - 1.0,
    }
}

/// The point with nonlinear fraction φ ∈ [0, 1] (b = 1; the excess depends on φ alone, since
/// rescaling x and t maps (a, b) to (a/√b, 1)). φ = 0 is the linear limit, excess 0.
pub fn at_phi(field: Field, phi: f64) -> ZeroDPoint {
    if phi <= 0.0 {
        return ZeroDPoint {
            a: f64::INFINITY,
            b: 1.0,
            phi: 0.0,
            exact: 0.0,
            closure: 0.0,
            excess: 0.0,
        };
    }
    // Real: Γ(Γ − a) = 3b/2 and Γ − a = φΓ give Γ = √(3/(2φ)); complex: Γ = 1/√φ.
    let g = match field {
        Field::Real => (1.5 / phi).sqrt(),
        Field::Complex => phi.recip().sqrt(),
    };
    let mut p = point(field, g * (1.0 - phi), 1.0);
    p.phi = phi;
    p
}

/// The curve excess(φ) on `points` values of φ from 0 to 1 (at least 2).
pub fn curve(field: Field, points: usize) -> Vec<ZeroDPoint> {
    curve_part(field, points, 0..points.max(2))
}

/// Points `ks` of [`curve`] (φ = k/(points − 1)), so that a caller can compute a long curve in
/// pieces and stop between them.
pub fn curve_part(field: Field, points: usize, ks: std::ops::Range<usize>) -> Vec<ZeroDPoint> {
    let last = (points.max(2) - 1) as f64;
    ks.map(|k| at_phi(field, k as f64 / last)).collect()
}

/// A curve of `points` values of φ: at least 2, and as many as fit in memory
/// ([`crate::sysinfo::BYTES_PER_POINT`] each).
///
/// # Errors
/// [`Error::Invalid`] naming `points`.
pub fn check_curve(points: usize) -> Result<()> {
    if points < 2 {
        return Err(Error::bad(Param::Points, points, Range::AtLeast(2)));
    }
    crate::sysinfo::check_fits(Param::Points, points, |m| {
        m as u128 * crate::sysinfo::BYTES_PER_POINT
    })
}

/// A 0-D Langevin estimate of ⟨x²⟩ (or ⟨|ξ|²⟩): `runs` runs of `steps` Leimkuhler–Matthews
/// steps of size `dt` after `burn_in` steps, from the seed's streams. Returns (mean, standard
/// error between runs).
///
/// # Errors
/// [`Error::Invalid`] for a ≤ 0 with b ≤ 0, dt ≤ 0, or fewer than 2 runs.
pub fn langevin_moment(
    field: Field,
    (a, b): (f64, f64),
    dt: f64,
    (steps, burn_in, runs): (u64, u64, usize),
    seed: u64,
) -> Result<(f64, f64)> {
    if !(a >= 0.0 && b >= 0.0 && a + b > 0.0) {
        return Err(Error::bad(
            Param::A,
            a,
            Range::NotBothZero { other: Param::B },
        ));
    }
    if !(dt > 0.0 && dt.is_finite()) {
        return Err(Error::bad(Param::Dt, dt, Range::FiniteAbove(0.0)));
    }
    if runs < 2 {
        return Err(Error::bad(Param::Runs, runs, Range::AtLeast(2)));
    }
    let means: Vec<f64> = (0..runs)
        .map(|k| {
            let mut rng = Rng::stream(seed, k);
            // Noise per component: σ√dt with σ² = 1 (real) or ½ (complex).
            let amp = match field {
                Field::Real => dt.sqrt(),
                Field::Complex => (dt / 2.0).sqrt(),
            };
            let comps = if field == Field::Real { 1 } else { 2 };
            let mut y = [0.0f64; 2];
            let mut sum = 0.0;
            for step in 0..steps + burn_in {
                let z = [
                    rng.normal() * amp,
                    if comps == 2 { rng.normal() * amp } else { 0.0 },
                ];
                // Leimkuhler–Matthews: x_k = y_k + z_k/2, y_{k+1} = x_k + dt f(x_k) + z_k/2.
                let x = [y[0] + 0.5 * z[0], y[1] + 0.5 * z[1]];
                let r2 = x[0] * x[0] + x[1] * x[1];
                for c in 0..comps {
                    y[c] = x[c] - dt * (a * x[c] + b * r2 * x[c]) + 0.5 * z[c];
                }
                if step >= burn_in {
                    sum += r2;
                }
            }
            sum / steps as f64
        })
        .collect();
    let m = means.iter().sum::<f64>() / runs as f64;
    let var = means.iter().map(|v| (v - m).powi(2)).sum::<f64>() / (runs - 1) as f64;
    Ok((m, (var / runs as f64).sqrt()))
}
