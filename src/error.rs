//! The crate's one error type. Every variant carries the numbers a user needs to act on it, and
//! [`Error::exit_code`] maps it onto the CLI's contract: 2 for bad input, 1 for a numerical failure.

use thiserror::Error;

/// Everything that can go wrong in fvk-sce.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum Error {
    /// A user-supplied value is outside its valid range.
    #[error("invalid --{name} = {value}: {range}")]
    InvalidArgument {
        /// Name of the argument as the CLI spells it (without the leading dashes).
        name: &'static str,
        /// The offending value, as text.
        value: String,
        /// The valid range, stated for a person ("must satisfy 0 < x <= 1").
        range: String,
    },
    /// A coupling g outside the physical (A, B) branch, which exists only between its two folds.
    #[error(
        "invalid --g = {g}: beyond the {end} of the physical (A, B) branch at g = {g_end}; \
         valid range {g_min} <= g <= {g_max}"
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
    #[error("{method} did not converge: {reached}; {advice}")]
    NoConvergence {
        /// Which solver.
        method: &'static str,
        /// What was reached (residual, iterations, parameter values).
        reached: String,
        /// What to change.
        advice: String,
    },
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
    /// Process exit code for this error: 2 for bad input, 1 for numerical or I/O failure.
    pub fn exit_code(&self) -> i32 {
        match self {
            Error::InvalidArgument { .. } | Error::BeyondBranch { .. } => 2,
            _ => 1,
        }
    }

    /// Shorthand for [`Error::InvalidArgument`].
    pub fn invalid(name: &'static str, value: impl ToString, range: impl Into<String>) -> Self {
        Error::InvalidArgument {
            name,
            value: value.to_string(),
            range: range.into(),
        }
    }
}

/// `Result` with the crate's [`enum@Error`].
pub type Result<T> = std::result::Result<T, Error>;
