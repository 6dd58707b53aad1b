//! The studies built on the simulator: `validity` (the map of the SCE's error with the 0-D
//! analogue; `--shard K/M` one task's cells of it, `--status` how far its cache is) and
//! `plot dynamics` (time correlations of finished runs). Arguments in, library calls, results
//! out: no physics here.

use super::{mode_kind, read_checkpoint, Bar};
use crate::cli::{PlotSimArgs, StepRuleArg, ValidityArgs};
use fvk_sce::analysis::dynamics::Correlations;
use fvk_sce::analysis::dynamics_figures::{figures, DynamicsFigures};
use fvk_sce::analysis::simulation::SimResult;
use fvk_sce::error::{Param, Range};
use fvk_sce::modes::ModeSet;
use fvk_sce::output::table::{sig, Table};
use fvk_sce::output::{plot, to_json, write_file};
use fvk_sce::validity::{
    zero_d_curves, Cell, Plan, Shard, StepRule, SweepStatus, ValidityParams, ValidityResult,
};
use fvk_sce::{Error, Result};
use serde_json::json;

/// `fvk-sce validity`.
pub fn validity(a: ValidityArgs) -> Result<()> {
    if a.zero_d {
        let z = zero_d_curves();
        if a.output.json {
            println!("{}", to_json(&json!({ "zero_d": z })));
        } else {
            let mut t = Table::new(["phi", "real exact/closure-1", "complex exact/closure-1"]);
            for (r, c) in z.real.iter().zip(&z.complex) {
                t.push([sig(r.phi, 3), sig(r.excess, 5), sig(c.excess, 5)]);
            }
            print!("{}", t.render());
        }
        return Ok(());
    }
    // The shard's form and the directory are checked before the plan solves every cell's
    // lattice SCE.
    let shard = a.shard.as_deref().map(Shard::parse).transpose()?;
    fvk_sce::report::check_out_dir(&a.out)?;
    let p = ValidityParams {
        gs: a.g.clone(),
        ns: a.n.clone(),
        modes: a.modes.iter().map(|&m| mode_kind(m)).collect(),
        seconds_at_12: a.budget,
        runs: a.runs,
        seed: a.seed,
        step: match a.step {
            StepRuleArg::Sweep => StepRule::Sweep,
            StepRuleArg::Advised => StepRule::Advised,
        },
    };
    let plan = Plan::with_noise(&p, super::noise_of(a.noise))?.retry_failed(a.retry_failed);
    let st = plan.status(&a.out, shard);
    if a.status {
        if a.output.json {
            println!("{}", to_json(&st));
        } else {
            println!("{}", status_line(&st, plan.cells.len(), &a.out));
        }
        return Ok(());
    }
    let remaining = st.steps_total - st.steps_done;
    let whose = match shard {
        Some(s) => format!(
            "validity shard {s}: {} of {}",
            st.cells_total,
            plan.cells.len()
        ),
        None => format!("validity: {}", st.cells_total),
    };
    eprintln!(
        "{whose} cells, {} steps ({remaining} still to run; cached cells are read from {}), about {} on 2 cores",
        st.steps_total,
        a.out.join("cache").display(),
        duration(st.remaining_seconds)
    );
    let bar = indicatif::ProgressBar::new(remaining);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "validity {bar:40} {pos}/{len} steps  {msg}  eta {eta}",
        )
        .expect("static template"),
    );
    let obs = Bar(bar);
    let total = plan.cells.len();
    let mut each = |k: usize, c: &Cell| {
        obs.0.set_message(format!(
            "cell {}/{total} done (g = {}, N = {})",
            k + 1,
            c.g,
            c.n
        ));
    };
    if let Some(s) = shard {
        // A shard writes only its cells' cache files: the map is the collecting call's.
        let r = plan.sweep_shard(s, &a.out, &obs, &mut each, &mut || Ok(()))?;
        obs.0.finish_and_clear();
        let cells: Vec<Cell> = r.cells.iter().map(|c| c.cell.clone()).collect();
        if let Some(path) = &a.csv {
            let part = ValidityResult {
                cells: cells.clone(),
                zero_d: zero_d_curves(),
            };
            write_file(path, &fvk_sce::output::csv::validity_csv(&part))?;
        }
        if a.output.json {
            println!("{}", to_json(&r));
        } else {
            let which: Vec<String> = r.cells.iter().map(|c| c.index.to_string()).collect();
            println!(
                "shard {s}: cells {} of the plan's {} (the map: fvk-sce validity with the same grid and --out {})",
                which.join(", "),
                r.plan_cells,
                a.out.display()
            );
            print_cells(&cells);
        }
        return Ok(());
    }
    let r = plan.sweep(&a.out, &obs, &mut each)?;
    obs.0.finish_and_clear();
    write_outputs(&a, &r)?;
    if a.output.json {
        println!("{}", to_json(&r));
    } else {
        print_cells(&r.cells);
    }
    Ok(())
}

/// `validity --status` as one line.
fn status_line(st: &SweepStatus, plan_cells: usize, out: &std::path::Path) -> String {
    // Cells that failed before their first checkpoint count no steps: then there is no share.
    let steps = if st.steps_total == 0 {
        "no steps to run".to_string()
    } else {
        format!(
            "{}/{} steps ({:.1} %)",
            st.steps_done,
            st.steps_total,
            100.0 * st.steps_done as f64 / st.steps_total as f64
        )
    };
    let whose = match st.shard {
        Some(s) => format!(
            "validity shard {s} ({} of {plan_cells} cells)",
            st.cells_total
        ),
        None => "validity".into(),
    };
    let cache = out.join("cache");
    if !st.cache_found {
        return format!(
            "{whose}: no cache in {} yet: {} cells, {} steps, about {} on 2 cores",
            cache.display(),
            st.cells_total,
            st.steps_total,
            duration(st.remaining_seconds)
        );
    }
    let failed = match st.cells_failed {
        0 => String::new(),
        k => format!(", {k} failed (rerun with --retry-failed)"),
    };
    format!(
        "{whose}: {}/{} cells done{failed}, {steps}, about {} left on 2 cores (cache {})",
        st.cells_done,
        st.cells_total,
        duration(st.remaining_seconds),
        cache.display()
    )
}

/// Seconds as people read them: "45 s", "12.5 min", "3.2 h".
fn duration(secs: f64) -> String {
    if secs < 120.0 {
        format!("{secs:.0} s")
    } else if secs < 7200.0 {
        format!("{:.1} min", secs / 60.0)
    } else {
        format!("{:.1} h", secs / 3600.0)
    }
}

/// validity.json, the two figures and the CSV.
fn write_outputs(a: &ValidityArgs, r: &ValidityResult) -> Result<()> {
    write_file(&a.out.join("validity.json"), &to_json(r))?;
    write_file(
        &a.out.join("validity_excess.svg"),
        &plot::excess_vs_g(r).render()?,
    )?;
    write_file(
        &a.out.join("validity_collapse.svg"),
        &plot::collapse(r).render()?,
    )?;
    let csv = fvk_sce::output::csv::validity_csv(r);
    write_file(&a.out.join("validity.csv"), &csv)?;
    if let Some(path) = &a.csv {
        write_file(path, &csv)?;
    }
    Ok(())
}

/// One line per cell, then the bands of each.
fn print_cells(cells: &[Cell]) {
    if let Some(c) = cells.iter().find(|c| !c.noise.is_conserved()) {
        println!(
            "{} noise: excess against the {} first-order SCE",
            c.noise.name(),
            c.noise.name()
        );
    }
    let mut t = Table::new([
        "g",
        "N",
        "modes",
        "dt",
        "runs",
        "T/run",
        "excess(|n|>=2)",
        "bands: [lo, hi) excess ± err (phi)",
    ]);
    for c in cells {
        let all = match (c.excess_all, c.excess_all_err, &c.error) {
            (Some(e), Some(s), _) => format!("{:+.2} % ± {:.2} %", 100.0 * e, 100.0 * s),
            (_, _, Some(_)) => "failed".into(),
            _ => "-".into(),
        };
        // The last band holds n_max itself: closed on the right.
        let n_max = ModeSet {
            kind: c.modes,
            n: c.n,
        }
        .n_max();
        let bands: Vec<String> = c
            .bands
            .iter()
            .map(|b| {
                let close = if (b.n_hi - n_max).abs() < 1e-9 {
                    ']'
                } else {
                    ')'
                };
                format!(
                    "[{:.1},{:.1}{close} {:+.1}±{:.1} ({:.2})",
                    b.n_lo,
                    b.n_hi,
                    100.0 * b.excess,
                    100.0 * b.excess_err,
                    b.phi
                )
            })
            .collect();
        t.push([
            fvk_sce::error::Short(c.g).to_string(),
            c.n.to_string(),
            format!("{:?}", c.modes).to_lowercase(),
            format!("{:.2e}", c.dt),
            c.runs.to_string(),
            sig(c.time_units, 3),
            format!("{all}{}", if c.retried { " (dt/2)" } else { "" }),
            bands.join("  "),
        ]);
    }
    print!("{}", t.render());
    for c in cells.iter().filter(|c| c.error.is_some()) {
        println!(
            "g = {}, N = {}: {}",
            c.g,
            c.n,
            c.error.as_deref().unwrap_or("")
        );
    }
}

/// `fvk-sce plot dynamics`.
pub fn plot_dynamics(a: PlotSimArgs) -> Result<()> {
    let theory = fvk_sce::theory::Theory::new()?;
    let mut results = Vec::new();
    for p in &a.inputs {
        let ck = read_checkpoint(Param::Inputs, p)?;
        if !ck.finished() {
            return Err(Error::bad(Param::Inputs, p.display(), Range::Finished));
        }
        if ck.config.corr_lags.is_none() {
            return Err(Error::bad(
                Param::Correlations,
                p.display(),
                Range::Measured,
            ));
        }
        results.push(SimResult::with_theory(&ck, f64::NAN, &theory)?);
    }
    let (kind, n) = (results[0].modes, results[0].n);
    let n_max = ModeSet { kind, n }.n_max();
    let pairs: Vec<(f64, &Correlations)> = results
        .iter()
        .map(|r| (r.g, r.correlations.as_ref().expect("checked above")))
        .collect();
    let DynamicsFigures {
        decays,
        rates,
        rate_or_shape: verdicts,
    } = figures(&pairs, n_max, None, &[1.0, 2.0, 4.0, 8.0]);
    let f1 = a.out_dir.join("dynamics_decay.svg");
    write_file(
        &f1,
        &plot::LineChart::render_panels(&plot::decay_panels(&decays, n), 2)?,
    )?;
    let f2 = a.out_dir.join("dynamics_rates.svg");
    write_file(
        &f2,
        &plot::LineChart::render_panels(&plot::rate_panels(&rates, n_max), 2)?,
    )?;
    if a.output.json {
        println!(
            "{}",
            to_json(&json!({"rate_or_shape": verdicts, "rates": rates, "decays": decays}))
        );
    } else {
        println!("wrote {}\nwrote {}", f1.display(), f2.display());
    }
    Ok(())
}
