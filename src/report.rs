//! The report: every figure of the paper and ours, each a *scene* that computes only what it
//! needs, written into one directory with the tables behind it, `summary.json` and `report.md`.
//! Simulations, the only expensive inputs, are cached under `DIR/cache/` by a key made of their
//! whole configuration and the crate version, so re-rendering never reruns them. A scene that
//! fails is reported and the others are still written.

use crate::ab::{AbFigure, AbTable, Branch};
use crate::error::{Error, Result};
use crate::output::{plot, table, table::Table, write_file};
use serde::Serialize;
use serde_json::json;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The `ab` table as CSV columns g, A, B, A_series, B_series, A_alone, every double round-trip
/// exact.
pub fn ab_csv(t: &AbTable) -> String {
    use crate::output::table::exact;
    let mut tab = Table::new(["g", "A", "B", "A_series", "B_series", "A_alone"]);
    for r in &t.points {
        tab.push([r.g, r.a, r.b, r.a_series, r.b_series, r.a_alone].map(exact));
    }
    tab.csv()
}

/// The continuum comparison as CSV: q and Γ from every route (empty where a route does not
/// apply), round-trip exact.
pub fn continuum_csv(c: &crate::continuum::Comparison) -> String {
    use crate::output::table::exact;
    let o = |x: Option<f64>| x.map(exact).unwrap_or_default();
    let mut tab = Table::new([
        "q",
        "exact",
        "shoot_q",
        "shoot_log",
        "two_point",
        "two_point_series",
        "small_q",
    ]);
    for r in &c.points {
        tab.push([
            exact(r.q),
            exact(r.exact),
            o(r.shoot_q),
            o(r.shoot_log),
            o(r.two_point),
            exact(r.two_point_series),
            exact(r.small_q),
        ]);
    }
    tab.csv()
}

/// The comparisons behind the continuum error figure: exact, shoot-log and every approximation
/// on a 200-point log grid from `q_min` to 1 (Λ = 1), for each g.
///
/// # Errors
/// Invalid g or q_min; solver errors.
pub fn continuum_errors(gs: &[f64], q_min: f64) -> Result<Vec<crate::continuum::Comparison>> {
    use crate::continuum::{shooting::ShootingParams, Comparison, ContinuumParams, Methods};
    let branch = Branch::new()?;
    let methods = Methods {
        shoot_q: false,
        shoot_log: true,
    };
    gs.iter()
        .map(|&g| {
            let p = ContinuumParams::new(g, 1.0)?;
            Comparison::compute(
                p,
                q_min,
                200,
                methods,
                ShootingParams::default(),
                4,
                &branch,
            )
        })
        .collect()
}

/// Every mode of a lattice solution as CSV: nx, ny, |n|, Γ, the continuum's Γ, S.
pub fn lattice_csv(r: &crate::lattice::LatticeReport) -> String {
    use crate::output::table::exact;
    let ex = crate::continuum::ExactGamma::new(r.g, 1.0);
    let n = r.n as i64;
    let mut tab = Table::new(["nx", "ny", "n", "gamma", "gamma_continuum", "S"]);
    for nx in -n..=n {
        for ny in -n..=n {
            let gm = r.gamma[(nx + n) as usize][(ny + n) as usize];
            if gm <= 0.0 {
                continue;
            }
            let m = ((nx * nx + ny * ny) as f64).sqrt();
            let gc = r.n_max.powi(4) * ex.gamma(m / r.n_max);
            tab.push([
                nx.to_string(),
                ny.to_string(),
                exact(m),
                exact(gm),
                exact(gc),
                exact(m * m / (2.0 * gm)),
            ]);
        }
    }
    tab.csv()
}

/// The g grid from `from` to `to` in steps of `step`, each point computed as from + i·step (no
/// accumulated rounding); `to` is included when it lies on the grid to within 1e-9 steps.
pub fn grid(from: f64, to: f64, step: f64) -> Vec<f64> {
    let n = ((to - from) / step + 1e-9).floor() as usize;
    (0..=n).map(|i| from + i as f64 * step).collect()
}

/// The scenes, in report order.
pub const SCENES: [&str; 8] = [
    "ab",
    "structure-theory",
    "ode",
    "continuum-error",
    "lattice",
    "lattice-ab",
    "simulation",
    "work-precision",
];

/// What to render.
#[derive(Debug, Clone, PartialEq)]
pub struct ReportOptions {
    /// Output directory.
    pub out: PathBuf,
    /// Scenes to render (all when `None`).
    pub only: Option<Vec<String>>,
    /// Small simulations (≤ 2 minutes in all).
    pub quick: bool,
}

impl ReportOptions {
    /// Check the scene names.
    ///
    /// # Errors
    /// [`Error::Invalid`] naming `only` and listing the valid scenes.
    pub fn validate(&self) -> Result<()> {
        if let Some(list) = &self.only {
            for name in list {
                if !SCENES.contains(&name.as_str()) {
                    return Err(Error::bad(
                        crate::error::Param::Only,
                        name,
                        crate::error::Range::OneOf(&SCENES),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// One scene's outcome.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SceneOutcome {
    /// Scene name.
    pub name: String,
    /// Files written (relative to the output directory).
    pub files: Vec<String>,
    /// Wall time, seconds.
    pub seconds: f64,
    /// Whether its simulations came from the cache.
    pub cached: bool,
    /// The error, if the scene failed.
    pub error: Option<String>,
    /// The numbers that matter.
    pub numbers: serde_json::Value,
    /// Markdown paragraph for report.md.
    #[serde(skip)]
    pub text: String,
}

/// What the report wrote.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReportSummary {
    /// Output directory.
    pub out: String,
    /// Quick mode.
    pub quick: bool,
    /// Every scene run.
    pub scenes: Vec<SceneOutcome>,
}

struct Scene {
    files: Vec<String>,
    numbers: serde_json::Value,
    text: String,
    cached: bool,
}

fn save(out: &Path, name: &str, body: &str, files: &mut Vec<String>) -> Result<()> {
    write_file(&out.join(name), body)?;
    files.push(name.to_string());
    Ok(())
}

fn scene_ab(out: &Path) -> Result<Scene> {
    let branch = Branch::new()?;
    let table = AbTable::compute(&branch, &grid(0.0, 0.91, 0.01), 4)?;
    let fig = AbFigure::compute(&branch, 400, 4, 60)?;
    let mut files = Vec::new();
    save(out, "ab_table.csv", &ab_csv(&table), &mut files)?;
    save(out, "ab.svg", &plot::ab_figure(&fig).render()?, &mut files)?;
    let (up, lo, p0) = (branch.upper_fold(), branch.lower_fold(), branch.solve(0.0)?);
    let text = format!(
        "The physical branch of `eq:A,B 1`, `eq:A,B 2`, continued from g = 0 (A = {:.4}, B = {:.4}), \
         ends at a fold at g = {:.10} (the paper's \"roughly 0.912\") and at another at \
         g = {:.10}. The Taylor series' radius of convergence is {:.6}, the lower fold's |g|: the \
         order-4 series stays within 1 % of the roots up to g = 0.373.",
        p0.a, p0.b, up.g, lo.g, fig.radius.unwrap_or(f64::NAN)
    );
    Ok(Scene {
        files,
        numbers: json!({"g_fold": up.g, "A_fold": up.a, "B_fold": up.b, "g_end_negative": lo.g,
            "A0": p0.a, "B0": p0.b, "series_radius": fig.radius}),
        text,
        cached: false,
    })
}

fn scene_structure_theory(out: &Path) -> Result<Scene> {
    let branch = Branch::new()?;
    let nm: f64 = 100.0;
    let mut series = Vec::new();
    let mut tab = Table::new(["g", "n", "S"]);
    let styles = [
        plot::Style::Solid,
        plot::Style::Dashed,
        plot::Style::Solid,
        plot::Style::Dashed,
    ];
    for (k, g) in [0.0, 0.01, 0.1, 0.5].into_iter().enumerate() {
        let p = branch.solve(g)?;
        let pts: Vec<(f64, f64)> = (0..=200)
            .map(|i| {
                let n = (nm.ln() * i as f64 / 200.0).exp();
                (n, crate::lattice::compare::s_form(p.a, p.b, n, nm))
            })
            .collect();
        for &(n, s) in pts.iter().step_by(10) {
            tab.push([g.to_string(), table::exact(n), table::exact(s)]);
        }
        series.push(plot::Series {
            label: format!("eq:S_n, g = {g}"),
            points: pts,
            style: styles[k],
            color: 1 + k,
        });
    }
    series.push(plot::Series {
        label: "∝ n⁻²".into(),
        points: vec![(1.0, 0.3), (nm, 0.3 / (nm * nm))],
        style: plot::Style::Dotted,
        color: 0,
    });
    let chart = plot::LineChart {
        title: "The first-order structure factor (eq:S_n), n_max = 100".into(),
        x_label: "n".into(),
        y_label: "S_n".into(),
        x_range: (1.0, nm),
        y_range: (1e-5, 1.0),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: plot::LegendPos::UpperRight,
        x_log: true,
        y_log: true,
    };
    let mut files = Vec::new();
    save(out, "sn_theory.svg", &chart.render()?, &mut files)?;
    save(out, "sn_theory.csv", &tab.csv(), &mut files)?;
    Ok(Scene {
        files,
        numbers: json!({}),
        text: "The paper's Fig. \"The first order approximation for the structure factor\": \
               `eq:S_n` with (A, B) from the roots for g = 0 … 0.5 against an n⁻² guide; the \
               logarithmic correction bends it at small n, the factor 1 + B n/n_max at large n."
            .into(),
        cached: false,
    })
}

fn scene_ode(out: &Path) -> Result<Scene> {
    let gs = [0.0, 0.1, 0.5, 1.0];
    let fig = crate::continuum::OdeFigure::compute(&gs, 200, 4)?;
    let mut files = Vec::new();
    save(
        out,
        "ode.svg",
        &plot::ode_figure(&fig).render()?,
        &mut files,
    )?;
    save(out, "ode.json", &crate::output::to_json(&fig), &mut files)?;
    let errs: Vec<serde_json::Value> = fig
        .curves
        .iter()
        .map(|c| {
            let e = c
                .theory
                .iter()
                .zip(&c.exact)
                .filter(|(_, e)| **e > 0.0)
                .map(|(t, e)| (t / e - 1.0).abs())
                .fold(0.0, f64::max);
            json!({"g": c.g, "max_rel_err_theory_vs_exact": e})
        })
        .collect();
    Ok(Scene {
        files,
        text: format!(
            "The paper's Fig. \"Comparison between numerical solutions of (ODE) and the theory\": \
             the downward shooting (lines) against `eq:ODE sol` with the order-4 series (markers). \
             Largest relative error of the theory against the exact solution on q ∈ [0.005, 1]: {}.",
            errs.iter()
                .map(|e| format!("{:.1} % at g = {}", 100.0 * e["max_rel_err_theory_vs_exact"].as_f64().unwrap_or(f64::NAN), e["g"]))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        numbers: json!({ "curves": errs }),
        cached: false,
    })
}

fn scene_continuum_error(out: &Path) -> Result<Scene> {
    let cs = continuum_errors(&[0.0, 0.1, 0.5, 0.9], 1e-6)?;
    let mut files = Vec::new();
    save(
        out,
        "continuum_error.svg",
        &plot::LineChart::render_panels(&plot::continuum_error_panels(&cs), 2)?,
        &mut files,
    )?;
    for c in &cs {
        save(
            out,
            &format!("continuum_g{}.csv", c.g),
            &continuum_csv(c),
            &mut files,
        )?;
    }
    let nums: Vec<serde_json::Value> = cs
        .iter()
        .map(|c| json!({"g": c.g, "max_rel_err": c.max_rel_err}))
        .collect();
    let line = |c: &crate::continuum::Comparison| {
        format!(
            "g = {}: two-point {:.1} %, small-q {:.1} %, shoot-log {:.0e}",
            c.g,
            100.0 * c.max_rel_err.two_point.unwrap_or(f64::NAN),
            100.0 * c.max_rel_err.small_q,
            c.max_rel_err.shoot_log.unwrap_or(f64::NAN)
        )
    };
    Ok(Scene {
        files,
        text: format!(
            "Relative error of each approximation of the paper against the exact Γ(q) \
             (THEORY.md §3), q from 1e-6 to 1; maxima: {}.",
            cs.iter().map(line).collect::<Vec<_>>().join("; ")
        ),
        numbers: json!({ "comparisons": nums }),
        cached: false,
    })
}

fn scene_lattice(out: &Path) -> Result<Scene> {
    use crate::modes::ModeKind;
    let mut files = Vec::new();
    let mut nums = Vec::new();
    let mut text = String::from(
        "The discrete SCE solved per lattice point (N = 20, g = 0.1) against the continuum \
         n_max⁴Γ(|n|/n_max): ",
    );
    for kind in [ModeKind::Square, ModeKind::Disk] {
        let r = crate::lattice::run(0.1, kind, 20, Default::default())?;
        let tag = format!("{kind:?}").to_lowercase();
        save(
            out,
            &format!("lattice_heatmap_{tag}.svg"),
            &plot::lattice_heatmap(&r)?,
            &mut files,
        )?;
        save(
            out,
            &format!("lattice_rays_{tag}.svg"),
            &plot::lattice_rays(&r).render()?,
            &mut files,
        )?;
        save(
            out,
            &format!("lattice_{tag}.csv"),
            &lattice_csv(&r),
            &mut files,
        )?;
        let f: Vec<Option<f64>> = r.angles.iter().map(|a| a.f_theta).collect();
        text.push_str(&format!(
            "{tag}: largest deviation {:.1} % over all modes, f(θ) = B_fit/B_theory = {} for 0°, 15°, 30°, 45°. ",
            100.0 * r.max_rel_dev_all_modes,
            f.iter().map(|v| v.map_or("-".into(), |x| format!("{x:.2}"))).collect::<Vec<_>>().join(", ")
        ));
        nums.push(
            json!({"modes": tag, "max_rel_dev_all_modes": r.max_rel_dev_all_modes, "f_theta": f}),
        );
    }
    text.push_str("The paper's simulation found f = −0.40, 1.35, 2.75, 3.40.");
    Ok(Scene {
        files,
        numbers: json!({"lattice": nums}),
        text,
        cached: false,
    })
}

fn scene_lattice_ab(out: &Path) -> Result<Scene> {
    let scan = crate::lattice::ab_scan(
        &[0.0, 0.01, 0.03, 0.1, 0.2, 0.4, 0.6, 0.9],
        crate::modes::ModeKind::Square,
        20,
    )?;
    let mut files = Vec::new();
    save(
        out,
        "lattice_ab.svg",
        &plot::LineChart::render_panels(&plot::lattice_ab_panels(&scan), 2)?,
        &mut files,
    )?;
    save(
        out,
        "lattice_ab.json",
        &crate::output::to_json(&scan),
        &mut files,
    )?;
    Ok(Scene {
        files,
        numbers: serde_json::to_value(&scan).unwrap_or_default(),
        text:
            "A(θ) and B(θ) fitted on each ray of the square-box SCE (N = 20) against g, with the \
               branch's A(g), B(g) and the paper's f(θ)·B(g): the square mode set alone makes B \
               grow with the angle, and A too, unlike the simulation's isotropic A."
                .into(),
        cached: false,
    })
}

/// The simulations of the `simulation` scene.
pub fn simulation_configs(quick: bool) -> Vec<crate::langevin::sim::SimConfig> {
    use crate::langevin::sim::{Integrator, SimConfig};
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
                corr_lags: None,
            }
        })
        .collect()
}

/// FNV-1a of a string: the cache file name of a configuration.
fn fnv(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x100_0000_01b3)
    })
}

fn cached_simulation(
    out: &Path,
    cfg: &crate::langevin::sim::SimConfig,
    obs: &dyn crate::langevin::sim::Observe,
) -> Result<(crate::langevin::sim::Checkpoint, bool)> {
    use crate::langevin::sim::{simulate, Checkpoint};
    let key = format!(
        "{}|{}",
        env!("CARGO_PKG_VERSION"),
        serde_json::to_string(cfg).unwrap_or_default()
    );
    let path = out
        .join("cache")
        .join(format!("sim-{:016x}.json", fnv(&key)));
    if let Ok(text) = std::fs::read_to_string(&path) {
        if let Ok(ck) = serde_json::from_str::<Checkpoint>(&text) {
            if &ck.config == cfg && ck.runs.iter().all(|r| r.step == cfg.steps) {
                return Ok((ck, true));
            }
        }
    }
    let resume = std::fs::read_to_string(&path)
        .ok()
        .and_then(|t| serde_json::from_str::<Checkpoint>(&t).ok())
        .filter(|c| &c.config == cfg);
    let mut saver =
        |ck: &Checkpoint| write_file(&path, &serde_json::to_string(ck).unwrap_or_default());
    let (ck, _) = simulate(cfg, resume, (cfg.steps / 10).max(1000), obs, &mut saver)?;
    Ok((ck, false))
}

fn scene_simulation(
    out: &Path,
    quick: bool,
    obs: &dyn crate::langevin::sim::Observe,
) -> Result<Scene> {
    use crate::langevin::sim::SimResult;
    let mut results = Vec::new();
    let mut all_cached = true;
    let mut files = Vec::new();
    for cfg in simulation_configs(quick) {
        let (ck, cached) = cached_simulation(out, &cfg, obs)?;
        all_cached &= cached;
        let r = SimResult::from_checkpoint(&ck, f64::NAN)?;
        save(
            out,
            &format!("sim_g{}.json", cfg.g),
            &crate::output::to_json(&r),
            &mut files,
        )?;
        results.push(r);
    }
    let (kind, n) = (results[0].modes, results[0].n);
    let gs: Vec<f64> = results.iter().map(|r| r.g).collect();
    let sce = crate::lattice::ab_scan(&gs, kind, n)?;
    save(
        out,
        "sim_structure.svg",
        &plot::LineChart::render_panels(&plot::sim_structure_panels(&results), 2)?,
        &mut files,
    )?;
    save(
        out,
        "sim_ab.svg",
        &plot::LineChart::render_panels(&plot::sim_ab_panels(&results, Some(&sce)), 2)?,
        &mut files,
    )?;
    // Simulation against the first-order SCE of the same mode set: mean S/S_sce − 1 over the
    // ray points, with the standard error of that mean from the points' own error bars.
    let vs_sce = |r: &SimResult| {
        let (mut sum, mut var, mut k) = (0.0, 0.0, 0.0);
        for a in &r.angles {
            for i in 0..a.s.len() {
                sum += a.s[i] / a.s_sce[i] - 1.0;
                var += (a.s_err[i] / a.s_sce[i]).powi(2);
                k += 1.0;
            }
        }
        (sum / k, var.sqrt() / k)
    };
    let fits: Vec<serde_json::Value> = results
        .iter()
        .map(|r| {
            let (d, e) = vs_sce(r);
            json!({"g": r.g, "stationarity_z": r.stationarity_z,
                "mean_S_over_S_sce_minus_1": d, "its_std_err": e,
                "fits": r.angles.iter().map(|a| json!({"degrees": a.degrees, "fit": a.fit})).collect::<Vec<_>>()})
        })
        .collect();
    let per_g: Vec<String> = results
        .iter()
        .map(|r| {
            let (d, e) = vs_sce(r);
            let bs: Vec<String> = r
                .angles
                .iter()
                .map(|a| a.fit.map_or("-".into(), |f| format!("{:.3}", f.b)))
                .collect();
            format!(
                "g = {}: S/S_sce − 1 = {:+.1} % ± {:.1} %, B(0°, 15°, 30°, 45°) = {}",
                r.g,
                100.0 * d,
                100.0 * e,
                bs.join(", ")
            )
        })
        .collect();
    let c = &simulation_configs(quick)[0];
    Ok(Scene {
        files,
        text: format!(
            "The paper's Figs. \"Numerical results for the structure factor\" and \"Comparisons \
             between the theoretical values of A(g) and B(g) and the fitted values\", from our \
             simulations ({:?} N = {}, integrator {}, dt = {:e}, {} runs × {} steps per g{}), \
             with the square-box SCE's own fits added. Error bars are standard errors between runs \
             of S averaged over each mode's symmetry orbit. \
             Simulation against the SCE prediction |n|²/(2Γ_n) of the same mode set, and the fitted B: {}.",
            c.modes, c.n, c.integrator.name(), c.dt, c.runs, c.steps, if quick { ", --quick" } else { "" }, per_g.join("; ")
        ),
        numbers: json!({ "simulations": fits }),
        cached: all_cached,
    })
}

fn scene_work_precision(out: &Path) -> Result<Scene> {
    use crate::continuum::shooting::{shoot_log, shoot_q, ShootingParams};
    use crate::continuum::{log_grid, ContinuumParams, ExactGamma};
    let p = ContinuumParams::new(0.1, 1.0)?;
    let ex = ExactGamma::new(0.1, 1.0);
    let mut series = Vec::new();
    let mut tab = Table::new(["solver", "parameter", "seconds", "error"]);
    for (mi, name) in ["shoot-q", "shoot-log"].iter().enumerate() {
        let qs = if mi == 0 {
            log_grid(0.3, 1.0, 5)
        } else {
            log_grid(1e-6, 1.0, 50)
        };
        let mut pts = Vec::new();
        for tol in [1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14] {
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
        series.push(plot::Series {
            label: format!("continuum {name}"),
            points: pts,
            style: plot::Style::LineCircles,
            color: 1 + mi,
        });
    }
    // Lattice: time to 1e-12 against N, as "error" the residual; plotted as time vs N elsewhere.
    let mut lat = Vec::new();
    for n in [8usize, 16, 32, 64] {
        let r = crate::lattice::run(0.1, crate::modes::ModeKind::Square, n, Default::default())?;
        tab.push([
            "lattice".into(),
            format!("N = {n}"),
            format!("{:.3e}", r.seconds),
            format!("{:.3e}", r.residual),
        ]);
        lat.push((r.seconds, r.residual.max(1e-17)));
    }
    series.push(plot::Series {
        label: "lattice SCE to tol 1e-12, N = 8…64 (residual)".into(),
        points: lat,
        style: plot::Style::Crosses,
        color: 3,
    });
    // (A, B): Newton after k steps from the tabulated predictor, and the series at order K,
    // against the converged roots on a grid over the branch (series: |g| ≤ 0.3).
    let branch = Branch::new()?;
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
    series.push(plot::Series {
        label: "(A, B) Newton, 1…4 steps (per point)".into(),
        points: newton,
        style: plot::Style::LineCircles,
        color: 4,
    });
    let p0 = branch.solve(0.0)?;
    let mut ser = Vec::new();
    let sg: Vec<f64> = (0..=60).map(|i| -0.3 + 0.01 * i as f64).collect();
    let sx: Vec<_> = sg.iter().map(|&g| branch.solve(g)).collect::<Result<_>>()?;
    for order in [4usize, 8, 16, 32, 64] {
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
    series.push(plot::Series {
        label: "(A, B) Taylor series, order 4…64, 61 points on |g| ≤ 0.3".into(),
        points: ser,
        style: plot::Style::Crosses,
        color: 5,
    });
    let chart = plot::LineChart {
        title: "Work-precision: run time against achieved error (g = 0.1)".into(),
        x_label: "seconds".into(),
        y_label: "error against the exact solution (lattice: residual)".into(),
        // Room on the right for the legend, clear of the data.
        x_range: (1e-8, 1e4),
        y_range: (1e-17, 1.0),
        series,
        vlines: vec![],
        error_bars: vec![],
        legend: plot::LegendPos::UpperRight,
        x_log: true,
        y_log: true,
    };
    let mut files = Vec::new();
    save(out, "work_precision.svg", &chart.render()?, &mut files)?;
    save(out, "work_precision.csv", &tab.csv(), &mut files)?;
    Ok(Scene {
        files,
        numbers: json!({}),
        text:
            "Run time against achieved error: the continuum shooting solvers as the tolerance goes \
               from 1e-4 to 1e-14, the lattice solver at N = 8 … 64, and the (A, B) Newton steps \
               and Taylor series. The simulator's (S_n bias against dt, minutes of runs) is in \
               docs/benchmarks.md and examples/langevin_study.rs."
                .into(),
        cached: false,
    })
}

/// Render the report.
///
/// # Errors
/// [`Error::InvalidArgument`] for unknown scene names; [`Error::Io`] if the summary cannot be
/// written. Scene failures are recorded in the summary, not returned.
pub fn write_report(
    opts: &ReportOptions,
    obs: &dyn crate::langevin::sim::Observe,
) -> Result<ReportSummary> {
    opts.validate()?;
    let out = opts.out.as_path();
    let mut scenes = Vec::new();
    for name in SCENES {
        if let Some(only) = &opts.only {
            if !only.iter().any(|o| o == name) {
                continue;
            }
        }
        let t = Instant::now();
        let r = match name {
            "ab" => scene_ab(out),
            "structure-theory" => scene_structure_theory(out),
            "ode" => scene_ode(out),
            "continuum-error" => scene_continuum_error(out),
            "lattice" => scene_lattice(out),
            "lattice-ab" => scene_lattice_ab(out),
            "simulation" => scene_simulation(out, opts.quick, obs),
            _ => scene_work_precision(out),
        };
        let seconds = t.elapsed().as_secs_f64();
        scenes.push(match r {
            Ok(s) => SceneOutcome {
                name: name.into(),
                files: s.files,
                seconds,
                cached: s.cached,
                error: None,
                numbers: s.numbers,
                text: s.text,
            },
            Err(e) => SceneOutcome {
                name: name.into(),
                files: vec![],
                seconds,
                cached: false,
                error: Some(e.to_string()),
                numbers: json!({}),
                text: String::new(),
            },
        });
    }
    let summary = ReportSummary {
        out: out.display().to_string(),
        quick: opts.quick,
        scenes,
    };
    write_file(&out.join("summary.json"), &crate::output::to_json(&summary))?;
    write_file(&out.join("report.md"), &report_md(&summary))?;
    Ok(summary)
}

fn report_md(s: &ReportSummary) -> String {
    let mut md = String::from(
        "# fvk-sce report\n\nEvery figure of the paper and ours, computed by `fvk-sce report`",
    );
    md.push_str(if s.quick {
        " --quick (small simulations).\n\n"
    } else {
        ".\n\n"
    });
    for sc in &s.scenes {
        md.push_str(&format!("## {}\n\n", sc.name));
        if let Some(e) = &sc.error {
            md.push_str(&format!("**This scene failed:** {e}\n\n"));
            continue;
        }
        md.push_str(&sc.text);
        md.push_str("\n\n");
        for f in sc.files.iter().filter(|f| f.ends_with(".svg")) {
            md.push_str(&format!("![{f}]({f})\n\n"));
        }
        let data: Vec<&String> = sc.files.iter().filter(|f| !f.ends_with(".svg")).collect();
        if !data.is_empty() {
            md.push_str(&format!(
                "Data: {}.\n\n",
                data.iter()
                    .map(|f| format!("[{f}]({f})"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
        }
        md.push_str(&format!(
            "_{:.2} s{}_\n\n",
            sc.seconds,
            if sc.cached {
                ", simulations from the cache"
            } else {
                ""
            }
        ));
    }
    md
}
