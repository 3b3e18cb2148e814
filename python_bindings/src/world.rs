//! `World`, the Python face of the ER1 world component ([`isoswarm_world::component`]).

pub use isoswarm_world::component::WorldComponent;

mod py {
    use isoswarm_core::Component;
    use isoswarm_core::component::Causality;
    use isoswarm_core::scenario::Scenario;
    use isoswarm_world::{Arena, RobotPose, WorldConfig};
    use pyo3::exceptions::PyValueError;
    use pyo3::prelude::*;
    use pyo3::types::PyBytes;

    use super::WorldComponent;
    use crate::component::{self, PyVariable};
    use crate::convert::matrix_arg;
    use crate::errors::{PyResultExt, catch, internal};
    use crate::serial::Serial;
    use crate::sim::apply_overrides;

    /// The ER1 world (rapier2d) as a stepping component with a fixed number of robot slots.
    ///
    /// Inputs: `wheel_left`, `wheel_right` (rim speeds, m/s) and `force_x`, `force_y` (N,
    /// world frame, held over the step: a gust or a push). Outputs: what each robot senses,
    /// named like the controller's inputs (`active`, `x`, `y`, `theta`, `vx`, `vy`, `omega`,
    /// `neighbour_count`, `neighbour_dx`, `neighbour_dy`), and the ground truth (`true_x` …).
    /// `do_step(t, dt)` runs `dt / physics_dt` physics steps.
    #[pyclass(module = "isoswarm", name = "World")]
    pub struct PyWorld {
        /// The world, used by one call at a time.
        pub inner: Serial<WorldComponent>,
    }

    #[pymethods]
    impl PyWorld {
        /// `World(poses, *, arena=12.0, physics_hz=60.0, sensing_range=2.0, max_neighbours=8,
        /// seed=0, solver_iterations=4)`: ER1s at `poses` `(N, 3)` (x, y, heading), inside walls
        /// at `±arena` m (or `(min_x, min_y, max_x, max_y)`); `solver_iterations` is rapier's
        /// contact solver iterations per physics step.
        #[new]
        #[pyo3(signature = (poses, *, arena = None, physics_hz = 60.0, sensing_range = 2.0, max_neighbours = 8, seed = 0, solver_iterations = 4))]
        fn new(
            poses: &Bound<'_, PyAny>,
            arena: Option<&Bound<'_, PyAny>>,
            physics_hz: f64,
            sensing_range: f64,
            max_neighbours: usize,
            seed: u64,
            solver_iterations: i64,
        ) -> PyResult<Self> {
            let p = matrix_arg(poses, "poses", &[3])?;
            let poses: Vec<RobotPose> = p
                .as_array()
                .rows()
                .into_iter()
                .map(|r| RobotPose::new(r[0], r[1], r[2]))
                .collect();
            let (min_x, min_y, max_x, max_y) = match arena {
                None => (-12.0, -12.0, 12.0, 12.0),
                Some(a) => match a.extract::<f64>() {
                    Ok(h) => (-h, -h, h, h),
                    Err(_) => a.extract::<(f64, f64, f64, f64)>().map_err(|_| {
                        PyValueError::new_err(
                            "arena must be a half-width (m) or (min_x, min_y, max_x, max_y)",
                        )
                    })?,
                },
            };
            // The rate as given (the world checks its step too, as 1/dt).
            isoswarm_core::limits::check_rate("physics_hz", physics_hz)
                .map_err(PyValueError::new_err)?;
            isoswarm_core::limits::check_solver_iterations(solver_iterations)
                .map_err(|e| PyValueError::new_err(format!("solver_iterations {e}")))?;
            let mut config = WorldConfig {
                dt: 1.0 / physics_hz,
                arena: Arena {
                    min_x,
                    min_y,
                    max_x,
                    max_y,
                },
                seed,
                solver_iterations: solver_iterations as usize,
                ..WorldConfig::default()
            };
            config.sensing.range = sensing_range;
            config.sensing.max_neighbours = max_neighbours;
            let inner = WorldComponent::new(config, &poses).py()?;
            Ok(Self {
                inner: Serial::new(inner),
            })
        }

        /// The world of a shipped scenario or scenario file (arena, obstacles, sensing,
        /// odometry, physics rate, initial poses), with the command line's overrides.
        #[staticmethod]
        #[pyo3(signature = (scenario = None, *, seed = None, robots = None))]
        fn from_scenario(
            scenario: Option<std::path::PathBuf>,
            seed: Option<u64>,
            robots: Option<usize>,
        ) -> PyResult<Self> {
            let name = scenario
                .map(|p| p.to_string_lossy().into_owned())
                .unwrap_or_else(|| "grasp".to_string());
            let mut s = Scenario::load(&name).py()?;
            apply_overrides(&mut s, seed, robots, None)?;
            let inner = WorldComponent::from_scenario(&s).py()?;
            Ok(Self {
                inner: Serial::new(inner),
            })
        }

        /// Number of robot slots.
        #[getter]
        fn robots(&self) -> usize {
            self.inner.lock().robots()
        }
        /// Neighbours sensed per robot (K).
        #[getter]
        fn max_neighbours(&self) -> usize {
            self.inner.lock().frame.max_neighbours
        }
        /// Physics step (s).
        #[getter]
        fn physics_dt(&self) -> f64 {
            self.inner.lock().physics_dt()
        }
        /// Simulated time (s).
        #[getter]
        fn time(&self) -> f64 {
            self.inner.lock().time()
        }
        /// Every variable, in value-reference order.
        #[getter]
        fn variables(&self) -> Vec<PyVariable> {
            component::variables(&*self.inner.lock())
        }
        /// The input variables.
        #[getter]
        fn inputs(&self) -> Vec<PyVariable> {
            component::with_causality(&*self.inner.lock(), &[Causality::Input])
        }
        /// The output variables.
        #[getter]
        fn outputs(&self) -> Vec<PyVariable> {
            component::with_causality(&*self.inner.lock(), &[Causality::Output])
        }
        /// The parameters.
        #[getter]
        fn parameters(&self) -> Vec<PyVariable> {
            component::with_causality(
                &*self.inner.lock(),
                &[Causality::Parameter, Causality::StructuralParameter],
            )
        }
        /// The variable with this name or value reference.
        fn variable(&self, key: &Bound<'_, PyAny>) -> PyResult<PyVariable> {
            component::lookup(&*self.inner.lock(), key).map(|inner| PyVariable { inner })
        }
        /// Reads a variable (see `SwarmController.get`).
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
        /// Reads a variable into `out` without allocating.
        #[pyo3(signature = (key, out, start = 0))]
        fn get_into(
            &self,
            key: &Bound<'_, PyAny>,
            out: &Bound<'_, PyAny>,
            start: usize,
        ) -> PyResult<()> {
            component::get_into(&*self.inner.lock(), key, out, start)
        }
        /// Writes a variable (see `SwarmController.set`).
        #[pyo3(signature = (key, value, start = 0))]
        fn set(
            &self,
            key: &Bound<'_, PyAny>,
            value: &Bound<'_, PyAny>,
            start: usize,
        ) -> PyResult<()> {
            component::set(&mut *self.inner.lock(), key, value, start)
        }
        /// Sets several variables at once.
        fn set_many(&self, values: &Bound<'_, pyo3::types::PyDict>) -> PyResult<()> {
            let mut c = self.inner.lock();
            for (k, v) in values.iter() {
                component::set(&mut *c, &k, &v, 0)?;
            }
            Ok(())
        }
        /// Advances from `t` to `t + dt` (s), a whole number of physics steps, then senses.
        /// The GIL is released. Raises `ComponentError` for a bad `dt` or a quarantined
        /// (non-finite) robot, which is then inactive while the rest keep going.
        fn do_step(&self, py: Python<'_>, t: f64, dt: f64) -> PyResult<()> {
            let mut guard = self.inner.lock();
            let c = &mut *guard;
            py.detach(|| catch(|| c.do_step(t, dt)))
                .map_err(internal)?
                .py()
        }
        /// Back to the initial poses at rest, commands and forces zero.
        fn reset(&self) {
            self.inner.lock().reset();
        }
        /// The whole world state as bytes: the rapier bodies, contacts and broad phase, every
        /// robot's odometry, both noise generators, the held inputs, the sensed outputs and the
        /// time. `restore` of these bytes (in this world, or in another `World` built with the
        /// same arguments, also in another process of the same build) continues bit for bit
        /// as this world would: an orchestrator rolls back with it.
        fn snapshot<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyBytes>> {
            let bytes = catch(|| self.inner.lock().snapshot()).map_err(internal)?;
            Ok(PyBytes::new(py, &bytes))
        }
        /// Restores a state from `snapshot`. Raises `ComponentError`, and leaves the world as
        /// it was, for bytes that are not a world snapshot or are one of a world with another
        /// robot count, neighbour count or configuration.
        fn restore(&self, state: &[u8]) -> PyResult<()> {
            let mut guard = self.inner.lock();
            let c = &mut *guard;
            catch(|| c.restore(state)).map_err(internal)?.py()
        }
        fn __repr__(&self) -> String {
            let c = self.inner.lock();
            format!("World(robots={}, t={})", c.robots(), c.time())
        }
    }
}

pub use py::PyWorld;
