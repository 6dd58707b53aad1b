//! The binary as a user drives it: JSON documents, tables, files, and one-line errors with exit
//! code 2 for bad input.

mod common;

use common::{fvk, json_of, merged, refuses, svg_with, temp_dir};
use serde_json::Value;

#[test]
fn ab_json_has_the_documented_shape() {
    let v = json_of(&["ab", "--g", "0", "0.1", "0.5", "0.9", "--json"]);
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 4);
    for key in ["g", "A", "B", "A_series", "B_series", "A_alone"] {
        assert!(pts[0][key].is_f64(), "missing {key}");
    }
    assert_eq!(v["series_order"], 4);
    let g_fold = v["g_fold"].as_f64().unwrap();
    assert!((g_fold - 0.912).abs() < 5e-4);
    // The roots satisfy both equations.
    for p in pts {
        let (a, b, g) = (
            p["A"].as_f64().unwrap(),
            p["B"].as_f64().unwrap(),
            p["g"].as_f64().unwrap(),
        );
        let r = fvk_sce::ab::residual(a, b, g);
        assert!(r[0].abs().max(r[1].abs()) < 1e-14);
    }
}

#[test]
fn ab_prints_a_table_and_writes_csv() {
    let dir = temp_dir("cli");
    let csv = dir.join("t.csv");
    let out = fvk()
        .args([
            "ab", "--from", "0", "--to", "0.1", "--step", "0.05", "--csv",
        ])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("A_alone") && text.contains("0.13741176714"));
    let body = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = body.lines().collect();
    assert_eq!(lines[0], "g,A,B,A_series,B_series,A_alone");
    assert_eq!(lines.len(), 4, "0, 0.05, 0.1 and a header");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn ab_refuses_bad_couplings_and_ranges() {
    refuses(&["ab", "--g", "0.95"], &["--g", "fold", "0.91196"]);
    refuses(&["ab", "--g", "-0.6"], &["--g", "fold", "-0.5593"]);
    refuses(&["ab", "--g", "NaN"], &["--g", "finite"]);
    refuses(&["ab", "--g", "inf"], &["--g"]);
    refuses(&["ab", "--g", "-inf"], &["--g"]);
    refuses(
        &["ab", "--from", "0.5", "--to", "0.1", "--step", "0.1"],
        &["--to", "empty"],
    );
    refuses(
        &["ab", "--from", "0", "--to", "0.5", "--step", "0"],
        &["--step", "> 0"],
    );
    refuses(
        &["ab", "--from", "0", "--to", "0.5", "--step", "-0.1"],
        &["--step"],
    );
    refuses(
        &["ab", "--from", "0", "--to", "0.5", "--step", "1e-12"],
        &["--step", "points"],
    );
    refuses(
        &["ab", "--from", "0", "--to", "1", "--step", "0.1"],
        &["--to = 1", "0.9119"],
    );
    refuses(
        &["ab", "--g", "0.1", "--order", "0"],
        &["--order", "1 <= order"],
    );
    refuses(&["ab"], &["--g"]);
    refuses(&["ab", "--g", "abc"], &["abc"]);
    refuses(&["ab", "--from", "0"], &["--to"]);
}

#[test]
fn fold_json_gives_both_ends() {
    let v = json_of(&["fold", "--json"]);
    let g = v["g_fold"].as_f64().unwrap();
    let (a, b) = (v["A"].as_f64().unwrap(), v["B"].as_f64().unwrap());
    assert!((g - 0.912).abs() < 5e-4);
    let r = fvk_sce::ab::residual(a, b, g);
    assert!(r[0].abs().max(r[1].abs()) < 1e-14);
    assert!(fvk_sce::ab::derivatives(a, b, g).det.abs() < 1e-12);
    let gn = v["g_end_negative"].as_f64().unwrap();
    assert!(gn < -0.5 && gn > -0.6);
}

#[test]
fn series_json_has_k_plus_one_coefficients_and_a_radius() {
    let v = json_of(&["series", "--order", "60", "--json"]);
    assert_eq!(v["A"].as_array().unwrap().len(), 61);
    assert_eq!(v["B"].as_array().unwrap().len(), 61);
    let r = v["radius"].as_f64().unwrap();
    assert!((r - 0.5593).abs() < 1e-3, "radius {r}");
    let a1 = v["A"][1].as_f64().unwrap();
    assert!((a1 - 0.336).abs() < 5e-4);
}

#[test]
fn series_refuses_orders_outside_its_range() {
    refuses(&["series", "--order", "0"], &["--order", "1000"]);
    refuses(&["series", "--order", "1001"], &["--order", "1000"]);
    refuses(&["series", "--order", "-3"], &["-3"]);
}

#[test]
fn series_help_says_where_the_series_can_be_trusted() {
    let out = fvk().args(["series", "--help"]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("trusted") && text.contains("radius"));
}

#[test]
fn coupling_of_the_papers_steel_sheet_is_about_a_tenth() {
    let v = json_of(&[
        "g",
        "--thickness",
        "0.5e-3",
        "--young",
        "200e9",
        "--density",
        "8e3",
        "--damping-rate",
        "5",
        "--noise",
        "5e-3",
        "--json",
    ]);
    let g = v["g"].as_f64().unwrap();
    // By hand: α = ρhγ = 20, g = (2π/12)·√(20 · (5e-4)⁵ · 2e11 / 5e-3) = (π/6)·√0.025.
    let by_hand = std::f64::consts::PI / 6.0 * 0.025f64.sqrt();
    assert!(((g - by_hand) / by_hand).abs() < 1e-14, "{g} vs {by_hand}");
    assert!(g > 0.05 && g < 0.2, "the paper's g ~ 0.1");
    let v2 = json_of(&[
        "g",
        "--thickness",
        "0.5e-3",
        "--young",
        "200e9",
        "--friction",
        "20",
        "--noise",
        "5e-3",
        "--json",
    ]);
    assert!((v2["g"].as_f64().unwrap() - g).abs() < 1e-15);
}

#[test]
fn coupling_refuses_unphysical_constants() {
    let base = [
        "g",
        "--young",
        "2e11",
        "--friction",
        "20",
        "--noise",
        "5e-3",
    ];
    let with = |extra: &[&'static str]| {
        let mut v: Vec<&str> = base.to_vec();
        v.extend_from_slice(extra);
        v
    };
    refuses(
        &with(&["--thickness", "-1e-3"]),
        &["--thickness", "positive"],
    );
    refuses(&with(&["--thickness", "nan"]), &["--thickness"]);
    refuses(
        &[
            "g",
            "--thickness",
            "1e-3",
            "--young",
            "2e11",
            "--friction",
            "20",
            "--noise",
            "-5",
        ],
        &["--noise", "positive"],
    );
    refuses(
        &with(&["--thickness", "1e-3", "--poisson", "0.7"]),
        &["--poisson", "0.5"],
    );
    refuses(
        &[
            "g",
            "--thickness",
            "1e-3",
            "--young",
            "2e11",
            "--noise",
            "5e-3",
        ],
        &["friction"],
    );
}

#[test]
fn plot_ab_writes_an_svg_with_labelled_axes_and_legend() {
    let dir = temp_dir("plot");
    svg_with(
        &["plot", "ab", "--points", "50", "--out"],
        &dir.join("ab.svg"),
        &[
            "A and B as functions of g",
            "A(g), roots",
            "B(g), roots",
            "series, order 4",
            "series, order 60",
            "fold",
        ],
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn report_renders_the_selected_scenes_with_labelled_figures() {
    let dir = temp_dir("report");
    let v = json_of(&[
        "report",
        "--out",
        dir.to_str().unwrap(),
        "--only",
        "ab,structure-theory,ode,continuum-error,lattice,lattice-ab,work-precision",
        "--json",
    ]);
    let scenes = v["scenes"].as_array().unwrap();
    assert_eq!(scenes.len(), 7);
    assert!(scenes.iter().all(|s| s["error"].is_null()));
    let csv = std::fs::read_to_string(dir.join("ab_table.csv")).unwrap();
    assert_eq!(
        csv.lines().count(),
        93,
        "g = 0, 0.01, ..., 0.91 and a header"
    );
    // Every SVG has a title, axis labels and at least one legend entry.
    let mut svgs = 0;
    for s in scenes {
        for f in s["files"].as_array().unwrap() {
            let f = f.as_str().unwrap();
            if !f.ends_with(".svg") {
                continue;
            }
            svgs += 1;
            let body = std::fs::read_to_string(dir.join(f)).unwrap();
            assert!(
                body.starts_with("<svg") && body.trim_end().ends_with("</svg>"),
                "{f}"
            );
            assert!(body.matches("<text").count() >= 5, "{f} has too few labels");
        }
    }
    assert!(svgs >= 10, "{svgs} figures");
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(md.contains("![ab.svg](ab.svg)") && md.contains("0.91196937"));
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert!((summary["scenes"][0]["numbers"]["g_fold"].as_f64().unwrap() - 0.912).abs() < 5e-4);
    refuses(
        &["report", "--only", "ab,nonsense"],
        &["--only", "nonsense"],
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn report_help_names_every_scene_the_report_renders() {
    let out = fvk().args(["report", "--help"]).output().unwrap();
    assert!(out.status.success());
    // clap wraps long help lines: read the list with the whitespace taken out.
    let help = String::from_utf8_lossy(&out.stdout).replace(['\n', ' '], "");
    let list = help
        .split_once("comma-separated:")
        .and_then(|(_, rest)| rest.split_once("--quick"))
        .map(|(list, _)| list)
        .expect("--only lists the scenes");
    let listed: Vec<&str> = list.split(',').collect();
    assert_eq!(listed, fvk_sce::report::SCENES, "report --help --only");
}

#[test]
fn continuum_json_has_the_documented_shape() {
    let v = json_of(&["continuum", "--g", "0.1", "--points", "20", "--json"]);
    for key in [
        "g",
        "cutoff",
        "gamma_at_cutoff",
        "points",
        "max_rel_err",
        "seconds",
    ] {
        assert!(!v[key].is_null(), "missing {key}");
    }
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 20);
    for key in [
        "q",
        "exact",
        "shoot_q",
        "shoot_log",
        "two_point",
        "two_point_series",
        "small_q",
    ] {
        assert!(pts[19][key].is_f64(), "missing points[].{key}");
    }
    // Γ(Λ) at g = 0.1 from the closed form, (√3/4)/erfcx(4g/√(3π)), against the stable shot.
    let exact = v["gamma_at_cutoff"].as_f64().unwrap();
    let shot = pts[19]["shoot_log"].as_f64().unwrap();
    assert!(((shot - exact) / exact).abs() < 1e-9);
    assert!(v["max_rel_err"]["shoot_log"].as_f64().unwrap() < 1e-9);
    assert!(v["seconds"]["shoot_q"].as_f64().unwrap() >= 0.0);
}

#[test]
fn continuum_leaves_out_methods_not_asked_for() {
    let v = json_of(&[
        "continuum",
        "--g",
        "0.5",
        "--points",
        "5",
        "--method",
        "exact",
        "--json",
    ]);
    assert!(v["seconds"].get("shoot_q").is_none() && v["seconds"].get("shoot_log").is_none());
    assert!(v["points"][0].get("shoot_q").is_none());
    assert!(v["max_rel_err"].get("shoot_log").is_none());
    let v = json_of(&[
        "continuum",
        "--g",
        "0.5",
        "--points",
        "5",
        "--method",
        "shoot-log",
        "--json",
    ]);
    assert!(v["seconds"].get("shoot_q").is_none() && v["seconds"]["shoot_log"].is_f64());
    // Beyond the fold the two-point form with roots does not exist.
    let v = json_of(&[
        "continuum",
        "--g",
        "2",
        "--points",
        "5",
        "--method",
        "exact",
        "--json",
    ]);
    assert!(v["points"][0]["two_point"].is_null());
}

#[test]
fn continuum_prints_a_table() {
    let out = fvk()
        .args(["continuum", "--g", "0.1", "--points", "10"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("max relative error") && text.contains("shoot_log"));
}

#[test]
fn continuum_refuses_bad_input() {
    refuses(&["continuum", "--g", "-0.1"], &["--g", ">= 0"]);
    refuses(&["continuum", "--g", "nan"], &["--g"]);
    refuses(&["continuum", "--g", "inf"], &["--g"]);
    refuses(
        &["continuum", "--g", "0.1", "--cutoff", "0"],
        &["--cutoff", "> 0"],
    );
    refuses(
        &["continuum", "--g", "0.1", "--cutoff", "-2"],
        &["--cutoff"],
    );
    refuses(&["continuum", "--g", "0.1", "--q-min", "0"], &["--q-min"]);
    refuses(
        &["continuum", "--g", "0.1", "--q-min", "1"],
        &["--q-min", "cutoff"],
    );
    refuses(
        &["continuum", "--g", "0.1", "--q-min", "-1e-3"],
        &["--q-min"],
    );
    refuses(
        &["continuum", "--g", "0.1", "--points", "1"],
        &["--points", "2"],
    );
    refuses(&["continuum", "--g", "0.1", "--tol", "0"], &["--tol"]);
    refuses(&["continuum", "--g", "0.1", "--tol", "-1"], &["--tol"]);
    refuses(
        &["continuum", "--g", "0.1", "--method", "euler"],
        &["euler"],
    );
}

#[test]
fn continuum_too_tight_a_tolerance_is_refused_with_its_range() {
    // Below 1e-14 the shooting function's rounding exceeds the tolerance: refused before
    // any solve, as the help's range says.
    refuses(
        &[
            "continuum",
            "--g",
            "0.1",
            "--points",
            "5",
            "--tol",
            "1e-17",
            "--method",
            "shoot-log",
        ],
        &["invalid --tol = 1e-17: must satisfy 1e-14 <= tol < 1"],
    );
}

#[test]
fn plot_ode_and_continuum_error_write_labelled_svgs() {
    let dir = temp_dir("plot2");
    svg_with(
        &["plot", "ode", "--points", "40", "--out"],
        &dir.join("ode.svg"),
        &[
            "Numerical solutions of eq. (ODE) and the theory",
            "ODE (shooting), g = 0.1",
            "ODE (shooting), g = 1",
            "q / Λ",
            "Γ(q)",
        ],
    );
    let body = svg_with(
        &["plot", "continuum-error", "--g", "0", "0.5", "--out"],
        &dir.join("err.svg"),
        &[
            "two-point, (A, B) roots",
            "small-q form, A alone",
            "relative error",
        ],
    );
    assert_eq!(
        body.matches("error against the exact Γ(q), g = ").count(),
        2
    );
    refuses(&["plot", "ode", "--g", "-1"], &["--g"]);
    refuses(&["plot", "continuum-error", "--q-min", "2"], &["--q-min"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn lattice_json_has_the_documented_shape() {
    let v = json_of(&["lattice", "--g", "0.1", "--n", "6", "--json"]);
    for key in [
        "g",
        "n",
        "modes",
        "n_max",
        "sweeps",
        "residual",
        "seconds",
        "gamma",
        "angles",
        "max_rel_dev",
    ] {
        assert!(!v[key].is_null(), "missing {key}");
    }
    assert_eq!(v["modes"], "square");
    let gamma = v["gamma"].as_array().unwrap();
    assert_eq!(gamma.len(), 13);
    assert_eq!(gamma[6][6], 0.0, "the zero mode is not in the set");
    // gamma[N+nx][N+ny]: Γ(1,0) = Γ(0,1) = Γ(−1,0).
    let g10 = gamma[7][6].as_f64().unwrap();
    assert!((gamma[6][7].as_f64().unwrap() / g10 - 1.0).abs() < 1e-12);
    assert!((gamma[5][6].as_f64().unwrap() / g10 - 1.0).abs() < 1e-12);
    let angles = v["angles"].as_array().unwrap();
    assert_eq!(angles.len(), 4);
    for key in [
        "degrees",
        "modes",
        "n",
        "S",
        "S_continuum",
        "rel_dev",
        "fit",
    ] {
        assert!(!angles[1][key].is_null(), "missing angles[].{key}");
    }
    assert!(angles[0]["fit"]["A"].is_f64() && angles[0]["fit"]["B"].is_f64());
    let v = json_of(&[
        "lattice", "--g", "0.1", "--n", "6", "--modes", "disk", "--json",
    ]);
    assert_eq!(v["modes"], "disk");
    assert_eq!(v["gamma"][0][0], 0.0, "corners are outside the disk");
}

#[test]
fn lattice_prints_a_table_and_writes_csv() {
    let dir = temp_dir("lat");
    let csv = dir.join("l.csv");
    let out = fvk()
        .args(["lattice", "--g", "0.1", "--n", "4", "--csv"])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("f(theta)"));
    let body = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(
        body.lines().count(),
        81,
        "80 modes of [-4,4]^2 without 0, and a header"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn lattice_refuses_bad_input() {
    refuses(&["lattice", "--g", "0.1", "--n", "0"], &["--n", "1 <= n"]);
    refuses(&["lattice", "--g", "-1", "--n", "4"], &["--g", ">= 0"]);
    refuses(&["lattice", "--g", "nan", "--n", "4"], &["--g"]);
    refuses(
        &["lattice", "--g", "0.1", "--n", "4", "--tol", "0"],
        &["--tol"],
    );
    refuses(
        &["lattice", "--g", "0.1", "--n", "4", "--tol", "-1e-3"],
        &["--tol"],
    );
    refuses(&["lattice", "--g", "0.1", "--n", "12000"], &["--n", "GiB"]);
    refuses(
        &["lattice", "--g", "1e300", "--n", "10"],
        &["--g", "0 <= g <= 1e150"],
    );
    refuses(
        &["lattice", "--g", "0.1", "--n", "4", "--modes", "hexagon"],
        &["hexagon"],
    );
}

#[test]
fn lattice_plots_are_written_with_their_labels() {
    let dir = temp_dir("lplot");
    svg_with(
        &["plot", "lattice-heatmap", "--n", "6", "--out"],
        &dir.join("hm.svg"),
        &["continuum", "n_x", "ratio"],
    );
    svg_with(
        &[
            "plot",
            "lattice-rays",
            "--n",
            "6",
            "--modes",
            "disk",
            "--out",
        ],
        &dir.join("rays.svg"),
        &[
            "lattice SCE, 0°",
            "lattice SCE, 15°",
            "lattice SCE, 30°",
            "lattice SCE, 45°",
        ],
    );
    svg_with(
        &["plot", "lattice-ab", "--n", "5", "--g", "0", "0.5", "--out"],
        &dir.join("lab.svg"),
        &["A(g), branch roots", "B(g), branch roots"],
    );
    refuses(&["plot", "lattice-ab", "--n", "2"], &["--n"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn simulate_json_has_the_documented_shape() {
    let v = json_of(&[
        "simulate", "--g", "0.5", "--n", "3", "--dt", "1e-3", "--steps", "2000", "--runs", "2",
        "--json",
    ]);
    for key in [
        "g",
        "n",
        "dt",
        "steps",
        "burn_in",
        "runs",
        "seed",
        "integrator",
        "linear",
        "steps_per_second",
        "S",
        "S_err",
        "angles",
    ] {
        assert!(!v[key].is_null(), "missing {key}");
    }
    assert_eq!(v["S"].as_array().unwrap().len(), 7);
    assert_eq!(v["S"][3][3], 0.0, "the zero mode is not simulated");
    let ray = &v["angles"][0];
    for key in ["degrees", "n", "S", "S_err", "S_sce", "fit"] {
        assert!(!ray[key].is_null(), "missing angles[].{key}");
    }
    for key in ["A", "A_err", "B", "B_err", "rms", "dof"] {
        assert!(!ray["fit"][key].is_null(), "missing angles[].fit.{key}");
    }
    assert!(v["burn_in"].as_u64().unwrap() < 2000);
    // Errors between the 2 runs, 1 degree of freedom, said next to them.
    assert_eq!(v["dof"], 1);
    assert_eq!(ray["fit"]["dof"], 1);
    assert_eq!(v["error_units"], "runs");
    let bands = v["bands"].as_array().unwrap();
    assert!(!bands.is_empty());
    for b in bands {
        for key in [
            "n_lo",
            "n_hi",
            "excess",
            "excess_err",
            "phi",
            "orbits",
            "dof",
        ] {
            assert!(!b[key].is_null(), "missing bands[].{key}");
        }
    }
    assert_eq!(v["stationarity_dof"], 1);
    let p = v["stationarity_p"].as_f64().unwrap();
    assert!((0.0..=1.0).contains(&p));
}

#[test]
fn simulate_refuses_bad_input() {
    let base = ["simulate", "--g", "0.1", "--dt", "1e-6"];
    let with = |extra: &[&'static str]| {
        let mut v: Vec<&str> = base.to_vec();
        v.extend_from_slice(extra);
        v
    };
    refuses(&with(&["--n", "0", "--steps", "10"]), &["--n"]);
    refuses(&with(&["--n", "3", "--steps", "0"]), &["--steps"]);
    refuses(
        &with(&["--n", "3", "--steps", "10", "--burn-in", "10"]),
        &["--burn-in", "< --steps"],
    );
    refuses(
        &[
            "simulate", "--g", "0.1", "--dt", "0", "--n", "3", "--steps", "10",
        ],
        &["--dt", "> 0"],
    );
    refuses(
        &[
            "simulate", "--g", "0.1", "--dt", "-1e-3", "--n", "3", "--steps", "10",
        ],
        &["--dt"],
    );
    refuses(
        &[
            "simulate", "--g", "-0.1", "--dt", "1e-6", "--n", "3", "--steps", "10",
        ],
        &["--g"],
    );
    refuses(
        &[
            "simulate", "--g", "0", "--dt", "1e-3", "--n", "3", "--steps", "10", "--linear",
        ],
        &["--g", "linear"],
    );
}

#[test]
fn simulate_resume_refuses_corrupt_or_foreign_checkpoints_and_never_overwrites_them() {
    let dir = temp_dir("sim");
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.json");
    std::fs::write(&bad, "{ not json").unwrap();
    let args = [
        "simulate", "--g", "0.5", "--n", "2", "--dt", "1e-3", "--steps", "500", "--runs", "1",
    ];
    let mut v: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    v.extend([
        "--resume".into(),
        bad.display().to_string(),
        "--out".into(),
        bad.display().to_string(),
    ]);
    let out = fvk().args(&v).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--resume"));
    assert_eq!(
        std::fs::read_to_string(&bad).unwrap(),
        "{ not json",
        "corrupt file overwritten"
    );

    let ck = dir.join("ck.json");
    let mut v: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    v.extend(["--out".into(), ck.display().to_string(), "--json".into()]);
    let first = fvk().args(&v).output().unwrap();
    assert!(first.status.success());
    // Another dt: refused.
    let mut w: Vec<String> = v.clone();
    w[6] = "2e-3".into();
    w.extend(["--resume".into(), ck.display().to_string()]);
    let out = fvk().args(&w).output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Same configuration: the finished run resumes to the same statistics.
    let mut r = v.clone();
    r.extend(["--resume".into(), ck.display().to_string()]);
    let again = fvk().args(&r).output().unwrap();
    let a: Value = serde_json::from_slice(&first.stdout).unwrap();
    let b: Value = serde_json::from_slice(&again.stdout).unwrap();
    assert_eq!(a["S"], b["S"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_killed_simulation_resumes_to_the_uninterrupted_result() {
    let dir = temp_dir("kill");
    std::fs::create_dir_all(&dir).unwrap();
    let args = |out: &std::path::Path| {
        vec![
            "simulate".to_string(),
            "--g".into(),
            "0.3".into(),
            "--n".into(),
            "3".into(),
            "--dt".into(),
            "1e-4".into(),
            "--steps".into(),
            "200000".into(),
            "--runs".into(),
            "2".into(),
            "--checkpoint-every".into(),
            "5000".into(),
            "--json".into(),
            "--out".into(),
            out.display().to_string(),
        ]
    };
    let whole = dir.join("whole.json");
    let uninterrupted = fvk().args(args(&whole)).output().unwrap();
    assert!(uninterrupted.status.success());
    let part = dir.join("part.json");
    let mut child = std::process::Command::new(assert_cmd::cargo::cargo_bin("fvk-sce"))
        .args(args(&part))
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let t0 = std::time::Instant::now();
    while !part.exists() && t0.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    child.kill().ok();
    child.wait().ok();
    let mut r = args(&part);
    r.extend(["--resume".into(), part.display().to_string()]);
    let resumed = fvk().args(&r).output().unwrap();
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    let a: Value = serde_json::from_slice(&uninterrupted.stdout).unwrap();
    let b: Value = serde_json::from_slice(&resumed.stdout).unwrap();
    assert_eq!(a["S"], b["S"]);
    assert_eq!(a["S_err"], b["S_err"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn merge_of_array_jobs_equals_the_single_job() {
    let dir = temp_dir("merge");
    std::fs::create_dir_all(&dir).unwrap();
    let job = |runs: &str, first: &str, out: &std::path::Path| {
        let o = fvk()
            .args([
                "simulate",
                "--g",
                "0.4",
                "--n",
                "2",
                "--dt",
                "1e-3",
                "--steps",
                "800",
                "--burn-in",
                "100",
                "--runs",
                runs,
                "--first-run",
                first,
                "--json",
                "--out",
            ])
            .arg(out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        serde_json::from_slice::<Value>(&o.stdout).unwrap()
    };
    let whole = job("3", "0", &dir.join("whole.json"));
    job("2", "0", &dir.join("a.json"));
    job("1", "2", &dir.join("b.json"));
    let m = merged(
        &[dir.join("b.json"), dir.join("a.json")],
        &dir.join("all.json"),
    );
    assert_eq!(m["S"], whole["S"]);
    assert_eq!(m["S_err"], whole["S_err"]);
    assert_eq!(m["runs"], 3);
    refuses(
        &["merge", "/nonexistent.json", "--out", "/tmp/x.json"],
        &["invalid input /nonexistent.json: cannot be read"],
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_failing_scene_is_reported_and_the_others_are_still_written() {
    let dir = temp_dir("fail");
    // A directory where ab.svg should go makes the ab scene fail to write its figure.
    std::fs::create_dir_all(dir.join("ab.svg").join("blocker")).unwrap();
    let out = fvk()
        .args(["report", "--only", "ab,ode", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("1 of 2 scenes failed") && err.contains("ab"),
        "{err}"
    );
    assert!(
        dir.join("ode.svg").exists(),
        "the other scene was not written"
    );
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(md.contains("This scene failed") && md.contains("ode.svg"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn continuum_at_a_huge_coupling_reports_the_failed_solvers_and_prints_the_rest() {
    let v = json_of(&["continuum", "--g", "1e300", "--points", "5", "--json"]);
    let failed = v["failed"].as_array().unwrap();
    assert_eq!(failed.len(), 2);
    assert_eq!(failed[0]["method"], "shoot-q");
    assert!(failed[0]["why"]
        .as_str()
        .unwrap()
        .contains("no sign change"));
    assert!(v["gamma_at_cutoff"].as_f64().unwrap() > 9e299);
    let out = fvk()
        .args(["continuum", "--g", "1e300", "--points", "5"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("shoot_q failed") && text.contains("shoot_log failed"));
    // Asked for alone, the failing solver fails the command.
    let out = fvk()
        .args(["continuum", "--g", "1e300", "--method", "shoot-q"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
}

#[test]
fn simulate_dt_auto_is_set_by_the_nonlinear_part_of_the_lattice_sce() {
    // The advised step from the lattice's own output, a second route: c/max(Γ_n − g|n|⁴) with
    // c = 0.5 where max Γ_n ≥ 10× that, else 0.25, at most 0.25/Γ₁.
    let mut doubled = 0;
    for (g, modes) in [
        ("3", "square"),
        ("1", "square"),
        ("0.1", "disk"),
        ("0", "square"),
    ] {
        let lat = json_of(&["lattice", "--g", g, "--n", "4", "--modes", modes, "--json"]);
        let gf: f64 = g.parse().unwrap();
        let rows = lat["gamma"].as_array().unwrap();
        let (mut nl, mut gamma1, mut gmax) = (0.0f64, 0.0, 0.0f64);
        for (i, row) in rows.iter().enumerate() {
            for (j, v) in row.as_array().unwrap().iter().enumerate() {
                let (x, y) = (i as f64 - 4.0, j as f64 - 4.0);
                let gamma = v.as_f64().unwrap();
                if gamma > 0.0 {
                    nl = nl.max(gamma - gf * (x * x + y * y).powi(2));
                    gmax = gmax.max(gamma);
                }
                if (x, y) == (1.0, 0.0) {
                    gamma1 = gamma;
                }
            }
        }
        let c = if gmax >= 10.0 * nl { 0.5 } else { 0.25 };
        doubled += usize::from(c == 0.5);
        let want = (c / nl).min(0.25 / gamma1);
        let sim = json_of(&[
            "simulate",
            "--g",
            g,
            "--n",
            "4",
            "--modes",
            modes,
            "--dt",
            "auto",
            "--steps",
            "1200",
            "--runs",
            "2",
            "--integrator",
            "exp-lm",
            "--json",
        ]);
        let dt = sim["dt"].as_f64().unwrap();
        assert!(
            (dt / want - 1.0).abs() < 1e-9,
            "g = {g} {modes}: {dt} vs {want}"
        );
    }
    assert!(
        (1..4).contains(&doubled),
        "both regimes are exercised: {doubled}"
    );
    // Other integrators have no advised step (their linear part is not exact), nor has the
    // linear model.
    let base = [
        "simulate",
        "--g",
        "1",
        "--n",
        "4",
        "--dt",
        "auto",
        "--steps",
        "100",
        "--integrator",
    ];
    for integ in ["euler", "exp", "lm", "rock"] {
        let args: Vec<&str> = base.iter().copied().chain([integ]).collect();
        refuses(&args, &["dt", "auto", "exp-lm"]);
    }
    let args: Vec<&str> = base.iter().copied().chain(["exp-lm", "--linear"]).collect();
    refuses(&args, &["dt", "auto", "cubic model"]);
}
