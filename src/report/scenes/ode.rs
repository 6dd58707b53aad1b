//! Scene `ode`: the paper's figure "Comparison between numerical solutions of (ODE) and the
//! theory" (`fig:ODE Sol`), with the theory's largest error against the exact Γ per g.

use super::{pct_abs, Context, Scene, SceneOutput, SceneTable};
use crate::analysis::ode_figure::OdeFigure;
use crate::error::Result;
use crate::output::{plot, to_json};
use serde_json::json;

/// The `ode` scene.
pub struct Ode;

/// The couplings drawn.
const GS: [f64; 4] = [0.0, 0.1, 0.5, 1.0];

impl Scene for Ode {
    fn name(&self) -> &'static str {
        "ode"
    }

    fn inputs(&self, _quick: bool) -> serde_json::Value {
        json!({"g": GS, "points": 200, "series_order": 4})
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let fig = OdeFigure::compute(ctx.theory, &GS, 200, 4)?;
        let mut o = SceneOutput::default();
        o.save(ctx.out, "ode.svg", &plot::ode_figure(&fig).render()?)?;
        o.save(ctx.out, "ode.json", &to_json(&fig))?;
        let errs: Vec<serde_json::Value> = fig
            .curves
            .iter()
            .map(|c| json!({"g": c.g, "max_rel_err_theory_vs_exact": c.theory_error()}))
            .collect();
        o.text = "The paper's figure \"Comparison between numerical solutions of (ODE) and the \
                  theory\": the downward shooting (lines) against `eq:ODE sol` with the order-4 \
                  series (markers), and the theory's error against the exact solution."
            .into();
        let mut t = SceneTable::new(
            "Largest relative error of the theory against the exact Γ on q ∈ [0.005, 1]",
            ["g", "error (%)"],
        );
        for e in &errs {
            t.push([
                e["g"].as_f64().map_or("–".into(), |g| g.to_string()),
                pct_abs(
                    e["max_rel_err_theory_vs_exact"]
                        .as_f64()
                        .unwrap_or(f64::NAN),
                    1,
                ),
            ]);
        }
        o.tables.push(t);
        o.numbers = json!({ "curves": errs });
        Ok(o)
    }
}
