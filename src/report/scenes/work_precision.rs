//! Scene `work-precision`: run time against achieved error of the continuum shooting solvers
//! over their tolerance, the lattice solver over N, and the (A, B) Newton steps and Taylor
//! series. The timing of the solvers is this scene's measurement, so it happens here.

use super::{Context, Scene, SceneOutput, SceneTable};
use crate::analysis::Curve;
use crate::continuum::shooting::{shoot_log, shoot_q, ShootingParams};
use crate::continuum::{log_grid, ContinuumParams, ExactGamma};
use crate::error::Result;
use crate::output::plot::{self, WorkPrecision};
use crate::output::table::Table;
use crate::theory::Theory;
use serde_json::json;
use std::time::Instant;

/// The `work-precision` scene.
pub struct WorkPrecisionScene;

/// The coupling of every measurement.
const G: f64 = 0.1;
/// Shooting tolerances.
const TOLS: [f64; 6] = [1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14];
/// Lattice half-widths.
const NS: [usize; 4] = [8, 16, 32, 64];
/// Series orders.
const ORDERS: [usize; 5] = [4, 8, 16, 32, 64];

impl Scene for WorkPrecisionScene {
    fn name(&self) -> &'static str {
        "work-precision"
    }

    fn inputs(&self, _quick: bool) -> serde_json::Value {
        json!({"g": G, "tol": TOLS, "lattice_n": NS, "newton_steps": [1, 2, 3, 4],
            "series_orders": ORDERS})
    }

    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput> {
        let mut tab = Table::new(["solver", "parameter", "seconds", "error"]);
        let w = WorkPrecision {
            shooting: shooting(&mut tab)?,
            lattice: lattice(&mut tab)?,
            newton: newton(&mut tab, ctx.theory)?,
            series: series(&mut tab, ctx.theory)?,
        };
        let mut o = SceneOutput::default();
        o.save(
            ctx.out,
            "work_precision.svg",
            &plot::work_precision(&w).render()?,
        )?;
        o.save(ctx.out, "work_precision.csv", &tab.csv())?;
        o.numbers = json!({});
        o.text =
            "Run time against achieved error, timed in this run: the continuum shooting solvers as \
               the tolerance goes from 1e-4 to 1e-14, the lattice solver at N = 8 … 64 (its error is \
               the residual), and the (A, B) Newton steps and Taylor series. The simulator's (S_n \
               bias against dt, minutes of runs) is in the guide (simulating) and \
               examples/step_work_precision.rs."
                .into();
        o.tables.push(SceneTable {
            caption: "Seconds and error per solver and setting".into(),
            table: tab,
        });
        Ok(o)
    }
}

/// shoot-q (5 points on [0.3, 1]) and shoot-log (50 on [1e-6, 1]) at each tolerance: time and
/// largest |u/u_exact − 1|.
fn shooting(tab: &mut Table) -> Result<Vec<(String, Curve)>> {
    let p = ContinuumParams::new(G, 1.0)?;
    let ex = ExactGamma::new(G, 1.0);
    let mut out = Vec::new();
    for (mi, name) in ["shoot-q", "shoot-log"].iter().enumerate() {
        let qs = if mi == 0 {
            log_grid(0.3, 1.0, 5)
        } else {
            log_grid(1e-6, 1.0, 50)
        };
        let mut pts = Vec::new();
        for tol in TOLS {
            let prm = ShootingParams {
                tol,
                ..Default::default()
            };
            let s = if mi == 0 {
                shoot_q(p, &qs, prm)?
            } else {
                shoot_log(p, &qs, prm)?
            };
            let e =
                s.q.iter()
                    .zip(&s.u)
                    .map(|(&q, &u)| (u / ex.u(q) - 1.0).abs())
                    .fold(0.0, f64::max)
                    .max(1e-17);
            tab.push([
                name.to_string(),
                format!("tol {tol:e}"),
                format!("{:.3e}", s.seconds),
                format!("{e:.3e}"),
            ]);
            pts.push((s.seconds, e));
        }
        out.push((name.to_string(), pts));
    }
    Ok(out)
}

/// The lattice solver to 1e-12 at each N: time and, as "error", the residual.
fn lattice(tab: &mut Table) -> Result<Vec<(f64, f64)>> {
    let mut lat = Vec::new();
    for n in NS {
        let r = crate::analysis::lattice_report::run(
            &crate::model::Model::of(G, crate::modes::ModeKind::Square, n)?,
            Default::default(),
        )?;
        tab.push([
            "lattice".into(),
            format!("N = {n}"),
            format!("{:.3e}", r.seconds),
            format!("{:.3e}", r.residual),
        ]);
        lat.push((r.seconds, r.residual.max(1e-17)));
    }
    Ok(lat)
}

/// Newton after k = 1…4 steps from the tabulated predictor against the converged roots on 200
/// points over the branch: time per point and largest relative error of A or B.
fn newton(tab: &mut Table, theory: &Theory) -> Result<Vec<(f64, f64)>> {
    let branch = theory.branch();
    let (glo, ghi) = (branch.lower_fold().g, branch.upper_fold().g);
    let gs: Vec<f64> = (0..200)
        .map(|i| glo + (ghi - glo) * (i as f64 + 0.5) / 200.0)
        .collect();
    let exact: Vec<_> = gs.iter().map(|&g| branch.solve(g)).collect::<Result<_>>()?;
    let mut newton = Vec::new();
    for k in 1..=4 {
        let t = Instant::now();
        let mut e: f64 = 0.0;
        for (g, x) in gs.iter().zip(&exact) {
            if let Some(p) = branch.newton_steps(*g, k) {
                e = e
                    .max(((p.a - x.a) / x.a).abs())
                    .max(((p.b - x.b) / x.b).abs());
            }
        }
        let secs = t.elapsed().as_secs_f64() / gs.len() as f64;
        tab.push([
            "ab newton".into(),
            format!("{k} steps"),
            format!("{secs:.3e}"),
            format!("{e:.3e}"),
        ]);
        newton.push((secs, e.max(1e-17)));
    }
    Ok(newton)
}

/// The Taylor series at each order on 61 points of |g| ≤ 0.3 against the roots: time of the
/// coefficients and the evaluations, largest relative error of A or B.
fn series(tab: &mut Table, theory: &Theory) -> Result<Vec<(f64, f64)>> {
    let branch = theory.branch();
    let p0 = theory.root0();
    let mut ser = Vec::new();
    let sg: Vec<f64> = (0..=60).map(|i| -0.3 + 0.01 * i as f64).collect();
    let sx: Vec<_> = sg.iter().map(|&g| branch.solve(g)).collect::<Result<_>>()?;
    for order in ORDERS {
        // Timed: the coefficients and the 61 evaluations, not the reference roots.
        let t = Instant::now();
        let s = crate::ab::AbSeries::compute(crate::ab::SeriesParams { order }, p0.a, p0.b)?;
        let vals: Vec<(f64, f64)> = sg.iter().map(|&g| s.eval(g)).collect();
        let secs = t.elapsed().as_secs_f64();
        let mut e: f64 = 0.0;
        for ((a, b), x) in vals.iter().zip(&sx) {
            e = e.max(((a - x.a) / x.a).abs()).max(((b - x.b) / x.b).abs());
        }
        tab.push([
            "ab series".into(),
            format!("order {order}"),
            format!("{secs:.3e}"),
            format!("{e:.3e}"),
        ]);
        ser.push((secs, e.max(1e-17)));
    }
    Ok(ser)
}
