//! Scene `screened`: the first-order SCE against the screened closure (THEORY.md §9) against
//! the simulation, on the `simulation` scene's runs (read from its cache, no extra simulation;
//! the screened Γ is solved once per run, which at N = 12 is milliseconds): S_pred/S_sim along
//! the rays, S_sim/S_pred − 1 by band, and per g the miss over the bands with |n| ≥ 2 and the
//! decay rate Γ_half over both Γ's in the bulk.

use super::simulation::simulation_configs;
use super::{pct, pct_abs, Context, Scene, SceneOutput, SceneTable};
use crate::analysis::dynamics_figures::{rate_or_shape, Mean};
use crate::analysis::simulation::SimResult;
use crate::error::Result;
use crate::modes::ModeSet;
use crate::output::plot;
use serde_json::json;

/// The `screened` scene.
pub struct Screened;

impl Scene for Screened {
    fn name(&self) -> &'static str {
        "screened"
    }

    fn inputs(&self, quick: bool) -> serde_json::Value {
        json!({ "simulations": simulation_configs(quick) })
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let mut o = SceneOutput::default();
        let (results, cached) = super::simulation::results(ctx)?;
        o.cached = cached;
        o.save(
            ctx.out,
            "screened_rays.svg",
            &plot::LineChart::render_panels(&plot::screened_ray_panels(&results), 2)?,
        )?;
        o.save(
            ctx.out,
            "screened_bands.svg",
            &plot::screened_band_chart(&results).render()?,
        )?;
        let per_g: Vec<PerG> = results.iter().map(per_g).collect();
        o.save(
            ctx.out,
            "screened.json",
            &crate::output::to_json(&json!({ "per_g": per_g, "bands": results.iter()
                .map(|r| json!({"g": r.config.g, "bands": r.bands})).collect::<Vec<_>>() })),
        )?;
        o.numbers = json!({ "per_g": per_g });
        let r0 = &results[0];
        o.text = text(r0.config.modes, r0.config.n, r0.config.runs, ctx.quick);
        o.tables = vec![s_table(&per_g), rate_table(&per_g)];
        Ok(o)
    }
}

/// One run's verdict on both closures.
#[derive(Debug, Clone, serde::Serialize)]
struct PerG {
    g: f64,
    /// Over the bands with |n| ≥ 2: max and rms of |S_pred/S_sim − 1|, first order.
    first_max: f64,
    first_rms: f64,
    /// The same for the screened closure (`None` without it).
    screened_max: Option<f64>,
    screened_rms: Option<f64>,
    /// Bulk (2 ≤ |n| < n_max/2) Γ_half over each Γ, weighted over the ray modes.
    half_over_first: Option<Mean>,
    half_over_screened: Option<Mean>,
    /// Over the distinct ray modes with |n| ≥ 2 and a measured Γ_half: max and rms of
    /// |Γ_pred/Γ_half − 1|, first order and screened, and how many modes.
    rate_first_max: Option<f64>,
    rate_first_rms: Option<f64>,
    rate_screened_max: Option<f64>,
    rate_screened_rms: Option<f64>,
    rate_modes: usize,
    /// Why the screened comparison is missing.
    screened_error: Option<String>,
}

/// max and rms of |v| (`None` for no values).
fn max_rms_of(v: &[f64]) -> (Option<f64>, Option<f64>) {
    if v.is_empty() {
        return (None, None);
    }
    let max = v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt();
    (Some(max), Some(rms))
}

/// max and rms of |1/(1 + x) − 1| over `xs`.
fn max_rms(xs: &[f64]) -> (f64, f64) {
    let m: Vec<f64> = xs.iter().map(|x| 1.0 / (1.0 + x) - 1.0).collect();
    let max = m.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let rms = (m.iter().map(|v| v * v).sum::<f64>() / m.len().max(1) as f64).sqrt();
    (max, rms)
}

fn per_g(r: &SimResult) -> PerG {
    let outer: Vec<_> = r.bands.iter().filter(|b| b.n_lo >= 2.0 - 1e-9).collect();
    let (first_max, first_rms) = max_rms(&outer.iter().map(|b| b.excess).collect::<Vec<_>>());
    let scr: Option<Vec<f64>> = outer.iter().map(|b| b.excess_screened).collect();
    let scr = scr.filter(|v| !v.is_empty()).map(|v| max_rms(&v));
    let n_max = ModeSet {
        kind: r.config.modes,
        n: r.config.n,
    }
    .n_max();
    // Per distinct ray mode (a mode on two rays counts once), the rate miss of each closure.
    let (mut rf, mut rs, mut seen) = (Vec::new(), Vec::new(), Vec::new());
    for m in r.correlations.iter().flat_map(|c| &c.modes) {
        if m.abs_n < 2.0 - 1e-9 || seen.contains(&m.n) {
            continue;
        }
        seen.push(m.n);
        if let Some(h) = m.gamma_half {
            rf.push(m.gamma_sce / h - 1.0);
            if let Some(gs) = m.gamma_screened {
                rs.push(gs / h - 1.0);
            }
        }
    }
    let ((rate_first_max, rate_first_rms), (rate_screened_max, rate_screened_rms)) =
        (max_rms_of(&rf), max_rms_of(&rs));
    let bulk = r
        .correlations
        .as_ref()
        .map(|c| rate_or_shape(r.config.g, c, n_max).bulk);
    PerG {
        g: r.config.g,
        first_max,
        first_rms,
        screened_max: scr.map(|s| s.0),
        screened_rms: scr.map(|s| s.1),
        half_over_first: bulk.as_ref().and_then(|b| b.half_over_sce),
        half_over_screened: bulk.as_ref().and_then(|b| b.half_over_screened),
        rate_first_max,
        rate_first_rms,
        rate_screened_max,
        rate_screened_rms,
        rate_modes: rf.len(),
        screened_error: r.screened_error.clone(),
    }
}

/// What the scene shows, in three sentences.
fn text(modes: crate::modes::ModeKind, n: usize, runs: usize, quick: bool) -> String {
    format!(
        "The first-order SCE and the response-screened closure (THEORY.md §9) against the \
         simulation scene's runs ({modes:?} N = {n}, {runs} runs{}): S_pred/S_sim along the rays \
         (error bars from S_sim's), and S_sim/S_pred − 1 by band of |n| (errors between runs). \
         The tables give per g the max and rms miss over the bands with |n| ≥ 2 and over the \
         distinct ray modes' decay rates Γ_half = ln 2/t½, and Γ_half over each closure's Γ_n in \
         the bulk (2 ≤ |n| < n_max/2, weighted over the ray modes). The whole validity map's \
         judgement is in the guide (closures beyond first order).",
        if quick { ", --quick" } else { "" },
    )
}

/// "12.3" from a fraction, "–" when absent.
fn p1(x: Option<f64>) -> String {
    x.map_or("–".into(), |x| pct_abs(x, 1))
}

/// The miss of S_n per g, first order and screened (with a note where the screened solve failed).
fn s_table(v: &[PerG]) -> SceneTable {
    let noted = v.iter().any(|x| x.screened_error.is_some());
    let mut header = vec![
        "g",
        "first order: max (%)",
        "rms (%)",
        "screened: max (%)",
        "rms (%)",
    ];
    if noted {
        header.push("note");
    }
    let mut t = SceneTable::new("|S_pred/S_sim − 1| over the bands with |n| ≥ 2", header);
    for x in v {
        let mut row = vec![
            x.g.to_string(),
            p1(Some(x.first_max)),
            p1(Some(x.first_rms)),
            p1(x.screened_max),
            p1(x.screened_rms),
        ];
        if noted {
            row.push(x.screened_error.clone().unwrap_or_default());
        }
        t.push(row);
    }
    t
}

/// The miss of the decay rates per g, and the bulk's Γ_half over each closure's Γ_n.
fn rate_table(v: &[PerG]) -> SceneTable {
    let mut t = SceneTable::new(
        "Decay rates: |Γ_pred/Γ_half − 1| over the ray modes with |n| ≥ 2, and the bulk's Γ_half/Γ_n − 1",
        [
            "g",
            "ray modes",
            "first order: max (%)",
            "rms (%)",
            "screened: max (%)",
            "rms (%)",
            "bulk, first order (%)",
            "±",
            "bulk, screened (%)",
            "±",
        ],
    );
    let bulk = |m: &Option<Mean>| {
        m.map_or(["–".to_string(), "–".to_string()], |m| {
            [pct(m.mean - 1.0, 1), pct_abs(m.err, 1)]
        })
    };
    for x in v {
        let mut row = vec![
            x.g.to_string(),
            x.rate_modes.to_string(),
            p1(x.rate_first_max),
            p1(x.rate_first_rms),
            p1(x.rate_screened_max),
            p1(x.rate_screened_rms),
        ];
        row.extend(bulk(&x.half_over_first));
        row.extend(bulk(&x.half_over_screened));
        t.push(row);
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_text_is_three_sentences_under_600_characters() {
        let s = text(crate::modes::ModeKind::Square, 12, 8, false);
        assert!(s.chars().count() <= 600, "{}", s.chars().count());
        assert_eq!(crate::report::markdown::sentences(&s), 3, "{s}");
    }
}
