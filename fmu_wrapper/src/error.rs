//! Error values of the FMU layer.

use isoswarm_core::{ComponentError, ShapeError};
use thiserror::Error;

/// Why an FMI call, an instantiation or a packaging step failed.
#[derive(Debug, Error)]
pub enum FmuError {
    /// The component refused the call (unknown value reference, NaN input, bad step …).
    #[error(transparent)]
    Component(#[from] ComponentError),
    /// A shape of the library could not be loaded.
    #[error(transparent)]
    Shape(#[from] ShapeError),
    /// The swarm's scenario could not be read.
    #[error(transparent)]
    Scenario(#[from] isoswarm_core::scenario::ScenarioError),
    /// A function was called in a state of the FMI state machine that does not allow it.
    #[error("{function} is not allowed in state {state} (allowed in: {allowed})")]
    WrongState {
        /// The FMI function.
        function: &'static str,
        /// The instance's state.
        state: &'static str,
        /// The states that allow it.
        allowed: String,
    },
    /// A pointer argument was null or a size argument inconsistent.
    #[error("{function}: {message}")]
    BadArgument {
        /// The FMI function.
        function: &'static str,
        /// What was wrong.
        message: String,
    },
    /// The function exists for the standard's sake but this FMU does not support it.
    #[error("{0} is not supported by this FMU")]
    Unsupported(&'static str),
    /// The FMU's resources or configuration are missing or malformed.
    #[error("configuration: {0}")]
    Config(String),
    /// Packaging an FMU failed.
    #[error("packaging: {0}")]
    Package(String),
    /// File system error while packaging.
    #[error("{path}: {source}")]
    Io {
        /// The path.
        path: String,
        /// The error.
        #[source]
        source: std::io::Error,
    },
}
