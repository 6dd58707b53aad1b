//! `continuum --closure screened` from the command line: its JSON document, the first order's
//! exact column beside it, the options defined only for one closure, and bad d_c.

mod common;

use common::{fvk, json_of, refuses};

#[test]
fn the_screened_continuum_json_sits_beside_the_exact_first_order() {
    let v = json_of(&[
        "continuum",
        "--g",
        "0.1",
        "--closure",
        "screened",
        "--points",
        "12",
        "--json",
    ]);
    assert_eq!(v["closure"], "screened");
    assert_eq!(v["noise"], "conserved");
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 12);
    // The exact column is the first order's closed form at Λ (THEORY.md §3).
    let ex = fvk_sce::continuum::ExactGamma::new(0.1, 1.0);
    for p in pts {
        let q = p["q"].as_f64().unwrap();
        let (e, s) = (
            p["exact"].as_f64().unwrap(),
            p["screened"].as_f64().unwrap(),
        );
        assert!((e / ex.gamma(q) - 1.0).abs() < 1e-14);
        // Screening only softens the stress: Γ below the first order's everywhere.
        assert!(s < e && s > 0.0, "q = {q}: {s} against {e}");
    }
    // The first-order document names its closure too.
    let f = json_of(&["continuum", "--g", "0.1", "--points", "5", "--json"]);
    assert_eq!(f["closure"], "first");
}

#[test]
fn white_noise_with_two_components_has_the_scsa_exponent() {
    let v = json_of(&[
        "continuum",
        "--g",
        "0.1",
        "--closure",
        "screened",
        "--noise",
        "white",
        "--components",
        "2",
        "--points",
        "8",
        "--json",
    ]);
    // η(2) = 4/(2 + √16) = 2/3: Γ ~ q^{4 − η} at small q.
    let z = v["exponent_at_q_min"].as_f64().unwrap();
    assert!((z - (4.0 - 2.0 / 3.0)).abs() < 0.005, "{z}");
}

#[test]
fn options_of_the_screened_closure_are_refused_with_the_first_order() {
    refuses(
        &["continuum", "--g", "0", "--components", "2"],
        &["--components", "screened"],
    );
    refuses(
        &["continuum", "--g", "0", "--noise", "white"],
        &["--noise", "screened"],
    );
    refuses(
        &[
            "continuum",
            "--g",
            "0",
            "--closure",
            "screened",
            "--components",
            "0.5",
        ],
        &["--components", ">= 1"],
    );
}

#[test]
fn the_readable_table_names_the_closure() {
    let out = fvk()
        .args([
            "continuum",
            "--g",
            "0",
            "--closure",
            "screened",
            "--points",
            "4",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let s = String::from_utf8_lossy(&out.stdout);
    assert!(
        s.contains("closure = screened") && s.contains("screened/exact"),
        "{s}"
    );
}

#[test]
fn the_screened_continuum_carries_its_two_point_approximation() {
    let v = json_of(&[
        "continuum",
        "--g",
        "0.1",
        "--closure",
        "screened",
        "--points",
        "40",
        "--json",
    ]);
    let e = v["max_rel_err"]["screened_two_point"].as_f64().unwrap();
    let mut worst: f64 = 0.0;
    for p in v["points"].as_array().unwrap() {
        let (s, a) = (
            p["screened"].as_f64().unwrap(),
            p["screened_two_point"].as_f64().unwrap(),
        );
        worst = worst.max((a / s - 1.0).abs());
    }
    assert!((worst - e).abs() < 1e-15 && e < 0.06, "{worst} {e}");
    // White noise has no two-point form (its Γ is the SCSA's power law): null, not a number.
    let w = json_of(&[
        "continuum",
        "--g",
        "0.1",
        "--closure",
        "screened",
        "--noise",
        "white",
        "--points",
        "4",
        "--json",
    ]);
    assert!(w["max_rel_err"]["screened_two_point"].is_null());
    assert!(w["points"][0]["screened_two_point"].is_null());
}

#[test]
fn ab_with_the_screened_closure_gives_constants_the_fold_and_refuses_what_it_lacks() {
    let v = json_of(&["ab", "--closure", "screened", "--g", "0", "0.5", "--json"]);
    assert_eq!(v["closure"], "screened");
    let pts = v["points"].as_array().unwrap();
    assert_eq!(pts.len(), 2);
    for p in pts {
        assert!(p["max_rel_err"].as_f64().unwrap() < 0.06);
        // The first order's A, B beside them are its own branch's roots.
        let g = p["g"].as_f64().unwrap();
        let f = fvk_sce::ab::Branch::new().unwrap().solve(g).unwrap();
        assert_eq!(p["A_first"].as_f64().unwrap(), f.a);
    }
    let gf = v["fold"]["g"].as_f64().unwrap();
    assert!(gf > 0.5 && gf < 1.0);
    refuses(
        &["ab", "--closure", "screened", "--g", "2"],
        &["--g", "fold"],
    );
    refuses(
        &["ab", "--closure", "screened", "--g", "0", "--order", "6"],
        &["--order", "first"],
    );
    refuses(
        &["ab", "--g", "0", "--components", "2"],
        &["--components", "screened"],
    );
}

#[test]
fn the_screened_continuum_refuses_a_grid_deeper_than_its_bound() {
    use fvk_sce::continuum::screened_table::SCREENED_Q_MIN;
    // Its memory grows like ln²(Λ/q_min): a q_min below the bound is bad input, not a run.
    let below = format!("{:e}", SCREENED_Q_MIN / 10.0);
    refuses(
        &[
            "continuum",
            "--g",
            "0.1",
            "--closure",
            "screened",
            "--q-min",
            &below,
        ],
        &["--q-min", "1e-30"],
    );
    // The first order's exact solution has no such bound.
    let v = json_of(&[
        "continuum",
        "--g",
        "0.1",
        "--q-min",
        &below,
        "--points",
        "5",
        "--json",
    ]);
    assert_eq!(v["closure"], "first");
}
