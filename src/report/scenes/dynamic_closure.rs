//! Scene `dynamic-closure`: the three closures against the simulation scene's runs (read from
//! its cache, no extra simulation): S_pred/S_sim − 1 by band of |n| for the first order, the
//! screened and the dynamic closure (THEORY.md §11), and the ray modes' C_n(t)/S_n simulated
//! against the dynamic closure's, with its rates (1/τ, the half-decay rate, the
//! non-exponentiality) against the simulation's.

use super::simulation::simulation_configs;
use super::{pct_abs, Context, Scene, SceneOutput, SceneTable};
use crate::analysis::dynamic_closure::ClosureComparison;
use crate::error::Result;
use crate::lattice::Closure;
use crate::output::plot;
use crate::report::cache;
use serde_json::json;

/// The `dynamic-closure` scene.
pub struct DynamicClosure;

impl Scene for DynamicClosure {
    fn name(&self) -> &'static str {
        "dynamic-closure"
    }

    fn inputs(&self, quick: bool) -> serde_json::Value {
        json!({ "simulations": simulation_configs(quick) })
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let mut o = SceneOutput::default();
        let (results, cached) = super::simulation::results(ctx)?;
        o.cached = cached;
        let mut cs = Vec::new();
        for (cfg, r) in simulation_configs(ctx.quick).iter().zip(&results) {
            let (ck, _) = cache::simulation(ctx.out, cfg, ctx.obs)?;
            cs.push(ClosureComparison::of(&ck, r)?);
        }
        o.save(
            ctx.out,
            "dynamic_closure_bands.svg",
            &plot::LineChart::render_panels(&plot::closure_band_panels(&cs), 2)?,
        )?;
        let decay = plot::closure_decay_panels(&cs);
        if !decay.is_empty() {
            o.save(
                ctx.out,
                "dynamic_closure_decay.svg",
                &plot::LineChart::render_panels(&decay, 2)?,
            )?;
        }
        o.save(
            ctx.out,
            "dynamic_closure.json",
            &crate::output::to_json(&cs),
        )?;
        let per_g: Vec<_> = cs.iter().map(summary).collect();
        o.numbers = json!({ "per_g": per_g });
        let c0 = &cs[0];
        o.text = text(c0.modes, c0.n, c0.runs, ctx.quick);
        o.tables = vec![s_table(&cs), rate_table(&cs)];
        Ok(o)
    }
}

/// The numbers of one run: max and rms over the bands with |n| ≥ 2 for each closure, and the
/// rate misses.
fn summary(c: &ClosureComparison) -> serde_json::Value {
    let m = |cl| c.miss_over_bands(cl);
    let r = rates(c);
    json!({"g": c.g, "first": m(Closure::First), "screened": m(Closure::Screened),
        "dynamic": m(Closure::Dynamic), "inv_tau_max_rms": r.inv_tau, "half_max_rms": r.half,
        "nonexp_sim_mean": r.nonexp_sim, "nonexp_pred_mean": r.nonexp_pred, "ray_modes": r.modes,
        "dynamic_error": c.dynamic_error})
}

/// What the rates tables read: over the distinct ray modes with |n| ≥ 2 where the simulation
/// measured them, max and rms of |pred/sim − 1| of 1/τ and of the half-decay rate, and the
/// mean non-exponentiality of both.
struct RateMiss {
    inv_tau: Option<(f64, f64)>,
    half: Option<(f64, f64)>,
    nonexp_sim: Option<f64>,
    nonexp_pred: Option<f64>,
    modes: usize,
}

fn max_rms(v: &[f64]) -> Option<(f64, f64)> {
    if v.is_empty() {
        return None;
    }
    let max = v.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    Some((
        max,
        (v.iter().map(|x| x * x).sum::<f64>() / v.len() as f64).sqrt(),
    ))
}

fn rates(c: &ClosureComparison) -> RateMiss {
    let (mut tau, mut half, mut ns, mut np, mut seen) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for d in &c.decay {
        if d.abs_n < 2.0 - 1e-9 || seen.contains(&d.n) {
            continue;
        }
        seen.push(d.n);
        if let Some((x, _)) = d.inv_tau_sim {
            tau.push(d.inv_tau_pred / x - 1.0);
        }
        if let Some((x, _)) = d.half_sim {
            half.push(d.half_pred / x - 1.0);
        }
        if let Some((x, _)) = d.nonexp_sim {
            ns.push(x);
            np.push(d.nonexp_pred);
        }
    }
    let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
    RateMiss {
        inv_tau: max_rms(&tau),
        half: max_rms(&half),
        nonexp_sim: mean(&ns),
        nonexp_pred: mean(&np),
        modes: seen.len(),
    }
}

/// What the scene shows, in three sentences.
fn text(modes: crate::modes::ModeKind, n: usize, runs: usize, quick: bool) -> String {
    format!(
        "The first-order SCE, the screened closure and the dynamic closure (THEORY.md §11: the \
         screening and the noise with their time dependence) against the simulation scene's \
         runs ({modes:?} N = {n}, {runs} runs{}): S_pred/S_sim − 1 by band of |n| with errors \
         between runs. The second figure sets the simulated C_n(t)/S_n of the 0° ray beside \
         the dynamic closure's and the screened closure's e^(−Γt). The tables give per g the \
         miss over the bands with |n| ≥ 2 and over the ray modes' rates.",
        if quick { ", --quick" } else { "" },
    )
}

fn p1(x: Option<f64>) -> String {
    x.map_or("–".into(), |x| pct_abs(x, 1))
}

/// |S_pred/S_sim − 1| over the bands with |n| ≥ 2, per g and closure.
fn s_table(cs: &[ClosureComparison]) -> SceneTable {
    let mut t = SceneTable::new(
        "|S_pred/S_sim − 1| over the bands with |n| ≥ 2",
        [
            "g",
            "first: max (%)",
            "rms (%)",
            "screened: max (%)",
            "rms (%)",
            "dynamic: max (%)",
            "rms (%)",
        ],
    );
    for c in cs {
        let mut row = vec![c.g.to_string()];
        for cl in [Closure::First, Closure::Screened, Closure::Dynamic] {
            let m = c.miss_over_bands(cl);
            row.push(p1(m.map(|x| x.0)));
            row.push(p1(m.map(|x| x.1)));
        }
        t.push(row);
    }
    t
}

/// The dynamic closure's rates against the simulation's, per g.
fn rate_table(cs: &[ClosureComparison]) -> SceneTable {
    let mut t = SceneTable::new(
        "The dynamic closure's rates over the ray modes with |n| ≥ 2: |pred/sim − 1|, and the mean non-exponentiality",
        [
            "g",
            "ray modes",
            "1/τ: max (%)",
            "rms (%)",
            "ln 2/t½: max (%)",
            "rms (%)",
            "non-exp. sim",
            "non-exp. dynamic",
        ],
    );
    for c in cs {
        let r = rates(c);
        t.push([
            c.g.to_string(),
            r.modes.to_string(),
            p1(r.inv_tau.map(|x| x.0)),
            p1(r.inv_tau.map(|x| x.1)),
            p1(r.half.map(|x| x.0)),
            p1(r.half.map(|x| x.1)),
            r.nonexp_sim.map_or("–".into(), |x| format!("{x:+.3}")),
            r.nonexp_pred.map_or("–".into(), |x| format!("{x:+.3}")),
        ]);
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
