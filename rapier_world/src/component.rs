//! The ER1 world as a stepping component: `WorldComponent` implements the core's
//! [`Component`] contract over [`PhysicsWorld`] (the Python package's `World` is its face).
//!
//! Inputs are each robot's wheel rim speeds and an external force (a gust, a push) held over
//! the macro step; outputs are what each robot senses (named like the controller's inputs, so
//! an orchestrator copies them across by name) and the ground truth (`true_*`).

use crate::run::world_config;
use crate::{Er1Params, PhysicsWorld, RobotId, RobotPose, WorldConfig};
use isoswarm_core::ComponentError;
use isoswarm_core::component::{
    Causality, Component, TableBuilder, ValueType, Variability, VariableTable, check_access,
};
use isoswarm_core::frame::{SensorFrame, WheelSpeeds};
use isoswarm_core::scenario::Scenario;
use isoswarm_core::sealed;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq)]
enum Binding {
    Robots,
    MaxNeighbours,
    PhysicsDt,
    InReal(usize),
    Active,
    Sensed(usize),
    NeighbourCount,
    NeighbourDx,
    NeighbourDy,
    Truth(usize),
}

const IN_REALS: &[(&str, &str, &str)] = &[
    ("wheel_left", "m/s", "commanded left wheel rim speed"),
    ("wheel_right", "m/s", "commanded right wheel rim speed"),
    (
        "force_x",
        "N",
        "external force x at the axle centre, world frame, held over the step",
    ),
    (
        "force_y",
        "N",
        "external force y at the axle centre, world frame, held over the step",
    ),
];

const SENSED: &[(&str, &str, &str)] = &[
    (
        "x",
        "m",
        "pose estimate x (odometry, or truth without odometry), world frame",
    ),
    ("y", "m", "pose estimate y, world frame"),
    ("theta", "rad", "heading estimate"),
    ("vx", "m/s", "velocity estimate x, world frame"),
    ("vy", "m/s", "velocity estimate y, world frame"),
    ("omega", "rad/s", "yaw rate estimate"),
];

const TRUTH: &[(&str, &str, &str)] = &[
    ("true_x", "m", "ground-truth axle-centre x"),
    ("true_y", "m", "ground-truth axle-centre y"),
    ("true_theta", "rad", "ground-truth heading"),
    ("true_vx", "m/s", "ground-truth velocity x"),
    ("true_vy", "m/s", "ground-truth velocity y"),
    ("true_omega", "rad/s", "ground-truth yaw rate"),
];

/// Version of the [`WorldComponent`] snapshot layout.
const STATE_TAG: [u8; 4] = *b"ISWC";
const STATE_FORMAT: u32 = 2;

/// What [`Component::snapshot`] writes (borrowing), read back as [`State`].
#[derive(Serialize)]
struct StateRef<'a> {
    world: Vec<u8>,
    frame: &'a SensorFrame,
    commands: &'a [WheelSpeeds],
    force_x: &'a [f64],
    force_y: &'a [f64],
    time: f64,
}

/// [`StateRef`], owned: the same fields in the same order.
#[derive(Deserialize)]
struct State {
    world: Vec<u8>,
    frame: SensorFrame,
    commands: Vec<WheelSpeeds>,
    force_x: Vec<f64>,
    force_y: Vec<f64>,
    time: f64,
}

/// The ER1 world as a component with a fixed number of robot slots.
pub struct WorldComponent {
    /// The physics world.
    pub world: PhysicsWorld,
    config: WorldConfig,
    initial: Vec<RobotPose>,
    /// What the robots sensed after the last step (the outputs).
    pub frame: SensorFrame,
    commands: Vec<WheelSpeeds>,
    force_x: Vec<f64>,
    force_y: Vec<f64>,
    table: VariableTable,
    bindings: Vec<Binding>,
    time: f64,
}

fn plant(e: impl std::fmt::Display) -> ComponentError {
    ComponentError::Plant(e.to_string())
}

impl WorldComponent {
    /// A world of `config` with one robot at each of `poses`.
    pub fn new(config: WorldConfig, poses: &[RobotPose]) -> Result<Self, ComponentError> {
        let n = poses.len();
        let k = config.sensing.max_neighbours;
        // Before anything sized by the counts is allocated (the world's bodies, the frame).
        isoswarm_core::limits::check_swarm("the world", n, k, true).map_err(|message| {
            ComponentError::InvalidParameter {
                field: "robots",
                message,
            }
        })?;
        isoswarm_core::limits::check_rate("physics_hz", 1.0 / config.dt).map_err(|message| {
            ComponentError::InvalidParameter {
                field: "physics_hz",
                message,
            }
        })?;
        let world = build_world(&config, poses)?;
        let (table, bindings) = build_table(n, k, config.dt);
        let mut c = Self {
            world,
            config,
            initial: poses.to_vec(),
            frame: SensorFrame::new(n, k),
            commands: vec![WheelSpeeds::default(); n],
            force_x: vec![0.0; n],
            force_y: vec![0.0; n],
            table,
            bindings,
            time: 0.0,
        };
        c.world.sense(&mut c.frame);
        Ok(c)
    }

    /// The world a scenario describes (arena, obstacles, sensing, odometry, physics rate), its
    /// robots at the scenario's initial poses.
    pub fn from_scenario(s: &Scenario) -> Result<Self, ComponentError> {
        let poses = s.robots.initial.sample(s.robot_count(), s.seed)?;
        let poses: Vec<RobotPose> = poses
            .iter()
            .map(|p| RobotPose::new(p[0], p[1], p[2]))
            .collect();
        Self::new(world_config(s, Er1Params::default()), &poses)
    }

    /// Number of robot slots.
    pub fn robots(&self) -> usize {
        self.initial.len()
    }

    /// Physics step (s).
    pub fn physics_dt(&self) -> f64 {
        self.config.dt
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    fn binding(&self, vr: u32) -> Result<(usize, Binding), ComponentError> {
        let i = self.table.index_of(vr)?;
        Ok((i, self.bindings[i]))
    }

    fn not_settable(&self, idx: usize) -> ComponentError {
        let v = &self.table.variables()[idx];
        ComponentError::NotSettable {
            name: v.name.clone(),
            causality: v.causality.as_str(),
        }
    }

    fn sensed(&self, i: usize) -> &[f64] {
        let f = &self.frame;
        [&f.x, &f.y, &f.theta, &f.vx, &f.vy, &f.omega][i]
    }

    fn truth(&self, i: usize) -> &[f64] {
        let k = self.world.true_poses();
        [&k.x, &k.y, &k.theta, &k.vx, &k.vy, &k.omega][i]
    }
}

fn build_world(config: &WorldConfig, poses: &[RobotPose]) -> Result<PhysicsWorld, ComponentError> {
    let mut world = PhysicsWorld::new(config.clone()).map_err(plant)?;
    for (i, p) in poses.iter().enumerate() {
        world
            .add_robot(*p)
            .map_err(|e| plant(format!("robot {i} at ({:.2}, {:.2}): {e}", p.x, p.y)))?;
    }
    Ok(world)
}

fn build_table(n: usize, k: usize, dt: f64) -> (VariableTable, Vec<Binding>) {
    use Causality::*;
    use ValueType::*;
    use Variability::*;
    let mut b = TableBuilder::new();
    let mut bind = Vec::new();
    let robots = [(n, "robots")];
    let nk = [(n, "robots"), (k, "max_neighbours")];
    b.add(
        "robots",
        StructuralParameter,
        Fixed,
        Integer,
        None,
        n as f64,
        "number of robot slots",
        &[],
    );
    bind.push(Binding::Robots);
    b.add(
        "max_neighbours",
        StructuralParameter,
        Fixed,
        Integer,
        None,
        k as f64,
        "neighbours sensed per robot (K)",
        &[],
    );
    bind.push(Binding::MaxNeighbours);
    b.add(
        "physics_dt",
        Parameter,
        Fixed,
        Real,
        Some("s"),
        dt,
        "fixed physics step; do_step's dt must be a whole multiple of it",
        &[],
    );
    bind.push(Binding::PhysicsDt);
    for (i, (name, unit, desc)) in IN_REALS.iter().enumerate() {
        b.add(
            name,
            Input,
            Continuous,
            Real,
            Some(unit),
            0.0,
            desc,
            &robots,
        );
        bind.push(Binding::InReal(i));
    }
    b.add(
        "active",
        Output,
        Discrete,
        Boolean,
        None,
        1.0,
        "whether the slot holds a live robot",
        &robots,
    );
    bind.push(Binding::Active);
    for (i, (name, unit, desc)) in SENSED.iter().enumerate() {
        b.add(
            name,
            Output,
            Continuous,
            Real,
            Some(unit),
            0.0,
            desc,
            &robots,
        );
        bind.push(Binding::Sensed(i));
    }
    b.add(
        "neighbour_count",
        Output,
        Discrete,
        Integer,
        None,
        0.0,
        "neighbours sensed within R",
        &robots,
    );
    bind.push(Binding::NeighbourCount);
    b.add(
        "neighbour_dx",
        Output,
        Continuous,
        Real,
        Some("m"),
        0.0,
        "sensed neighbour offset, robot frame x, nearest first",
        &nk,
    );
    bind.push(Binding::NeighbourDx);
    b.add(
        "neighbour_dy",
        Output,
        Continuous,
        Real,
        Some("m"),
        0.0,
        "sensed neighbour offset, robot frame y",
        &nk,
    );
    bind.push(Binding::NeighbourDy);
    for (i, (name, unit, desc)) in TRUTH.iter().enumerate() {
        b.add(
            name,
            Output,
            Continuous,
            Real,
            Some(unit),
            0.0,
            desc,
            &robots,
        );
        bind.push(Binding::Truth(i));
    }
    (b.build(), bind)
}

impl Component for WorldComponent {
    fn table(&self) -> &VariableTable {
        &self.table
    }

    fn get_real(&self, vr: u32, start: usize, out: &mut [f64]) -> Result<(), ComponentError> {
        let (idx, b) = self.binding(vr)?;
        check_access(
            &self.table.variables()[idx],
            ValueType::Real,
            start,
            out.len(),
        )?;
        let end = start + out.len();
        match b {
            Binding::PhysicsDt => out[0] = self.config.dt,
            Binding::InReal(0) => {
                for (o, c) in out.iter_mut().zip(&self.commands[start..end]) {
                    *o = c.left;
                }
            }
            Binding::InReal(1) => {
                for (o, c) in out.iter_mut().zip(&self.commands[start..end]) {
                    *o = c.right;
                }
            }
            Binding::InReal(2) => out.copy_from_slice(&self.force_x[start..end]),
            Binding::InReal(_) => out.copy_from_slice(&self.force_y[start..end]),
            Binding::Sensed(i) => out.copy_from_slice(&self.sensed(i)[start..end]),
            Binding::NeighbourDx => out.copy_from_slice(&self.frame.neighbour_dx[start..end]),
            Binding::NeighbourDy => out.copy_from_slice(&self.frame.neighbour_dy[start..end]),
            Binding::Truth(i) => out.copy_from_slice(&self.truth(i)[start..end]),
            _ => unreachable!("check_access guarantees a real variable"),
        }
        Ok(())
    }

    fn set_real(&mut self, vr: u32, start: usize, values: &[f64]) -> Result<(), ComponentError> {
        let (idx, b) = self.binding(vr)?;
        check_access(
            &self.table.variables()[idx],
            ValueType::Real,
            start,
            values.len(),
        )?;
        let Binding::InReal(i) = b else {
            return Err(self.not_settable(idx));
        };
        if let Some(j) = values.iter().position(|v| !v.is_finite()) {
            return Err(ComponentError::InvalidValue {
                name: format!("{}[{}]", self.table.variables()[idx].name, start + j),
                message: format!("{} is not finite", values[j]),
            });
        }
        let end = start + values.len();
        match i {
            0 => {
                for (c, v) in self.commands[start..end].iter_mut().zip(values) {
                    c.left = *v;
                }
            }
            1 => {
                for (c, v) in self.commands[start..end].iter_mut().zip(values) {
                    c.right = *v;
                }
            }
            2 => self.force_x[start..end].copy_from_slice(values),
            _ => self.force_y[start..end].copy_from_slice(values),
        }
        Ok(())
    }

    fn get_integer(&self, vr: u32, start: usize, out: &mut [i64]) -> Result<(), ComponentError> {
        let (idx, b) = self.binding(vr)?;
        check_access(
            &self.table.variables()[idx],
            ValueType::Integer,
            start,
            out.len(),
        )?;
        match b {
            Binding::Robots => out[0] = self.robots() as i64,
            Binding::MaxNeighbours => out[0] = self.frame.max_neighbours as i64,
            Binding::NeighbourCount => {
                for (o, c) in out.iter_mut().zip(&self.frame.neighbour_count[start..]) {
                    *o = *c as i64;
                }
            }
            _ => unreachable!("check_access guarantees an integer variable"),
        }
        Ok(())
    }

    fn set_integer(&mut self, vr: u32, start: usize, values: &[i64]) -> Result<(), ComponentError> {
        let (idx, _) = self.binding(vr)?;
        check_access(
            &self.table.variables()[idx],
            ValueType::Integer,
            start,
            values.len(),
        )?;
        Err(self.not_settable(idx))
    }

    fn get_boolean(&self, vr: u32, start: usize, out: &mut [bool]) -> Result<(), ComponentError> {
        let (idx, b) = self.binding(vr)?;
        check_access(
            &self.table.variables()[idx],
            ValueType::Boolean,
            start,
            out.len(),
        )?;
        match b {
            Binding::Active => out.copy_from_slice(&self.frame.active[start..start + out.len()]),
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
        let (idx, _) = self.binding(vr)?;
        check_access(
            &self.table.variables()[idx],
            ValueType::Boolean,
            start,
            values.len(),
        )?;
        Err(self.not_settable(idx))
    }

    /// Advances `dt / physics_dt` physics steps (a whole number) under the held wheel commands
    /// and forces, then senses.
    fn do_step(&mut self, t: f64, dt: f64) -> Result<(), ComponentError> {
        if !(t.is_finite() && dt.is_finite() && dt > 0.0) {
            return Err(ComponentError::InvalidStep(format!(
                "t = {t} must be finite and dt = {dt} finite and > 0"
            )));
        }
        let h = self.config.dt;
        isoswarm_core::limits::check_steps_per_call(dt, h, "physics step")
            .map_err(ComponentError::InvalidStep)?;
        let steps = (dt / h).round();
        if steps < 1.0 || (steps * h - dt).abs() > 1e-9 * dt.max(1.0) {
            return Err(ComponentError::InvalidStep(format!(
                "dt = {dt} s is not a whole multiple of the physics step {h} s"
            )));
        }
        let n = self.robots();
        self.world.set_commands(&self.commands).map_err(plant)?;
        let mut result = Ok(());
        for _ in 0..steps as usize {
            for i in 0..n {
                if (self.force_x[i] != 0.0 || self.force_y[i] != 0.0)
                    && self.world.is_active(RobotId(i as u32))
                {
                    self.world
                        .apply_force(RobotId(i as u32), self.force_x[i], self.force_y[i])
                        .map_err(plant)?;
                }
            }
            // A quarantine is reported but the world keeps stepping without that robot.
            if let Err(e) = self.world.step() {
                result = Err(plant(e));
            }
        }
        self.world.sense(&mut self.frame);
        self.time = t + dt;
        result
    }

    fn reset(&mut self) {
        if let Ok(w) = build_world(&self.config, &self.initial) {
            self.world = w;
        }
        self.commands.fill(WheelSpeeds::default());
        self.force_x.fill(0.0);
        self.force_y.fill(0.0);
        self.time = 0.0;
        self.world.sense(&mut self.frame);
    }

    /// The world's whole state ([`PhysicsWorld::snapshot`]) with the held inputs, the sensed
    /// outputs (sensing draws noise, so they cannot be re-sensed) and the time.
    fn snapshot(&self) -> Vec<u8> {
        let s = StateRef {
            world: self.world.snapshot(),
            frame: &self.frame,
            commands: &self.commands,
            force_x: &self.force_x,
            force_y: &self.force_y,
            time: self.time,
        };
        let out = postcard::to_extend(&s, sealed::begin(STATE_TAG, STATE_FORMAT))
            .expect("the world component state is always serialisable");
        sealed::finish(out)
    }

    /// Takes a snapshot of a world component of the same configuration and robot count; on
    /// error nothing changes.
    fn restore(&mut self, bytes: &[u8]) -> Result<(), ComponentError> {
        let bad = ComponentError::BadSnapshot;
        let body = sealed::open(STATE_TAG, STATE_FORMAT, "world component", bytes).map_err(bad)?;
        let s: State = postcard::from_bytes(body).map_err(|e| {
            bad(format!(
                "{} bytes are not a world component snapshot: {e}",
                bytes.len()
            ))
        })?;
        let n = self.robots();
        let k = self.frame.max_neighbours;
        if s.frame.len() != n
            || s.frame.max_neighbours != k
            || s.commands.len() != n
            || s.force_x.len() != n
            || s.force_y.len() != n
        {
            return Err(bad(format!(
                "the snapshot has {} robots sensing {} neighbours, this world {n} sensing {k}",
                s.frame.len(),
                s.frame.max_neighbours
            )));
        }
        if !s.time.is_finite() {
            return Err(bad(format!("its time {} is not finite", s.time)));
        }
        // Same configuration and slots, checked before anything changes; nothing below fails.
        self.world
            .restore(&s.world)
            .map_err(|e| bad(e.to_string()))?;
        self.frame = s.frame;
        self.commands = s.commands;
        self.force_x = s.force_x;
        self.force_y = s.force_y;
        self.time = s.time;
        Ok(())
    }
}
