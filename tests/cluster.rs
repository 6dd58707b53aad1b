//! Beyond one machine: the array scripts of docs/slurm run as M concurrent local
//! processes, with the array variables Slurm would set, give the single-process results bit for
//! bit; concurrent writers never corrupt a file; a shard killed mid-cell resumes from its last
//! saved chunk; `validity --shard` and `--status` keep their contracts.

mod common;

use common::{fvk, json_of, refuses};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// The binary the scripts call.
const FVK: &str = env!("CARGO_BIN_EXE_fvk-sce");

/// A script of docs/slurm.
fn script(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("docs/slurm")
        .join(name)
}

/// `bash SCRIPT args` with `env` set (and every Slurm array variable of this process removed,
/// in case the tests themselves run inside an array job): `task` = Some((K, M)) is array task
/// K of an array 0-(M-1), None the collecting job.
fn sbatch(
    name: &str,
    args: &[&str],
    env: &[(&str, String)],
    task: Option<(usize, usize)>,
) -> Command {
    let mut c = Command::new("bash");
    c.arg(script(name)).args(args).env("FVK_SCE", FVK);
    for v in [
        "SLURM_ARRAY_TASK_ID",
        "SLURM_ARRAY_TASK_COUNT",
        "SLURM_ARRAY_TASK_MIN",
        "SLURM_ARRAY_TASK_MAX",
        "SLURM_ARRAY_JOB_ID",
        "SLURM_CPUS_PER_TASK",
        "SHARDS",
    ] {
        c.env_remove(v);
    }
    for (k, v) in env {
        c.env(k, v);
    }
    if let Some((k, m)) = task {
        c.env("SLURM_ARRAY_TASK_ID", k.to_string())
            .env("SLURM_ARRAY_TASK_COUNT", m.to_string())
            .env("SLURM_ARRAY_TASK_MIN", "0")
            .env("SLURM_ARRAY_TASK_MAX", (m - 1).to_string());
    }
    c
}

/// Start every command at once, wait for all, and require success.
fn concurrently(cmds: Vec<Command>) -> Vec<Output> {
    let children: Vec<_> = cmds
        .into_iter()
        .map(|mut c| {
            c.stdout(Stdio::piped())
                .stderr(Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    children
        .into_iter()
        .map(|ch| {
            let out = ch.wait_with_output().unwrap();
            assert!(
                out.status.success(),
                "a task failed: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            out
        })
        .collect()
}

/// Run one command and require success.
fn ok(c: Command) -> Output {
    concurrently(vec![c]).remove(0)
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("fvk-cluster-{}-{name}", std::process::id()));
    std::fs::remove_dir_all(&d).ok();
    d
}

#[test]
fn concurrent_writers_of_one_file_never_leave_a_mixed_or_partial_file() {
    // Eight writers rewrite the same file with contents of different lengths while a reader
    // reads it: every read must be one writer's whole text (a shared temporary name would let
    // one writer rename another's half-written file into place).
    let dir = tmp("atomic");
    let path = dir.join("cell.json");
    fvk_sce::output::write_file(&path, &"x".repeat(10)).unwrap();
    let texts: Vec<String> = (0..8)
        .map(|w| {
            format!(
                "{{\"writer\": {w}, \"pad\": \"{}\"}}",
                "y".repeat(20_000 * (w + 1))
            )
        })
        .collect();
    let stop = std::sync::atomic::AtomicBool::new(false);
    let (bad_reads, reads, failed_writes) = std::thread::scope(|s| {
        let reader = s.spawn(|| {
            let (mut bad, mut reads) = (0, 0);
            while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                match std::fs::read_to_string(&path) {
                    Ok(got) if got == "x".repeat(10) || texts.contains(&got) => {}
                    _ => bad += 1,
                }
                reads += 1;
            }
            (bad, reads)
        });
        let writers: Vec<_> = texts
            .iter()
            .map(|t| {
                s.spawn(|| {
                    (0..40)
                        .filter(|_| fvk_sce::output::write_file(&path, t).is_err())
                        .count()
                })
            })
            .collect();
        let failed: usize = writers.into_iter().map(|w| w.join().unwrap()).sum();
        stop.store(true, std::sync::atomic::Ordering::Relaxed);
        let (bad, reads) = reader.join().unwrap();
        (bad, reads, failed)
    });
    assert_eq!(failed_writes, 0, "writes that failed");
    assert_eq!(bad_reads, 0, "reads of a file no writer wrote, of {reads}");
    assert!(reads > 0);
    let left: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        left,
        vec![std::ffi::OsString::from("cell.json")],
        "temporaries left"
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// The ensemble of the simulate script: g, N, dt, steps, integrator, seed, with correlations
/// (each run's correlator must travel with its run through the merge).
const SIM_ARGS: &str =
    "--g 0.1 --n 3 --dt 1e-3 --steps 4000 --integrator exp-lm --seed 7 --correlations";

#[test]
fn the_simulate_array_script_merges_to_one_process_bit_for_bit() {
    const RUNS: usize = 6;
    let dir = tmp("simulate");
    std::fs::create_dir_all(&dir).unwrap();
    let single = dir.join("single.json");
    let mut args: Vec<&str> = vec!["simulate"];
    args.extend(SIM_ARGS.split(' '));
    let runs = RUNS.to_string();
    args.extend(["--runs", &runs, "--out", single.to_str().unwrap(), "--json"]);
    let mut want = json_of(&args);
    let want_ck = std::fs::read(&single).unwrap();
    for m in 1..=3 {
        let out = dir.join(format!("m{m}"));
        let env = [
            ("OUT", out.display().to_string()),
            ("TASKS", m.to_string()),
            ("RUNS_PER_TASK", (RUNS / m).to_string()),
            ("SIM_ARGS", SIM_ARGS.to_string()),
            ("EVERY", "1000".to_string()),
        ];
        concurrently(
            (0..m)
                .map(|k| sbatch("simulate.sbatch", &[], &env, Some((k, m))))
                .collect(),
        );
        for k in 0..m {
            let part = out.join(format!("part-{k}.json"));
            let ck: Value = serde_json::from_slice(&std::fs::read(&part).unwrap()).unwrap();
            assert_eq!(
                ck["config"]["first_run"],
                k * RUNS / m,
                "{m} tasks, part {k}"
            );
        }
        let log = ok(sbatch("simulate.sbatch", &[], &env, None));
        assert!(String::from_utf8_lossy(&log.stdout).contains("merged"));
        assert!(
            std::fs::read(out.join("all.json")).unwrap() == want_ck,
            "{m} tasks: the merged checkpoint differs from one process's"
        );
        let mut got: Value =
            serde_json::from_slice(&std::fs::read(out.join("all.stats.json")).unwrap()).unwrap();
        // The only difference: a merge measured no speed.
        got["steps_per_second"] = Value::Null;
        want["steps_per_second"] = Value::Null;
        assert!(got == want, "{m} tasks: the merged statistics differ");
        assert!(got["correlations"].is_object());
    }
    // A resubmitted task continues its own finished file instead of running it again, and a
    // merge with a part missing is refused.
    let out = dir.join("m3");
    let env = [
        ("OUT", out.display().to_string()),
        ("TASKS", "3".to_string()),
        ("RUNS_PER_TASK", "2".to_string()),
        ("SIM_ARGS", SIM_ARGS.to_string()),
    ];
    let before = std::fs::read(out.join("part-1.json")).unwrap();
    ok(sbatch("simulate.sbatch", &[], &env, Some((1, 3))));
    assert!(std::fs::read(out.join("part-1.json")).unwrap() == before);
    std::fs::remove_file(out.join("part-2.json")).unwrap();
    let o = sbatch("simulate.sbatch", &[], &env, None).output().unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("part-2.json is missing"));
    std::fs::remove_dir_all(&dir).ok();
}

/// A tiny grid: 4 cells (g = 0, 1; N = 2, 3; square), each a few thousand steps.
const GRID: &str = "--g 0,1 --n 2,3 --modes square --budget 0.3 --runs 2";

fn grid_args<'a>(extra: &[&'a str], out: &'a Path) -> Vec<&'a str> {
    let mut a: Vec<&str> = vec!["validity"];
    a.extend(GRID.split(' '));
    a.extend(["--out", out.to_str().unwrap()]);
    a.extend(extra);
    a
}

/// The map of one process sweeping the whole grid into `dir`: validity.json and validity.csv.
fn single_sweep(dir: &Path) -> (Vec<u8>, Vec<u8>) {
    fvk().args(grid_args(&[], dir)).assert().success();
    (
        std::fs::read(dir.join("validity.json")).unwrap(),
        std::fs::read(dir.join("validity.csv")).unwrap(),
    )
}

#[test]
fn the_validity_array_script_collects_to_one_process_bit_for_bit() {
    let dir = tmp("validity");
    let (want_json, want_csv) = single_sweep(&dir.join("single"));
    for m in 1..=3 {
        let out = dir.join(format!("m{m}"));
        let env = [
            ("OUT", out.display().to_string()),
            ("GRID", GRID.to_string()),
        ];
        concurrently(
            (0..m)
                .map(|k| sbatch("validity.sbatch", &[], &env, Some((k, m))))
                .collect(),
        );
        assert!(!out.join("validity.json").exists(), "a shard wrote the map");
        let st = json_of(&grid_args(&["--status", "--json"], &out));
        assert_eq!(
            (st["cells_done"].as_u64(), st["cells_total"].as_u64()),
            (Some(4), Some(4))
        );
        assert_eq!(st["steps_done"], st["steps_total"]);
        assert_eq!(st["remaining_seconds"].as_f64(), Some(0.0));
        let log = ok(sbatch("validity.sbatch", &[], &env, None));
        let err = String::from_utf8_lossy(&log.stderr);
        assert!(
            err.contains("(0 still to run"),
            "the collecting call ran cells: {err}"
        );
        let out_text = String::from_utf8_lossy(&log.stdout);
        assert!(out_text.contains("4/4 cells done"), "{out_text}");
        assert!(
            std::fs::read(out.join("validity.json")).unwrap() == want_json,
            "{m} shards: validity.json differs from one process's"
        );
        assert!(
            std::fs::read(out.join("validity.csv")).unwrap() == want_csv,
            "{m} shards: validity.csv differs"
        );
    }
    // A single task resubmitted without SHARDS is refused (it would be shard K of 1), with it
    // it reads its finished cells from the cache.
    let out = dir.join("m3");
    let env = [
        ("OUT", out.display().to_string()),
        ("GRID", GRID.to_string()),
    ];
    let o = sbatch("validity.sbatch", &[], &env, Some((2, 1)))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("SHARDS"));
    let mut env2 = env.to_vec();
    env2.push(("SHARDS", "3".into()));
    let o = ok(sbatch("validity.sbatch", &[], &env2, Some((2, 1))));
    assert!(String::from_utf8_lossy(&o.stderr).contains("(0 still to run"));
    let o = ok(sbatch("validity.sbatch", &["status"], &env, None));
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("validity: 4/4 cells done"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_shard_runs_and_reports_only_its_cells() {
    let dir = tmp("shard");
    let v = json_of(&grid_args(&["--shard", "1/3", "--json"], &dir));
    assert_eq!(v["shard"]["index"], 1);
    assert_eq!(v["shard"]["count"], 3);
    assert_eq!(v["plan_cells"], 4);
    let idx: Vec<u64> = v["cells"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["index"].as_u64().unwrap())
        .collect();
    assert_eq!(idx, [1]);
    // Cell 1 of the sweep order (N, then modes, then g) is g = 1, N = 2.
    assert_eq!(
        (v["cells"][0]["g"].as_f64(), v["cells"][0]["n"].as_u64()),
        (Some(1.0), Some(2))
    );
    assert!(v["cells"][0]["excess_all"].is_number() && v.get("zero_d").is_none());
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, ["cache"], "a shard writes only the cache");
    // The status of the whole grid and of each shard, one line each or one JSON document.
    let whole = json_of(&grid_args(&["--status", "--json"], &dir));
    assert_eq!(
        (whole["cells_done"].as_u64(), whole["cells_total"].as_u64()),
        (Some(1), Some(4))
    );
    assert!(whole["shard"].is_null());
    assert!(whole["remaining_seconds"].as_f64().unwrap() > 0.0);
    let mine = json_of(&grid_args(&["--status", "--shard", "1/3", "--json"], &dir));
    assert_eq!(
        (mine["cells_done"].as_u64(), mine["cells_total"].as_u64()),
        (Some(1), Some(1))
    );
    assert_eq!(mine["steps_done"], mine["steps_total"]);
    let other = json_of(&grid_args(&["--status", "--shard", "0/3", "--json"], &dir));
    assert_eq!(
        (other["cells_done"].as_u64(), other["cells_total"].as_u64()),
        (Some(0), Some(2))
    );
    assert_eq!(other["steps_done"], 0);
    let per_cell: u64 = whole["cells"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["steps_total"].as_u64().unwrap())
        .sum();
    assert_eq!(whole["steps_total"].as_u64(), Some(per_cell));
    let line = fvk().args(grid_args(&["--status"], &dir)).output().unwrap();
    let text = String::from_utf8_lossy(&line.stdout);
    assert_eq!(text.lines().count(), 1, "{text}");
    assert!(text.starts_with("validity: 1/4 cells done") && text.contains("left on 2 cores"));
    // The table says which shard.
    let t = fvk()
        .args(grid_args(&["--shard", "1/3"], &dir))
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&t.stdout).starts_with("shard 1/3: cells 1 of the plan's 4"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn a_bad_shard_is_refused_naming_the_flag_and_its_form() {
    for bad in [
        "3/2", "2/2", "0/0", "1", "x/3", "-1/2", "1/2/3", "1.5/3", "",
    ] {
        refuses(
            &["validity", "--g", "0", "--n", "2", "--shard", bad],
            &["--shard", "K/M", "0 <= K < M"],
        );
    }
    refuses(&["validity", "--g", "0,0.1,0"], &["--g", "repeat"]);
    refuses(&["validity", "--n", "2,2"], &["--n", "repeat"]);
}

#[test]
fn the_shards_of_a_plan_partition_its_cells() {
    use fvk_sce::validity::{Plan, Shard, ValidityParams};
    let p = ValidityParams {
        gs: vec![0.0, 0.5, 1.0],
        ns: vec![2, 3],
        modes: vec![
            fvk_sce::modes::ModeKind::Square,
            fvk_sce::modes::ModeKind::Disk,
        ],
        ..ValidityParams::default()
    };
    let plan = Plan::new(&p).unwrap();
    assert_eq!(plan.cells.len(), 12);
    for m in 1..=13 {
        let mut seen = vec![0; 12];
        for k in 0..m {
            for i in plan.indices(Some(Shard::new(k, m).unwrap())) {
                assert_eq!(i % m, k);
                seen[i] += 1;
            }
        }
        assert!(seen.iter().all(|&c| c == 1), "M = {m}: {seen:?}");
    }
    assert_eq!(plan.indices(None), (0..12).collect::<Vec<_>>());
}

#[test]
fn an_interrupted_shard_keeps_every_saved_chunk_and_resumes_to_the_same_cells() {
    use fvk_sce::langevin::Quiet;
    use fvk_sce::validity::{Plan, Shard, ValidityParams};
    let p = ValidityParams {
        gs: vec![0.0, 1.0],
        ns: vec![2],
        modes: vec![fvk_sce::modes::ModeKind::Square],
        seconds_at_12: 0.5,
        runs: 2,
        seed: 3,
        ..ValidityParams::default()
    };
    let plan = Plan::new(&p).unwrap();
    let shard = Shard::new(1, 2).unwrap();
    let cfg = &plan.cells[1].0;
    let every = (cfg.steps / 100).max(1000);
    assert!(cfg.steps > 4 * every, "the cell needs several chunks");
    let dir = tmp("interrupted");
    // Stop after the third saved chunk, as a killed process would after it.
    let mut chunks = 0;
    let mut hook = || {
        chunks += 1;
        if chunks == 3 {
            Err(fvk_sce::Error::Interrupted)
        } else {
            Ok(())
        }
    };
    assert!(plan
        .sweep_shard(shard, &dir, &Quiet, &mut |_, _| {}, &mut hook)
        .is_err());
    let st = plan.status(&dir, Some(shard));
    assert_eq!(st.cells_done, 0);
    assert_eq!(
        st.steps_done,
        3 * every * cfg.runs as u64,
        "the saved chunks are in the cache"
    );
    let resumed = plan
        .sweep_shard(shard, &dir, &Quiet, &mut |_, _| {}, &mut || Ok(()))
        .unwrap();
    let fresh_dir = tmp("uninterrupted");
    let fresh = plan
        .sweep_shard(shard, &fresh_dir, &Quiet, &mut |_, _| {}, &mut || Ok(()))
        .unwrap();
    assert_eq!(resumed, fresh);
    assert_eq!(
        std::fs::read(fvk_sce::report::cache::path(&dir, cfg)).unwrap(),
        std::fs::read(fvk_sce::report::cache::path(&fresh_dir, cfg)).unwrap()
    );
    std::fs::remove_dir_all(&dir).ok();
    std::fs::remove_dir_all(&fresh_dir).ok();
}

#[test]
fn a_shard_killed_mid_cell_resumes_from_its_cache_to_the_same_map() {
    let dir = tmp("killed");
    let (want_json, _) = single_sweep(&dir.join("single"));
    let out = dir.join("sharded");
    let cache = out.join("cache");
    // Kill the only shard (0/1) with SIGKILL as soon as its first chunk is on disk.
    let mut child = Command::new(FVK)
        .args(grid_args(&["--shard", "0/1"], &out))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    loop {
        let saved = std::fs::read_dir(&cache).is_ok_and(|d| {
            d.filter_map(|e| e.ok())
                .any(|e| e.file_name().to_string_lossy().starts_with("sim-"))
        });
        if saved || child.try_wait().unwrap().is_some() {
            break;
        }
        assert!(
            started.elapsed().as_secs() < 60,
            "no chunk saved within a minute"
        );
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    let st = json_of(&grid_args(&["--status", "--json"], &out));
    let partial = st["cells"].as_array().unwrap().iter().any(|c| {
        let (d, t) = (
            c["steps_done"].as_u64().unwrap(),
            c["steps_total"].as_u64().unwrap(),
        );
        d > 0 && d < t
    });
    assert!(partial, "killed after a cell finished, not mid-cell: {st}");
    assert!(st["cells_done"].as_u64() < Some(4));
    // The collecting call resumes the killed cell from its last chunk and runs the rest.
    fvk().args(grid_args(&[], &out)).assert().success();
    assert!(std::fs::read(out.join("validity.json")).unwrap() == want_json);
    std::fs::remove_dir_all(&dir).ok();
}
