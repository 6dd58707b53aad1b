//! The dynamics and validity commands as a user drives them: `simulate --correlations`,
//! `plot dynamics`, `validity` (a tiny grid) and `validity --zero-d`, their JSON keys, files,
//! and one-line errors with exit code 2 for bad input.

mod common;

use common::{fvk, json_of, refuses};

fn tmp(name: &str) -> std::path::PathBuf {
    std::env::temp_dir().join(format!("fvk-cli-studies-{}-{name}", std::process::id()))
}

const SIM: [&str; 14] = [
    "simulate",
    "--g",
    "0.1",
    "--n",
    "3",
    "--dt",
    "1e-3",
    "--steps",
    "6000",
    "--runs",
    "2",
    "--integrator",
    "exp-lm",
    "--sce-start",
];

#[test]
fn simulate_with_correlations_reports_every_documented_key_per_ray_mode() {
    let mut args = SIM.to_vec();
    args.extend(["--correlations", "--json"]);
    let v = json_of(&args);
    let c = &v["correlations"];
    assert!(c["lags"].as_array().unwrap().len() > 20);
    let modes = c["modes"].as_array().unwrap();
    assert!(!modes.is_empty());
    for m in modes {
        for k in [
            "n",
            "abs_n",
            "angle",
            "C",
            "C_err",
            "gamma_sce",
            "gamma_screened",
            "gamma_initial",
            "gamma_half",
            "gamma_half_err",
            "tau",
            "tau_err",
            "nonexp",
            "nonexp_err",
        ] {
            assert!(m.get(k).is_some(), "mode lacks {k}: {m}");
        }
        assert_eq!(
            m["C"].as_array().unwrap().len(),
            c["lags"].as_array().unwrap().len()
        );
        // The screening lowers every rate at g = 0.1 (THEORY.md §9: Π > 0 shrinks the
        // self-energy's kernel), so Γ_screened < Γ_first mode by mode.
        let (gf, gs) = (
            m["gamma_sce"].as_f64().unwrap(),
            m["gamma_screened"].as_f64().unwrap(),
        );
        assert!(gs < gf && gs > 0.5 * gf, "{gs} vs {gf}");
    }
    // Without the flag the key is absent.
    let mut plain = SIM.to_vec();
    plain.push("--json");
    let p = json_of(&plain);
    assert!(p.get("correlations").is_none());
    // The screened comparison beside the first-order one: S_screened above S_sce on every ray
    // point, the excess against it smaller in every band and over |n| ≥ 2.
    for ray in p["angles"].as_array().unwrap() {
        let f = ray["S_sce"].as_array().unwrap();
        let s = ray["S_screened"].as_array().unwrap();
        assert_eq!(f.len(), s.len());
        for (a, b) in f.iter().zip(s) {
            assert!(b.as_f64().unwrap() > a.as_f64().unwrap(), "{ray}");
        }
    }
    for b in p["bands"].as_array().unwrap() {
        assert!(b["excess_screened"].as_f64().unwrap() < b["excess"].as_f64().unwrap());
        assert!(b["excess_screened_err"].as_f64().unwrap() > 0.0);
    }
    assert!(p["excess_all_screened"].as_f64().unwrap() < p["excess_all"].as_f64().unwrap());
    assert!(p["excess_all_screened_err"].as_f64().unwrap() > 0.0);
    assert!(p.get("screened_error").is_none());
    // The linear model needs no closure: no screened fields, and the reason.
    let mut lin = SIM.to_vec();
    lin.extend(["--linear", "--json"]);
    let l = json_of(&lin);
    assert!(l.get("excess_all_screened").is_none() && l["angles"][0].get("S_screened").is_none());
    assert!(l["screened_error"].as_str().unwrap().contains("linear"));
}

#[test]
fn correlations_are_refused_with_bad_lags_or_a_checkpoint_made_without_them() {
    let mut args = SIM.to_vec();
    args.extend(["--corr-lags", "0"]);
    refuses(&args, &["--corr-lags", "4 <= p <= 256"]);
    let ck = tmp("nocorr.json");
    let mut args = SIM.to_vec();
    args.extend(["--out", ck.to_str().unwrap()]);
    fvk().args(&args).assert().success();
    args.extend(["--resume", ck.to_str().unwrap(), "--correlations"]);
    refuses(&args, &["--resume", "without correlations"]);
    // plot dynamics needs correlations too.
    refuses(
        &[
            "plot",
            "dynamics",
            ck.to_str().unwrap(),
            "--out-dir",
            "/tmp",
        ],
        &["correlations", "not measured"],
    );
    std::fs::remove_file(&ck).ok();
}

#[test]
fn plot_dynamics_writes_both_figures_from_a_checkpoint() {
    let ck = tmp("corr.json");
    let dir = tmp("figs");
    std::fs::create_dir_all(&dir).unwrap();
    let mut args = SIM.to_vec();
    args.extend(["--correlations", "--out", ck.to_str().unwrap()]);
    fvk().args(&args).assert().success();
    let v = json_of(&[
        "plot",
        "dynamics",
        ck.to_str().unwrap(),
        "--out-dir",
        dir.to_str().unwrap(),
        "--json",
    ]);
    assert!(v["rate_or_shape"][0]["bulk"].is_object());
    for f in ["dynamics_decay.svg", "dynamics_rates.svg"] {
        let svg = std::fs::read_to_string(dir.join(f)).unwrap();
        assert!(svg.contains("<svg") && svg.contains("Γ_n"), "{f}");
    }
    std::fs::remove_file(&ck).ok();
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn validity_on_a_tiny_grid_has_the_documented_shape_and_files() {
    let dir = tmp("validity");
    let csv = tmp("validity.csv");
    let grid = [
        "validity", "--g", "0,1", "--n", "2", "--modes", "square", "--budget", "0.5", "--runs",
        "2", "--out",
    ];
    let status = |json: bool| {
        let mut args: Vec<&str> = grid.to_vec();
        args.extend([dir.to_str().unwrap(), "--status"]);
        if json {
            args.push("--json");
        }
        let out = fvk().args(&args).output().unwrap();
        assert!(out.status.success());
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    // Before the sweep there is no cache, and the status says so instead of "0/2 done".
    assert!(status(false).contains("no cache in"), "{}", status(false));
    let mut args: Vec<&str> = grid.to_vec();
    args.extend([
        dir.to_str().unwrap(),
        "--csv",
        csv.to_str().unwrap(),
        "--json",
    ]);
    let v = json_of(&args);
    assert!(
        status(false).contains("2/2 cells done"),
        "{}",
        status(false)
    );
    let st: serde_json::Value = serde_json::from_str(&status(true)).unwrap();
    assert_eq!(st["cache_found"], true);
    assert_eq!(st["cells_failed"], 0);
    let cells = v["cells"].as_array().unwrap();
    assert_eq!(cells.len(), 2);
    for c in cells {
        for k in [
            "g",
            "n",
            "modes",
            "dt",
            "runs",
            "time_units",
            "bands",
            "excess_all",
            "excess_all_err",
            "excess_all_screened",
            "excess_all_screened_err",
            "excess_all_dynamic",
            "excess_all_dynamic_err",
        ] {
            assert!(c.get(k).is_some(), "cell lacks {k}");
        }
        for b in c["bands"].as_array().unwrap() {
            for k in [
                "n_lo",
                "n_hi",
                "excess",
                "excess_err",
                "dof",
                "phi",
                "excess_screened",
                "excess_screened_err",
                "excess_dynamic",
                "excess_dynamic_err",
            ] {
                assert!(b.get(k).is_some(), "band lacks {k}");
            }
        }
    }
    for k in ["a", "b", "phi", "exact", "closure", "excess"] {
        assert!(
            v["zero_d"]["real"][0].get(k).is_some() && v["zero_d"]["complex"][0].get(k).is_some()
        );
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with(
        "g,n,modes,dt,runs,time_units,n_lo,n_hi,excess,excess_err,dof,phi,orbits,\
         excess_screened,excess_screened_err,excess_dynamic,excess_dynamic_err\n"
    ));
    for f in [
        "validity_excess.svg",
        "validity_collapse.svg",
        "validity.json",
    ] {
        assert!(dir.join(f).exists(), "{f}");
    }
    std::fs::remove_dir_all(&dir).ok();
    std::fs::remove_file(&csv).ok();
}

#[test]
fn validity_refuses_bad_lists_with_one_line() {
    refuses(&["validity", "--g", "0,-1"], &["--g", ">= 0"]);
    refuses(&["validity", "--g", "x"], &["--g"]);
    refuses(&["validity", "--n", "1"], &["--n", "2 <= "]);
    refuses(&["validity", "--modes", "cube"], &["--modes"]);
    refuses(&["validity", "--runs", "1"], &["--runs"]);
    refuses(&["validity", "--budget", "0"], &["--budget"]);
}

#[test]
fn errors_print_huge_and_tiny_numbers_in_their_shortest_form() {
    // Rust's `{}` writes 1e300 as 301 digits; the message keeps it as the user typed it.
    let cases: [(&[&str], &[&str]); 3] = [
        (&["validity", "--g", "1e300"], &["--g = 1e300:", "<= 1e150"]),
        (
            &["ab", "--g", "1e300"],
            &["--g = 1e300:", "0.9119693725168053"],
        ),
        (
            &[
                "continuum",
                "--g",
                "0.1",
                "--cutoff",
                "1e-300",
                "--q-min",
                "1e-7",
            ],
            &["--q-min = 1e-7:", "cutoff = 1e-300"],
        ),
    ];
    for (args, needles) in cases {
        refuses(args, needles);
        let out = fvk().args(args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.len() < 200, "{args:?}: {err}");
        assert!(!err.contains("0000000000"), "{args:?}: {err}");
    }
    // A table's header too: the exact Γ(cutoff) at g = 1e300 is g·cutoff⁴ = 1e300 (to rounding).
    let out = fvk()
        .args(["continuum", "--g", "1e300", "--points", "3"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    let head = text.lines().next().unwrap_or_default();
    assert!(head.starts_with("g = 1e300, cutoff = 1,"), "{head}");
    assert!(
        head.len() < 80 && (head.contains("e299") || head.contains("e300")),
        "{head}"
    );
}

#[test]
fn validity_zero_d_prints_the_closure_curves() {
    let v = json_of(&["validity", "--zero-d", "--json"]);
    let real = v["zero_d"]["real"].as_array().unwrap();
    let last = real.last().unwrap();
    // φ = 1 (a = 0): √12·Γ(3/4)/Γ(1/4) − 1 = +17.08 % (THEORY.md §8).
    assert!((last["phi"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    assert!((last["excess"].as_f64().unwrap() - 0.1708).abs() < 5e-4);
}
