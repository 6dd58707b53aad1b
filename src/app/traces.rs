//! `lattice --trace NX,NY --trace-out FILE`: the dynamic closure's C_n(t), R_n(t) for chosen
//! modes, parsed and checked before the solve, attached to the report after it and written as
//! CSV or JSON.

use fvk_sce::analysis::lattice_report::LatticeReport;
use fvk_sce::error::{Param, Range};
use fvk_sce::lattice::Closure;
use fvk_sce::output::write_file;
use fvk_sce::{Error, Result};
use std::path::Path;

/// The modes of `--trace`, refused unless the closure is the dynamic one (the others' C_n(t)
/// is one exponential by construction) or when `--trace-out` has no mode to write.
pub fn parse(args: &[String], out: Option<&Path>, closure: Closure) -> Result<Vec<(i64, i64)>> {
    if closure != Closure::Dynamic {
        if let Some(first) = args.first() {
            return Err(Error::bad(Param::Trace, first.clone(), Range::DynamicOnly));
        }
    }
    let mut modes = Vec::new();
    for a in args {
        let bad = || Error::bad(Param::Trace, a.clone(), Range::InModeSet);
        let (x, y) = a.split_once(',').ok_or_else(bad)?;
        let x: i64 = x.trim().parse().map_err(|_| bad())?;
        let y: i64 = y.trim().parse().map_err(|_| bad())?;
        if (x, y) == (0, 0) {
            return Err(bad());
        }
        modes.push((x, y));
    }
    if let (Some(path), true) = (out, modes.is_empty()) {
        return Err(Error::bad(
            Param::Trace,
            format!("(none, with --trace-out {})", path.display()),
            Range::NonEmpty,
        ));
    }
    Ok(modes)
}

/// The report with the traces of `modes` (from its dynamic solution), written to `out` if given.
pub fn attach(r: LatticeReport, modes: &[(i64, i64)], out: Option<&Path>) -> Result<LatticeReport> {
    if modes.is_empty() {
        return Ok(r);
    }
    let r = r.with_traces(modes)?;
    if let Some(path) = out {
        let text = if path.extension().is_some_and(|e| e == "json") {
            serde_json::to_string_pretty(&r.traces).map_err(|e| Error::Io {
                path: path.display().to_string(),
                source: std::io::Error::other(e),
            })?
        } else {
            fvk_sce::output::csv::traces_csv(&r.traces)
        };
        write_file(path, &text)?;
    }
    Ok(r)
}
