//! The exact solution of the continuum equation (`eq:cont integ equ`, equivalently `eq:ODE` with
//! `eq:small q BC` and `eq:large q BC`), THEORY.md §3:
//!
//! ```text
//! Γ(q) = (√3 / (4E)) · exp(−z²),   z = erfc⁻¹(E x⁴),   E = erfc(z₁),   z₁ = 4g/√(3π),   x = q/Λ.
//! ```
//!
//! Written with the scaled function erfcx(z) = e^{z²} erfc(z) this is
//!
//! ```text
//! Γ(q) = (√3/4) · x⁴ / erfcx(z),      Γ′(q) = √(3π) x³ z / Λ,
//! ```
//!
//! which has no cancellation: the naive form multiplies e^{z₁²}-sized and e^{−z²}-sized factors,
//! losing z₁²·ε (2e-4 at g = 10⁶). Where E x⁴ is a normal double z comes from statrs' `erfc_inv`
//! polished by one Newton step on libm's `erfc`; below that (x⁴ underflows at x ≈ 1e-77, E at
//! g ≈ 20), z solves z² − ln erfcx(z) = −ln(E x⁴) by Newton with ln(E x⁴) = ln E + 4 ln x, so any
//! q > 0 works. u(q) = Γ/x⁴ = (√3/4)/erfcx(z) never underflows; use it (or ln Γ) at tiny q.

use serde::Serialize;
use std::f64::consts::PI;

/// √π.
const SQRT_PI: f64 = 1.772_453_850_905_515_9;
/// √3/4 = Γ(Λ) at g = 0.
pub const GAMMA_CUTOFF_G0: f64 = 0.433_012_701_892_219_3;
/// erfc is a normal double up to about 26.5 (libm's is ~1 ulp there); above, the asymptotic
/// series of erfcx converges to rounding within a dozen terms.
const ERFC_NORMAL_MAX: f64 = 26.0;

/// erfcx(z) = e^{z²} erfc(z) for z ≥ 0 (the only range the solution needs: E x⁴ ≤ 1).
///
/// Below 26: libm's erfc times e^{z²} with z² split exactly into hi + lo by FMA, so the
/// exponential carries no rounding of z² (which alone would cost z²·ε). Above: the asymptotic
/// series 1/(z√π) Σ (−1)ⁿ (2n−1)!!/(2z²)ⁿ, summed until the terms stop mattering.
pub fn erfcx(z: f64) -> f64 {
    if z < ERFC_NORMAL_MAX {
        let hi = z * z;
        let lo = z.mul_add(z, -hi);
        libm::erfc(z) * hi.exp() * (1.0 + lo)
    } else {
        let w = 1.0 / (2.0 * z * z);
        let (mut term, mut sum) = (1.0, 1.0);
        for n in 1..40 {
            term *= -((2 * n - 1) as f64) * w;
            sum += term;
            if term.abs() < 1e-17 * sum.abs() {
                break;
            }
        }
        sum / (z * SQRT_PI)
    }
}

/// ln erfc(z) for z ≥ 0, without underflow: −z² + ln erfcx(z).
pub fn ln_erfc(z: f64) -> f64 {
    if z < 1.0 {
        libm::erfc(z).ln()
    } else {
        -z * z + erfcx(z).ln()
    }
}

/// z ≥ 0 with ln erfc(z) = `ln_y` (ln_y ≤ 0), by Newton on φ(z) = z² − ln erfcx(z) + ln_y,
/// φ′(z) = 2/(√π erfcx(z)). Used where y = e^{ln_y} is below the normal range.
fn erfc_inv_log(ln_y: f64) -> f64 {
    // Leading asymptotics z² ≈ −ln y − ln(√π z) as the start.
    let mut z = (-ln_y).sqrt();
    z = (-ln_y - (SQRT_PI * z).ln()).max(0.0).sqrt();
    for _ in 0..20 {
        let ex = erfcx(z);
        let phi = z * z - ex.ln() + ln_y;
        let dz = phi * SQRT_PI * ex / 2.0;
        z -= dz;
        if dz.abs() <= 2.0 * f64::EPSILON * z {
            break;
        }
    }
    z
}

/// z ≥ 0 with erfc(z) = y for a normal y in (0, 1]: statrs' erfc_inv, then one Newton step on
/// libm's erfc (the correction is relative to erfc's own 1-ulp accuracy).
fn erfc_inv_polished(y: f64) -> f64 {
    let z = statrs::function::erf::erfc_inv(y);
    if z <= 0.0 || !z.is_finite() {
        return z.max(0.0);
    }
    // erfc′(z) = −(2/√π) e^{−z²}; Newton: z += (erfc(z) − y) / ((2/√π) e^{−z²}).
    let d = (libm::erfc(z) - y) * SQRT_PI / 2.0 * (z * z).exp();
    z + d
}

/// z ≥ 0 with erf(z) = w for w in [0, 1): statrs' erf_inv, then one Newton step on libm's erf.
fn erf_inv_polished(w: f64) -> f64 {
    if w <= 0.0 {
        return 0.0;
    }
    let z = statrs::function::erf::erf_inv(w);
    z + (w - libm::erf(z)) * SQRT_PI / 2.0 * (z * z).exp()
}

/// The exact continuum solution for one (g, Λ).
///
/// ```
/// use fvk_sce::continuum::ExactGamma;
/// let ex = ExactGamma::new(0.0, 1.0);
/// assert!((ex.gamma(1.0) - 3f64.sqrt() / 4.0).abs() < 1e-16); // THEORY.md §3
/// let ex = ExactGamma::new(0.3, 2.0);
/// assert!((ex.dgamma(2.0) - 4.0 * 0.3 / 2.0).abs() < 1e-15); // Γ′(Λ) = 4g/Λ
/// assert!(ex.ln_gamma(1e-300).is_finite() && ex.gamma(1e-300) == 0.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ExactGamma {
    /// Coupling g ≥ 0.
    pub g: f64,
    /// Cut-off Λ > 0.
    pub cutoff: f64,
    /// z₁ = 4g/√(3π).
    z1: f64,
    /// ln E = ln erfc(z₁).
    ln_e: f64,
    /// E itself (0 once it underflows).
    e: f64,
}

impl ExactGamma {
    /// The solution for coupling `g` and cut-off `cutoff`. Inputs are assumed validated
    /// (g ≥ 0 finite, Λ > 0 finite; see `ContinuumParams`).
    pub fn new(g: f64, cutoff: f64) -> Self {
        let z1 = 4.0 * g / (3.0 * PI).sqrt();
        let ln_e = ln_erfc(z1);
        let e = if z1 < ERFC_NORMAL_MAX {
            libm::erfc(z1)
        } else {
            0.0
        };
        ExactGamma {
            g,
            cutoff,
            z1,
            ln_e,
            e,
        }
    }

    /// z(q) = erfc⁻¹(E x⁴) ≥ z₁, x = q/Λ, for 0 < q ≤ Λ.
    pub fn z(&self, q: f64) -> f64 {
        let x = q / self.cutoff;
        if x >= 1.0 {
            return self.z1;
        }
        let x2 = x * x;
        let y = self.e * x2 * x2;
        if y > 0.5 {
            // Near x = 1 (and small g) z is small and erfc⁻¹(y) for y ≈ 1 would inherit y's
            // absolute rounding as a relative error in z (and in Γ′, which vanishes at Λ for
            // g = 0). Use z = erf⁻¹(1 − y) with 1 − y = erf(z₁) + E(1 − x)(1 + x)(1 + x²),
            // exact enough term by term.
            let w = libm::erf(self.z1) + self.e * ((1.0 - x) * (1.0 + x) * (1.0 + x2));
            erf_inv_polished(w)
        } else if y >= 1e-300 {
            erfc_inv_polished(y)
        } else if self.ln_e.is_finite() {
            erfc_inv_log(self.ln_e + 4.0 * x.ln())
        } else {
            // z₁² overflows (g ≳ 1.03e154), so ln E = −∞. From z² − ln erfcx(z) = z₁² −
            // ln erfcx(z₁) − 4 ln x: z = z₁ − 2 ln x / z₁ + O(z₁⁻³), which is z₁ to rounding
            // (the correction is below 1e-150 against z₁ > 1e154). Then Γ = g x⁴ to rounding.
            self.z1 - 2.0 * x.ln() / self.z1
        }
    }

    /// Whether z₁ = 4g/√(3π) is beyond 1e300 (g ≳ 4e299; z₁ overflows from g ≈ 4.5e307):
    /// there u = (√3/4)/erfcx(z) is g to rounding (erfcx(z) = 1/(√π z)·(1 − 1/(2z²) + …), z
    /// = z₁ − 2 ln x/z₁, and the corrections are below 1e-600), taken as g, since erfcx itself
    /// turns subnormal, then 0, and z₁ infinite.
    fn huge(&self) -> bool {
        self.z1.is_nan() || self.z1 > 1e300
    }

    /// u(q) = Γ(q)/x⁴ = (√3/4)/erfcx(z): finite and accurate for every q > 0 and finite g.
    pub fn u(&self, q: f64) -> f64 {
        if self.huge() {
            return self.g;
        }
        GAMMA_CUTOFF_G0 / erfcx(self.z(q))
    }

    /// Γ(q) for 0 ≤ q ≤ Λ. Underflows cleanly to 0 below q/Λ ≈ 1e-77; use [`ExactGamma::ln_gamma`]
    /// there.
    pub fn gamma(&self, q: f64) -> f64 {
        if q <= 0.0 {
            return 0.0;
        }
        let x = q / self.cutoff;
        let x2 = x * x;
        let x4 = x2 * x2;
        if x4 >= 1e-290 {
            x4 * self.u(q)
        } else {
            self.ln_gamma(q).exp()
        }
    }

    /// ln Γ(q) = ln(√3/4) + 4 ln x − ln erfcx(z), for 0 < q ≤ Λ.
    pub fn ln_gamma(&self, q: f64) -> f64 {
        let x = q / self.cutoff;
        if self.huge() {
            return self.g.ln() + 4.0 * x.ln();
        }
        GAMMA_CUTOFF_G0.ln() + 4.0 * x.ln() - erfcx(self.z(q)).ln()
    }

    /// Γ′(q) = √(3π) x³ z / Λ (from the first integral ½(Γ′/q³)² + (3π/2) ln Γ = K).
    pub fn dgamma(&self, q: f64) -> f64 {
        let x = q / self.cutoff;
        if self.huge() {
            // √(3π) z = 4g (1 + O(z⁻²)).
            return 4.0 * (self.g / self.cutoff) * x * x * x;
        }
        (3.0 * PI).sqrt() * x * x * x * self.z(q) / self.cutoff
    }

    /// Γ(Λ) = (√3/4)/erfcx(z₁), the value the shooting solvers look for.
    pub fn gamma_at_cutoff(&self) -> f64 {
        self.u(self.cutoff)
    }

    /// The continuum structure factor S(q) = x²/(2Γ(q)) = 1/(2 x² u(q)) (`eq:2pt 0 order` with
    /// Γ_n = n_max⁴ Γ(|n|/n_max); the lattice S_n is S/n_max²).
    pub fn structure_factor(&self, q: f64) -> f64 {
        let x = q / self.cutoff;
        1.0 / (2.0 * x * x * self.u(q))
    }
}
