//! How the closures' miss grows with N, for both noises. Conserved noise: the validity map's
//! simulations (docs/data/validity_map.csv, N = 4, 8, 12, and docs/data/validity_map_large.csv, N = 16,
//! 20, 24: same columns), each band's excess x = S_sim/S_pred − 1 turned into the miss
//! S_pred/S_sim − 1 = 1/(1 + x) − 1 with error σ_x/(1 + x)². White noise: the closures against
//! the exact S of `sample` (docs/data/thermal_closures.csv, N = 4, 8, 12, and
//! docs/data/thermal_closures_large.csv, N = 16, 32), already S_pred/S_exact − 1.
//!
//! Per (noise, mode set, g, N), over the bands with |n| ≥ 2: the max |miss| with the error of
//! the band attaining it and the rms with its propagated error (bands taken as independent;
//! they share their cell's runs, so that error is a guide). Per band group followed across N —
//! a band at fixed |n|/N (the bands scaled with N) or at fixed |n| (1–2, 2–3) — the miss
//! fitted against 1/N and against ln N (`analysis::trend`, weights from the band errors),
//! with χ²/dof, the value at N = ∞ (1/N) and at N = 64 (both). Beside the fixed-|n|/N bands of
//! the disk the first-order continuum's miss: the lattice first order at that N against the
//! exact continuum (`LatticeProblem::continuum_gamma`), c = ⟨Γ_lattice/Γ_continuum⟩ − 1 over
//! the band's modes, so the continuum's S misses the simulation by about (1 + miss)(1 + c) − 1
//! (the band means of a product taken as the product of band means), fitted against 1/N too.
//! The square box has no such limit (its lattice tends to a square domain, not the
//! continuum's disk), so it gets none.
//!
//! Run: `cargo run --release --example miss_vs_n` (reads the four CSVs, a missing one is
//! skipped with a warning; a few seconds) → docs/data/miss_vs_n.csv (per N), docs/data/miss_vs_n_fits.csv
//! (per band group), docs/data/miss_vs_n_continuum.csv (c on the disk's scaled bands, N = 4 … 64),
//! docs/figures/miss_vs_n.svg, and the tables as markdown on stdout.

use fvk_sce::analysis::trend::{fit_trend, Law, TrendFit};
use fvk_sce::lattice::{sce_gamma, LatticeProblem};
use fvk_sce::model::{Model, Noise};
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::output::plot::{LegendPos, LineChart, Series, Style};
use fvk_sce::output::table::Table;

#[path = "common/map.rs"]
mod map;

/// One band of one cell, both closures' misses S_pred/S_ref − 1 with errors.
#[derive(Clone)]
struct Band {
    white: bool,
    modes: String,
    g: f64,
    n: usize,
    lo: f64,
    hi: f64,
    first: (f64, f64),
    screened: Option<(f64, f64)>,
}

impl Band {
    fn n_max(&self) -> f64 {
        if self.modes == "disk" {
            self.n as f64
        } else {
            self.n as f64 * 2f64.sqrt()
        }
    }
    /// The band's middle over n_max (the last band's upper edge is n_max).
    fn q(&self) -> f64 {
        0.5 * (self.lo + self.hi.min(self.n_max())) / self.n_max()
    }
}

fn columns(path: &str) -> Option<(Vec<String>, Vec<Vec<String>>)> {
    let text = match std::fs::read_to_string(path) {
        Ok(t) => t,
        Err(e) => {
            eprintln!("skipping {path}: {e}");
            return None;
        }
    };
    let mut lines = text.lines();
    let head = lines.next()?.split(',').map(str::to_string).collect();
    let rows = lines
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    Some((head, rows))
}

/// The validity map's bands (conserved noise), misses from the excesses.
fn read_map(path: &str, out: &mut Vec<Band>) {
    let bands = match map::read_map(path) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("skipping {path}: {e}");
            return;
        }
    };
    out.extend(bands.into_iter().map(|b| Band {
        white: false,
        modes: b.modes,
        g: b.g,
        n: b.n,
        lo: b.n_lo,
        hi: b.n_hi,
        first: map::miss(b.first),
        screened: b.screened.map(map::miss),
    }));
}

/// The thermal closures' bands (white noise, square box), the "all" rows left out.
fn read_thermal(path: &str, out: &mut Vec<Band>) {
    let Some((head, rows)) = columns(path) else {
        return;
    };
    let c = |name: &str| head.iter().position(|h| h == name).unwrap();
    let [cg, cn, clo, chi, cf, cfe, cs, cse] = [
        "g",
        "n",
        "band_lo",
        "band_hi",
        "first_miss",
        "first_err",
        "screened_miss",
        "screened_err",
    ]
    .map(c);
    for f in rows {
        let num = |k: usize| f[k].parse::<f64>().ok();
        let Some(hi) = num(chi) else {
            continue; // the row over all |n| ≥ 2
        };
        out.push(Band {
            white: true,
            modes: "square".into(),
            g: num(cg).unwrap(),
            n: f[cn].parse().unwrap(),
            lo: num(clo).unwrap(),
            hi,
            first: (num(cf).unwrap(), num(cfe).unwrap()),
            screened: num(cs).zip(num(cse)),
        });
    }
}

/// max |m| with the error of its band, rms with its propagated error, largest band error, and
/// the index of the band attaining the max.
fn summary(v: &[(f64, f64)]) -> [f64; 6] {
    let k = v.len().max(1) as f64;
    let (mut max, mut max_err, mut worst, mut at) = (0.0f64, 0.0, 0.0f64, 0usize);
    for (i, &(m, e)) in v.iter().enumerate() {
        if m.abs() >= max {
            (max, max_err, at) = (m.abs(), e, i);
        }
        worst = worst.max(e);
    }
    let rms = (v.iter().map(|x| x.0 * x.0).sum::<f64>() / k).sqrt();
    let rms_err = v.iter().map(|x| (x.0 * x.1).powi(2)).sum::<f64>().sqrt() / (k * rms);
    [max, max_err, rms, rms_err, worst, at as f64]
}

/// The lattice first order against the continuum over a band: ⟨Γ_lattice/Γ_continuum⟩ − 1.
fn continuum_offset(b: &Band) -> Option<f64> {
    let kind = if b.modes == "disk" {
        ModeKind::Disk
    } else {
        ModeKind::Square
    };
    let ms = ModeSet::new(kind, b.n).ok()?;
    let noise = if b.white {
        Noise::White
    } else {
        Noise::Conserved
    };
    let model = Model::with_noise(b.g, ms.clone(), noise).ok()?;
    let lat = sce_gamma(&model).ok()?;
    let cont = LatticeProblem::continuum_gamma(&model);
    let last = (b.hi - b.n_max()).abs() < 1e-6;
    let (mut s, mut k) = (0.0, 0usize);
    for (x, y) in ms.modes() {
        let r = ((x * x + y * y) as f64).sqrt();
        if r >= b.lo - 1e-9 && (r < b.hi || last) {
            let i = ms.index(x, y);
            s += lat[i] / cont[i];
            k += 1;
        }
    }
    (k > 0).then(|| s / k as f64 - 1.0)
}

/// A band followed across N: fixed |n|/N (`scaled`) or fixed |n|.
struct Group {
    white: bool,
    modes: String,
    g: f64,
    scaled: bool,
    lo: f64,
    hi: f64,
    bands: Vec<Band>,
}

impl Group {
    /// "|n|/N 0.50–0.75" or "|n| 2–3", the bars escaped for a markdown table when `md`.
    fn label(&self, md: bool) -> String {
        let n = if md { "\\|n\\|" } else { "|n|" };
        if self.scaled {
            format!("{n}/N {:.2}–{:.2}", self.lo, self.hi)
        } else {
            format!("{n} {}–{}", self.lo, self.hi)
        }
    }
}

fn groups(bands: &[Band]) -> Vec<Group> {
    let mut out: Vec<Group> = Vec::new();
    let round = |v: f64| (v * 1000.0).round() / 1000.0;
    for b in bands.iter().filter(|b| b.lo >= 1.0 - 1e-9) {
        let n = b.n as f64;
        let mut keys = Vec::new();
        if b.hi <= 3.0 + 1e-9 {
            keys.push((false, b.lo, b.hi));
        }
        if b.lo >= 2.0 - 1e-9 {
            keys.push((true, round(b.lo / n), round(b.hi / n)));
        }
        for (scaled, lo, hi) in keys {
            match out.iter_mut().find(|g| {
                g.white == b.white
                    && g.modes == b.modes
                    && g.g == b.g
                    && g.scaled == scaled
                    && g.lo == lo
                    && g.hi == hi
            }) {
                Some(g) => g.bands.push(b.clone()),
                None => out.push(Group {
                    white: b.white,
                    modes: b.modes.clone(),
                    g: b.g,
                    scaled,
                    lo,
                    hi,
                    bands: vec![b.clone()],
                }),
            }
        }
    }
    out.retain(|g| g.bands.len() >= 3);
    out
}

/// The fits of one closure's miss over a group: 1/N at ∞, ln N at 64, and (with four N or
/// more) 1/N + 1/N² at ∞.
fn fits(ns: &[f64], m: &[(f64, f64)]) -> Option<Vec<TrendFit>> {
    let y: Vec<f64> = m.iter().map(|x| x.0).collect();
    let s: Vec<f64> = m.iter().map(|x| x.1).collect();
    let mut out = vec![
        fit_trend(Law::InverseN, ns, &y, &s, f64::INFINITY)?,
        fit_trend(Law::LnN, ns, &y, &s, 64.0)?,
    ];
    if ns.len() >= 4 {
        out.extend(fit_trend(Law::InverseN2, ns, &y, &s, f64::INFINITY));
    }
    Some(out)
}

/// "χ²/dof, value ± error" of a fit, or "" without it.
fn fit_cell(t: Option<&TrendFit>) -> String {
    t.map_or(String::new(), |t| {
        format!("{:.1}, {}", t.fit.chi2_per_dof(), pct(t.value, t.value_err))
    })
}

/// A band edge: up to two decimals, no trailing zeros.
fn edge(v: f64) -> String {
    let s = format!("{v:.2}");
    s.trim_end_matches('0').trim_end_matches('.').to_string()
}

fn pct(v: f64, e: f64) -> String {
    format!("{:+.1} ± {:.1}", 100.0 * v, 100.0 * e)
}

fn main() {
    let mut bands = Vec::new();
    read_map("docs/data/validity_map.csv", &mut bands);
    read_map("docs/data/validity_map_large.csv", &mut bands);
    read_thermal("docs/data/thermal_closures.csv", &mut bands);
    read_thermal("docs/data/thermal_closures_large.csv", &mut bands);

    // Per cell: max and rms over |n| ≥ 2.
    let mut cells: Vec<(bool, String, f64, usize)> = bands
        .iter()
        .map(|b| (b.white, b.modes.clone(), b.g, b.n))
        .collect();
    cells.sort_by(|a, b| {
        (a.0, &a.1)
            .cmp(&(b.0, &b.1))
            .then(a.2.total_cmp(&b.2))
            .then(a.3.cmp(&b.3))
    });
    cells.dedup();
    let mut tab = Table::new([
        "noise",
        "modes",
        "g",
        "n",
        "bands",
        "first_max",
        "first_max_err",
        "first_rms",
        "first_rms_err",
        "first_worst_err",
        "screened_max",
        "screened_max_err",
        "screened_rms",
        "screened_rms_err",
        "screened_worst_err",
        "max_band_lo",
        "max_band_hi",
        "all_bands_worst_err",
        "all_bands_worst_lo",
    ]);
    println!("| noise, modes | g | N | bands | first order: max | rms | screened: max | rms | band of the first order's max | largest band error, \\|n\\| ≥ 2 (first; screened) | largest, any band (first) |");
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    let mut per_cell = Vec::new();
    for (white, modes, g, n) in &cells {
        let sel: Vec<&Band> = bands
            .iter()
            .filter(|b| b.white == *white && &b.modes == modes && b.g == *g && b.n == *n)
            .filter(|b| b.lo >= 2.0 - 1e-9)
            .collect();
        let f = summary(&sel.iter().map(|b| b.first).collect::<Vec<_>>());
        let s = summary(&sel.iter().filter_map(|b| b.screened).collect::<Vec<_>>());
        let noise = if *white { "white" } else { "conserved" };
        let mut row = vec![
            noise.to_string(),
            modes.clone(),
            g.to_string(),
            n.to_string(),
            sel.len().to_string(),
        ];
        row.extend(f[..5].iter().chain(&s[..5]).map(|v| format!("{v:.6}")));
        let at = sel[f[5] as usize];
        // Every band, |n| < 2 included: the slowest modes' error.
        let all = bands
            .iter()
            .filter(|b| b.white == *white && &b.modes == modes && b.g == *g && b.n == *n)
            .max_by(|a, b| a.first.1.total_cmp(&b.first.1))
            .unwrap();
        row.extend([
            format!("{}", at.lo),
            format!("{:.3}", at.hi.min(at.n_max())),
            format!("{:.6}", all.first.1),
            format!("{}", all.lo),
        ]);
        tab.push(row);
        let shown = if *white {
            modes == "square"
        } else {
            modes == "disk" && [0.0, 0.1, 1.0].contains(g)
        };
        if shown {
            println!(
                "| {noise}, {modes} | {g} | {n} | {} | {:.1} ± {:.1} % | {:.1} ± {:.1} % | {:.1} ± {:.1} % | {:.1} ± {:.1} % | {}–{} | {:.2} %; {:.2} % | {:.1} % ({}–{}) |",
                sel.len(),
                100.0 * f[0],
                100.0 * f[1],
                100.0 * f[2],
                100.0 * f[3],
                100.0 * s[0],
                100.0 * s[1],
                100.0 * s[2],
                100.0 * s[3],
                edge(at.lo),
                edge(at.hi.min(at.n_max())),
                100.0 * f[4],
                100.0 * s[4],
                100.0 * all.first.1,
                edge(all.lo),
                edge(all.hi.min(all.n_max())),
            );
        }
        per_cell.push((*white, modes.clone(), *g, *n, f, s));
    }

    // Per band group: the trend against N.
    let groups = groups(&bands);
    let mut ftab = Table::new([
        "noise",
        "modes",
        "g",
        "group",
        "lo",
        "hi",
        "closure",
        "against",
        "ns",
        "law",
        "chi2_per_dof",
        "dof",
        "p_value",
        "at_n",
        "value",
        "value_err",
        "continuum_offset_per_n",
    ]);
    // (white, leading cells, miss per N, trailing cells) of the groups the tables show.
    type Printed = (bool, String, Vec<(usize, (f64, f64))>, String);
    let mut printed: Vec<Printed> = Vec::new();
    let mut drawn_fits = Vec::new();
    for gr in &groups {
        let ns: Vec<f64> = gr.bands.iter().map(|b| b.n as f64).collect();
        // The first-order continuum beside the lattice: only on the disk, whose continuum
        // limit is the isotropic cut-off the continuum theory has.
        let offsets: Option<Vec<f64>> = (gr.scaled && gr.modes == "disk")
            .then(|| gr.bands.iter().map(continuum_offset).collect())
            .flatten();
        let noise = if gr.white { "white" } else { "conserved" };
        for (closure, m) in [
            ("first", gr.bands.iter().map(|b| Some(b.first)).collect()),
            ("screened", gr.bands.iter().map(|b| b.screened).collect()),
        ] as [(&str, Vec<Option<(f64, f64)>>); 2]
        {
            let Some(m) = m.into_iter().collect::<Option<Vec<_>>>() else {
                continue;
            };
            let Some(f) = fits(&ns, &m) else { continue };
            let ns_text = ns
                .iter()
                .map(|n| n.to_string())
                .collect::<Vec<_>>()
                .join(" ");
            // The continuum's miss (1 + m)(1 + c) − 1, its error from m's.
            let cont = offsets
                .as_ref()
                .filter(|_| closure == "first")
                .and_then(|c| {
                    let mc: Vec<(f64, f64)> = m
                        .iter()
                        .zip(c)
                        .map(|(&(v, e), &c)| ((1.0 + v) * (1.0 + c) - 1.0, e * (1.0 + c)))
                        .collect();
                    fits(&ns, &mc).map(|t| (c.clone(), t))
                });
            let mut rows: Vec<(&str, &TrendFit)> = f.iter().map(|t| ("lattice", t)).collect();
            if let Some((_, t)) = &cont {
                rows.extend(t.iter().map(|t| ("continuum", t)));
            }
            for (against, t) in rows {
                ftab.push([
                    noise.to_string(),
                    gr.modes.clone(),
                    gr.g.to_string(),
                    if gr.scaled { "scaled" } else { "fixed_n" }.to_string(),
                    gr.lo.to_string(),
                    gr.hi.to_string(),
                    closure.to_string(),
                    against.to_string(),
                    ns_text.clone(),
                    t.law.name().to_string(),
                    format!("{:.3}", t.fit.chi2_per_dof()),
                    t.fit.dof.to_string(),
                    format!("{:.3e}", t.fit.p_value()),
                    t.n_at.to_string(),
                    format!("{:.6}", t.value),
                    format!("{:.6}", t.value_err),
                    cont.as_ref().map_or(String::new(), |(c, _)| {
                        c.iter()
                            .map(|v| format!("{v:.5}"))
                            .collect::<Vec<_>>()
                            .join(" ")
                    }),
                ]);
            }
            // The table shows the band groups the guide discusses; the CSV has every one.
            let shown = (gr.white && [0.01, 0.1].contains(&gr.g)
                || gr.modes == "disk" && [0.0, 0.1].contains(&gr.g))
                && (!gr.scaled && gr.lo == 2.0 || gr.scaled && gr.lo >= 0.3 && gr.lo <= 0.75);
            if shown {
                printed.push((
                    gr.white,
                    format!("| {} | {} | {closure} |", gr.g, gr.label(true)),
                    gr.bands
                        .iter()
                        .map(|b| b.n)
                        .zip(m.iter().copied())
                        .collect(),
                    format!(
                        " {} | {} | {} |",
                        fit_cell(f.first()),
                        fit_cell(f.get(2)),
                        fit_cell(f.get(1)),
                    ),
                ));
            }
            drawn_fits.push((gr, closure, ns.clone(), m.clone(), f));
        }
    }
    // One table per noise: the miss (%) at each N, then the fits (χ²/dof, extrapolation). The
    // leading cells sort as g, then the fixed-|n| band, the scaled bands, first before screened.
    printed.sort_by(|a, b| a.1.cmp(&b.1));
    for (white, title) in [
        (false, "conserved noise, disk"),
        (true, "white noise, square"),
    ] {
        let mut ns: Vec<usize> = bands
            .iter()
            .filter(|b| b.white == white && (white || b.modes == "disk"))
            .map(|b| b.n)
            .collect();
        ns.sort();
        ns.dedup();
        println!(
            "\n{title}, S_pred/S − 1 (%) by N; fits: χ²/dof, extrapolation (%)\n\n| g | band | closure | {} | 1/N: at N = ∞ | 1/N + 1/N²: at N = ∞ | ln N: at N = 64 |",
            ns.iter().map(|n| format!("N = {n}")).collect::<Vec<_>>().join(" | ")
        );
        println!("|---|---|---|{}---|---|---|", "---|".repeat(ns.len()));
        for (_, lead, m, trail) in printed.iter().filter(|p| p.0 == white) {
            let cells: Vec<String> = ns
                .iter()
                .map(|n| {
                    m.iter()
                        .find(|x| x.0 == *n)
                        .map_or(String::new(), |x| pct(x.1 .0, x.1 .1))
                })
                .collect();
            println!("{lead} {} |{trail}", cells.join(" | "));
        }
    }
    // The lattice first order against the continuum on the disk's scaled bands, beyond the
    // simulated N too: how fast the lattice's Γ reaches the continuum's at fixed |n|/N.
    let mut ctab = Table::new(["g", "n", "lo", "hi", "continuum_offset"]);
    let sizes = [4usize, 8, 12, 16, 20, 24, 32, 48, 64];
    println!(
        "\n| g | band |n|/N | {} |",
        sizes.map(|n| format!("N = {n}")).join(" | ")
    );
    println!("|---|---|{}", "---|".repeat(sizes.len()));
    for g in [0.0, 0.1, 1.0] {
        for (lo, hi) in [(0.3, 0.5), (0.5, 0.75), (0.75, 1.0)] {
            let mut cells = Vec::new();
            for n in sizes {
                let b = Band {
                    white: false,
                    modes: "disk".into(),
                    g,
                    n,
                    lo: lo * n as f64,
                    hi: if hi == 1.0 { n as f64 } else { hi * n as f64 },
                    first: (0.0, 0.0),
                    screened: None,
                };
                let c = if b.lo >= 3.0 - 1e-9 || lo >= 0.5 {
                    continuum_offset(&b)
                } else {
                    None
                };
                if let Some(c) = c {
                    ctab.push([
                        g.to_string(),
                        n.to_string(),
                        lo.to_string(),
                        hi.to_string(),
                        format!("{c:.6}"),
                    ]);
                }
                cells.push(c.map_or(String::new(), |c| format!("{:+.2} %", 100.0 * c)));
            }
            println!("| {g} | {lo}–{hi} | {} |", cells.join(" | "));
        }
    }
    std::fs::create_dir_all("docs/data").unwrap();
    std::fs::create_dir_all("docs/figures").unwrap();
    fvk_sce::output::write_file(std::path::Path::new("docs/data/miss_vs_n.csv"), &tab.csv())
        .unwrap();
    fvk_sce::output::write_file(
        std::path::Path::new("docs/data/miss_vs_n_continuum.csv"),
        &ctab.csv(),
    )
    .unwrap();
    fvk_sce::output::write_file(
        std::path::Path::new("docs/data/miss_vs_n_fits.csv"),
        &ftab.csv(),
    )
    .unwrap();
    let svg = LineChart::render_panels(&figure(&bands, &per_cell, &drawn_fits), 2).unwrap();
    fvk_sce::output::write_file(std::path::Path::new("docs/figures/miss_vs_n.svg"), &svg).unwrap();
    eprintln!(
        "wrote docs/data/miss_vs_n.csv, docs/data/miss_vs_n_fits.csv, docs/figures/miss_vs_n.svg"
    );
}

type CellRow = (bool, String, f64, usize, [f64; 6], [f64; 6]);
type Drawn<'a> = (&'a Group, &'a str, Vec<f64>, Vec<(f64, f64)>, Vec<TrendFit>);

/// The panels: miss per band against |n|/n_max per N (each noise and closure at its smallest
/// g), max and rms against N, and the scaled bands against 1/N with their 1/N fits.
fn figure(bands: &[Band], cells: &[CellRow], drawn: &[Drawn]) -> Vec<LineChart> {
    let mut panels = Vec::new();
    for (white, modes, g) in [(false, "disk", 0.0), (true, "square", 0.01)] {
        for screened in [false, true] {
            let mut ns: Vec<usize> = bands
                .iter()
                .filter(|b| b.white == white && b.modes == modes && b.g == g)
                .map(|b| b.n)
                .collect();
            ns.sort();
            ns.dedup();
            let mut series = Vec::new();
            let mut bars = Vec::new();
            for (k, &n) in ns.iter().enumerate() {
                let pts: Vec<(f64, f64, f64)> = bands
                    .iter()
                    .filter(|b| b.white == white && b.modes == modes && b.g == g && b.n == n)
                    .filter_map(|b| {
                        let m = if screened { b.screened? } else { b.first };
                        Some((b.q(), 100.0 * m.0, 100.0 * m.1))
                    })
                    .collect();
                series.push(Series {
                    label: format!("N = {n}"),
                    points: pts.iter().map(|p| (p.0, p.1)).collect(),
                    style: if k < 6 {
                        Style::LineCircles
                    } else {
                        Style::Dashed
                    },
                    color: k % 6,
                });
                bars.push((k % 6, pts));
            }
            let noise = if white { "white" } else { "conserved" };
            let closure = if screened { "screened" } else { "first order" };
            let (lo, hi) = match (white, screened) {
                (false, false) => (-40.0, 0.0),
                (false, true) => (-12.0, 4.0),
                (true, false) => (-55.0, 0.0),
                (true, true) => (-10.0, 1.0),
            };
            panels.push(LineChart {
                title: format!("{closure}, {noise} noise ({modes}), g = {g}"),
                x_label: "band middle |n|/n_max".into(),
                y_label: "S_pred/S − 1 (%)".into(),
                x_range: (0.0, 1.0),
                y_range: (lo, hi),
                series,
                vlines: vec![],
                error_bars: bars,
                legend: LegendPos::LowerRight,
                x_log: false,
                y_log: false,
            });
        }
    }
    // max and rms against N.
    let mut series = Vec::new();
    let mut bars = Vec::new();
    for (k, (white, modes, g, which, name)) in [
        (false, "disk", 0.0, 0, "conserved g = 0, first, max"),
        (false, "disk", 0.0, 2, "conserved g = 0, first, rms"),
        (true, "square", 0.01, 0, "white g = 0.01, first, max"),
        (true, "square", 0.01, 2, "white g = 0.01, first, rms"),
    ]
    .into_iter()
    .enumerate()
    {
        for screened in [false, true] {
            let pts: Vec<(f64, f64, f64)> = cells
                .iter()
                .filter(|c| c.0 == white && c.1 == modes && c.2 == g)
                .map(|c| {
                    let v = if screened { c.5 } else { c.4 };
                    (c.3 as f64, 100.0 * v[which], 100.0 * v[which + 1])
                })
                .collect();
            series.push(Series {
                label: if screened {
                    name.replace("first", "screened")
                } else {
                    name.to_string()
                },
                points: pts.iter().map(|p| (p.0, p.1)).collect(),
                style: if screened {
                    Style::Dashed
                } else {
                    Style::LineCircles
                },
                color: k + 1,
            });
            bars.push((k + 1, pts));
        }
    }
    panels.push(LineChart {
        title: "max and rms of |S_pred/S − 1| over |n| ≥ 2".into(),
        x_label: "N".into(),
        y_label: "miss (%)".into(),
        x_range: (0.0, 34.0),
        y_range: (0.0, 100.0),
        series,
        vlines: vec![],
        error_bars: bars,
        legend: LegendPos::UpperRight,
        x_log: false,
        y_log: false,
    });
    // The conserved disk at g = 0 against 1/N: the scaled bands with their 1/N lines (to the
    // limit at 1/N = 0), the band 2–3 with its ln N curve (to N = 64).
    let mut series = Vec::new();
    let mut bars = Vec::new();
    let mut k = 0;
    for (gr, closure, ns, m, f) in drawn {
        let wanted = gr.scaled && gr.lo >= 0.5 || !gr.scaled && gr.lo == 2.0;
        if gr.white || gr.modes != "disk" || gr.g != 0.0 || !wanted {
            continue;
        }
        k += 1;
        let pts: Vec<(f64, f64, f64)> = ns
            .iter()
            .zip(m)
            .map(|(n, v)| (1.0 / n, 100.0 * v.0, 100.0 * v.1))
            .collect();
        series.push(Series {
            label: format!("{closure}, {}", gr.label(false)),
            points: pts.iter().map(|p| (p.0, p.1)).collect(),
            style: if *closure == "first" {
                Style::Circles
            } else {
                Style::Crosses
            },
            color: k,
        });
        bars.push((k, pts));
        let c = &f[0].fit.coef;
        let curve: Vec<(f64, f64)> = if gr.scaled {
            bars.push((k, vec![(0.0, 100.0 * f[0].value, 100.0 * f[0].value_err)]));
            [0.0, 0.25]
                .iter()
                .map(|&x| (x, 100.0 * (c[0] + c[1] * x)))
                .collect()
        } else {
            let l = &f[1].fit.coef;
            (0..=40)
                .map(|i| 4.0 * 16f64.powf(i as f64 / 40.0))
                .map(|n| (1.0 / n, 100.0 * (l[0] + l[1] * n.ln())))
                .collect()
        };
        series.push(Series {
            label: String::new(),
            points: curve,
            style: Style::Dashed,
            color: k,
        });
    }
    panels.push(LineChart {
        title: "conserved disk, g = 0, against 1/N: fits dashed".into(),
        x_label: "1/N".into(),
        y_label: "S_pred/S − 1 (%)".into(),
        x_range: (0.0, 0.26),
        y_range: (-45.0, 40.0),
        series,
        vlines: vec![],
        error_bars: bars,
        legend: LegendPos::UpperRight,
        x_log: false,
        y_log: false,
    });
    panels
}
