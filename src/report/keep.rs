//! A report of some scenes (`only`) into a directory that already holds a fuller one keeps the
//! others: every run records each scene's whole outcome (its text and tables too, which
//! summary.json leaves out) in `cache/scenes.json`, beside the simulations it reuses, and a
//! partial run takes the scenes it does not run from there, so report.md, summary.json and
//! index.html stay whole, each scene as it was last computed. Where the directory's report
//! cannot be kept (no record of a scene it lists, or the other mode, quick or full), the run
//! refuses before computing anything and says how to go on.

use super::scenes::SceneTable;
use super::{ReportOptions, SceneOutcome, SCENES};
use crate::error::{Error, Param, Range, Result};
use crate::output::table::Table;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// One scene as the record keeps it.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Kept {
    name: String,
    files: Vec<String>,
    seconds: f64,
    cached: bool,
    error: Option<String>,
    numbers: serde_json::Value,
    text: String,
    /// (caption, header, rows) per table.
    tables: Vec<(String, Vec<String>, Vec<Vec<String>>)>,
}

/// The record of the report in a directory.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Record {
    /// The crate version that wrote it.
    version: String,
    quick: bool,
    scenes: Vec<Kept>,
}

fn record_path(out: &Path) -> PathBuf {
    out.join("cache").join("scenes.json")
}

impl From<&SceneOutcome> for Kept {
    fn from(s: &SceneOutcome) -> Self {
        Kept {
            name: s.name.clone(),
            files: s.files.clone(),
            seconds: s.seconds,
            cached: s.cached,
            error: s.error.clone(),
            numbers: s.numbers.clone(),
            text: s.text.clone(),
            tables: s
                .tables
                .iter()
                .map(|t| {
                    (
                        t.caption.clone(),
                        t.table.header.clone(),
                        t.table.rows.clone(),
                    )
                })
                .collect(),
        }
    }
}

impl From<Kept> for SceneOutcome {
    fn from(k: Kept) -> Self {
        SceneOutcome {
            name: k.name,
            files: k.files,
            seconds: k.seconds,
            cached: k.cached,
            error: k.error,
            numbers: k.numbers,
            text: k.text,
            tables: k
                .tables
                .into_iter()
                .map(|(caption, header, rows)| SceneTable {
                    caption,
                    table: Table { header, rows },
                })
                .collect(),
        }
    }
}

/// The scenes of the report already in `opts.out` that this run does not render, to be kept;
/// empty when every scene runs or the directory holds no report.
///
/// # Errors
/// [`Error::Invalid`] naming `only` when the directory's report lists scenes this run would
/// drop and cannot keep (no record of them, or a report of the other mode).
pub fn previous(opts: &ReportOptions) -> Result<Vec<SceneOutcome>> {
    if opts.only.is_none() {
        return Ok(Vec::new());
    }
    let Some(listed) = listed_scenes(&opts.out) else {
        return Ok(Vec::new());
    };
    let others: Vec<String> = listed.into_iter().filter(|n| !opts.wants(n)).collect();
    if others.is_empty() {
        return Ok(Vec::new());
    }
    let refuse = |why: &'static str| {
        Error::bad(
            Param::Only,
            opts.only.as_ref().map(|o| o.join(",")).unwrap_or_default(),
            Range::KeepsReport {
                scenes: others.join(", "),
                why,
            },
        )
    };
    let record: Record = std::fs::read(record_path(&opts.out))
        .ok()
        .and_then(|b| serde_json::from_slice(&b).ok())
        .filter(|r: &Record| r.version == env!("CARGO_PKG_VERSION"))
        .ok_or_else(|| refuse("there is no record of them to keep"))?;
    if record.quick != opts.quick {
        return Err(refuse(if record.quick {
            "they are of a quick report"
        } else {
            "they are of a full report"
        }));
    }
    others
        .iter()
        .map(|n| {
            record
                .scenes
                .iter()
                .find(|k| &k.name == n)
                .cloned()
                .map(SceneOutcome::from)
                .ok_or_else(|| refuse("there is no record of them to keep"))
        })
        .collect()
}

/// The scene names summary.json in `out` lists, if there is one.
fn listed_scenes(out: &Path) -> Option<Vec<String>> {
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).ok()?).ok()?;
    Some(
        v.get("scenes")?
            .as_array()?
            .iter()
            .filter_map(|s| s.get("name")?.as_str().map(String::from))
            .collect(),
    )
}

/// `ran` and `kept` in report order.
pub fn merged(ran: Vec<SceneOutcome>, kept: Vec<SceneOutcome>) -> Vec<SceneOutcome> {
    let mut all: Vec<SceneOutcome> = ran.into_iter().chain(kept).collect();
    all.sort_by_key(|s| SCENES.iter().position(|n| *n == s.name));
    all
}

/// Record `scenes` (the whole report now in `out`) for later partial runs.
///
/// # Errors
/// [`Error::Io`] when the record cannot be written.
pub fn record(out: &Path, quick: bool, scenes: &[SceneOutcome]) -> Result<()> {
    let r = Record {
        version: env!("CARGO_PKG_VERSION").into(),
        quick,
        scenes: scenes.iter().map(Kept::from).collect(),
    };
    crate::output::write_file(
        &record_path(out),
        &serde_json::to_string(&r).expect("a record serialises"),
    )
}
