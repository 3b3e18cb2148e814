//! `Simulation`: a scenario's plant and controller coupled by the core's run loop
//! (`isoswarm_core::sim::Runner`), stepped with the GIL released.

use std::path::PathBuf;
use std::sync::Mutex;

use isoswarm_core::metrics::StepMetrics;
use isoswarm_core::scenario::{Overrides, RobotModel, Scenario};
use isoswarm_core::shapes::Shape;
use isoswarm_core::sim::PhaseSummary;
use isoswarm_core::{Component, LibraryEntry};
use isoswarm_run::steer::Slots;
use isoswarm_run::{Coupled, with_runner};
use isoswarm_trace::record::{self, RecordOptions, Recorder, RecordingMeta};
use numpy::{PyArray1, PyArray2, PyArrayMethods};
use pyo3::exceptions::{PyIndexError, PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};

use crate::convert::{from_py, to_py};
use isoswarm_world::Er1Params;

use crate::errors::{PyResultExt, catch, internal};
use crate::recorder::{finite_rate, summary_dict};
use crate::run::SignalCheck;
use crate::serial::Serial;
use crate::shape::{PyImplicitFunction, PyShape, similarity_arg};

/// Applies the overrides as every face does ([`Scenario::apply`]).
/// Returns the factor the start region and arena grew by, if they did.
pub fn apply_overrides(
    s: &mut Scenario,
    seed: Option<u64>,
    robots: Option<usize>,
    duration: Option<f64>,
) -> PyResult<Option<f64>> {
    let o = Overrides {
        robots,
        duration,
        seed,
    };
    // A bad override is a bad argument, not a bad scenario file.
    s.apply(&o).map_err(|e| PyValueError::new_err(e.message))
}

/// `model=`: the robot model's name as scenario files spell it.
pub fn model_arg(model: &str) -> PyResult<&'static str> {
    match model {
        "point-mass" | "point_mass" => Ok("point-mass"),
        "er1" => Ok("er1"),
        _ => Err(PyValueError::new_err(format!(
            "model must be \"point-mass\" or \"er1\", got {model:?}"
        ))),
    }
}

/// `shapes=` of `Simulation`: a list (or one) of shipped names, shape file paths (`str` or
/// `os.PathLike`) and `Shape`s. Returns the schedule's names and the shapes given as values.
fn schedule_shapes(shapes: &Bound<'_, PyAny>) -> PyResult<(Vec<String>, Vec<Shape>)> {
    let one = shapes.is_instance_of::<PyString>()
        || shapes.cast::<PyShape>().is_ok()
        || shapes.hasattr("__fspath__")?;
    let items: Vec<Bound<'_, PyAny>> = if one {
        vec![shapes.clone()]
    } else {
        shapes
            .try_iter()
            .map_err(|_| {
                PyTypeError::new_err(format!(
                    "shapes must be a list of shape names, shape file paths or Shapes, got {}",
                    shapes
                        .get_type()
                        .name()
                        .map(|n| n.to_string())
                        .unwrap_or_default()
                ))
            })?
            .collect::<PyResult<_>>()?
    };
    if items.is_empty() {
        return Err(PyValueError::new_err("shapes must name at least one shape"));
    }
    let mut names = Vec::with_capacity(items.len());
    let mut provided: Vec<Shape> = Vec::new();
    for (i, item) in items.iter().enumerate() {
        if let Ok(sh) = item.cast::<PyShape>() {
            let sh = &sh.get().inner;
            match provided.iter().find(|p| p.name == sh.name) {
                Some(p) if p.constraints != sh.constraints => {
                    return Err(PyValueError::new_err(format!(
                        "shapes[{i}]: another Shape in shapes is also named {:?}: give each \
                         shape its own name",
                        sh.name
                    )));
                }
                Some(_) => {}
                None => provided.push(sh.clone()),
            }
            names.push(sh.name.clone());
        } else if let Ok(s) = item.cast::<PyString>() {
            names.push(s.to_str()?.to_string());
        } else if item.hasattr("__fspath__")? {
            let p: PathBuf = item.extract()?;
            names.push(p.to_string_lossy().into_owned());
        } else {
            return Err(PyTypeError::new_err(format!(
                "shapes[{i}] must be a shipped shape name, a shape file path or a Shape, got {} \
                 (an ImplicitFunction goes in with switch())",
                item.get_type().name()?
            )));
        }
    }
    Ok((names, provided))
}

/// A scenario error of the scenario `Simulation(...)` builds from its keywords, told in the
/// keywords' terms: the argument the line that is wrong came from, and what is wrong with it,
/// never a line of the generated text.
fn keyword_error(e: &isoswarm_core::scenario::ScenarioError, text: &str) -> PyErr {
    let argument = e.line.and_then(|l| {
        // The table the line is in, and its key.
        let lines: Vec<&str> = text.lines().collect();
        let line = lines.get(l.checked_sub(1)?)?.trim();
        let table = lines[..l - 1]
            .iter()
            .rev()
            .map(|t| t.trim())
            .find(|t| t.starts_with('['))
            .map(|t| t.trim_matches(|c| c == '[' || c == ']').to_string())
            .unwrap_or_default();
        let key = line.split('=').next().unwrap_or("").trim().to_string();
        Some(match (table.as_str(), key.as_str()) {
            ("robots", "count") => "robots".to_string(),
            ("robots", "model") => "model".to_string(),
            (t, _) if t.starts_with("robots.initial") => "region".to_string(),
            ("arena", _) => "arena".to_string(),
            ("rates", k) => k.to_string(),
            ("metrics", "delta") => "delta".to_string(),
            ("schedule", _) => {
                let entry = lines[..l - 1]
                    .iter()
                    .filter(|t| t.trim() == "[[schedule]]")
                    .count();
                format!("shapes[{}]", entry.saturating_sub(1))
            }
            (t, k) if t.starts_with("controller") => {
                // As the user wrote it: `controller={"repulsion": {"range": ...}}`.
                let path: Vec<&str> = t.split('.').skip(1).chain([k]).collect();
                let mut v = "...".to_string();
                for p in path.iter().rev() {
                    v = format!("{{{p:?}: {v}}}");
                }
                return Some(format!("controller={v}"));
            }
            ("", k) => k.to_string(),
            (t, k) => format!("{t}.{k}"),
        })
    });
    let text = match argument {
        Some(a) if a.contains('=') => format!("Simulation({a}): {}", e.message),
        Some(a) => format!("Simulation({a}=...): {}", e.message),
        None => format!("Simulation: {}", e.message),
    };
    crate::errors::ScenarioError::new_err(text)
}

fn couple(s: &Scenario) -> PyResult<Coupled> {
    Ok(Coupled::new(s).py()?.0)
}

/// A scenario's robots and controller coupled by the native run loop: sense, switch functions
/// on schedule, control at the controller rate, physics substeps, metrics. Stepping releases
/// the GIL, so simulations in different threads run in parallel.
///
/// `Simulation(shapes=("G",), *, robots=30, model="point-mass", seed=0, duration=60.0,
/// switch_every=30.0, region=8.0, arena=12.0, controller=None, controller_hz=10.0,
/// physics_hz=100.0, delta=0.2, solver_iterations=4)` builds a scenario from keywords:
/// `shapes` (a list, or one) holds shipped shape names, shape file paths and `Shape` objects
/// (your own, from `Shape.from_polygons` or `Shape.from_file`), each in turn for
/// `switch_every` seconds; `model` is `"point-mass"` or `"er1"` (`solver_iterations`, rapier's
/// per physics step, acts on ER1s). `Simulation.from_scenario` and
/// `Simulation.from_toml` run scenario files.
#[pyclass(module = "isoswarm", name = "Simulation")]
pub struct PySimulation {
    /// The simulation, used by one call at a time.
    state: Serial<SimState>,
}

/// What a `Simulation` holds.
struct SimState {
    coupled: Coupled,
    scenario: Scenario,
    last: Option<StepMetrics>,
    summaries: Vec<PhaseSummary>,
    /// The MCAP recording in progress, if any. A `Mutex` because the writer's compressor is
    /// `Send` but not `Sync`, and a `pyclass` must be both.
    recorder: Mutex<Option<Recorder>>,
    /// The live server of `serve`, if any (a `Mutex` for `Sync`, as the recorder).
    live: Mutex<Option<isoswarm_trace::live::LiveServer>>,
    /// The pace of the live run across `run` calls.
    pacer: isoswarm_run::live::Pacer,
}

impl PySimulation {
    fn build(s: Scenario) -> PyResult<Self> {
        let coupled = couple(&s)?;
        Ok(Self::with_coupled(s, coupled))
    }

    fn with_coupled(s: Scenario, coupled: Coupled) -> Self {
        Self {
            state: Serial::new(SimState {
                coupled,
                scenario: s,
                last: None,
                summaries: Vec::new(),
                recorder: Mutex::new(None),
                live: Mutex::new(None),
                pacer: isoswarm_run::live::Pacer::new(),
            }),
        }
    }
}

impl SimState {
    fn model(&self) -> &'static str {
        match self.scenario.robots.model {
            RobotModel::PointMass => "point-mass",
            RobotModel::Er1 => "er1",
        }
    }
    /// Whole controller periods, as the table prints them (299.9, not 299.90000000000003).
    fn time(&self) -> f64 {
        with_runner!(&self.coupled, r => r.on_period(r.time()))
    }
    fn slots(&self) -> usize {
        with_runner!(&self.coupled, r => isoswarm_core::sim::Plant::len(&r.plant))
    }
    fn robots(&self) -> usize {
        with_runner!(&self.coupled, r => isoswarm_core::sim::Plant::truth(&r.plant).active.iter().filter(|a| **a).count())
    }
    fn library(&self) -> Vec<String> {
        with_runner!(&self.coupled, r => r.controller.library().iter().map(|e| e.name.clone()).collect())
    }
}

#[pymethods]
impl PySimulation {
    /// `Simulation(shapes=("G",), *, robots=30, model="point-mass", seed=0, duration=60.0,
    /// switch_every=30.0, region=8.0, arena=12.0, controller=None, controller_hz=10.0,
    /// physics_hz=100.0, delta=0.2, solver_iterations=4)`: a scenario from keyword arguments.
    /// `shapes` (a list, or one) holds shipped shape names, shape file paths and `Shape` objects (yours, from
    /// `Shape.from_polygons` or `Shape.from_file`), scheduled in turn every `switch_every`
    /// seconds; robots start uniform in the square `[-region, region]²` inside walls at
    /// `±arena`. `model` is `"point-mass"` or `"er1"`. `controller` is a dict in the scenario
    /// files' `[controller]` layout. An error names the keyword it comes from.
    #[new]
    #[pyo3(signature = (shapes = None, *, robots = 30, model = "point-mass", seed = 0, duration = 60.0, switch_every = 30.0, region = 8.0, arena = 12.0, controller = None, controller_hz = 10.0, physics_hz = 100.0, delta = 0.2, solver_iterations = 4))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        shapes: Option<&Bound<'_, PyAny>>,
        robots: usize,
        model: &str,
        seed: u64,
        duration: f64,
        switch_every: f64,
        region: f64,
        arena: f64,
        controller: Option<&Bound<'_, PyAny>>,
        controller_hz: f64,
        physics_hz: f64,
        delta: f64,
        solver_iterations: i64,
    ) -> PyResult<Self> {
        let (shapes, provided) = match shapes {
            Some(s) if !s.is_none() => schedule_shapes(s)?,
            _ => (vec!["G".to_string()], Vec::new()),
        };
        let model = model_arg(model)?;
        for (name, v) in [
            ("duration", duration),
            ("region", region),
            ("arena", arena),
            ("controller_hz", controller_hz),
            ("physics_hz", physics_hz),
            ("delta", delta),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(PyValueError::new_err(format!(
                    "{name} must be finite and > 0, got {v}"
                )));
            }
        }
        isoswarm_core::limits::check_solver_iterations(solver_iterations)
            .map_err(|e| PyValueError::new_err(format!("solver_iterations {e}")))?;
        if !(switch_every.is_finite() && switch_every > 0.0) {
            return Err(PyValueError::new_err(format!(
                "switch_every must be > 0, got {switch_every}"
            )));
        }
        let ctrl: serde_json::Value = match controller {
            Some(c) if !c.is_none() => from_py(c, "controller")?,
            _ => serde_json::json!({}),
        };
        let square = |h: f64| serde_json::json!({"min_x": -h, "min_y": -h, "max_x": h, "max_y": h});
        let schedule: Vec<serde_json::Value> = shapes
            .iter()
            .enumerate()
            .map(|(i, s)| serde_json::json!({"at": i as f64 * switch_every, "shape": s}))
            .collect();
        let spec = serde_json::json!({
            "name": "keywords",
            "seed": seed,
            "duration": duration,
            "robots": {
                "count": robots,
                "model": model,
                "initial": {"kind": "uniform", "region": square(region), "min_separation": 0.6},
            },
            "arena": square(arena),
            "controller": ctrl,
            "rates": {
                "physics_hz": physics_hz,
                "controller_hz": controller_hz,
                "solver_iterations": solver_iterations,
            },
            "metrics": {"delta": delta},
            "schedule": schedule,
        });
        let text = toml::to_string(&spec)
            .map_err(|e| PyValueError::new_err(format!("cannot build a scenario: {e}")))?;
        let mut s = py
            .detach(|| catch(|| Scenario::from_toml_str(&text, "Simulation")))
            .map_err(internal)?
            .map_err(|e| keyword_error(&e, &text))?;
        s.provided_shapes = isoswarm_core::scenario::ProvidedShapes(provided);
        // Fitting a shape named by path happens here: its error is the argument's too.
        let coupled = py
            .detach(|| catch(|| Coupled::new(&s)))
            .map_err(internal)?
            .map_err(|e| keyword_error(&e, &text))?
            .0;
        Ok(Self::with_coupled(s, coupled))
    }

    /// A simulation of a shipped scenario (`grasp_point_mass`, `grasp`) or a scenario TOML
    /// file, with the command line's overrides. Raises `ScenarioError` with the file, line and
    /// column of what is wrong.
    #[staticmethod]
    #[pyo3(signature = (scenario = None, *, seed = None, robots = None, duration = None))]
    fn from_scenario(
        py: Python<'_>,
        scenario: Option<std::path::PathBuf>,
        seed: Option<u64>,
        robots: Option<usize>,
        duration: Option<f64>,
    ) -> PyResult<Self> {
        let name = scenario
            .map(|p| p.to_string_lossy().into_owned())
            .unwrap_or_else(|| "grasp_point_mass".to_string());
        let mut s = py
            .detach(|| catch(|| Scenario::load(&name)))
            .map_err(internal)?
            .py()?;
        apply_overrides(&mut s, seed, robots, duration)?;
        Self::build(s)
    }

    /// A simulation of scenario TOML text; `origin` prefixes every error.
    #[staticmethod]
    #[pyo3(signature = (text, origin = "<string>", *, seed = None, robots = None, duration = None))]
    fn from_toml(
        text: &str,
        origin: &str,
        seed: Option<u64>,
        robots: Option<usize>,
        duration: Option<f64>,
    ) -> PyResult<Self> {
        let mut s = Scenario::from_toml_str(text, origin).py()?;
        apply_overrides(&mut s, seed, robots, duration)?;
        Self::build(s)
    }

    /// Names of the shipped scenarios.
    #[staticmethod]
    fn scenario_names() -> Vec<&'static str> {
        Scenario::builtin_names()
    }

    /// Scenario name.
    #[getter]
    fn name(&self) -> String {
        self.state.lock().scenario.name.clone()
    }

    /// `"point-mass"` or `"er1"`.
    #[getter]
    fn model(&self) -> &'static str {
        self.state.lock().model()
    }

    /// The scenario's seed.
    #[getter]
    fn seed(&self) -> u64 {
        let st = self.state.lock();
        st.scenario.seed
    }

    /// The scenario's duration (s).
    #[getter]
    fn duration(&self) -> f64 {
        let st = self.state.lock();
        st.scenario.duration_s()
    }

    /// Controller period (s): one `step()`.
    #[getter]
    fn control_dt(&self) -> f64 {
        let st = self.state.lock();
        with_runner!(&st.coupled, r => r.settings.control_dt)
    }

    /// Simulated time (s): whole controller periods, as the table prints them (299.9, not
    /// 299.90000000000003).
    #[getter]
    fn time(&self) -> f64 {
        self.state.lock().time()
    }

    /// Macro steps taken.
    #[getter]
    fn steps(&self) -> u64 {
        let st = self.state.lock();
        with_runner!(&st.coupled, r => r.steps())
    }

    /// Robot slots (active or not).
    #[getter]
    fn slots(&self) -> usize {
        self.state.lock().slots()
    }

    /// Active robots.
    #[getter]
    fn robots(&self) -> usize {
        self.state.lock().robots()
    }

    /// Ground-truth poses `(slots, 3)`: x (m), y (m), heading (rad); see `active`.
    #[getter]
    fn poses<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let st = self.state.lock();
        with_runner!(&st.coupled, r => {
            let t = isoswarm_core::sim::Plant::truth(&r.plant);
            let flat: Vec<f64> = (0..t.x.len()).flat_map(|i| [t.x[i], t.y[i], t.theta[i]]).collect();
            PyArray1::from_vec(py, flat).reshape([t.x.len(), 3])
        })
    }

    /// Ground-truth velocities `(slots, 2)` (m/s).
    #[getter]
    fn velocities<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let st = self.state.lock();
        with_runner!(&st.coupled, r => {
            let t = isoswarm_core::sim::Plant::truth(&r.plant);
            let flat: Vec<f64> = (0..t.x.len()).flat_map(|i| [t.vx[i], t.vy[i]]).collect();
            PyArray1::from_vec(py, flat).reshape([t.x.len(), 2])
        })
    }

    /// Which slots hold a robot `(slots,)`.
    #[getter]
    fn active<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        let st = self.state.lock();
        with_runner!(&st.coupled, r => PyArray1::from_slice(py, isoswarm_core::sim::Plant::truth(&r.plant).active))
    }

    /// Distance of each slot's robot to the current curve as of the last step `(slots,)` (m).
    #[getter]
    fn distances<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let st = self.state.lock();
        with_runner!(&st.coupled, r => PyArray1::from_slice(py, r.distances()))
    }

    /// Metrics of the last step (`t`, `robots`, `energy`, `lyapunov`, `mean_distance`,
    /// `max_distance`, `fraction_within`), or `None` before the first step.
    #[getter]
    fn metrics<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let st = self.state.lock();
        match &st.last {
            Some(m) => to_py(py, m),
            None => Ok(py.None().into_bound(py)),
        }
    }

    /// Index of the current phase of the schedule (`None` before the first step).
    #[getter]
    fn phase(&self) -> Option<usize> {
        let st = self.state.lock();
        with_runner!(&st.coupled, r => r.phase())
    }

    /// The schedule: a list of dicts (`name`, `index`, `transform`, `start`, `end`).
    #[getter]
    fn phases<'py>(&self, py: Python<'py>) -> PyResult<Vec<Bound<'py, PyDict>>> {
        let st = self.state.lock();
        with_runner!(&st.coupled, r => r.phases.iter().map(|p| {
            let d = PyDict::new(py);
            d.set_item("name", &p.name)?;
            d.set_item("index", p.index)?;
            d.set_item("transform", crate::shape::PySimilarity { inner: p.transform })?;
            d.set_item("start", p.start)?;
            d.set_item("end", p.end)?;
            Ok(d)
        }).collect())
    }

    /// Names of the controller's library shapes, in index order.
    #[getter]
    fn library(&self) -> Vec<String> {
        self.state.lock().library()
    }

    /// The function the robots currently descend.
    #[getter]
    fn function(&self) -> PyImplicitFunction {
        let st = self.state.lock();
        with_runner!(&st.coupled, r => PyImplicitFunction::wrap(r.controller.function().clone(), None))
    }

    /// One controller period: switch on schedule, sense, control, physics substeps, metrics.
    /// Returns the step's metrics (see `metrics`). The GIL is released.
    fn step<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let mut st = self.state.lock();
        let st = &mut *st;
        let rec = st.recorder.get_mut().unwrap_or_else(|e| e.into_inner());
        let live = st.live.get_mut().unwrap_or_else(|e| e.into_inner());
        let m = with_runner!(&mut st.coupled, r => {
            let r = &mut **r;
            py.detach(|| catch(|| -> PyResult<_> {
                let m = r.step().py()?;
                if let Some(rec) = rec.as_mut() {
                    let t = (r.steps() - 1) as f64 * r.settings.control_dt;
                    record::log_step(rec, r, &m, t).py()?;
                }
                // One step at a time is never paced: the caller sets the pace.
                if let Some(l) = live.as_ref() {
                    l.broadcast_time((r.time() * 1e9).round() as u64);
                    isoswarm_run::live::serve_requests(
                        l,
                        r,
                        &isoswarm_run::steer::drawings_in_memory(r, "python"),
                    );
                }
                Ok(m)
            }))
            .map_err(internal)??
        });
        st.last = Some(m.metrics);
        to_py(py, &m.metrics)
    }

    /// Runs until simulated time `until` (s), default the scenario's duration. Returns the
    /// summary of every phase that ended on the way and of the one running at `until` (dicts:
    /// `shape`, `convergence_time_s`, `fraction_within_delta`, `spacing_cv`,
    /// `spacing_cv_along_contour`, `largest_gap_ratio`, `coverage`, …).
    /// The GIL is released for the whole run.
    #[pyo3(signature = (until = None))]
    fn run<'py>(&self, py: Python<'py>, until: Option<f64>) -> PyResult<Bound<'py, PyAny>> {
        let mut st = self.state.lock();
        let st = &mut *st;
        let until = until.unwrap_or(st.scenario.duration_s());
        if !until.is_finite() {
            return Err(PyValueError::new_err(format!(
                "until must be finite, got {until}"
            )));
        }
        // The bound every face shares on the controller steps of one run.
        isoswarm_core::limits::check_run_length(
            "until",
            until - st.coupled.time(),
            st.scenario.rates.controller_hz,
        )
        .map_err(PyValueError::new_err)?;
        let mut last = st.last;
        let rec = st.recorder.get_mut().unwrap_or_else(|e| e.into_inner());
        let live = st.live.get_mut().unwrap_or_else(|e| e.into_inner());
        let pacer = &mut st.pacer;
        let mut signals = SignalCheck::new();
        let stop = std::sync::atomic::AtomicBool::new(false);
        let out = with_runner!(&mut st.coupled, r => {
            let r = &mut **r;
            py.detach(|| catch(|| -> PyResult<_> {
                let Some(rec) = rec.as_mut() else {
                    let (out, _) = r
                        .run_while(until, |_, m| {
                            last = Some(m.metrics);
                            signals.keep_going()
                        })
                        .py()?;
                    return Ok(out);
                };
                // The same loop and logging as `isoswarm run` (and its live pace and steering).
                let drawings = isoswarm_run::steer::drawings_in_memory(r, "python");
                let (_, out) = record::run_recorded(r, rec, until, &stop, |r, m| {
                    last = Some(m.metrics);
                    if !signals.keep_going() {
                        stop.store(true, std::sync::atomic::Ordering::Relaxed);
                    }
                    if let Some(l) = live.as_ref() {
                        pacer.between_steps(l, r, &stop, &drawings);
                    }
                })
                .py()?;
                Ok(out)
            }))
            .map_err(internal)??
        });
        st.last = last;
        st.summaries.extend(out.iter().cloned());
        // Stopped between two steps by Ctrl-C (or a signal handler that raised): the state is
        // consistent and the recording goes on at the next step or run.
        signals.raise()?;
        to_py(py, &out)
    }

    /// `save_figure(path, *, width=1200, frame="swarm")`: the current state as the phase
    /// figure `isoswarm run` draws (the same drawing code): PNG at `path`, SVG beside it.
    /// `frame` is `"swarm"` (the shape and the robots) or `"arena"`. The GIL is released.
    #[pyo3(signature = (path, *, width = isoswarm_figures::DEFAULT_WIDTH, frame = "swarm"))]
    #[pyo3(text_signature = "(self, path, *, width=1200, frame='swarm')")]
    fn save_figure(&self, py: Python<'_>, path: PathBuf, width: u32, frame: &str) -> PyResult<()> {
        let mut st = self.state.lock();
        let st = &mut *st;
        let framing = isoswarm_figures::Framing::parse(frame).py()?;
        let glyph = isoswarm_figures::robot_glyph(&st.scenario);
        let arena = st.scenario.arena;
        with_runner!(&mut st.coupled, r => {
            let r = &mut **r;
            py.detach(|| catch(|| -> Result<(), isoswarm_figures::FigureError> {
                use isoswarm_core::sim::Plant as _;
                let caption = match r.phase() {
                    Some(p) => {
                        let summary = r.summarize(p);
                        let robots = r.plant.truth().active.iter().filter(|&&a| a).count();
                        isoswarm_figures::phase_caption(robots, &summary)
                    }
                    None => vec![format!("t = {:.1} s: no phase has started", r.time())],
                };
                let function = r.controller.function().clone();
                let contour = match r.contour() {
                    Some(c) if r.settings.metric_bounds == Some(arena) => c.clone(),
                    _ => isoswarm_core::contour::ZeroContour::extract(
                        &function,
                        arena,
                        isoswarm_core::sim::contour_resolution(&arena),
                    ),
                };
                let t = r.plant.truth();
                let poses: Vec<[f64; 3]> = (0..t.x.len())
                    .filter(|&i| t.active[i])
                    .map(|i| [t.x[i], t.y[i], t.theta[i]])
                    .collect();
                isoswarm_figures::PhaseFigure {
                    function: &function,
                    contour: &contour,
                    robots: &poses,
                    glyph,
                    caption,
                    arena,
                    framing,
                }
                .save(&path, width)
            }))
            .map_err(internal)?
            .py()
        })
    }

    /// The figures of the current phase as of now (a dict like those `run` returns).
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let mut st = self.state.lock();
        let st = &mut *st;
        let s = with_runner!(&mut st.coupled, r => {
            let p = r.phase().ok_or_else(|| PyValueError::new_err("no phase has started: step first"))?;
            r.summarize(p)
        });
        to_py(py, &s)
    }

    /// Switches the robots to `shape` under `transform` from now on (a broadcast of new
    /// function parameters), replacing the rest of the schedule. `shape` is a library index or
    /// name, a shipped shape name or path, a `Shape`, or an `ImplicitFunction`.
    #[pyo3(signature = (shape, transform = None))]
    fn switch(
        &self,
        py: Python<'_>,
        shape: &Bound<'_, PyAny>,
        transform: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let mut st = self.state.lock();
        let st = &mut *st;
        let t = similarity_arg(transform)?;
        let library = st.library();
        let (name, index, new_entry) = if let Ok(i) = shape.extract::<i64>() {
            if shape.is_instance_of::<pyo3::types::PyBool>() || i < 0 || i as usize >= library.len()
            {
                return Err(PyIndexError::new_err(format!(
                    "shape index {i} is not in the library (0..{})",
                    library.len()
                )));
            }
            (library[i as usize].clone(), i, None)
        } else if let Ok(s) = shape.cast::<PyString>() {
            let s = s.to_str()?.to_string();
            match library.iter().position(|n| *n == s) {
                Some(i) => (s, i as i64, None),
                None => {
                    let sh = py
                        .detach(|| catch(|| Shape::load(&s)))
                        .map_err(internal)?
                        .py()?;
                    (
                        s.clone(),
                        library.len() as i64,
                        Some(LibraryEntry {
                            name: s,
                            function: sh.function,
                        }),
                    )
                }
            }
        } else if let Ok(sh) = shape.cast::<PyShape>() {
            let sh = &sh.get().inner;
            (
                sh.name.clone(),
                library.len() as i64,
                Some(LibraryEntry {
                    name: sh.name.clone(),
                    function: sh.function.clone(),
                }),
            )
        } else if let Ok(f) = shape.cast::<PyImplicitFunction>() {
            let name = format!("function {}", library.len());
            (
                name.clone(),
                library.len() as i64,
                Some(LibraryEntry {
                    name,
                    function: f.get().inner.clone(),
                }),
            )
        } else {
            return Err(PyTypeError::new_err(format!(
                "shape must be a library index or name, a shape name or path, a Shape or an ImplicitFunction, got {}",
                shape.get_type().name()?
            )));
        };
        with_runner!(&mut st.coupled, r => {
            if let Some(entry) = new_entry {
                r.controller.add_shape(entry);
            }
            r.switch_now(name, index, t);
        });
        Ok(())
    }

    /// Adds a robot at rest at (`x`, `y`) with heading `theta`; returns its slot (a free slot
    /// if there is one). The controller grows with the plant.
    #[pyo3(signature = (x, y, theta = 0.0))]
    fn add_robot(&self, x: f64, y: f64, theta: f64) -> PyResult<usize> {
        let mut st = self.state.lock();
        let st = &mut *st;
        if !(x.is_finite() && y.is_finite() && theta.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "the pose ({x}, {y}, {theta}) must be finite"
            )));
        }
        let recording = st.recorder.get_mut().unwrap_or_else(|e| e.into_inner());
        if recording.is_some() {
            // A trace holds one robot count: only a free slot can take a robot while recording.
            let free = with_runner!(&st.coupled, r => isoswarm_core::sim::Plant::truth(&r.plant).active.iter().any(|a| !a));
            if !free {
                return Err(crate::errors::RecordError::new_err(
                    "no free slot: a new robot would change the recorded robot count; \
                     call finish_recording() first, or remove a robot to free its slot",
                ));
            }
        }
        with_runner!(&mut st.coupled, r => r.add_robot(x, y, theta, true))
            .map_err(crate::errors::ComponentError::new_err)
    }

    /// Removes the robot in `slot` (the slot becomes inactive; robots are anonymous).
    fn remove_robot(&self, slot: usize) -> PyResult<()> {
        let mut st = self.state.lock();
        let st = &mut *st;
        let n = st.slots();
        if slot >= n {
            return Err(PyIndexError::new_err(format!(
                "slot {slot} is not a robot slot (0..{n})"
            )));
        }
        with_runner!(&mut st.coupled, r => r.remove_robot(slot))
            .map_err(crate::errors::ComponentError::new_err)
    }

    /// Starts recording this simulation to the MCAP file `path`, as `isoswarm run` does: the
    /// controller's parameters, inputs and outputs every step (protobuf), each function
    /// switch, ground-truth poses and the Foxglove scene at `truth_hz` / `scene_hz` (default:
    /// the scenario's `[logging]` rates; 0 logs every step), and the metrics. Every later
    /// `step` and `run` is logged until `finish_recording`. Raises `RecordError` if a
    /// recording is already in progress or the file cannot be written.
    #[pyo3(signature = (path, *, truth_hz = None, scene_hz = None))]
    fn record(
        &self,
        py: Python<'_>,
        path: PathBuf,
        truth_hz: Option<f64>,
        scene_hz: Option<f64>,
    ) -> PyResult<()> {
        let mut st = self.state.lock();
        let st = &mut *st;
        let slot = st.recorder.get_mut().unwrap_or_else(|e| e.into_inner());
        if let Some(rec) = slot.as_ref() {
            return Err(crate::errors::RecordError::new_err(format!(
                "already recording to {}: call finish_recording() first",
                rec.path().display()
            )));
        }
        // As the command line refuses it: a trace written over one of the run's inputs.
        if let Some(input) = st
            .scenario
            .input_files()
            .into_iter()
            .find(|i| isoswarm_trace::output::same_file(i, &path))
        {
            return Err(PyValueError::new_err(format!(
                "{} is an input of this simulation ({}): record to another file",
                path.display(),
                input.display()
            )));
        }
        isoswarm_trace::output::check_output(&path)
            .map_err(|e| PyValueError::new_err(e.to_string()))?;
        let mut options = RecordOptions::from_scenario(&st.scenario);
        if let Some(v) = truth_hz {
            options.truth_hz = finite_rate("truth_hz", v)?;
        }
        if let Some(v) = scene_hz {
            options.scene_hz = finite_rate("scene_hz", v)?;
        }
        let s = &st.scenario;
        let rec = with_runner!(&st.coupled, r => {
            let r = &**r;
            py.detach(|| catch(|| -> PyResult<Recorder> {
                let meta = RecordingMeta::from_scenario(s, &r.controller, isoswarm_run::robot_glyph(s, &Er1Params::default()));
                let mut rec = Recorder::create(&path, &meta, options, &r.controller).py()?;
                record::log_start(&mut rec, r).py()?;
                Ok(rec)
            }))
            .map_err(internal)??
        });
        let mut rec = rec;
        if let Some(l) = st
            .live
            .get_mut()
            .unwrap_or_else(|e| e.into_inner())
            .as_ref()
        {
            rec.stream_to(l);
        }
        *slot = Some(rec);
        Ok(())
    }

    /// `serve(addr="127.0.0.1:8765", *, public=False, speed=1.0)`: serves the recording to
    /// Foxglove live, as `isoswarm run --live` does: every message `record` writes goes to the
    /// viewers too, `run` is paced at `speed` simulated seconds per wall second (`"max"`: as
    /// fast as it goes), and the viewers' requests (parameters, shape switches, the formation,
    /// robots) are applied at the next controller period and recorded. Call `record(path)`
    /// first (what is served is what is recorded). Returns the `ws://` address; `stop_serving`
    /// ends it. A non-loopback `addr` needs `public=True`.
    #[pyo3(signature = (addr = None, *, public = false, speed = None))]
    fn serve(
        &self,
        addr: Option<String>,
        public: bool,
        speed: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<String> {
        let mut st = self.state.lock();
        let st = &mut *st;
        let speed = crate::run::speed_arg(speed)?.unwrap_or(Some(1.0));
        if st
            .live
            .get_mut()
            .unwrap_or_else(|e| e.into_inner())
            .is_some()
        {
            return Err(PyValueError::new_err(
                "already serving: call stop_serving() first",
            ));
        }
        let rec = st.recorder.get_mut().unwrap_or_else(|e| e.into_inner());
        let Some(rec) = rec.as_mut() else {
            return Err(crate::errors::RecordError::new_err(
                "serve streams the recording: call record(path) first",
            ));
        };
        let (server, _line) =
            isoswarm_run::live::serve(&st.scenario, addr.as_deref(), public, speed, None).py()?;
        rec.stream_to(&server);
        with_runner!(&st.coupled, r => {
            server.set_parameters(isoswarm_run::steer::tunable_parameters(r));
            server.set_shapes(isoswarm_run::steer::shape_names(&r.controller));
        });
        let url = format!("ws://{}", server.addr());
        *st.live.get_mut().unwrap_or_else(|e| e.into_inner()) = Some(server);
        Ok(url)
    }

    /// Stops serving (the recording goes on).
    fn stop_serving(&self, py: Python<'_>) {
        let mut st = self.state.lock();
        let st = &mut *st;
        if let Some(l) = st.live.get_mut().unwrap_or_else(|e| e.into_inner()).take() {
            py.detach(|| l.stop(std::time::Duration::from_secs(2)));
        }
    }

    /// The page a browser opens to watch the served run and draw shapes for it
    /// (`http://HOST:PORT/`), or `None` when not serving.
    #[getter]
    fn page_address(&self) -> Option<String> {
        let st = self.state.lock();
        let live = st.live.lock().unwrap_or_else(|e| e.into_inner());
        live.as_ref().and_then(|l| l.page_url())
    }

    /// The path being recorded to, or `None`.
    #[getter]
    fn recording(&self) -> Option<String> {
        let st = self.state.lock();
        let slot = st.recorder.lock().unwrap_or_else(|e| e.into_inner());
        slot.as_ref().map(|r| r.path().display().to_string())
    }

    /// Finishes the recording (writes the MCAP summary and index) and returns what it wrote:
    /// a dict with `path`, `bytes`, `messages` (per topic), `chunks` and `time_range_ns`.
    /// Raises `RecordError` when nothing is being recorded. A simulation dropped while
    /// recording still finishes its file, but any error is then lost: call this.
    fn finish_recording<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let mut st = self.state.lock();
        let st = &mut *st;
        let slot = st.recorder.get_mut().unwrap_or_else(|e| e.into_inner());
        let Some(rec) = slot.take() else {
            return Err(crate::errors::RecordError::new_err(
                "not recording: call record(path) first",
            ));
        };
        let summary = py
            .detach(|| catch(|| rec.finish()))
            .map_err(internal)?
            .py()?;
        summary_dict(py, &summary)
    }

    /// The controller's state as bytes (the controller component's `snapshot`).
    fn controller_snapshot<'py>(&self, py: Python<'py>) -> Bound<'py, pyo3::types::PyBytes> {
        let st = self.state.lock();
        with_runner!(&st.coupled, r => pyo3::types::PyBytes::new(py, &r.controller.snapshot()))
    }

    fn __repr__(&self) -> String {
        let st = self.state.lock();
        format!(
            "Simulation(name={:?}, model={:?}, robots={}, t={})",
            st.scenario.name,
            st.model(),
            st.robots(),
            st.time()
        )
    }
}
