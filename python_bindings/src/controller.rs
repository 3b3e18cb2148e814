//! `SwarmController`: the controller component, a thin wrapper over
//! `isoswarm_core::SwarmController`.

use isoswarm_core::component::Causality;
use isoswarm_core::shapes::Shape;
use isoswarm_core::{
    ArrayBuffer, Component, ControllerParams, LibraryEntry, RobotKind, SwarmController,
};
use numpy::PyArray1;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyString};

use crate::component::{self, PyVariable};
use crate::convert::{from_py, to_py};
use crate::errors::{PyResultExt, catch, guard, internal};
use crate::serial::Serial;
use crate::shape::{PyImplicitFunction, PyShape, PySimilarity, similarity_arg};

/// Library entries from a Python list of shape names/paths, `Shape`s, `ImplicitFunction`s or
/// `(name, ImplicitFunction)` pairs.
pub fn library_arg(py: Python<'_>, shapes: &[Bound<'_, PyAny>]) -> PyResult<Vec<LibraryEntry>> {
    let mut out = Vec::with_capacity(shapes.len());
    for (i, s) in shapes.iter().enumerate() {
        if let Ok(name) = s.cast::<PyString>() {
            let name = name.to_str()?.to_string();
            let shape = py
                .detach(|| catch(|| Shape::load(&name)))
                .map_err(internal)?
                .py()?;
            out.push(LibraryEntry {
                name,
                function: shape.function,
            });
        } else if let Ok(sh) = s.cast::<PyShape>() {
            let sh = &sh.get().inner;
            out.push(LibraryEntry {
                name: sh.name.clone(),
                function: sh.function.clone(),
            });
        } else if let Ok(f) = s.cast::<PyImplicitFunction>() {
            out.push(LibraryEntry {
                name: format!("function {i}"),
                function: f.get().inner.clone(),
            });
        } else if let Ok((name, f)) = s.extract::<(String, Bound<'_, PyImplicitFunction>)>() {
            out.push(LibraryEntry {
                name,
                function: f.get().inner.clone(),
            });
        } else {
            return Err(PyTypeError::new_err(format!(
                "shapes[{i}] must be a shape name or path, a Shape, an ImplicitFunction or a \
                 (name, ImplicitFunction) pair, got {}",
                s.get_type().name()?
            )));
        }
    }
    Ok(out)
}

/// The controller's law for `model=` (`"point-mass"` or `"er1"`, as `Simulation` and scenario
/// files name the robot model). `"unicycle"`, the law's former name, still works with a
/// `DeprecationWarning`.
pub fn robot_kind_arg(py: Python<'_>, model: &str) -> PyResult<RobotKind> {
    match model {
        "point-mass" | "point_mass" => Ok(RobotKind::PointMass),
        "er1" => Ok(RobotKind::Unicycle),
        "unicycle" => {
            crate::errors::deprecated(py, "model=\"unicycle\" is deprecated: use model=\"er1\"")?;
            Ok(RobotKind::Unicycle)
        }
        _ => Err(PyValueError::new_err(format!(
            "model must be \"point-mass\" or \"er1\", got {model:?}"
        ))),
    }
}

/// `model=`, or the deprecated `robot=` with a `DeprecationWarning`; both is an error.
pub fn model_or_robot<'a>(
    py: Python<'_>,
    model: Option<&'a str>,
    robot: Option<&'a str>,
) -> PyResult<&'a str> {
    match (model, robot) {
        (Some(_), Some(_)) => Err(PyTypeError::new_err(
            "give model= only (robot= is its deprecated spelling)",
        )),
        (None, Some(r)) => {
            crate::errors::deprecated(
                py,
                "robot= is deprecated: use model= (\"point-mass\" or \"er1\")",
            )?;
            // One warning for the old spelling: robot="unicycle" was its usual value.
            Ok(if r == "unicycle" { "er1" } else { r })
        }
        (m, None) => Ok(m.unwrap_or("point-mass")),
    }
}

/// The paper's decentralised swarm controller for N robot slots, as a stepping component.
///
/// Each robot's command depends only on its own slot of the inputs (pose estimate, velocity,
/// sensed neighbours) and the broadcast function parameters. Set inputs with `set`, call
/// `do_step(t, dt)`, read outputs with `get`. The variable table (`variables`, `inputs`,
/// `outputs`, `parameters`) is fixed at construction.
#[pyclass(module = "isoswarm", name = "SwarmController")]
pub struct PySwarmController {
    /// The controller, used by one call at a time.
    pub inner: Serial<SwarmController>,
}

#[pymethods]
impl PySwarmController {
    /// `SwarmController(robots, shapes=("er1_ellipse",), *, max_neighbours=8,
    /// model="point-mass", params=None, seed=0)`.
    ///
    /// `model` is the robot model whose law the controller runs: `"point-mass"` or `"er1"`
    /// (as `Simulation` and scenario files name it; `robot=` is its deprecated spelling).
    ///
    /// `shapes` is the library the broadcast `shape` index selects from: shape names or paths,
    /// `Shape`s, `ImplicitFunction`s, or `(name, ImplicitFunction)` pairs. `params` is a dict
    /// of controller parameters in the scenario files' `[controller]` layout (`k`, `c`,
    /// `repulsion = {range = …}`, `law = "paper"`, …); missing keys keep the robot's defaults
    /// (those of `law`), unknown keys are an error. Raises `ComponentError` for invalid parameters.
    #[new]
    #[pyo3(signature = (robots, shapes = None, *, max_neighbours = 8, model = None, params = None, seed = 0, robot = None))]
    #[pyo3(
        text_signature = "(robots, shapes=None, *, max_neighbours=8, model='point-mass', params=None, seed=0)"
    )]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        robots: usize,
        shapes: Option<Vec<Bound<'_, PyAny>>>,
        max_neighbours: usize,
        model: Option<&str>,
        params: Option<&Bound<'_, PyAny>>,
        seed: u64,
        robot: Option<&str>,
    ) -> PyResult<Self> {
        let robot = model_or_robot(py, model, robot)?;
        let library = match shapes {
            Some(s) => library_arg(py, &s)?,
            None => library_arg(py, &[PyString::new(py, "er1_ellipse").into_any()])?,
        };
        let kind = robot_kind_arg(py, robot)?;
        let table: toml::Table = match params {
            Some(d) if !d.is_none() => {
                let v: serde_json::Value = from_py(d, "params")?;
                toml::Table::try_from(v)
                    .map_err(|e| PyValueError::new_err(format!("params: {e}")))?
            }
            _ => toml::Table::new(),
        };
        let mut p = ControllerParams::from_table(kind, &table)
            .map_err(|e| PyValueError::new_err(format!("params: {e}")))?;
        p.seed = seed;
        let inner = guard(|| SwarmController::new(robots, max_neighbours, p, library).py())?;
        Ok(Self {
            inner: Serial::new(inner),
        })
    }

    /// Number of robot slots.
    #[getter]
    fn robots(&self) -> usize {
        self.inner.lock().robots()
    }

    /// The robot model whose law it runs: `"point-mass"` or `"er1"`.
    #[getter]
    fn model(&self) -> &'static str {
        match self.inner.lock().params().robot {
            RobotKind::PointMass => "point-mass",
            RobotKind::Unicycle => "er1",
        }
    }

    /// Neighbours sensed per robot (K).
    #[getter]
    fn max_neighbours(&self) -> usize {
        self.inner.lock().inputs.max_neighbours
    }

    /// Simulated time (s) reached by the steps so far.
    #[getter]
    fn time(&self) -> f64 {
        self.inner.lock().time()
    }

    /// Every variable, in value-reference order.
    #[getter]
    fn variables(&self) -> Vec<PyVariable> {
        component::variables(&*self.inner.lock())
    }

    /// The input variables (set before each step).
    #[getter]
    fn inputs(&self) -> Vec<PyVariable> {
        component::with_causality(&*self.inner.lock(), &[Causality::Input])
    }

    /// The output variables (read after each step).
    #[getter]
    fn outputs(&self) -> Vec<PyVariable> {
        component::with_causality(&*self.inner.lock(), &[Causality::Output])
    }

    /// The parameters (structural, fixed and tunable).
    #[getter]
    fn parameters(&self) -> Vec<PyVariable> {
        component::with_causality(
            &*self.inner.lock(),
            &[Causality::Parameter, Causality::StructuralParameter],
        )
    }

    /// The variable with this name or value reference. Raises `ComponentError` if none.
    fn variable(&self, key: &Bound<'_, PyAny>) -> PyResult<PyVariable> {
        component::lookup(&*self.inner.lock(), key).map(|inner| PyVariable { inner })
    }

    /// Reads a variable by name or value reference: a Python scalar, or a new NumPy array
    /// shaped like the variable (1-D of `count` elements from `start` for a part).
    #[pyo3(signature = (key, start = 0, count = None))]
    fn get<'py>(
        &self,
        py: Python<'py>,
        key: &Bound<'py, PyAny>,
        start: usize,
        count: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        component::get(py, &*self.inner.lock(), key, start, count)
    }

    /// A NumPy view of an array variable: the controller's own buffer, no copy. Real arrays
    /// are float64, `active` and `trapped` bool, `neighbour_count` uint32 (`get` reads it as
    /// int64; `get_into` fills either). A view of an input (`x`, `vx`, `neighbour_dx`,
    /// `active`, …) is writable: writing into it sets the input (skipping `set`'s checks;
    /// `do_step` still rejects a non-finite pose of an active robot, and reads at most
    /// `max_neighbours` of a robot's neighbours). A view of an output (`ax`, `wheel_left`,
    /// `f`, `trapped`, …) is read-only and shows the values of the latest `do_step`. Views
    /// stay valid for the controller's life (`reset` and `restore` copy in place) and keep it
    /// alive. Do not write into a view from another thread while `do_step` runs: it releases
    /// the GIL. Raises `ComponentError` for a scalar.
    fn view<'py>(slf: Bound<'py, Self>, key: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let this = slf.borrow();
        let c = this.inner.lock();
        let v = component::lookup(&*c, key)?;
        if !v.is_array() {
            return Err(crate::errors::ComponentError::new_err(format!(
                "'{}' is a scalar: read it with get()",
                v.name
            )));
        }
        let dims = numpy::ndarray::IxDyn(&v.dims);
        let owner = slf.clone().into_any();
        macro_rules! borrow {
            ($t:ty, $buf:expr) => {{
                let view = numpy::ndarray::ArrayViewD::<$t>::from_shape(dims, $buf)
                    .map_err(|e| crate::errors::internal(format!("view of '{}': {e}", v.name)))?;
                // SAFETY: the array's base is this controller object, which owns the buffer;
                // the buffer is never reallocated while the object lives (the Python class
                // has no resize, and reset/restore copy in place). A NumPy bool is one byte
                // holding 0 or 1, as a Rust bool; a count the controller reads is clamped to
                // max_neighbours, so any u32 written into it is safe.
                unsafe { numpy::PyArrayDyn::<$t>::borrow_from_array(&view, owner) }.into_any()
            }};
        }
        let arr = match c.array_buffer(v.value_reference).py()? {
            ArrayBuffer::Real(b) => borrow!(f64, b),
            ArrayBuffer::Flags(b) => borrow!(bool, b),
            ArrayBuffer::Counts(b) => borrow!(u32, b),
        };
        if v.causality != Causality::Input {
            arr.getattr("flags")?.setattr("writeable", false)?;
        }
        Ok(arr)
    }

    /// Reads an array variable into `out` (a C-contiguous array of its dtype), allocating
    /// nothing.
    #[pyo3(signature = (key, out, start = 0))]
    fn get_into(
        &self,
        key: &Bound<'_, PyAny>,
        out: &Bound<'_, PyAny>,
        start: usize,
    ) -> PyResult<()> {
        component::get_into(&*self.inner.lock(), key, out, start)
    }

    /// Writes a variable by name or value reference: a scalar (broadcast over an array from
    /// `start`) or an array of the variable's dtype and shape. Raises `TypeError` for a wrong
    /// dtype, `ValueError` for a wrong shape, `ComponentError` for what the component refuses
    /// (an output, a non-finite input, an out-of-range value).
    #[pyo3(signature = (key, value, start = 0))]
    fn set(&self, key: &Bound<'_, PyAny>, value: &Bound<'_, PyAny>, start: usize) -> PyResult<()> {
        component::set(&mut *self.inner.lock(), key, value, start)
    }

    /// Sets several variables at once: `set_many({"x": xs, "y": ys, …})`.
    fn set_many(&self, values: &Bound<'_, pyo3::types::PyDict>) -> PyResult<()> {
        let mut c = self.inner.lock();
        for (k, v) in values.iter() {
            component::set(&mut *c, &k, &v, 0)?;
        }
        Ok(())
    }

    /// Advances from `t` to `t + dt` (s): computes every active robot's command from the
    /// inputs. The GIL is released. Raises `ComponentError` for a bad `dt` or a non-finite
    /// input of an active robot.
    fn do_step(&self, py: Python<'_>, t: f64, dt: f64) -> PyResult<()> {
        let mut guard = self.inner.lock();
        let c = &mut *guard;
        py.detach(|| catch(|| c.do_step(t, dt)))
            .map_err(internal)?
            .py()
    }

    /// Back to the state right after construction.
    fn reset(&self) {
        self.inner.lock().reset();
    }

    /// The whole state as bytes (restorable with `restore`, also in another process).
    fn snapshot<'py>(&self, py: Python<'py>) -> Bound<'py, PyBytes> {
        PyBytes::new(py, &self.inner.lock().snapshot())
    }

    /// Restores a state from `snapshot`. Raises `ComponentError` if it does not fit.
    fn restore(&self, state: &[u8]) -> PyResult<()> {
        guard(|| self.inner.lock().restore(state).py())
    }

    /// Switches to library shape `shape` (index or name) under `transform` (a `Similarity`,
    /// a `(tx, ty, rotation, scale)` tuple or `None`): a broadcast of new parameters.
    #[pyo3(signature = (shape, transform = None))]
    fn select(
        &self,
        shape: &Bound<'_, PyAny>,
        transform: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<()> {
        let index = match shape.cast::<PyString>() {
            Ok(name) => {
                let name = name.to_str()?;
                let found = self
                    .inner
                    .lock()
                    .library()
                    .iter()
                    .position(|e| e.name == name);
                found.ok_or_else(|| {
                    crate::errors::ComponentError::new_err(format!(
                        "no shape '{name}' in the library ({})",
                        self.library().join(", ")
                    ))
                })? as i64
            }
            Err(_) => shape.extract::<i64>().map_err(|_| {
                PyTypeError::new_err("shape must be a library index (int) or name (str)")
            })?,
        };
        let t = similarity_arg(transform)?;
        self.inner.lock().select(index, t).py()
    }

    /// Broadcasts an arbitrary function (shape frame; the current transform still applies).
    fn set_function(&self, function: &Bound<'_, PyImplicitFunction>) {
        self.inner.lock().set_function(function.get().inner.clone());
    }

    /// Names of the library shapes, in index order.
    #[getter]
    fn library(&self) -> Vec<String> {
        self.inner
            .lock()
            .library()
            .iter()
            .map(|e| e.name.clone())
            .collect()
    }

    /// Index of the selected library shape (−1 while a custom function is broadcast).
    #[getter]
    fn shape_index(&self) -> i64 {
        self.inner.lock().shape_index()
    }

    /// The formation transform.
    #[getter]
    fn transform(&self) -> PySimilarity {
        PySimilarity {
            inner: self.inner.lock().transform(),
        }
    }

    /// The function the robots currently descend (library shape or custom, transformed).
    #[getter]
    fn function(&self) -> PyImplicitFunction {
        PyImplicitFunction::wrap(self.inner.lock().function().clone(), None)
    }

    /// The controller parameters as a dict (the `[controller]` layout of scenario files).
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        to_py(py, self.inner.lock().params())
    }

    /// Replaces the parameters (a broadcast of new gains): a dict like `params`, merged over
    /// the defaults. The robot kind and seed cannot change.
    fn set_params(&self, params: &Bound<'_, PyAny>) -> PyResult<()> {
        let mut p: ControllerParams = from_py(params, "params")?;
        let mut c = self.inner.lock();
        p.robot = c.params().robot;
        p.seed = c.params().seed;
        c.set_params(p).py()
    }

    /// Commanded wheel rim speeds `(robots, 2)` (left, right) of the last step, m/s.
    #[getter]
    fn wheel_speeds<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        let c = self.inner.lock();
        let o = &c.outputs;
        let flat: Vec<f64> = o
            .wheel_left
            .iter()
            .zip(&o.wheel_right)
            .flat_map(|(l, r)| [*l, *r])
            .collect();
        numpy::PyArrayMethods::reshape(&PyArray1::from_vec(py, flat), [o.len(), 2])
    }

    fn __repr__(&self) -> String {
        let (robots, t) = {
            let c = self.inner.lock();
            (c.robots(), c.time())
        };
        format!(
            "SwarmController(robots={robots}, library={:?}, t={t})",
            self.library()
        )
    }
}
