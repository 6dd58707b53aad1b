//! The report: every figure and table fvk-sce can make, written into one directory. For now it
//! holds the (A, B) scene (`ab_table.csv`, `ab.svg`) and the continuum scenes (`ode.svg` with
//! `ode.json`, `continuum_error.svg` with one `continuum_g*.csv` per panel), and the lattice
//! scenes (heat maps and rays for both mode sets with their CSV, `lattice_ab.svg` with its JSON).

use crate::ab::{AbFigure, AbTable, Branch};
use crate::error::Result;
use crate::output::{plot, table::Table, write_file};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// What the report wrote and the numbers that matter.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ReportSummary {
    /// Output directory.
    pub out: String,
    /// Files written.
    pub files: Vec<String>,
    /// g at the upper fold.
    pub g_fold: f64,
    /// g at the lower fold.
    pub g_end_negative: f64,
    /// Radius of convergence of the (A, B) series, estimated at order 60.
    pub series_radius: Option<f64>,
}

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

/// Write the report into `out`.
///
/// # Errors
/// Any solver or I/O error.
pub fn write_report(out: &Path) -> Result<ReportSummary> {
    let branch = Branch::new()?;
    let table = AbTable::compute(&branch, &grid(0.0, 0.91, 0.01), 4)?;
    let fig = AbFigure::compute(&branch, 400, 4, 60)?;
    let mut files: Vec<PathBuf> = vec![out.join("ab_table.csv"), out.join("ab.svg")];
    write_file(&files[0], &ab_csv(&table))?;
    plot::ab_figure(&fig).write(&files[1])?;

    let ode = crate::continuum::OdeFigure::compute(&[0.0, 0.1, 0.5, 1.0], 200, 4)?;
    let ode_svg = out.join("ode.svg");
    plot::ode_figure(&ode).write(&ode_svg)?;
    files.push(ode_svg);
    let ode_json = out.join("ode.json");
    write_file(&ode_json, &crate::output::to_json(&ode))?;
    files.push(ode_json);

    let cs = continuum_errors(&[0.0, 0.1, 0.5, 0.9], 1e-6)?;
    let err_svg = out.join("continuum_error.svg");
    write_file(
        &err_svg,
        &plot::LineChart::render_panels(&plot::continuum_error_panels(&cs), 2)?,
    )?;
    files.push(err_svg);
    for c in &cs {
        let f = out.join(format!("continuum_g{}.csv", c.g));
        write_file(&f, &continuum_csv(c))?;
        files.push(f);
    }

    use crate::modes::ModeKind;
    for kind in [ModeKind::Square, ModeKind::Disk] {
        let r = crate::lattice::run(0.1, kind, 20, Default::default())?;
        let tag = format!("{kind:?}").to_lowercase();
        let hm = out.join(format!("lattice_heatmap_{tag}.svg"));
        write_file(&hm, &plot::lattice_heatmap(&r)?)?;
        let rays = out.join(format!("lattice_rays_{tag}.svg"));
        plot::lattice_rays(&r).write(&rays)?;
        let csv = out.join(format!("lattice_{tag}.csv"));
        write_file(&csv, &lattice_csv(&r))?;
        files.extend([hm, rays, csv]);
    }
    let scan = crate::lattice::ab_scan(
        &[0.0, 0.01, 0.03, 0.1, 0.2, 0.4, 0.6, 0.9],
        ModeKind::Square,
        20,
    )?;
    let lab = out.join("lattice_ab.svg");
    write_file(
        &lab,
        &plot::LineChart::render_panels(&plot::lattice_ab_panels(&scan), 2)?,
    )?;
    let lab_json = out.join("lattice_ab.json");
    write_file(&lab_json, &crate::output::to_json(&scan))?;
    files.extend([lab, lab_json]);
    Ok(ReportSummary {
        out: out.display().to_string(),
        files: files.iter().map(|p| p.display().to_string()).collect(),
        g_fold: branch.upper_fold().g,
        g_end_negative: branch.lower_fold().g,
        series_radius: fig.radius,
    })
}
