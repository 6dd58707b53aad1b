//! The report's scenes. Each is a [`Scene`]: a name, its inputs (everything its files depend
//! on: the key it is cached by) and a `run` that computes only those inputs and writes its
//! files. [`all`] lists them in report order.

pub mod ab;
pub mod continuum_error;
pub mod dynamics;
pub mod lattice;
pub mod lattice_ab;
pub mod ode;
pub mod screened;
pub mod simulation;
pub mod structure_theory;
pub mod thermal;
pub mod validity;
pub mod work_precision;

use crate::error::Result;
use crate::langevin::sim::Observe;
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
    /// Its paragraph of report.md.
    pub text: String,
    /// Whether its simulations all came from the cache.
    pub cached: bool,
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
        Box::new(lattice::Lattice),
        Box::new(lattice_ab::LatticeAb),
        Box::new(simulation::Simulation),
        Box::new(dynamics::Dynamics),
        Box::new(screened::Screened),
        Box::new(validity::Validity),
        Box::new(work_precision::WorkPrecisionScene),
        Box::new(thermal::Thermal),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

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
