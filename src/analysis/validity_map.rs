//! The validity map's results: a finished cell read by bands of |n| against both closures, and
//! the whole map with the 0-D curves beside it (the sweep that makes them is
//! [`crate::validity`], which re-exports these).

use crate::analysis::validity::{bands, with_closure, Band, Prediction};
use crate::error::Result;
use crate::langevin::{stats::units, Checkpoint};
use crate::lattice::Closure;
use crate::model::Noise;
use crate::modes::ModeKind;
use crate::zero_d::{self, Field, ZeroDPoint};
use serde::Serialize;

/// One cell of the map.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cell {
    /// Coupling.
    pub g: f64,
    /// Half-width.
    pub n: usize,
    /// Mode set.
    pub modes: ModeKind,
    /// Time step used (halved after a blow-up).
    pub dt: f64,
    /// Runs.
    pub runs: usize,
    /// Time units per run after the burn-in.
    pub time_units: f64,
    /// S/S_SCE − 1 by bands of |n|.
    pub bands: Vec<Band>,
    /// Mean of S/S_SCE − 1 over the independent modes with |n| ≥ 2.
    pub excess_all: Option<f64>,
    /// Its standard error between runs.
    pub excess_all_err: Option<f64>,
    /// Mean of S/S_screened − 1 over the same modes against the screened closure (THEORY.md
    /// §9), solved from the cell's model when the cell is read (theory only: the cached
    /// simulation is the same); `None` when that solve failed (`screened_error`).
    pub excess_all_screened: Option<f64>,
    /// Its standard error between runs.
    pub excess_all_screened_err: Option<f64>,
    /// Why the cell has no screened comparison, if its screened solve failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub screened_error: Option<String>,
    /// Mean of S/S_dynamic − 1 over the same modes against the dynamic closure (THEORY.md
    /// §11), solved when the cell is read like the screened one.
    pub excess_all_dynamic: Option<f64>,
    /// Its standard error between runs.
    pub excess_all_dynamic_err: Option<f64>,
    /// Why the cell has no dynamic comparison, if its dynamic solve failed.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dynamic_error: Option<String>,
    /// Degrees of freedom of the errors (runs − 1).
    pub dof: usize,
    /// Whether the first attempt blew up and the cell was rerun at half the step.
    pub retried: bool,
    /// Why the cell has no result, if it failed twice.
    pub error: Option<String>,
    /// The forcing; absent from the JSON when conserved (the map's form before the choice).
    #[serde(skip_serializing_if = "Noise::is_conserved")]
    pub noise: Noise,
}

/// The whole map, with the 0-D curves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ValidityResult {
    /// One per (g, N, mode set).
    pub cells: Vec<Cell>,
    /// The 0-D analogue: `real` and `complex` curves of exact/closure − 1 against φ.
    pub zero_d: ZeroD,
}

/// The two 0-D curves.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ZeroD {
    /// dx = −(ax + bx³)dt + dW.
    pub real: Vec<ZeroDPoint>,
    /// dξ = −(aξ + b|ξ|²ξ)dt + dW.
    pub complex: Vec<ZeroDPoint>,
}

/// The 0-D curves on 41 values of φ from 0 to 1.
pub fn zero_d_curves() -> ZeroD {
    ZeroD {
        real: zero_d::curve(Field::Real, 41),
        complex: zero_d::curve(Field::Complex, 41),
    }
}

/// A finished cell's bands, against the first-order SCE `sce` and the screened closure (solved
/// here, once per cell; a failure is recorded in the cell, not returned).
///
/// # Errors
/// An invalid mode set in the checkpoint.
pub fn read_cell(ck: &Checkpoint, sce: &[f64], retried: bool) -> Result<Cell> {
    let c = &ck.config;
    let model = c.model()?;
    let u = units(ck)?;
    let (mut b, all) = bands(
        &u,
        &Prediction::from_gamma(&model, &u.modes, sce),
        &model.modes,
    );
    let mut against = |closure: Closure| match crate::lattice::sce_gamma_with(&model, closure) {
        Ok(gs) => (
            with_closure(
                &mut b,
                &u,
                &Prediction::from_gamma(&model, &u.modes, &gs),
                &model.modes,
                closure,
            ),
            None,
        ),
        Err(e) => (
            None,
            Some(match closure {
                Closure::Screened => format!("the screened SCE did not solve: {e}"),
                _ => format!("the {} closure did not solve: {e}", closure.name()),
            }),
        ),
    };
    let (all_screened, screened_error) = against(Closure::Screened);
    let (all_dynamic, dynamic_error) = against(Closure::Dynamic);
    Ok(Cell {
        g: c.g,
        n: c.n,
        modes: c.modes,
        dt: c.dt,
        runs: c.runs,
        time_units: (c.steps - c.burn_in) as f64 * c.dt,
        bands: b,
        excess_all: all.map(|a| a.value),
        excess_all_err: all.map(|a| a.err),
        excess_all_screened: all_screened.map(|a| a.value),
        excess_all_screened_err: all_screened.map(|a| a.err),
        screened_error,
        excess_all_dynamic: all_dynamic.map(|a| a.value),
        excess_all_dynamic_err: all_dynamic.map(|a| a.err),
        dynamic_error,
        dof: u.dof(),
        retried,
        error: None,
        noise: c.noise,
    })
}
