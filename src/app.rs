//! Turns parsed arguments into validated parameters, calls the library, and hands results to the
//! writers. No physics here.

use crate::cli::{
    AbArgs, Cli, Command, ContinuumArgs, CouplingArgs, Figure, IntegratorArg, IterationArg,
    LatticeArgs, MergeArgs, MethodArg, ModesArg, PlotAbArgs, PlotErrArgs, PlotLatticeAbArgs,
    PlotLatticeArgs, PlotOdeArgs, PlotSimArgs, ReportArgs, SeriesArgs, SimulateArgs,
};
use fvk_sce::ab::{AbFigure, AbSeries, AbTable, Branch, SeriesParams, SeriesTrust};
use fvk_sce::coupling::{Friction, Material};
use fvk_sce::output::table::{sig, Table};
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
        Command::Merge(a) => merge(a),
        Command::Plot(p) => match p.figure {
            Figure::Ab(a) => plot_ab(a),
            Figure::Ode(a) => plot_ode(a),
            Figure::ContinuumError(a) => plot_err(a),
            Figure::LatticeHeatmap(a) => plot_lattice(a, true),
            Figure::LatticeRays(a) => plot_lattice(a, false),
            Figure::LatticeAb(a) => plot_lattice_ab(a),
            Figure::Simulation(a) => plot_simulation(a),
        },
        Command::Report(a) => run_report(a),
    }
}

fn finite(name: &'static str, x: f64) -> Result<f64> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(Error::invalid(name, x, "must be a finite number"))
    }
}

fn couplings(a: &AbArgs) -> Result<Vec<f64>> {
    let Some(from) = a.from else {
        return Ok(a.g.clone());
    };
    let from = finite("from", from)?;
    let to = finite("to", a.to.unwrap_or(f64::NAN))?;
    let step = finite("step", a.step.unwrap_or(f64::NAN))?;
    if step <= 0.0 {
        return Err(Error::invalid("step", step, "must be > 0"));
    }
    if to < from {
        return Err(Error::invalid(
            "to",
            to,
            format!("must be >= --from = {from} (the range would be empty)"),
        ));
    }
    let n = (to - from) / step;
    if n + 1.0 > MAX_RANGE_POINTS as f64 {
        return Err(Error::invalid(
            "step",
            step,
            format!(
                "gives {:.0} points; at most {MAX_RANGE_POINTS} allowed",
                n + 1.0
            ),
        ));
    }
    Ok(report::grid(from, to, step))
}

fn ab(a: AbArgs) -> Result<()> {
    SeriesParams { order: a.order }.validate()?;
    let gs = couplings(&a)?;
    if gs.is_empty() {
        return Err(Error::invalid("g", "(none)", "give at least one coupling"));
    }
    let branch = Branch::new()?;
    let table = AbTable::compute(&branch, &gs, a.order)?;
    if let Some(path) = &a.csv {
        write_file(path, &fvk_sce::output::csv::ab_csv(&table))?;
    }
    if a.json {
        println!("{}", to_json(&table));
        return Ok(());
    }
    let series_head = format!("A_series[{}]", a.order);
    let series_head_b = format!("B_series[{}]", a.order);
    let mut t = Table::new([
        "g",
        "A",
        "B",
        series_head.as_str(),
        series_head_b.as_str(),
        "A_alone",
    ]);
    for r in &table.points {
        t.push([
            sig(r.g, 6),
            sig(r.a, 14),
            sig(r.b, 14),
            sig(r.a_series, 10),
            sig(r.b_series, 10),
            sig(r.a_alone, 10),
        ]);
    }
    print!("{}", t.render());
    println!("(branch ends at the fold g = {:.16})", table.g_fold);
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
    let mut t = Table::new(["end", "g", "A", "B", "residual"]);
    for (name, f) in [("upper fold", up), ("lower fold", lo)] {
        t.push([
            name.to_string(),
            format!("{:.16}", f.g),
            format!("{:.16}", f.a),
            format!("{:.16}", f.b),
            format!("{:.1e}", f.residual),
        ]);
    }
    print!("{}", t.render());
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
    if a.json {
        let doc = json!({
            "A": s.a, "B": s.b, "radius": s.radius, "radius_from_order": s.radius_order,
            "trusted": trust,
        });
        println!("{}", to_json(&doc));
        return Ok(());
    }
    let mut t = Table::new(["n", "A_n", "B_n"]);
    for (n, (x, y)) in s.a.iter().zip(&s.b).enumerate() {
        t.push([n.to_string(), format!("{x:.16e}"), format!("{y:.16e}")]);
    }
    print!("{}", t.render());
    match s.radius {
        Some(r) => println!(
            "radius of convergence (Domb-Sykes on orders up to {}): {r:.6}",
            s.radius_order
        ),
        None => println!(
            "radius of convergence: not settled at order {}",
            s.radius_order
        ),
    }
    for tr in &trust {
        println!(
            "order {} within {:.0e} of the roots for {:.3} <= g <= {:.3}",
            a.order, tr.tol, tr.g_min, tr.g_max
        );
    }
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
            return Err(Error::invalid(
                "friction",
                "(missing)",
                "give --friction ALPHA, or --density RHO with --damping-rate GAMMA",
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
    if a.json {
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
    if a.json {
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
    if a.json {
        println!("{}", to_json(&summary));
    } else {
        let mut t = Table::new(["scene", "seconds", "files", "status"]);
        for s in &summary.scenes {
            t.push([
                s.name.clone(),
                format!("{:.2}", s.seconds),
                s.files.len().to_string(),
                match &s.error {
                    Some(_) => "FAILED".to_string(),
                    None if s.cached => "ok (cached)".to_string(),
                    None => "ok".to_string(),
                },
            ]);
        }
        print!("{}", t.render());
        println!(
            "wrote {}/report.md and {}/summary.json",
            summary.out, summary.out
        );
    }
    if let Some(f) = failed.first() {
        return Err(Error::NoConvergence {
            method: "report",
            reached: format!(
                "{} of {} scenes failed (first: {}: {})",
                failed.len(),
                summary.scenes.len(),
                f.name,
                f.error.clone().unwrap_or_default()
            ),
            advice: "the other scenes were written; see report.md".into(),
        });
    }
    Ok(())
}

fn continuum(a: ContinuumArgs) -> Result<()> {
    use fvk_sce::continuum::{shooting::ShootingParams, Comparison, ContinuumParams, Methods};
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
    let c = Comparison::compute(
        p,
        a.q_min,
        a.points,
        methods,
        shooting,
        a.series_order,
        &branch,
    )?;
    if let Some(path) = &a.csv {
        write_file(path, &fvk_sce::output::csv::continuum_csv(&c))?;
    }
    if a.json {
        println!("{}", to_json(&c));
        return Ok(());
    }
    let opt = |x: Option<f64>| x.map_or("-".to_string(), |v| sig(v, 10));
    let mut t = Table::new([
        "q",
        "exact",
        "shoot_q",
        "shoot_log",
        "two_point",
        "two_point_series",
        "small_q",
    ]);
    // At most ~25 rows for people; --json or --csv give every point.
    let stride = c.points.len().div_ceil(25).max(1);
    for (i, r) in c.points.iter().enumerate() {
        if i % stride != 0 && i + 1 != c.points.len() {
            continue;
        }
        t.push([
            sig(r.q, 6),
            sig(r.exact, 12),
            opt(r.shoot_q),
            opt(r.shoot_log),
            opt(r.two_point),
            sig(r.two_point_series, 10),
            sig(r.small_q, 10),
        ]);
    }
    println!(
        "g = {}, cutoff = {}, exact Gamma(cutoff) = {:.16}",
        c.g, c.cutoff, c.gamma_at_cutoff
    );
    print!("{}", t.render());
    let e = c.max_rel_err;
    let oe = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.2e}"));
    println!(
        "max relative error: shoot_q {}  shoot_log {}  two_point {}  two_point_series[{}] {:.2e}  small_q {:.2e}",
        oe(e.shoot_q),
        oe(e.shoot_log),
        oe(e.two_point),
        c.series_order,
        e.two_point_series,
        e.small_q
    );
    println!(
        "seconds: shoot_q {}  shoot_log {}",
        oe(c.seconds.shoot_q),
        oe(c.seconds.shoot_log)
    );
    Ok(())
}

fn plot_ode(a: PlotOdeArgs) -> Result<()> {
    for &g in &a.g {
        fvk_sce::continuum::ContinuumParams::new(g, 1.0)?;
    }
    let fig = fvk_sce::continuum::OdeFigure::compute(&a.g, a.points, 4)?;
    plot::ode_figure(&fig).write(&a.out)?;
    if a.json {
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
    if a.json {
        println!("{}", to_json(&cs));
    } else {
        println!("wrote {}", a.out.display());
    }
    Ok(())
}

fn lattice(a: LatticeArgs) -> Result<()> {
    use fvk_sce::lattice::solve::{Iteration, LatticeParams};
    use fvk_sce::modes::ModeKind;
    let kind = match a.modes {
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
    let r = fvk_sce::lattice::run(a.g, kind, a.n, params)?;
    if let Some(path) = &a.csv {
        let fig = fvk_sce::analysis::lattice_vs_continuum::LatticeFigure::from_report(&r);
        write_file(path, &fvk_sce::output::csv::lattice_csv(&fig))?;
    }
    if a.json {
        println!("{}", to_json(&r));
        return Ok(());
    }
    println!(
        "g = {}, N = {}, modes = {:?}, n_max = {:.6}: {} sweeps, residual {:.2e}, {:.3} s",
        r.g, r.n, r.modes, r.n_max, r.sweeps, r.residual, r.seconds
    );
    let mut t = Table::new([
        "angle",
        "points",
        "max |S/S_cont - 1|",
        "A_fit",
        "B_fit",
        "f(theta)",
        "rms ln S",
    ]);
    for ray in &r.angles {
        let dev = ray.rel_dev.iter().fold(0.0f64, |m, d| m.max(d.abs()));
        t.push([
            format!("{}", ray.degrees),
            ray.n.len().to_string(),
            format!("{dev:.3e}"),
            ray.fit.map_or("-".into(), |f| sig(f.a, 6)),
            ray.fit.map_or("-".into(), |f| sig(f.b, 6)),
            ray.f_theta.map_or("-".into(), |f| sig(f, 4)),
            ray.fit.map_or("-".into(), |f| format!("{:.1e}", f.rms)),
        ]);
    }
    print!("{}", t.render());
    println!(
        "max deviation from the continuum: {:.3e} on the rays, {:.3e} over all modes",
        r.max_rel_dev, r.max_rel_dev_all_modes
    );
    println!(
        "paper's simulation (footnote): f(0) = -0.40, f(15) = 1.35, f(30) = 2.75, f(45) = 3.40"
    );
    Ok(())
}

fn mode_kind(m: ModesArg) -> fvk_sce::modes::ModeKind {
    match m {
        ModesArg::Square => fvk_sce::modes::ModeKind::Square,
        ModesArg::Disk => fvk_sce::modes::ModeKind::Disk,
    }
}

fn plot_lattice(a: PlotLatticeArgs, heatmap: bool) -> Result<()> {
    let r = fvk_sce::lattice::run(a.g, mode_kind(a.modes), a.n, Default::default())?;
    let fig = fvk_sce::analysis::lattice_vs_continuum::LatticeFigure::from_report(&r);
    let svg = if heatmap {
        plot::lattice_heatmap(&fig)?
    } else {
        plot::lattice_rays(&fig).render()?
    };
    write_file(&a.out, &svg)?;
    if a.json {
        println!("{}", to_json(&r));
    } else {
        println!("wrote {}", a.out.display());
    }
    Ok(())
}

fn plot_lattice_ab(a: PlotLatticeAbArgs) -> Result<()> {
    if a.n < 3 {
        return Err(Error::invalid(
            "n",
            a.n,
            "must be >= 3 (a ray needs 3 points to fit)",
        ));
    }
    let s = fvk_sce::lattice::ab_scan(&a.g, mode_kind(a.modes), a.n)?;
    let svg = plot::LineChart::render_panels(&plot::lattice_ab_panels(&s), 2)?;
    write_file(&a.out, &svg)?;
    if a.json {
        println!("{}", to_json(&s));
    } else {
        println!("wrote {}", a.out.display());
    }
    Ok(())
}

/// Progress on stderr through indicatif (it draws nothing when stderr is not a terminal).
struct Bar(indicatif::ProgressBar);

impl fvk_sce::langevin::sim::Observe for Bar {
    fn advance(&self, steps: u64) {
        self.0.inc(steps);
    }
}

fn simulate(a: SimulateArgs) -> Result<()> {
    use fvk_sce::langevin::sim::{self, Checkpoint, Integrator, SimConfig, SimResult};
    let kind = mode_kind(a.modes);
    let integrator = match a.integrator {
        IntegratorArg::Euler => Integrator::Euler,
        IntegratorArg::Exp => Integrator::Exp,
        IntegratorArg::Lm => Integrator::Lm,
        IntegratorArg::ExpLm => Integrator::ExpLm,
    };
    // Validate the cheap fields before the burn-in default solves the lattice SCE.
    let mut cfg = SimConfig {
        g: a.g,
        n: a.n,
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
    };
    cfg.validate()?;
    cfg.burn_in = match a.burn_in {
        Some(b) => b,
        None => sim::default_burn_in(a.g, kind, a.n, a.dt, a.steps)?,
    };
    cfg.validate()?;
    let resume = match &a.resume {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| {
                Error::invalid("resume", path.display(), format!("cannot be read: {e}"))
            })?;
            let ck: Checkpoint = serde_json::from_str(&text).map_err(|e| {
                Error::invalid(
                    "resume",
                    path.display(),
                    format!("is not a valid checkpoint: {e}"),
                )
            })?;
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
    let (ck, rate) = sim::simulate(&cfg, resume, every, &obs, &mut save)?;
    obs.0.finish_and_clear();
    let r = SimResult::from_checkpoint(&ck, rate)?;
    print_sim(&r, a.json);
    Ok(())
}

fn read_checkpoint(
    name: &'static str,
    path: &std::path::Path,
) -> Result<fvk_sce::langevin::sim::Checkpoint> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Error::invalid(name, path.display(), format!("cannot be read: {e}")))?;
    serde_json::from_str(&text).map_err(|e| {
        Error::invalid(
            name,
            path.display(),
            format!("is not a valid checkpoint: {e}"),
        )
    })
}

fn merge(a: MergeArgs) -> Result<()> {
    use fvk_sce::langevin::sim::{self, SimResult};
    let parts = a
        .inputs
        .iter()
        .map(|p| read_checkpoint("inputs", p))
        .collect::<Result<Vec<_>>>()?;
    let ck = sim::merge(parts)?;
    write_file(
        &a.out,
        &serde_json::to_string(&ck).expect("checkpoints serialise"),
    )?;
    let r = SimResult::from_checkpoint(&ck, f64::NAN)?;
    print_sim(&r, a.json);
    Ok(())
}

fn print_sim(r: &fvk_sce::langevin::sim::SimResult, json: bool) {
    if json {
        println!("{}", to_json(r));
        return;
    }
    println!(
        "g = {}, N = {}, {:?}, dt = {:e}, {} steps ({} burn-in) x {} runs, {}{}: {:.0} steps/s",
        r.g,
        r.n,
        r.modes,
        r.dt,
        r.steps,
        r.burn_in,
        r.runs,
        r.integrator.name(),
        if r.linear { ", linear" } else { "" },
        r.steps_per_second
    );
    let mut t = Table::new(["angle", "|n|", "S", "S_err", "S_sce"]);
    for ray in &r.angles {
        for i in 0..ray.n.len() {
            t.push([
                if i == 0 {
                    format!("{}", ray.degrees)
                } else {
                    String::new()
                },
                sig(ray.n[i], 5),
                sig(ray.s[i], 6),
                sig(ray.s_err[i], 2),
                sig(ray.s_sce[i], 6),
            ]);
        }
    }
    print!("{}", t.render());
    for ray in &r.angles {
        if let Some(f) = ray.fit {
            println!("fit {:>2} deg: A = {:.4}, B = {:.4}", ray.degrees, f.a, f.b);
        }
    }
    if let Some(c) = &r.correlations {
        print_correlations(c);
    }
    if let Some(z) = r.stationarity_z {
        println!(
            "stationarity: S of the first and second half differ by {z:.1} standard errors{}",
            if z > 4.0 { " (burn-in too short?)" } else { "" }
        );
    }
}

/// One line per ray mode: the SCE's rate against the three measured ones.
fn print_correlations(c: &fvk_sce::analysis::dynamics::Correlations) {
    let opt = |v: Option<f64>, e: Option<f64>| match (v, e) {
        (Some(v), Some(e)) => format!("{} ± {}", sig(v, 5), sig(e, 2)),
        (Some(v), None) => sig(v, 5),
        _ => "-".to_string(),
    };
    let mut t = Table::new([
        "angle",
        "n",
        "|n|",
        "Gamma_sce",
        "Gamma_initial",
        "Gamma_half",
        "1/tau",
        "nonexp",
    ]);
    for m in &c.modes {
        let inv_tau = m.tau.map(|t| 1.0 / t);
        let inv_tau_err = m.tau.zip(m.tau_err).map(|(t, e)| e / (t * t));
        t.push([
            format!("{}", m.angle),
            format!("({}, {})", m.n[0], m.n[1]),
            sig(m.abs_n, 5),
            sig(m.gamma_sce, 5),
            opt(Some(m.gamma_initial), m.gamma_initial_err),
            opt(m.gamma_half, m.gamma_half_err),
            opt(inv_tau, inv_tau_err),
            opt(m.nonexp, m.nonexp_err),
        ]);
    }
    println!(
        "time correlations ({} lags from {:.3e} to {:.3e}; - : the run is too short for that decay, see --json):",
        c.lags.len(),
        c.lags.get(1).copied().unwrap_or(0.0),
        c.lags.last().copied().unwrap_or(0.0)
    );
    print!("{}", t.render());
}

fn plot_simulation(a: PlotSimArgs) -> Result<()> {
    use fvk_sce::langevin::sim::SimResult;
    let mut results = Vec::new();
    for p in &a.inputs {
        let ck = read_checkpoint("inputs", p)?;
        if ck.runs.iter().any(|r| r.step < ck.config.steps) {
            return Err(Error::invalid(
                "inputs",
                p.display(),
                "holds an unfinished run: resume it first",
            ));
        }
        results.push(SimResult::from_checkpoint(&ck, f64::NAN)?);
    }
    let (kind, n) = (results[0].modes, results[0].n);
    let gs: Vec<f64> = results.iter().map(|r| r.g).collect();
    let sce = (n >= 3)
        .then(|| fvk_sce::lattice::ab_scan(&gs, kind, n))
        .transpose()?;
    use fvk_sce::analysis::sim_vs_sce::{ab_theory_curve, fit_curves};
    let fits: Vec<_> = results.iter().map(fit_curves).collect();
    let ab = ab_theory_curve(&results, &fvk_sce::theory::Theory::new()?);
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
    if a.json {
        println!("{}", to_json(&json!({"results": results, "sce": sce})));
    } else {
        println!("wrote {}\nwrote {}", f1.display(), f2.display());
    }
    Ok(())
}
