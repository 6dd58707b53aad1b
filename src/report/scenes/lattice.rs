//! Scene `lattice`: the discrete SCE per lattice point (N = 20, g = 0.1) on the square and the
//! disk against the continuum: heat maps, S_n along rays, every mode as CSV, f(θ) per ray.

use super::{fixed, pct_abs, Context, Scene, SceneOutput, SceneTable};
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
        let mut t = SceneTable::new(
            "Largest deviation from the continuum over all modes, and f(θ) = B_fit/B_theory per ray",
            ["modes", "largest deviation (%)", "f(0°)", "f(15°)", "f(30°)", "f(45°)"],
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
            t.push(
                [tag.clone(), pct_abs(r.max_rel_dev_all_modes, 1)]
                    .into_iter()
                    .chain(f.iter().map(|v| fixed(*v, 2))),
            );
            nums.push(
                json!({"modes": tag, "max_rel_dev_all_modes": r.max_rel_dev_all_modes, "f_theta": f}),
            );
        }
        t.push(
            ["the paper's simulation".to_string(), "–".to_string()]
                .into_iter()
                .chain(PAPER_F_THETA.iter().map(|f| format!("{f:.2}"))),
        );
        o.text =
            "The discrete SCE solved per lattice point (N = 20, g = 0.1) on the square box and \
                  the disk against the continuum n_max⁴Γ(|n|/n_max): heat maps of the ratio, S_n \
                  along the rays, and the paper's footnote quantity f(θ) from fits of `eq:S_n`."
                .into();
        o.tables.push(t);
        o.numbers = json!({"lattice": nums});
        Ok(o)
    }
}
