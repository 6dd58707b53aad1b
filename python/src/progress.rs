//! What a long call (`simulate`, `validity`) does between its chunks, with the GIL held: redraw
//! one progress line on Python's `sys.stderr` ([`Progress`]) and see Ctrl-C ([`Interrupt`]).

use crate::errors::to_pyerr;
use pyo3::prelude::*;
use std::time::{Duration, Instant};

/// One progress line on `sys.stderr`, redrawn in place ("\r…") at most once per `every`, and
/// cleared by [`Progress::finish`] if it was ever drawn.
pub struct Progress {
    on: bool,
    every: Duration,
    last: Instant,
    drawn: bool,
}

impl Progress {
    /// A line that is drawn only when `on`, at most once per `every` (zero: on every call).
    pub fn new(on: bool, every: Duration) -> Self {
        Progress {
            on,
            every,
            last: Instant::now(),
            drawn: false,
        }
    }

    /// Redraw the line with `line()` (built only when it is drawn).
    pub fn show(&mut self, py: Python<'_>, line: impl FnOnce() -> String) {
        if !self.on || self.last.elapsed() < self.every {
            return;
        }
        self.last = Instant::now();
        self.drawn = true;
        write_stderr(py, &format!("\r{}", line()), true);
    }

    /// Clear the line if it was drawn.
    pub fn finish(self, py: Python<'_>) {
        if self.drawn {
            write_stderr(py, "\r\x1b[K", false);
        }
    }
}

/// Python's `sys.stderr` (so that notebooks and pytest's capture see it), errors ignored: a
/// progress line must never fail the computation.
fn write_stderr(py: Python<'_>, s: &str, flush: bool) {
    if let Ok(err) = py.import("sys").and_then(|s| s.getattr("stderr")) {
        let _ = err.call_method1("write", (s,));
        if flush {
            let _ = err.call_method0("flush");
        }
    }
}

/// Ctrl-C between chunks: the `KeyboardInterrupt` is kept here while the library is told to
/// stop with an error of its own, and raised by [`Interrupt::finish`] instead of that error.
#[derive(Default)]
pub struct Interrupt(Option<PyErr>);

impl Interrupt {
    /// Python's pending signals; on one, `Err(stop())` for the library to return.
    pub fn check(
        &mut self,
        py: Python<'_>,
        stop: impl FnOnce() -> fvk_sce::Error,
    ) -> fvk_sce::Result<()> {
        match py.check_signals() {
            Ok(()) => Ok(()),
            Err(e) => {
                self.0 = Some(e);
                Err(stop())
            }
        }
    }

    /// The kept `KeyboardInterrupt` if there was one, else `r` with its error as a Python one.
    pub fn finish<T>(self, r: fvk_sce::Result<T>) -> PyResult<T> {
        match self.0 {
            Some(e) => Err(e),
            None => r.map_err(to_pyerr),
        }
    }
}
