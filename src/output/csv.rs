//! CSV files of result structs, every double written round-trip exact.

use crate::ab::AbTable;
use crate::analysis::lattice_vs_continuum::LatticeFigure;
use crate::continuum::Comparison;
use crate::output::table::{exact, Table};

/// The `ab` table as CSV columns g, A, B, A_series, B_series, A_alone.
pub fn ab_csv(t: &AbTable) -> String {
    let mut tab = Table::new(["g", "A", "B", "A_series", "B_series", "A_alone"]);
    for r in &t.points {
        tab.push([r.g, r.a, r.b, r.a_series, r.b_series, r.a_alone].map(exact));
    }
    tab.csv()
}

/// `ab --closure screened` as CSV: the constants, their error against the screened continuum
/// and the first order's A, B (empty past its fold).
pub fn screened_ab_csv(t: &crate::continuum::screened_two_point::ScreenedAbTable) -> String {
    let o = |x: Option<f64>| x.map(exact).unwrap_or_default();
    let mut tab = Table::new([
        "g",
        "C",
        "A",
        "B",
        "residual",
        "max_rel_err",
        "A_first",
        "B_first",
    ]);
    for r in &t.points {
        tab.push([
            exact(r.g),
            exact(r.c),
            exact(r.a),
            exact(r.b),
            exact(r.residual),
            exact(r.max_rel_err),
            o(r.a_first),
            o(r.b_first),
        ]);
    }
    tab.csv()
}

/// The continuum comparison as CSV: q and Γ from every route (empty where a route does not
/// apply).
pub fn continuum_csv(c: &Comparison) -> String {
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
            o(r.routes.shoot_q),
            o(r.routes.shoot_log),
            o(r.routes.two_point),
            exact(r.routes.two_point_series),
            exact(r.routes.small_q),
        ]);
    }
    tab.csv()
}

/// The screened continuum's table as CSV: q, the first order's exact Γ, the screened Γ, P.
pub fn screened_continuum_csv(c: &crate::continuum::screened_table::ScreenedComparison) -> String {
    let mut tab = Table::new(["q", "exact", "screened", "screening", "screened_two_point"]);
    for r in &c.points {
        tab.push([
            exact(r.q),
            exact(r.exact),
            exact(r.screened),
            exact(r.screening),
            r.screened_two_point.map(exact).unwrap_or_default(),
        ]);
    }
    tab.csv()
}

/// Every mode of a lattice solution as CSV: nx, ny, |n|, Γ, the continuum's Γ, S.
pub fn lattice_csv(r: &LatticeFigure) -> String {
    let mut tab = Table::new(["nx", "ny", "n", "gamma", "gamma_continuum", "S"]);
    for c in &r.cells {
        tab.push([
            c.nx.to_string(),
            c.ny.to_string(),
            exact(c.n),
            exact(c.gamma),
            exact(c.gamma_continuum),
            exact(c.n * c.n / (2.0 * c.gamma)),
        ]);
    }
    tab.csv()
}

/// The dynamic closure's traces as CSV: nx, ny, t, C, R, one row per mode and time node.
pub fn traces_csv(traces: &[crate::analysis::lattice_report::Trace]) -> String {
    let mut tab = Table::new(["nx", "ny", "t", "C", "R"]);
    for tr in traces {
        for j in 0..tr.t.len() {
            tab.push([
                tr.n.0.to_string(),
                tr.n.1.to_string(),
                exact(tr.t[j]),
                exact(tr.c[j]),
                exact(tr.r[j]),
            ]);
        }
    }
    tab.csv()
}

/// The validity map as CSV, one row per band: g, n, modes, dt, runs, time_units, n_lo, n_hi,
/// excess, excess_err, dof, phi, orbits, excess_screened, excess_screened_err, excess_dynamic,
/// excess_dynamic_err (the last four against the screened and the dynamic closure, empty where
/// it did not solve; a failed cell gives one row with empty band columns).
pub fn validity_csv(r: &crate::analysis::validity_map::ValidityResult) -> String {
    let mut tab = Table::new([
        "g",
        "n",
        "modes",
        "dt",
        "runs",
        "time_units",
        "n_lo",
        "n_hi",
        "excess",
        "excess_err",
        "dof",
        "phi",
        "orbits",
        "excess_screened",
        "excess_screened_err",
        "excess_dynamic",
        "excess_dynamic_err",
    ]);
    for c in &r.cells {
        let head = [
            exact(c.g),
            c.n.to_string(),
            format!("{:?}", c.modes).to_lowercase(),
            exact(c.dt),
            c.runs.to_string(),
            exact(c.time_units),
        ];
        if c.bands.is_empty() {
            let mut row: Vec<String> = head.to_vec();
            row.extend(std::iter::repeat_n(String::new(), 11));
            tab.push(row);
        }
        for b in &c.bands {
            let mut row: Vec<String> = head.to_vec();
            row.extend([
                exact(b.n_lo),
                exact(b.n_hi),
                exact(b.excess),
                exact(b.excess_err),
                b.dof.to_string(),
                exact(b.phi),
                b.orbits.to_string(),
                b.excess_screened.map_or(String::new(), exact),
                b.excess_screened_err.map_or(String::new(), exact),
                b.excess_dynamic.map_or(String::new(), exact),
                b.excess_dynamic_err.map_or(String::new(), exact),
            ]);
            tab.push(row);
        }
    }
    tab.csv()
}
