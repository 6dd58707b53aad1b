//! Scene `lattice`: the discrete SCE per lattice point (N = 20, g = 0.1) on the square and the
//! disk against the continuum: heat maps, S_n along rays, every mode as CSV, f(θ) per ray.

use super::{Context, Scene, SceneOutput};
use crate::analysis::lattice_vs_continuum::LatticeFigure;
use crate::error::Result;
use crate::modes::ModeKind;
use crate::output::{csv, plot};
use crate::theory::PAPER_F_THETA;
use serde_json::json;

/// The `lattice` scene.
pub struct Lattice;

/// Coupling and half-width solved.
const G: f64 = 0.1;
const N: usize = 20;

impl Scene for Lattice {
    fn name(&self) -> &'static str {
        "lattice"
    }

    fn inputs(&self, _quick: bool) -> serde_json::Value {
        json!({"g": G, "n": N, "modes": ["square", "disk"], "tol": 1e-12})
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let mut o = SceneOutput::default();
        let mut nums = Vec::new();
        let mut text = String::from(
            "The discrete SCE solved per lattice point (N = 20, g = 0.1) against the continuum \
             n_max⁴Γ(|n|/n_max): ",
        );
        for kind in [ModeKind::Square, ModeKind::Disk] {
            let r = crate::analysis::lattice_report::run_with(
                &crate::model::Model::of(G, kind, N)?,
                crate::lattice::Closure::First,
                Default::default(),
                ctx.theory,
                &crate::observe::Quiet,
            )?;
            let fig = LatticeFigure::from_report(&r);
            let tag = format!("{kind:?}").to_lowercase();
            o.save(
                ctx.out,
                &format!("lattice_heatmap_{tag}.svg"),
                &plot::lattice_heatmap(&fig)?,
            )?;
            o.save(
                ctx.out,
                &format!("lattice_rays_{tag}.svg"),
                &plot::lattice_rays(&fig).render()?,
            )?;
            o.save(
                ctx.out,
                &format!("lattice_{tag}.csv"),
                &csv::lattice_csv(&fig),
            )?;
            let f: Vec<Option<f64>> = r.angles.iter().map(|a| a.f_theta).collect();
            text.push_str(&format!(
                "{tag}: largest deviation {:.1} % over all modes, f(θ) = B_fit/B_theory = {} for 0°, 15°, 30°, 45°. ",
                100.0 * r.max_rel_dev_all_modes,
                f.iter().map(|v| v.map_or("-".into(), |x| format!("{x:.2}"))).collect::<Vec<_>>().join(", ")
            ));
            nums.push(
                json!({"modes": tag, "max_rel_dev_all_modes": r.max_rel_dev_all_modes, "f_theta": f}),
            );
        }
        let paper: Vec<String> = PAPER_F_THETA
            .iter()
            .map(|f| format!("{f:.2}").replace('-', "−"))
            .collect();
        text.push_str(&format!(
            "The paper's simulation found f = {}.",
            paper.join(", ")
        ));
        o.text = text;
        o.numbers = json!({"lattice": nums});
        Ok(o)
    }
}
