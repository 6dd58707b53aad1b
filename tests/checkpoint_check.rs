//! The one check of a checkpoint (`Checkpoint::validate`, `from_json`, `read`) against every
//! corruption of a real file: each is refused as bad input (exit code 2) naming the field, none
//! panics or allocates by an edited size, and every file a run writes (finished or not, each
//! integrator's optional state) passes. The counts it checks against come from an independent
//! route: the batch counts by brute force over the steps.

use fvk_sce::error::Param;
use fvk_sce::langevin::checkpoint::merge_named;
use fvk_sce::langevin::validate::{batch_counts, independent_count};
use fvk_sce::langevin::{merge, simulate, Checkpoint, Integrator, LangevinSim, Quiet, SimConfig};
use fvk_sce::modes::{ModeKind, ModeSet};
use serde_json::{json, Value};

fn cfg(integrator: Integrator, corr: Option<usize>) -> SimConfig {
    SimConfig {
        g: 0.5,
        n: 4,
        modes: ModeKind::Square,
        dt: if integrator.sampler() { 0.3 } else { 1e-3 },
        steps: 3_000,
        burn_in: 1_000,
        runs: 2,
        seed: 3,
        integrator,
        linear: false,
        first_run: 0,
        sce_start: false,
        corr_lags: corr,
        precision: Default::default(),
        noise: if integrator.sampler() {
            fvk_sce::model::Noise::White
        } else {
            Default::default()
        },
    }
}

/// A finished run of `c` as the JSON a file would hold.
fn finished(c: &SimConfig) -> Value {
    let plan = LangevinSim::new(c, None).unwrap();
    let plan = if c.integrator.sampler() {
        plan.with_autocorr(16).unwrap()
    } else {
        plan
    };
    let (ck, _) = plan.run(None, 700, &Quiet, &mut |_| Ok(())).unwrap();
    serde_json::to_value(&ck).unwrap()
}

/// The check's verdict on `v`: `Ok` or the message of its error (which must be bad input).
fn verdict(v: &Value) -> Result<(), String> {
    let bytes = serde_json::to_vec(v).unwrap();
    match Checkpoint::from_json(&bytes, Param::Inputs, "run.json") {
        Ok(_) => Ok(()),
        Err(e) => {
            assert_eq!(e.exit_code(), 2, "{e}");
            Err(e.to_string())
        }
    }
}

fn refused(v: &Value, field: &str) {
    match verdict(v) {
        Ok(()) => panic!("a checkpoint with {field} corrupted passed"),
        Err(msg) => assert!(
            msg.contains("run.json") && msg.contains(field),
            "{field}: {msg}"
        ),
    }
}

#[test]
fn every_file_a_run_writes_passes_finished_or_not() {
    for (integ, corr) in [
        (Integrator::Euler, None),
        (Integrator::ExpLm, Some(16)),
        (Integrator::Rock, None),
        (Integrator::MalaExp, None),
    ] {
        let c = cfg(integ, corr);
        assert_eq!(verdict(&finished(&c)), Ok(()), "{integ:?}");
        // Every intermediate checkpoint too, burn-in and batches part-way.
        let mut seen = 0;
        let plan = LangevinSim::new(&c, None).unwrap();
        let plan = if integ.sampler() {
            plan.with_autocorr(16).unwrap()
        } else {
            plan
        };
        plan.run(None, 450, &Quiet, &mut |ck| {
            seen += 1;
            ck.validate(Param::Resume, "partial")
        })
        .unwrap();
        assert!(seen >= 6);
        assert_eq!(
            verdict(&serde_json::to_value(plan.start()).unwrap()),
            Ok(())
        );
    }
}

#[test]
fn batch_counts_are_those_of_the_steps_one_by_one() {
    for (steps, burn_in) in [(3_000u64, 1_000u64), (17, 3), (10, 0), (1_000_003, 999)] {
        let mut c = cfg(Integrator::Euler, None);
        (c.steps, c.burn_in) = (steps, burn_in);
        let span = steps - burn_in;
        for step in [0, burn_in, burn_in + 1, (steps + burn_in) / 2, steps] {
            let mut want = [0u64; 10];
            for s in burn_in + 1..=step {
                let b = (((s - burn_in - 1) as u128 * 10 / span as u128) as usize).min(9);
                want[b] += 1;
            }
            assert_eq!(batch_counts(&c, step), want, "{steps} {burn_in} {step}");
        }
    }
}

#[test]
fn mode_counts_are_those_of_the_mode_sets() {
    for kind in [ModeKind::Square, ModeKind::Disk] {
        for n in [1usize, 2, 4, 7, 20] {
            let ms = ModeSet::new(kind, n).unwrap();
            let listed = fvk_sce::langevin::stats::independent_of(&ms).len();
            assert_eq!(independent_count(kind, n, usize::MAX), Some(listed));
            assert_eq!(listed, (ms.modes().len()) / 2);
        }
    }
    // An absurd N is refused by its count, not summed or allocated.
    assert_eq!(independent_count(ModeKind::Disk, usize::MAX, 40), None);
    assert_eq!(independent_count(ModeKind::Square, usize::MAX, 40), None);
}

#[test]
fn every_corruption_is_refused_naming_its_field() {
    let good = finished(&cfg(Integrator::ExpLm, Some(16)));
    let edit = |f: &dyn Fn(&mut Value)| {
        let mut v = good.clone();
        f(&mut v);
        v
    };
    // The field cut to 3 of its 40 modes.
    refused(
        &edit(&|v| v["runs"][0]["xi"].as_array_mut().unwrap().truncate(3)),
        "runs[0].xi",
    );
    // Only the second run's field cut.
    refused(
        &edit(&|v| v["runs"][1]["xi"].as_array_mut().unwrap().truncate(39)),
        "runs[1].xi",
    );
    // One of the declared two runs.
    refused(
        &edit(&|v| v["runs"].as_array_mut().unwrap().truncate(1)),
        "runs",
    );
    refused(
        &edit(&|v| v["runs"][0]["sums"][0].as_array_mut().unwrap().truncate(5)),
        "runs[0].sums[0]",
    );
    refused(
        &edit(&|v| v["runs"][0]["counts"].as_array_mut().unwrap().truncate(4)),
        "runs[0].sums/counts",
    );
    refused(
        &edit(&|v| v["runs"][0]["sums"].as_array_mut().unwrap().truncate(3)),
        "runs[0].sums/counts",
    );
    refused(
        &edit(&|v| {
            for c in v["runs"][0]["counts"].as_array_mut().unwrap() {
                *c = json!(0);
            }
        }),
        "runs[0].counts[0]",
    );
    for n in [8, 1, 16000] {
        refused(&edit(&|v| v["config"]["n"] = json!(n)), "runs[0].xi");
    }
    refused(&edit(&|v| v["config"]["n"] = json!(1u64 << 40)), "config.n");
    refused(
        &edit(&|v| v["config"]["modes"] = json!("disk")),
        "runs[0].xi",
    );
    refused(&edit(&|v| v["config"]["dt"] = json!(-1.0)), "config.dt");
    refused(
        &edit(&|v| v["config"]["burn_in"] = json!(5_000)),
        "config.burn_in",
    );
    refused(&edit(&|v| v["config"]["runs"] = json!(3)), "runs:");
    refused(&edit(&|v| v["config"]["g"] = json!(-0.5)), "config.g");
    refused(
        &edit(&|v| v["config"]["first_run"] = json!(u64::MAX)),
        "config.first_run",
    );
    refused(
        &edit(&|v| v["config"]["corr_lags"] = json!(15)),
        "config.corr_lags",
    );
    refused(
        &edit(&|v| v["runs"][0]["step"] = json!(3_001)),
        "runs[0].step",
    );
    refused(
        &edit(&|v| v["runs"][0]["step"] = json!(2_000)),
        "runs[0].counts",
    );
    refused(
        &edit(&|v| v["runs"][0]["xi"][2] = json!([f64::NAN.to_bits(), 0])),
        "runs[0].xi[2]",
    );
    refused(
        &edit(&|v| v["runs"][0]["sums"][4][1] = json!((-1.0f64).to_bits())),
        "runs[0].sums[4][1]",
    );
    refused(
        &edit(&|v| v["runs"][1]["rng"]["s"] = json!([0, 0, 0, 0])),
        "runs[1].rng",
    );
    // The correlator: its lags, its counts, its levels, missing where the config asks.
    refused(
        &edit(&|v| v["runs"][0]["corr"]["p"] = json!(8)),
        "runs[0].corr",
    );
    refused(
        &edit(&|v| v["runs"][0]["corr"]["levels"][0]["counts"][3] = json!(7)),
        "runs[0].corr: level 0",
    );
    refused(
        &edit(&|v| {
            v["runs"][0]["corr"]["levels"]
                .as_array_mut()
                .unwrap()
                .truncate(2)
        }),
        "runs[0].corr",
    );
    refused(
        &edit(&|v| {
            v["runs"][0]["corr"]["levels"][1]["re"]
                .as_array_mut()
                .unwrap()
                .pop();
        }),
        "runs[0].corr: level 1: re",
    );
    refused(
        &edit(&|v| {
            v["runs"][1].as_object_mut().unwrap().remove("corr");
        }),
        "runs[1].corr",
    );
    refused(&edit(&|v| v["version"] = json!(1)), "format 1");
    // Not JSON of a checkpoint at all.
    let text = serde_json::to_string(&good).unwrap();
    let cut = &text.as_bytes()[..text.len() / 2];
    let e = Checkpoint::from_json(cut, Param::Inputs, "run.json").unwrap_err();
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("run.json"), "{e}");
}

#[test]
fn the_samplers_and_the_stabilised_steps_own_state_is_checked() {
    let mala = finished(&cfg(Integrator::MalaExp, None));
    let mut v = mala.clone();
    v["runs"][0]["mh"]["accepted"] = json!(10_000);
    refused(&v, "runs[0].mh");
    let mut v = mala.clone();
    v["runs"][0]["mh"]["proposed"] = json!(5);
    refused(&v, "runs[0].mh");
    let mut v = mala.clone();
    v["runs"][0]["acf"]["offset"].as_array_mut().unwrap().pop();
    refused(&v, "runs[0].acf");
    let mut v = mala.clone();
    v["runs"][1]["acf"]["orbits"][0] = json!([99, 99]);
    refused(&v, "runs[1].acf");
    let rock = finished(&cfg(Integrator::Rock, None));
    let mut v = rock.clone();
    v["runs"][0]["rock"]["stages"] = json!(0);
    refused(&v, "runs[0].rock");
    let mut v = rock;
    v["runs"][0].as_object_mut().unwrap().remove("rock");
    refused(&v, "runs[0].rock");
}

#[test]
fn merge_checks_every_part_and_never_overflows_the_run_indices() {
    let c = cfg(Integrator::Euler, None);
    let (a, _) = simulate(&c, None, 3_000, &Quiet, &mut |_| Ok(())).unwrap();
    let mut b = a.clone();
    b.config.first_run = usize::MAX;
    b.config.runs = 2;
    let e = merge(vec![a.clone(), b.clone()]).unwrap_err();
    assert_eq!(e.exit_code(), 2);
    assert!(
        e.to_string().contains("[1]") && e.to_string().contains("first_run"),
        "{e}"
    );
    // first_run = 2⁶⁴ − 1 with one run, merged with a job at 1.
    let mut one = a.clone();
    one.config.runs = 1;
    one.runs.truncate(1);
    let mut last = one.clone();
    last.config.first_run = usize::MAX;
    let mut second = one.clone();
    second.config.first_run = 1;
    let e = merge_named(vec![("a.json".into(), second), ("b.json".into(), last)]).unwrap_err();
    assert_eq!(e.exit_code(), 2);
    assert!(e.to_string().contains("b.json"), "{e}");
    // A corrupt part is named by its position.
    let mut bad = a.clone();
    bad.runs[1].xi.truncate(3);
    let e = merge(vec![a, bad]).unwrap_err();
    assert!(
        e.to_string().contains("[1]") && e.to_string().contains("runs[1].xi"),
        "{e}"
    );
}
