//! Writers that read result structs: aligned text tables ([`table`]), CSV files ([`csv`]),
//! JSON documents ([`json`]), SVG figures ([`plot`]) and the report's HTML page ([`html`]), and
//! the atomic file write they share.
//! Nothing here computes physics or calls a solver: every number and curve arrives in a result.

pub mod csv;
pub mod html;
pub mod json;
pub mod plot;
pub mod table;

pub use json::to_json;

use crate::error::{Error, Result};
use std::path::Path;

/// Write `contents` to `path`, creating parent directories, atomically: a reader (or a process
/// killed mid-write) sees the old file or the new one, never a part. The text goes to a
/// temporary file of its own (named by the process and a counter, so concurrent writers of one
/// path never share it) in the same directory, is flushed to disk, and is renamed over `path`
/// (atomic within a directory, also on NFS and Lustre). Shards of a sweep and array tasks on a
/// shared file system rely on this.
///
/// # Errors
/// [`Error::Io`] naming the path.
pub fn write_file(path: &Path, contents: &str) -> Result<()> {
    use std::io::Write;
    use std::sync::atomic::{AtomicU64, Ordering};
    static SERIAL: AtomicU64 = AtomicU64::new(0);
    let io = |source| Error::Io {
        path: path.display().to_string(),
        source,
    };
    let dir = path.parent().filter(|d| !d.as_os_str().is_empty());
    if let Some(dir) = dir {
        std::fs::create_dir_all(dir).map_err(io)?;
    }
    let name = path
        .file_name()
        .map_or_else(|| "out".into(), |n| n.to_string_lossy().into_owned());
    let tmp_name = format!(
        ".{name}.{}.{}.tmp",
        std::process::id(),
        SERIAL.fetch_add(1, Ordering::Relaxed)
    );
    let tmp = dir.map_or_else(|| tmp_name.clone().into(), |d| d.join(&tmp_name));
    let written = std::fs::File::create(&tmp).and_then(|mut f| {
        f.write_all(contents.as_bytes())?;
        // On disk before the rename, so a node that loses power keeps the old file or the new.
        f.sync_all()
    });
    if let Err(e) = written.and_then(|()| std::fs::rename(&tmp, path)) {
        std::fs::remove_file(&tmp).ok();
        return Err(io(e));
    }
    Ok(())
}
