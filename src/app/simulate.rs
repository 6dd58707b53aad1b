//! The simulator's commands: `simulate` (its configuration from the arguments, the run through
//! [`super::ensemble::run_ensemble`]) and `plot simulation`, and `simulate`'s result as JSON or
//! tables (also `merge`'s). Arguments in, library calls, results out: no physics here.

use super::ensemble::{read_checkpoint, run_ensemble};
use super::{mode_kind, noise_of, tables};
use crate::cli::{IntegratorArg, PlotSimArgs, PrecisionArg, SimulateArgs, StepArg};
use fvk_sce::error::{Param, Range};
use fvk_sce::langevin::LangevinSim;
use fvk_sce::output::{plot, to_json, write_file};
use fvk_sce::{Error, Result};
use serde_json::json;

pub(crate) fn simulate(a: SimulateArgs) -> Result<()> {
    use fvk_sce::analysis::simulation::SimResult;
    use fvk_sce::langevin::{self as sim, Integrator, SimConfig};
    let (g, n, kind) = (a.lattice.g, a.lattice.n, mode_kind(a.lattice.modes));
    let integrator = match a.integrator {
        IntegratorArg::Euler => Integrator::Euler,
        IntegratorArg::Exp => Integrator::Exp,
        IntegratorArg::Lm => Integrator::Lm,
        IntegratorArg::ExpLm => Integrator::ExpLm,
        IntegratorArg::Rock => Integrator::Rock,
        IntegratorArg::ExpRock => Integrator::ExpRock,
    };
    // Validate the cheap fields before the burn-in default solves the lattice SCE.
    let mut cfg = SimConfig {
        g,
        n,
        modes: kind,
        // `auto` is set from the SCE below; 1 stands in for the checks that precede it.
        dt: match a.dt {
            StepArg::Fixed(dt) => dt,
            StepArg::Auto => 1.0,
        },
        steps: a.steps,
        burn_in: 0,
        runs: a.runs,
        seed: a.seed,
        integrator,
        linear: a.linear,
        first_run: a.first_run,
        sce_start: a.sce_start,
        // 16 lags per level: Ramírez et al.'s default, 8 points per octave of lag.
        corr_lags: a.corr_lags.or(a.correlations.then_some(16)),
        precision: match a.precision {
            None => sim::config::DEFAULT_PRECISION,
            Some(PrecisionArg::F64) => sim::Precision::F64,
            Some(PrecisionArg::F32) => sim::Precision::F32,
        },
        noise: noise_of(a.lattice.noise),
    };
    cfg.validate()?;
    // Before the SCE's solve: a size that cannot fit is refused at once.
    cfg.check_memory(None)?;
    if a.dt == StepArg::Auto {
        sim::advice::check_auto(&cfg)?;
    }
    // The lattice SCE of the mode set, solved once: the burn-in default, the exponential
    // integrators' linear part, the SCE start and the analysis all read it.
    let ms = fvk_sce::modes::ModeSet::new(kind, n)?;
    let sce = fvk_sce::lattice::sce_gamma(&cfg.model()?)?;
    if a.dt == StepArg::Auto {
        cfg.dt = sim::advice::advised_dt(g, &ms, &sce);
    }
    cfg.burn_in = match a.burn_in {
        Some(b) => b,
        None => sim::burn_in_for(sce[ms.index(1, 0)], cfg.dt, a.steps),
    };
    cfg.validate()?;
    let plan = LangevinSim::new(&cfg, Some(sce))?;
    let ran = run_ensemble(
        &plan,
        a.resume.as_deref(),
        a.out.as_deref(),
        a.checkpoint_every,
        "steps",
    )?;
    let (ck, rate) = (ran.checkpoint, ran.rate);
    let start = fvk_sce::theory::Theory::new()?.fit_start(g);
    let sce = plan.sce().expect("the plan holds the SCE it was given");
    let r = SimResult::from_parts(&ck, rate, sce, start)?;
    print_sim(&r, a.output.json);
    Ok(())
}

/// `simulate`'s result (and a merged simulation's): one JSON document, or tables.
pub(crate) fn print_sim(r: &fvk_sce::analysis::simulation::SimResult, json: bool) {
    if json {
        println!("{}", to_json(r));
        return;
    }
    if !r.config.noise.is_conserved() {
        println!(
            "{} noise (no fits of eq:S_n: that form is the conserved noise's)",
            r.config.noise.name()
        );
    }
    tables::simulation(r);
}

pub(crate) fn plot_simulation(a: PlotSimArgs) -> Result<()> {
    let theory = fvk_sce::theory::Theory::new()?;
    use fvk_sce::analysis::simulation::SimResult;
    let mut results = Vec::new();
    for p in &a.inputs {
        let ck = read_checkpoint(Param::Inputs, p)?;
        if ck.runs.iter().any(|r| r.step < ck.config.steps) {
            return Err(Error::bad(Param::Inputs, p.display(), Range::Finished));
        }
        results.push(SimResult::with_theory(&ck, f64::NAN, &theory)?);
    }
    let (kind, n) = (results[0].config.modes, results[0].config.n);
    let gs: Vec<f64> = results.iter().map(|r| r.config.g).collect();
    let sce = (n >= 3)
        .then(|| fvk_sce::analysis::lattice_report::ab_scan(&gs, kind, n, &theory))
        .transpose()?;
    use fvk_sce::analysis::sim_vs_sce::{ab_theory_curve, fit_curves};
    let fits: Vec<_> = results.iter().map(fit_curves).collect();
    let ab = ab_theory_curve(&results, &theory);
    let f1 = a.out_dir.join("sim_structure.svg");
    write_file(
        &f1,
        &plot::LineChart::render_panels(&plot::sim_structure_panels(&results, &fits), 2)?,
    )?;
    let f2 = a.out_dir.join("sim_ab.svg");
    write_file(
        &f2,
        &plot::LineChart::render_panels(&plot::sim_ab_panels(&results, sce.as_ref(), &ab), 2)?,
    )?;
    if a.output.json {
        println!("{}", to_json(&json!({"results": results, "sce": sce})));
    } else {
        println!("wrote {}\nwrote {}", f1.display(), f2.display());
    }
    Ok(())
}
