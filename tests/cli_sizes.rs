//! The size guard at the command line: every size-driven allocation (grid points, curve
//! points, runs, the half-width N of a simulation or of a lattice solve, a checkpoint's N) is
//! estimated before it is made, and a size that does not fit this machine's memory exits 2
//! with one line naming the flag, the memory it needs and the largest value that fits, instead
//! of aborting on a failed allocation.

mod common;

use common::fvk;

/// Runs `args`, expects the size guard's refusal of `flag` (exit code 2, one line), and
/// returns the largest value it says fits.
fn refused_size(args: &[&str], flag: &str, requested: u64) -> u64 {
    let out = fvk().args(args).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
    assert!(
        err.contains(&format!("invalid {flag} = {requested}: needs ")) && err.contains("GiB"),
        "{args:?}: {err}"
    );
    let bare = flag.trim_start_matches('-');
    let tail = err
        .trim_end()
        .rsplit_once(&format!("use {bare} <= "))
        .unwrap_or_else(|| panic!("{args:?}: no largest value in {err}"))
        .1;
    let max: u64 = tail.parse().unwrap_or_else(|_| panic!("{args:?}: {err}"));
    assert!(
        max < requested,
        "{args:?}: {max} fits but {requested} does not"
    );
    max
}

#[test]
fn absurd_grid_and_curve_sizes_are_refused_with_what_fits() {
    let points = 1_000_000_000_000_000u64;
    let p = points.to_string();
    for closure in ["first", "screened"] {
        let max = refused_size(
            &[
                "continuum",
                "--g",
                "0.1",
                "--closure",
                closure,
                "--points",
                &p,
            ],
            "--points",
            points,
        );
        // A KiB a point: any machine with a GiB to spare holds the default 200 points many
        // times over.
        assert!(max >= 100_000, "{closure}: {max}");
    }
    for fig in ["ab", "ode"] {
        let dir = common::temp_dir(&format!("sizes-{fig}"));
        std::fs::create_dir_all(&dir).unwrap();
        let out = dir.join("f.svg");
        let out = out.to_str().unwrap();
        refused_size(
            &["plot", fig, "--points", &p, "--out", out],
            "--points",
            points,
        );
        assert!(
            !std::path::Path::new(out).exists(),
            "plot {fig} wrote a file"
        );
        std::fs::remove_dir_all(&dir).ok();
    }
}

#[test]
fn absurd_ensembles_are_refused_with_the_runs_that_fit() {
    let runs = 1_000_000_000_000u64;
    let r = runs.to_string();
    let sim = refused_size(
        &[
            "simulate", "--g", "0.1", "--n", "4", "--dt", "1e-3", "--steps", "200", "--runs", &r,
        ],
        "--runs",
        runs,
    );
    let sample = refused_size(
        &[
            "sample", "--g", "0.1", "--n", "4", "--steps", "200", "--runs", &r,
        ],
        "--runs",
        runs,
    );
    // The sampler also keeps each run's autocorrelation record: fewer of its runs fit.
    assert!(sample < sim, "sample {sample}, simulate {sim}");
    assert!(sample >= 100, "{sample}");
    let dir = common::temp_dir("sizes-validity");
    let out = dir.to_str().unwrap();
    refused_size(
        &[
            "validity",
            "--g",
            "0.1",
            "--n",
            "4",
            "--runs",
            "1000000000",
            "--out",
            out,
        ],
        "--runs",
        1_000_000_000,
    );
    assert!(
        !dir.join("cache").exists(),
        "the refused sweep made a cache"
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_simulation_too_wide_for_memory_names_n_and_more_runs_name_runs() {
    // One run at N = 16000 does not fit: N is named, for these runs.
    let at_runs = |runs: &str| {
        refused_size(
            &[
                "simulate", "--g", "0.1", "--n", "16000", "--dt", "1e-3", "--steps", "10",
                "--runs", runs,
            ],
            "--n",
            16000,
        )
    };
    let (one, four) = (at_runs("1"), at_runs("4"));
    assert!(
        four < one && four >= 64,
        "N for 4 runs {four}, for 1 run {one}"
    );
    // At the largest N that holds four runs one run fits, so sixteen times as many runs are
    // refused by their own flag.
    let n = four.to_string();
    refused_size(
        &[
            "simulate", "--g", "0.1", "--n", &n, "--dt", "1e-3", "--steps", "10", "--runs", "64",
        ],
        "--runs",
        64,
    );
}

#[test]
fn a_checkpoint_whose_n_does_not_fit_is_refused_not_aborted() {
    let dir = common::temp_dir("sizes-merge");
    std::fs::create_dir_all(&dir).unwrap();
    let ck = dir.join("ck.json");
    fvk()
        .args([
            "simulate", "--g", "0.1", "--n", "4", "--dt", "1e-3", "--steps", "50", "--runs", "1",
            "--out",
        ])
        .arg(&ck)
        .assert()
        .success();
    let mut v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&ck).unwrap()).unwrap();
    v["config"]["n"] = 16000.into();
    let big = dir.join("big.json");
    std::fs::write(&big, v.to_string()).unwrap();
    let out = fvk()
        .arg("merge")
        .arg(&big)
        .arg("--out")
        .arg(dir.join("m.json"))
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    std::fs::remove_dir_all(&dir).ok();
}
