//! Scene `continuum-error`: the relative error of each of the paper's approximations of Γ(q)
//! against the exact solution (THEORY.md §3), with the comparisons as CSV.

use super::{pct_abs, Context, Scene, SceneOutput, SceneTable};
use crate::analysis::continuum_errors::{compare, ErrorCurves};
use crate::continuum::Comparison;
use crate::error::Result;
use crate::output::{csv, plot};
use serde_json::json;

/// The `continuum-error` scene.
pub struct ContinuumError;

/// The couplings compared.
const GS: [f64; 4] = [0.0, 0.1, 0.5, 0.9];
/// The grid's lower end, q/Λ.
const Q_MIN: f64 = 1e-6;

impl Scene for ContinuumError {
    fn name(&self) -> &'static str {
        "continuum-error"
    }

    fn inputs(&self, _quick: bool) -> serde_json::Value {
        json!({"g": GS, "q_min": Q_MIN, "points": 200})
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let cs = compare(&GS, Q_MIN, ctx.theory)?;
        let curves: Vec<ErrorCurves> = cs.iter().map(ErrorCurves::from_comparison).collect();
        let mut o = SceneOutput::default();
        o.save(
            ctx.out,
            "continuum_error.svg",
            &plot::LineChart::render_panels(&plot::continuum_error_panels(&curves), 2)?,
        )?;
        for c in &cs {
            o.save(
                ctx.out,
                &format!("continuum_g{}.csv", c.g),
                &csv::continuum_csv(c),
            )?;
        }
        let nums: Vec<serde_json::Value> = cs
            .iter()
            .map(|c| json!({"g": c.g, "max_rel_err": c.max_rel_err}))
            .collect();
        o.text = "Relative error of each approximation of the paper against the exact Γ(q) \
                  (THEORY.md §3), q from 1e-6 to 1."
            .into();
        let mut t = SceneTable::new(
            "Largest relative error against the exact Γ(q)",
            ["g", "two-point (%)", "small-q (%)", "shoot-log"],
        );
        for c in &cs {
            t.push(row(c));
        }
        o.tables.push(t);
        o.numbers = json!({ "comparisons": nums });
        Ok(o)
    }
}

/// One g's maxima: the two-point form and the small-q form in per cent, shoot-log as a number.
fn row(c: &Comparison) -> [String; 4] {
    [
        c.g.to_string(),
        pct_abs(c.max_rel_err.two_point.unwrap_or(f64::NAN), 1),
        pct_abs(c.max_rel_err.small_q, 1),
        c.max_rel_err
            .shoot_log
            .map_or("–".into(), |e| format!("{e:.0e}")),
    ]
}
