//! The thermal figures, rendered through `LineChart::render`: titles, axis labels and legend
//! entries present, the SVG well formed, and the data behind them saying what the figure claims
//! (the lattice's exponent between the regimes' values, the crossover where ζ = 3/4).

use fvk_sce::analysis::thermal::ThermalRegimes;
use fvk_sce::continuum::white::{universal_exponent, G_STAR};
use fvk_sce::modes::ModeKind;
use fvk_sce::output::plot::{self, LineChart};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('\'', "&apos;")
        .replace('"', "&quot;")
}

fn check(chart: &LineChart) {
    let svg = chart.render().unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert_eq!(svg.matches("<text").count(), svg.matches("</text>").count());
    for label in [&chart.title, &chart.x_label, &chart.y_label] {
        assert!(svg.contains(&escape(label)), "no {label:?}");
    }
    for s in chart.series.iter().filter(|s| !s.label.is_empty()) {
        assert!(
            svg.contains(&escape(&s.label)),
            "legend {:?} missing",
            s.label
        );
    }
}

#[test]
fn the_regimes_figure_renders_and_its_data_span_both_regimes() {
    let n_max = 16.0;
    let g_star = G_STAR / n_max;
    let r = ThermalRegimes::compute(&[0.001, g_star, 10.0], 16, ModeKind::Disk).unwrap();
    let panels = plot::thermal_regimes(&r);
    assert_eq!(panels.len(), 2);
    for p in &panels {
        check(p);
    }
    let bulk = |c: &fvk_sce::analysis::thermal::RegimeCurve| -> Vec<f64> {
        c.lattice
            .iter()
            .filter(|p| p.0 > 2.5 && p.0 < n_max / 2.0)
            .map(|p| p.1)
            .collect()
    };
    // g = 10: every mode linear (g|n| ≥ 10), ζ near 1 along the whole ray.
    assert!(r.curves[2].lattice.iter().all(|p| p.1 > 0.95));
    // g n_max = G*: the continuum is the scale-free A q³, ζ = 1/2 exactly, and the lattice's
    // bulk follows it.
    let scale_free = bulk(&r.curves[1]);
    assert!(!scale_free.is_empty());
    assert!(
        scale_free.iter().all(|z| (z - 0.5).abs() < 0.01),
        "{scale_free:?}"
    );
    // g = 0.001 (g n_max = 0.016 ≪ 1.3): nonlinear everywhere, but the cut-off bends the
    // exponent below 1/2, more the closer to n_max.
    let nl = bulk(&r.curves[0]);
    assert!(nl.iter().all(|z| *z < 0.5 && *z > 0.3), "{nl:?}");
    assert!(nl.windows(2).all(|w| w[1] < w[0]), "{nl:?}");
    // The crossover: the universal curve passes ζ = 3/4 there.
    let z = universal_exponent(r.crossover_gn);
    assert!((z - 3.5).abs() < 1e-9);
    assert!(r.crossover_gn > 0.5 && r.crossover_gn < 3.0);
}
