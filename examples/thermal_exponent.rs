//! The thermal sheet's exponent on the lattice: the white-noise SCE solved large with
//! the first-order closure and the screened one (the lattice SCSA, THEORY.md §9–10) on the
//! square box, N = 64 … 512, and its local exponent η(|n|) = 4 + d ln S/d ln|n| along the 0°
//! ray (S ~ |n|^{−(4−η)}: THEORY.md §10's convention, η = 1 at first order, 0.821 in the
//! continuum SCSA, 0.795 ± 0.010 by Fourier Monte Carlo), at g = 0 and g = 1e-3.
//!
//! Why these g: the linear term takes over at g|n| ≈ 1 (the crossover of docs/benchmarks.md),
//! so the nonlinear range is |n| < n_max only while g·n_max ≲ 1; g = 1e-3 at N = 512 has
//! g·n_max = 0.72, near the first-order continuum's scale-free point G* = 0.94 where Γ = A q³
//! holds on all of [0, n_max]; g = 0 removes the linear term altogether, and what then bends
//! the exponent is the cut-off alone.
//!
//! Run: `cargo run --release --example thermal_exponent [-- --quick]` (full: about 6 CPU
//! minutes, most of it the screened N = 512 solves). Writes docs/thermal_exponent.{csv,svg} and
//! prints the CPU time (getrusage) of every solve and η at a few |n|.

use fvk_sce::analysis::thermal::ThermalExponent;
use fvk_sce::lattice::Closure;
use fvk_sce::modes::ModeKind;
use fvk_sce::sysinfo::cpu_seconds;

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let ns: &[usize] = if quick {
        &[32, 64]
    } else {
        &[64, 128, 256, 512]
    };
    let mut r = ThermalExponent::new(ModeKind::Square, 0.0);
    let mut csv = String::from("closure,g,n,g_nmax,abs_n,eta\n");
    println!("| closure | g | N | g·n_max | CPU s | η at \\|n\\| ≈ 2, 8, 32, N/4, N/2 |");
    println!("|---|---|---|---|---|---|");
    for &g in &[0.0, 1e-3] {
        for &n in ns {
            for closure in [Closure::First, Closure::Screened] {
                let t0 = cpu_seconds();
                r.add(g, n, closure).expect("the white lattice solves");
                let cpu = cpu_seconds() - t0;
                let c = r.curves.last().unwrap();
                let at = |x: f64| {
                    c.eta
                        .iter()
                        .min_by(|a, b| (a.0 - x).abs().total_cmp(&(b.0 - x).abs()))
                        .map(|p| format!("{:.3}", p.1))
                        .unwrap_or_default()
                };
                let nm = n as f64;
                println!(
                    "| {} | {g} | {n} | {:.3} | {cpu:.1} | {}, {}, {}, {}, {} |",
                    closure.name(),
                    c.g_nmax,
                    at(2.0),
                    at(8.0),
                    at(32.0),
                    at(nm / 4.0),
                    at(nm / 2.0)
                );
                for p in &c.eta {
                    csv.push_str(&format!(
                        "{},{g},{n},{},{},{}\n",
                        closure.name(),
                        c.g_nmax,
                        p.0,
                        p.1
                    ));
                }
            }
        }
    }
    let (csv_path, svg_path) = if quick {
        (
            "target/thermal_exponent_quick.csv",
            "target/thermal_exponent_quick.svg",
        )
    } else {
        (
            "docs/data/thermal_exponent.csv",
            "docs/figures/thermal_exponent.svg",
        )
    };
    fvk_sce::output::write_file(std::path::Path::new(csv_path), &csv).unwrap();
    // One panel per g, so the curves of one N family stay readable.
    let panels: Vec<_> = [0.0, 1e-3]
        .iter()
        .map(|&g| {
            let mut one = ThermalExponent::new(r.modes, r.degrees);
            one.curves = r.curves.iter().filter(|c| c.g == g).cloned().collect();
            let mut chart = fvk_sce::output::plot::thermal_exponent(&one);
            chart.title = format!("{}, g = {g}", chart.title);
            chart
        })
        .collect();
    let svg = fvk_sce::output::plot::LineChart::render_panels(&panels, 2).unwrap();
    fvk_sce::output::write_file(std::path::Path::new(svg_path), &svg).unwrap();
    eprintln!("wrote {csv_path}, {svg_path}");
}
