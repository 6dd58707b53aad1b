//! Scene `validity`: a small validity map — the simulation scene's runs (its N, square, read
//! from its cache) and small cells at N = 4 (and N = 8 in the full report) on both mode sets —
//! read by bands against the SCE, with the collapse onto the 0-D curves. The full map is the
//! `validity` command (docs/benchmarks.md).

use super::simulation::simulation_configs;
use super::{pct, pct_abs, Context, Scene, SceneOutput, SceneTable};
use crate::analysis::validity::versus_zero_d;
use crate::error::Result;
use crate::modes::ModeKind;
use crate::output::{plot, to_json};
use crate::report::cache;
use crate::validity::{read_cell, zero_d_curves, Plan, ValidityParams, ValidityResult};
use serde_json::json;

/// The `validity` scene.
pub struct Validity;

/// The small cells beside the simulation scene's runs.
pub fn small_grid(quick: bool) -> ValidityParams {
    ValidityParams {
        gs: vec![0.0, 0.1, 1.0],
        ns: if quick { vec![4] } else { vec![4, 8] },
        modes: vec![ModeKind::Square, ModeKind::Disk],
        seconds_at_12: if quick { 4.0 } else { 16.0 },
        runs: 4,
        seed: 1,
        step: crate::validity::StepRule::Sweep,
    }
}

impl Scene for Validity {
    fn name(&self) -> &'static str {
        "validity"
    }

    fn inputs(&self, quick: bool) -> serde_json::Value {
        let p = small_grid(quick);
        json!({ "simulations": simulation_configs(quick), "grid": {"g": p.gs, "n": p.ns,
            "seconds_at_12": p.seconds_at_12, "runs": p.runs} })
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let mut o = SceneOutput {
            cached: true,
            ..Default::default()
        };
        let plan = Plan::new(&small_grid(ctx.quick))?;
        o.cached = plan
            .cells
            .iter()
            .all(|(c, _)| cache::remaining_steps(ctx.out, c) == 0);
        let mut res = plan.sweep(ctx.out, ctx.obs, &mut |_, _| {})?;
        for cfg in simulation_configs(ctx.quick) {
            let (ck, cached) = cache::simulation(ctx.out, &cfg, ctx.obs)?;
            o.cached &= cached;
            let sce = crate::lattice::sce_gamma(&cfg.model()?)?;
            res.cells.push(read_cell(&ck, &sce, false)?);
        }
        res.zero_d = zero_d_curves();
        o.save(ctx.out, "validity.json", &to_json(&res))?;
        o.save(
            ctx.out,
            "validity.csv",
            &crate::output::csv::validity_csv(&res),
        )?;
        o.save(
            ctx.out,
            "validity_excess.svg",
            &plot::excess_vs_g(&res).render()?,
        )?;
        o.save(
            ctx.out,
            "validity_collapse.svg",
            &plot::collapse(&res).render()?,
        )?;
        let vs = versus_zero_d(res.cells.iter().flat_map(|c| c.bands.iter()));
        o.numbers = json!({ "cells": res.cells.iter().map(|c| json!({"g": c.g, "n": c.n,
            "modes": c.modes, "excess_all": c.excess_all, "excess_all_err": c.excess_all_err,
            "excess_all_screened": c.excess_all_screened,
            "excess_all_screened_err": c.excess_all_screened_err,
            "excess_all_dynamic": c.excess_all_dynamic,
            "excess_all_dynamic_err": c.excess_all_dynamic_err,
            "retried": c.retried, "error": c.error})).collect::<Vec<_>>(), "versus_zero_d": vs });
        o.text = text();
        o.tables = vec![cells_table(&res), zero_d_table(vs)];
        Ok(o)
    }
}

/// What the scene shows, in three sentences.
fn text() -> String {
    "Where the first-order SCE holds: S/S_SCE − 1 over the modes with |n| ≥ 2 per cell (errors \
     between runs), beside the same against the screened and the dynamic closures. The collapse sets every band \
     of |n| at its mean nonlinear fraction φ = 1 − g|n|⁴/Γ_n beside the exactly solvable 0-D \
     analogue (THEORY.md §8: the same Gaussian closure on one real or complex mode). The full \
     map is the `validity` command (the guide, where the theory holds)."
        .into()
}

/// One row per cell: its excess against each closure with their errors.
fn cells_table(r: &ValidityResult) -> SceneTable {
    let noted = r.cells.iter().any(|c| c.error.is_some() || c.retried);
    let mut header = vec![
        "modes",
        "N",
        "g",
        "first order (%)",
        "±",
        "screened (%)",
        "±",
        "dynamic (%)",
        "±",
    ];
    if noted {
        header.push("note");
    }
    let mut t = SceneTable::new("S/S_pred − 1 over the modes with |n| ≥ 2, per cell", header);
    let p = |x: Option<f64>| x.map_or("–".into(), |x| pct(x, 1));
    let e = |x: Option<f64>| x.map_or("–".into(), |x| pct_abs(x, 1));
    for c in &r.cells {
        let note = match (&c.error, c.retried) {
            (Some(err), _) => format!("failed: {err}"),
            (None, true) => "retried at dt/2".into(),
            (None, false) => String::new(),
        };
        let mut row = vec![
            format!("{:?}", c.modes).to_lowercase(),
            c.n.to_string(),
            c.g.to_string(),
            p(c.excess_all),
            e(c.excess_all_err),
            p(c.excess_all_screened),
            e(c.excess_all_screened_err),
            p(c.excess_all_dynamic),
            e(c.excess_all_dynamic_err),
        ];
        if noted {
            row.push(note);
        }
        t.push(row);
    }
    t
}

/// The bands with |n| ≥ 3 against the 0-D curves, one row.
fn zero_d_table(v: Option<crate::analysis::validity::VersusZeroD>) -> SceneTable {
    let mut t = SceneTable::new(
        "The bands with |n| ≥ 3 against the 0-D curves (beyond the 95 % Student-t point of their errors)",
        [
            "bands",
            "above the complex curve",
            "below it",
            "mean − complex (points)",
            "mean − real (points)",
            "mean / complex",
            "the sheet's error is",
        ],
    );
    if let Some(v) = v {
        let verdict = if v.above_complex > v.bands / 2 {
            "larger than a single mode's"
        } else if v.below_complex > v.bands / 2 {
            "smaller than a single mode's"
        } else {
            "comparable to a single mode's"
        };
        t.push([
            v.bands.to_string(),
            v.above_complex.to_string(),
            v.below_complex.to_string(),
            pct(v.mean_minus_complex, 1),
            pct(v.mean_minus_real, 1),
            format!("{:.2}", v.mean_ratio_complex),
            verdict.to_string(),
        ]);
    }
    t
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_text_is_three_sentences_under_600_characters() {
        let s = super::text();
        assert!(s.chars().count() <= 600, "{}", s.chars().count());
        assert_eq!(crate::report::markdown::sentences(&s), 3, "{s}");
    }
}
