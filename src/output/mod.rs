//! Writers that read result structs: aligned text tables, CSV files, JSON documents and SVG
//! figures. Nothing here computes physics.

pub mod plot;
pub mod table;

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

/// Serialise `value` as pretty JSON. Non-finite floats have no JSON form; serde_json writes them
/// as `null`, which is how this crate represents "not available".
pub fn to_json<T: serde::Serialize>(value: &T) -> String {
    serde_json::to_string_pretty(value).expect("result structs always serialise")
}
