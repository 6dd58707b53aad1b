//! Turns parsed arguments into validated parameters, calls the library, and hands results to the
//! writers. No physics here. [`words`] turns library errors into command-line messages,
//! [`tables`] prints results for people.

mod sample;
mod study;
pub mod tables;
pub mod words;

use crate::cli::{
    AbArgs, Cli, Command, ContinuumArgs, CouplingArgs, Figure, IntegratorArg, IterationArg,
    LatticeArgs, MergeArgs, MethodArg, ModesArg, NoiseArg, PlotAbArgs, PlotErrArgs,
    PlotLatticeAbArgs, PlotLatticeArgs, PlotOdeArgs, PlotSimArgs, PrecisionArg, ReportArgs,
    SeriesArgs, SimulateArgs,
};
use fvk_sce::ab::{AbFigure, AbSeries, AbTable, Branch, SeriesParams, SeriesTrust};
use fvk_sce::coupling::{Friction, Material};
use fvk_sce::error::{Param, Range};
use fvk_sce::output::table::sig;
use fvk_sce::output::{plot, to_json, write_file};
use fvk_sce::{report, Error, Result};
use serde_json::json;

/// Largest number of points a range may produce.
const MAX_RANGE_POINTS: usize = 10_000_000;

/// Run one command, printing its result on stdout.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Ab(a) => ab(a),
        Command::Fold(a) => fold(a.json),
        Command::Series(a) => series(a),
        Command::G(a) => coupling(a),
        Command::Continuum(a) => continuum(a),
        Command::Lattice(a) => lattice(a),
        Command::Simulate(a) => simulate(a),
        Command::Sample(a) => sample::sample(a),
        Command::Merge(a) => merge(a),
        Command::Plot(p) => match p.figure {
            Figure::Ab(a) => plot_ab(a),
            Figure::Ode(a) => plot_ode(a),
            Figure::ContinuumError(a) => plot_err(a),
            Figure::LatticeHeatmap(a) => plot_lattice(a, true),
            Figure::LatticeRays(a) => plot_lattice(a, false),
            Figure::LatticeAb(a) => plot_lattice_ab(a),
            Figure::Simulation(a) => plot_simulation(a),
            Figure::Dynamics(a) => study::plot_dynamics(a),
        },
        Command::Report(a) => run_report(a),
        Command::Validity(a) => study::validity(a),
    }
}

fn finite(param: Param, x: f64) -> Result<f64> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::bad(param, x, Range::Finite))
    }
}

fn couplings(a: &AbArgs) -> Result<Vec<f64>> {
    let Some(from) = a.from else {
        return Ok(a.g.clone());
    };
    let from = finite(Param::From, from)?;
    let to = finite(Param::To, a.to.unwrap_or(f64::NAN))?;
    let step = finite(Param::Step, a.step.unwrap_or(f64::NAN))?;
    if step <= 0.0 {
        return Err(Error::bad(Param::Step, step, Range::Above(0.0)));
    }
    if to < from {
        return Err(Error::bad(
            Param::To,
            to,
            Range::NotBelow {
                other: Param::From,
                bound: from,
            },
        ));
    }
    let n = (to - from) / step;
    if n + 1.0 > MAX_RANGE_POINTS as f64 {
        return Err(Error::bad(
            Param::Step,
            step,
            Range::MaxPoints {
                points: n + 1.0,
                max: MAX_RANGE_POINTS,
            },
        ));
    }
    Ok(report::grid(from, to, step))
}

fn ab(a: AbArgs) -> Result<()> {
    SeriesParams { order: a.order }.validate()?;
    let gs = couplings(&a)?;
    if gs.is_empty() {
        return Err(Error::bad(Param::G, "(none)", Range::NonEmpty));
    }
    let branch = Branch::new()?;
    let table = AbTable::compute(&branch, &gs, a.order)?;
    if let Some(path) = &a.csv {
        write_file(path, &fvk_sce::output::csv::ab_csv(&table))?;
    }
    if a.output.json {
        println!("{}", to_json(&table));
        return Ok(());
    }
    tables::ab(&table, a.order);
    Ok(())
}

fn fold(as_json: bool) -> Result<()> {
    let branch = Branch::new()?;
    let (up, lo) = (branch.upper_fold(), branch.lower_fold());
    if as_json {
        let doc = json!({
            "g_fold": up.g, "A": up.a, "B": up.b,
            "g_end_negative": lo.g, "A_end_negative": lo.a, "B_end_negative": lo.b,
        });
        println!("{}", to_json(&doc));
        return Ok(());
    }
    tables::fold(up, lo);
    Ok(())
}

fn series(a: SeriesArgs) -> Result<()> {
    let params = SeriesParams { order: a.order };
    params.validate()?;
    let branch = Branch::new()?;
    let root0 = branch.solve(0.0)?;
    let s = AbSeries::compute(params, root0.a, root0.b)?;
    let trust = [1e-2, 1e-3, 1e-6, 1e-12]
        .into_iter()
        .map(|tol| SeriesTrust::measure(&branch, &s, a.order, tol))
        .collect::<Result<Vec<_>>>()?;
    if a.output.json {
        let doc = json!({
            "A": s.a, "B": s.b, "radius": s.radius, "radius_from_order": s.radius_order,
            "trusted": trust,
        });
        println!("{}", to_json(&doc));
        return Ok(());
    }
    tables::series(&s, &trust, a.order);
    Ok(())
}

fn coupling(a: CouplingArgs) -> Result<()> {
    let friction = match (a.friction, a.density, a.damping_rate) {
        (Some(alpha), _, _) => Friction::Alpha(alpha),
        (None, Some(density), Some(damping_rate)) => Friction::DensityDamping {
            density,
            damping_rate,
        },
        _ => {
            return Err(Error::bad(
                Param::Friction,
                "(missing)",
                Range::FrictionForm,
            ))
        }
    };
    let m = Material {
        thickness: a.thickness,
        young: a.young,
        poisson: a.poisson,
        friction,
        noise: a.noise,
    };
    let c = m.coupling()?;
    if a.output.json {
        println!("{}", to_json(&c));
    } else {
        println!(
            "g = {}  (alpha = {} kg m^-2 s^-1)",
            sig(c.g, 10),
            sig(c.friction, 10)
        );
    }
    Ok(())
}

fn plot_ab(a: PlotAbArgs) -> Result<()> {
    SeriesParams {
        order: a.high_order,
    }
    .validate()?;
    let branch = Branch::new()?;
    let fig = AbFigure::compute(&branch, a.points, 4, a.high_order)?;
    plot::ab_figure(&fig).write(&a.out)?;
    if a.output.json {
        println!("{}", to_json(&fig));
    } else {
        println!("wrote {}", a.out.display());
    }
    Ok(())
}

fn run_report(a: ReportArgs) -> Result<()> {
    let opts = report::ReportOptions {
        out: a.out.clone(),
        only: a.only.clone(),
        quick: a.quick,
    };
    opts.validate()?;
    let bar = indicatif::ProgressBar::new(opts.planned_steps());
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "simulation {bar:40} {pos}/{len} steps  {per_sec}  eta {eta}",
        )
        .expect("static template"),
    );
    let obs = Bar(bar);
    let summary = report::write_report(&opts, &obs)?;
    obs.0.finish_and_clear();
    let failed: Vec<&report::SceneOutcome> = summary
        .scenes
        .iter()
        .filter(|s| s.error.is_some())
        .collect();
    if a.output.json {
        println!("{}", to_json(&summary));
    } else {
        tables::report(&summary);
    }
    if let Some(f) = failed.first() {
        return Err(Error::ScenesFailed {
            failed: failed.len(),
            total: summary.scenes.len(),
            first: f.name.clone(),
            why: f.error.clone().unwrap_or_default(),
        });
    }
    Ok(())
}

fn continuum(a: ContinuumArgs) -> Result<()> {
    use fvk_sce::continuum::{
        shooting::ShootingParams, Comparison, ContinuumParams, Methods, OnFailure,
    };
    let p = ContinuumParams::new(a.g, a.cutoff)?;
    let shooting = ShootingParams {
        tol: a.tol,
        ..ShootingParams::default()
    };
    shooting.validate()?;
    let methods = Methods {
        shoot_q: matches!(a.method, MethodArg::ShootQ | MethodArg::All),
        shoot_log: matches!(a.method, MethodArg::ShootLog | MethodArg::All),
    };
    let branch = Branch::new()?;
    // With --method all a solver that fails is reported as failed beside the others (at
    // g = 1e300 both shots fail, the exact solution does not); a solver asked for alone fails
    // the command.
    let on_failure = match a.method {
        MethodArg::All => OnFailure::Record,
        _ => OnFailure::Stop,
    };
    let c = Comparison::compute_with(
        p,
        a.q_min,
        a.points,
        methods,
        shooting,
        a.series_order,
        &branch,
        on_failure,
    )?;
    if let Some(path) = &a.csv {
        write_file(path, &fvk_sce::output::csv::continuum_csv(&c))?;
    }
    if a.output.json {
        println!("{}", to_json(&c));
        return Ok(());
    }
    tables::continuum(&c);
    Ok(())
}

fn plot_ode(a: PlotOdeArgs) -> Result<()> {
    for &g in &a.g {
        fvk_sce::continuum::ContinuumParams::new(g, 1.0)?;
    }
    let theory = fvk_sce::theory::Theory::new()?;
    let fig = fvk_sce::analysis::ode_figure::OdeFigure::compute(&theory, &a.g, a.points, 4)?;
    plot::ode_figure(&fig).write(&a.out)?;
    if a.output.json {
        println!("{}", to_json(&fig));
    } else {
        println!("wrote {}", a.out.display());
    }
    Ok(())
}

fn plot_err(a: PlotErrArgs) -> Result<()> {
    use fvk_sce::analysis::continuum_errors::{compare, ErrorCurves};
    let cs = compare(&a.g, a.q_min, &fvk_sce::theory::Theory::new()?)?;
    let curves: Vec<ErrorCurves> = cs.iter().map(ErrorCurves::from_comparison).collect();
    let svg = plot::LineChart::render_panels(&plot::continuum_error_panels(&curves), 2)?;
    write_file(&a.out, &svg)?;
    if a.output.json {
        println!("{}", to_json(&cs));
    } else {
        println!("wrote {}", a.out.display());
    }
    Ok(())
}

fn lattice(a: LatticeArgs) -> Result<()> {
    use fvk_sce::lattice::solve::{Iteration, LatticeParams};
    use fvk_sce::modes::ModeKind;
    let kind = match a.lattice.modes {
        ModesArg::Square => ModeKind::Square,
        ModesArg::Disk => ModeKind::Disk,
    };
    let params = LatticeParams {
        tol: a.tol,
        iteration: match a.iteration {
            IterationArg::Baseline => Iteration::Baseline,
            IterationArg::Anderson => Iteration::Anderson,
        },
        ..LatticeParams::default()
    };
    let closure = match a.closure {
        crate::cli::ClosureArg::First => fvk_sce::lattice::Closure::First,
        crate::cli::ClosureArg::Screened => fvk_sce::lattice::Closure::Screened,
    };
    let r = fvk_sce::analysis::lattice_report::run_with(
        &fvk_sce::model::Model::with_noise(
            a.lattice.g,
            fvk_sce::modes::ModeSet::new(kind, a.lattice.n)?,
            noise_of(a.lattice.noise),
        )?,
        closure,
        params,
        &fvk_sce::theory::Theory::new()?,
        &fvk_sce::observe::Quiet,
    )?;
    if let Some(path) = &a.csv {
        let fig = fvk_sce::analysis::lattice_vs_continuum::LatticeFigure::from_report(&r);
        write_file(path, &fvk_sce::output::csv::lattice_csv(&fig))?;
    }
    if a.output.json {
        println!("{}", to_json(&r));
        return Ok(());
    }
    tables::lattice(&r);
    Ok(())
}

pub(crate) fn noise_of(n: NoiseArg) -> fvk_sce::model::Noise {
    match n {
        NoiseArg::Conserved => fvk_sce::model::Noise::Conserved,
        NoiseArg::White => fvk_sce::model::Noise::White,
    }
}

pub(crate) fn mode_kind(m: ModesArg) -> fvk_sce::modes::ModeKind {
    match m {
        ModesArg::Square => fvk_sce::modes::ModeKind::Square,
        ModesArg::Disk => fvk_sce::modes::ModeKind::Disk,
    }
}

fn plot_lattice(a: PlotLatticeArgs, heatmap: bool) -> Result<()> {
    let r = fvk_sce::analysis::lattice_report::run(
        &fvk_sce::model::Model::of(a.g, mode_kind(a.modes), a.n)?,
        Default::default(),
    )?;
    let fig = fvk_sce::analysis::lattice_vs_continuum::LatticeFigure::from_report(&r);
    let svg = if heatmap {
        plot::lattice_heatmap(&fig)?
    } else {
        plot::lattice_rays(&fig).render()?
    };
    write_file(&a.out, &svg)?;
    if a.output.json {
        println!("{}", to_json(&r));
    } else {
        println!("wrote {}", a.out.display());
    }
    Ok(())
}

fn plot_lattice_ab(a: PlotLatticeAbArgs) -> Result<()> {
    if a.n < 3 {
        return Err(Error::bad(Param::N, a.n, Range::Fit { min: 3 }));
    }
    let s = fvk_sce::analysis::lattice_report::ab_scan(
        &a.g,
        mode_kind(a.modes),
        a.n,
        &fvk_sce::theory::Theory::new()?,
    )?;
    let svg = plot::LineChart::render_panels(&plot::lattice_ab_panels(&s), 2)?;
    write_file(&a.out, &svg)?;
    if a.output.json {
        println!("{}", to_json(&s));
    } else {
        println!("wrote {}", a.out.display());
    }
    Ok(())
}

/// Progress on stderr through indicatif (it draws nothing when stderr is not a terminal).
pub(crate) struct Bar(pub(crate) indicatif::ProgressBar);

impl fvk_sce::observe::Observe for Bar {
    fn advance(&self, steps: u64) {
        self.0.inc(steps);
    }
}

fn simulate(a: SimulateArgs) -> Result<()> {
    use fvk_sce::analysis::simulation::SimResult;
    use fvk_sce::langevin::{self as sim, Checkpoint, Integrator, SimConfig};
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
        dt: a.dt,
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
    // The lattice SCE of the mode set, solved once: the burn-in default, the exponential
    // integrators' linear part, the SCE start and the analysis all read it.
    let ms = fvk_sce::modes::ModeSet::new(kind, n)?;
    let sce = fvk_sce::lattice::sce_gamma(&cfg.model()?)?;
    cfg.burn_in = match a.burn_in {
        Some(b) => b,
        None => sim::burn_in_for(sce[ms.index(1, 0)], a.dt, a.steps),
    };
    cfg.validate()?;
    let resume = match &a.resume {
        Some(path) => {
            let ck: Checkpoint = read_checkpoint(Param::Resume, path)?;
            Some(ck)
        }
        None => None,
    };
    let every = a.checkpoint_every.unwrap_or((cfg.steps / 20).max(1000));
    let done: u64 = resume
        .as_ref()
        .map_or(0, |c| c.runs.iter().map(|r| r.step).sum());
    let bar = indicatif::ProgressBar::new(cfg.steps * cfg.runs as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} steps  {per_sec}  eta {eta}")
            .expect("static template"),
    );
    bar.set_position(done);
    let obs = Bar(bar);
    let out = a.out.clone();
    let mut save = |ck: &Checkpoint| -> Result<()> {
        if let Some(path) = &out {
            write_file(
                path,
                &serde_json::to_string(ck).expect("checkpoints serialise"),
            )?;
        }
        Ok(())
    };
    let plan = fvk_sce::langevin::LangevinSim::new(&cfg, Some(sce))?;
    let (ck, rate) = plan.run(resume, every, &obs, &mut save)?;
    obs.0.finish_and_clear();
    let start = fvk_sce::theory::Theory::new()?.fit_start(g);
    let sce = plan.sce().expect("the plan holds the SCE it was given");
    let r = SimResult::from_parts(&ck, rate, sce, start)?;
    print_sim(&r, a.output.json);
    Ok(())
}

pub(crate) fn read_checkpoint(
    param: Param,
    path: &std::path::Path,
) -> Result<fvk_sce::langevin::sim::Checkpoint> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        Error::bad(
            param,
            path.display(),
            Range::Readable {
                reason: e.to_string(),
            },
        )
    })?;
    serde_json::from_str(&text).map_err(|e| {
        Error::bad(
            param,
            path.display(),
            Range::Checkpoint {
                reason: e.to_string(),
            },
        )
    })
}

fn merge(a: MergeArgs) -> Result<()> {
    use fvk_sce::langevin::sim::{self, SimResult};
    let parts = a
        .inputs
        .iter()
        .map(|p| read_checkpoint(Param::Inputs, p))
        .collect::<Result<Vec<_>>>()?;
    let ck = sim::merge(parts)?;
    write_file(
        &a.out,
        &serde_json::to_string(&ck).expect("checkpoints serialise"),
    )?;
    if ck.config.integrator.sampler() {
        return sample::merged(&ck, a.output.json);
    }
    let r = SimResult::from_checkpoint(&ck, f64::NAN)?;
    print_sim(&r, a.output.json);
    Ok(())
}

fn print_sim(r: &fvk_sce::langevin::sim::SimResult, json: bool) {
    if json {
        println!("{}", to_json(r));
        return;
    }
    if !r.noise.is_conserved() {
        println!(
            "{} noise (no fits of eq:S_n: that form is the conserved noise's)",
            r.noise.name()
        );
    }
    tables::simulation(r);
}

fn plot_simulation(a: PlotSimArgs) -> Result<()> {
    let theory = fvk_sce::theory::Theory::new()?;
    use fvk_sce::langevin::sim::SimResult;
    let mut results = Vec::new();
    for p in &a.inputs {
        let ck = read_checkpoint(Param::Inputs, p)?;
        if ck.runs.iter().any(|r| r.step < ck.config.steps) {
            return Err(Error::bad(Param::Inputs, p.display(), Range::Finished));
        }
        results.push(SimResult::with_theory(&ck, f64::NAN, &theory)?);
    }
    let (kind, n) = (results[0].modes, results[0].n);
    let gs: Vec<f64> = results.iter().map(|r| r.g).collect();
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
