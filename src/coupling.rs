//! The dimensionless coupling g of the nondimensional model (`eq:fvk fourier dmnless`) from a
//! sheet's material constants in SI units: g = 2π/(12(1 − ν²)) · √(α h⁵ E / D).

use crate::error::{Error, Param, Range, Result};
use serde::Serialize;

/// How the friction coefficient α (kg m⁻² s⁻¹) is given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Friction {
    /// α directly.
    Alpha(f64),
    /// α = ρ h γ from the density ρ (kg/m³) and the damping rate γ (1/s).
    DensityDamping {
        /// Density ρ.
        density: f64,
        /// Damping rate γ.
        damping_rate: f64,
    },
}

/// A sheet's material constants (SI).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Material {
    /// Thickness h (m).
    pub thickness: f64,
    /// Young's modulus E (Pa).
    pub young: f64,
    /// Poisson ratio ν.
    pub poisson: f64,
    /// Friction α, directly or as ρhγ.
    pub friction: Friction,
    /// Noise strength D (N²/Hz).
    pub noise: f64,
}

/// The coupling and the α it used.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Coupling {
    /// g = 2π/(12(1 − ν²)) · √(α h⁵ E / D).
    pub g: f64,
    /// α (kg m⁻² s⁻¹).
    pub friction: f64,
}

fn positive(param: Param, x: f64, unit: &'static str) -> Result<()> {
    if x.is_finite() && x > 0.0 {
        Ok(())
    } else {
        Err(Error::bad(param, x, Range::Positive { unit }))
    }
}

impl Material {
    /// The paper's steel sheet: h = 0.5 mm, E = 200 GPa, D = 5·10⁻³ N²/Hz, γ = 5 Hz,
    /// ρ = 8·10³ kg/m³, 1 − ν² ≈ 1 (ν = 0). Its g is about 0.08 ("g ~ 0.1" in the paper).
    ///
    /// ```
    /// let g = fvk_sce::coupling::Material::paper_steel().coupling().unwrap().g;
    /// assert!((g - std::f64::consts::PI / 6.0 * 0.025f64.sqrt()).abs() < 1e-15);
    /// ```
    pub fn paper_steel() -> Self {
        Material {
            thickness: 0.5e-3,
            young: 200e9,
            poisson: 0.0,
            friction: Friction::DensityDamping {
                density: 8e3,
                damping_rate: 5.0,
            },
            noise: 5e-3,
        }
    }

    /// Check every constant: h, E, D, α (or ρ, γ) finite and positive; −1 < ν ≤ 0.5.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming the first argument out of range.
    pub fn validate(&self) -> Result<()> {
        positive(Param::Thickness, self.thickness, "metres")?;
        positive(Param::Young, self.young, "pascals")?;
        positive(Param::Noise, self.noise, "N^2/Hz")?;
        if !(self.poisson.is_finite() && self.poisson > -1.0 && self.poisson <= 0.5) {
            return Err(Error::bad(
                Param::Poisson,
                self.poisson,
                Range::LeftOpen { lo: -1.0, hi: 0.5 },
            ));
        }
        match self.friction {
            Friction::Alpha(a) => positive(Param::Friction, a, "kg m^-2 s^-1")?,
            Friction::DensityDamping {
                density,
                damping_rate,
            } => {
                positive(Param::Density, density, "kg/m^3")?;
                positive(Param::DampingRate, damping_rate, "1/s")?;
            }
        }
        Ok(())
    }

    /// α in kg m⁻² s⁻¹.
    pub fn alpha(&self) -> f64 {
        match self.friction {
            Friction::Alpha(a) => a,
            Friction::DensityDamping {
                density,
                damping_rate,
            } => density * self.thickness * damping_rate,
        }
    }

    /// The coupling g, computed in logarithms (ln g = ln(2π/(12(1 − ν²))) + ½(ln α + 5 ln h +
    /// ln E − ln D)) so that it is found wherever it is a normal double, whatever the inputs'
    /// own sizes; α likewise.
    ///
    /// # Errors
    /// As [`Material::validate`]; [`Error::Invalid`] with [`Range::Unrepresentable`] naming the
    /// input that contributes most when g (or α) leaves the normal range of a double.
    pub fn coupling(&self) -> Result<Coupling> {
        self.validate()?;
        let h = self.thickness;
        // (parameter, value, its share of the logarithm).
        let alpha_terms: Vec<(Param, f64, f64)> = match self.friction {
            Friction::Alpha(a) => vec![(Param::Friction, a, a.ln())],
            Friction::DensityDamping {
                density,
                damping_rate,
            } => vec![
                (Param::Density, density, density.ln()),
                (Param::Thickness, h, h.ln()),
                (Param::DampingRate, damping_rate, damping_rate.ln()),
            ],
        };
        let alpha = match self.alpha() {
            a if a.is_normal() => a,
            _ => representable(
                "friction",
                alpha_terms.iter().map(|t| t.2).sum(),
                &alpha_terms,
            )?,
        };
        let prefactor = 2.0 * std::f64::consts::PI / (12.0 * (1.0 - self.poisson * self.poisson));
        let mut g_terms: Vec<(Param, f64, f64)> = vec![(Param::Thickness, h, 2.5 * h.ln())];
        match self.friction {
            Friction::Alpha(a) => g_terms.push((Param::Friction, a, 0.5 * a.ln())),
            Friction::DensityDamping {
                density,
                damping_rate,
            } => {
                g_terms[0].2 += 0.5 * h.ln();
                g_terms.push((Param::Density, density, 0.5 * density.ln()));
                g_terms.push((Param::DampingRate, damping_rate, 0.5 * damping_rate.ln()));
            }
        }
        g_terms.push((Param::Young, self.young, 0.5 * self.young.ln()));
        g_terms.push((Param::Noise, self.noise, -0.5 * self.noise.ln()));
        let direct = prefactor * (alpha * h.powi(5) * self.young / self.noise).sqrt();
        // The direct product where every factor and the product are normal doubles (the same
        // digits as always); the logarithms otherwise.
        let g = if direct.is_normal() && (alpha * h.powi(5) * self.young).is_normal() {
            direct
        } else {
            let ln_g = prefactor.ln() + g_terms.iter().map(|t| t.2).sum::<f64>();
            representable("g", ln_g, &g_terms)?
        };
        Ok(Coupling { g, friction: alpha })
    }
}

/// e^`ln_x` when that is a normal double; else the error naming the term of `terms` (parameter,
/// value, its share of ln x) that pushes furthest in the direction of the overflow or underflow.
fn representable(quantity: &'static str, ln_x: f64, terms: &[(Param, f64, f64)]) -> Result<f64> {
    let x = ln_x.exp();
    if x.is_normal() {
        return Ok(x);
    }
    let sign = if ln_x > 0.0 { 1.0 } else { -1.0 };
    let worst = terms
        .iter()
        .max_by(|a, b| (sign * a.2).total_cmp(&(sign * b.2)))
        .expect("at least one term");
    let with = terms
        .iter()
        .filter(|t| t.0 != worst.0)
        .map(|t| (t.0, crate::error::Short(t.1).to_string()))
        .collect();
    Err(Error::bad(
        worst.0,
        worst.1,
        Range::Unrepresentable {
            quantity,
            log10: ln_x / std::f64::consts::LN_10,
            with,
        },
    ))
}
