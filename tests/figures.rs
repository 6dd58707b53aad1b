//! Every figure builder, rendered: the SVG must carry the chart's title, both axis labels and
//! one legend entry per labelled series (the count the chart declares), and be well formed.

use fvk_sce::ab::{AbFigure, Branch};
use fvk_sce::analysis::ode_figure::OdeFigure;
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
        assert!(
            svg.contains(&escape(label)),
            "no {label:?} in {:?}",
            chart.title
        );
    }
    let labelled: Vec<&String> = chart
        .series
        .iter()
        .map(|s| &s.label)
        .filter(|l| !l.is_empty())
        .collect();
    assert!(!labelled.is_empty(), "{:?} has no legend", chart.title);
    for l in &labelled {
        assert!(
            svg.contains(&escape(l)),
            "legend entry {l:?} missing in {:?}",
            chart.title
        );
    }
}

#[test]
fn ab_and_continuum_figures_carry_their_labels_and_series() {
    let branch = Branch::new().unwrap();
    check(&plot::ab_figure(
        &AbFigure::compute(&branch, 50, 4, 60).unwrap(),
    ));
    let theory = fvk_sce::theory::Theory::new().unwrap();
    let ode = OdeFigure::compute(&theory, &[0.0, 0.5], 30, 4).unwrap();
    let chart = plot::ode_figure(&ode);
    assert_eq!(
        chart.series.iter().filter(|s| !s.label.is_empty()).count(),
        3,
        "two g and the marker key"
    );
    check(&chart);
    use fvk_sce::analysis::continuum_errors::{compare, ErrorCurves};
    let cs = compare(&[0.0, 0.9], 1e-4, &theory).unwrap();
    let curves: Vec<ErrorCurves> = cs.iter().map(ErrorCurves::from_comparison).collect();
    let panels = plot::continuum_error_panels(&curves);
    assert_eq!(panels.len(), 2);
    for p in &panels {
        check(p);
    }
    assert!(
        LineChart::render_panels(&panels, 2)
            .unwrap()
            .matches("error against the exact")
            .count()
            == 2
    );
}

#[test]
fn lattice_figures_carry_their_labels_and_series() {
    let r = fvk_sce::analysis::lattice_report::run(
        &fvk_sce::model::Model::of(0.1, fvk_sce::modes::ModeKind::Square, 6).unwrap(),
        Default::default(),
    )
    .unwrap();
    let fig = fvk_sce::analysis::lattice_vs_continuum::LatticeFigure::from_report(&r);
    let rays = plot::lattice_rays(&fig);
    assert_eq!(
        rays.series.iter().filter(|s| !s.label.is_empty()).count(),
        6,
        "4 rays, continuum, fit key"
    );
    check(&rays);
    let hm = plot::lattice_heatmap(&fig).unwrap();
    assert!(hm.contains("n_x") && hm.contains("n_y") && hm.contains("ratio"));
    let scan = fvk_sce::analysis::lattice_report::ab_scan(
        &[0.0, 0.5],
        fvk_sce::modes::ModeKind::Square,
        5,
        &fvk_sce::theory::Theory::new().unwrap(),
    )
    .unwrap();
    for p in plot::lattice_ab_panels(&scan) {
        check(&p);
    }
}

#[test]
fn simulation_figures_carry_their_labels_series_and_error_bars() {
    use fvk_sce::analysis::simulation::SimResult;
    use fvk_sce::langevin::sim::{simulate, Integrator, Quiet, SimConfig};
    let cfg = SimConfig {
        g: 0.3,
        n: 3,
        modes: fvk_sce::modes::ModeKind::Square,
        dt: 1e-3,
        steps: 2_000,
        burn_in: 200,
        runs: 2,
        seed: 5,
        integrator: Integrator::Euler,
        linear: false,
        first_run: 0,
        sce_start: false,
        corr_lags: None,
        precision: Default::default(),
        noise: Default::default(),
    };
    let (ck, _) = simulate(&cfg, None, 1_000, &Quiet, &mut |_| Ok(())).unwrap();
    let r = SimResult::from_checkpoint(&ck, f64::NAN).unwrap();
    let fits = [fvk_sce::analysis::sim_vs_sce::fit_curves(&r)];
    let panels = plot::sim_structure_panels(std::slice::from_ref(&r), &fits);
    assert_eq!(
        panels[0].error_bars.len(),
        4,
        "one set of error bars per ray"
    );
    check(&panels[0]);
    let theory = fvk_sce::theory::Theory::new().unwrap();
    let ab = fvk_sce::analysis::sim_vs_sce::ab_theory_curve(std::slice::from_ref(&r), &theory);
    for p in plot::sim_ab_panels(std::slice::from_ref(&r), None, &ab) {
        check(&p);
    }
    // The closures against the simulation (report scene "screened"): one panel per result with
    // S_pred/S_sim of both closures; at g = 0.3 the screened S is above the first order's at
    // every ray point (Π > 0), so is its ratio, point by point.
    let rays = plot::screened_ray_panels(std::slice::from_ref(&r));
    assert_eq!(rays.len(), 1);
    check(&rays[0]);
    let by = |label: &str| {
        rays[0]
            .series
            .iter()
            .find(|s| s.label == label)
            .unwrap()
            .points
            .clone()
    };
    let (first, screened) = (by("first order"), by("screened"));
    assert_eq!(first.len(), screened.len());
    assert!(!first.is_empty());
    for (f, s) in first.iter().zip(&screened) {
        assert_eq!(f.0, s.0);
        assert!(
            s.1 > f.1,
            "|n| = {}: screened {} vs first {}",
            f.0,
            s.1,
            f.1
        );
    }
    let bands = plot::screened_band_chart(std::slice::from_ref(&r));
    check(&bands);
    assert_eq!(bands.error_bars.len(), 2, "first and screened bands");
}
