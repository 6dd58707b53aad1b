//! Turns parsed arguments into validated parameters, calls the library, and hands results to the
//! writers. No physics here. [`words`] turns library errors into command-line messages,
//! [`tables`] prints results for people.

mod sample;
mod simulate;
mod study;
pub mod tables;
pub mod words;

use crate::cli::{
    AbArgs, Cli, Command, ContinuumArgs, CouplingArgs, Figure, IterationArg, LatticeArgs,
    MethodArg, ModesArg, NoiseArg, PlotAbArgs, PlotErrArgs, PlotLatticeAbArgs, PlotLatticeArgs,
    PlotOdeArgs, ReportArgs, SeriesArgs,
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
        Command::Simulate(a) => simulate::simulate(a),
        Command::Sample(a) => sample::sample(a),
        Command::Merge(a) => simulate::merge(a),
        Command::Plot(p) => match p.figure {
            Figure::Ab(a) => plot_ab(a),
            Figure::Ode(a) => plot_ode(a),
            Figure::ContinuumError(a) => plot_err(a),
            Figure::LatticeHeatmap(a) => plot_lattice(a, true),
            Figure::LatticeRays(a) => plot_lattice(a, false),
            Figure::LatticeAb(a) => plot_lattice_ab(a),
            Figure::Simulation(a) => simulate::plot_simulation(a),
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

/// A g of the range form (`--from/--to/--step`) past the branch: the end of the range that
/// crossed it is the argument to change, not a `--g` the user never gave.
fn range_end(a: &AbArgs, e: Error) -> Error {
    match (a.from, e) {
        (
            Some(from),
            Error::BeyondBranch {
                g, g_min, g_max, ..
            },
        ) => {
            let (param, value) = if g > g_max {
                (Param::To, a.to.unwrap_or(g))
            } else {
                (Param::From, from)
            };
            Error::bad(
                param,
                value,
                Range::OnBranch {
                    lo: g_min,
                    hi: g_max,
                },
            )
        }
        // The range's smallest g is the one a g-wide bound refuses first.
        (
            Some(from),
            Error::Invalid {
                param: Param::G,
                valid,
                ..
            },
        ) => Error::bad(Param::From, from, valid),
        (_, e) => e,
    }
}

fn ab(a: AbArgs) -> Result<()> {
    if a.closure == crate::cli::ClosureArg::Screened {
        return ab_screened(&a).map_err(|e| range_end(&a, e));
    }
    if let Some(d) = a.components {
        return Err(Error::bad(Param::Components, d, Range::ScreenedOnly));
    }
    let order = a.order.unwrap_or(4);
    SeriesParams { order }.validate()?;
    let gs = couplings(&a)?;
    if gs.is_empty() {
        return Err(Error::bad(Param::G, "(none)", Range::NonEmpty));
    }
    let branch = Branch::new()?;
    let table = AbTable::compute(&branch, &gs, order).map_err(|e| range_end(&a, e))?;
    if let Some(path) = &a.csv {
        write_file(path, &fvk_sce::output::csv::ab_csv(&table))?;
    }
    if a.output.json {
        println!("{}", to_json(&table));
        return Ok(());
    }
    tables::ab(&table, order);
    Ok(())
}

fn ab_screened(a: &AbArgs) -> Result<()> {
    use fvk_sce::continuum::screened_two_point::ScreenedAbTable;
    if let Some(k) = a.order {
        return Err(Error::bad(Param::Order, k, Range::FirstOnly));
    }
    let gs = couplings(a)?;
    if gs.is_empty() {
        return Err(Error::bad(Param::G, "(none)", Range::NonEmpty));
    }
    let d = a.components.unwrap_or(1.0);
    let table = ScreenedAbTable::compute(&gs, d)?;
    if let Some(path) = &a.csv {
        write_file(path, &fvk_sce::output::csv::screened_ab_csv(&table))?;
    }
    if a.output.json {
        println!("{}", to_json(&table));
        return Ok(());
    }
    tables::ab_screened(&table);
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
    if a.closure == crate::cli::ClosureArg::Screened {
        return Err(Error::bad(Param::Closure, "screened", Range::FirstOnly));
    }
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
    if a.closure == crate::cli::ClosureArg::Screened {
        return continuum_screened(&a, p);
    }
    if let Some(d) = a.components {
        return Err(Error::bad(Param::Components, d, Range::ScreenedOnly));
    }
    if let Some(n) = a.noise {
        return Err(Error::bad(
            Param::Noise,
            noise_of(n).name(),
            Range::ScreenedOnly,
        ));
    }
    let shooting = ShootingParams {
        tol: a.tol.unwrap_or(1e-10),
        ..ShootingParams::default()
    };
    shooting.validate()?;
    let method = a.method.unwrap_or(MethodArg::All);
    let methods = Methods {
        shoot_q: matches!(method, MethodArg::ShootQ | MethodArg::All),
        shoot_log: matches!(method, MethodArg::ShootLog | MethodArg::All),
    };
    let branch = Branch::new()?;
    // With --method all a solver that fails is reported as failed beside the others (at
    // g = 1e300 both shots fail, the exact solution does not); a solver asked for alone fails
    // the command.
    let on_failure = match method {
        MethodArg::All => OnFailure::Record,
        _ => OnFailure::Stop,
    };
    let c = Comparison::compute_with(
        p,
        a.q_min,
        a.points,
        methods,
        shooting,
        a.series_order.unwrap_or(4),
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

fn continuum_screened(a: &ContinuumArgs, p: fvk_sce::continuum::ContinuumParams) -> Result<()> {
    use fvk_sce::continuum::screened_table::ScreenedComparison;
    if let Some(m) = a.method {
        let name = clap::ValueEnum::to_possible_value(&m).map(|v| v.get_name().to_string());
        return Err(Error::bad(
            Param::Method,
            name.unwrap_or_default(),
            Range::FirstOnly,
        ));
    }
    if let Some(t) = a.tol {
        return Err(Error::bad(Param::Tol, t, Range::FirstOnly));
    }
    if let Some(k) = a.series_order {
        return Err(Error::bad(Param::SeriesOrder, k, Range::FirstOnly));
    }
    let noise = a.noise.map(noise_of).unwrap_or_default();
    let c = ScreenedComparison::compute(p, noise, a.components.unwrap_or(1.0), a.q_min, a.points)?;
    if let Some(path) = &a.csv {
        write_file(path, &fvk_sce::output::csv::screened_continuum_csv(&c))?;
    }
    if a.output.json {
        println!("{}", to_json(&c));
        return Ok(());
    }
    tables::continuum_screened(&c);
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
        tol: a.tol.unwrap_or(LatticeParams::default().tol),
        to_rounding: a.tol.is_none(),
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
    if let (Some(d), fvk_sce::lattice::Closure::First) = (a.components, closure) {
        return Err(Error::bad(Param::Components, d, Range::ScreenedOnly));
    }
    let r = fvk_sce::analysis::lattice_report::run_with_components(
        &fvk_sce::model::Model::with_noise(
            a.lattice.g,
            fvk_sce::modes::ModeSet::new(kind, a.lattice.n)?,
            noise_of(a.lattice.noise),
        )?,
        closure,
        params,
        a.components.unwrap_or(1.0),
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

pub(crate) use simulate::{read_checkpoint, Bar};
