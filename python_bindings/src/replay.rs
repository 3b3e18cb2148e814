//! `isoswarm.replay`: the core's trace replay (`isoswarm_trace::replay`), run with the GIL
//! released, returning a `ReplayReport`.

use std::path::PathBuf;

use isoswarm_trace::replay::{ReplayError, ReplayOptions, ReplayReport};
use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::errors::{catch, internal};

create_exception!(
    isoswarm,
    TraceError,
    crate::errors::Error,
    "A trace could not be read or replayed (not MCAP, truncated before any step, missing controller channels, unknown schema, incompatible version); the message names the file and the channel or byte offset."
);

/// The result of a replay (a mismatch is a result, not an exception).
#[pyclass(name = "ReplayReport", module = "isoswarm", frozen)]
pub struct PyReplayReport {
    inner: ReplayReport,
}

/// A serde value as the Python object `json.loads` makes of it.
fn to_python<T: serde::Serialize>(py: Python<'_>, v: &T) -> PyResult<Py<PyAny>> {
    let text = serde_json::to_string(v).map_err(|e| internal(e.to_string()))?;
    Ok(py.import("json")?.call_method1("loads", (text,))?.unbind())
}

#[pymethods]
impl PyReplayReport {
    /// Whether every output matched within the tolerance (and at least one step was compared).
    #[getter]
    fn passed(&self) -> bool {
        self.inner.passed()
    }

    /// Controller steps compared.
    #[getter]
    fn steps_compared(&self) -> u64 {
        self.inner.steps_compared
    }

    /// Output values compared.
    #[getter]
    fn values_compared(&self) -> u64 {
        self.inner.values_compared
    }

    /// Values outside the tolerance.
    #[getter]
    fn mismatches(&self) -> u64 {
        self.inner.mismatches
    }

    /// The tolerance used (0: bit-exact).
    #[getter]
    fn tolerance(&self) -> f64 {
        self.inner.tolerance
    }

    /// The control period used (s).
    #[getter]
    fn dt(&self) -> f64 {
        self.inner.dt
    }

    /// Robot slots.
    #[getter]
    fn robots(&self) -> usize {
        self.inner.robots
    }

    /// Scenario name stored in the trace.
    #[getter]
    fn scenario(&self) -> &str {
        &self.inner.scenario
    }

    /// The trace's path.
    #[getter]
    fn trace(&self) -> &str {
        &self.inner.trace
    }

    /// The first mismatch as a dict (step, t, robot, variable, recorded, replayed), or None.
    #[getter]
    fn first_divergence(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        to_python(py, &self.inner.first_divergence)
    }

    /// Where a truncated trace ended (dict with offset, after_t), or None.
    #[getter]
    fn truncated(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        to_python(py, &self.inner.truncated)
    }

    /// The whole report as a dict (the JSON of `isoswarm replay --report`).
    fn to_dict(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        to_python(py, &self.inner)
    }

    /// The one-screen summary `isoswarm replay` prints.
    fn summary(&self) -> String {
        self.inner.summary()
    }

    fn __bool__(&self) -> bool {
        self.inner.passed()
    }

    fn __repr__(&self) -> String {
        format!(
            "ReplayReport(trace={:?}, steps_compared={}, mismatches={}, passed={})",
            self.inner.trace,
            self.inner.steps_compared,
            self.inner.mismatches,
            if self.inner.passed() { "True" } else { "False" }
        )
    }
}

/// Replays a trace against a fresh controller and compares its outputs with the recorded
/// ones: bit for bit at `tolerance=0`, else within `tolerance`.
#[pyfunction]
#[pyo3(signature = (path, *, tolerance = 0.0, max_listed = 20, dt = None))]
pub fn replay(
    py: Python<'_>,
    path: PathBuf,
    tolerance: f64,
    max_listed: usize,
    dt: Option<f64>,
) -> PyResult<PyReplayReport> {
    let options = ReplayOptions {
        tolerance,
        max_listed,
        dt,
    };
    let result = py
        .detach(|| catch(|| isoswarm_trace::replay::replay(&path, &options)))
        .map_err(internal)?;
    match result {
        Ok(inner) => Ok(PyReplayReport { inner }),
        Err(e @ ReplayError::Options(_)) => Err(PyValueError::new_err(e.to_string())),
        Err(e) => Err(TraceError::new_err(e.to_string())),
    }
}

/// Registers `replay`, `ReplayReport` and `TraceError` on the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("TraceError", m.py().get_type::<TraceError>())?;
    m.add_class::<PyReplayReport>()?;
    m.add_function(wrap_pyfunction!(replay, m)?)?;
    Ok(())
}
