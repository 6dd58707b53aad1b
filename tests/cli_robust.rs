//! What a careful user meets at the edges of the CLI: advice that names only flags the command
//! has, the screened two-point form found where it exists and its absence explained where not,
//! a collapsed screened Γ never reported as a solution, g where its inputs' product overflows,
//! an --out that is a file, negative numbers for unsigned flags, and a partial report that keeps
//! the rest of the report already in its directory.

mod common;

use common::{fvk, json_of, refuses, temp_dir};
use serde_json::Value;

/// Runs the command; its exit code and stderr.
fn run(args: &[&str]) -> (Option<i32>, String) {
    let o = fvk().args(args).output().unwrap();
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// The long flags `fvk-sce <cmd…> --help` lists.
fn help_flags(cmd: &[&str]) -> Vec<String> {
    let o = fvk().args(cmd).arg("--help").output().unwrap();
    let text = String::from_utf8_lossy(&o.stdout).into_owned();
    flags_in(&text)
}

/// Every `--name` in `text`.
fn flags_in(text: &str) -> Vec<String> {
    let mut out = Vec::new();
    let b = text.as_bytes();
    let mut i = 0;
    while i + 2 < b.len() {
        if &b[i..i + 2] == b"--"
            && b[i + 2].is_ascii_alphabetic()
            && (i == 0 || !b[i - 1].is_ascii_alphanumeric())
        {
            let start = i;
            i += 2;
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'-') {
                i += 1;
            }
            out.push(text[start..i].trim_end_matches('-').to_string());
        } else {
            i += 1;
        }
    }
    out
}

#[test]
fn every_flag_a_failure_suggests_exists_on_that_command() {
    // Solver failures whose advice once named --tol (refused with this closure), a sweep cap
    // and --iteration (not options of continuum), or --order (plot ab's is --high-order).
    let cases: [&[&str]; 5] = [
        &[
            "continuum",
            "--closure",
            "screened",
            "--g",
            "0",
            "--components",
            "1e6",
        ],
        &[
            "lattice",
            "--closure",
            "screened",
            "--g",
            "0",
            "--n",
            "8",
            "--components",
            "1e6",
        ],
        &[
            "lattice",
            "--closure",
            "screened",
            "--g",
            "0",
            "--n",
            "16",
            "--components",
            "100",
        ],
        &[
            "plot",
            "ab",
            "--high-order",
            "0",
            "--out",
            "/tmp/fvk-never.svg",
        ],
        &[
            "simulate", "--g", "0.1", "--n", "4", "--dt", "1", "--steps", "5000", "--runs", "1",
        ],
    ];
    for args in cases {
        let (code, err) = run(args);
        assert!(
            matches!(code, Some(1) | Some(2)),
            "{args:?}: {code:?} {err}"
        );
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        let cmd: Vec<&str> = if args[0] == "plot" {
            args[..2].to_vec()
        } else {
            args[..1].to_vec()
        };
        let has = help_flags(&cmd);
        for f in flags_in(&err) {
            assert!(
                has.contains(&f),
                "{args:?} suggests {f}, which {cmd:?} lacks: {err}"
            );
        }
    }
}

#[test]
fn plot_ab_names_its_own_order_flag() {
    refuses(
        &[
            "plot",
            "ab",
            "--high-order",
            "0",
            "--out",
            "/tmp/fvk-never.svg",
        ],
        &["--high-order = 0"],
    );
}

#[test]
fn the_screened_two_point_table_is_found_wherever_the_continuum_finds_the_form() {
    // At d_c = 5 the branch does not reach g = 0, where the fold search used to start.
    let ab = json_of(&[
        "ab",
        "--closure",
        "screened",
        "--g",
        "0.5",
        "--components",
        "5",
        "--json",
    ]);
    let c = json_of(&[
        "continuum",
        "--closure",
        "screened",
        "--g",
        "0.5",
        "--components",
        "5",
        "--points",
        "3",
        "--json",
    ]);
    let (row, tp) = (&ab["points"][0], &c["two_point"]);
    for (k, key) in [("C", "c"), ("A", "a"), ("B", "b")] {
        let (x, y) = (row[k].as_f64().unwrap(), tp[key].as_f64().unwrap());
        // Two Newton solves of the same collocation equations from different starts.
        assert!((x / y - 1.0).abs() < 1e-8, "{k}: ab {x}, continuum {y}");
    }
    let fold = ab["fold"]["g"].as_f64().unwrap();
    assert!(fold > 0.5 && fold < 0.9, "fold {fold}");
}

#[test]
fn a_g_where_the_screened_form_has_no_root_is_said_so_not_called_a_bug() {
    let (code, err) = run(&[
        "ab",
        "--closure",
        "screened",
        "--g",
        "0",
        "--components",
        "5",
    ]);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("no root at g = 0 with d_c = 5") && !err.contains("bug"),
        "{err}"
    );
}

#[test]
fn a_collapsed_screened_gamma_is_never_a_solution_and_its_noise_is_named() {
    let (code, err) = run(&[
        "lattice",
        "--closure",
        "screened",
        "--g",
        "0",
        "--n",
        "8",
        "--components",
        "1e6",
    ]);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("collapsed") && err.contains("conserved noise"),
        "{err}"
    );
    let (code, err) = run(&[
        "lattice",
        "--closure",
        "screened",
        "--g",
        "0",
        "--n",
        "8",
        "--components",
        "10",
    ]);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("conserved noise") && !err.contains("white"),
        "{err}"
    );
    let (code, err) = run(&[
        "lattice",
        "--closure",
        "screened",
        "--g",
        "0",
        "--n",
        "8",
        "--components",
        "10",
        "--noise",
        "white",
    ]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("white noise"), "{err}");
    // A healthy screened solve is untouched.
    let r = json_of(&[
        "lattice",
        "--closure",
        "screened",
        "--g",
        "0",
        "--n",
        "8",
        "--components",
        "3",
        "--json",
    ]);
    assert!(r["residual"].as_f64().unwrap() < 1e-10);
}

#[test]
fn g_is_computed_wherever_it_is_a_double_and_refused_where_not() {
    // g = (π/6)·√(α h⁵ E / D) = (π/6)·√(1e100·1e500·1e100/1e100) = (π/6)·1e300, though
    // α h⁵ E alone is 1e700.
    let c = json_of(&[
        "g",
        "--thickness",
        "1e100",
        "--young",
        "1e100",
        "--friction",
        "1e100",
        "--noise",
        "1e100",
        "--json",
    ]);
    let g = c["g"].as_f64().unwrap();
    let want = std::f64::consts::PI / 6.0 * 1e300;
    assert!((g / want - 1.0).abs() < 1e-13, "{g} vs {want}");
    // The paper's steel: the direct product's digits, unchanged.
    let steel = json_of(&[
        "g",
        "--thickness",
        "5e-4",
        "--young",
        "2e11",
        "--density",
        "8e3",
        "--damping-rate",
        "5",
        "--noise",
        "5e-3",
        "--json",
    ]);
    let want = std::f64::consts::PI / 6.0 * 0.025f64.sqrt();
    assert!((steel["g"].as_f64().unwrap() - want).abs() < 1e-15);
    refuses(
        &[
            "g",
            "--thickness",
            "1e300",
            "--young",
            "1e300",
            "--friction",
            "1e300",
            "--noise",
            "1e-300",
        ],
        &["--thickness", "--young", "--friction", "--noise", "g = 10^"],
    );
    refuses(
        &[
            "g",
            "--thickness",
            "1e-300",
            "--young",
            "1",
            "--friction",
            "1",
            "--noise",
            "1",
        ],
        &["--thickness = 1e-300", "g = 10^-"],
    );
}

#[test]
fn an_out_that_is_a_file_is_refused_before_anything_runs() {
    let dir = temp_dir("outfile");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let f = file.to_str().unwrap();
    for args in [
        vec!["validity", "--status", "--out", f],
        vec![
            "validity", "--g", "0.1", "--n", "4", "--modes", "disk", "--out", f,
        ],
        vec!["report", "--only", "ab", "--out", f],
    ] {
        refuses(&args, &["--out", "is a file"]);
    }
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "x");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn negative_values_of_unsigned_flags_name_the_flag_and_its_range() {
    refuses(
        &["validity", "--budget", "-1", "--status"],
        &["--budget", "0 < budget <= 1000000"],
    );
    refuses(
        &["validity", "--budget", "1e300", "--status"],
        &["--budget", "0 < budget <= 1000000"],
    );
    refuses(
        &[
            "simulate", "--g", "0.1", "--n", "4", "--dt", "1e-3", "--steps", "100", "--seed", "-1",
        ],
        &["--seed", "0 <= seed"],
    );
    refuses(&["validity", "--runs", "-2", "--status"], &["--runs"]);
    refuses(&["validity", "--n", "-4", "--status"], &["--n"]);
}

#[test]
fn the_two_point_footer_says_why_there_is_no_form() {
    let footer = |args: &[&str]| -> String {
        let o = fvk().args(args).output().unwrap();
        assert!(o.status.success(), "{args:?}");
        let text = String::from_utf8_lossy(&o.stdout).into_owned();
        text.lines()
            .find(|l| l.starts_with("screened two-point"))
            .unwrap_or_default()
            .to_string()
    };
    let white = footer(&[
        "continuum",
        "--closure",
        "screened",
        "--g",
        "0.1",
        "--noise",
        "white",
    ]);
    assert!(
        white.contains("white noise") && !white.contains("fold"),
        "{white}"
    );
    let many = footer(&[
        "continuum",
        "--closure",
        "screened",
        "--g",
        "0.5",
        "--components",
        "100",
    ]);
    assert!(
        many.contains("d_c = 100") && !many.contains("white") && !many.contains("0.883"),
        "{many}"
    );
    let c = json_of(&[
        "continuum",
        "--closure",
        "screened",
        "--g",
        "0.5",
        "--components",
        "100",
        "--points",
        "3",
        "--json",
    ]);
    assert!(c["two_point"].is_null());
    assert!(c["two_point_absent"]
        .as_str()
        .unwrap()
        .contains("d_c = 100"));
    // Where the form exists there is no reason key.
    let c = json_of(&[
        "continuum",
        "--closure",
        "screened",
        "--g",
        "0.3",
        "--points",
        "3",
        "--json",
    ]);
    assert!(c["two_point"].is_object() && c.get("two_point_absent").is_none());
}

#[test]
fn a_partial_report_keeps_the_scenes_already_there() {
    let dir = temp_dir("keep");
    std::fs::remove_dir_all(&dir).ok();
    let d = dir.to_str().unwrap();
    fvk()
        .args(["report", "--only", "ab,ode", "--out", d])
        .assert()
        .success();
    fvk()
        .args(["report", "--only", "ab", "--out", d])
        .assert()
        .success();
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let names: Vec<&str> = summary["scenes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["ab", "ode"]);
    let md = std::fs::read_to_string(dir.join("report.md")).unwrap();
    assert!(md.contains("## ab") && md.contains("## ode"), "{md}");
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    assert!(html.contains("id=\"ode\""));
    // Without the record of the other scenes, the partial run refuses and says how.
    std::fs::remove_file(dir.join("cache").join("scenes.json")).unwrap();
    refuses(
        &["report", "--only", "ab", "--out", d],
        &["--only", "ode", "run without --only"],
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn smaller_things_are_worded_as_they_are() {
    // --q-min's help states the screened bound.
    let o = fvk().args(["continuum", "--help"]).output().unwrap();
    assert!(String::from_utf8_lossy(&o.stdout).contains("1e-30"));
    // g in its short form, not 300 digits.
    let o = fvk()
        .args(["lattice", "--g", "1e-300", "--n", "4"])
        .output()
        .unwrap();
    let out = String::from_utf8_lossy(&o.stdout).into_owned();
    assert!(
        out.starts_with("g = 1e-300,"),
        "{}",
        &out[..out.len().min(80)]
    );
    // The range form blames the end of the range that crossed the fold.
    refuses(
        &["ab", "--from", "0", "--to", "1", "--step", "0.1"],
        &["--to = 1", "0.9119"],
    );
    refuses(
        &["ab", "--from", "-1", "--to", "0.5", "--step", "0.1"],
        &["--from = -1"],
    );
}
