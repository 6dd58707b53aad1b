//! The thermal sheet from the command line: `--noise` on `lattice` and `simulate` (default
//! conserved), "noise" in their JSON, `merge` refusing to mix noises, and `sample`.

mod common;

use common::{fvk, json_of, merged, refuses};
use serde_json::Value;

/// [`common::temp_dir`], created.
fn temp_dir(tag: &str) -> std::path::PathBuf {
    let d = common::temp_dir(&format!("thermal-{tag}"));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn lattice_takes_the_noise_and_names_it() {
    let base = [
        "lattice", "--g", "0.1", "--n", "6", "--modes", "disk", "--json",
    ];
    let conserved = json_of(&base);
    assert_eq!(conserved["noise"], "conserved");
    let mut args = base.to_vec();
    args.extend(["--noise", "white"]);
    let white = json_of(&args);
    assert_eq!(white["noise"], "white");
    // Γ at n = (1, 0) and (6, 0): the white sum has no |l|² weight, so Γ differs, most at the
    // edge (the conserved weight grows like |l|²).
    let at = |v: &Value, x: usize| v["gamma"][6 + x][6].as_f64().unwrap();
    assert!((at(&white, 6) / at(&conserved, 6) - 1.0).abs() > 0.5);
    // The white continuum is the rays' reference: along the ray it matches to 1 % beyond
    // |n| = 1 even at N = 6 (0.7 % at the edge; |n| = 1 is 18 % off in S, docs/theory.md).
    let ray = &white["angles"][0];
    let dev = ray["rel_dev"].as_array().unwrap();
    assert!(
        dev[1..].iter().all(|d| d.as_f64().unwrap().abs() < 1e-2),
        "{dev:?}"
    );
    refuses(
        &["lattice", "--g", "0.1", "--n", "4", "--noise", "pink"],
        &["--noise"],
    );
}

fn white_job(dir: &std::path::Path, name: &str, noise: &str, first: &str) -> Value {
    let out = dir.join(name);
    let o = fvk()
        .args([
            "simulate",
            "--g",
            "0.5",
            "--n",
            "2",
            "--dt",
            "2e-3",
            "--steps",
            "4000",
            "--burn-in",
            "500",
            "--runs",
            "2",
            "--first-run",
            first,
            "--linear",
            "--integrator",
            "exp",
            "--noise",
            noise,
            "--json",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn simulate_takes_the_noise_and_merge_refuses_to_mix_them() {
    let dir = temp_dir("merge");
    let w0 = white_job(&dir, "w0.json", "white", "0");
    white_job(&dir, "w1.json", "white", "2");
    let c1 = white_job(&dir, "c1.json", "conserved", "2");
    assert_eq!(w0["noise"], "white");
    assert_eq!(c1["noise"], "conserved");
    // The linear model's S at (1, 1): 1/(2g|n|⁴) = 1/4 white, 1/(2g|n|²) = 1/2 conserved; the
    // exponential integrator is exact for it, so only the statistics separate them.
    let s = |v: &Value| v["S"][3][3].as_f64().unwrap();
    let e = |v: &Value| v["S_err"][3][3].as_f64().unwrap();
    assert!(
        (s(&w0) - 0.25).abs() < 6.0 * e(&w0),
        "{} ± {}",
        s(&w0),
        e(&w0)
    );
    assert!(
        (s(&c1) - 0.5).abs() < 6.0 * e(&c1),
        "{} ± {}",
        s(&c1),
        e(&c1)
    );
    // Same noise merges, and the merged document still names it.
    let m = merged(
        &[dir.join("w0.json"), dir.join("w1.json")],
        &dir.join("w.json"),
    );
    assert_eq!(m["noise"], "white");
    assert_eq!(m["runs"], 4);
    // White and conserved jobs are different configurations: one line, exit 2.
    let mix = [
        "merge".to_string(),
        dir.join("w0.json").display().to_string(),
        dir.join("c1.json").display().to_string(),
        "--out".into(),
        dir.join("mix.json").display().to_string(),
    ];
    let mix: Vec<&str> = mix.iter().map(String::as_str).collect();
    refuses(&mix, &["noise"]);
    assert!(!dir.join("mix.json").exists());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn sample_reports_acceptance_autocorrelation_and_resumes_and_merges() {
    let dir = temp_dir("sample");
    let args = |steps: &str, runs: &str, first: &str, out: &std::path::Path| -> Vec<String> {
        let mut v: Vec<String> = [
            "sample",
            "--g",
            "0.1",
            "--n",
            "3",
            "--step",
            "0.3",
            "--steps",
            steps,
            "--burn-in",
            "300",
            "--runs",
            runs,
            "--first-run",
            first,
            "--sce-start",
            "--json",
            "--out",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        v.push(out.display().to_string());
        v
    };
    let run = |v: &[String]| -> Value {
        let v: Vec<&str> = v.iter().map(String::as_str).collect();
        json_of(&v)
    };
    let whole = run(&args("3000", "3", "0", &dir.join("whole.json")));
    assert_eq!(whole["noise"], "white");
    assert_eq!(whole["integrator"], "mala-exp");
    assert_eq!(whole["step"], 0.3);
    let acc = whole["acceptance"].as_f64().unwrap();
    assert!(acc > 0.05 && acc < 1.0, "{acc}");
    let taus = whole["autocorrelation"].as_array().unwrap();
    assert!(!taus.is_empty());
    assert_eq!(whole["S1"]["mode"], serde_json::json!([1, 0]));
    assert!(whole["S1"]["tau"].as_f64().unwrap() >= 0.5);
    assert!(whole["cpu_seconds"].as_f64().unwrap() > 0.0);
    // The same three runs as two jobs, merged: the same statistics.
    run(&args("3000", "2", "0", &dir.join("a.json")));
    run(&args("3000", "1", "2", &dir.join("b.json")));
    let m = merged(
        &[dir.join("a.json"), dir.join("b.json")],
        &dir.join("m.json"),
    );
    for k in ["S", "S_err", "acceptance", "autocorrelation"] {
        assert_eq!(m[k], whole[k], "{k}");
    }
    // A sampler checkpoint is not a Langevin one: merging it with a white simulate job fails.
    white_job(&dir, "w.json", "white", "3");
    let mix = [
        "merge".to_string(),
        dir.join("a.json").display().to_string(),
        dir.join("w.json").display().to_string(),
        "--out".into(),
        dir.join("mix.json").display().to_string(),
    ];
    let mix: Vec<&str> = mix.iter().map(String::as_str).collect();
    refuses(&mix, &["invalid input", "w.json", "must share"]);
    // A table for people.
    let out = fvk()
        .args(["sample", "--g", "0.1", "--n", "2", "--steps", "2000"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success());
    assert!(
        text.contains("acceptance") && text.contains("tau_int"),
        "{text}"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn sample_refuses_bad_steps_with_one_line() {
    refuses(
        &[
            "sample", "--g", "0.1", "--n", "2", "--steps", "100", "--step", "0",
        ],
        &["--step", "0"],
    );
    refuses(
        &[
            "sample",
            "--g",
            "0.1",
            "--n",
            "2",
            "--steps",
            "100",
            "--step",
            "2.5",
            "--proposal",
            "euler",
        ],
        &["--step", "2"],
    );
    refuses(
        &[
            "sample", "--g", "0.1", "--n", "2", "--steps", "100", "--lags", "5",
        ],
        &["--lags"],
    );
}

#[test]
fn white_lattice_rays_have_no_fits_and_say_why() {
    let doc = json_of(&[
        "lattice", "--g", "0.1", "--n", "4", "--noise", "white", "--json",
    ]);
    for ray in doc["angles"].as_array().unwrap() {
        assert!(
            ray.get("fit").is_none() && ray.get("f_theta").is_none(),
            "{ray}"
        );
        assert!(ray["S"].as_array().unwrap().len() >= 3);
    }
    let conserved = json_of(&["lattice", "--g", "0.1", "--n", "4", "--json"]);
    assert!(conserved["angles"][0]["fit"]["A"].is_f64());
    let out = fvk()
        .args(["lattice", "--g", "0.1", "--n", "4", "--noise", "white"])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("no fits of eq:S_n"), "{text}");
    assert!(!text.contains("A_fit"), "{text}");
}

#[test]
fn validity_takes_the_noise_and_keeps_conserved_cache_keys() {
    let dir = temp_dir("validity");
    let out = dir.to_str().unwrap();
    let base = [
        "validity", "--g", "1", "--n", "2", "--modes", "square", "--budget", "0.3", "--runs", "2",
        "--out", out, "--json",
    ];
    let c = json_of(&base);
    assert!(c["cells"][0].get("noise").is_none());
    let files = |d: &std::path::Path| std::fs::read_dir(d.join("cache")).unwrap().count();
    let before = files(&dir);
    // --noise conserved is the default: the same cache file, read, not rerun.
    let mut same = base.to_vec();
    same.extend(["--noise", "conserved"]);
    assert_eq!(json_of(&same)["cells"], c["cells"]);
    assert_eq!(files(&dir), before);
    let mut white = base.to_vec();
    white.extend(["--noise", "white"]);
    let w = json_of(&white);
    assert_eq!(w["cells"][0]["noise"], "white");
    assert!(files(&dir) > before);
    // Against its own (white) SCE, not the conserved one: at g = 1, N = 2 nearly linear, so the
    // excess is small; against the conserved S_SCE it would be off by |n|² (a factor 1–8).
    assert!(
        w["cells"][0]["excess_all"].as_f64().unwrap().abs() < 0.2,
        "{w}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
