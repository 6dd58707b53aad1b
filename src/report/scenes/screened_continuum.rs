//! Scene `screened-continuum`: the response-screened SCE in the continuum (docs/theory.md, "The
//! screened continuum") beside the first order's exact solution, for conserved noise at three
//! couplings and white noise (the SCSA), with how far the screening moves Γ and the white
//! exponent against the published SCSA value; and the two-point approximations of both closures
//! against g with their folds and errors.

use super::{fixed, pct, pct_abs, Context, Scene, SceneOutput, SceneTable};
use crate::continuum::screened_table::ScreenedComparison;
use crate::continuum::screened_two_point::ScreenedAbTable;
use crate::continuum::ContinuumParams;
use crate::error::Result;
use crate::model::Noise;
use crate::output::{csv, plot};
use serde_json::json;

/// The `screened-continuum` scene.
pub struct ScreenedContinuum;

/// (noise, g) of each curve.
const CASES: [(Noise, f64); 4] = [
    (Noise::Conserved, 0.0),
    (Noise::Conserved, 0.1),
    (Noise::Conserved, 1.0),
    (Noise::White, 0.1),
];
/// The couplings of the two-point constants against g (the quick report: three of them).
const AB_GS: [f64; 9] = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8];
const AB_GS_QUICK: [f64; 3] = [0.0, 0.4, 0.8];
/// The grid's lower end, q/Λ, and its points.
const Q_MIN: f64 = 1e-6;
const POINTS: usize = 121;

/// η of the SCSA for d_c out-of-plane components (Le Doussal & Radzihovsky 1992).
fn eta_scsa(dc: f64) -> f64 {
    4.0 / (dc + (16.0 - 2.0 * dc + dc * dc).sqrt())
}

impl Scene for ScreenedContinuum {
    fn name(&self) -> &'static str {
        "screened-continuum"
    }

    fn inputs(&self, quick: bool) -> serde_json::Value {
        let cases: Vec<_> = CASES
            .iter()
            .map(|(n, g)| json!({"noise": n, "g": g}))
            .collect();
        let ab_gs: &[f64] = if quick { &AB_GS_QUICK } else { &AB_GS };
        json!({"cases": cases, "q_min": Q_MIN, "points": POINTS, "components": 1,
               "two_point_gs": ab_gs})
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let mut cs = Vec::new();
        for &(noise, g) in &CASES {
            cs.push(ScreenedComparison::compute(
                ContinuumParams::new(g, 1.0)?,
                noise,
                1.0,
                Q_MIN,
                POINTS,
            )?);
        }
        let ab_gs: &[f64] = if ctx.quick { &AB_GS_QUICK } else { &AB_GS };
        let ab = ScreenedAbTable::compute(ab_gs, 1.0, ctx.theory.branch())?;
        let mut o = SceneOutput::default();
        o.save(
            ctx.out,
            "screened_ab.svg",
            &plot::LineChart::render_panels(&plot::screened_ab_panels(&ab), 3)?,
        )?;
        o.save(ctx.out, "screened_ab.csv", &csv::screened_ab_csv(&ab))?;
        o.save(
            ctx.out,
            "screened_continuum.svg",
            &plot::LineChart::render_panels(&plot::screened_continuum_panels(&cs), 2)?,
        )?;
        for c in &cs {
            let noise = c.noise.name();
            o.save(
                ctx.out,
                &format!("screened_continuum_{noise}_g{}.csv", c.g),
                &csv::screened_continuum_csv(c),
            )?;
        }
        o.text = "The screened continuum Γ(q) against the first order's exact solution on q/Λ \
                  from 1e-6 to 1. With conserved noise the screening lowers Γ, most at small q, \
                  where Γ/q⁴ grows like [ln(1/q)]^{2/5} instead of [ln(1/q)]^{1/2}; with white \
                  noise it sets the SCSA exponent 4 − η."
            .into();
        let at = |c: &ScreenedComparison, q: f64| -> f64 {
            c.points
                .iter()
                .min_by(|a, b| {
                    (a.q.ln() - q.ln())
                        .abs()
                        .total_cmp(&(b.q.ln() - q.ln()).abs())
                })
                .map_or(f64::NAN, |p| p.screened / p.exact - 1.0)
        };
        let mut t = SceneTable::new(
            "Γ_screened/Γ_first − 1 (%) and the local exponent at q/Λ = 1e-6",
            [
                "noise",
                "g",
                "q = 1",
                "q = 1/8",
                "q = 1e-6",
                "d ln Γ/d ln q at 1e-6",
                "SCSA 4 − η",
                "sweeps",
            ],
        );
        let mut nums = Vec::new();
        for c in &cs {
            let white = c.noise == Noise::White;
            let scsa = white.then(|| 4.0 - eta_scsa(c.components));
            t.push([
                c.noise.name().to_string(),
                c.g.to_string(),
                pct(at(c, 1.0), 1),
                pct(at(c, 0.125), 1),
                pct(at(c, Q_MIN), 1),
                format!("{:.4}", c.exponent_at_q_min),
                fixed(scsa, 4),
                c.sweeps.to_string(),
            ]);
            nums.push(json!({
                "noise": c.noise, "g": c.g, "components": c.components,
                "gamma_at_cutoff": c.gamma_at_cutoff,
                "exact_gamma_at_cutoff": c.exact_gamma_at_cutoff,
                "exponent_at_q_min": c.exponent_at_q_min, "scsa_exponent": scsa,
                "max_rel_diff": c.max_rel_diff, "sweeps": c.sweeps, "residual": c.residual,
            }));
        }
        o.tables.push(t);
        let mut t2 = SceneTable::new(
            "The two-point approximations: screened q⁴√C(A − ln q)^{2/5}(1 + Bq) by collocation \
             at q/Λ = 1, 1/2, 1/8, and the paper's; largest error over q/Λ ∈ [1e-6, 1] against \
             each one's own continuum",
            [
                "g",
                "C",
                "A",
                "B",
                "error (screened)",
                "A (first)",
                "B (first)",
                "error (first)",
            ],
        );
        for r in &ab.points {
            t2.push([
                r.g.to_string(),
                format!("{:.4}", r.c),
                format!("{:.4}", r.a),
                format!("{:.4}", r.b),
                format!("{} %", pct_abs(r.max_rel_err, 2)),
                fixed(r.a_first, 4),
                fixed(r.b_first, 4),
                r.max_rel_err_first
                    .map_or("–".into(), |e| format!("{} %", pct_abs(e, 2))),
            ]);
        }
        t2.push([
            format!("fold {:.4}", ab.fold.g),
            format!("{:.4}", ab.fold.c),
            format!("{:.4}", ab.fold.a),
            format!("{:.4}", ab.fold.b),
            "–".into(),
            "–".into(),
            "–".into(),
            "–".into(),
        ]);
        o.tables.push(t2);
        o.numbers = json!({ "cases": nums, "two_point": ab.points, "fold": ab.fold });
        Ok(o)
    }
}
