//! Steps of one run's stepper and nothing else, for counting a step's instructions: the SCE,
//! the plans and the start field are built first, then `steps` calls of `Stepper::step` run in
//! `run_steps`, which callgrind can isolate (instruction counts do not depend on machine load,
//! unlike wall-clock time on a shared machine).
//!
//! Run: `valgrind --tool=callgrind --toggle-collect='*run_steps*'
//! target/release/examples/step_profile 20 euler f32 200`, then `callgrind_annotate`; the
//! collected total over `steps` is the cost of a step. Arguments: N, integrator, precision
//! (f32 or f64), steps; without valgrind it prints the wall-clock and CPU time per step.

use fvk_sce::langevin::rng::Rng;
use fvk_sce::langevin::stepper::Stepper;
use fvk_sce::langevin::{Integrator, LangevinSim, Precision};
use fvk_sce::modes::{ModeKind, ModeSet};
use std::hint::black_box;
use std::time::Instant;

#[path = "common/step.rs"]
mod step;

/// `steps` steps; kept out of line so that a profiler can collect this call alone.
#[inline(never)]
fn run_steps(sp: &mut Stepper, rng: &mut Rng, steps: u64) -> bool {
    let mut ok = true;
    for _ in 0..steps {
        ok &= black_box(sp.step(rng));
    }
    ok
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let usage = "usage: step_profile N INTEGRATOR f32|f64 STEPS";
    let arg = |i: usize| args.get(i).map(String::as_str).expect(usage);
    let n: usize = arg(1).parse().expect("N: a positive integer");
    let integrator = [
        Integrator::Euler,
        Integrator::Exp,
        Integrator::Lm,
        Integrator::ExpLm,
    ]
    .into_iter()
    .find(|i| i.name() == arg(2))
    .expect("integrator: euler, exp, lm or exp-lm");
    let precision = match arg(3) {
        "f32" => Precision::F32,
        "f64" => Precision::F64,
        p => panic!("precision {p}: f32 or f64"),
    };
    let steps: u64 = arg(4).parse().expect("STEPS: a positive integer");
    let cfg = step::step_config(n, integrator, precision, steps);
    let ms = ModeSet::new(ModeKind::Square, n).expect("N in range");
    let sce = fvk_sce::lattice::sce_gamma(&fvk_sce::model::Model::new(0.1, ms).unwrap()).unwrap();
    let sim = LangevinSim::new(&cfg, Some(sce)).unwrap();
    let start = sim.start();
    let mut sp = sim.stepper();
    sp.load(&start.runs[0]);
    let mut rng = Rng::new(3);
    let (t, cpu) = (Instant::now(), fvk_sce::sysinfo::cpu_seconds());
    let ok = run_steps(&mut sp, &mut rng, steps);
    let per = t.elapsed().as_secs_f64() / steps as f64;
    let per_cpu = (fvk_sce::sysinfo::cpu_seconds() - cpu) / steps as f64;
    // CPU time leaves out the time the process waited for a core, which wall time on a shared
    // machine includes.
    println!(
        "N = {n}, {}, {}: {:.2} us per step wall, {:.2} us CPU (finite: {ok})",
        integrator.name(),
        precision.name(),
        per * 1e6,
        per_cpu * 1e6
    );
}
