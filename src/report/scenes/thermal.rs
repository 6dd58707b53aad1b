//! Scene `thermal`: the thermal sheet (white noise, THEORY.md §10). Three figures: its regimes
//! (the first order's local ζ against |n| and g|n|, [`crate::analysis::thermal::ThermalRegimes`]);
//! the closures against the exact S_n of a small cached `sample` run (MALA of exp(−2E), N = 4,
//! [`crate::analysis::thermal::ClosureCheck`]); and the local exponent η(|n|) of both closures
//! at g = 0 on a moderate lattice (N = 128; N = 512 is examples/thermal_exponent.rs). It
//! computes only what it draws: the sample runs through the report's cache, the lattice solves
//! take seconds.

use super::{pct, pct_abs, Context, Scene, SceneOutput, SceneTable};
use crate::analysis::thermal::{ClosureCheck, ThermalExponent, ThermalRegimes};
use crate::error::Result;
use crate::langevin::sim::{Integrator, SimConfig};
use crate::lattice::{sce_gamma_with, Closure};
use crate::model::{Model, Noise};
use crate::modes::{ModeKind, ModeSet};
use crate::output::{plot, to_json};
use crate::report::cache;
use serde_json::json;

/// The `thermal` scene.
pub struct Thermal;

/// The couplings of the closure check (g = 0.01, 0.1, 1: weak, crossover and strong).
const GS: [f64; 3] = [0.01, 0.1, 1.0];

/// The sample runs: MALA with the exponential proposal at N = 4 (square), ε from
/// examples/thermal_exact.rs (acceptance 0.2–0.7), 4 runs for jackknife errors with 3 dof.
pub fn sample_configs(quick: bool) -> Vec<SimConfig> {
    GS.iter()
        .map(|&g| {
            let steps = if quick { 40_000 } else { 200_000 };
            SimConfig {
                g,
                n: 4,
                modes: ModeKind::Square,
                dt: if g >= 1.0 { 1.0 } else { 0.25 },
                steps,
                burn_in: steps / 10,
                runs: 4,
                seed: 20,
                integrator: Integrator::MalaExp,
                linear: false,
                first_run: 0,
                sce_start: true,
                corr_lags: None,
                precision: crate::langevin::Precision::F64,
                noise: Noise::White,
            }
        })
        .collect()
}

/// The exponent's lattice: N = 128 (64 with --quick), g = 0, both closures.
fn exponent_n(quick: bool) -> usize {
    if quick {
        64
    } else {
        128
    }
}

impl Scene for Thermal {
    fn name(&self) -> &'static str {
        "thermal"
    }

    fn inputs(&self, quick: bool) -> serde_json::Value {
        json!({ "samples": sample_configs(quick), "exponent_n": exponent_n(quick) })
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let mut o = SceneOutput {
            cached: true,
            ..Default::default()
        };
        // The regimes: the white first order on the square box, N = 64, across the crossover.
        let regimes = ThermalRegimes::compute(&[0.001, 0.01, 0.1, 1.0], 64, ModeKind::Square)?;
        o.save(
            ctx.out,
            "thermal_regimes.svg",
            &plot::LineChart::render_panels(&plot::thermal_regimes(&regimes), 2)?,
        )?;
        // The closures against the exact law.
        let mut checks = Vec::new();
        for cfg in sample_configs(ctx.quick) {
            let (ck, cached) = cache::simulation(ctx.out, &cfg, ctx.obs)?;
            o.cached &= cached;
            let ms = ModeSet::new(cfg.modes, cfg.n)?;
            let model = Model::with_noise(cfg.g, ms.clone(), Noise::White)?;
            let first = sce_gamma_with(&model, Closure::First)?;
            let screened = sce_gamma_with(&model, Closure::Screened)?;
            let u = crate::langevin::stats::units(&ck)?;
            checks.push(ClosureCheck::new(&u, &ms, cfg.g, &first, Some(&screened)));
        }
        o.save(
            ctx.out,
            "thermal_closures.svg",
            &plot::thermal_closures(&checks).render()?,
        )?;
        o.save(ctx.out, "thermal_closures.json", &to_json(&checks))?;
        // The exponent.
        let n = exponent_n(ctx.quick);
        let mut ex = ThermalExponent::new(ModeKind::Square, 0.0);
        for closure in [Closure::First, Closure::Screened] {
            ex.add(0.0, n, closure)?;
        }
        o.save(
            ctx.out,
            "thermal_exponent.svg",
            &plot::thermal_exponent(&ex).render()?,
        )?;
        // η near |n| = 2 and its range over 2 ≤ |n| ≤ N/4 per closure (below |n| = 2 the slope
        // is between |n| = 1 and 2, the lattice's coarsest step).
        let eta = |k: usize| {
            let c = &ex.curves[k].eta;
            let small = c
                .iter()
                .min_by(|a, b| (a.0 - 2.0).abs().total_cmp(&(b.0 - 2.0).abs()))
                .map_or(f64::NAN, |p| p.1);
            let inner: Vec<f64> = c
                .iter()
                .filter(|p| p.0 >= 2.0 && p.0 <= n as f64 / 4.0)
                .map(|p| p.1)
                .collect();
            (
                small,
                inner.iter().copied().fold(f64::INFINITY, f64::min),
                inner.iter().copied().fold(f64::NEG_INFINITY, f64::max),
            )
        };
        let (f, s) = (eta(0), eta(1));
        let all: Vec<serde_json::Value> = checks
            .iter()
            .map(|c| {
                json!({"g": c.g, "n": c.n, "dof": c.dof,
                    "first_order_all": c.first_order_all, "screened_all": c.screened_all})
            })
            .collect();
        o.numbers = json!({
            "crossover_gn": regimes.crossover_gn,
            "closures": all,
            "exponent": {"n": n, "g": 0.0, "first_eta_at_2": f.0, "screened_eta_at_2": s.0,
                "first_eta_range_inner": [f.1, f.2], "screened_eta_range_inner": [s.1, s.2]},
        });
        o.text = text(regimes.crossover_gn, n, ctx.quick);
        o.tables = vec![closures_table(&checks), exponent_table(f, s)];
        Ok(o)
    }
}

/// What the scene shows, in two sentences: the regimes, the closures against the exact law and
/// the exponent's lattice.
fn text(crossover_gn: f64, n: usize, quick: bool) -> String {
    let c0 = &sample_configs(quick)[0];
    format!(
        "The thermal sheet (white noise, stationary law exp(−2E)): the white first order's local ζ \
         on the square box (N = 64) against |n| and g|n|, midway (ζ = 3/4) at g|n| = \
         {crossover_gn:.3}. Both closures against the exact S_n of `sample` (MALA, N = {}, {} runs \
         × {} steps per g{}; jackknife errors between runs, {} dof), and the local exponent \
         η = 4 + d ln S/d ln|n| along 0° at g = 0, N = {n}.",
        c0.n,
        c0.runs,
        c0.steps,
        if quick { ", --quick" } else { "" },
        c0.runs - 1,
    )
}

/// Per g: each closure's miss of the exact S over |n| ≥ 2, with its error.
fn closures_table(checks: &[ClosureCheck]) -> SceneTable {
    let mut t = SceneTable::new(
        "S_closure/S_exact − 1 over |n| ≥ 2",
        ["g", "N", "first order (%)", "±", "screened, SCSA (%)", "±"],
    );
    let two = |x: Option<(f64, f64)>| {
        x.map_or(["–".to_string(), "–".to_string()], |(v, e)| {
            [pct(v, 2), pct_abs(e, 2)]
        })
    };
    for c in checks {
        let mut row = vec![c.g.to_string(), c.n.to_string()];
        row.extend(two(c.first_order_all));
        row.extend(two(c.screened_all));
        t.push(row);
    }
    t
}

/// Each closure's η near |n| = 2 and its range over 2 ≤ |n| ≤ N/4, with the published values.
fn exponent_table(first: (f64, f64, f64), screened: (f64, f64, f64)) -> SceneTable {
    let mut t = SceneTable::new(
        "The local exponent η",
        [
            "closure",
            "η at |n| ≈ 2",
            "lowest, 2 ≤ |n| ≤ N/4",
            "highest",
            "published",
        ],
    );
    for (name, (at2, lo, hi), published) in [
        ("first order", first, "1"),
        (
            "screened (SCSA)",
            screened,
            "SCSA continuum 0.821; Fourier Monte Carlo 0.795 ± 0.010",
        ),
    ] {
        t.push([
            name.to_string(),
            format!("{at2:.3}"),
            format!("{lo:.3}"),
            format!("{hi:.3}"),
            published.to_string(),
        ]);
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_text_is_two_sentences_under_600_characters() {
        for quick in [false, true] {
            let s = text(1.286, exponent_n(quick), quick);
            assert!(s.chars().count() <= 600, "{}", s.chars().count());
            assert_eq!(crate::report::markdown::sentences(&s), 2, "{s}");
        }
    }

    #[test]
    fn the_exponent_table_has_a_row_per_closure_with_three_decimals() {
        let t = exponent_table((0.988, 0.987, 1.070), (0.818, 0.817, 0.866));
        assert_eq!(t.table.rows.len(), 2);
        assert_eq!(t.table.rows[1][1..4], ["0.818", "0.817", "0.866"]);
    }
}
