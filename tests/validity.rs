//! The validity map: its bands (the edges of docs/benchmarks.md scaled to N, the excess as the
//! mean over the band's modes with its error between runs), the plan of a cell, and a tiny sweep that resumes from
//! its cache to the same numbers.

use fvk_sce::analysis::validity::{
    band_edges, bands, versus_zero_d, with_screened, Band, Prediction,
};
use fvk_sce::langevin::stats::{UnitKind, Units};
use fvk_sce::model::Model;
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::validity::{plan_cell, Plan, ValidityParams};

#[test]
fn the_bands_are_the_benchmark_bands_scaled_to_n() {
    let e = band_edges(20, 20.0 * 2f64.sqrt());
    let want = [1.0, 2.0, 3.0, 6.0, 10.0, 15.0, 20.0, 25.0];
    assert_eq!(&e[..want.len()], &want);
    assert!((e[want.len()] - 20.0 * 2f64.sqrt()).abs() < 1e-6 && e.len() == want.len() + 1);
    // N = 12: 6·12/20 = 3.6, 6, 9, 12, 15 below n_max = 16.97.
    let e = band_edges(12, 12.0 * 2f64.sqrt());
    for (a, b) in e.iter().zip([1.0, 2.0, 3.0, 3.6, 6.0, 9.0, 12.0, 15.0]) {
        assert!((a - b).abs() < 1e-9, "{e:?}");
    }
}

#[test]
fn a_band_s_excess_is_the_mean_over_its_modes_with_the_error_between_runs() {
    // Synthetic units on the square N = 2: run r gives S = S_pred(1 + k/100 + δ_r) on the k-th
    // orbit, with a run offset δ_r shared by every mode of the run (a slow mode). The band
    // mean's error must be the scatter of the band means between runs, whatever the number of
    // orbits: averaging over orbits does not reduce a fluctuation they share.
    let ms = ModeSet::new(ModeKind::Square, 2).unwrap();
    let model = Model::new(0.5, ms.clone()).unwrap();
    let gamma: Vec<f64> = (0..ms.side() * ms.side()).map(|i| 1.0 + i as f64).collect();
    let modes: Vec<(i64, i64)> = ms
        .modes()
        .into_iter()
        .filter(|&(x, y)| y > 0 || (y == 0 && x > 0))
        .collect();
    let orbit_of = |x: i64, y: i64| fvk_sce::langevin::orbit(x, y)[0];
    let mut reps: Vec<(i64, i64)> = modes.iter().map(|&(x, y)| orbit_of(x, y)).collect();
    reps.sort_unstable();
    reps.dedup();
    let k_of = |m: (i64, i64)| reps.iter().position(|r| *r == m).unwrap() as f64;
    let pred = Prediction::from_gamma(&model, &modes, &gamma);
    let offsets = [0.03, -0.01, 0.02, -0.04, 0.0];
    let values: Vec<Vec<f64>> = offsets
        .iter()
        .map(|d| {
            modes
                .iter()
                .enumerate()
                .map(|(j, &(x, y))| pred.s[j] * (1.0 + k_of(orbit_of(x, y)) / 100.0 + d))
                .collect()
        })
        .collect();
    let u = Units {
        modes: modes.clone(),
        values,
        kind: UnitKind::Runs,
    };
    let (b, all) = bands(&u, &pred, &ms);
    // Orbits at |n| = 1, √2, 2, √5, √8: bands 1–2 hold two, 2–3 hold three.
    assert_eq!(b.iter().map(|x| x.orbits).collect::<Vec<_>>(), vec![2, 3]);
    // The offsets' own standard error: every band's and the |n| ≥ 2 mean's error.
    let r = offsets.len() as f64;
    let mean_d = offsets.iter().sum::<f64>() / r;
    let se = (offsets.iter().map(|d| (d - mean_d).powi(2)).sum::<f64>() / (r - 1.0) / r).sqrt();
    for band in &b {
        let inside: Vec<usize> = (0..modes.len())
            .filter(|&j| {
                let (x, y) = modes[j];
                let n = ((x * x + y * y) as f64).sqrt();
                n >= band.n_lo - 1e-9
                    && (n < band.n_hi - 1e-9 || (band.n_hi - ms.n_max()).abs() < 1e-9)
            })
            .collect();
        let want = inside
            .iter()
            .map(|&j| k_of(orbit_of(modes[j].0, modes[j].1)) / 100.0 + mean_d)
            .sum::<f64>()
            / inside.len() as f64;
        assert!((band.excess - want).abs() < 1e-12, "{band:?} vs {want}");
        assert!((band.excess_err - se).abs() < 1e-12, "{band:?} vs {se}");
        assert_eq!(band.dof, 4);
        let phi = inside.iter().map(|&j| pred.phi[j]).sum::<f64>() / inside.len() as f64;
        assert!((band.phi - phi).abs() < 1e-12);
    }
    let all = all.unwrap();
    assert!((all.err - se).abs() < 1e-12 && all.dof == 4);

    // A second prediction 10 % above the first in every mode (Γ/1.1): each band's excess
    // against it is (1 + x)/1.1 − 1 with the error σ/1.1, since the band mean is linear in
    // S/S_pred; the first-order fields stay as they were.
    let gamma2: Vec<f64> = gamma.iter().map(|g| g / 1.1).collect();
    let pred2 = Prediction::from_gamma(&model, &modes, &gamma2);
    let mut b2 = b.clone();
    let all2 = with_screened(&mut b2, &u, &pred2, &ms).unwrap();
    for (x, y) in b.iter().zip(&b2) {
        assert_eq!(
            (x.excess, x.excess_err, x.phi),
            (y.excess, y.excess_err, y.phi)
        );
        let (e, s) = (y.excess_screened.unwrap(), y.excess_screened_err.unwrap());
        assert!((e - ((1.0 + x.excess) / 1.1 - 1.0)).abs() < 1e-12, "{y:?}");
        assert!((s - x.excess_err / 1.1).abs() < 1e-12, "{y:?}");
    }
    assert!((all2.value - ((1.0 + all.value) / 1.1 - 1.0)).abs() < 1e-12);
}

#[test]
fn the_zero_d_comparison_counts_bands_on_each_side() {
    let c = fvk_sce::zero_d::at_phi(fvk_sce::zero_d::Field::Complex, 0.8).excess;
    let mk = |excess: f64| Band {
        n_lo: 3.0,
        n_hi: 4.0,
        excess,
        excess_err: 0.001,
        dof: 7,
        phi: 0.8,
        orbits: 3,
        excess_screened: None,
        excess_screened_err: None,
        excess_dynamic: None,
        excess_dynamic_err: None,
    };
    let bs = [mk(c + 0.05), mk(c - 0.05), mk(c)];
    let v = versus_zero_d(bs.iter()).unwrap();
    assert_eq!((v.bands, v.above_complex, v.below_complex), (3, 1, 1));
    assert!(v.mean_minus_complex.abs() < 1e-12);
}

#[test]
fn a_cell_is_planned_from_its_sce_and_a_tiny_sweep_resumes_from_its_cache() {
    let p = ValidityParams {
        gs: vec![0.0, 1.0],
        ns: vec![2],
        modes: vec![ModeKind::Square],
        seconds_at_12: 0.5,
        runs: 2,
        seed: 4,
        ..ValidityParams::default()
    };
    let ms = ModeSet::new(ModeKind::Square, 2).unwrap();
    let sce =
        fvk_sce::lattice::sce_gamma(&fvk_sce::model::Model::new(1.0, ms.clone()).unwrap()).unwrap();
    let c = plan_cell(1.0, 2, ModeKind::Square, &sce, &p);
    let g1 = sce[ms.index(1, 0)];
    assert!(c.dt <= 0.25 / g1 + 1e-15 && c.burn_in as f64 * c.dt >= 3.0 / g1 - c.dt);
    assert!(c.sce_start && c.steps > c.burn_in);

    let dir = std::env::temp_dir().join(format!("fvk-validity-{}", std::process::id()));
    let plan = Plan::new(&p).unwrap();
    let mut seen = 0;
    let a = plan
        .sweep(&dir, &fvk_sce::langevin::Quiet, &mut |_, _| seen += 1)
        .unwrap();
    assert_eq!(seen, 2);
    assert!(a
        .cells
        .iter()
        .all(|c| c.error.is_none() && !c.bands.is_empty()));
    // The screened closure is read against the same runs: at g = 0 it screens the stress, so
    // its Γ is lower and its S higher than the first order's in every band, and the excess
    // against it smaller; at g = 1 the two nearly agree (Π ∝ 1/g² once g|n|⁴ dominates Γ).
    for c in &a.cells {
        assert!(c.screened_error.is_none() && c.excess_all_screened.is_some());
        for b in &c.bands {
            let (x, xs) = (b.excess, b.excess_screened.unwrap());
            if c.g == 0.0 {
                assert!(xs < x - 0.05, "g = 0: {b:?}");
            } else {
                assert!(xs < x && x - xs < 0.05, "g = 1: {b:?}");
            }
        }
    }
    let b = plan
        .sweep(&dir, &fvk_sce::langevin::Quiet, &mut |_, _| {})
        .unwrap();
    assert_eq!(a, b, "the cached sweep differs");
    // And it was read, not rerun: a planned dt such as 0.25/max Γ must survive the JSON round
    // trip of the cache exactly (serde_json's float_roundtrip), or the configuration would not
    // match and every cell would be simulated again.
    for (cfg, _) in &plan.cells {
        assert_eq!(
            fvk_sce::report::cache::remaining_steps(&dir, cfg),
            0,
            "cell g = {} was not found in the cache",
            cfg.g
        );
    }
    // Bad input names the list.
    let mut bad = p.clone();
    bad.ns = vec![1];
    assert_eq!(Plan::new(&bad).unwrap_err().exit_code(), 2);
    bad = p.clone();
    bad.gs = vec![-1.0];
    assert_eq!(Plan::new(&bad).unwrap_err().exit_code(), 2);
    std::fs::remove_dir_all(&dir).ok();
}

/// Counts the simulator's steps: whether a sweep ran anything.
#[derive(Default)]
struct Steps(std::sync::atomic::AtomicU64);

impl fvk_sce::langevin::Observe for Steps {
    fn advance(&self, steps: u64) {
        self.0
            .fetch_add(steps, std::sync::atomic::Ordering::Relaxed);
    }
}

impl Steps {
    fn ran(&self) -> u64 {
        self.0.load(std::sync::atomic::Ordering::Relaxed)
    }
}

#[test]
fn a_cell_that_failed_twice_is_recorded_reported_and_rerun_only_when_asked() {
    use fvk_sce::validity::cache::{failure_path, read_failure, write_failure};
    let p = ValidityParams {
        gs: vec![0.0, 1.0],
        ns: vec![2],
        modes: vec![ModeKind::Square],
        seconds_at_12: 0.3,
        runs: 2,
        seed: 6,
        ..ValidityParams::default()
    };
    let dir = std::env::temp_dir().join(format!("fvk-validity-failed-{}", std::process::id()));
    std::fs::remove_dir_all(&dir).ok();
    let mut plan = Plan::new(&p).unwrap();
    // Cell 0 at 10⁴ times its planned step: the explicit cubic term blows up at dt and dt/2.
    plan.cells[0].0.dt *= 1e4;
    let (bad, good) = (plan.cells[0].0.clone(), plan.cells[1].0.clone());

    let first = Steps::default();
    let a = plan.sweep(&dir, &first, &mut |_, _| {}).unwrap();
    let reason = a.cells[0].error.clone().expect("cell 0 failed");
    assert!(first.ran() > 0 && a.cells[0].bands.is_empty() && a.cells[1].error.is_none());
    assert!(failure_path(&dir, &bad).exists());
    assert_eq!(read_failure(&dir, &bad).as_deref(), Some(reason.as_str()));

    // The status says so and plans nothing more for it; with retries it plans the cell again.
    let st = plan.status(&dir, None);
    assert!(st.cache_found);
    assert_eq!((st.cells_done, st.cells_failed, st.cells_total), (1, 1, 2));
    assert_eq!(st.cells[0].failed.as_deref(), Some(reason.as_str()));
    assert!(!st.cells[0].done && st.remaining_seconds == 0.0);
    let retrying = plan.clone().retry_failed(true);
    assert!(retrying.status(&dir, None).remaining_seconds > 0.0);

    // A later sweep reads the record instead of rerunning the cell: with the record's reason
    // replaced, that is the reason it reports (a rerun would report, and record, its own).
    write_failure(&dir, &bad, "as recorded").unwrap();
    let b = plan.sweep(&dir, &Steps::default(), &mut |_, _| {}).unwrap();
    assert_eq!(b.cells[0].error.as_deref(), Some("as recorded"));
    assert_eq!(b.cells[1], a.cells[1]);

    // Asked to, it runs the cell again, which fails again with its own reason, recorded again.
    let c = retrying
        .sweep(&dir, &Steps::default(), &mut |_, _| {})
        .unwrap();
    assert_eq!(c.cells[0].error.as_deref(), Some(reason.as_str()));
    assert_eq!(read_failure(&dir, &bad).as_deref(), Some(reason.as_str()));

    // A record is dropped when a retried cell succeeds: record a failure for the good cell,
    // which a plain sweep then reports without running it and a retrying sweep clears.
    write_failure(&dir, &good, "recorded by the test").unwrap();
    let d = plan.sweep(&dir, &Steps::default(), &mut |_, _| {}).unwrap();
    assert_eq!(d.cells[1].error.as_deref(), Some("recorded by the test"));
    let e = retrying
        .sweep(&dir, &Steps::default(), &mut |_, _| {})
        .unwrap();
    assert!(e.cells[1].error.is_none() && !e.cells[1].bands.is_empty());
    assert!(!failure_path(&dir, &good).exists());
    assert_eq!(e.cells[1], a.cells[1], "the good cell is the cached one");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_status_of_a_directory_without_a_cache_says_so() {
    let p = ValidityParams {
        gs: vec![0.1],
        ns: vec![2],
        modes: vec![ModeKind::Disk],
        seconds_at_12: 0.3,
        runs: 2,
        seed: 1,
        ..ValidityParams::default()
    };
    let dir = std::env::temp_dir().join(format!("fvk-validity-nocache-{}", std::process::id()));
    std::fs::remove_dir_all(&dir).ok();
    let st = Plan::new(&p).unwrap().status(&dir, None);
    assert!(!st.cache_found);
    assert_eq!((st.cells_done, st.cells_total), (0, 1));
    assert!(st.remaining_seconds > 0.0 && st.steps_done == 0);
}

#[test]
fn the_time_estimate_is_the_measured_step_cost_where_measured_and_between_it_elsewhere() {
    use fvk_sce::validity::{step_seconds, steps_per_second, MEASURED_STEP_US};
    // Where measured, the measured cost, or the model where the steps alone ran faster.
    for &(n, us) in &MEASURED_STEP_US {
        let want = us.max(1e6 / steps_per_second(n));
        assert!(
            (step_seconds(n) * 1e6 - want).abs() < 1e-9 * want,
            "N = {n}"
        );
    }
    // Between measured half-widths the ratio to the model is interpolated, so the estimate
    // lies between the model scaled by the two neighbours' ratios (at least 1).
    for w in MEASURED_STEP_US.windows(2) {
        let r = |(n, us): (usize, f64)| (us * 1e-6 * steps_per_second(n)).max(1.0);
        let (lo, hi) = (r(w[0]).min(r(w[1])), r(w[0]).max(r(w[1])));
        for n in w[0].0 + 1..w[1].0 {
            let ratio = step_seconds(n) * steps_per_second(n);
            assert!(
                ratio >= lo - 1e-12 && ratio <= hi + 1e-12,
                "N = {n}: {ratio}"
            );
        }
    }
    // Outside the table the end ratios hold: N = 1 and 40 are planned like N = 4 and 24.
    let end = |n: usize| step_seconds(n) * steps_per_second(n);
    assert!((end(1) - end(4)).abs() < 1e-12 && (end(40) - end(24)).abs() < 1e-12);
}
