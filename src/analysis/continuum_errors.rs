//! The paper's approximations of Γ(q) against the exact solution (THEORY.md §3): the
//! comparisons behind the continuum error figure, and their relative errors as curves.

use crate::continuum::{
    shooting::ShootingParams, Comparison, ContinuumParams, ExactGamma, Methods,
};
use crate::error::Result;
use crate::theory::Theory;

/// The comparisons behind the continuum error figure: exact, shoot-log and every approximation
/// on a 200-point log grid from `q_min` to 1 (Λ = 1), for each g, (A, B) from the theory's
/// branch and the order-4 series.
///
/// # Errors
/// Invalid g or q_min; solver errors.
pub fn compare(gs: &[f64], q_min: f64, theory: &Theory) -> Result<Vec<Comparison>> {
    let methods = Methods {
        shoot_q: false,
        shoot_log: true,
    };
    gs.iter()
        .map(|&g| {
            let p = ContinuumParams::new(g, 1.0)?;
            Comparison::compute(
                p,
                q_min,
                200,
                methods,
                ShootingParams::default(),
                4,
                theory.branch(),
            )
        })
        .collect()
}

/// |Γ_approx/Γ_exact − 1| of each route along q, floored at 1e-17 (a log axis).
#[derive(Debug, Clone, PartialEq)]
pub struct ErrorCurves {
    /// Coupling.
    pub g: f64,
    /// Cut-off Λ.
    pub cutoff: f64,
    /// Order of the (A, B) series.
    pub series_order: usize,
    /// The grid's first q (1e-6 for an empty grid).
    pub q_min: f64,
    /// Two-point form with (A, B) from the roots (empty beyond the fold).
    pub two_point: Vec<(f64, f64)>,
    /// Two-point form with (A, B) from the series.
    pub two_point_series: Vec<(f64, f64)>,
    /// Small-q form, A alone.
    pub small_q: Vec<(f64, f64)>,
    /// shoot-log, when it ran.
    pub shoot_log: Option<Vec<(f64, f64)>>,
}

impl ErrorCurves {
    /// The errors of one comparison against the closed form, evaluated as u = Γ/x⁴ with
    /// x = q/Λ.
    pub fn from_comparison(c: &Comparison) -> Self {
        let ex = ExactGamma::new(c.g, c.cutoff);
        let err = |v: f64, q: f64| {
            let x = q / c.cutoff;
            ((v / (x * x * x * x)) / ex.u(q) - 1.0).abs()
        };
        let pick = |f: &dyn Fn(&crate::continuum::ComparisonPoint) -> Option<f64>| {
            c.points
                .iter()
                .filter_map(|p| Some((p.q, err(f(p)?, p.q).max(1e-17))))
                .collect::<Vec<_>>()
        };
        ErrorCurves {
            g: c.g,
            cutoff: c.cutoff,
            series_order: c.series_order,
            q_min: c.points.first().map_or(1e-6, |p| p.q),
            two_point: pick(&|p| p.routes.two_point),
            two_point_series: pick(&|p| Some(p.routes.two_point_series)),
            small_q: pick(&|p| Some(p.routes.small_q)),
            shoot_log: c
                .points
                .iter()
                .any(|p| p.routes.shoot_log.is_some())
                .then(|| pick(&|p| p.routes.shoot_log)),
        }
    }
}
