//! Writers that read result structs: aligned text tables ([`table`]), CSV files ([`csv`]),
//! JSON documents ([`json`]) and SVG figures ([`plot`]), and the atomic file write they share.
//! Nothing here computes physics or calls a solver: every number and curve arrives in a result.

pub mod csv;
pub mod json;
pub mod plot;
pub mod table;

pub use json::to_json;

use crate::error::{Error, Result};
use std::path::Path;

/// Write `contents` to `path`, creating parent directories.
///
/// # Errors
/// [`Error::Io`] naming the path.
pub fn write_file(path: &Path, contents: &str) -> Result<()> {
    let io = |source| Error::Io {
        path: path.display().to_string(),
        source,
    };
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    // Write then rename so an interrupted run never leaves a half-written file behind.
    let tmp = path.with_extension("partial");
    std::fs::write(&tmp, contents).map_err(io)?;
    std::fs::rename(&tmp, path).map_err(io)
}
