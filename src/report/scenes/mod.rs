//! The report's scenes. Each is a [`Scene`]: a name, its inputs (everything its files depend
//! on: the key it is cached by) and a `run` that computes only those inputs and writes its
//! files. [`all`] lists them in report order. A scene says what it shows in at most three
//! sentences ([`SceneOutput::text`]) and gives its numbers as tables ([`SceneOutput::tables`]:
//! one row per g, band group or closure, errors in columns of their own), which report.md and
//! index.html both show; `numbers` keeps every number for summary.json.

pub mod ab;
pub mod continuum_error;
pub mod dynamic_closure;
pub mod dynamics;
pub mod lattice;
pub mod lattice_ab;
pub mod ode;
pub mod screened;
pub mod screened_continuum;
pub mod simulation;
pub mod structure_theory;
pub mod thermal;
pub mod validity;
pub mod work_precision;

use crate::error::Result;
use crate::langevin::sim::Observe;
use crate::output::table::Table;
use crate::output::write_file;
use crate::theory::Theory;
use std::path::Path;

/// What a scene runs with: the output directory, the size of its runs, the command's theory
/// and the progress observer of the simulations.
pub struct Context<'a> {
    /// Output directory.
    pub out: &'a Path,
    /// Small simulations.
    pub quick: bool,
    /// Built once per report.
    pub theory: &'a Theory,
    /// Progress of the simulations.
    pub obs: &'a dyn Observe,
}

/// What a scene produced.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SceneOutput {
    /// Files written, relative to the output directory.
    pub files: Vec<String>,
    /// The numbers that matter (into summary.json).
    pub numbers: serde_json::Value,
    /// What it shows, in at most three sentences (report.md and index.html); the numbers go in
    /// `tables`.
    pub text: String,
    /// Its numbers as captioned tables.
    pub tables: Vec<SceneTable>,
    /// Whether its simulations all came from the cache.
    pub cached: bool,
}

/// A table of a scene with a one-line caption.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SceneTable {
    /// What the table holds, in a few words.
    pub caption: String,
    /// Header and rows.
    pub table: Table,
}

impl SceneTable {
    /// A captioned table with these column names and no rows.
    pub fn new<S: Into<String>>(caption: &str, header: impl IntoIterator<Item = S>) -> Self {
        SceneTable {
            caption: caption.into(),
            table: Table::new(header),
        }
    }

    /// Append a row.
    pub fn push<S: Into<String>>(&mut self, row: impl IntoIterator<Item = S>) {
        self.table.push(row);
    }
}

/// `100 x` with `digits` decimals and a sign: a ratio minus one as a percentage.
pub fn pct(x: f64, digits: usize) -> String {
    if x.is_finite() {
        format!("{:+.*}", digits, 100.0 * x)
    } else {
        "–".into()
    }
}

/// `100 x` with `digits` decimals, no sign: an error or a magnitude in per cent.
pub fn pct_abs(x: f64, digits: usize) -> String {
    if x.is_finite() {
        format!("{:.*}", digits, 100.0 * x)
    } else {
        "–".into()
    }
}

/// An optional number with `digits` decimals, "–" when absent or not finite.
pub fn fixed(x: Option<f64>, digits: usize) -> String {
    x.filter(|v| v.is_finite())
        .map_or("–".into(), |v| format!("{v:.digits$}"))
}

impl SceneOutput {
    /// Write `body` to `name` under `out` and record the file.
    ///
    /// # Errors
    /// [`crate::Error::Io`].
    pub fn save(&mut self, out: &Path, name: &str, body: &str) -> Result<()> {
        write_file(&out.join(name), body)?;
        self.files.push(name.to_string());
        Ok(())
    }
}

/// One scene of the report.
pub trait Scene {
    /// Its name (the `--only` word and the report.md heading).
    fn name(&self) -> &'static str;
    /// Everything its files depend on, as JSON: the key its results are cached by. Only the
    /// simulations are worth caching today; [`crate::report::cache`] keys each of the
    /// `simulation` scene's configurations (its inputs) by their JSON and the crate version.
    fn inputs(&self, quick: bool) -> serde_json::Value;
    /// Compute and write its files.
    ///
    /// # Errors
    /// Whatever its solvers or writers return; the report records it and goes on.
    fn run(&self, ctx: &Context<'_>) -> Result<SceneOutput>;
}

/// Every scene, in report order (the order of [`super::SCENES`]).
pub fn all() -> Vec<Box<dyn Scene>> {
    vec![
        Box::new(ab::Ab),
        Box::new(structure_theory::StructureTheory),
        Box::new(ode::Ode),
        Box::new(continuum_error::ContinuumError),
        Box::new(screened_continuum::ScreenedContinuum),
        Box::new(lattice::Lattice),
        Box::new(lattice_ab::LatticeAb),
        Box::new(simulation::Simulation),
        Box::new(dynamics::Dynamics),
        Box::new(screened::Screened),
        Box::new(dynamic_closure::DynamicClosure),
        Box::new(validity::Validity),
        Box::new(work_precision::WorkPrecisionScene),
        Box::new(thermal::Thermal),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentages_carry_their_sign_and_a_dash_when_absent() {
        assert_eq!(pct(0.2434, 1), "+24.3");
        assert_eq!(pct(-0.0625, 2), "-6.25");
        assert_eq!(pct_abs(0.0012, 2), "0.12");
        assert_eq!(pct(f64::NAN, 1), "–");
        assert_eq!(fixed(None, 3), "–");
        assert_eq!(fixed(Some(-0.4567), 3), "-0.457");
    }

    #[test]
    fn scenes_run_in_the_order_of_their_names_and_declare_their_inputs() {
        let names: Vec<&str> = all().iter().map(|s| s.name()).collect();
        assert_eq!(names, super::super::SCENES);
        for s in all() {
            for quick in [false, true] {
                assert!(s.inputs(quick).is_object(), "{} inputs", s.name());
            }
        }
    }
}
