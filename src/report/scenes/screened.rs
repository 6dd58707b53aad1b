//! Scene `screened`: the first-order SCE against the screened closure (THEORY.md §9) against
//! the simulation, on the `simulation` scene's runs (read from its cache, no extra simulation;
//! the screened Γ is solved once per run, which at N = 12 is milliseconds): S_pred/S_sim along
//! the rays, S_sim/S_pred − 1 by band, and per g the miss over the bands with |n| ≥ 2 and the
//! decay rate Γ_half over both Γ's in the bulk.

use super::simulation::simulation_configs;
use super::{Context, Scene, SceneOutput};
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
                .map(|r| json!({"g": r.g, "bands": r.bands})).collect::<Vec<_>>() })),
        )?;
        o.numbers = json!({ "per_g": per_g });
        o.text = text(&per_g, &results[0], ctx.quick);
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
        kind: r.modes,
        n: r.n,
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
        .map(|c| rate_or_shape(r.g, c, n_max).bulk);
    PerG {
        g: r.g,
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

/// The scene's paragraph.
fn text(v: &[PerG], r: &SimResult, quick: bool) -> String {
    let pct = |x: Option<f64>| x.map_or("-".into(), |x| format!("{:.1} %", 100.0 * x));
    let rate = |m: &Option<Mean>| {
        m.map_or("-".into(), |m| {
            format!("{:+.1} % ± {:.1} %", 100.0 * (m.mean - 1.0), 100.0 * m.err)
        })
    };
    let per_g: Vec<String> = v
        .iter()
        .map(|x| {
            format!(
                "g = {}: max/rms miss of S first order {}/{}, screened {}/{}; of the rate \
                 ({} modes) first order {}/{}, screened {}/{}; bulk Γ_half/Γ − 1 first order \
                 {}, screened {}{}",
                x.g,
                pct(Some(x.first_max)),
                pct(Some(x.first_rms)),
                pct(x.screened_max),
                pct(x.screened_rms),
                x.rate_modes,
                pct(x.rate_first_max),
                pct(x.rate_first_rms),
                pct(x.rate_screened_max),
                pct(x.rate_screened_rms),
                rate(&x.half_over_first),
                rate(&x.half_over_screened),
                x.screened_error
                    .as_ref()
                    .map_or(String::new(), |e| format!(" ({e})"))
            )
        })
        .collect();
    format!(
        "The first-order SCE against the response-screened closure (THEORY.md §9) against the \
         simulation scene's runs ({:?} N = {}, {} runs{}): S_pred/S_sim along the rays (error \
         bars from S_sim's), and S_sim/S_pred − 1 by band of |n| (errors between runs). Per g, \
         the max and rms over the bands with |n| ≥ 2 of |S_pred/S_sim − 1|, the same over the \
         distinct ray modes with |n| ≥ 2 of |Γ_pred/Γ_half − 1| (Γ_half = ln 2/t½), and Γ_half \
         over each closure's Γ_n in the bulk (2 ≤ |n| < n_max/2, weighted over \
         the ray modes): {}. The whole validity map's judgement is in docs/benchmarks.md.",
        r.modes,
        r.n,
        r.runs,
        if quick { ", --quick" } else { "" },
        per_g.join("; ")
    )
}
