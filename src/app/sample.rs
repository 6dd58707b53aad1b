//! `fvk-sce sample`: the sampler's configuration from its arguments, the run (checkpoints,
//! resume, progress) through the same ensemble as `simulate`, and its result as JSON or tables.

use super::ensemble::run_ensemble;
use super::tables;
use crate::cli::{ProposalArg, SampleArgs};
use fvk_sce::analysis::sampling::SampleResult;
use fvk_sce::langevin::{self as sim, Checkpoint, Integrator, LangevinSim, SimConfig};
use fvk_sce::model::Noise;
use fvk_sce::output::table::{sig, Table};
use fvk_sce::output::to_json;
use fvk_sce::Result;

pub(crate) fn sample(a: SampleArgs) -> Result<()> {
    let kind = super::mode_kind(a.modes);
    let mut cfg = SimConfig {
        g: a.g,
        n: a.n,
        modes: kind,
        dt: a.step,
        steps: a.steps,
        burn_in: 0,
        runs: a.runs,
        seed: a.seed,
        integrator: match a.proposal {
            ProposalArg::Euler => Integrator::Mala,
            ProposalArg::Exp => Integrator::MalaExp,
        },
        linear: a.linear,
        first_run: a.first_run,
        sce_start: a.sce_start,
        corr_lags: None,
        // f64: the acceptance compares energies, so keep them exact to rounding.
        precision: sim::Precision::F64,
        noise: Noise::White,
    };
    cfg.validate()?;
    // Before the SCE's solve: a size that cannot fit is refused at once.
    sim::ensemble::check_autocorr_lags(a.lags)?;
    cfg.check_memory(Some(a.lags))?;
    // Every preconditioned mode relaxes in ~1/ε accepted proposals: a hundred of them (twenty
    // relaxation times at an acceptance of 0.2), at most half the run.
    cfg.burn_in = a
        .burn_in
        .unwrap_or_else(|| sim::burn_in_for(0.2, a.step, a.steps));
    cfg.validate()?;
    let sce = fvk_sce::lattice::sce_gamma(&cfg.model()?)?;
    let plan = LangevinSim::new(&cfg, Some(sce))?.with_autocorr(a.lags)?;
    let cpu0 = fvk_sce::sysinfo::cpu_seconds();
    let ran = run_ensemble(
        &plan,
        a.resume.as_deref(),
        a.out.as_deref(),
        a.checkpoint_every,
        "proposals",
    )?;
    let cpu = fvk_sce::sysinfo::cpu_seconds() - cpu0;
    let ck = ran.checkpoint;
    let steps: u64 = ck.runs.iter().map(|r| r.step).sum::<u64>() - ran.resumed;
    let start = fvk_sce::theory::Theory::new()?.fit_start(cfg.g);
    let sce = plan.sce().expect("the plan holds the SCE it was given");
    let r = SampleResult::from_parts(&ck, sce, start, steps, cpu)?;
    print_sample(&r, a.output.json);
    Ok(())
}

/// A merged sampler checkpoint's result (no timing: the jobs ran elsewhere).
pub(crate) fn merged(ck: &Checkpoint, json: bool) -> Result<()> {
    let sce = fvk_sce::lattice::sce_gamma(&ck.config.model()?)?;
    let start = fvk_sce::theory::Theory::new()?.fit_start(ck.config.g);
    let r = SampleResult::from_parts(ck, &sce, start, 0, f64::NAN)?;
    print_sample(&r, json);
    Ok(())
}

fn print_sample(r: &SampleResult, json: bool) {
    if json {
        println!("{}", to_json(r));
        return;
    }
    tables::simulation(&r.statistics);
    let acc = match (r.acceptance, r.acceptance_err) {
        (Some(a), Some(e)) => format!("{} ± {}", sig(a, 4), sig(e, 2)),
        (Some(a), None) => sig(a, 4),
        _ => "-".into(),
    };
    println!(
        "white noise, MALA step eps = {}: acceptance {acc}; {} proposals per CPU second",
        r.step,
        sig(r.steps_per_cpu_second, 4)
    );
    let mut t = Table::new(["orbit", "|n|", "tau_int", "err", "window", "ESS"]);
    for o in &r.autocorrelation {
        t.push([
            format!("({},{})", o.mode.0, o.mode.1),
            sig(o.abs_n, 4),
            sig(o.tau, 4),
            sig(o.tau_err, 2),
            format!("{}{}", o.window, if o.window_ok { "" } else { " (short)" }),
            sig(o.ess, 4),
        ]);
    }
    print!("{}", t.render());
    if let Some(e) = r.s1_ess_per_cpu_second {
        println!("effective samples of S_1 per CPU second: {}", sig(e, 4));
    }
}
