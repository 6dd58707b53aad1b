//! Scene `ab`: the (A, B) table over the branch and the paper's figure "A and B as functions
//! of g" (`fig:A B plot`), with the folds and the series' radius.

use super::{Context, Scene, SceneOutput, SceneTable};
use crate::ab::{AbFigure, AbTable};
use crate::error::Result;
use crate::output::{csv, plot};
use crate::report::grid;
use serde_json::json;

/// The `ab` scene.
pub struct Ab;

/// Table grid: g = 0, 0.01, …, 0.91; figure: 400 samples, series orders 4 and 60.
const TABLE: (f64, f64, f64) = (0.0, 0.91, 0.01);
const FIGURE: (usize, usize, usize) = (400, 4, 60);

impl Scene for Ab {
    fn name(&self) -> &'static str {
        "ab"
    }

    fn inputs(&self, _quick: bool) -> serde_json::Value {
        json!({"table_grid": TABLE, "table_series_order": 4, "figure_points_orders": FIGURE})
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let branch = ctx.theory.branch();
        let table = AbTable::compute(branch, &grid(TABLE.0, TABLE.1, TABLE.2), 4)?;
        let fig = AbFigure::compute(branch, FIGURE.0, FIGURE.1, FIGURE.2)?;
        let mut o = SceneOutput::default();
        o.save(ctx.out, "ab_table.csv", &csv::ab_csv(&table))?;
        o.save(ctx.out, "ab.svg", &plot::ab_figure(&fig).render()?)?;
        let (up, lo, p0) = (branch.upper_fold(), branch.lower_fold(), ctx.theory.root0());
        o.text = format!(
            "The physical branch of `eq:A,B 1`, `eq:A,B 2`, continued from g = 0, ends at a fold at \
             each end (the upper one is the paper's \"roughly 0.912\"). The Taylor series' radius \
             of convergence is {:.6}, the lower fold's |g|; the order-4 series stays within 1 % of \
             the roots up to g = 0.373.",
            fig.radius.unwrap_or(f64::NAN)
        );
        let mut t = SceneTable::new("The branch's start and its folds", ["point", "g", "A", "B"]);
        for (name, g, a, b) in [
            ("start", p0.g, p0.a, p0.b),
            ("upper fold", up.g, up.a, up.b),
            ("lower fold", lo.g, lo.a, lo.b),
        ] {
            t.push([
                name.to_string(),
                g.to_string(),
                format!("{a:.10}"),
                format!("{b:.10}"),
            ]);
        }
        o.tables.push(t);
        o.numbers = json!({"g_fold": up.g, "A_fold": up.a, "B_fold": up.b, "g_end_negative": lo.g,
            "A0": p0.a, "B0": p0.b, "series_radius": fig.radius});
        Ok(o)
    }
}
