//! Every reader of a checkpoint file refuses a corrupt one the same way, through the library's
//! one check: `simulate --resume`, `merge`, `plot simulation`, `plot dynamics` exit 2 with one
//! line naming the file and the field; the validity map's (and the report's) cache warns and
//! runs the simulation again. Also what those commands print about finished runs.

mod common;

use common::{fvk, refuses, temp_dir};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

const SIM: [&str; 12] = [
    "simulate",
    "--g",
    "0.5",
    "--n",
    "4",
    "--dt",
    "1e-3",
    "--steps",
    "3000",
    "--runs",
    "2",
    "--correlations",
];

/// A finished two-run checkpoint with correlations, written to `dir/name`.
fn checkpoint(dir: &Path, name: &str) -> PathBuf {
    let path = dir.join(name);
    fvk().args(SIM).arg("--out").arg(&path).assert().success();
    path
}

/// An edit of a checkpoint's JSON.
type Edit = Box<dyn Fn(&mut Value)>;

fn edited(src: &Path, dst: &Path, f: impl Fn(&mut Value)) -> PathBuf {
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(src).unwrap()).unwrap();
    f(&mut v);
    std::fs::write(dst, serde_json::to_string(&v).unwrap()).unwrap();
    dst.to_path_buf()
}

#[test]
fn every_reader_refuses_a_corrupt_checkpoint_naming_the_file_and_the_field() {
    let dir = temp_dir("ckcheck");
    std::fs::create_dir_all(&dir).unwrap();
    let good = checkpoint(&dir, "good.json");
    let corruptions: Vec<(&str, Edit, &str)> = vec![
        (
            "xi3",
            Box::new(|v| v["runs"][0]["xi"].as_array_mut().unwrap().truncate(3)),
            "runs[0].xi",
        ),
        (
            "oneRun",
            Box::new(|v| v["runs"].as_array_mut().unwrap().truncate(1)),
            "runs: holds 1 runs, config.runs = 2",
        ),
        (
            "sums0",
            Box::new(|v| v["runs"][0]["sums"][0].as_array_mut().unwrap().truncate(2)),
            "runs[0].sums[0]",
        ),
        (
            "sums3",
            Box::new(|v| v["runs"][1]["sums"].as_array_mut().unwrap().truncate(3)),
            "runs[1].sums/counts",
        ),
        (
            "n8",
            Box::new(|v| v["config"]["n"] = json!(8)),
            "runs[0].xi",
        ),
        (
            "n16000",
            Box::new(|v| v["config"]["n"] = json!(16000)),
            "runs[0].xi",
        ),
        (
            "counts0",
            Box::new(|v| {
                for c in v["runs"][1]["counts"].as_array_mut().unwrap() {
                    *c = json!(0);
                }
            }),
            "runs[1].counts[0]",
        ),
        (
            "disk",
            Box::new(|v| v["config"]["modes"] = json!("disk")),
            "runs[0].xi",
        ),
        (
            "dt",
            Box::new(|v| v["config"]["dt"] = json!(-1.0)),
            "config.dt",
        ),
        (
            "burn",
            Box::new(|v| v["config"]["burn_in"] = json!(9000)),
            "config.burn_in",
        ),
        (
            "corr",
            Box::new(|v| v["runs"][0]["corr"]["levels"][0]["counts"][0] = json!(1)),
            "runs[0].corr",
        ),
    ];
    for (name, f, field) in &corruptions {
        let bad = edited(&good, &dir.join(format!("{name}.json")), f);
        let b = bad.to_str().unwrap();
        let other = good.to_str().unwrap();
        let out = dir.join("merged.json");
        let o = out.to_str().unwrap();
        refuses(&["merge", b, "--out", o], &[b, field]);
        refuses(&["merge", other, b, "--out", o], &[b, field]);
        refuses(
            &["plot", "simulation", b, "--out-dir", dir.to_str().unwrap()],
            &[b, field],
        );
        refuses(
            &["plot", "dynamics", b, "--out-dir", dir.to_str().unwrap()],
            &[b, field],
        );
        let mut resume: Vec<&str> = SIM.to_vec();
        resume.extend(["--resume", b]);
        refuses(&resume, &["--resume", b, field]);
        assert!(!out.exists(), "{name}: merge wrote its output");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn overlapping_or_overflowing_run_ranges_are_refused_naming_the_file() {
    let dir = temp_dir("ckranges");
    std::fs::create_dir_all(&dir).unwrap();
    let good = checkpoint(&dir, "good.json");
    let last = edited(&good, &dir.join("last.json"), |v| {
        v["config"]["first_run"] = json!(u64::MAX);
        v["config"]["runs"] = json!(1);
        v["runs"].as_array_mut().unwrap().truncate(1);
    });
    let (l, g) = (last.to_str().unwrap(), good.to_str().unwrap());
    let out = dir.join("m.json");
    refuses(
        &["merge", g, l, "--out", out.to_str().unwrap()],
        &[l, "config.first_run"],
    );
    refuses(
        &["merge", g, g, "--out", out.to_str().unwrap()],
        &["overlapping run ranges"],
    );
    refuses(
        &["merge", "/nonexistent.json", "--out", out.to_str().unwrap()],
        &["invalid input /nonexistent.json"],
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_merge_prints_no_rate_it_did_not_measure() {
    let dir = temp_dir("ckrate");
    std::fs::create_dir_all(&dir).unwrap();
    let a = checkpoint(&dir, "a.json");
    let o = fvk()
        .arg("merge")
        .arg(&a)
        .arg("--out")
        .arg(dir.join("m.json"))
        .output()
        .unwrap();
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(!out.contains("NaN"), "{out}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_last_band_is_closed_at_n_max() {
    let o = fvk()
        .args([
            "simulate", "--g", "0.5", "--n", "2", "--modes", "disk", "--dt", "1e-3", "--steps",
            "4000", "--runs", "2",
        ])
        .output()
        .unwrap();
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    // At N = 2 on the disk the band from |n| = 2 holds n_max = 2 itself.
    assert!(
        out.contains("[2.00, 2.00]") && !out.contains("[2.00, 2.00)"),
        "{out}"
    );
}

/// One validity cell, small: g = 0.1, N = 4, the disk.
const CELL: [&str; 12] = [
    "validity", "--g", "0.1", "--n", "4", "--modes", "disk", "--budget", "0.5", "--runs", "2",
    "--out",
];

#[test]
fn a_corrupt_cache_file_is_run_again_with_a_warning() {
    let dir = temp_dir("ckcache");
    std::fs::remove_dir_all(&dir).ok();
    let d = dir.to_str().unwrap();
    let mut args: Vec<&str> = CELL.to_vec();
    args.push(d);
    fvk().args(&args).assert().success();
    let cache: Vec<PathBuf> = std::fs::read_dir(dir.join("cache"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.file_name().unwrap().to_str().unwrap().starts_with("sim-"))
        .collect();
    assert_eq!(cache.len(), 1, "{cache:?}");
    let text = std::fs::read_to_string(&cache[0]).unwrap();
    std::fs::write(&cache[0], &text[..text.len() / 2]).unwrap();
    let o = fvk().args(&args).output().unwrap();
    assert!(o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("warning:") && err.contains(cache[0].to_str().unwrap()),
        "{err}"
    );
    // Run again in full: the file is a finished checkpoint once more.
    let again = std::fs::read_to_string(&cache[0]).unwrap();
    assert!(fvk_sce::langevin::Checkpoint::from_json(
        again.as_bytes(),
        fvk_sce::error::Param::Resume,
        "cache"
    )
    .unwrap()
    .finished());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn status_with_a_failed_cell_says_no_steps_not_a_hundred_per_cent() {
    let dir = temp_dir("ckstatus");
    std::fs::remove_dir_all(&dir).ok();
    let p = fvk_sce::validity::ValidityParams {
        gs: vec![0.1],
        ns: vec![4],
        modes: vec![fvk_sce::modes::ModeKind::Disk],
        seconds_at_12: 0.5,
        runs: 2,
        seed: 1,
        step: Default::default(),
    };
    let plan = fvk_sce::validity::Plan::new(&p).unwrap();
    fvk_sce::validity::cache::write_failure(&dir, &plan.cells[0].0, "blow-up (test)").unwrap();
    let mut args: Vec<&str> = CELL.to_vec();
    args.extend([dir.to_str().unwrap(), "--status"]);
    let o = fvk().args(&args).output().unwrap();
    assert!(o.status.success());
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("1 failed") && !out.contains("100.0 %") && out.contains("no steps to run"),
        "{out}"
    );
    std::fs::remove_dir_all(&dir).ok();
}
