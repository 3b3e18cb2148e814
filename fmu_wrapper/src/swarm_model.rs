//! The swarm FMU's component: the controller and the ER1 world coupled inside, stepped by the
//! core's fixed-step master ([`Runner`] over an [`Er1Plant`]) — the same master, plant and
//! metrics as `isoswarm run` of the same scenario, so the FMU and a native run are one
//! computation.
//!
//! The scenario (arena, start region, sensing, odometry, gains, rates, δ) is
//! `resources/scenario.toml` ([`SWARM_SCENARIO`] when packaged), with the packaged robot count
//! and neighbour count; its schedule is replaced by the `shape` and `transform.*` inputs: a
//! change of either before a controller period starts a new phase at that period, as a
//! scenario's `[[schedule]]` entry at that time would.
//!
//! Rates: the controller runs at `controller_hz` and the physics at `physics_hz` (a whole
//! number of physics steps per controller period). A communication step must be a whole
//! number of controller periods. `solver_iterations` is rapier's contact solver iterations in
//! each physics step (the scenario's `[rates] solver_iterations`, 4 by default).

use std::path::Path;

use isoswarm_core::component::{
    Causality, Component, ValueType, Variability, Variable, VariableTable, check_access,
};
use isoswarm_core::implicit::Similarity;
use isoswarm_core::metrics::StepMetrics;
use isoswarm_core::scenario::{Overrides, RobotModel, Scenario};
use isoswarm_core::sealed;
use isoswarm_core::sim::{Phase, RunProgress, Runner};
use isoswarm_core::{ComponentError, LibraryEntry, SwarmController};
use isoswarm_world::run::er1_runner_over;
use isoswarm_world::{Er1Params, Er1Plant, PhysicsWorld};
use serde::{Deserialize, Serialize};

use crate::config::FmuConfig;
use crate::error::FmuError;

/// The shipped scenario the swarm FMU is packaged with: ER1s with the gains tuned for them.
pub const SWARM_SCENARIO: &str = "grasp";

/// Name of the scenario file inside `resources/`.
pub const SCENARIO_FILE: &str = "scenario.toml";

/// Version of the swarm snapshot layout.
const STATE_TAG: [u8; 4] = *b"ISSW";
const STATE_FORMAT: u32 = 2;

/// The scenario of an FMU of `config`: `base` with the packaged robot and neighbour counts,
/// no schedule (the inputs are the schedule). More robots than `base` was drawn for keep its
/// density: the start region and the arena grow about their centres, as `isoswarm run
/// --robots` does.
pub fn scenario_for(base: &Scenario, config: &FmuConfig) -> Result<Scenario, FmuError> {
    let mut s = base.clone();
    if s.robots.model != RobotModel::Er1 {
        return Err(FmuError::Config(format!(
            "scenario {}: the swarm FMU simulates ER1 robots, [robots] model must be \"er1\"",
            s.name
        )));
    }
    // The robot count means what `isoswarm run --robots` means.
    s.apply(&Overrides {
        robots: Some(config.robots),
        ..Overrides::default()
    })?;
    s.sensing.max_neighbours = config.max_neighbours;
    s.schedule.clear();
    Ok(s)
}

/// The base scenario: `resources/scenario.toml`, or the shipped [`SWARM_SCENARIO`].
pub fn base_scenario(resources: Option<&Path>) -> Result<Scenario, FmuError> {
    match resources.map(|d| d.join(SCENARIO_FILE)) {
        Some(p) if p.exists() => {
            let text = isoswarm_core::limits::read_text(&p).map_err(|source| FmuError::Io {
                path: p.display().to_string(),
                source,
            })?;
            Ok(Scenario::from_toml_str(&text, &p.display().to_string())?)
        }
        _ => Ok(Scenario::builtin(SWARM_SCENARIO)?),
    }
}

/// The master of a scenario over `library` with an empty schedule: the inputs are the schedule.
fn runner(s: &Scenario, library: Vec<LibraryEntry>) -> Result<Runner<Er1Plant>, ComponentError> {
    er1_runner_over(s, Er1Params::default(), library, Vec::new())
        .map_err(|e| ComponentError::Plant(e.to_string()))
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Binding {
    Robots,
    MaxNeighbours,
    Seed,
    ControllerHz,
    PhysicsHz,
    Delta,
    /// A tunable controller parameter: the inner controller's value reference.
    Gain(u32),
    Shape,
    Transform(usize),
    Active,
    Pose(usize),
    Metric(usize),
    SolverIterations,
}

const TRANSFORM: &[(&str, Option<&str>, f64, &str)] = &[
    ("transform.x", Some("m"), 0.0, "formation translation x"),
    ("transform.y", Some("m"), 0.0, "formation translation y"),
    (
        "transform.rotation",
        Some("rad"),
        0.0,
        "formation rotation about the shape origin",
    ),
    ("transform.scale", None, 1.0, "formation scale factor (> 0)"),
];

const POSES: &[(&str, &str, &str)] = &[
    ("x", "m", "true axle-centre x, world frame"),
    ("y", "m", "true axle-centre y, world frame"),
    ("theta", "rad", "true heading"),
    ("vx", "m/s", "true velocity x"),
    ("vy", "m/s", "true velocity y"),
];

const METRICS: &[(&str, Option<&str>, &str)] = &[
    (
        "fraction_converged",
        None,
        "fraction of active robots within delta of the curve (ground truth)",
    ),
    (
        "mean_distance",
        Some("m"),
        "mean distance of the active robots to the curve",
    ),
    (
        "max_distance",
        Some("m"),
        "largest distance of an active robot to the curve",
    ),
    (
        "energy",
        Some("m2"),
        "E = 1/2 sum f^2 at the true positions, eq. (4)",
    ),
];

fn metric(m: &StepMetrics, i: usize) -> f64 {
    [m.fraction_within, m.mean_distance, m.max_distance, m.energy][i]
}

/// What [`Component::snapshot`] writes for the swarm.
#[derive(Serialize, Deserialize)]
struct SwarmState {
    seed: u64,
    controller_hz: f64,
    physics_hz: f64,
    delta: f64,
    controller: Vec<u8>,
    world: Vec<u8>,
    phases: Vec<Phase>,
    progress: RunProgress,
    shape: i64,
    transform: Similarity,
}

/// Controller and ER1 world coupled inside (a [`Component`]).
pub struct SwarmModel {
    runner: Runner<Er1Plant>,
    /// The scenario with the packaged counts and the parameters set so far.
    scenario: Scenario,
    /// The scenario as instantiated (for reset).
    initial: Scenario,
    library: Vec<LibraryEntry>,
    table: VariableTable,
    bindings: Vec<Binding>,
    shape: i64,
    transform: Similarity,
    metrics: StepMetrics,
}

impl SwarmModel {
    /// The swarm of `config` on the scenario `base` (see [`scenario_for`]).
    pub fn new(
        config: &FmuConfig,
        base: &Scenario,
        library: Vec<LibraryEntry>,
    ) -> Result<Self, FmuError> {
        let scenario = scenario_for(base, config)?;
        let mut runner = runner(&scenario, library.clone())?;
        let (table, bindings) = build_table(&scenario, &runner.controller, &library);
        let metrics = runner.measure();
        Ok(Self {
            runner,
            initial: scenario.clone(),
            scenario,
            library,
            table,
            bindings,
            shape: 0,
            transform: Similarity::IDENTITY,
            metrics,
        })
    }

    /// The master inside (its plant is the world, its controller the swarm's).
    pub fn runner(&self) -> &Runner<Er1Plant> {
        &self.runner
    }

    /// The scenario being simulated (its schedule is empty: the inputs are the schedule).
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// Metrics as of the last step (before the first: of the initial poses against shape 0).
    pub fn metrics(&self) -> &StepMetrics {
        &self.metrics
    }

    fn binding(&self, vr: u32) -> Result<(&Variable, Binding), ComponentError> {
        let i = self.table.index_of(vr)?;
        Ok((&self.table.variables()[i], self.bindings[i]))
    }

    /// Rebuilds the master for a changed fixed parameter, keeping the gains set so far.
    fn rebuild(&mut self, mut s: Scenario) -> Result<(), ComponentError> {
        s.controller = *self.runner.controller.params();
        s.controller.seed = s.seed;
        check_rates(&s)?;
        let mut r = runner(&s, self.library.clone())?;
        self.metrics = r.measure();
        self.runner = r;
        self.scenario = s;
        Ok(())
    }
}

fn build_table(
    s: &Scenario,
    ctrl: &SwarmController,
    library: &[LibraryEntry],
) -> (VariableTable, Vec<Binding>) {
    let n = s.robot_count();
    let mut vars = Vec::new();
    let mut bind = Vec::new();
    let mut add = |name: &str,
                   c: Causality,
                   v: Variability,
                   t: ValueType,
                   unit: Option<&str>,
                   start: f64,
                   desc: String,
                   array: bool,
                   b: Binding| {
        vars.push(Variable {
            name: name.into(),
            value_reference: 0,
            causality: c,
            variability: v,
            value_type: t,
            unit: unit.map(str::to_string),
            start,
            description: desc,
            dims: if array { vec![n] } else { Vec::new() },
            dim_names: if array {
                vec!["robots".into()]
            } else {
                Vec::new()
            },
        });
        bind.push(b);
    };
    use Causality::*;
    use ValueType::*;
    use Variability::*;
    add(
        "robots",
        StructuralParameter,
        Fixed,
        Integer,
        None,
        n as f64,
        "number of ER1 robots (fixed when the FMU is packaged: isoswarm fmu --robots N)".into(),
        false,
        Binding::Robots,
    );
    add(
        "max_neighbours",
        StructuralParameter,
        Fixed,
        Integer,
        None,
        s.sensing.max_neighbours as f64,
        "neighbours each robot senses within R (K)".into(),
        false,
        Binding::MaxNeighbours,
    );
    add(
        "seed",
        Parameter,
        Fixed,
        Integer,
        None,
        s.seed as f64,
        "seed of the initial poses, the sensing and odometry noise and the escape RNG".into(),
        false,
        Binding::Seed,
    );
    add(
        "controller_hz",
        Parameter,
        Fixed,
        Real,
        Some("Hz"),
        s.rates.controller_hz,
        "controller rate; a communication step is a whole number of its periods".into(),
        false,
        Binding::ControllerHz,
    );
    add(
        "physics_hz",
        Parameter,
        Fixed,
        Real,
        Some("Hz"),
        s.rates.physics_hz,
        "physics rate, a whole multiple of controller_hz".into(),
        false,
        Binding::PhysicsHz,
    );
    add(
        "delta",
        Parameter,
        Fixed,
        Real,
        Some("m"),
        s.metrics.delta,
        "a robot within delta of the curve counts as converged".into(),
        false,
        Binding::Delta,
    );
    for v in ctrl.table().variables() {
        if v.causality == Causality::Parameter && v.variability == Variability::Tunable {
            let mut g = v.clone();
            g.description = format!("controller: {}", v.description);
            let start = g.start;
            add(
                &g.name,
                Parameter,
                Tunable,
                g.value_type,
                g.unit.as_deref(),
                start,
                g.description.clone(),
                false,
                Binding::Gain(v.value_reference),
            );
        }
    }
    add(
        "shape",
        Input,
        Discrete,
        Integer,
        None,
        0.0,
        format!(
            "index of the broadcast shape: {}",
            library
                .iter()
                .enumerate()
                .map(|(i, e)| format!("{i} = {}", e.name))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        false,
        Binding::Shape,
    );
    for (i, (name, unit, start, desc)) in TRANSFORM.iter().enumerate() {
        add(
            name,
            Input,
            Discrete,
            Real,
            *unit,
            *start,
            (*desc).into(),
            false,
            Binding::Transform(i),
        );
    }
    add(
        "active",
        Output,
        Discrete,
        Boolean,
        None,
        1.0,
        "whether the robot is simulated (false once quarantined)".into(),
        true,
        Binding::Active,
    );
    for (i, (name, unit, desc)) in POSES.iter().enumerate() {
        add(
            name,
            Output,
            Continuous,
            Real,
            Some(unit),
            0.0,
            (*desc).into(),
            true,
            Binding::Pose(i),
        );
    }
    for (i, (name, unit, desc)) in METRICS.iter().enumerate() {
        add(
            name,
            Output,
            Discrete,
            Real,
            *unit,
            0.0,
            (*desc).into(),
            false,
            Binding::Metric(i),
        );
    }
    // Last in the table, so that every earlier value reference is what it was.
    add(
        "solver_iterations",
        Parameter,
        Fixed,
        Integer,
        None,
        s.rates.solver_iterations as f64,
        "rapier's contact solver iterations per physics step (fewer: faster in crowds)".into(),
        false,
        Binding::SolverIterations,
    );
    (VariableTable::new(vars), bind)
}

/// The scenario's own rule: physics_hz a whole multiple of controller_hz.
fn check_rates(s: &Scenario) -> Result<(), ComponentError> {
    let r = s.rates;
    // The limits every face shares: each rate, and the physics steps per controller period.
    isoswarm_core::limits::check_rates(r.controller_hz, r.physics_hz)
        .map_err(|e| invalid("physics_hz", e))?;
    let ratio = r.physics_hz / r.controller_hz;
    if !(ratio.round() >= 1.0 && (ratio - ratio.round()).abs() <= 1e-9 * ratio) {
        return Err(invalid(
            "physics_hz",
            format!(
                "{} Hz must be a whole multiple of controller_hz ({} Hz)",
                r.physics_hz, r.controller_hz
            ),
        ));
    }
    Ok(())
}

fn invalid(name: &str, message: String) -> ComponentError {
    ComponentError::InvalidValue {
        name: name.into(),
        message,
    }
}

impl Component for SwarmModel {
    fn table(&self) -> &VariableTable {
        &self.table
    }

    fn get_real(&self, vr: u32, start: usize, out: &mut [f64]) -> Result<(), ComponentError> {
        let (var, b) = self.binding(vr)?;
        check_access(var, ValueType::Real, start, out.len())?;
        let end = start + out.len();
        match b {
            Binding::ControllerHz => out[0] = self.scenario.rates.controller_hz,
            Binding::PhysicsHz => out[0] = self.scenario.rates.physics_hz,
            Binding::Delta => out[0] = self.scenario.metrics.delta,
            Binding::Gain(ivr) => self.runner.controller.get_real(ivr, start, out)?,
            Binding::Transform(i) => {
                let t = self.transform;
                out[0] = [t.tx, t.ty, t.rotation, t.scale][i];
            }
            Binding::Pose(i) => {
                let k = self.runner.plant.world.true_poses();
                out.copy_from_slice(&[&k.x, &k.y, &k.theta, &k.vx, &k.vy][i][start..end]);
            }
            Binding::Metric(i) => out[0] = metric(&self.metrics, i),
            _ => unreachable!("check_access guarantees a real variable"),
        }
        Ok(())
    }

    fn set_real(&mut self, vr: u32, start: usize, values: &[f64]) -> Result<(), ComponentError> {
        let (var, b) = self.binding(vr)?;
        check_access(var, ValueType::Real, start, values.len())?;
        let name = var.name.clone();
        let v = values[0];
        if !v.is_finite() {
            return Err(invalid(&name, format!("{v} is not finite")));
        }
        match b {
            Binding::ControllerHz | Binding::PhysicsHz | Binding::Delta => {
                if v <= 0.0 {
                    return Err(invalid(&name, format!("{v} must be > 0")));
                }
                let mut s = self.scenario.clone();
                match b {
                    Binding::ControllerHz => s.rates.controller_hz = v,
                    Binding::PhysicsHz => s.rates.physics_hz = v,
                    _ => s.metrics.delta = v,
                }
                self.rebuild(s)
            }
            Binding::Gain(ivr) => self.runner.controller.set_real(ivr, start, values),
            Binding::Transform(i) => {
                if i == 3 && v <= 0.0 {
                    return Err(invalid(&name, format!("{v} must be > 0")));
                }
                let t = &mut self.transform;
                *[&mut t.tx, &mut t.ty, &mut t.rotation, &mut t.scale][i] = v;
                Ok(())
            }
            _ => Err(ComponentError::NotSettable {
                name,
                causality: var.causality.as_str(),
            }),
        }
    }

    fn get_integer(&self, vr: u32, start: usize, out: &mut [i64]) -> Result<(), ComponentError> {
        let (var, b) = self.binding(vr)?;
        check_access(var, ValueType::Integer, start, out.len())?;
        out[0] = match b {
            Binding::Robots => self.scenario.robot_count() as i64,
            Binding::MaxNeighbours => self.scenario.sensing.max_neighbours as i64,
            Binding::Seed => self.scenario.seed as i64,
            Binding::SolverIterations => i64::from(self.scenario.rates.solver_iterations),
            Binding::Shape => self.shape,
            Binding::Gain(ivr) => return self.runner.controller.get_integer(ivr, start, out),
            _ => unreachable!("check_access guarantees an integer variable"),
        };
        Ok(())
    }

    fn set_integer(&mut self, vr: u32, start: usize, values: &[i64]) -> Result<(), ComponentError> {
        let (var, b) = self.binding(vr)?;
        check_access(var, ValueType::Integer, start, values.len())?;
        let name = var.name.clone();
        let v = values[0];
        match b {
            Binding::Seed => {
                let seed = u64::try_from(v).map_err(|_| invalid(&name, format!("{v} < 0")))?;
                if seed != self.scenario.seed {
                    let mut s = self.scenario.clone();
                    s.seed = seed;
                    self.rebuild(s)?;
                }
                Ok(())
            }
            Binding::SolverIterations => {
                isoswarm_core::limits::check_solver_iterations(v).map_err(|e| invalid(&name, e))?;
                if v != i64::from(self.scenario.rates.solver_iterations) {
                    let mut s = self.scenario.clone();
                    s.rates.solver_iterations = v as u32;
                    self.rebuild(s)?;
                }
                Ok(())
            }
            Binding::Shape => {
                if v < 0 || v as usize >= self.library.len() {
                    return Err(invalid(
                        &name,
                        format!(
                            "{v} is not a shape index (0..{} for {})",
                            self.library.len(),
                            self.library
                                .iter()
                                .map(|e| e.name.as_str())
                                .collect::<Vec<_>>()
                                .join(", ")
                        ),
                    ));
                }
                self.shape = v;
                Ok(())
            }
            Binding::Gain(ivr) => self.runner.controller.set_integer(ivr, start, values),
            Binding::Robots | Binding::MaxNeighbours => {
                let current = if b == Binding::Robots {
                    self.scenario.robot_count()
                } else {
                    self.scenario.sensing.max_neighbours
                };
                if v == current as i64 {
                    return Ok(());
                }
                Err(invalid(
                    &name,
                    format!(
                        "{v}: it is fixed at {current} when the FMU is packaged \
                         (isoswarm fmu --robots N)"
                    ),
                ))
            }
            _ => Err(ComponentError::NotSettable {
                name,
                causality: var.causality.as_str(),
            }),
        }
    }

    fn get_boolean(&self, vr: u32, start: usize, out: &mut [bool]) -> Result<(), ComponentError> {
        let (var, b) = self.binding(vr)?;
        check_access(var, ValueType::Boolean, start, out.len())?;
        match b {
            Binding::Active => {
                let w = &self.runner.plant.world;
                for (k, o) in out.iter_mut().enumerate() {
                    *o = w.is_active(isoswarm_world::RobotId((start + k) as u32));
                }
            }
            Binding::Gain(ivr) => self.runner.controller.get_boolean(ivr, start, out)?,
            _ => unreachable!("check_access guarantees a boolean variable"),
        }
        Ok(())
    }

    fn set_boolean(
        &mut self,
        vr: u32,
        start: usize,
        values: &[bool],
    ) -> Result<(), ComponentError> {
        let (var, b) = self.binding(vr)?;
        check_access(var, ValueType::Boolean, start, values.len())?;
        match b {
            Binding::Gain(ivr) => self.runner.controller.set_boolean(ivr, start, values),
            _ => Err(ComponentError::NotSettable {
                name: var.name.clone(),
                causality: var.causality.as_str(),
            }),
        }
    }

    /// `dt / control_dt` controller periods (a whole number) of the master: each senses,
    /// controls, runs the physics substeps and measures. A shape or transform input that
    /// differs from the running phase starts a new phase at the first of them.
    fn do_step(&mut self, t: f64, dt: f64) -> Result<(), ComponentError> {
        if !(t.is_finite() && dt.is_finite() && dt > 0.0) {
            return Err(ComponentError::InvalidStep(format!(
                "t = {t} must be finite and dt = {dt} finite and > 0"
            )));
        }
        let h = self.runner.settings.control_dt;
        isoswarm_core::limits::check_steps_per_call(dt, h, "controller period")
            .map_err(ComponentError::InvalidStep)?;
        let periods = (dt / h).round();
        if periods < 1.0 || (periods * h - dt).abs() > 1e-9 * dt.max(1.0) {
            return Err(ComponentError::InvalidStep(format!(
                "dt = {dt} s is not a whole multiple of the controller period {h} s \
                 (controller_hz = {})",
                self.scenario.rates.controller_hz
            )));
        }
        let now = self.runner.time();
        let current = self.runner.phases.last();
        if current.is_none_or(|p| p.index != self.shape || p.transform != self.transform) {
            if let Some(p) = self.runner.phases.last_mut() {
                p.end = now;
            }
            self.runner.phases.push(Phase {
                name: self.library[self.shape as usize].name.clone(),
                index: self.shape,
                transform: self.transform,
                start: now,
                end: f64::INFINITY,
            });
        }
        for _ in 0..periods as usize {
            self.metrics = self.runner.step()?.metrics;
        }
        Ok(())
    }

    fn reset(&mut self) {
        // The initial scenario built the first master: it builds again.
        let s = self.initial.clone();
        if let Ok(mut r) = runner(&s, self.library.clone()) {
            self.metrics = r.measure();
            self.runner = r;
            self.scenario = s;
        }
        self.shape = 0;
        self.transform = Similarity::IDENTITY;
    }

    fn snapshot(&self) -> Vec<u8> {
        let s = SwarmState {
            seed: self.scenario.seed,
            controller_hz: self.scenario.rates.controller_hz,
            physics_hz: self.scenario.rates.physics_hz,
            delta: self.scenario.metrics.delta,
            controller: self.runner.controller.snapshot(),
            world: self.runner.plant.world.snapshot(),
            phases: self.runner.phases.clone(),
            progress: self.runner.progress(),
            shape: self.shape,
            transform: self.transform,
        };
        let out = postcard::to_extend(&s, sealed::begin(STATE_TAG, STATE_FORMAT))
            .expect("the swarm state is always serialisable");
        sealed::finish(out)
    }

    /// Restores a snapshot of a swarm FMU of the same robot count (any seed or rates: the
    /// master is rebuilt for them first); on error nothing changes.
    fn restore(&mut self, bytes: &[u8]) -> Result<(), ComponentError> {
        let bad = ComponentError::BadSnapshot;
        let body = sealed::open(STATE_TAG, STATE_FORMAT, "swarm", bytes).map_err(bad)?;
        let st: SwarmState = postcard::from_bytes(body).map_err(|e| {
            bad(format!(
                "{} bytes are not a swarm snapshot: {e}",
                bytes.len()
            ))
        })?;
        if st.shape < 0 || st.shape as usize >= self.library.len() {
            return Err(bad(format!("shape index {} out of range", st.shape)));
        }
        if st
            .phases
            .iter()
            .any(|p| p.index < 0 || p.index as usize >= self.library.len())
        {
            return Err(bad("a phase names a shape outside the library".into()));
        }
        let mut s = self.scenario.clone();
        s.seed = st.seed;
        s.rates.controller_hz = st.controller_hz;
        s.rates.physics_hz = st.physics_hz;
        s.metrics.delta = st.delta;
        s.controller.seed = st.seed;
        let world = PhysicsWorld::from_snapshot(&st.world).map_err(|e| bad(e.to_string()))?;
        // The world's configuration carries its solver iterations (within the world's limits).
        s.rates.solver_iterations = world.config().solver_iterations as u32;
        // A fresh master of the snapshot's parameters takes the state; swapped in on success.
        let mut r = runner(&s, self.library.clone()).map_err(|e| bad(e.to_string()))?;
        if world.slot_count() != r.plant.world.slot_count() {
            return Err(bad(format!(
                "the snapshot has {} robots, this swarm {}",
                world.slot_count(),
                r.plant.world.slot_count()
            )));
        }
        if world.config() != r.plant.world.config() {
            return Err(bad(
                "the snapshot's world has another configuration (arena, sensing, odometry \
                 or physics rate) than this swarm's"
                    .into(),
            ));
        }
        r.controller.restore(&st.controller)?;
        // A new plant around the restored world re-reads which robots are active.
        r.plant = Er1Plant::new(world);
        r.phases = st.phases;
        let metrics = r.resume_at(st.progress)?;
        self.runner = r;
        self.scenario = s;
        self.shape = st.shape;
        self.transform = st.transform;
        self.metrics = metrics;
        Ok(())
    }
}
