//! The judgement of the screened closure: both closures against the validity map's simulations, read from
//! the map's CSV (`fvk-sce validity`, docs/data/validity_map.csv), whose every band carries the excess
//! against the first order (`excess`) and against the screened closure (`excess_screened`), each
//! with its between-run error. Per band the miss, measured as
//! S_pred/S_sim − 1 = 1/(1 + x) − 1 with x = S_sim/S_pred − 1, its error σ_x/(1 + x)²; per g
//! the max and rms of |S_pred/S_sim − 1| over the bands with |n| ≥ 2 of every cell (N = 4, 8, 12,
//! square and disk), the largest band error, and how many misses lie beyond the two-sided 95 %
//! Student-t interval of their error (dof from the CSV).
//!
//! Run: `cargo run --release --example screened_bands [-- MAP.csv]` → docs/data/screened_bands.csv
//! (per band) and the summary table on stdout (markdown).

use fvk_sce::analysis::jackknife::t_quantile;
use fvk_sce::output::table::Table;

#[path = "common/map.rs"]
mod map;
use map::{miss, read_map, MapBand};

/// The map's bands with both excesses turned into misses.
fn read(path: &str) -> Vec<MapBand> {
    let mut bands = read_map(path).unwrap_or_else(|e| panic!("{path}: {e}"));
    for b in &mut bands {
        b.first = miss(b.first);
        b.screened = b.screened.map(miss);
    }
    bands
}

/// max |m|, rms of m, largest error, and how many lie beyond t₀.₉₇₅·σ from 0.
fn stats(v: &[((f64, f64), usize)]) -> (f64, f64, f64, usize) {
    let max = v.iter().fold(0.0f64, |m, x| m.max(x.0 .0.abs()));
    let rms = (v.iter().map(|x| x.0 .0 * x.0 .0).sum::<f64>() / v.len().max(1) as f64).sqrt();
    let err = v.iter().fold(0.0f64, |m, x| m.max(x.0 .1));
    let beyond = v
        .iter()
        .filter(|((m, e), dof)| m.abs() > t_quantile(0.95, *dof) * e)
        .count();
    (max, rms, err, beyond)
}

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/data/validity_map.csv".into());
    let rows = read(&path);
    let mut tab = Table::new([
        "g",
        "n",
        "modes",
        "n_lo",
        "n_hi",
        "first_over_sim",
        "first_over_sim_err",
        "screened_over_sim",
        "screened_over_sim_err",
    ]);
    let opt = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:.6}"));
    for r in &rows {
        tab.push([
            format!("{}", r.g),
            r.n.to_string(),
            r.modes.clone(),
            format!("{:.3}", r.n_lo),
            format!("{:.3}", r.n_hi),
            format!("{:.6}", r.first.0),
            format!("{:.6}", r.first.1),
            opt(r.screened.map(|s| s.0)),
            opt(r.screened.map(|s| s.1)),
        ]);
    }
    let mut gs: Vec<f64> = rows.iter().map(|r| r.g).collect();
    gs.sort_by(f64::total_cmp);
    gs.dedup();
    println!(
        "| g | bands | first order: max, rms of \\|S_pred/S_sim − 1\\| | screened: max, rms | \
         largest band error (first; screened) | beyond 95 % (first; screened) |"
    );
    println!("|---|---|---|---|---|---|");
    for g in gs {
        let sel: Vec<&MapBand> = rows
            .iter()
            .filter(|r| r.g == g && r.n_lo >= 2.0 - 1e-9)
            .collect();
        let first: Vec<_> = sel.iter().map(|r| (r.first, r.dof)).collect();
        let screened: Vec<_> = sel
            .iter()
            .filter_map(|r| r.screened.map(|s| (s, r.dof)))
            .collect();
        let (fm, fr, fe, fb) = stats(&first);
        let (sm, sr, se, sb) = stats(&screened);
        println!(
            "| {g} | {} | {:.1} %, {:.1} % | {:.1} %, {:.1} % | {:.2} %; {:.2} % | {fb}; {sb} |",
            first.len(),
            100.0 * fm,
            100.0 * fr,
            100.0 * sm,
            100.0 * sr,
            100.0 * fe,
            100.0 * se
        );
        if screened.len() != first.len() {
            println!(
                "(g = {g}: {} bands without a screened value)",
                first.len() - screened.len()
            );
        }
    }
    std::fs::create_dir_all("docs/data").unwrap();
    std::fs::create_dir_all("docs/figures").unwrap();
    std::fs::write("docs/data/screened_bands.csv", tab.csv()).unwrap();
}
