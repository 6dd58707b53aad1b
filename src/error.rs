//! The crate's one error type. Every variant carries numbers, not advice: the library is also
//! what a Python user will call, where there are no command-line flags. Parameters are named by
//! [`Param`] (its [`Param::name`] is the neutral spelling, `burn_in`, `q_min`), valid ranges by
//! [`Range`], and how a solver stopped by [`Reached`] (diffsol's `TooManyErrorTestFailures
//! { time, num_failures }` is the model). The binary words these for its flags and adds advice.
//! [`Error::exit_code`] maps an error onto the CLI's contract: 2 for bad input, 1 for a numerical
//! or I/O failure.

mod number;
mod reached;
mod step_limit;
mod valid;

pub use number::{shorten, Short};
pub use reached::Reached;
pub use step_limit::StepLimit;
use thiserror::Error;
pub use valid::{Param, Range};

/// Everything that can go wrong in fvk-sce.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum Error {
    /// A user-supplied value is outside its valid range.
    #[error("invalid {param} = {value}: {}", valid.describe(param.name(), &|p| p.name().to_string()))]
    Invalid {
        /// Which parameter.
        param: Param,
        /// The offending value, as text.
        value: String,
        /// What would have been valid.
        valid: Range,
    },
    /// A coupling g outside the physical (A, B) branch, which exists only between its two folds.
    #[error(
        "invalid g = {}: beyond the {end} of the physical (A, B) branch at g = {}; \
         valid range {} <= g <= {}",
        Short(*g), Short(*g_end), Short(*g_min), Short(*g_max)
    )]
    BeyondBranch {
        /// The requested coupling.
        g: f64,
        /// Lower end of the branch (fold at negative g).
        g_min: f64,
        /// Upper end of the branch (fold at positive g, the paper's "roughly 0.912").
        g_max: f64,
        /// Which end was crossed.
        end: &'static str,
        /// The g of the end that was crossed.
        g_end: f64,
    },
    /// An iterative method stopped without meeting its tolerance.
    #[error("{method} did not converge: {reached}")]
    NotConverged {
        /// Which solver.
        method: &'static str,
        /// How far it got.
        reached: Reached,
    },
    /// Some scenes of a report failed; the others were written.
    #[error("{failed} of {total} scenes failed (first: {first}: {why})")]
    ScenesFailed {
        /// Scenes that failed.
        failed: usize,
        /// Scenes run.
        total: usize,
        /// The first that failed.
        first: String,
        /// Why it failed.
        why: String,
    },
    /// The caller asked a long run to stop (a Python KeyboardInterrupt between chunks); what
    /// was finished is in the cache or the checkpoint.
    #[error("interrupted; finished work is kept")]
    Interrupted,
    /// Writing a file failed.
    #[error("cannot write {path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The underlying error.
        #[source]
        source: std::io::Error,
    },
    /// Rendering a figure failed.
    #[error("cannot render {path}: {message}")]
    Plot {
        /// The output file.
        path: String,
        /// What the backend said.
        message: String,
    },
}

impl Error {
    /// Process exit code for this error: 2 for bad input, 130 when interrupted, 1 for numerical
    /// or I/O failure.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::Invalid { .. } | Error::BeyondBranch { .. } => 2,
            // 128 + SIGINT, the shell's convention for a run stopped by Ctrl-C.
            Error::Interrupted => 130,
            _ => 1,
        }
    }

    /// [`Error::Invalid`] from its three parts; a float value is kept in its [`Short`] form
    /// (1e300, not 301 digits).
    pub fn bad(param: Param, value: impl ToString, valid: Range) -> Self {
        Error::Invalid {
            param,
            value: shorten(value.to_string()),
            valid,
        }
    }

    /// [`Error::NotConverged`] from its two parts.
    pub fn not_converged(method: &'static str, reached: Reached) -> Self {
        Error::NotConverged { method, reached }
    }
}

/// `Result` with the crate's [`enum@Error`].
pub type Result<T> = std::result::Result<T, Error>;
