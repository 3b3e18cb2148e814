//! # isoswarm-py
//!
//! The Python face of isoswarm: the `isoswarm._isoswarm` extension module that the `isoswarm`
//! Python package re-exports. Every class is a thin wrapper that translates Python objects and
//! NumPy arrays into the same component calls the FMU and the command line make:
//!
//! - `Shape`, `ImplicitFunction`, `Similarity`: load, fit, evaluate and transform functions;
//! - `SwarmController` (and the ER1 world, once merged): the component contract, variable
//!   table, get/set, `do_step`, `reset`, `snapshot`/`restore`;
//! - `Simulation`: a scenario coupled by the native run loop;
//! - `replay`: a recorded trace replayed against a fresh controller (`ReplayReport`);
//! - `run_row`: one row of a sweep (a scenario with values by dotted key and a seed), the
//!   native half of `isoswarm.Sweep`.
//!
//! Errors map to a hierarchy rooted at `isoswarm.Error` with the Rust message; no panic reaches
//! Python; the GIL is released while stepping and evaluating.
#![warn(missing_docs)]

mod component;
mod controller;
mod convert;
mod errors;
mod recorder;
mod replay;
mod run;
mod serial;
mod shape;
mod sim;
mod sweep;
mod world;

use pyo3::prelude::*;

/// Raises `isoswarm.InternalError` from a deliberate panic: lets the tests check that no panic
/// reaches Python.
#[pyfunction]
fn _panic_for_test(py: Python<'_>, message: &str) -> PyResult<()> {
    let m = message.to_string();
    py.detach(|| errors::catch(|| -> () { panic!("{m}") }))
        .map_err(errors::internal)
}

/// The limits of `isoswarm_core::limits` that the Python side checks itself (sweep sizes,
/// input sizes), by name: one table for every face.
#[pyfunction]
fn limits() -> std::collections::BTreeMap<&'static str, f64> {
    use isoswarm_core::limits as l;
    [
        ("max_seeds", l::MAX_SEEDS as f64),
        ("max_sweep_values", l::MAX_SWEEP_VALUES as f64),
        ("max_sweep_runs", l::MAX_SWEEP_RUNS as f64),
        ("max_input_bytes", l::MAX_INPUT_BYTES as f64),
        ("max_steps", l::MAX_STEPS),
        ("max_rate_hz", l::MAX_RATE_HZ),
    ]
    .into_iter()
    .collect()
}

/// The extension module.
#[pymodule]
fn _isoswarm(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    m.add_class::<shape::PySimilarity>()?;
    m.add_class::<shape::PyFitReport>()?;
    m.add_class::<shape::PyImplicitFunction>()?;
    m.add_class::<shape::PyShape>()?;
    m.add_class::<component::PyVariable>()?;
    m.add_class::<controller::PySwarmController>()?;
    m.add_class::<sim::PySimulation>()?;
    m.add_class::<world::PyWorld>()?;
    m.add_class::<recorder::PyRecorder>()?;
    replay::register(m)?;
    run::register(m)?;
    sweep::register(m)?;
    m.add_function(wrap_pyfunction!(_panic_for_test, m)?)?;
    m.add_function(wrap_pyfunction!(limits, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
