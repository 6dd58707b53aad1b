//! Scene `simulation`: the paper's figures "Numerical results for the structure factor" and
//! "Comparisons between the theoretical values of A(g) and B(g) and the fitted values", from
//! our simulations (cached), with the square-box SCE's own fits and the simulation against the
//! SCE of the same mode set.

use super::{fixed, pct, pct_abs, Context, Scene, SceneOutput, SceneTable};
use crate::analysis::sim_vs_sce::{ab_theory_curve, fit_curves, SimResult, SimVsSce};
use crate::error::Result;
use crate::langevin::sim::{Integrator, SimConfig};
use crate::output::{plot, to_json};
use crate::report::cache;
use serde_json::json;

/// The `simulation` scene.
pub struct Simulation;

/// The simulations of the `simulation` scene.
pub fn simulation_configs(quick: bool) -> Vec<SimConfig> {
    [1.0, 0.1, 0.01, 0.0]
        .into_iter()
        .map(|g| {
            // exp-lm: its OU part is exact and its noise split keeps the stationary variance
            // right where Euler's is not. Measured within ~1 % in every |n| band at N = 20 up to
            // dt·max Γ_n ≈ 0.7 (g = 0.1) and 0.5 (g = 0) (docs/benchmarks.md). At g = 1 the
            // default steps reach dt·max Γ_n = 1.36, where Euler's corner modes would be 2–3×
            // too high; there the linear part, which exp-lm treats exactly, dominates (its
            // accuracy at that ratio is not measured). Stable for all four g.
            // Quick: N = 8, 2 time units × 4 runs (~15 s). Default: N = 12, 2.25 × 8 (~3 min).
            let (n, dt, steps, runs) = if quick {
                (8, 4e-5, 50_000, 4)
            } else {
                (12, 1.5e-5, 150_000, 8)
            };
            SimConfig {
                g,
                n,
                modes: crate::modes::ModeKind::Square,
                dt,
                steps,
                burn_in: steps / 4,
                runs,
                seed: 1,
                integrator: Integrator::ExpLm,
                linear: false,
                first_run: 0,
                sce_start: true,
                // The dynamics scene reads C_n(t) from these runs: the correlator draws no
                // random numbers, so S_n is the same with it as without.
                corr_lags: Some(16),
                precision: crate::langevin::config::DEFAULT_PRECISION,
                noise: Default::default(),
            }
        })
        .collect()
}

impl Scene for Simulation {
    fn name(&self) -> &'static str {
        "simulation"
    }

    fn inputs(&self, quick: bool) -> serde_json::Value {
        json!({ "simulations": simulation_configs(quick) })
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let mut o = SceneOutput {
            cached: true,
            ..Default::default()
        };
        let (results, cached) = results(ctx)?;
        o.cached = cached;
        for r in &results {
            o.save(ctx.out, &format!("sim_g{}.json", r.config.g), &to_json(r))?;
        }
        let (kind, n) = (results[0].config.modes, results[0].config.n);
        let gs: Vec<f64> = results.iter().map(|r| r.config.g).collect();
        let sce = crate::analysis::lattice_report::ab_scan(&gs, kind, n, ctx.theory)?;
        let fits: Vec<_> = results.iter().map(fit_curves).collect();
        o.save(
            ctx.out,
            "sim_structure.svg",
            &plot::LineChart::render_panels(&plot::sim_structure_panels(&results, &fits), 2)?,
        )?;
        let theory = ab_theory_curve(&results, ctx.theory);
        o.save(
            ctx.out,
            "sim_ab.svg",
            &plot::LineChart::render_panels(
                &plot::sim_ab_panels(&results, Some(&sce), &theory),
                2,
            )?,
        )?;
        o.numbers = json!({ "simulations": numbers(&results) });
        o.text = text(ctx.quick);
        o.tables.push(table(&results));
        Ok(o)
    }
}

/// The scene's simulations, read against the SCE (from the cache when finished), and whether
/// they all came from the cache: what the `simulation` and `dynamics` scenes read.
///
/// # Errors
/// Simulation, cache or analysis errors.
pub fn results(ctx: &Context<'_>) -> Result<(Vec<SimResult>, bool)> {
    let mut all_cached = true;
    let mut out = Vec::new();
    for cfg in simulation_configs(ctx.quick) {
        let (ck, cached) = cache::simulation(ctx.out, &cfg, ctx.obs)?;
        all_cached &= cached;
        out.push(SimResult::with_theory(&ck, f64::NAN, ctx.theory)?);
    }
    Ok((out, all_cached))
}

/// Per simulation: stationarity, the comparison with the SCE and the fits per ray.
fn numbers(results: &[SimResult]) -> Vec<serde_json::Value> {
    results
        .iter()
        .map(|r| {
            let v = SimVsSce::of(r);
            json!({"g": r.config.g, "stationarity_z": r.stationarity_z,
                "mean_S_over_S_sce_minus_1": v.mean_rel_dev, "its_std_err": v.std_err,
                "fits": r.angles.iter().map(|a| json!({"degrees": a.degrees, "fit": a.fit})).collect::<Vec<_>>()})
        })
        .collect()
}

/// What the scene shows: the configuration, in two sentences.
fn text(quick: bool) -> String {
    let c = &simulation_configs(quick)[0];
    format!(
        "The paper's figures \"Numerical results for the structure factor\" and \"Comparisons \
         between the theoretical values of A(g) and B(g) and the fitted values\", from our \
         simulations ({:?} N = {}, integrator {}, dt = {:e}, {} runs × {} steps per g{}), with the \
         square-box SCE's own fits added. Errors are the scatter between runs: of S averaged over \
         each mode's symmetry orbit, and jackknife errors of the fits.",
        c.modes,
        c.n,
        c.integrator.name(),
        c.dt,
        c.runs,
        c.steps,
        if quick { ", --quick" } else { "" },
    )
}

/// Per g: the simulation against the SCE (the mean over every mode with |n| ≥ 2), the fitted B
/// per ray with its error, and the stationarity check.
fn table(results: &[SimResult]) -> SceneTable {
    let mut header = vec![
        "g".to_string(),
        "S/S_SCE − 1 (%)".to_string(),
        "± (%)".to_string(),
    ];
    if let Some(r) = results.first() {
        for a in &r.angles {
            header.push(format!("B, {}°", a.degrees));
            header.push("±".to_string());
        }
    }
    header.push("stationarity t".to_string());
    let mut t = SceneTable::new(
        "The simulation against the SCE of the same mode set, and eq:S_n fitted per ray",
        header,
    );
    for r in results {
        let v = SimVsSce::of(r);
        let mut row = vec![
            r.config.g.to_string(),
            pct(v.mean_rel_dev, 1),
            pct_abs(v.std_err, 1),
        ];
        for a in &r.angles {
            row.push(fixed(a.fit.map(|f| f.b), 3));
            row.push(fixed(a.fit.and_then(|f| f.b_err), 3));
        }
        row.push(fixed(r.stationarity_z, 2));
        t.push(row);
    }
    t
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_text_is_two_sentences_under_600_characters() {
        for quick in [false, true] {
            let s = super::text(quick);
            assert!(s.chars().count() <= 600, "{}", s.chars().count());
            assert_eq!(crate::report::markdown::sentences(&s), 2, "{s}");
        }
    }
}
