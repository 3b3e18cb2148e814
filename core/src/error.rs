//! Error values of the core crate. Every failure is a value naming what was wrong and where.

use thiserror::Error;

/// Why a thin-plate-spline fit (or a set of function parameters) was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FitError {
    /// More constraints than one fit accepts ([`crate::limits::max_constraints`]).
    #[error("{count} constraint points are above the limit of {limit} for one fit")]
    TooManyPoints {
        /// Number of constraints given.
        count: usize,
        /// The limit.
        limit: usize,
    },
    /// A fit whose dense system would not fit the memory a run may use
    /// ([`crate::limits::max_memory`]); the message names the estimate.
    #[error("{message}")]
    TooLargeForMemory {
        /// Number of constraints given.
        count: usize,
        /// The estimate and the budget, in words.
        message: String,
    },
    /// Fewer than three constraints: the affine part alone needs three.
    #[error("need at least 3 constraint points, got {count}")]
    TooFewPoints {
        /// Number of constraints given.
        count: usize,
    },
    /// All constraint points lie on one line, so the affine part is undetermined.
    #[error("all {count} constraint points are collinear: at least 3 must not lie on one line")]
    Collinear {
        /// Number of constraints given.
        count: usize,
    },
    /// A coordinate, value or weight is NaN or infinite.
    #[error("constraint {index} has a non-finite coordinate or value")]
    NonFinite {
        /// Index of the offending constraint (or centre).
        index: usize,
    },
    /// The affine part of a parameter set is not finite.
    #[error("the affine part [a0, a1, a2] is not finite")]
    NonFiniteAffine,
    /// Centre and weight arrays differ in length.
    #[error("centre x ({x}), centre y ({y}) and weight ({weights}) arrays differ in length")]
    LengthMismatch {
        /// Length of the x array.
        x: usize,
        /// Length of the y array.
        y: usize,
        /// Length of the weight array.
        weights: usize,
    },
    /// Two constraint points coincide (within the duplicate tolerance).
    #[error("constraints {first} and {second} are at the same point ({distance:.3e} m apart)")]
    Duplicate {
        /// Lower index of the pair.
        first: usize,
        /// Higher index of the pair.
        second: usize,
        /// Their distance (m).
        distance: f64,
    },
    /// Every value is zero: the interpolant is f ≡ 0 and has no zero *contour*.
    #[error(
        "all {count} constraints have value 0: add at least one inside (negative) or outside \
         (positive) constraint"
    )]
    NoOffCurveConstraint {
        /// Number of constraints given.
        count: usize,
    },
    /// The linear system is singular.
    #[error("the interpolation system of {count} constraints is singular")]
    Singular {
        /// Number of constraints given.
        count: usize,
    },
    /// The linear system is too ill-conditioned for the weights to mean anything.
    #[error(
        "the interpolation system is ill-conditioned (condition {condition:.3e} > {limit:.0e})"
    )]
    IllConditioned {
        /// Estimated 2-norm condition number.
        condition: f64,
        /// The limit that was exceeded.
        limit: f64,
    },
}

/// Why a shape file or shape specification was refused.
#[derive(Debug, Error)]
pub enum ShapeError {
    /// No shipped shape has that name.
    #[error("unknown shape '{name}' (shipped shapes: {known})")]
    UnknownShape {
        /// The name asked for.
        name: String,
        /// Comma-separated list of shipped names.
        known: String,
    },
    /// The file could not be read.
    #[error("{path}: {source}")]
    Io {
        /// File path.
        path: String,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The TOML did not parse or did not match the schema; the message carries line and column.
    #[error("{origin}: {message}")]
    Parse {
        /// File path, or `shape '<name>'` for embedded shapes.
        origin: String,
        /// The parser's message, with line and column.
        message: String,
    },
    /// The specification parsed but is not usable.
    #[error("{origin}: {message}")]
    Invalid {
        /// File path or shape name.
        origin: String,
        /// What is wrong, naming the outline or constraint.
        message: String,
    },
    /// The constraints sampled from the shape could not be fitted.
    #[error("{origin}: {source}")]
    Fit {
        /// File path or shape name.
        origin: String,
        /// The fit error.
        #[source]
        source: FitError,
    },
}

/// Errors of the component contract (value references, parameters, snapshots).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ComponentError {
    /// No variable has this value reference.
    #[error("unknown value reference {0}")]
    UnknownValueReference(u32),
    /// The variable exists but has another type.
    #[error("variable '{name}' is of type {actual}, not {requested}")]
    WrongType {
        /// Variable name.
        name: String,
        /// Its type.
        actual: &'static str,
        /// The type of the access.
        requested: &'static str,
    },
    /// A get/set passed the wrong number of values for an array variable.
    #[error("variable '{name}' has {expected} elements, {got} given")]
    WrongLength {
        /// Variable name.
        name: String,
        /// Element count of the variable.
        expected: usize,
        /// Values passed.
        got: usize,
    },
    /// The variable cannot be set (an output, or a fixed parameter after initialisation).
    #[error("variable '{name}' ({causality}) cannot be set")]
    NotSettable {
        /// Variable name.
        name: String,
        /// Its causality.
        causality: &'static str,
    },
    /// An input or parameter value is out of range.
    #[error("invalid value for '{name}': {message}")]
    InvalidValue {
        /// Variable name (with element index for arrays).
        name: String,
        /// Why.
        message: String,
    },
    /// A parameter set failed validation.
    #[error("invalid parameter '{field}': {message}")]
    InvalidParameter {
        /// The parameter.
        field: &'static str,
        /// Why.
        message: String,
    },
    /// Step size or time not usable.
    #[error("invalid step: {0}")]
    InvalidStep(String),
    /// The plant refused a step (for example a robot's body became non-finite).
    #[error("plant: {0}")]
    Plant(String),
    /// A snapshot did not match this component.
    #[error("snapshot does not fit this component: {0}")]
    BadSnapshot(String),
}
