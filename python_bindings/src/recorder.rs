//! `Recorder`: the native MCAP recorder for orchestrators that step the components themselves.
//!
//! A Python loop that couples `SwarmController` with its own plant logs exactly what
//! `isoswarm run` logs (the controller's parameters, inputs and outputs in protobuf generated
//! from the variable table, each function switch, truth poses and the Foxglove scene), so its
//! traces open in Foxglove and replay with `isoswarm replay` like any other.

use std::path::PathBuf;
use std::sync::Mutex;

use isoswarm_core::contour::Bounds;
use isoswarm_core::implicit::Similarity;
use isoswarm_core::sim::Truth;
use isoswarm_trace::live::{LiveOptions, LiveServer};
use isoswarm_trace::record::{
    RecordOptions, Recorder, RecordingMeta, RecordingSummary, RobotGlyph, ShapeRecord,
    shape_source_text,
};
use numpy::PyArrayMethods;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::controller::PySwarmController;
use crate::convert::{matrix_arg, shape_str, typed_array};
use crate::errors::{PyResultExt, RecordError, guard};

/// Writes an MCAP trace of a `SwarmController` stepped by a Python orchestrator.
#[pyclass(module = "isoswarm", name = "Recorder")]
pub struct PyRecorder {
    /// `None` once finished. A `Mutex` because the writer's compressor is `Send` but not
    /// `Sync`, and a `pyclass` must be both.
    rec: Mutex<Option<Recorder>>,
    /// The (shape index, transform, robots) last broadcast, to log a switch when it changes.
    last_function: Option<(i64, Similarity, usize)>,
    /// The live server the recording also streams to (`live=`), if any.
    live: Option<LiveServer>,
    /// Robots of the controller the recorder was made for, or last logged: what
    /// `log_truth` expects one pose each of.
    robots: usize,
}

impl PyRecorder {
    fn with<T>(&mut self, f: impl FnOnce(&mut Recorder) -> PyResult<T>) -> PyResult<T> {
        let slot = self.rec.get_mut().unwrap_or_else(|e| e.into_inner());
        match slot.as_mut() {
            Some(r) => f(r),
            None => Err(RecordError::new_err("the recorder is finished")),
        }
    }
}

/// A logging rate argument (Hz): finite and >= 0 (0 logs every call).
pub fn finite_rate(name: &str, v: f64) -> PyResult<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(PyValueError::new_err(format!(
            "{name} must be a finite rate >= 0 (Hz), got {v}"
        )))
    }
}

/// What a finished recording wrote, as the dict `finish` and `Simulation.finish_recording`
/// return: `path`, `bytes`, `messages` (per topic), `chunks`, `time_range_ns`.
pub fn summary_dict<'py>(py: Python<'py>, s: &RecordingSummary) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("path", s.path.display().to_string())?;
    d.set_item("bytes", s.bytes)?;
    d.set_item("messages", s.messages.clone())?;
    d.set_item("chunks", s.chunks)?;
    d.set_item("time_range_ns", s.time_range_ns)?;
    Ok(d)
}

#[pymethods]
impl PyRecorder {
    /// `Recorder(path, controller, *, name="python", arena=(-12, -12, 12, 12), truth_hz=10.0,
    /// scene_hz=10.0, model=None)`: creates the MCAP file at `path` and writes the metadata,
    /// the controller's shape library and the channels, with schemas from `controller`'s
    /// variable table. `arena` (min_x, min_y, max_x, max_y, in m) bounds the field grid and
    /// the contour drawn at each switch; `model` is the robot model the robots are drawn as:
    /// `"er1"` (its footprint) or `"point-mass"` (a sphere), by default the controller's
    /// (`robot="box"` / `"sphere"` is the deprecated spelling); `control_dt` (s), the `dt` you pass to
    /// `do_step`, is stored so that `isoswarm replay` / `isoswarm.replay` need no `dt`.
    /// Raises `RecordError` if the file cannot be written.
    #[new]
    #[pyo3(signature = (path, controller, *, name = "python", arena = (-12.0, -12.0, 12.0, 12.0), truth_hz = 10.0, scene_hz = 10.0, model = None, control_dt = None, live = None, public = false, robot = None))]
    #[pyo3(
        text_signature = "(path, controller, *, name='python', arena=(-12.0, -12.0, 12.0, 12.0), truth_hz=10.0, scene_hz=10.0, model=None, control_dt=None, live=None, public=False)"
    )]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        path: PathBuf,
        controller: PyRef<'_, PySwarmController>,
        name: &str,
        arena: (f64, f64, f64, f64),
        truth_hz: f64,
        scene_hz: f64,
        model: Option<&str>,
        control_dt: Option<f64>,
        live: Option<&Bound<'_, PyAny>>,
        public: bool,
        robot: Option<&str>,
    ) -> PyResult<Self> {
        let robot = match (model, robot) {
            (Some(_), Some(_)) => {
                return Err(pyo3::exceptions::PyTypeError::new_err(
                    "give model= only (robot= is its deprecated spelling)",
                ));
            }
            (Some(m), None) => match m {
                "er1" => "box",
                "point-mass" | "point_mass" => "sphere",
                other => {
                    return Err(PyValueError::new_err(format!(
                        "model must be \"point-mass\" or \"er1\", got {other:?}"
                    )));
                }
            },
            (None, Some(r)) => {
                crate::errors::deprecated(
                    py,
                    "robot= is deprecated: use model= (\"er1\" draws a box, \"point-mass\" a sphere)",
                )?;
                r
            }
            (None, None) => match controller.inner.lock().params().robot {
                isoswarm_core::RobotKind::Unicycle => "box",
                isoswarm_core::RobotKind::PointMass => "sphere",
            },
        };
        let live_addr = crate::run::live_address(live)?;
        if let Some(dt) = control_dt
            && !(dt.is_finite() && dt > 0.0)
        {
            return Err(PyValueError::new_err(format!(
                "control_dt must be a positive number of seconds, got {dt}"
            )));
        }
        let (min_x, min_y, max_x, max_y) = arena;
        if ![min_x, min_y, max_x, max_y].iter().all(|v| v.is_finite())
            || min_x >= max_x
            || min_y >= max_y
        {
            return Err(PyValueError::new_err(format!(
                "arena must be finite (min_x, min_y, max_x, max_y) with min < max, got {arena:?}"
            )));
        }
        let robot_glyph = match robot {
            "box" => {
                let er1 = isoswarm_world::Er1Params::default();
                RobotGlyph::Box {
                    length: er1.footprint_length,
                    width: er1.footprint_width,
                    height: er1.height,
                }
            }
            "sphere" => RobotGlyph::Sphere {
                diameter: 2.0 * isoswarm_core::pointmass::PointMassParams::default().radius,
            },
            other => {
                return Err(PyValueError::new_err(format!(
                    "robot must be \"box\" or \"sphere\", got {other:?}"
                )));
            }
        };
        let options = RecordOptions {
            truth_hz: finite_rate("truth_hz", truth_hz)?,
            scene_hz: finite_rate("scene_hz", scene_hz)?,
            ..RecordOptions::default()
        };
        let locked = controller.inner.lock();
        let c = &*locked;
        let meta = RecordingMeta {
            scenario_name: name.to_string(),
            scenario_text: String::new(),
            shapes: c
                .library()
                .iter()
                .map(|e| ShapeRecord {
                    name: e.name.clone(),
                    function: e.function.clone(),
                    source: shape_source_text(&e.name),
                })
                .collect(),
            robot_glyph,
            arena: Bounds {
                min_x,
                min_y,
                max_x,
                max_y,
            },
            control_dt,
        };
        let mut rec = guard(|| Recorder::create(&path, &meta, options, c).py())?;
        let live = match live_addr {
            Some(addr) => {
                let opts =
                    LiveOptions::parse(Some(&addr), public, &format!("isoswarm {name}")).py()?;
                // A loop the user steps: streamed as it is logged, never paced or steered.
                let server = LiveServer::start(&opts, Vec::new(), Vec::new()).py()?;
                server.set_speed(None);
                rec.stream_to(&server);
                Some(server)
            }
            None => None,
        };
        Ok(Self {
            rec: Mutex::new(Some(rec)),
            last_function: None,
            live,
            robots: c.robots(),
        })
    }

    /// Logs one controller step that started at `t` (s): call it right after
    /// `controller.do_step(t, dt)`. Writes the function broadcast when the shape, transform
    /// or robot count changed (and the first time), the parameters when they changed, and the
    /// controller's inputs and outputs. `t` must not decrease.
    fn log_controller(&mut self, t: f64, controller: PyRef<'_, PySwarmController>) -> PyResult<()> {
        let locked = controller.inner.lock();
        let c = &*locked;
        let now = (c.shape_index(), c.transform(), c.robots());
        let switched = self.last_function != Some(now);
        self.with(|rec| {
            guard(|| {
                if switched {
                    rec.log_function(t, c).py()?;
                }
                rec.log_parameters(t, c).py()?;
                rec.log_controller(t, c).py()
            })
        })?;
        self.last_function = Some(now);
        if let Some(l) = &self.live {
            l.broadcast_time((t * 1e9).round() as u64);
            while let Some(r) = l.next_request() {
                r.fail("this stream records a loop stepped from Python: it takes no steering");
            }
        }
        self.robots = now.2;
        Ok(())
    }

    /// The address the recording streams to (`live=`), or `None`.
    #[getter]
    fn live_address(&self) -> Option<String> {
        self.live.as_ref().map(|l| format!("ws://{}", l.addr()))
    }

    /// Logs ground truth at `t` (s): `poses` an (N, 3) float64 array (x, y, heading), and
    /// optionally `velocities` (N, 2) and `active` (N,) bool. Written on `/truth/poses` and
    /// as the robots of the Foxglove scene, each at its rate; returns whether the truth
    /// message was written (False when the rate skipped it).
    #[pyo3(signature = (t, poses, velocities = None, active = None))]
    fn log_truth(
        &mut self,
        t: f64,
        poses: &Bound<'_, PyAny>,
        velocities: Option<&Bound<'_, PyAny>>,
        active: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<bool> {
        let p = matrix_arg(poses, "poses", &[3])?;
        let p = p.as_array();
        let n = p.nrows();
        let (x, y, th): (Vec<f64>, Vec<f64>, Vec<f64>) = (
            p.column(0).to_vec(),
            p.column(1).to_vec(),
            p.column(2).to_vec(),
        );
        let (vx, vy) = match velocities {
            Some(v) if !v.is_none() => {
                let v = matrix_arg(v, "velocities", &[2])?;
                let v = v.as_array();
                if v.nrows() != n {
                    return Err(PyValueError::new_err(format!(
                        "velocities must have shape ({n}, 2) like poses, got {}",
                        shape_str(v.shape())
                    )));
                }
                (v.column(0).to_vec(), v.column(1).to_vec())
            }
            _ => (vec![0.0; n], vec![0.0; n]),
        };
        let act: Vec<bool> = match active {
            Some(a) if !a.is_none() => {
                let a = typed_array(a, "active", &format!("({n},)"), "bool")?
                    .cast_into::<numpy::PyArray1<bool>>()
                    .map_err(|_| PyValueError::new_err(format!("active must have shape ({n},)")))?;
                let v = a.readonly().as_array().to_vec();
                if v.len() != n {
                    return Err(PyValueError::new_err(format!(
                        "active must have shape ({n},) like poses, got ({},)",
                        v.len()
                    )));
                }
                v
            }
            _ => vec![true; n],
        };
        // Checked as the controller's inputs are: one pose per robot of the last logged step,
        // and finite values for every active robot.
        if n != self.robots {
            return Err(PyValueError::new_err(format!(
                "poses has {n} rows, but the recorder's controller has {} robots",
                self.robots
            )));
        }
        for i in (0..n).filter(|&i| act[i]) {
            for (name, v) in [
                ("x", x[i]),
                ("y", y[i]),
                ("heading", th[i]),
                ("vx", vx[i]),
                ("vy", vy[i]),
            ] {
                if !v.is_finite() {
                    return Err(PyValueError::new_err(format!(
                        "robot {i}'s {name} is {v}: poses and velocities of active robots must be finite"
                    )));
                }
            }
        }
        let truth = Truth {
            x: &x,
            y: &y,
            theta: &th,
            vx: &vx,
            vy: &vy,
            active: &act,
        };
        self.with(|rec| {
            guard(|| {
                let wrote = rec.log_truth(t, &truth).py()?;
                rec.log_scene(t, &truth).py()?;
                Ok(wrote)
            })
        })
    }

    /// Whether `finish` has been called.
    #[getter]
    fn finished(&self) -> bool {
        self.rec.lock().unwrap_or_else(|e| e.into_inner()).is_none()
    }

    /// Finishes the file (summary and index) and returns what it wrote: a dict with `path`,
    /// `bytes`, `messages` (per topic), `chunks` and `time_range_ns`. Raises `RecordError` if
    /// already finished.
    fn finish<'py>(&mut self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let slot = self.rec.get_mut().unwrap_or_else(|e| e.into_inner());
        let Some(rec) = slot.take() else {
            return Err(RecordError::new_err("the recorder is already finished"));
        };
        let s = guard(|| rec.finish().py())?;
        if let Some(l) = self.live.take() {
            py.detach(|| l.stop(std::time::Duration::from_secs(2)));
        }
        summary_dict(py, &s)
    }

    fn __enter__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
        slf
    }

    /// Finishes the file on leaving a `with` block (unless already finished).
    fn __exit__(
        &mut self,
        py: Python<'_>,
        _exc_type: Option<&Bound<'_, PyAny>>,
        _exc: Option<&Bound<'_, PyAny>>,
        _tb: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<bool> {
        if !self.finished() {
            self.finish(py)?;
        }
        Ok(false)
    }
}
