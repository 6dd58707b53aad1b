//! Scene `thermal`: the thermal sheet (white noise, THEORY.md §10). Three figures: its regimes
//! (the first order's local ζ against |n| and g|n|, [`crate::analysis::thermal::ThermalRegimes`]);
//! the closures against the exact S_n of a small cached `sample` run (MALA of exp(−2E), N = 4,
//! [`crate::analysis::thermal::ClosureCheck`]); and the local exponent η(|n|) of both closures
//! at g = 0 on a moderate lattice (N = 128; N = 512 is examples/thermal_exponent.rs). It
//! computes only what it draws: the sample runs through the report's cache, the lattice solves
//! take seconds.

use super::{Context, Scene, SceneOutput};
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

/// The couplings of the closure check (the issue's).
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
        let misses: Vec<String> = checks
            .iter()
            .map(|c| {
                let p = |x: Option<(f64, f64)>| {
                    x.map_or("-".into(), |(v, e)| {
                        format!("{:+.2} % ± {:.2} %", 100.0 * v, 100.0 * e)
                    })
                };
                format!(
                    "g = {}: first order {}, screened {}",
                    c.g,
                    p(c.first_order_all),
                    p(c.screened_all)
                )
            })
            .collect();
        let c0 = &sample_configs(ctx.quick)[0];
        o.text = format!(
            "The thermal sheet (white noise, stationary law exp(−2E)). Regimes: the white first \
             order's local ζ on the square box (N = 64) against |n| and g|n| (midway, ζ = 3/4, \
             at g|n| = {:.3}). Closures against the exact S_n of `sample` (MALA, N = {}, {} runs \
             × {} steps per g{}; jackknife errors between runs, {} dof), S_closure/S_exact − 1 \
             over |n| ≥ 2: {}. Local exponent η = 4 + d ln S/d ln|n| along 0° at g = 0, N = {n}: \
             first order {:.3} at |n| ≈ 2 ({:.3} … {:.3} for 2 ≤ |n| ≤ N/4), screened (SCSA) \
             {:.3} ({:.3} … {:.3}); published η: SCSA continuum 0.821, Fourier Monte Carlo \
             0.795 ± 0.010, first order 1.",
            regimes.crossover_gn,
            c0.n,
            c0.runs,
            c0.steps,
            if ctx.quick { ", --quick" } else { "" },
            c0.runs - 1,
            misses.join("; "),
            f.0,
            f.1,
            f.2,
            s.0,
            s.1,
            s.2
        );
        Ok(o)
    }
}
