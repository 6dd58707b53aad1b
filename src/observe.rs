//! Progress of the solvers, reported through one trait (argmin's `Observe`): every method has a
//! no-op default, so an observer implements only what it shows. Solvers never print; the binary
//! draws progress bars from these calls. `Sync`, because the simulator's runs advance in
//! parallel and share one observer.

/// Progress reports; all methods default to nothing.
pub trait Observe: Sync {
    /// The lattice iteration finished sweep `sweep` (1-based) with residual
    /// max_n |T(Γ)_n/Γ_n − 1| = `residual`.
    fn sweep(&self, _sweep: usize, _residual: f64) {}

    /// A shooting solver (`method`) evaluated its shooting function for the `evaluation`-th
    /// time (1-based) at `parameter`, giving `value` (its root is the solution).
    fn shot(&self, _method: &'static str, _evaluation: usize, _parameter: f64, _value: f64) {}

    /// The simulator did `steps` more steps (summed over runs).
    fn advance(&self, _steps: u64) {}

    /// Something the user should know that does not stop the computation (a cache file that
    /// is corrupt and will be recomputed), in one line without flags.
    fn warning(&self, _message: &str) {}

    /// Whether the caller asks the computation to stop (Ctrl-C). Long loops poll it between
    /// their units of work (a lattice sweep, a cell's set-up, a simulator chunk, every 1000
    /// steps inside one) and then return [`crate::Error::Interrupted`], finished work kept in
    /// the checkpoint or cache. Polled from the calling thread and from the simulator's worker
    /// threads alike, so it must be cheap.
    fn interrupted(&self) -> bool {
        false
    }
}

/// An observer that ignores everything.
#[derive(Debug, Clone, Copy, Default)]
pub struct Quiet;

impl Observe for Quiet {}
