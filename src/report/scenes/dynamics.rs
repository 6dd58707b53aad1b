//! Scene `dynamics`: the time correlations C_n(t) of the `simulation` scene's runs (read from
//! its cache, no extra simulation) against the first-order SCE's e^{−Γ_n t}, and whether the
//! SCE's error is in the rate or in the shape of the decay.

use super::simulation::simulation_configs;
use super::{Context, Scene, SceneOutput};
use crate::analysis::dynamics::Correlations;
use crate::analysis::dynamics_figures::{figures, DynamicsFigures, Mean, RateOrShape, RateShape};
use crate::analysis::simulation::SimResult;
use crate::error::{Error, Result};
use crate::modes::ModeSet;
use crate::output::plot;
use serde_json::json;

/// The `dynamics` scene.
pub struct Dynamics;

/// The couplings whose decays are drawn, and the modes drawn (0° ray).
const DECAY_G: [f64; 2] = [0.1, 1.0];
const DECAY_N: [f64; 4] = [1.0, 2.0, 4.0, 8.0];

impl Scene for Dynamics {
    fn name(&self) -> &'static str {
        "dynamics"
    }

    fn inputs(&self, quick: bool) -> serde_json::Value {
        json!({ "simulations": simulation_configs(quick) })
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let mut o = SceneOutput {
            cached: true,
            ..Default::default()
        };
        let (results, cached) = super::simulation::results(ctx)?;
        o.cached = cached;
        let corr = |r: &SimResult| {
            r.correlations.clone().ok_or_else(|| {
                Error::bad(
                    crate::error::Param::Correlations,
                    r.g,
                    crate::error::Range::Measured,
                )
            })
        };
        let (kind, n) = (results[0].modes, results[0].n);
        let n_max = ModeSet { kind, n }.n_max();
        let corrs = results
            .iter()
            .map(|r| corr(r).map(|c| (r.g, c)))
            .collect::<Result<Vec<_>>>()?;
        let pairs: Vec<(f64, &Correlations)> = corrs.iter().map(|(g, c)| (*g, c)).collect();
        let DynamicsFigures {
            decays,
            rates,
            rate_or_shape: verdicts,
        } = figures(&pairs, n_max, Some(&DECAY_G), &DECAY_N);
        o.save(
            ctx.out,
            "dynamics_decay.svg",
            &plot::LineChart::render_panels(&plot::decay_panels(&decays, n), 2)?,
        )?;
        o.save(
            ctx.out,
            "dynamics_rates.svg",
            &plot::LineChart::render_panels(&plot::rate_panels(&rates, n_max), 2)?,
        )?;
        o.save(
            ctx.out,
            "dynamics.json",
            &crate::output::to_json(&json!({ "rate_or_shape": verdicts, "rates": rates,
                "correlations": results.iter().map(|r| json!({"g": r.g, "correlations": r.correlations})).collect::<Vec<_>>() })),
        )?;
        o.numbers = json!({ "rate_or_shape": verdicts });
        o.text = text(&verdicts, &results[0], ctx.quick);
        Ok(o)
    }
}

/// "x ± e" in percent of a ratio's distance from 1, or "-".
fn pct(m: &Option<Mean>, minus_one: bool) -> String {
    m.map_or("-".into(), |m| {
        let v = if minus_one { m.mean - 1.0 } else { m.mean };
        format!("{:+.1} % ± {:.1} %", 100.0 * v, 100.0 * m.err)
    })
}

/// One range of |n| in words: the three rates against the first order's Γ_n (Γ_half also against
/// the screened closure's) and the non-exponentiality.
fn range_text(x: &RateShape) -> String {
    let ext = x.nonexp_extreme.map_or(String::new(), |(n, e, s)| {
        format!(", largest {e:+.3} ± {s:.3} at |n| = {n:.2}")
    });
    format!(
        "{:.1} ≤ |n| < {:.1}: Γ_half/Γ_n − 1 = {} (over the screened Γ_n: {}), 1/(τΓ_n) − 1 = {}, \
         Γ_initial/Γ_n − 1 = {}, nonexp = {}{}",
        x.n_lo,
        x.n_hi,
        pct(&x.half_over_sce, true),
        pct(&x.half_over_screened, true),
        pct(&x.inv_tau_over_sce, true),
        pct(&x.initial_over_sce, true),
        x.nonexp
            .map_or("-".into(), |m| format!("{:+.3} ± {:.3}", m.mean, m.err)),
        ext
    )
}

/// Which of rate and shape carries the error in a range: the rate when 1/(τΓ_n) is further
/// from 1 than three times |nonexp|.
fn verdict(x: &RateShape) -> &'static str {
    match (x.inv_tau_over_sce, x.nonexp) {
        (Some(t), Some(ne)) if (1.0 - t.mean).abs() > 3.0 * ne.mean.abs() => "the rate",
        (Some(_), Some(_)) => "rate and shape alike",
        _ => "undecided",
    }
}

/// The scene's paragraph: per g the bulk's and the outer modes' rates and shape, and which of
/// the two carries the SCE's error.
fn text(v: &[RateOrShape], r: &SimResult, quick: bool) -> String {
    let per_g: Vec<String> = v
        .iter()
        .map(|x| {
            format!(
                "g = {}: {} ({}); {} ({})",
                x.g,
                range_text(&x.bulk),
                verdict(&x.bulk),
                range_text(&x.outer),
                verdict(&x.outer)
            )
        })
        .collect();
    format!(
        "Time correlations C_n(t) = Re⟨ξ_n(s + t) conj ξ_n(s)⟩ of the simulation scene's runs \
         ({:?} N = {}, {} runs, {} steps of {:e}{}), measured by a multiple-tau correlator and \
         averaged over symmetry orbits, against the first-order SCE's e^{{−Γ_n t}}. Three rates \
         per mode: Γ_initial = |n|²/(2S_n) (the exact initial slope), Γ_half = ln 2/t½ and 1/τ \
         with τ = ∫C dt/S; nonexp = Γ_initial τ − 1 is 0 for a single exponential. Weighted means \
         over the distinct ray modes of the bulk (2 ≤ |n| < n_max/2) and of the outer modes \
         (errors: jackknife over runs); \"the rate\" where 1/(τΓ_n) is further from 1 than three \
         times |nonexp|. {}. At the outer modes part of nonexp is the step's: at g = 0.1, N = 12 \
         a third of the step (5e-6) lowers it from +0.16 to +0.11 at |n| = 12 while the bulk's \
         rates move by less than 2 % (docs/benchmarks.md).",
        r.modes,
        r.n,
        r.runs,
        r.steps,
        r.dt,
        if quick { ", --quick" } else { "" },
        per_g.join("; ")
    )
}
