//! The dynamic screened closure (THEORY.md §11) against the checks that pin its factors: without
//! screening it is the first-order SCE, in the adiabatic limit the screened closure; with white
//! noise the fluctuation–dissipation theorem holds and S_n is the static SCSA's (the screened
//! closure with white noise) while C_n(t) is not one exponential; dC_n/dt(0⁺) = −D_n/2 for every
//! mode (Itô). The FFT momentum sums against every pair on random input, and the multi-scale
//! route against the dense uniform-grid one.

use fvk_sce::lattice::dynamic::sums::{DirectSums, FftSums, Geometry, MomentumSums};
use fvk_sce::lattice::dynamic::{self, Approximation, DynamicParams, DynamicSolution};
use fvk_sce::lattice::{sce_gamma, sce_gamma_with, Closure};
use fvk_sce::model::{Model, Noise};
use fvk_sce::modes::{ModeKind, ModeSet};
use fvk_sce::observe::Quiet;

fn model(g: f64, kind: ModeKind, n: usize, noise: Noise) -> Model {
    Model::with_noise(g, ModeSet::new(kind, n).unwrap(), noise).unwrap()
}

/// S_n = D_n/(2Γ_n) per mode of a lattice solution Γ (grid layout).
fn s_of(m: &Model, gamma: &[f64]) -> Vec<f64> {
    m.modes
        .modes()
        .iter()
        .map(|&(x, y)| m.noise.weight((x * x + y * y) as f64) / (2.0 * gamma[m.modes.index(x, y)]))
        .collect()
}

fn max_rel(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x / y - 1.0).abs())
        .fold(0.0, f64::max)
}

fn params(ap: Approximation, per_decade: f64) -> DynamicParams {
    let mut p = DynamicParams {
        approximation: ap,
        tol: 1e-11,
        ..Default::default()
    };
    p.span.per_decade = per_decade;
    p
}

fn solve(m: &Model, p: &DynamicParams) -> DynamicSolution {
    dynamic::solve(m, 1.0, p, &Quiet).unwrap()
}

/// f'(t_j) from the Lagrange polynomial through the six nodes nearest t_j (one-sided at the
/// ends).
fn derivative(t: &[f64], f: &[f64], j: usize) -> f64 {
    let s = j.saturating_sub(2).min(t.len() - 6);
    let x: Vec<f64> = (s..s + 6).map(|i| t[i]).collect();
    let mut d = 0.0;
    for l in 0..6 {
        // L_l'(t_j) = Σ_{m≠l} 1/(x_l − x_m) Π_{k≠l,m} (t_j − x_k)/(x_l − x_k)
        let mut sum = 0.0;
        for mi in 0..6 {
            if mi == l {
                continue;
            }
            let mut prod = 1.0 / (x[l] - x[mi]);
            for k in 0..6 {
                if k != l && k != mi {
                    prod *= (t[j] - x[k]) / (x[l] - x[k]);
                }
            }
            sum += prod;
        }
        d += sum * f[s + l];
    }
    d
}

#[test]
fn without_screening_it_is_the_first_order_sce_and_every_c_is_one_exponential() {
    for (kind, n, g, noise) in [
        (ModeKind::Square, 2, 0.1, Noise::Conserved),
        (ModeKind::Disk, 3, 0.0, Noise::Conserved),
        (ModeKind::Disk, 3, 0.1, Noise::White),
    ] {
        let m = model(g, kind, n, noise);
        let sol = solve(&m, &params(Approximation::FirstOrder, 20.0));
        let first = s_of(&m, &sce_gamma(&m).unwrap());
        let err = max_rel(&sol.s, &first);
        assert!(
            err < 1e-9,
            "{kind:?} N = {n}: S against the first order {err:e}"
        );
        let shape = (0..sol.s.len())
            .map(|i| sol.non_exponentiality(i).abs())
            .fold(0.0, f64::max);
        assert!(
            shape < 1e-5,
            "C_n is e^(-Γt) there: non-exponentiality {shape:e}"
        );
    }
}

#[test]
fn the_adiabatic_limit_is_the_screened_closure() {
    for noise in [Noise::Conserved, Noise::White] {
        let m = model(0.1, ModeKind::Square, 2, noise);
        let sol = solve(&m, &params(Approximation::Adiabatic, 30.0));
        let screened = s_of(&m, &sce_gamma_with(&m, Closure::Screened).unwrap());
        let err = max_rel(&sol.s, &screened);
        assert!(
            err < 1e-6,
            "{noise:?}: S against the screened closure {err:e}"
        );
    }
}

#[test]
fn with_white_noise_the_statics_are_the_scsa_and_the_fdt_holds() {
    let m = model(0.1, ModeKind::Square, 2, Noise::White);
    let sol = solve(&m, &params(Approximation::Dynamic, 30.0));
    let screened = s_of(&m, &sce_gamma_with(&m, Closure::Screened).unwrap());
    let err = max_rel(&sol.s, &screened);
    assert!(err < 1e-6, "S against the static SCSA {err:e}");
    // R(t) = −(2/D) dC/dt with D = 1, at every node.
    let t = &sol.times;
    let mut worst: f64 = 0.0;
    for i in 0..sol.s.len() {
        let (r, c) = (sol.r_row(i), sol.c_row(i));
        for (j, &rj) in r.iter().enumerate().take(t.len()) {
            worst = worst.max((rj + 2.0 * derivative(t, c, j)).abs());
        }
    }
    assert!(worst < 1e-4, "R(t) + 2 C'(t) up to {worst:e}");
    // … while C_n(t) is not one exponential.
    let shape = (0..sol.s.len())
        .map(|i| sol.non_exponentiality(i))
        .fold(0.0, f64::max);
    assert!(shape > 0.05, "largest non-exponentiality {shape}");
}

#[test]
fn every_mode_starts_to_decay_at_the_ito_rate() {
    for noise in [Noise::Conserved, Noise::White] {
        let m = model(0.0, ModeKind::Disk, 4, noise);
        let sol = solve(&m, &params(Approximation::Dynamic, 20.0));
        for (i, &(x, y)) in sol.modes.iter().enumerate() {
            let d = noise.weight((x * x + y * y) as f64);
            let slope = derivative(&sol.times, sol.c_row(i), 0);
            assert!(
                (slope / (-d / 2.0) - 1.0).abs() < 1e-4,
                "{noise:?} n = ({x}, {y}): C'(0) = {slope}, −D/2 = {}",
                -d / 2.0
            );
        }
    }
}

/// A fixed-seed LCG in [0, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn the_fft_sums_agree_with_every_pair_on_random_input() {
    let mut rng = Lcg(7);
    for (kind, n) in [(ModeKind::Disk, 5), (ModeKind::Square, 3)] {
        let geo = Geometry::new(&ModeSet::new(kind, n).unwrap());
        let nt = 3;
        let (m, mm) = (geo.modes.len(), geo.stress.len());
        let mut rand = |k: usize| (0..k).map(|_| rng.next() - 0.3).collect::<Vec<f64>>();
        let (r, c, w, wc) = (rand(m * nt), rand(m * nt), rand(mm * nt), rand(mm * nt));
        let mut direct = DirectSums::new(&geo);
        let mut fast = FftSums::new(&geo);
        let (mut p1, mut q1, mut p2, mut q2) = (
            vec![0.0; mm * nt],
            vec![0.0; mm * nt],
            vec![0.0; mm * nt],
            vec![0.0; mm * nt],
        );
        direct.bubbles(&r, &c, nt, &mut p1, &mut q1);
        fast.bubbles(&r, &c, nt, &mut p2, &mut q2);
        let scale = p1.iter().chain(&q1).fold(0.0f64, |a, x| a.max(x.abs()));
        for i in 0..mm * nt {
            assert!((p1[i] - p2[i]).abs() < 1e-11 * scale, "Π^R at {i}");
            assert!((q1[i] - q2[i]).abs() < 1e-11 * scale, "Π^C at {i}");
        }
        let (mut s1, mut k1, mut s2, mut k2) = (
            vec![0.0; m * nt],
            vec![0.0; m * nt],
            vec![0.0; m * nt],
            vec![0.0; m * nt],
        );
        direct.self_energies(&r, &c, &w, &wc, nt, &mut s1, &mut k1);
        fast.self_energies(&r, &c, &w, &wc, nt, &mut s2, &mut k2);
        let scale = s1.iter().chain(&k1).fold(0.0f64, |a, x| a.max(x.abs()));
        for i in 0..m * nt {
            assert!((s1[i] - s2[i]).abs() < 1e-11 * scale, "σ at {i}");
            assert!((k1[i] - k2[i]).abs() < 1e-11 * scale, "Σ^K at {i}");
        }
    }
}

/// Richardson's h² extrapolation of the dense route from steps h and h/2 (in units of 1/max Γ).
fn dense_extrapolated(m: &Model, h: f64) -> Vec<f64> {
    let p = DynamicParams {
        tol: 1e-11,
        ..Default::default()
    };
    let a = dynamic::solve_dense(m, 1.0, h, &p).unwrap().s;
    let b = dynamic::solve_dense(m, 1.0, h / 2.0, &p).unwrap().s;
    a.iter().zip(&b).map(|(a, b)| b + (b - a) / 3.0).collect()
}

#[test]
fn the_multiscale_route_agrees_with_the_dense_one() {
    let m = model(0.1, ModeKind::Square, 2, Noise::Conserved);
    let dense = dense_extrapolated(&m, 0.08);
    let fast = solve(&m, &params(Approximation::Dynamic, 20.0)).s;
    let err = max_rel(&fast, &dense);
    assert!(err < 1e-4, "fast against dense: {err:e}");
    // The dynamic closure is not the screened one with conserved noise: the test can fail.
    let screened = s_of(&m, &sce_gamma_with(&m, Closure::Screened).unwrap());
    assert!(max_rel(&fast, &screened) > 1e-2);
}

/// The target sizes of the dense comparison (N = 3–4), about 10 CPU minutes:
/// `cargo test --release --test dynamic_closure -- --ignored`.
#[test]
#[ignore]
fn the_multiscale_route_agrees_with_the_dense_one_at_n_3_and_4() {
    for (kind, n, g) in [
        (ModeKind::Square, 3, 0.1),
        (ModeKind::Disk, 4, 0.0),
        (ModeKind::Disk, 4, 0.1),
    ] {
        let m = model(g, kind, n, Noise::Conserved);
        let dense = dense_extrapolated(&m, 0.04);
        for pd in [15.0, 20.0, 30.0] {
            let fast = solve(&m, &params(Approximation::Dynamic, pd)).s;
            let err = max_rel(&fast, &dense);
            eprintln!("{kind:?} N = {n} g = {g}: {pd} per decade, fast against dense {err:.2e}");
            if pd >= 20.0 {
                assert!(err < 1e-4, "{kind:?} N = {n} g = {g}: {err:e}");
            }
        }
    }
}

/// Where rounding keeps the sweep's change above `tol` (here a tolerance of 1e-15 nothing
/// reaches), the iteration stops after [`dynamic::STALL_SWEEPS`] sweeps without a new
/// smallest change and returns that best iterate, whose S agrees with the default tolerance's
/// solution to that tolerance, instead of sweeping to the cap.
#[test]
fn a_change_stalled_by_rounding_returns_the_best_iterate() {
    let m = model(0.1, ModeKind::Square, 6, Noise::White);
    let loose = dynamic::solve(&m, 1.0, &DynamicParams::default(), &Quiet).unwrap();
    let p = DynamicParams {
        tol: 1e-15,
        ..Default::default()
    };
    let tight = dynamic::solve(&m, 1.0, &p, &Quiet).unwrap();
    assert!(
        tight.residual > p.tol && tight.residual <= dynamic::ROUNDING_FLOOR,
        "residual {}",
        tight.residual
    );
    assert!(
        tight.sweeps >= dynamic::STALL_SWEEPS && tight.sweeps < p.max_sweeps,
        "{} sweeps",
        tight.sweeps
    );
    let err = max_rel(&tight.s, &loose.s);
    assert!(err < 1e-8, "S moved by {err:.2e}");
}

/// A run that hits the cap names the smallest change it reached, a finite number (it used
/// to say NaN).
#[test]
fn hitting_the_sweep_cap_names_the_change_reached() {
    let m = model(0.1, ModeKind::Square, 4, Noise::Conserved);
    let p = DynamicParams {
        max_sweeps: 3,
        depth: 0,
        mixing: 0.05,
        ..Default::default()
    };
    let e = dynamic::solve(&m, 1.0, &p, &Quiet).unwrap_err().to_string();
    assert!(e.contains("after 3 sweeps"), "{e}");
    assert!(!e.contains("NaN"), "{e}");
    let value: f64 = e
        .split("residual ")
        .nth(1)
        .and_then(|t| t.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no residual in: {e}"));
    assert!(value.is_finite() && value > p.tol, "{e}");
}
