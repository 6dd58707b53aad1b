//! The screened closure against the first order on the validity map's cells (issue 19):
//! g ∈ {0, 0.01, 0.1, 0.3, 1, 3, 10}, N ∈ {4, 8, 12}, square and disk, conserved noise. Per band
//! of |n| (`analysis::validity::band_edges`) the mean over symmetry orbits of
//! S_screened/S_first − 1 = Γ_first/Γ_screened − 1, beside the simulations' excess over the first
//! order from docs/validity_map.csv (x = S_sim/S_first − 1) and the misses it implies in the
//! issue's measure S_pred/S_sim − 1: 1/(1 + x) − 1 for the first order, (1 + ratio)/(1 + x) − 1
//! for the screened closure (band means combined, so approximate where a band's orbits differ),
//! and per g the max and rms of |S_pred/S_sim − 1| over the bands with |n| ≥ 2.
//!
//! Run: `cargo run --release --example screened_bands` → docs/screened_bands.csv.

use fvk_sce::analysis::validity::band_edges;
use fvk_sce::lattice::{sce_gamma_with, Closure};
use fvk_sce::model::Model;
use fvk_sce::modes::ModeKind;
use fvk_sce::output::table::Table;
use std::collections::HashMap;

/// (g, N, modes, n_lo) → (excess, excess_err) from docs/validity_map.csv.
fn simulations() -> HashMap<(String, usize, String, String), (f64, f64)> {
    let mut out = HashMap::new();
    let Ok(text) = std::fs::read_to_string("docs/validity_map.csv") else {
        return out;
    };
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap_or("").split(',').collect();
    let col = |name: &str| head.iter().position(|h| *h == name).unwrap();
    let (cg, cn, cm, clo, cx, ce) = (
        col("g"),
        col("n"),
        col("modes"),
        col("n_lo"),
        col("excess"),
        col("excess_err"),
    );
    for l in lines {
        let f: Vec<&str> = l.split(',').collect();
        let (Ok(x), Ok(e)) = (f[cx].parse::<f64>(), f[ce].parse::<f64>()) else {
            continue;
        };
        let g: f64 = f[cg].parse().unwrap();
        let lo: f64 = f[clo].parse().unwrap();
        out.insert(
            (
                format!("{g}"),
                f[cn].parse().unwrap(),
                f[cm].to_string(),
                format!("{lo:.4}"),
            ),
            (x, e),
        );
    }
    out
}

fn main() {
    let sims = simulations();
    let mut tab = Table::new([
        "g",
        "n",
        "modes",
        "n_lo",
        "n_hi",
        "orbits",
        "screened_over_first",
        "sim_excess_first",
        "sim_excess_err",
        "first_over_sim",
        "screened_over_sim",
    ]);
    let mut summary = Table::new([
        "g",
        "bands",
        "first_max",
        "first_rms",
        "screened_max",
        "screened_rms",
    ]);
    for g in [0.0, 0.01, 0.1, 0.3, 1.0, 3.0, 10.0] {
        let (mut first, mut screened) = (Vec::new(), Vec::new());
        for n in [4usize, 8, 12] {
            for kind in [ModeKind::Square, ModeKind::Disk] {
                let m = Model::of(g, kind, n).unwrap();
                let gf = sce_gamma_with(&m, Closure::First).unwrap();
                let gs = sce_gamma_with(&m, Closure::Screened).unwrap();
                let ms = &m.modes;
                // One representative per orbit of the square's symmetry group: 0 ≤ y ≤ x.
                let reps: Vec<(f64, f64)> = ms
                    .modes()
                    .into_iter()
                    .filter(|&(x, y)| 0 <= y && y <= x)
                    .map(|(x, y)| {
                        let i = ms.index(x, y);
                        (((x * x + y * y) as f64).sqrt(), gf[i] / gs[i] - 1.0)
                    })
                    .collect();
                let tag = format!("{kind:?}").to_lowercase();
                let edges = band_edges(n, ms.n_max());
                for w in edges.windows(2) {
                    let inside: Vec<f64> = reps
                        .iter()
                        .filter(|r| r.0 >= w[0] - 1e-9 && r.0 < w[1])
                        .map(|r| r.1)
                        .collect();
                    if inside.is_empty() {
                        continue;
                    }
                    let ratio = inside.iter().sum::<f64>() / inside.len() as f64;
                    let sim = sims
                        .get(&(format!("{g}"), n, tag.clone(), format!("{:.4}", w[0])))
                        .copied();
                    let first_miss = sim.map(|(x, _)| 1.0 / (1.0 + x) - 1.0);
                    let screened_miss = sim.map(|(x, _)| (1.0 + ratio) / (1.0 + x) - 1.0);
                    if let (Some(f), Some(s)) = (first_miss, screened_miss) {
                        if w[0] >= 2.0 - 1e-9 {
                            first.push(f);
                            screened.push(s);
                        }
                    }
                    let opt = |v: Option<f64>| v.map_or(String::new(), |v| format!("{v:.6}"));
                    tab.push([
                        format!("{g}"),
                        n.to_string(),
                        tag.clone(),
                        format!("{:.3}", w[0]),
                        format!("{:.3}", w[1].min(ms.n_max())),
                        inside.len().to_string(),
                        format!("{ratio:.6}"),
                        opt(sim.map(|s| s.0)),
                        opt(sim.map(|s| s.1)),
                        opt(first_miss),
                        opt(screened_miss),
                    ]);
                }
            }
        }
        let stats = |v: &[f64]| {
            let max = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            let rms = (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt();
            (max, rms)
        };
        let (fm, fr) = stats(&first);
        let (sm, sr) = stats(&screened);
        summary.push([
            format!("{g}"),
            first.len().to_string(),
            format!("{fm:.4}"),
            format!("{fr:.4}"),
            format!("{sm:.4}"),
            format!("{sr:.4}"),
        ]);
    }
    print!("{}", tab.render());
    println!();
    print!("{}", summary.render());
    std::fs::create_dir_all("docs").unwrap();
    std::fs::write("docs/screened_bands.csv", tab.csv()).unwrap();
}
