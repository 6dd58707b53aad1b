//! White noise beside the paper's conserved noise (THEORY.md §10): the linear limit's exact
//! S_n = 1/(2g|n|⁴), the lattice operators with the weight w_l = 1, and the configuration's
//! serialised form (conserved configurations keep theirs).

use fvk_sce::langevin::{moments, simulate, Integrator, Quiet, SimConfig};
use fvk_sce::lattice::fft::FftOperator;
use fvk_sce::lattice::naive::NaiveOperator;
use fvk_sce::lattice::Operator;
use fvk_sce::model::{Model, Noise};
use fvk_sce::modes::{ModeKind, ModeSet};

fn linear_white(integrator: Integrator, dt: f64) -> SimConfig {
    SimConfig {
        g: 0.5,
        n: 3,
        modes: ModeKind::Square,
        dt,
        steps: 20_000,
        burn_in: 1_000,
        runs: 16,
        seed: 7,
        integrator,
        linear: true,
        first_run: 0,
        sce_start: false,
        corr_lags: None,
        precision: Default::default(),
        noise: Noise::White,
    }
}

#[test]
fn the_white_noise_linear_limit_is_one_over_2_g_n_to_the_fourth_mode_by_mode() {
    // The exponential integrator is exact for an OU mode at any dt; with white noise the
    // stationary variance is 1/(2g|n|⁴), not the conserved 1/(2g|n|²): at |n| = 3√2 the two
    // differ by a factor 18, so a wrong weight cannot pass.
    let c = linear_white(Integrator::Exp, 0.02);
    let (ck, _) = simulate(&c, None, 20_000, &Quiet, &mut |_| Ok(())).unwrap();
    let m = moments(&ck).unwrap();
    let mut worst: f64 = 0.0;
    for (j, &(x, y)) in m.modes.iter().enumerate() {
        let n2 = (x * x + y * y) as f64;
        let expect = 1.0 / (2.0 * c.g * n2 * n2);
        let z = (m.s_mode[j] - expect) / m.s_mode_err[j];
        worst = worst.max(z.abs());
    }
    // 24 modes, each pull t-distributed with 15 dof: P(|t| > 5) ≈ 1.6e-4 per mode.
    assert!(worst < 5.0, "worst pull {worst}");
}

#[test]
fn the_lattice_operators_agree_with_white_noise_and_differ_from_conserved() {
    for kind in [ModeKind::Square, ModeKind::Disk] {
        let ms = ModeSet::new(kind, 5).unwrap();
        let white = Model::with_noise(0.2, ms.clone(), Noise::White).unwrap();
        let conserved = Model::new(0.2, ms.clone()).unwrap();
        let mut gamma = vec![0.0; ms.side() * ms.side()];
        for (x, y) in ms.modes() {
            gamma[ms.index(x, y)] = 1.0 + ((x * 7 + y * 3).rem_euclid(5)) as f64;
        }
        let len = gamma.len();
        let (mut a, mut b, mut c) = (vec![0.0; len], vec![0.0; len], vec![0.0; len]);
        NaiveOperator::new(&white).apply(&gamma, &mut a);
        FftOperator::new(&white).apply(&gamma, &mut b);
        FftOperator::new(&conserved).apply(&gamma, &mut c);
        let mut differs = false;
        for (x, y) in ms.modes() {
            let i = ms.index(x, y);
            assert!(((a[i] - b[i]) / a[i]).abs() < 1e-13, "{kind:?} ({x},{y})");
            differs |= ((a[i] - c[i]) / a[i]).abs() > 0.1;
        }
        assert!(differs, "the weight changed nothing");
    }
}

#[test]
fn a_conserved_configuration_keeps_its_json_and_white_noise_is_named() {
    let mut c = linear_white(Integrator::Euler, 0.01);
    c.noise = Noise::Conserved;
    let conserved = serde_json::to_string(&c).unwrap();
    assert!(!conserved.contains("noise"), "{conserved}");
    let back: SimConfig = serde_json::from_str(&conserved).unwrap();
    assert_eq!(back.noise, Noise::Conserved);
    c.noise = Noise::White;
    let white = serde_json::to_string(&c).unwrap();
    assert!(white.contains("\"noise\":\"white\""), "{white}");
    assert_eq!(serde_json::from_str::<SimConfig>(&white).unwrap(), c);
}
