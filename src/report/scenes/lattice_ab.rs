//! Scene `lattice-ab`: A(θ), B(θ) fitted on each ray of the square-box SCE (N = 20) against g,
//! with the branch's A(g), B(g) and the paper's f(θ)·B(g).

use super::{fixed, Context, Scene, SceneOutput, SceneTable};
use crate::error::Result;
use crate::modes::ModeKind;
use crate::output::{plot, to_json};
use serde_json::json;

/// The `lattice-ab` scene.
pub struct LatticeAb;

/// The couplings scanned.
const GS: [f64; 8] = [0.0, 0.01, 0.03, 0.1, 0.2, 0.4, 0.6, 0.9];
/// Half-width of the square box.
const N: usize = 20;

impl Scene for LatticeAb {
    fn name(&self) -> &'static str {
        "lattice-ab"
    }

    fn inputs(&self, _quick: bool) -> serde_json::Value {
        json!({"g": GS, "n": N, "modes": "square"})
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let scan = crate::analysis::lattice_report::ab_scan(&GS, ModeKind::Square, N, ctx.theory)?;
        let mut o = SceneOutput::default();
        o.save(
            ctx.out,
            "lattice_ab.svg",
            &plot::LineChart::render_panels(&plot::lattice_ab_panels(&scan), 2)?,
        )?;
        o.save(ctx.out, "lattice_ab.json", &to_json(&scan))?;
        o.numbers = serde_json::to_value(&scan).unwrap_or_default();
        o.text =
            "A(θ) and B(θ) fitted on each ray of the square-box SCE (N = 20) against g, with the \
               branch's A(g), B(g) and the paper's f(θ)·B(g): the square mode set alone makes B \
               grow with the angle, and A too, unlike the simulation's isotropic A."
                .into();
        o.tables.push(b_table(&scan));
        Ok(o)
    }
}

/// B fitted per ray against the branch's B(g), one row per g.
fn b_table(s: &crate::analysis::lattice_report::AbScan) -> SceneTable {
    let mut header = vec!["g".to_string(), "B(g), branch".to_string()];
    header.extend(s.degrees.iter().map(|d| format!("B fitted, {d}°")));
    let mut t = SceneTable::new(
        "B fitted on each ray of the square-box SCE (N = 20)",
        header,
    );
    for (k, g) in s.g.iter().enumerate() {
        let mut row = vec![g.to_string(), fixed(s.b_theory.get(k).copied(), 4)];
        row.extend(s.b.iter().map(|b| fixed(b.get(k).copied(), 4)));
        t.push(row);
    }
    t
}
