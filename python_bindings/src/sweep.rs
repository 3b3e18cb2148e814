//! One row of a sweep: a scenario with values set by dotted key
//! ([`Scenario::with_values`]) and a seed, run the one way every face runs it
//! ([`isoswarm_run::Coupled`], or [`isoswarm_run::run_in_folder`] for a trace), with the GIL
//! released; and the scenario helpers the sweep file's validation needs.

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use isoswarm_core::scenario::{Overrides, Scenario, locate_key};
use isoswarm_core::sim::{Plant, Runner};
use isoswarm_run::{Coupled, RunError, RunSummary, WallTime};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use crate::convert::{from_py, json_to_py};
use crate::errors::{PyResultExt, catch, internal};
use crate::run::SignalCheck;

fn parse(text: &str, origin: &str) -> PyResult<Scenario> {
    Scenario::from_toml_str(text, origin).py()
}

/// `scenario_source(scenario)`: the text and origin of a shipped scenario (by name) or a
/// scenario file, validated: what a sweep sends to its workers, so they need no file.
#[pyfunction]
pub fn scenario_source(py: Python<'_>, scenario: PathBuf) -> PyResult<(String, String)> {
    let name = scenario.to_string_lossy().into_owned();
    let s = py
        .detach(|| catch(|| Scenario::load(&name)))
        .map_err(internal)?
        .py()?;
    Ok((s.source_text, s.origin))
}

/// `scenario_keys(text, origin)`: every dotted key the scenario has a value for, defaults
/// included (`controller.k`, `odometry.encoder_noise_std`, `schedule.1.at`, …).
#[pyfunction]
pub fn scenario_keys(text: &str, origin: &str) -> PyResult<Vec<String>> {
    Ok(parse(text, origin)?.keys())
}

/// `scenario_key_error(text, origin, key)`: `None` when `key` names a setting (or a table of
/// settings) of the scenario, else why not (the unknown part and what its table has).
#[pyfunction]
pub fn scenario_key_error(text: &str, origin: &str, key: &str) -> PyResult<Option<String>> {
    Ok(parse(text, origin)?.check_key(key).err())
}

/// `toml_key_position(text, path)`: (line, column), 1-based, of the key at `path` (its parts,
/// an array's entries by index) in TOML `text`, however the text writes it (dotted key,
/// `[table]` header, inline table); `None` when the text does not set it or does not parse.
#[pyfunction]
pub fn toml_key_position(text: &str, path: Vec<String>) -> Option<(usize, usize)> {
    let parts: Vec<&str> = path.iter().map(String::as_str).collect();
    locate_key(text, &parts)
}

/// The values of a row as TOML values, refused with the key's name when one has no TOML form.
fn toml_values(values: &Bound<'_, PyAny>) -> PyResult<Vec<(String, toml::Value)>> {
    let mut out = Vec::new();
    for item in values.try_iter()? {
        let item = item?;
        let pair = item.cast::<PyTuple>().map_err(|_| {
            PyValueError::new_err("values must be (dotted key, value) pairs".to_string())
        })?;
        if pair.len() != 2 {
            return Err(PyValueError::new_err(
                "values must be (dotted key, value) pairs",
            ));
        }
        let key: String = pair.get_item(0)?.extract()?;
        let json: serde_json::Value = from_py(&pair.get_item(1)?, &key)?;
        let value = toml::Value::try_from(&json)
            .map_err(|e| PyValueError::new_err(format!("{key}: {json} has no TOML form ({e})")))?;
        out.push((key, value));
    }
    Ok(out)
}

/// The scenario of a row: `values` set on the scenario as written, then the seed.
fn row_scenario(
    text: &str,
    origin: &str,
    values: &[(String, toml::Value)],
    seed: Option<u64>,
) -> Result<Scenario, isoswarm_core::scenario::ScenarioError> {
    let base = Scenario::from_toml_str(text, origin)?;
    let pairs: Vec<(&str, toml::Value)> = values
        .iter()
        .map(|(k, v)| (k.as_str(), v.clone()))
        .collect();
    let mut s = base.with_values(&pairs)?;
    s.apply(&Overrides {
        seed,
        ..Overrides::default()
    })?;
    Ok(s)
}

/// The untraced run: the coupled runner to the scenario's end, or until `keep_going` says
/// stop; the summary has the fields of a traced run's.
fn run_untraced(
    s: &Scenario,
    mut keep_going: impl FnMut() -> bool,
) -> Result<RunSummary, RunError> {
    fn go<P: Plant>(
        mut r: Runner<P>,
        s: &Scenario,
        wall: Instant,
        keep_going: &mut dyn FnMut() -> bool,
    ) -> Result<RunSummary, RunError> {
        let started = Instant::now();
        let (phases, completed) = r.run_while(s.duration_s(), |_, _| keep_going())?;
        let loop_s = started.elapsed().as_secs_f64();
        let steps = *r.timings();
        let wall_s = wall.elapsed().as_secs_f64();
        Ok(RunSummary {
            scenario: s.name.clone(),
            robots: s.robot_count(),
            model: s.robots.model,
            seed: s.seed,
            sim_seconds: r.time(),
            interrupted: !completed,
            stopped_by: (!completed).then(|| "stop requested".to_string()),
            wall_seconds: wall_s,
            real_time_factor: r.time() / wall_s.max(1e-9),
            time: WallTime {
                setup_s: (started - wall).as_secs_f64(),
                steps,
                logging_s: (loop_s - steps.total_s()).max(0.0),
                pacing_s: 0.0,
                pictures_s: 0.0,
            },
            phases,
        })
    }
    let wall = Instant::now();
    match Coupled::new(s)?.0 {
        Coupled::PointMass(r) => go(*r, s, wall, &mut keep_going),
        Coupled::Er1(r) => go(*r, s, wall, &mut keep_going),
    }
}

/// A rayon pool of `n` threads, built once per thread that asks for it.
fn pool_of(n: usize) -> PyResult<Arc<rayon::ThreadPool>> {
    thread_local! {
        static POOL: std::cell::RefCell<Option<(usize, Arc<rayon::ThreadPool>)>> =
            const { std::cell::RefCell::new(None) };
    }
    POOL.with(|p| {
        let mut p = p.borrow_mut();
        if let Some((m, pool)) = p.as_ref()
            && *m == n
        {
            return Ok(pool.clone());
        }
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .map_err(|e| PyRuntimeError::new_err(format!("cannot start {n} threads: {e}")))?;
        let pool = Arc::new(pool);
        *p = Some((n, pool.clone()));
        Ok(pool)
    })
}

/// `run_row(text, origin, values=(), *, seed=None, trace=None, threads=None)`: runs the scenario of TOML
/// `text` (its errors name `origin`) with `values`, (dotted key, value) pairs set as if
/// written in the file ([`Scenario::with_values`]: a bad key or value raises
/// `ScenarioError` naming it), and `seed` for every random draw. With `trace`, a folder, the
/// run is recorded there as `isoswarm run` records it (`trace.mcap`, `summary.json`); without,
/// it runs unrecorded, with the same results. Returns the run summary as `summary.json` holds
/// it (`phases`: every phase's figures). The GIL is released; Ctrl-C stops the run and raises
/// `KeyboardInterrupt`. `threads` caps the threads the run's own parallel steps use (a
/// sweep's workers run one row per core with `threads=1`); the results do not depend on it.
#[pyfunction]
#[pyo3(signature = (text, origin, values = None, *, seed = None, trace = None, threads = None))]
pub fn run_row<'py>(
    py: Python<'py>,
    text: &str,
    origin: &str,
    values: Option<&Bound<'py, PyAny>>,
    seed: Option<u64>,
    trace: Option<PathBuf>,
    threads: Option<usize>,
) -> PyResult<Bound<'py, PyAny>> {
    if threads == Some(0) {
        return Err(PyValueError::new_err("threads must be at least 1"));
    }
    let values = match values {
        Some(v) if !v.is_none() => toml_values(v)?,
        _ => Vec::new(),
    };
    let pool = threads.map(pool_of).transpose()?;
    let mut signals = SignalCheck::new();
    let summary = py
        .detach(|| {
            catch(|| -> Result<RunSummary, RunError> {
                let s = row_scenario(text, origin, &values, seed)?;
                let mut run = || match &trace {
                    Some(out) => {
                        let stop = AtomicBool::new(false);
                        let run = isoswarm_run::run_in_folder(&s, out, &stop, |_| {
                            if !signals.keep_going() {
                                stop.store(true, Ordering::Relaxed);
                            }
                        })?;
                        run.summary.write(out)?;
                        Ok(run.summary)
                    }
                    None => run_untraced(&s, || signals.keep_going()),
                };
                match pool {
                    Some(pool) => pool.install(run),
                    None => run(),
                }
            })
        })
        .map_err(internal)?
        .py()?;
    signals.raise()?;
    let json = serde_json::to_value(&summary)
        .map_err(|e| internal(format!("cannot convert a run summary: {e}")))?;
    json_to_py(py, &json)
}

/// Adds the functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(scenario_source, m)?)?;
    m.add_function(wrap_pyfunction!(scenario_keys, m)?)?;
    m.add_function(wrap_pyfunction!(scenario_key_error, m)?)?;
    m.add_function(wrap_pyfunction!(toml_key_position, m)?)?;
    m.add_function(wrap_pyfunction!(run_row, m)?)?;
    Ok(())
}
