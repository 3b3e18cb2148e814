//! The ER1 world as a plant of the core's fixed-step master, and scenario runs on it.

use isoswarm_core::ComponentError;
use isoswarm_core::frame::{ControlOutput, SensorFrame, WheelSpeeds};
use isoswarm_core::params::{ControllerParams, Limits, RobotKind};
use isoswarm_core::scenario::{self, Scenario, ScenarioError};
use isoswarm_core::shapes::Shape;
use isoswarm_core::sim::{Phase, Plant, Runner, Truth, resolve_schedule, settings_of};
use isoswarm_core::{LibraryEntry, SwarmController};

use crate::config::{Arena, Obstacle, OdometryParams, SensingParams, WorldConfig};
use crate::er1::Er1Params;
use crate::error::RobotId;
use crate::world::{PhysicsWorld, RobotPose};

/// A [`PhysicsWorld`] seen as a [`Plant`]: it latches the controller's wheel commands and
/// keeps the per-slot `active` flags the master's metrics read.
pub struct Er1Plant {
    /// The physics world.
    pub world: PhysicsWorld,
    active: Vec<bool>,
    commands: Vec<WheelSpeeds>,
}

impl Er1Plant {
    /// Wraps a world.
    pub fn new(world: PhysicsWorld) -> Self {
        let n = world.slot_count();
        let mut p = Self {
            world,
            active: vec![false; n],
            commands: vec![WheelSpeeds::default(); n],
        };
        p.refresh_active();
        p
    }

    fn refresh_active(&mut self) {
        let n = self.world.slot_count();
        self.active.resize(n, false);
        self.commands.resize(n, WheelSpeeds::default());
        for i in 0..n {
            self.active[i] = self.world.is_active(RobotId(i as u32));
        }
    }
}

impl Plant for Er1Plant {
    fn len(&self) -> usize {
        self.world.slot_count()
    }

    fn sense(&mut self, _range: f64, frame: &mut SensorFrame) {
        // The range is the world's own sensing range, set from the scenario at construction.
        self.world.sense(frame);
    }

    fn step(&mut self, commands: &ControlOutput, _dt: f64) -> Result<(), ComponentError> {
        self.refresh_active();
        for (i, c) in self.commands.iter_mut().enumerate() {
            *c = if self.active[i] {
                commands.wheels(i)
            } else {
                WheelSpeeds::default()
            };
        }
        self.world
            .set_commands(&self.commands)
            .map_err(|e| ComponentError::Plant(e.to_string()))?;
        self.world
            .step()
            .map_err(|e| ComponentError::Plant(e.to_string()))
    }

    fn truth(&self) -> Truth<'_> {
        let k = self.world.true_poses();
        Truth {
            x: &k.x,
            y: &k.y,
            theta: &k.theta,
            vx: &k.vx,
            vy: &k.vy,
            active: &self.active,
        }
    }
}

/// The world configuration a scenario describes, for the given ER1 model.
pub fn world_config(s: &Scenario, robot: Er1Params) -> WorldConfig {
    let a = s.arena;
    WorldConfig {
        dt: 1.0 / s.rates.physics_hz,
        solver_iterations: s.rates.solver_iterations as usize,
        arena: Arena {
            min_x: a.min_x,
            min_y: a.min_y,
            max_x: a.max_x,
            max_y: a.max_y,
        },
        obstacles: s
            .obstacles
            .iter()
            .map(|o| match o {
                scenario::Obstacle::Circle { x, y, radius } => Obstacle::Circle {
                    x: *x,
                    y: *y,
                    radius: *radius,
                },
                scenario::Obstacle::Polygon { points } => Obstacle::Polygon {
                    points: points.clone(),
                },
            })
            .collect(),
        robot,
        sensing: SensingParams {
            range: s.sensing_range(),
            max_neighbours: s.sensing.max_neighbours,
            noise_std: s.sensing.noise_std,
            dropout: s.sensing.dropout,
        },
        odometry: OdometryParams {
            enabled: s.odometry.enabled,
            encoder_noise_std: s.odometry.encoder_noise_std,
            scale_error_std: s.odometry.scale_error_std,
        },
        seed: s.seed,
        ..WorldConfig::default()
    }
}

/// Controller parameters for ER1s: the scenario's gains with the unicycle law and the
/// saturation of the ER1 model (track, wheel speed).
pub fn er1_controller_params(s: &Scenario, robot: &Er1Params) -> ControllerParams {
    let c = s.controller;
    ControllerParams {
        robot: RobotKind::Unicycle,
        seed: s.seed,
        limits: Limits {
            track: robot.track_width,
            wheel_speed: robot.max_wheel_speed,
            speed: c.limits.speed.min(robot.max_wheel_speed),
            ..c.limits
        },
        ..c
    }
}

/// An ER1 run of a scenario (its `robots.model` must be `er1`).
pub fn er1_runner(s: &Scenario) -> Result<(Runner<Er1Plant>, Vec<Shape>), ScenarioError> {
    er1_runner_with(s, Er1Params::default())
}

/// [`er1_runner`] with a given ER1 model.
pub fn er1_runner_with(
    s: &Scenario,
    robot: Er1Params,
) -> Result<(Runner<Er1Plant>, Vec<Shape>), ScenarioError> {
    let (library, phases, shapes) = resolve_schedule(s)?;
    Ok((er1_runner_over(s, robot, library, phases)?, shapes))
}

/// The ER1 run of a scenario over a given controller library and schedule (instead of the
/// scenario's own): the swarm FMU's, whose inputs are the schedule.
pub fn er1_runner_over(
    s: &Scenario,
    robot: Er1Params,
    library: Vec<LibraryEntry>,
    phases: Vec<Phase>,
) -> Result<Runner<Er1Plant>, ScenarioError> {
    let n = s.robot_count();
    let poses = s
        .robots
        .initial
        .sample(n, s.seed)
        .map_err(|e| s.error_at(None, format!("[robots] {e}")))?;
    let params = er1_controller_params(s, &robot);
    isoswarm_core::stage::enter(|| format!("adding {n} ER1 robots to the rapier world"));
    let mut world =
        PhysicsWorld::new(world_config(s, robot)).map_err(|e| s.error_at(None, e.to_string()))?;
    for (i, p) in poses.iter().enumerate() {
        world
            .add_robot(RobotPose::new(p[0], p[1], p[2]))
            .map_err(|e| {
                s.error_at(
                    None,
                    format!("robot {i} at ({:.2}, {:.2}): {e}", p[0], p[1]),
                )
            })?;
    }
    isoswarm_core::stage::enter(|| format!("building the controller for {n} robots"));
    let ctrl = SwarmController::new(n, s.sensing.max_neighbours, params, library)
        .map_err(|e| s.error_at(None, e.to_string()))?;
    Runner::new(Er1Plant::new(world), ctrl, settings_of(s), phases)
        .map_err(|e| s.error_at(None, e.to_string()))
}
