//! The one error type of the crate: every fallible call returns it, and its message names what
//! was wrong (the field, the robot, the file).

use std::fmt;
use std::path::PathBuf;

/// Identifier of a robot in a [`crate::PhysicsWorld`]: its slot index in every per-robot buffer
/// and in the [`isoswarm_core::SensorFrame`] that [`crate::PhysicsWorld::sense`] fills.
///
/// Ids are handed out deterministically: the lowest free slot first, so the same sequence of
/// `add_robot` / `remove_robot` calls always gives the same ids.
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize,
)]
pub struct RobotId(pub u32);

impl RobotId {
    /// The slot index this id names.
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl fmt::Display for RobotId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "robot {}", self.0)
    }
}

/// What went wrong in a world call.
#[derive(Debug, thiserror::Error)]
pub enum WorldError {
    /// A parameter is out of its valid range or not finite.
    #[error("invalid parameter `{field}`: {reason}")]
    InvalidParam {
        /// Path of the offending field, e.g. `robot.track_width` or `obstacles[2].radius`.
        field: String,
        /// Why the value was rejected, with the value.
        reason: String,
    },
    /// A parameter file could not be read.
    #[error("cannot read `{path}`: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The underlying I/O error.
        #[source]
        source: std::io::Error,
    },
    /// A parameter file is not valid TOML for the expected struct.
    #[error("cannot parse {origin}: {message}")]
    Parse {
        /// Where the text came from (a path, or `embedded models/er1.toml`).
        origin: String,
        /// The parser's message, which names the field and line.
        message: String,
    },
    /// Bytes given to [`crate::PhysicsWorld::restore`] are not a snapshot this world can take.
    #[error("cannot restore the world: {0}")]
    BadSnapshot(String),
    /// The id does not name a robot currently in the world.
    #[error("no {0} in the world")]
    UnknownRobot(RobotId),
    /// A wheel command was NaN or infinite. The robot was told to stop instead.
    #[error(
        "non-finite wheel command for {robot}: left {left}, right {right}; the robot was stopped"
    )]
    NonFiniteCommand {
        /// The robot whose command was rejected.
        robot: RobotId,
        /// The rejected left rim speed (m/s).
        left: f64,
        /// The rejected right rim speed (m/s).
        right: f64,
    },
    /// A per-robot slice has the wrong length.
    #[error("`{what}` has {got} entries, the world has {expected} robot slots")]
    LengthMismatch {
        /// Which argument.
        what: &'static str,
        /// The number of robot slots.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// The physics state of some robots went non-finite during the last step. They were taken
    /// out of the simulation (disabled, marked inactive); the rest of the world stepped normally.
    #[error("quarantined after non-finite physics state: {robots:?}")]
    Quarantined {
        /// The robots quarantined during this step, in id order.
        robots: Vec<RobotId>,
    },
}

/// Shorthand for an invalid-parameter error.
pub(crate) fn invalid(field: impl Into<String>, reason: impl Into<String>) -> WorldError {
    WorldError::InvalidParam {
        field: field.into(),
        reason: reason.into(),
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn positive(field: &str, value: f64) -> Result<(), WorldError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(invalid(
            field,
            format!("must be finite and > 0, got {value}"),
        ))
    }
}

/// Checks that `value` is finite and not negative.
pub(crate) fn non_negative(field: &str, value: f64) -> Result<(), WorldError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(invalid(
            field,
            format!("must be finite and >= 0, got {value}"),
        ))
    }
}

/// Checks that `value` is finite.
pub(crate) fn finite(field: &str, value: f64) -> Result<(), WorldError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(invalid(field, format!("must be finite, got {value}")))
    }
}
