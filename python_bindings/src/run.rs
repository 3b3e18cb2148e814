//! `run_scenario`: a scenario run into a folder exactly as `isoswarm run` does it, and the
//! table it prints.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use isoswarm_core::scenario::Scenario;
use isoswarm_run::RunSummary;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{IntoPyErr, PyResultExt, catch, internal};
use crate::sim::apply_overrides;

/// How often a native loop running without the GIL looks for Ctrl-C.
const SIGNAL_PERIOD: Duration = Duration::from_millis(50);

/// Ctrl-C for native loops that run with the GIL released: every [`SIGNAL_PERIOD`] it takes
/// the GIL to run Python's signal handlers; an exception they raise stops the loop and is
/// raised once the loop has stopped cleanly.
pub struct SignalCheck {
    next: Instant,
    raised: Option<PyErr>,
}

impl SignalCheck {
    /// A check that looks first after one period.
    pub fn new() -> Self {
        Self {
            next: Instant::now() + SIGNAL_PERIOD,
            raised: None,
        }
    }

    /// False once a signal handler has raised.
    pub fn keep_going(&mut self) -> bool {
        if self.raised.is_some() {
            return false;
        }
        let now = Instant::now();
        if now < self.next {
            return true;
        }
        self.next = now + SIGNAL_PERIOD;
        if let Err(e) = Python::attach(|py| py.check_signals()) {
            self.raised = Some(e);
            return false;
        }
        true
    }

    /// Raises what a signal handler raised, if anything.
    pub fn raise(self) -> PyResult<()> {
        self.raised.map_or(Ok(()), Err)
    }
}

fn to_dict<'py>(py: Python<'py>, s: &RunSummary) -> PyResult<Bound<'py, PyAny>> {
    py.import("json")?.call_method1("loads", (s.to_json(),))
}

/// `run_scenario(scenario="grasp", *, out=None, seed=None, robots=None, duration=None,
/// frame="swarm", width=1200)`: runs a shipped scenario or a scenario file as `isoswarm run`
/// does, with the same overrides, into `out` (default `out/<name>/`): `trace.mcap` and
/// `summary.json`, byte for byte those of the command line apart from wall times, and the
/// same phase figures (`NN_<shape>.png` and `.svg`, from the same drawing code; `frame` and
/// `width` as `--frame` and `--width`). Returns a dict: `summary` (what `summary.json`
/// holds), `table` (the per-phase table), `report` (every line `isoswarm run` prints at the
/// end: the trace, the table, the wall times, the summary), `trace`, `summary_path` and
/// `figures` (the PNGs' paths). A set-up stage that lasts over a second is named
/// on standard error, as the command line does. The GIL is released; Ctrl-C stops the run at the
/// next step, finishes both files (`interrupted` is true in the summary) and raises
/// `KeyboardInterrupt` with that dict as its `run` attribute.
///
/// With `live` (an address `HOST:PORT`, or `True` for Foxglove's default `127.0.0.1:8765`)
/// the run is also served to Foxglove as it goes, as `isoswarm run --live` does: paced at
/// `speed` simulated seconds per wall second (`"max"`: as fast as it goes), steered from the
/// viewer, and, without a `duration`, on until Ctrl-C. A non-loopback address needs
/// `public=True`.
#[pyfunction]
#[pyo3(signature = (scenario = None, *, out = None, seed = None, robots = None, duration = None, frame = "swarm", width = isoswarm_figures::DEFAULT_WIDTH, live = None, speed = None, public = false))]
#[pyo3(
    text_signature = "(scenario=None, *, out=None, seed=None, robots=None, duration=None, frame='swarm', width=1200, live=None, speed=None, public=False)"
)]
#[allow(clippy::too_many_arguments)]
pub fn run_scenario<'py>(
    py: Python<'py>,
    scenario: Option<PathBuf>,
    out: Option<PathBuf>,
    seed: Option<u64>,
    robots: Option<usize>,
    duration: Option<f64>,
    frame: &str,
    width: u32,
    live: Option<&Bound<'py, PyAny>>,
    speed: Option<&Bound<'py, PyAny>>,
    public: bool,
) -> PyResult<Bound<'py, PyDict>> {
    let framing = isoswarm_figures::Framing::parse(frame).py()?;
    isoswarm_figures::check_width(width).py()?;
    let live_addr = live_address(live)?;
    let speed = speed_arg(speed)?;
    if live_addr.is_none() && speed.is_some() {
        return Err(PyValueError::new_err("speed needs live"));
    }
    let name = scenario
        .map(|p| p.to_string_lossy().into_owned())
        .unwrap_or_else(|| "grasp".to_string());
    let mut s = py
        .detach(|| catch(|| Scenario::load(&name)))
        .map_err(internal)?
        .py()?;
    if let Some(k) = apply_overrides(&mut s, seed, robots, duration)? {
        // As the command line says it, before the run.
        println!("{}", isoswarm_run::density_note(s.robot_count(), k));
    }
    let out = out.unwrap_or_else(|| isoswarm_run::default_out_dir(&s.name));
    let server = match &live_addr {
        Some(addr) => {
            let end = duration.map(|_| s.duration_s());
            let (server, line) =
                isoswarm_run::live::serve(&s, Some(addr), public, speed.unwrap_or(Some(1.0)), end)
                    .py()?;
            println!("{line}");
            Some(server)
        }
        None => None,
    };
    let until_stopped = server.is_some() && duration.is_none();
    let mut signals = SignalCheck::new();
    let stop = AtomicBool::new(false);
    let done = py
        .detach(|| {
            catch(|| {
                // As on the command line: a set-up stage that lasts over a second is named.
                let _watch =
                    isoswarm_core::stage::watch(std::time::Duration::from_secs(1), |stage| {
                        eprintln!("set-up: {stage}…")
                    });
                let live = server.as_ref().map(|server| isoswarm_run::live::Live {
                    server,
                    until_stopped,
                });
                // The command line's own call: trace, pictures, then the summary.
                isoswarm_figures::run_with_pictures(
                    &s,
                    &out,
                    &stop,
                    |_| {
                        if !signals.keep_going() {
                            stop.store(true, Ordering::Relaxed);
                        }
                    },
                    live,
                    width,
                    framing,
                )
            })
        })
        .map_err(internal)?
        .map_err(|e| match e {
            isoswarm_figures::FolderError::Run(e) => e.into_py_err(),
            isoswarm_figures::FolderError::Figure(e) => e.into_py_err(),
        })?;
    let mut done = done;
    if done.run.summary.interrupted && signals.raised.is_some() {
        // Known here only: the summary says what stopped the run.
        done.run.summary.stopped_by = Some("a Python signal handler raised".to_string());
        done.run.summary.write(&out).py()?;
    }
    let d = PyDict::new(py);
    let run = &done.run;
    d.set_item("summary", to_dict(py, &run.summary)?)?;
    d.set_item("table", run.summary.table())?;
    d.set_item("report", done.report())?;
    d.set_item("trace", run.trace_path.display().to_string())?;
    d.set_item("summary_path", done.summary_path.display().to_string())?;
    let figures: Vec<String> = done
        .figures
        .iter()
        .map(|p| p.display().to_string())
        .collect();
    d.set_item("figures", figures)?;
    if let Some(e) = signals.raised {
        // What the stopped run wrote travels with the exception.
        e.value(py).setattr("run", &d)?;
        return Err(e);
    }
    Ok(d)
}

/// `live=`: `None`/`False` (no server), `True` (the default address) or `"HOST:PORT"`.
pub fn live_address(live: Option<&Bound<'_, PyAny>>) -> PyResult<Option<String>> {
    let Some(v) = live else { return Ok(None) };
    if v.is_none() {
        return Ok(None);
    }
    if let Ok(b) = v.cast::<pyo3::types::PyBool>() {
        return Ok(b
            .is_true()
            .then(|| isoswarm_trace::live::DEFAULT_ADDR.to_string()));
    }
    v.extract::<String>().map(Some).map_err(|_| {
        pyo3::exceptions::PyTypeError::new_err(format!(
            "live must be True or an address \"HOST:PORT\", got {}",
            v.get_type()
                .name()
                .map(|n| n.to_string())
                .unwrap_or_default()
        ))
    })
}

/// `speed=`: a positive number, or `"max"`; `None` when not given.
pub fn speed_arg(speed: Option<&Bound<'_, PyAny>>) -> PyResult<Option<Option<f64>>> {
    let Some(v) = speed else { return Ok(None) };
    if v.is_none() {
        return Ok(None);
    }
    let text = match v.extract::<f64>() {
        Ok(x) if !v.is_instance_of::<pyo3::types::PyBool>() => x.to_string(),
        _ => v
            .extract::<String>()
            .map_err(|_| PyValueError::new_err("speed must be a positive number or \"max\""))?,
    };
    isoswarm_trace::live::parse_speed(&text)
        .map(Some)
        .map_err(|e| PyValueError::new_err(e.to_string()))
}

/// `summary_table(summary)`: the table `isoswarm run` prints for a summary (a dict as
/// `run_scenario` returns it, or the text of a `summary.json`).
#[pyfunction]
pub fn summary_table(py: Python<'_>, summary: &Bound<'_, PyAny>) -> PyResult<String> {
    let text: String = match summary.extract::<String>() {
        Ok(t) => t,
        Err(_) => py
            .import("json")?
            .call_method1("dumps", (summary,))?
            .extract()?,
    };
    let s = RunSummary::from_json(&text)
        .map_err(|e| PyValueError::new_err(format!("not a run summary: {e}")))?;
    Ok(s.table())
}

/// `figure_style()`: the project's plot style as matplotlib `rcParams` (a dict for
/// `matplotlib.rcParams.update`): the font, sizes and colours the Rust pictures use.
#[pyfunction]
pub fn figure_style(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    py.import("json")?
        .call_method1("loads", (isoswarm_figures::style::matplotlib_rc(),))
}

/// Adds the functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(figure_style, m)?)?;
    m.add_function(wrap_pyfunction!(summary_table, m)?)?;
    Ok(())
}
