//! Scene `validity`: a small validity map — the simulation scene's runs (its N, square, read
//! from its cache) and small cells at N = 4 (and N = 8 in the full report) on both mode sets —
//! read by bands against the SCE, with the collapse onto the 0-D curves. The full map is the
//! `validity` command (docs/benchmarks.md).

use super::simulation::simulation_configs;
use super::{Context, Scene, SceneOutput};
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
            "retried": c.retried, "error": c.error})).collect::<Vec<_>>(), "versus_zero_d": vs });
        o.text = text(&res, vs);
        Ok(o)
    }
}

/// The paragraph: the excess per cell and where the bands fall against the 0-D curves.
fn text(r: &ValidityResult, vs: Option<crate::analysis::validity::VersusZeroD>) -> String {
    let cells: Vec<String> = r
        .cells
        .iter()
        .map(|c| match (c.excess_all, c.excess_all_err, &c.error) {
            (Some(e), Some(s), _) => format!(
                "{:?} N = {}, g = {}: {:+.1} % ± {:.1} %{}",
                c.modes,
                c.n,
                c.g,
                100.0 * e,
                100.0 * s,
                if c.retried { " (retried at dt/2)" } else { "" }
            ),
            (_, _, Some(err)) => format!("{:?} N = {}, g = {}: failed ({err})", c.modes, c.n, c.g),
            _ => format!("{:?} N = {}, g = {}: no bands", c.modes, c.n, c.g),
        })
        .collect();
    let against = vs.map_or("no band with |n| ≥ 3 to compare".to_string(), |v| {
        format!(
            "Of the {} bands with |n| ≥ 3, {} lie above the complex 0-D curve by more than the \
             95 % Student-t point of their errors (runs − 1 dof) and {} below it; on average the sheet's excess is {:+.1} points \
             above the complex curve ({:+.1} above the real one) and {:.1} times the complex \
             curve's value at the same φ: the sheet's error is {} a Gaussian closure's error on a \
             single mode would be",
            v.bands,
            v.above_complex,
            v.below_complex,
            100.0 * v.mean_minus_complex,
            100.0 * v.mean_minus_real,
            v.mean_ratio_complex,
            if v.above_complex > v.bands / 2 {
                "larger than"
            } else if v.below_complex > v.bands / 2 {
                "smaller than"
            } else {
                "comparable to"
            }
        )
    });
    format!(
        "Where the first-order SCE holds: S/S_SCE − 1 over the orbits with |n| ≥ 2 (errors between \
         runs) per cell: {}. The collapse sets every band of |n| at its mean nonlinear fraction \
         φ = 1 − g|n|⁴/Γ_n beside the exactly solvable 0-D analogue (THEORY.md §8: the same \
         Gaussian closure on one real or complex mode). {}.",
        cells.join("; "),
        against
    )
}
