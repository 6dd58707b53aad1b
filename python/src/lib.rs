//! The Python extension `fvk_sce._native`: thin PyO3 wrappers over the fvk-sce library, numpy
//! arrays in and out. No physics here: every number comes from the same Rust functions the CLI
//! calls. The pure-Python package `fvk_sce` re-exports these and turns the nested results of
//! `continuum`, `simulate` and `zero_d` into dicts of ndarrays.
//!
//! One module per family, as in the crate: [`algebraic`] (ab, fold, series, coupling),
//! [`continuum`], [`lattice`], [`simulate`] (with merge), [`sample`], [`validity`] (with the
//! 0-D analogue); beside them [`convert`] (Python values in by one rule per kind of argument,
//! results out), [`errors`] (library errors as exceptions, with the CLI's advice in keywords),
//! [`ensemble`] (what simulate and sample share: resume, checkpoint files, progress) and
//! [`progress`] (every long call on a thread of its own, Ctrl-C seen by the caller).

mod algebraic;
mod continuum;
mod convert;
mod ensemble;
mod errors;
mod lattice;
mod progress;
mod sample;
mod simulate;
mod validity;

use pyo3::prelude::*;

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::add_exceptions(m)?;
    algebraic::register(m)?;
    continuum::register(m)?;
    lattice::register(m)?;
    simulate::register(m)?;
    sample::register(m)?;
    validity::register(m)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
