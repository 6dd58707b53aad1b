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

#[test]
fn local_eta_is_exact_on_power_laws() {
    // Γ = |n|³ is the first order's nonlinear law (η = 1), Γ = g|n|⁴ the linear one (η = 0):
    // the slope between any two ray points is then exact.
    use fvk_sce::analysis::thermal::local_eta;
    use fvk_sce::modes::ModeSet;
    let ms = ModeSet::new(ModeKind::Square, 9).unwrap();
    for (power, eta) in [(3.0, 1.0), (4.0, 0.0), (3.179, 0.821)] {
        let mut gamma = vec![0.0; ms.side() * ms.side()];
        for (x, y) in ms.modes() {
            gamma[ms.index(x, y)] = 0.3 * (((x * x + y * y) as f64).sqrt()).powf(power);
        }
        for deg in [0.0, 45.0] {
            let c = local_eta(&ms, &gamma, deg);
            assert!(c.len() >= 5);
            for p in &c {
                assert!((p.1 - eta).abs() < 1e-12, "power {power}, {deg}°: {p:?}");
            }
        }
    }
}

#[test]
fn the_screened_lattice_at_g_0_has_the_continuum_scsa_exponent_at_small_n() {
    // The continuum SCSA's η = 0.821 (Le Doussal & Radzihovsky) is a published number, not
    // ours; the first order's is 1 (Γ = A q³, continuum::white). At g = 0 the whole lattice is
    // nonlinear and only the cut-off bends the slope, so at |n| ≈ 2–4 of N = 48 both are near
    // their continuum values; near the cut-off they are not.
    use fvk_sce::analysis::thermal::{ThermalExponent, ETA_SCSA};
    use fvk_sce::lattice::Closure;
    let mut ex = ThermalExponent::new(ModeKind::Square, 0.0);
    ex.add(0.0, 48, Closure::First).unwrap();
    ex.add(0.0, 48, Closure::Screened).unwrap();
    let near = |k: usize, r: f64| {
        ex.curves[k]
            .eta
            .iter()
            .min_by(|a, b| (a.0 - r).abs().total_cmp(&(b.0 - r).abs()))
            .unwrap()
            .1
    };
    for r in [2.0, 4.0] {
        assert!(
            (near(0, r) - 1.0).abs() < 0.03,
            "first order at {r}: {}",
            near(0, r)
        );
        assert!(
            (near(1, r) - ETA_SCSA).abs() < 0.015,
            "screened at {r}: {}",
            near(1, r)
        );
    }
    // The screening lowers η everywhere along the ray.
    for (a, b) in ex.curves[0].eta.iter().zip(&ex.curves[1].eta) {
        assert!(b.1 < a.1, "{a:?} {b:?}");
    }
    let chart = plot::thermal_exponent(&ex);
    check(&chart);
}
