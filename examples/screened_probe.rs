use fvk_sce::continuum::screened::{ScreenedGamma, ScreenedProblem};
use fvk_sce::model::Noise;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let g: f64 = a[1].parse().unwrap();
    let white = a[2] == "white";
    let dc: f64 = a[3].parse().unwrap();
    let qmin: f64 = a.get(4).map(|s| s.parse().unwrap()).unwrap_or(1e-6);
    let mut p = ScreenedProblem::new(
        g,
        if white {
            Noise::White
        } else {
            Noise::Conserved
        },
    );
    p.components = dc;
    p.q_min = qmin;
    let t = std::time::Instant::now();
    match ScreenedGamma::solve(p) {
        Ok(s) => {
            eprintln!(
                "sweeps {} residual {:e} in {:.3} s",
                s.sweeps,
                s.residual,
                t.elapsed().as_secs_f64()
            );
            let mut q = 1.0f64;
            while q >= qmin {
                println!(
                    "{q:.3e} u={:.6e} z={:.5} P={:.4}",
                    s.u(q),
                    s.exponent(q),
                    s.screening(q)
                );
                q /= 10.0;
            }
            let eta = 4.0 / (dc + (16.0 - 2.0 * dc + dc * dc).sqrt());
            println!("closed form 4-eta = {:.5}", 4.0 - eta);
        }
        Err(e) => println!("error: {e}"),
    }
}
