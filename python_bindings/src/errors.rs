//! The exception hierarchy and the one guard every call goes through.
//!
//! Every Rust error becomes an exception rooted at `isoswarm.Error`, carrying exactly the text
//! of the Rust error's `Display`. A panic never reaches Python: [`guard`] catches it and raises
//! `isoswarm.InternalError` instead.

use std::panic::{AssertUnwindSafe, catch_unwind};

use isoswarm_core::scenario::ScenarioError as CoreScenarioError;
use isoswarm_core::{
    ComponentError as CoreComponentError, FitError as CoreFitError, ShapeError as CoreShapeError,
};
use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

create_exception!(
    isoswarm,
    Error,
    PyException,
    "Base class of every error raised by isoswarm."
);
create_exception!(
    isoswarm,
    FitError,
    Error,
    "A thin-plate-spline fit was refused (too few, collinear, duplicate or non-finite points, an ill-conditioned system)."
);
create_exception!(
    isoswarm,
    ShapeError,
    Error,
    "A shape name, file or specification was refused; the message names the file, line and column."
);
create_exception!(
    isoswarm,
    ComponentError,
    Error,
    "A component call was refused: unknown variable, wrong type or length, value out of range, bad step or snapshot."
);
create_exception!(
    isoswarm,
    ScenarioError,
    Error,
    "A scenario was refused; the message names the file, line and column when known."
);
create_exception!(
    isoswarm,
    RecordError,
    Error,
    "Writing an MCAP recording failed."
);
create_exception!(
    isoswarm,
    InternalError,
    Error,
    "A bug in isoswarm: a Rust panic caught at the Python boundary (please report it)."
);

/// Converts a core error into the matching Python exception, with the same text.
pub trait IntoPyErr {
    /// The exception.
    fn into_py_err(self) -> PyErr;
}

impl IntoPyErr for CoreFitError {
    fn into_py_err(self) -> PyErr {
        FitError::new_err(self.to_string())
    }
}

impl IntoPyErr for CoreShapeError {
    fn into_py_err(self) -> PyErr {
        match &self {
            CoreShapeError::Fit { .. } => FitError::new_err(self.to_string()),
            _ => ShapeError::new_err(self.to_string()),
        }
    }
}

impl IntoPyErr for CoreComponentError {
    fn into_py_err(self) -> PyErr {
        ComponentError::new_err(self.to_string())
    }
}

impl IntoPyErr for isoswarm_trace::record::RecordError {
    fn into_py_err(self) -> PyErr {
        RecordError::new_err(self.to_string())
    }
}

impl IntoPyErr for isoswarm_run::RunError {
    fn into_py_err(self) -> PyErr {
        use isoswarm_run::RunError as E;
        match self {
            E::Scenario(e) => e.into_py_err(),
            E::Component(e) => e.into_py_err(),
            E::Record(e) => e.into_py_err(),
            e @ E::Io { .. } => pyo3::exceptions::PyOSError::new_err(e.to_string()),
        }
    }
}

impl IntoPyErr for isoswarm_trace::live::LiveError {
    fn into_py_err(self) -> PyErr {
        use isoswarm_trace::live::LiveError as E;
        match self {
            e @ E::Start { .. } => pyo3::exceptions::PyOSError::new_err(e.to_string()),
            e => pyo3::exceptions::PyValueError::new_err(e.to_string()),
        }
    }
}

impl IntoPyErr for isoswarm_figures::FigureError {
    fn into_py_err(self) -> PyErr {
        use isoswarm_figures::FigureError as E;
        match self {
            e @ E::Io { .. } => pyo3::exceptions::PyOSError::new_err(e.to_string()),
            e @ E::Invalid(_) => pyo3::exceptions::PyValueError::new_err(e.to_string()),
            e => InternalError::new_err(e.to_string()),
        }
    }
}

impl IntoPyErr for CoreScenarioError {
    fn into_py_err(self) -> PyErr {
        ScenarioError::new_err(self.to_string())
    }
}

/// `result.map_err(IntoPyErr::into_py_err)`, shorter.
pub trait PyResultExt<T> {
    /// Maps the error.
    fn py(self) -> PyResult<T>;
}

impl<T, E: IntoPyErr> PyResultExt<T> for Result<T, E> {
    fn py(self) -> PyResult<T> {
        self.map_err(IntoPyErr::into_py_err)
    }
}

/// Runs `f`, turning a panic into an [`InternalError`] that carries the panic message.
pub fn guard<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(payload) => Err(InternalError::new_err(panic_message(payload.as_ref()))),
    }
}

/// Like [`guard`] for code that runs with the GIL released and so cannot build a `PyErr`: the
/// panic message comes back as an `Err(String)`.
pub fn catch<T>(f: impl FnOnce() -> T) -> Result<T, String> {
    catch_unwind(AssertUnwindSafe(f)).map_err(|p| panic_message(p.as_ref()))
}

/// The exception for a message returned by [`catch`].
pub fn internal(message: String) -> PyErr {
    InternalError::new_err(message)
}

fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    let what = if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    };
    format!("internal error (a bug in isoswarm, please report it): {what}")
}

/// Registers the exceptions on the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("Error", py.get_type::<Error>())?;
    m.add("FitError", py.get_type::<FitError>())?;
    m.add("ShapeError", py.get_type::<ShapeError>())?;
    m.add("ComponentError", py.get_type::<ComponentError>())?;
    m.add("ScenarioError", py.get_type::<ScenarioError>())?;
    m.add("RecordError", py.get_type::<RecordError>())?;
    m.add("InternalError", py.get_type::<InternalError>())?;
    Ok(())
}

/// Warns that `message` names a deprecated spelling (a `DeprecationWarning` pointing at the
/// caller's line).
pub fn deprecated(py: Python<'_>, message: &str) -> PyResult<()> {
    let text = std::ffi::CString::new(message.replace('\0', " "))
        .map_err(|e| internal(format!("warning text: {e}")))?;
    PyErr::warn(
        py,
        &py.get_type::<pyo3::exceptions::PyDeprecationWarning>(),
        &text,
        1,
    )
}
