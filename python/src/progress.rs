//! What a long call does about Ctrl-C and progress: its work runs on a thread of its own
//! ([`interruptible`]) while the calling thread, which alone sees Python's signals, looks for
//! Ctrl-C and tells the work to stop ([`Stop`], read by the library's loops through the
//! observer it is given); the work redraws one progress line on Python's `sys.stderr`
//! ([`Progress`]).

use crate::errors::to_pyerr;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{mpsc, Arc};
use std::time::{Duration, Instant};

/// How often the calling thread looks for Ctrl-C.
const POLL: Duration = Duration::from_millis(50);

/// A request to stop, set by the calling thread on Ctrl-C and read by the work.
#[derive(Clone, Default)]
pub struct Stop(Arc<AtomicBool>);

impl Stop {
    /// Whether Ctrl-C was pressed.
    pub fn requested(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }

    /// `Err(Interrupted)` once Ctrl-C was pressed: for the work's own loops and callbacks.
    pub fn check(&self) -> fvk_sce::Result<()> {
        if self.requested() {
            Err(fvk_sce::Error::Interrupted)
        } else {
            Ok(())
        }
    }

    fn set(&self) {
        self.0.store(true, Ordering::Relaxed);
    }
}

/// The observer a long library call is given: it asks the library's loops to stop once
/// Ctrl-C was pressed.
pub struct StopObserver(pub Stop);

impl fvk_sce::observe::Observe for StopObserver {
    fn interrupted(&self) -> bool {
        self.0.requested()
    }
}

/// Run `work` on a thread of its own and wait for it, looking for Ctrl-C every 50 ms (the GIL
/// is released meanwhile). On Ctrl-C the work's [`Stop`] is set, and this waits up to `grace`
/// for it to end (the library's loops stop at their next check, finished work saved), then
/// raises `KeyboardInterrupt`; a second Ctrl-C raises it at once. Work still running then
/// (a loop without checks) finishes on its own thread and its result is dropped.
///
/// A library error of the work is raised as its Python exception ([`to_pyerr`] by default,
/// or `err` of [`interruptible_with`]).
pub fn interruptible<T: Send + 'static>(
    py: Python<'_>,
    grace: Duration,
    work: impl FnOnce(Stop) -> fvk_sce::Result<T> + Send + 'static,
) -> PyResult<T> {
    interruptible_with(py, grace, work, to_pyerr)
}

/// [`interruptible`] with the library's errors turned into Python's by `err`.
pub fn interruptible_with<T: Send + 'static>(
    py: Python<'_>,
    grace: Duration,
    work: impl FnOnce(Stop) -> fvk_sce::Result<T> + Send + 'static,
    err: impl FnOnce(fvk_sce::Error) -> PyErr,
) -> PyResult<T> {
    let stop = Stop::default();
    let (tx, rx) = mpsc::channel();
    // A Mutex only to make the receiver Sync for allow_threads: no other thread locks it.
    let rx = std::sync::Mutex::new(rx);
    let worker_stop = stop.clone();
    std::thread::Builder::new()
        .name("fvk-sce".into())
        // The calling thread's size: the work ran there before it had a thread of its own.
        .stack_size(8 << 20)
        .spawn(move || {
            let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| work(worker_stop)));
            // The caller may have gone (Ctrl-C): then nobody wants the result.
            let _ = tx.send(r);
        })
        .map_err(|e| {
            pyo3::exceptions::PyRuntimeError::new_err(format!("cannot start a thread: {e}"))
        })?;
    let mut interrupt: Option<(PyErr, Instant)> = None;
    loop {
        match py.allow_threads(|| {
            rx.lock()
                .expect("only this thread locks it")
                .recv_timeout(POLL)
        }) {
            Ok(Ok(r)) => {
                return match interrupt {
                    Some((e, _)) => Err(e),
                    None => r.map_err(err),
                }
            }
            Ok(Err(panic)) => {
                let msg = panic
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| panic.downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "unknown panic".into());
                return Err(pyo3::panic::PanicException::new_err(msg));
            }
            Err(mpsc::RecvTimeoutError::Disconnected) => {
                return Err(pyo3::exceptions::PyRuntimeError::new_err(
                    "the computation's thread ended without a result",
                ))
            }
            Err(mpsc::RecvTimeoutError::Timeout) => {}
        }
        match (py.check_signals(), interrupt.as_ref()) {
            (Err(e), None) => {
                stop.set();
                interrupt = Some((e, Instant::now()));
            }
            // A second Ctrl-C: at once.
            (Err(e), Some(_)) => return Err(e),
            (Ok(()), Some((_, at))) if at.elapsed() >= grace => {
                return Err(interrupt.take().expect("checked").0);
            }
            _ => {}
        }
    }
}

/// One progress line on `sys.stderr`, redrawn in place ("\r…") at most once per `every`, and
/// cleared by [`Progress::finish`] if it was ever drawn. Drawn from the work's thread, which
/// takes the GIL only to write.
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
    pub fn show(&mut self, line: impl FnOnce() -> String) {
        if !self.on || self.last.elapsed() < self.every {
            return;
        }
        self.last = Instant::now();
        self.drawn = true;
        let s = format!("\r{}", line());
        Python::with_gil(|py| write_stderr(py, &s, true));
    }

    /// Clear the line if it was drawn.
    pub fn finish(self) {
        if self.drawn {
            Python::with_gil(|py| write_stderr(py, "\r\x1b[K", false));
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
