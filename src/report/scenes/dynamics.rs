//! Scene `dynamics`: the time correlations C_n(t) of the `simulation` scene's runs (read from
//! its cache, no extra simulation) against the first-order SCE's e^{−Γ_n t}, and whether the
//! SCE's error is in the rate or in the shape of the decay.

use super::simulation::simulation_configs;
use super::{fixed, pct, pct_abs, Context, Scene, SceneOutput, SceneTable};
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
                    r.config.g,
                    crate::error::Range::Measured,
                )
            })
        };
        let (kind, n) = (results[0].config.modes, results[0].config.n);
        let n_max = ModeSet { kind, n }.n_max();
        let corrs = results
            .iter()
            .map(|r| corr(r).map(|c| (r.config.g, c)))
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
                "correlations": results.iter().map(|r| json!({"g": r.config.g, "correlations": r.correlations})).collect::<Vec<_>>() })),
        )?;
        o.numbers = json!({ "rate_or_shape": verdicts });
        let r0 = &results[0];
        o.text = text(
            r0.config.modes,
            r0.config.n,
            r0.config.runs,
            r0.config.steps,
            r0.config.dt,
            ctx.quick,
        );
        o.tables = vec![rates_table(&verdicts), shape_table(&verdicts)];
        Ok(o)
    }
}

/// A weighted mean's ratio minus one and its error, in per cent ("–" when absent).
fn ratio(m: &Option<Mean>) -> [String; 2] {
    m.map_or(["–".into(), "–".into()], |m| {
        [pct(m.mean - 1.0, 1), pct_abs(m.err, 1)]
    })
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

/// "2.0 ≤ |n| < 8.5".
fn range(x: &RateShape) -> String {
    format!("{:.1} ≤ |n| < {:.1}", x.n_lo, x.n_hi)
}

/// The rates over the first-order Γ_n per g and range of |n|, with the verdict.
fn rates_table(v: &[RateOrShape]) -> SceneTable {
    let mut t = SceneTable::new(
        "Measured rates over the first-order Γ_n, minus 1 (weighted over the ray modes)",
        [
            "g",
            "modes",
            "Γ_half/Γ_n − 1 (%)",
            "±",
            "1/(τΓ_n) − 1 (%)",
            "±",
            "Γ_initial/Γ_n − 1 (%)",
            "±",
            "the SCE's error is in",
        ],
    );
    for x in v {
        for r in [&x.bulk, &x.outer] {
            let mut row = vec![x.g.to_string(), range(r)];
            row.extend(ratio(&r.half_over_sce));
            row.extend(ratio(&r.inv_tau_over_sce));
            row.extend(ratio(&r.initial_over_sce));
            row.push(verdict(r).to_string());
            t.push(row);
        }
    }
    t
}

/// The decay's shape (nonexp and its largest value) and Γ_half over the screened Γ_n.
fn shape_table(v: &[RateOrShape]) -> SceneTable {
    let mut t = SceneTable::new(
        "The decay's shape, and the rate over the screened closure's Γ_n",
        [
            "g",
            "modes",
            "nonexp",
            "±",
            "largest nonexp",
            "±",
            "at |n|",
            "Γ_half/Γ_screened − 1 (%)",
            "±",
        ],
    );
    for x in v {
        for r in [&x.bulk, &x.outer] {
            let mut row = vec![x.g.to_string(), range(r)];
            row.push(fixed(r.nonexp.map(|m| m.mean), 3));
            row.push(fixed(r.nonexp.map(|m| m.err), 3));
            row.push(fixed(r.nonexp_extreme.map(|e| e.1), 3));
            row.push(fixed(r.nonexp_extreme.map(|e| e.2), 3));
            row.push(fixed(r.nonexp_extreme.map(|e| e.0), 2));
            row.extend(ratio(&r.half_over_screened));
            t.push(row);
        }
    }
    t
}

/// What the scene shows, in three sentences (two paragraphs): the runs and the averaging, the
/// three rates and nonexp, and the step's share of the outer modes' nonexp.
fn text(
    modes: crate::modes::ModeKind,
    n: usize,
    runs: usize,
    steps: u64,
    dt: f64,
    quick: bool,
) -> String {
    format!(
        "Time correlations C_n(t) of the simulation scene's runs ({modes:?} N = {n}, {runs} runs × \
         {steps} steps of {dt:e}{}) against the first-order SCE's e^{{−Γ_n t}}, averaged over \
         symmetry orbits and weighted over the distinct ray modes of the bulk (2 ≤ |n| < n_max/2) \
         and of the outer modes, with jackknife errors over runs.\n\n\
         Γ_initial = |n|²/(2S_n) is the exact initial slope, Γ_half = ln 2/t½ and 1/τ has \
         τ = ∫C dt/S; nonexp = Γ_initial τ − 1 is 0 for one exponential, and the error is in \
         \"the rate\" where 1/(τΓ_n) is further from 1 than three times |nonexp|. In the outer \
         modes part of nonexp is the step's: at g = 0.1, N = 12 a third of the step lowers it from \
         +0.16 to +0.11 at |n| = 12, while the bulk's rates move by less than 2 % (the guide, dynamics).",
        if quick { ", --quick" } else { "" },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(mean: f64, err: f64) -> Option<Mean> {
        Some(Mean {
            mean,
            err,
            count: 10,
        })
    }

    fn shape(n_lo: f64, n_hi: f64, rate: f64, nonexp: f64) -> RateShape {
        RateShape {
            n_lo,
            n_hi,
            initial_over_sce: m(rate + 0.01, 0.001),
            half_over_sce: m(rate, 0.001),
            half_over_screened: m(rate + 0.15, 0.001),
            inv_tau_over_sce: m(rate - 0.002, 0.001),
            nonexp: m(nonexp, 0.001),
            nonexp_extreme: Some((13.9, 3.0 * nonexp, 0.002)),
        }
    }

    #[test]
    fn one_row_per_g_and_range_with_errors_in_their_own_columns() {
        let v = vec![RateOrShape {
            g: 0.1,
            bulk: shape(2.0, 8.5, 0.786, 0.016),
            outer: shape(8.5, 17.0, 0.79, 0.143),
        }];
        let r = rates_table(&v);
        assert_eq!(r.table.rows.len(), 2);
        assert_eq!(r.table.rows[0][2], "-21.4");
        assert_eq!(r.table.rows[0][3], "0.1");
        assert_eq!(r.table.rows[0][8], "the rate");
        // 1 − 0.788 = 0.212 < 3 × 0.143: both rate and shape in the outer modes.
        assert_eq!(r.table.rows[1][8], "rate and shape alike");
        let s = shape_table(&v);
        assert_eq!(s.table.rows[1][2], "0.143");
        assert_eq!(s.table.rows[1][6], "13.90");
        for t in [&r, &s] {
            assert!(t
                .table
                .rows
                .iter()
                .all(|row| row.len() == t.table.header.len()));
        }
    }

    #[test]
    fn the_text_is_three_sentences_in_paragraphs_under_600_characters() {
        let s = text(
            crate::modes::ModeKind::Square,
            12,
            8,
            150_000,
            1.5e-5,
            false,
        );
        for p in s.split("\n\n") {
            assert!(
                p.chars().count() <= 600,
                "{} characters: {p}",
                p.chars().count()
            );
        }
        assert_eq!(crate::report::markdown::sentences(&s), 3, "{s}");
    }
}
