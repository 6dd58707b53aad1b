//! Where the Langevin equation's stiffness sits, and what it costs the integrators that could
//! lift Euler's step limit:
//! (1) the Jacobian J of the drift −g|n|⁴ξ − N(ξ) at a stationary state, by central differences
//!     on the real coordinates (Re ξ_n, Im ξ_n) of the independent modes: its symmetry, its
//!     spectrum, its diagonal, against the SCE Γ_n that the exponential integrator treats exactly;
//! (2) preconditioned CG iterations for the trapezoidal (implicit midpoint) step
//!     (I − hJ/2) x = b, the implicit scheme that keeps the stationary variance of a linear SDE
//!     exact for any h — each iteration costs one J·v, about one cubic-term evaluation;
//! (3) the stationary-variance ratio of the stabilised explicit SK-ROCK scheme (Abdulle,
//!     Almuslimani & Vilmart 2018) on dx = −λx dt + dW against p = hλ, beside Euler's
//!     1/(1 − p/2).
//!
//! Run: `cargo run --release --example langevin_stiffness [-- --n 20 --g 0.1]` (about a minute
//! at N = 20: a 20,000-step Euler run from the SCE Gaussian supplies the state, then 2·1,680
//! cubic evaluations and one 1,680² symmetric eigenproblem). `--state FILE --run K` takes run K
//! of a `simulate --out` checkpoint instead. Writes docs/data/langevin_stiffness.csv.

use fvk_sce::langevin::cubic::Cubic;
use fvk_sce::langevin::rng::Rng;
use fvk_sce::langevin::sim::{simulate, Checkpoint, Integrator, Quiet, SimConfig};
use fvk_sce::modes::{ModeKind, ModeSet};
use nalgebra::{DMatrix, DVector, SymmetricEigen};
use rustfft::num_complex::Complex;

type C = Complex<f64>;

fn arg(name: &str) -> Option<String> {
    let a: Vec<String> = std::env::args().collect();
    a.iter()
        .position(|x| x == name)
        .and_then(|i| a.get(i + 1).cloned())
}

/// The drift on real coordinates, with the pseudo-spectral cubic term.
struct Drift {
    cubic: Cubic,
    modes: Vec<(usize, i64, i64)>,
    partner: Vec<Option<usize>>,
    g: f64,
    spec: Vec<C>,
    out: Vec<C>,
}

impl Drift {
    fn new(g: f64, ms: &ModeSet) -> Self {
        let cubic = Cubic::new(ms);
        let modes = cubic.half_modes().to_vec();
        let partner = modes
            .iter()
            .map(|&(_, x, y)| (y == 0).then(|| cubic.index(-x, 0)))
            .collect();
        let len = cubic.spectrum_len();
        Drift {
            cubic,
            modes,
            partner,
            g,
            spec: vec![C::new(0.0, 0.0); len],
            out: vec![C::new(0.0, 0.0); len],
        }
    }

    fn dim(&self) -> usize {
        2 * self.modes.len()
    }

    fn eval(&mut self, x: &[f64], f: &mut [f64]) {
        let k = self.modes.len();
        for (j, &(i, _, _)) in self.modes.iter().enumerate() {
            self.spec[i] = C::new(x[j], x[k + j]);
            if let Some(p) = self.partner[j] {
                self.spec[p] = self.spec[i].conj();
            }
        }
        self.cubic.eval(&self.spec, &mut self.out);
        for (j, &(i, kx, ky)) in self.modes.iter().enumerate() {
            let n4 = ((kx * kx + ky * ky) as f64).powi(2);
            let v = -self.spec[i] * (self.g * n4) - self.out[i];
            f[j] = v.re;
            f[k + j] = v.im;
        }
    }
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    let i = (q * (sorted.len() - 1) as f64).round() as usize;
    sorted[i]
}

/// Jacobi-preconditioned CG on A = I − (h/2)J; iterations to a relative residual `tol`.
fn cg_iterations(j: &DMatrix<f64>, h: f64, b: &DVector<f64>, tol: f64) -> usize {
    let n = b.len();
    let a = DMatrix::<f64>::identity(n, n) - j * (h / 2.0);
    let pinv: DVector<f64> = DVector::from_iterator(n, (0..n).map(|i| 1.0 / a[(i, i)]));
    let mut x = DVector::<f64>::zeros(n);
    let mut r = b.clone();
    let mut z = r.component_mul(&pinv);
    let mut p = z.clone();
    let mut rz = r.dot(&z);
    let bn = b.norm();
    for it in 0..1000 {
        if r.norm() <= tol * bn {
            return it;
        }
        let ap = &a * &p;
        let alpha = rz / p.dot(&ap);
        x += &p * alpha;
        r -= &ap * alpha;
        z = r.component_mul(&pinv);
        let rz2 = r.dot(&z);
        p = &z + &p * (rz2 / rz);
        rz = rz2;
    }
    1000
}

/// SK-ROCK with s stages and damping η on dx = −λx dt + dW, h = 1, p = λ: the step is
/// x' = R x + S Q with Q the Brownian increment; returns the stationary variance S²/(1 − R²)
/// over the exact 1/(2p), and the stability bound L_s = 2ω₀/ω₁.
fn skrock_ratio(s: usize, eta: f64, p: f64) -> (f64, f64) {
    let w0 = 1.0 + eta / (s * s) as f64;
    let mut t = vec![1.0, w0];
    for j in 2..=s {
        t.push(2.0 * w0 * t[j - 1] - t[j - 2]);
    }
    // T_s'(w0) = s U_{s-1}(w0).
    let mut u = vec![1.0, 2.0 * w0];
    for j in 2..s {
        u.push(2.0 * w0 * u[j - 1] - u[j - 2]);
    }
    let w1 = t[s] / (s as f64 * u[s - 1]);
    let l = 2.0 * w0 / w1;
    let lam = -p;
    // Stages as (coefficient of x, coefficient of Q).
    let (mu1, nu1, ka1) = (w1 / w0, s as f64 * w1 / 2.0, s as f64 * w1 / w0);
    let k0 = (1.0, 0.0);
    let mut km2 = k0;
    let mut km1 = (1.0 + mu1 * lam, mu1 * lam * nu1 + ka1);
    for j in 2..=s {
        let mu = 2.0 * w1 * t[j - 1] / t[j];
        let nu = 2.0 * w0 * t[j - 1] / t[j];
        let ka = -t[j - 2] / t[j];
        let k = (
            (mu * lam + nu) * km1.0 + ka * km2.0,
            (mu * lam + nu) * km1.1 + ka * km2.1,
        );
        km2 = km1;
        km1 = k;
    }
    let (r, sq) = km1;
    (sq * sq / (1.0 - r * r) * 2.0 * p, l)
}

fn main() {
    let n: usize = arg("--n").and_then(|s| s.parse().ok()).unwrap_or(20);
    let g: f64 = arg("--g").and_then(|s| s.parse().ok()).unwrap_or(0.1);
    let ms = ModeSet::new(ModeKind::Square, n).expect("--n must be >= 1");
    let mut drift = Drift::new(g, &ms);
    let dim = drift.dim();
    let k = dim / 2;

    // (1) A stationary state.
    let xi: Vec<(u64, u64)> = if let Some(file) = arg("--state") {
        let run: usize = arg("--run").and_then(|s| s.parse().ok()).unwrap_or(0);
        let txt = std::fs::read_to_string(&file).expect("--state: cannot read the file");
        let ck: Checkpoint = serde_json::from_str(&txt).expect("--state: not a checkpoint");
        assert!(
            ck.config.n == n && ck.config.g == g,
            "--state: other n or g"
        );
        ck.runs[run].xi.clone()
    } else {
        // Euler at the paper's dt, scaled with the stiffness ∝ N⁴ for other N, from the SCE
        // Gaussian: 20,000 steps relax every mode with |n| ≳ 3 many times.
        let dt = 1e-6 * (20.0 / n as f64).powi(4);
        let cfg = SimConfig {
            g,
            n,
            modes: ModeKind::Square,
            dt,
            steps: 20_000,
            burn_in: 0,
            runs: 1,
            seed: 11,
            integrator: Integrator::Euler,
            linear: false,
            first_run: 0,
            sce_start: true,
            corr_lags: None,
            precision: Default::default(),
            noise: Default::default(),
        };
        let (ck, _) = simulate(&cfg, None, u64::MAX, &Quiet, &mut |_| Ok(())).expect("run");
        eprintln!(
            "state: Euler dt = {:.2e}, {} steps from the SCE Gaussian",
            cfg.dt, cfg.steps
        );
        ck.runs[0].xi.clone()
    };
    let mut x0 = vec![0.0; dim];
    for (j, &(re, im)) in xi.iter().enumerate() {
        x0[j] = f64::from_bits(re);
        x0[k + j] = f64::from_bits(im);
    }
    let rms = (x0.iter().map(|v| v * v).sum::<f64>() / dim as f64).sqrt();
    let eps = 1e-6 * rms;
    let mut jac = DMatrix::<f64>::zeros(dim, dim);
    let (mut fp, mut fm) = (vec![0.0; dim], vec![0.0; dim]);
    let mut x = x0.clone();
    for c in 0..dim {
        x[c] = x0[c] + eps;
        drift.eval(&x, &mut fp);
        x[c] = x0[c] - eps;
        drift.eval(&x, &mut fm);
        x[c] = x0[c];
        for r in 0..dim {
            jac[(r, c)] = (fp[r] - fm[r]) / (2.0 * eps);
        }
    }
    if let Some(path) = arg("--dump") {
        // J (row-major f64, little-endian) and per real coordinate: kx, ky, SCE Γ_n (for
        // linear analyses of integrators outside this program).
        let gamma =
            fvk_sce::lattice::sce_gamma(&fvk_sce::model::Model::new(g, ms.clone()).unwrap())
                .expect("lattice SCE");
        let mut bytes = Vec::with_capacity(8 * dim * dim);
        for r in 0..dim {
            for c in 0..dim {
                bytes.extend_from_slice(&jac[(r, c)].to_le_bytes());
            }
        }
        std::fs::write(format!("{path}.bin"), bytes).expect("--dump: write");
        let mut meta = String::from("kx,ky,gamma\n");
        for part in 0..2 {
            let _ = part;
            for &(_, x, y) in &drift.modes {
                meta += &format!("{x},{y},{:e}\n", gamma[ms.index(x, y)]);
            }
        }
        std::fs::write(format!("{path}.csv"), meta).expect("--dump: write");
        eprintln!("wrote {path}.bin and {path}.csv");
        return;
    }
    let asym = (&jac - jac.transpose()).abs().max() / jac.abs().max();
    let js = (&jac + jac.transpose()) * 0.5;
    let eig = SymmetricEigen::new(js.clone()).eigenvalues;
    let mut lam: Vec<f64> = eig.iter().map(|v| -v).collect();
    lam.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let mut diag: Vec<f64> = (0..dim).map(|i| -js[(i, i)]).collect();
    diag.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let gamma = fvk_sce::lattice::sce_gamma(&fvk_sce::model::Model::new(g, ms.clone()).unwrap())
        .expect("lattice SCE");
    let mut sce: Vec<f64> = drift
        .modes
        .iter()
        .map(|&(_, x, y)| gamma[ms.index(x, y)])
        .collect();
    // The exponential integrator's explicit remainder: J + Γ (Γ on both coordinates of a mode).
    let mut rem = js.clone();
    for (j, gm) in sce.iter().enumerate() {
        rem[(j, j)] += gm;
        rem[(k + j, k + j)] += gm;
    }
    let mut lam_rem: Vec<f64> = SymmetricEigen::new(rem)
        .eigenvalues
        .iter()
        .map(|v| -v)
        .collect();
    lam_rem.sort_by(|a, b| a.partial_cmp(b).unwrap());
    sce.sort_by(|a, b| a.partial_cmp(b).unwrap());
    let gn4 = g * (2.0 * (n * n) as f64).powi(2);
    let negative = lam.iter().filter(|v| **v < 0.0).count();

    println!("N = {n}, g = {g}: {dim} real coordinates");
    println!("relative asymmetry of J (central differences): {asym:.1e}");
    println!("eigenvalues of -J below zero (growing directions): {negative} of {dim}");
    println!();
    println!(
        "| quantile | eig(-J) | diag(-J) | SCE Gamma_n | eig(-J - Gamma) (exp's explicit part) |"
    );
    println!("|---|---|---|---|---|");
    let mut csv =
        String::from("quantile,eig_minus_J,diag_minus_J,sce_gamma,eig_minus_J_minus_gamma\n");
    for q in [0.0, 0.01, 0.05, 0.25, 0.5, 0.75, 0.95, 0.99, 1.0] {
        let (a, b, c, d) = (
            quantile(&lam, q),
            quantile(&diag, q),
            quantile(&sce, q),
            quantile(&lam_rem, q),
        );
        println!("| {q} | {a:.3e} | {b:.3e} | {c:.3e} | {d:.3e} |");
        csv += &format!("{q},{a:.6e},{b:.6e},{c:.6e},{d:.6e}\n");
    }
    let lmax = lam[dim - 1];
    println!();
    println!(
        "max eig(-J) = {lmax:.3e} = {:.2} x max SCE Gamma = {:.2} x g|n|^4 at the corner; Euler's linear limit 2/max eig = {:.2e}",
        lmax / sce[k - 1],
        lmax / gn4,
        2.0 / lmax
    );

    // (2) Trapezoidal step: CG iterations.
    println!();
    println!("| h | cond(I - hJ/2) | CG iterations, rel. residual 1e-3 | 1e-6 |");
    println!("|---|---|---|---|");
    let mut rng = Rng::new(5);
    let b = DVector::from_iterator(dim, (0..dim).map(|_| rng.normal()));
    csv += "\nh,condition,cg_1e-3,cg_1e-6\n";
    for h in [5e-6, 1e-5, 2e-5, 3e-5, 4e-5] {
        let (lo, hi) = (1.0 + h / 2.0 * lam[0], 1.0 + h / 2.0 * lmax);
        let cond = if lo > 0.0 { hi / lo } else { f64::INFINITY };
        let (i3, i6) = (
            cg_iterations(&js, h, &b, 1e-3),
            cg_iterations(&js, h, &b, 1e-6),
        );
        println!("| {h:.0e} | {cond:.1} | {i3} | {i6} |");
        csv += &format!("{h:e},{cond:.3},{i3},{i6}\n");
    }

    // (3) SK-ROCK's stationary variance.
    println!();
    let ps = [0.1, 0.5, 1.0, 2.0, 3.0, 5.0, 8.0];
    print!("| scheme | L |");
    for p in ps {
        print!(" p = {p} |");
    }
    println!();
    println!("|---|---|{}", "---|".repeat(ps.len()));
    print!("| Euler | 2 |");
    for p in ps {
        if p < 2.0 {
            print!(" {:.3} |", 1.0 / (1.0 - p / 2.0));
        } else {
            print!(" unstable |");
        }
    }
    println!();
    csv += "\nscheme,stages,L,p,variance_ratio\n";
    for s in [2usize, 3, 5, 8] {
        let (_, l) = skrock_ratio(s, 0.05, 1.0);
        print!("| SK-ROCK s = {s} | {l:.1} |");
        for p in ps {
            let (r, _) = skrock_ratio(s, 0.05, p);
            if p < l {
                print!(" {r:.3} |");
                csv += &format!("skrock,{s},{l:.3},{p},{r:.6}\n");
            } else {
                print!(" unstable |");
            }
        }
        println!();
    }
    std::fs::write("docs/data/langevin_stiffness.csv", csv)
        .expect("write docs/data/langevin_stiffness.csv");
    eprintln!("wrote docs/data/langevin_stiffness.csv");
}
