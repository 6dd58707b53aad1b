//! Scene `structure-theory`: the paper's figure "The first order approximation for the
//! structure factor", `eq:S_n` with (A, B) from the roots for several g.

use super::{Context, Scene, SceneOutput};
use crate::error::Result;
use crate::output::{plot, table, table::Table};
use serde_json::json;

/// The `structure-theory` scene.
pub struct StructureTheory;

/// The couplings drawn.
const GS: [f64; 4] = [0.0, 0.01, 0.1, 0.5];
/// The cut-off of the figure.
const N_MAX: f64 = 100.0;

impl Scene for StructureTheory {
    fn name(&self) -> &'static str {
        "structure-theory"
    }

    fn inputs(&self, _quick: bool) -> serde_json::Value {
        json!({"g": GS, "n_max": N_MAX, "points": 201})
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let mut curves = Vec::new();
        let mut tab = Table::new(["g", "n", "S"]);
        for g in GS {
            let pts = ctx.theory.s_form_curve(g, N_MAX, 200)?;
            for &(n, s) in pts.iter().step_by(10) {
                tab.push([g.to_string(), table::exact(n), table::exact(s)]);
            }
            curves.push((g, pts));
        }
        let mut o = SceneOutput::default();
        let chart = plot::structure_theory(&curves, N_MAX);
        o.save(ctx.out, "sn_theory.svg", &chart.render()?)?;
        o.save(ctx.out, "sn_theory.csv", &tab.csv())?;
        o.numbers = json!({});
        o.text = "The paper's figure \"The first order approximation for the structure factor\": \
               `eq:S_n` with (A, B) from the roots for g = 0 … 0.5 against an n⁻² guide; the \
               logarithmic correction bends it at small n, the factor 1 + B n/n_max at large n."
            .into();
        Ok(o)
    }
}
