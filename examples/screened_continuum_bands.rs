//! The screened continuum against the simulation, band by band: how much of the screened
//! lattice's accuracy survives the continuum limit (the question the paper asked of its first
//! order). For every disk cell of the validity map (docs/data/validity_map.csv and
//! docs/data/validity_map_large.csv, conserved noise) and each band, the miss S_pred/S_sim − 1 of
//!
//! - the lattice closures (first order, screened), from the map;
//! - their continua, n_max⁴ Γ(|n|/n_max): the exact first order and the screened continuum;
//! - the screened two-point approximation (g below its fold).
//!
//! A continuum's miss is (1 + m)(1 + c) − 1, m the lattice closure's miss and
//! c = ⟨Γ_lattice/Γ_continuum⟩ − 1 over the band's modes (S ∝ 1/Γ), its error m's times (1 + c).
//! Writes docs/data/screened_continuum_bands.csv and prints the table, and draws
//! docs/figures/screened_continuum_sim.svg: Γ/Γ_first of the screened continuum and its two-point form
//! against q/Λ with the simulation's bands as points, Γ_sim/Γ_first = 1 + the first-order
//! continuum's miss (S ∝ 1/Γ), at the band's mid |n|/n_max.
//!
//! `cargo run --release --example screened_continuum_bands` (about 10 s).

use fvk_sce::continuum::screened::{ScreenedGamma, ScreenedProblem};
use fvk_sce::continuum::screened_two_point::{screened_two_point, ScreenedTwoPoint};
use fvk_sce::continuum::ExactGamma;
use fvk_sce::lattice::{sce_gamma_with, Closure, LatticeProblem};
use fvk_sce::model::{Model, Noise};
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::output::plot::{ErrorBar, LegendPos, LineChart, Series, Style};
use fvk_sce::output::table::Table;
use std::collections::BTreeMap;

#[path = "common/map.rs"]
mod map;

/// A cell's mode set with its first-order and screened lattice Γ.
type Cell = (ModeSet, Vec<f64>, Vec<f64>);

/// ⟨Γ_lattice/Γ_continuum⟩ − 1 over the modes with lo ≤ |n| < hi (hi included at n_max).
fn offset(ms: &ModeSet, lat: &[f64], cont: &dyn Fn(f64) -> f64, lo: f64, hi: f64) -> f64 {
    let last = (hi - ms.n_max()).abs() < 1e-6;
    let (mut s, mut k) = (0.0, 0usize);
    for (x, y) in ms.modes() {
        let r = ((x * x + y * y) as f64).sqrt();
        if r >= lo - 1e-9 && (r < hi || last) {
            s += lat[ms.index(x, y)] / cont(r);
            k += 1;
        }
    }
    s / k as f64 - 1.0
}

fn main() {
    let mut bands =
        map::read_map("docs/data/validity_map.csv").expect("docs/data/validity_map.csv");
    bands.extend(map::read_map("docs/data/validity_map_large.csv").expect("the larger cells"));
    bands.retain(|b| b.modes == "disk" && [0.0, 0.1, 1.0].contains(&b.g) && b.screened.is_some());
    // One continuum solve (and two-point constants) per g.
    let mut conts: BTreeMap<u64, (ScreenedGamma, Option<ScreenedTwoPoint>)> = BTreeMap::new();
    for b in &bands {
        conts.entry(b.g.to_bits()).or_insert_with(|| {
            let s = ScreenedGamma::solve(ScreenedProblem::new(b.g, Noise::Conserved)).unwrap();
            (s, screened_two_point(b.g, 1.0).ok())
        });
    }
    // (g, N) → the simulation's points for the figure: (q, Γ_sim/Γ_first, σ).
    let mut sim_pts: BTreeMap<(u64, usize), Vec<ErrorBar>> = BTreeMap::new();
    // One lattice solve per cell and closure.
    // (g, N) → max |miss| over bands with |n| ≥ 2 of the five predictions.
    let mut worst: BTreeMap<(u64, usize), [f64; 5]> = BTreeMap::new();
    let mut lats: BTreeMap<(u64, usize), Cell> = BTreeMap::new();
    let mut tab = Table::new([
        "g",
        "n",
        "n_lo",
        "n_hi",
        "first_lattice",
        "first_continuum",
        "screened_lattice",
        "screened_continuum",
        "screened_two_point",
        "err",
    ]);
    println!(
        "| g | N | band | first: lattice | first: continuum | screened: lattice | screened: continuum | screened two-point |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for b in &bands {
        let (ms, lf, ls) = lats.entry((b.g.to_bits(), b.n)).or_insert_with(|| {
            let ms = ModeSet::new(ModeKind::Disk, b.n).unwrap();
            let model: LatticeProblem =
                Model::with_noise(b.g, ms.clone(), Noise::Conserved).unwrap();
            let f = sce_gamma_with(&model, Closure::First).unwrap();
            let s = sce_gamma_with(&model, Closure::Screened).unwrap();
            (ms, f, s)
        });
        let nm = ms.n_max();
        let (sc, tp) = &conts[&b.g.to_bits()];
        let ex = ExactGamma::new(b.g, 1.0);
        let (mf, ef) = map::miss(b.first);
        let (msc, es) = map::miss(b.screened.unwrap());
        let cf = offset(ms, lf, &|r| nm.powi(4) * ex.gamma(r / nm), b.n_lo, b.n_hi);
        let cs = offset(ms, ls, &|r| nm.powi(4) * sc.gamma(r / nm), b.n_lo, b.n_hi);
        let ct = tp.map(|t| {
            offset(
                ms,
                ls,
                &|r| nm.powi(4) * t.gamma(r / nm, 1.0),
                b.n_lo,
                b.n_hi,
            )
        });
        let cont = |m: f64, c: f64| (1.0 + m) * (1.0 + c) - 1.0;
        let (first_c, scr_c) = (cont(mf, cf), cont(msc, cs));
        let tp_c = ct.map(|c| cont(msc, c));
        if [12, 24].contains(&b.n) && b.n_lo >= 2.0 - 1e-9 {
            let q = 0.5 * (b.n_lo + b.n_hi) / nm;
            sim_pts.entry((b.g.to_bits(), b.n)).or_default().push((
                q,
                1.0 + first_c,
                ef * (1.0 + cf),
            ));
        }
        if b.n_lo >= 2.0 - 1e-9 {
            let w = worst.entry((b.g.to_bits(), b.n)).or_insert([0.0; 5]);
            for (k, x) in [mf, first_c, msc, scr_c, tp_c.unwrap_or(f64::NAN)]
                .into_iter()
                .enumerate()
            {
                w[k] = w[k].max(x.abs());
            }
            if tp_c.is_none() {
                w[4] = f64::NAN; // past the two-point branch's fold
            }
        }
        let pc = |x: f64, e: f64| format!("{:+.1} ± {:.1} %", 100.0 * x, 100.0 * e);
        println!(
            "| {} | {} | {}–{} | {} | {} | {} | {} | {} |",
            b.g,
            b.n,
            b.n_lo,
            b.n_hi,
            pc(mf, ef),
            pc(first_c, ef * (1.0 + cf)),
            pc(msc, es),
            pc(scr_c, es * (1.0 + cs)),
            tp_c.map_or("–".into(), |x| pc(x, es * (1.0 + ct.unwrap()))),
        );
        tab.push([
            b.g.to_string(),
            b.n.to_string(),
            b.n_lo.to_string(),
            b.n_hi.to_string(),
            format!("{mf:.6}"),
            format!("{first_c:.6}"),
            format!("{msc:.6}"),
            format!("{scr_c:.6}"),
            tp_c.map_or(String::new(), |x| format!("{x:.6}")),
            format!("{es:.6}"),
        ]);
    }
    println!("\nmax |miss| over bands |n| ≥ 2, %:\n");
    println!("| g | N | first: lattice | first: continuum | screened: lattice | screened: continuum | screened two-point |");
    println!("|---|---|---|---|---|---|---|");
    for ((g, n), w) in &worst {
        let c: Vec<String> = w
            .iter()
            .map(|x| {
                if x.is_nan() {
                    "–".into()
                } else {
                    format!("{:.1}", 100.0 * x)
                }
            })
            .collect();
        println!("| {} | {n} | {} |", f64::from_bits(*g), c.join(" | "));
    }
    let mut panels = Vec::new();
    for (&gb, (sc, tp)) in &conts {
        let g = f64::from_bits(gb);
        let ex = ExactGamma::new(g, 1.0);
        let qs: Vec<f64> = (0..=80)
            .map(|k| 10f64.powf(-1.6 * (1.0 - k as f64 / 80.0)))
            .collect();
        let mut series = vec![
            Series {
                label: "first order (exact continuum)".into(),
                points: qs.iter().map(|&q| (q, 1.0)).collect(),
                style: Style::Dashed,
                color: 0,
            },
            Series {
                label: "screened continuum".into(),
                points: qs.iter().map(|&q| (q, sc.gamma(q) / ex.gamma(q))).collect(),
                style: Style::Solid,
                color: 1,
            },
        ];
        if let Some(t) = tp {
            series.push(Series {
                label: "screened two-point".into(),
                points: qs
                    .iter()
                    .map(|&q| (q, t.gamma(q, 1.0) / ex.gamma(q)))
                    .collect(),
                style: Style::Dotted,
                color: 1,
            });
        }
        let mut bars = Vec::new();
        for (k, (n, style)) in [(12usize, Style::Circles), (24, Style::Crosses)]
            .into_iter()
            .enumerate()
        {
            let pts = sim_pts.get(&(gb, n)).cloned().unwrap_or_default();
            series.push(Series {
                label: format!("simulation, disk N = {n}"),
                points: pts.iter().map(|p| (p.0, p.1)).collect(),
                style,
                color: 2 + k,
            });
            bars.push((2 + k, pts));
        }
        panels.push(LineChart {
            title: format!("g = {g}: Γ/Γ_first against q/Λ"),
            x_label: "q/Λ = |n|/n_max".into(),
            y_label: "Γ/Γ_first".into(),
            x_range: (10f64.powf(-1.6), 1.0),
            y_range: (0.5, 1.4),
            series,
            vlines: vec![],
            error_bars: bars,
            legend: LegendPos::UpperLeft,
            x_log: true,
            y_log: false,
        });
    }
    let svg = LineChart::render_panels(&panels, 3).unwrap();
    fvk_sce::output::write_file(
        std::path::Path::new("docs/figures/screened_continuum_sim.svg"),
        &svg,
    )
    .unwrap();
    fvk_sce::output::write_file(
        std::path::Path::new("docs/data/screened_continuum_bands.csv"),
        &tab.csv(),
    )
    .unwrap();
}
