//! The plant: ER1 robots as dynamic rapier2d bodies in a walled arena, driven through the wheel
//! model, with neighbour sensing and wheel odometry. Here: [`PhysicsWorld`]'s state, its
//! accessors and commands, and the order of one [`PhysicsWorld::step`].

mod arena;
mod heading;
mod kinematics;
mod lifecycle;
mod regions;
mod robot_step;
mod sensing;
mod snapshot;
mod step;
mod timings;

use std::collections::BTreeSet;

use isoswarm_core::WheelSpeeds;
use isoswarm_core::grid::UniformGrid;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rapier2d::dynamics::IntegrationParameters;
use rapier2d::geometry::Collider;
use rapier2d::pipeline::PhysicsWorld as RapierWorld;
use rapier2d::prelude::{RigidBody, RigidBodyHandle};
use serde::{Deserialize, Serialize};

use crate::config::WorldConfig;
use crate::error::{RobotId, WorldError};
use crate::wheel::WheelGeometry;

pub use kinematics::{Kinematics, RobotPose};
pub use regions::SPLIT_MIN_ROBOTS;
pub use step::PARALLEL_MIN_SLOTS;
pub use timings::PhysicsTimings;

use arena::new_region;
use regions::{Cut, default_split_min_robots};
use sensing::SenseScratch;
use step::{Odometry, StepScratch, Todo, default_parallel_min_slots};
use timings::Part;

/// A world of ER1 robots: the rapier state plus the per-robot buffers of the wheel model,
/// sensing and odometry.
///
/// Robot slots are indexed by [`RobotId`]; every per-robot buffer here and in the
/// [`SensorFrame`](isoswarm_core::SensorFrame) uses the same index. Iteration is always in
/// slot order.
#[derive(Serialize, Deserialize)]
pub struct PhysicsWorld {
    /// The rapier state (bodies, colliders, broad phase, …): one rapier world, or two once the
    /// world is split in two regions (see [`Self::set_split_min_robots`]). Each robot's body and
    /// collider carry its slot index in `user_data`.
    regions: Vec<RapierWorld>,
    /// Region (index into `regions`) holding each slot's body.
    region: Vec<u8>,
    /// Each slot's ghost in a split world: a copy of its body in the other region, kept while
    /// the body is within [`Cut::band`] of the cut (`None` otherwise, and in a world of one
    /// region).
    ghosts: Vec<Option<RigidBodyHandle>>,
    /// Where a split world is cut in two; `None` while it is one region.
    cut: Option<Cut>,
    /// Fewest robots for which the next step splits the world in two regions.
    #[serde(skip, default = "default_split_min_robots")]
    split_min_robots: usize,
    /// As TOML text in a snapshot: its obstacle list is an internally tagged enum, which a
    /// non-self-describing format like postcard cannot read back.
    #[serde(with = "snapshot::config_as_toml")]
    config: WorldConfig,
    #[serde(skip)]
    geom: WheelGeometry,
    /// Body of each slot; `None` for a free slot.
    bodies: Vec<Option<RigidBodyHandle>>,
    /// Whether the slot's robot was quarantined (its body is disabled).
    is_quarantined: Vec<bool>,
    commands: Vec<WheelSpeeds>,
    /// External force (N, world frame) at the axle centre for the next step only.
    pushes: Vec<[f64; 2]>,
    truth: Kinematics,
    estimate: Kinematics,
    /// Longitudinal patch ground speeds of the last step, `[left, right]` (m/s), noise-free.
    wheel_ground_speeds: Vec<[f64; 2]>,
    /// Per-robot, per-wheel odometry scale error (dimensionless).
    odo_scale: Vec<[f64; 2]>,
    /// Per-robot scratch of the step (headings, velocities and floor impulses between the
    /// passes before and after rapier's solve).
    #[serde(skip)]
    scratch: Vec<StepScratch>,
    /// What the serial pass after each parallel pass of the step writes back, per robot
    /// (scratch; apart from [`StepScratch`] so that the serial pass reads a compact array).
    #[serde(skip)]
    todo: Vec<Todo>,
    /// Fewest robot slots for which the step's per-robot work is spread over rayon's pool.
    #[serde(skip, default = "default_parallel_min_slots")]
    parallel_min_slots: usize,
    free: BTreeSet<u32>,
    quarantined: Vec<RobotId>,
    sense_rng: ChaCha8Rng,
    odo_rng: ChaCha8Rng,
    /// Sensing: the true positions of the simulated robots, binned in cells of the sensing
    /// range (scratch, rebuilt at every `sense`).
    #[serde(skip)]
    grid: UniformGrid,
    /// Sensing scratch: which slots hold a simulated robot.
    #[serde(skip)]
    sensed: Vec<bool>,
    /// Sensing scratch, one per chunk of robots sensed side by side (one when serial).
    #[serde(skip)]
    sense_scratch: Vec<SenseScratch>,
    /// Where the steps' wall time went (not part of the state: a restored world starts at 0).
    #[serde(skip)]
    timings: PhysicsTimings,
    time: f64,
}

impl PhysicsWorld {
    /// Builds an empty world (walls and obstacles, no robots) from a validated configuration.
    pub fn new(config: WorldConfig) -> Result<Self, WorldError> {
        config.validate()?;
        let geom = derived(&config);
        let rapier = new_region(&config);
        let mut sense_rng = ChaCha8Rng::seed_from_u64(config.seed);
        sense_rng.set_stream(1);
        let mut odo_rng = ChaCha8Rng::seed_from_u64(config.seed);
        odo_rng.set_stream(2);
        Ok(Self {
            regions: vec![rapier],
            region: Vec::new(),
            ghosts: Vec::new(),
            cut: None,
            split_min_robots: default_split_min_robots(),
            config,
            geom,
            bodies: Vec::new(),
            is_quarantined: Vec::new(),
            commands: Vec::new(),
            pushes: Vec::new(),
            truth: Kinematics::default(),
            estimate: Kinematics::default(),
            wheel_ground_speeds: Vec::new(),
            odo_scale: Vec::new(),
            scratch: Vec::new(),
            todo: Vec::new(),
            parallel_min_slots: default_parallel_min_slots(),
            free: BTreeSet::new(),
            quarantined: Vec::new(),
            sense_rng,
            odo_rng,
            grid: UniformGrid::default(),
            sensed: Vec::new(),
            sense_scratch: Vec::new(),
            timings: PhysicsTimings::default(),
            time: 0.0,
        })
    }

    /// The configuration the world was built with.
    pub fn config(&self) -> &WorldConfig {
        &self.config
    }

    /// Simulated time since construction (s).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The fixed physics step (s).
    pub fn dt(&self) -> f64 {
        self.config.dt
    }

    /// Number of robot slots (occupied, quarantined or free): the length of every per-robot buffer.
    pub fn slot_count(&self) -> usize {
        self.bodies.len()
    }

    /// Number of robots being simulated (not free, not quarantined).
    pub fn robot_count(&self) -> usize {
        (0..self.bodies.len()).filter(|&i| self.active(i)).count()
    }

    /// Whether `id` names a robot being simulated.
    pub fn is_active(&self, id: RobotId) -> bool {
        id.index() < self.bodies.len() && self.active(id.index())
    }

    fn active(&self, i: usize) -> bool {
        self.bodies[i].is_some() && !self.is_quarantined[i]
    }

    /// Ids of the robots being simulated, in id order.
    pub fn robot_ids(&self) -> impl Iterator<Item = RobotId> + '_ {
        (0..self.bodies.len())
            .filter(|&i| self.active(i))
            .map(|i| RobotId(i as u32))
    }

    /// The handle of a robot's rapier body (quarantined robots keep theirs, disabled), in the
    /// rapier world `regions()[region_of(id)]`.
    pub fn body_handle(&self, id: RobotId) -> Option<RigidBodyHandle> {
        self.bodies.get(id.index()).copied().flatten()
    }

    /// The region whose rapier world holds a robot's body (0 in a world of one region).
    pub fn region_of(&self, id: RobotId) -> Option<usize> {
        self.body_handle(id)
            .map(|_| self.region[id.index()] as usize)
    }

    /// A robot's rapier body.
    pub fn body(&self, id: RobotId) -> Option<&RigidBody> {
        let h = self.body_handle(id)?;
        self.regions[self.region[id.index()] as usize].bodies.get(h)
    }

    /// A robot's rapier body, to change behind the world's back: allowed (the world re-reads
    /// its bodies every step, and a split world copies them into their ghosts before each
    /// rapier step), but it bypasses the world's validation.
    pub fn body_mut(&mut self, id: RobotId) -> Option<&mut RigidBody> {
        let h = self.body_handle(id)?;
        self.regions[self.region[id.index()] as usize]
            .bodies
            .get_mut(h)
    }

    /// A robot's chassis collider.
    pub fn collider(&self, id: RobotId) -> Option<&Collider> {
        let r = &self.regions[self.region_of(id)?];
        let c = *self.body(id)?.colliders().first()?;
        r.colliders.get(c)
    }

    /// The rapier worlds: one, or two once the world was split (see
    /// [`Self::set_split_min_robots`]), for a renderer or a test to look at. A split world's
    /// regions also hold ghosts, copies of the other region's bodies near the cut: a robot's
    /// own body is [`Self::body`].
    pub fn regions(&self) -> &[RapierWorld] {
        &self.regions
    }

    /// The rapier worlds, to change behind the world's back (a benchmark stepping rapier
    /// alone, say). Adding or removing robot bodies here breaks the world's bookkeeping.
    pub fn regions_mut(&mut self) -> &mut [RapierWorld] {
        &mut self.regions
    }

    /// rapier's integration parameters (the same in every region).
    pub fn integration_parameters(&self) -> &IntegrationParameters {
        &self.regions[0].integration_parameters
    }

    /// Changes rapier's integration parameters in every region, and in a region made later.
    pub fn set_integration_parameters(&mut self, ip: IntegrationParameters) {
        for r in &mut self.regions {
            r.integration_parameters = ip;
        }
    }

    /// Sets one robot's commanded wheel rim speeds (m/s), held until changed. Speeds beyond
    /// the drive's `max_wheel_speed` are clamped. A NaN or infinite command stops the robot and
    /// is reported as an error.
    pub fn set_wheel_speeds(&mut self, id: RobotId, cmd: WheelSpeeds) -> Result<(), WorldError> {
        let i = id.index();
        if !self.bodies.get(i).is_some_and(|b| b.is_some()) {
            return Err(WorldError::UnknownRobot(id));
        }
        self.set_command(i, cmd)
    }

    fn set_command(&mut self, i: usize, cmd: WheelSpeeds) -> Result<(), WorldError> {
        if cmd.left.is_finite() && cmd.right.is_finite() {
            let m = self.config.robot.max_wheel_speed;
            self.commands[i] = WheelSpeeds {
                left: cmd.left.clamp(-m, m),
                right: cmd.right.clamp(-m, m),
            };
            Ok(())
        } else {
            self.commands[i] = WheelSpeeds::default();
            Err(WorldError::NonFiniteCommand {
                robot: RobotId(i as u32),
                left: cmd.left,
                right: cmd.right,
            })
        }
    }

    /// Sets every slot's command at once (`cmds.len()` must equal [`Self::slot_count`]; free
    /// slots are ignored). All finite commands are applied; the first non-finite one, if any,
    /// is reported after the others were applied (its robot, like every other non-finite one,
    /// is stopped).
    pub fn set_commands(&mut self, cmds: &[WheelSpeeds]) -> Result<(), WorldError> {
        if cmds.len() != self.bodies.len() {
            return Err(WorldError::LengthMismatch {
                what: "cmds",
                expected: self.bodies.len(),
                got: cmds.len(),
            });
        }
        let mut first_err = None;
        for (i, &c) in cmds.iter().enumerate() {
            if self.bodies[i].is_some()
                && let Err(e) = self.set_command(i, c)
                && first_err.is_none()
            {
                first_err = Some(e);
            }
        }
        first_err.map_or(Ok(()), Err)
    }

    /// The command a robot is driving with (after clamping).
    pub fn wheel_speeds(&self, id: RobotId) -> Result<WheelSpeeds, WorldError> {
        self.commands
            .get(id.index())
            .copied()
            .filter(|_| self.bodies[id.index()].is_some())
            .ok_or(WorldError::UnknownRobot(id))
    }

    /// Applies an external force (N, world frame) at a robot's axle centre during the next step
    /// only: a push by a hand or a test. It acts together with the floor friction, so a push the
    /// tyres can hold leaves the robot where it is.
    pub fn apply_force(&mut self, id: RobotId, fx: f64, fy: f64) -> Result<(), WorldError> {
        let i = id.index();
        if !self.bodies.get(i).is_some_and(|b| b.is_some()) {
            return Err(WorldError::UnknownRobot(id));
        }
        crate::error::finite("force.x", fx)?;
        crate::error::finite("force.y", fy)?;
        self.pushes[i] = [fx, fy];
        Ok(())
    }

    /// Ground truth of every slot: axle-centre poses and velocities after the last step.
    pub fn true_poses(&self) -> &Kinematics {
        &self.truth
    }

    /// The odometry estimate of every slot (what [`Self::sense`] reports); with odometry
    /// disabled the world integrates none, and this is the ground truth.
    pub fn estimated_poses(&self) -> &Kinematics {
        reported(&self.config, &self.estimate, &self.truth)
    }

    /// Ground-truth pose of one robot.
    pub fn true_pose(&self, id: RobotId) -> Result<RobotPose, WorldError> {
        match self.bodies.get(id.index()) {
            Some(Some(_)) => Ok(self.truth.pose(id.index())),
            _ => Err(WorldError::UnknownRobot(id)),
        }
    }

    /// Longitudinal ground speeds of each slot's wheel patches during the last step,
    /// `[left, right]` (m/s), before encoder noise: what perfect encoders would read.
    pub fn wheel_ground_speeds(&self) -> &[[f64; 2]] {
        &self.wheel_ground_speeds
    }

    /// Every robot currently quarantined, in the order it happened.
    pub fn quarantined(&self) -> &[RobotId] {
        &self.quarantined
    }

    /// Advances the world by one fixed step `dt`.
    ///
    /// Order: wheel-patch impulses from the current commands and pushes; rapier's step
    /// (contacts with walls, obstacles and other robots; integration); ground truth and
    /// odometry from the new state.
    ///
    /// Returns [`WorldError::Quarantined`] if some robots' state went non-finite during this
    /// step: they were disabled and marked inactive, and everything else stepped normally, so
    /// the world can keep going.
    ///
    /// The per-robot work before and after rapier's step runs in parallel for worlds of
    /// [`Self::set_parallel_min_slots`] slots or more, in chunks on rayon's pool; a world split
    /// in two regions steps their rapier worlds side by side. Each
    /// robot's values depend on its own body and buffers only; what has to happen in robot
    /// order (writes into rapier, which records the bodies it hands out mutably in that order;
    /// the encoder noise draws; the quarantine list) is done by serial passes in between. The
    /// results are the same bits for any number of threads, serial or parallel.
    pub fn step(&mut self) -> Result<(), WorldError> {
        let start = std::time::Instant::now();
        let r = self.step_parts();
        self.timings.steps += 1;
        self.timings.total_s += start.elapsed().as_secs_f64();
        r
    }

    /// Where the steps' wall time went since the world was built or restored.
    pub fn timings(&self) -> &PhysicsTimings {
        &self.timings
    }

    /// Runs `f` on the world, its wall time counted as `part` of the step; a world of one region
    /// has no regions cost (its checks for a split count in the total only).
    fn timed<R>(&mut self, part: Part, f: impl FnOnce(&mut Self) -> R) -> R {
        let t = std::time::Instant::now();
        let r = f(self);
        if !matches!(part, Part::Regions) || self.cut.is_some() {
            self.timings.add(part, t.elapsed());
        }
        r
    }

    /// The passes of [`Self::step`], each timed into [`Self::timings`].
    fn step_parts(&mut self) -> Result<(), WorldError> {
        self.timed(Part::Regions, Self::split_if_due);
        let dt = self.config.dt;
        let n = self.bodies.len();
        let parallel = n >= self.parallel_min_slots && rayon::current_num_threads() > 1;
        let odometry = Odometry::of(&self.config.odometry);

        let mut newly: Vec<RobotId> = Vec::new(); // allocates only if something is quarantined
        self.before_solve_by_chunks(parallel);
        self.solve_by_chunks(parallel, odometry, &mut newly);
        self.time += dt;
        self.timed(Part::Writes, |w| w.write_back(odometry, &mut newly));
        if odometry == Odometry::Noisy {
            self.timed(Part::Robots, |w| w.noisy_odometry(parallel));
        }
        self.timed(Part::Writes, |w| w.quarantine(&mut newly));
        self.timed(Part::Regions, Self::follow_cut);
        if newly.is_empty() {
            Ok(())
        } else {
            Err(WorldError::Quarantined { robots: newly })
        }
    }

    /// Fewest robot slots for which [`Self::step`] spreads its per-robot work over rayon's
    /// pool (default [`PARALLEL_MIN_SLOTS`]); `usize::MAX` keeps it serial. The results are
    /// the same bits either way: this only trades the pool's overhead against the work.
    pub fn set_parallel_min_slots(&mut self, slots: usize) {
        self.parallel_min_slots = slots;
    }
}

/// The poses the world reports as its estimate: the odometry's, or the ground truth when
/// odometry is disabled (the world then integrates none). Borrows the fields only, so the
/// sensing pass can hold it while it writes its scratch.
fn reported<'a>(
    config: &WorldConfig,
    estimate: &'a Kinematics,
    truth: &'a Kinematics,
) -> &'a Kinematics {
    if config.odometry.enabled {
        estimate
    } else {
        truth
    }
}

/// What the wheel model derives from the configuration: not part of a snapshot.
fn derived(config: &WorldConfig) -> WheelGeometry {
    let robot = &config.robot;
    WheelGeometry {
        mass: robot.mass(),
        inertia: robot.inertia(),
        half_track: 0.5 * robot.track_width,
        com_x: robot.center_of_mass_x,
        traction_limit: robot.traction_limit(),
        friction_limit: robot.wheel_friction_limit(),
    }
}
