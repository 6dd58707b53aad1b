//! The tables `fvk-sce` prints for people (`--json` prints the result structs instead). They
//! only read results; the column widths come from [`Table`].

use fvk_sce::ab::{AbSeries, AbTable, Fold, SeriesTrust};
use fvk_sce::analysis::dynamics::Correlations;
use fvk_sce::analysis::lattice_report::LatticeReport;
use fvk_sce::analysis::simulation::SimResult;
use fvk_sce::continuum::Comparison;
use fvk_sce::output::table::{sig, Table};
use fvk_sce::report::ReportSummary;

/// `ab`: roots, series and "A alone" per g.
pub fn ab(table: &AbTable, order: usize) {
    let series_head = format!("A_series[{}]", order);
    let series_head_b = format!("B_series[{}]", order);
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
}

/// `ab --closure screened`: the constants, their error, the first order's beside them.
pub fn ab_screened(t: &fvk_sce::continuum::screened_two_point::ScreenedAbTable) {
    let o = |x: Option<f64>| x.map(|v| sig(v, 8)).unwrap_or_else(|| "-".into());
    let mut tab = Table::new([
        "g",
        "C",
        "A",
        "B",
        "max err vs screened",
        "A (first order)",
        "B (first order)",
    ]);
    for r in &t.points {
        tab.push([
            sig(r.g, 6),
            sig(r.c, 10),
            sig(r.a, 10),
            sig(r.b, 10),
            format!("{:.2} %", 100.0 * r.max_rel_err),
            o(r.a_first),
            o(r.b_first),
        ]);
    }
    println!(
        "Γ(q) ≈ q⁴ √C (A − ln q)^{} (1 + Bq), the screened equation held at q/Λ = 1, 1/2, 1/8 \
         (d_c = {}); error over q ∈ [1e-6, 1] against the screened continuum solution",
        sig(t.beta, 6),
        t.components
    );
    print!("{}", tab.render());
    println!(
        "(branch ends at the fold g = {:.8}: C = {:.6}, A = {:.6}, B = {:.6})",
        t.fold.g, t.fold.c, t.fold.a, t.fold.b
    );
}

/// `fold`: both ends of the branch.
pub fn fold(up: Fold, lo: Fold) {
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
}

/// `series`: the coefficients, the radius and where order `order` can be trusted.
pub fn series(s: &AbSeries, trust: &[SeriesTrust], order: usize) {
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
    for tr in trust {
        println!(
            "order {} within {:.0e} of the roots for {:.3} <= g <= {:.3}",
            order, tr.tol, tr.g_min, tr.g_max
        );
    }
}

/// `report`: one row per scene.
pub fn report(summary: &ReportSummary) {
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
        "wrote {0}/index.html, {0}/report.md and {0}/summary.json",
        summary.out
    );
}

/// At most ~25 evenly spaced rows of `points`, the last always among them: a table for people
/// (--json or --csv give every point).
fn for_people<T>(points: &[T]) -> impl Iterator<Item = &T> {
    let stride = points.len().div_ceil(25).max(1);
    points
        .iter()
        .enumerate()
        .filter(move |(i, _)| i % stride == 0 || i + 1 == points.len())
        .map(|(_, r)| r)
}

/// `continuum --closure screened`: at most ~25 rows of the screened Γ(q) beside the first
/// order's exact solution.
pub fn continuum_screened(c: &fvk_sce::continuum::screened_table::ScreenedComparison) {
    let mut t = Table::new([
        "q",
        "exact (first order)",
        "screened",
        "screened/exact",
        "P = Pi/m^4",
        "two-point",
        "two-point err",
    ]);
    for r in for_people(&c.points) {
        let tp = r.screened_two_point;
        t.push([
            sig(r.q, 6),
            sig(r.exact, 10),
            sig(r.screened, 10),
            sig(r.screened / r.exact, 6),
            sig(r.screening, 6),
            tp.map_or("-".into(), |v| sig(v, 8)),
            tp.map_or("-".into(), |v| {
                format!("{:.2} %", 100.0 * (v / r.screened - 1.0))
            }),
        ]);
    }
    println!(
        "g = {}, cutoff = {}, noise = {}, components = {}, closure = screened: Gamma(cutoff) = {} \
         (first order {}), {} sweeps, residual {:.1e}, {:.2} s",
        fvk_sce::error::Short(c.g),
        fvk_sce::error::Short(c.cutoff),
        c.noise.name(),
        fvk_sce::error::Short(c.components),
        sig(c.gamma_at_cutoff, 10),
        sig(c.exact_gamma_at_cutoff, 10),
        c.sweeps,
        c.residual,
        c.seconds
    );
    print!("{}", t.render());
    println!(
        "local exponent d ln Gamma/d ln q at q_min: {:.5}; largest |screened/exact - 1|: {:.4}",
        c.exponent_at_q_min, c.max_rel_diff
    );
    match (c.two_point, c.max_rel_err.screened_two_point) {
        (Some(tp), Some(e)) => println!(
            "screened two-point q⁴√C(A − ln q)^{:.4}(1 + Bq): C = {:.6}, A = {:.6}, B = {:.6}; \
             largest error {:.2} %",
            tp.beta,
            tp.c,
            tp.a,
            tp.b,
            100.0 * e
        ),
        _ => println!(
            "screened two-point: not defined here: {}",
            c.two_point_absent.as_deref().unwrap_or("no root")
        ),
    }
}

/// `continuum`: at most ~25 rows of Γ(q) by every route, the errors and the run times.
pub fn continuum(c: &Comparison) {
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
    for r in for_people(&c.points) {
        t.push([
            sig(r.q, 6),
            sig(r.exact, 12),
            opt(r.routes.shoot_q),
            opt(r.routes.shoot_log),
            opt(r.routes.two_point),
            sig(r.routes.two_point_series, 10),
            sig(r.routes.small_q, 10),
        ]);
    }
    // Huge or tiny values in exponent form: `{:.16}` of 1e300 is 301 digits.
    let x = c.gamma_at_cutoff;
    let gamma = if x != 0.0 && x.is_finite() && !(1e-5..1e16).contains(&x.abs()) {
        format!("{x:.16e}")
    } else {
        format!("{x:.16}")
    };
    println!(
        "g = {}, cutoff = {}, exact Gamma(cutoff) = {gamma}",
        fvk_sce::error::Short(c.g),
        fvk_sce::error::Short(c.cutoff)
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
    for f in &c.failed {
        println!(
            "{} failed: {}",
            f.method.replace('-', "_"),
            super::words::words(&fvk_sce::Error::not_converged(f.method, f.reached.clone()))
        );
    }
}

/// `lattice`: the rays' deviations from the continuum and their fits.
pub fn lattice(r: &LatticeReport) {
    let closure = match r.closure {
        fvk_sce::lattice::Closure::First => String::new(),
        c => format!(
            ", closure = {} (from the first order's {} sweeps)",
            c.name(),
            r.start_sweeps
        ),
    };
    // Say when rounding, not the tolerance, set where the iteration stopped.
    let at_rounding = if r.at_rounding {
        format!(" (within the iteration's rounding, {:.1e})", r.target)
    } else {
        String::new()
    };
    println!(
        "g = {}, N = {}, modes = {:?}{}, n_max = {:.6}{closure}: {} sweeps, residual {:.2e}{at_rounding}, {:.3} s",
        fvk_sce::error::Short(r.g),
        r.n,
        r.modes,
        if r.noise.is_conserved() {
            ""
        } else {
            ", white noise"
        },
        r.n_max,
        r.sweeps,
        r.residual,
        r.seconds
    );
    if !r.noise.is_conserved() {
        // The rays' fits are of eq:S_n, the conserved noise's form; tables::lattice says so
        // instead of printing dashes without a reason.
        let mut t = Table::new(["angle", "points", "max |S/S_cont - 1|"]);
        for ray in &r.angles {
            let dev = ray.rel_dev.iter().fold(0.0f64, |m, d| m.max(d.abs()));
            t.push([
                format!("{}", ray.degrees),
                ray.n.len().to_string(),
                format!("{dev:.3e}"),
            ]);
        }
        print!("{}", t.render());
        println!(
            "max deviation from the white continuum: {:.3e} on the rays, {:.3e} over all modes",
            r.max_rel_dev, r.max_rel_dev_all_modes
        );
        println!(
            "no fits of eq:S_n: that form (A, B, f(theta)) is the conserved noise's; white noise's S is not of it (THEORY.md §10)"
        );
        return;
    }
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
}

/// `simulate` and `merge`: S_n on the rays with errors and the SCE, the fits, stationarity.
pub fn simulation(r: &SimResult) {
    println!(
        "g = {}, N = {}, {:?}, dt = {:e}, {} steps ({} burn-in) x {} runs, {}{}{}{}",
        fvk_sce::error::Short(r.g),
        r.n,
        r.modes,
        r.dt,
        r.steps,
        r.burn_in,
        r.runs,
        r.integrator.name(),
        if r.linear { ", linear" } else { "" },
        if r.precision.is_f64() {
            ""
        } else {
            ", cubic term in f32"
        },
        // A merge ran nothing itself: no rate to print.
        if r.steps_per_second.is_finite() {
            format!(": {:.0} steps/s", r.steps_per_second)
        } else {
            String::new()
        }
    );
    let mut t = Table::new(["angle", "|n|", "S", "S_err", "S_sce", "S_screened"]);
    for ray in &r.angles {
        for i in 0..ray.n.len() {
            let screened = ray.s_screened.as_ref().map_or("-".into(), |v| sig(v[i], 6));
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
                screened,
            ]);
        }
    }
    print!("{}", t.render());
    println!(
        "errors: the scatter between {} independent {} ({} degrees of freedom)",
        r.dof + 1,
        match r.error_units {
            fvk_sce::langevin::stats::UnitKind::Runs => "runs",
            fvk_sce::langevin::stats::UnitKind::Batches => "batches of the one run",
        },
        r.dof
    );
    let pm = |v: f64, e: Option<f64>| match e {
        Some(e) => format!("{v:.4} ± {}", sig(e, 2)),
        None => format!("{v:.4}"),
    };
    for ray in &r.angles {
        if let Some(f) = ray.fit {
            println!(
                "fit {:>2} deg: A = {}, B = {}",
                ray.degrees,
                pm(f.a, f.a_err),
                pm(f.b, f.b_err)
            );
        }
    }
    if !r.bands.is_empty() {
        let mut b = Table::new([
            "|n| band",
            "S/S_sce - 1",
            "err",
            "S/S_screened - 1",
            "err",
            "phi",
            "orbits",
        ]);
        let pct = |v: Option<f64>, signed: bool| {
            v.map_or("-".into(), |v| {
                if signed {
                    format!("{:+.2} %", 100.0 * v)
                } else {
                    format!("{:.2} %", 100.0 * v)
                }
            })
        };
        let n_max = fvk_sce::modes::ModeSet {
            kind: r.modes,
            n: r.n,
        }
        .n_max();
        for band in &r.bands {
            // The last band holds n_max itself: closed on the right.
            let close = if (band.n_hi - n_max).abs() < 1e-9 {
                ']'
            } else {
                ')'
            };
            b.push([
                format!("[{:.2}, {:.2}{close}", band.n_lo, band.n_hi),
                format!("{:+.2} %", 100.0 * band.excess),
                format!("{:.2} %", 100.0 * band.excess_err),
                pct(band.excess_screened, true),
                pct(band.excess_screened_err, false),
                format!("{:.2}", band.phi),
                band.orbits.to_string(),
            ]);
        }
        println!("against the first-order and the screened SCE, by bands of |n|:");
        print!("{}", b.render());
        if let (Some(e), Some(s)) = (r.excess_all, r.excess_all_err) {
            let screened = match (r.excess_all_screened, r.excess_all_screened_err) {
                (Some(x), Some(y)) => format!("{:+.2} % ± {:.2} %", 100.0 * x, 100.0 * y),
                _ => "-".into(),
            };
            println!(
                "|n| >= 2: S/S_sce - 1 = {:+.2} % ± {:.2} %, S/S_screened - 1 = {screened}",
                100.0 * e,
                100.0 * s
            );
        }
    }
    if let Some(why) = &r.screened_error {
        println!("no screened comparison: {why}");
    }
    if let Some(c) = &r.correlations {
        correlations(c);
    }
    if let (Some(z), Some(d), Some(p)) = (r.stationarity_z, r.stationarity_dof, r.stationarity_p) {
        println!(
            "stationarity: S of the first and second half differ by {z:.1} standard errors \
             (t with {d} dof, p = {p:.2}){}",
            if p < 0.01 {
                " (burn-in too short?)"
            } else {
                ""
            }
        );
    }
}

/// One line per ray mode: the SCE's rate against the three measured ones.
fn correlations(c: &Correlations) {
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
        "Gamma_screened",
        "Gamma_initial",
        "Gamma_half",
        "half/first",
        "half/screened",
        "1/tau",
        "nonexp",
    ]);
    for m in &c.modes {
        let over = |gm: Option<f64>| match (m.gamma_half, gm) {
            (Some(h), Some(gm)) => opt(Some(h / gm), m.gamma_half_err.map(|e| e / gm)),
            _ => "-".to_string(),
        };
        let inv_tau = m.tau.map(|t| 1.0 / t);
        let inv_tau_err = m.tau.zip(m.tau_err).map(|(t, e)| e / (t * t));
        t.push([
            format!("{}", m.angle),
            format!("({}, {})", m.n[0], m.n[1]),
            sig(m.abs_n, 5),
            sig(m.gamma_sce, 5),
            m.gamma_screened.map_or("-".into(), |v| sig(v, 5)),
            opt(Some(m.gamma_initial), m.gamma_initial_err),
            opt(m.gamma_half, m.gamma_half_err),
            over(Some(m.gamma_sce)),
            over(m.gamma_screened),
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
