//! The three closures (first order, screened, dynamic) against the validity map's simulations
//! as N grows, conserved noise: docs/data/validity_map.csv (N = 4, 8, 12) and
//! docs/data/validity_map_large.csv (disk N = 16, 20, 24 and the square box at N = 20), each
//! band's excess x = S_sim/S_pred − 1 turned into the miss S_pred/S_sim − 1 = 1/(1 + x) − 1 with
//! error σ_x/(1 + x)². Per cell, over the bands with |n| ≥ 2: the max |miss| (with the error of
//! its band), the rms (error propagated, bands taken as independent: they share the cell's
//! runs, so that error is a guide) and the band 2–3's miss, for each closure; a closure whose
//! column the CSV lacks (a map written before it) is left empty.
//!
//! Run: `cargo run --release --example closures_vs_n` (reads the two CSVs, a second or so)
//! → docs/data/closures_vs_n.csv, docs/figures/closures_vs_n.svg, and the table as markdown on
//! stdout.

use fvk_sce::output::plot::{LegendPos, LineChart, Series, Style};
use fvk_sce::output::table::Table;

#[path = "common/map.rs"]
mod map;

const CLOSURES: [&str; 3] = ["first", "screened", "dynamic"];

/// max |m| ± the error of its band, rms ± its propagated error, over `v`.
fn summary(v: &[(f64, f64)]) -> Option<[f64; 4]> {
    if v.is_empty() {
        return None;
    }
    let k = v.len() as f64;
    let (mut max, mut max_err) = (0.0f64, 0.0);
    for &(m, e) in v {
        if m.abs() > max {
            (max, max_err) = (m.abs(), e);
        }
    }
    let ms = v.iter().map(|p| p.0 * p.0).sum::<f64>() / k;
    let rms = ms.sqrt();
    // d rms = Σ m_i e_i / (k rms), the e_i independent.
    let rms_err =
        (v.iter().map(|p| (p.0 * p.1).powi(2)).sum::<f64>()).sqrt() / (k * rms.max(1e-300));
    Some([max, max_err, rms, rms_err])
}

/// One closure's summary over a cell (max, its error, rms, its error) and its band 2–3 miss.
type ClosureStats = Option<([f64; 4], Option<(f64, f64)>)>;

struct Cell {
    modes: String,
    g: f64,
    n: usize,
    /// Per closure: the summary and the band 2–3's miss.
    stats: [ClosureStats; 3],
}

fn pct(x: Option<f64>) -> String {
    x.map_or(String::new(), |v| format!("{:.2}", 100.0 * v))
}

fn main() {
    let mut bands = Vec::new();
    for path in [
        "docs/data/validity_map.csv",
        "docs/data/validity_map_large.csv",
    ] {
        match map::read_map(path) {
            Ok(b) => bands.extend(b),
            Err(e) => eprintln!("skipping {path}: {e}"),
        }
    }
    let mut keys: Vec<(String, u64, usize)> = Vec::new();
    for b in &bands {
        let k = (b.modes.clone(), b.g.to_bits(), b.n);
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    let mut cells = Vec::new();
    for (modes, gb, n) in keys {
        let g = f64::from_bits(gb);
        let sel: Vec<&map::MapBand> = bands
            .iter()
            .filter(|b| b.modes == modes && b.g == g && b.n == n && b.n_lo >= 2.0)
            .collect();
        let pick = |b: &map::MapBand, c: usize| match c {
            0 => Some(b.first),
            1 => b.screened,
            _ => b.dynamic,
        };
        let stats = [0, 1, 2].map(|c| {
            let v: Vec<(f64, f64)> = sel
                .iter()
                .filter_map(|b| pick(b, c).map(map::miss))
                .collect();
            if v.len() < sel.len() {
                return None;
            }
            let band23 = sel
                .iter()
                .find(|b| b.n_lo == 2.0)
                .and_then(|b| pick(b, c).map(map::miss));
            summary(&v).map(|s| (s, band23))
        });
        cells.push(Cell { modes, g, n, stats });
    }
    cells.sort_by(|a, b| {
        (a.modes.as_str(), a.g, a.n)
            .partial_cmp(&(b.modes.as_str(), b.g, b.n))
            .unwrap()
    });
    let mut head = vec!["modes".to_string(), "g".into(), "n".into()];
    for c in CLOSURES {
        for f in [
            "max",
            "max_err",
            "rms",
            "rms_err",
            "band_2_3",
            "band_2_3_err",
        ] {
            head.push(format!("{c}_{f}"));
        }
    }
    let mut tab = Table::new(head);
    println!("| modes | g | N | first: max | rms | 2–3 | screened: max | rms | 2–3 | dynamic: max | rms | 2–3 |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for c in &cells {
        let mut row = vec![c.modes.clone(), format!("{}", c.g), c.n.to_string()];
        let mut md = format!("| {} | {} | {} |", c.modes, c.g, c.n);
        for s in &c.stats {
            match s {
                Some((v, b)) => {
                    row.extend(v.iter().map(|x| format!("{x:.6e}")));
                    row.push(b.map_or(String::new(), |b| format!("{:.6e}", b.0)));
                    row.push(b.map_or(String::new(), |b| format!("{:.6e}", b.1)));
                    md += &format!(
                        " {} ± {} | {} ± {} | {} ± {} |",
                        pct(Some(v[0])),
                        pct(Some(v[1])),
                        pct(Some(v[2])),
                        pct(Some(v[3])),
                        pct(b.map(|b| b.0)),
                        pct(b.map(|b| b.1))
                    );
                }
                None => {
                    row.extend((0..6).map(|_| String::new()));
                    md += " | | |";
                }
            }
        }
        tab.push(row);
        println!("{md}");
    }
    fvk_sce::output::write_file(
        std::path::Path::new("docs/data/closures_vs_n.csv"),
        &tab.csv(),
    )
    .unwrap();
    // Two panels, the disk: the band 2–3's miss and the rms over |n| ≥ 2, against N.
    let mut panels = Vec::new();
    for (title, which) in [
        ("disk: the band 2 ≤ |n| < 3, S_pred/S_sim − 1", 0),
        ("disk: rms of S_pred/S_sim − 1 over |n| ≥ 2", 1),
    ] {
        let (mut series, mut bars) = (Vec::new(), Vec::new());
        for (k, g) in [0.0, 0.1, 1.0].into_iter().enumerate() {
            let color = k + 1;
            for (ci, closure) in CLOSURES.iter().enumerate() {
                let pts: Vec<(f64, f64, f64)> = cells
                    .iter()
                    .filter(|c| c.modes == "disk" && c.g == g)
                    .filter_map(|c| {
                        let (s, b) = c.stats[ci]?;
                        let (v, e) = if which == 0 { b? } else { (s[2], s[3]) };
                        Some((c.n as f64, 100.0 * v, 100.0 * e))
                    })
                    .collect();
                if pts.is_empty() {
                    continue;
                }
                series.push(Series {
                    label: format!("g = {g}, {closure}"),
                    points: pts.iter().map(|p| (p.0, p.1)).collect(),
                    style: [Style::LineCircles, Style::Dashed, Style::Crosses][ci],
                    color,
                });
                bars.push((color, pts));
            }
        }
        panels.push(LineChart {
            title: title.into(),
            x_label: "N".into(),
            y_label: "miss (%)".into(),
            // Room on the right for the legend, clear of the data (N ≤ 24).
            x_range: (0.0, 42.0),
            y_range: if which == 0 {
                (-35.0, 5.0)
            } else {
                (0.0, 30.0)
            },
            series,
            vlines: vec![],
            error_bars: bars,
            legend: LegendPos::UpperRight,
            x_log: false,
            y_log: false,
        });
    }
    let svg = LineChart::render_panels(&panels, 2).unwrap();
    fvk_sce::output::write_file(std::path::Path::new("docs/figures/closures_vs_n.svg"), &svg)
        .unwrap();
}
