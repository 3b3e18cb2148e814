//! The plant: ER1 robots as dynamic rapier2d bodies in a walled arena, driven through the wheel
//! model, with neighbour sensing and wheel odometry.

use std::collections::BTreeSet;

use isoswarm_core::disjoint::DisjointSlice;
use isoswarm_core::grid::UniformGrid;
use isoswarm_core::{SensorFrame, WheelSpeeds};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rapier2d::dynamics::IntegrationParameters;
use rapier2d::geometry::{Collider, ColliderBuilder};
use rapier2d::math::{Pose, Rotation, Vector};
use rapier2d::parry::mass_properties::MassProperties;
use rapier2d::pipeline::PhysicsWorld as RapierWorld;
use rapier2d::prelude::{
    RigidBody, RigidBodyBuilder, RigidBodyHandle, RigidBodySet, SpringCoefficients,
};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::config::{Obstacle, OdometryParams, WorldConfig, is_convex};
use crate::error::{RobotId, WorldError, invalid};
use crate::noise::gaussian;
use crate::wheel::{
    BodyVelocity, PatchImpulses, WheelGeometry, apply_wheel_patches_sc, continue_wheel_patches_sc,
    patch_ground_speeds_sc,
};

/// A planar pose: position of the robot's axle centre and heading (m, rad, world frame).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct RobotPose {
    /// x (m).
    pub x: f64,
    /// y (m).
    pub y: f64,
    /// Heading (rad), counter-clockwise from +x.
    pub theta: f64,
}

impl RobotPose {
    /// A pose from its parts.
    pub fn new(x: f64, y: f64, theta: f64) -> Self {
        Self { x, y, theta }
    }
}

/// Poses and velocities of every robot slot, structure-of-arrays, indexed by [`RobotId::index`].
/// Positions and velocities are those of the axle centre (the pose point), world frame.
/// Free and quarantined slots hold their last value.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Kinematics {
    /// x (m).
    pub x: Vec<f64>,
    /// y (m).
    pub y: Vec<f64>,
    /// Heading (rad) in (−π, π].
    pub theta: Vec<f64>,
    /// Velocity x (m/s).
    pub vx: Vec<f64>,
    /// Velocity y (m/s).
    pub vy: Vec<f64>,
    /// Yaw rate (rad/s).
    pub omega: Vec<f64>,
}

impl Kinematics {
    fn resize(&mut self, n: usize) {
        for v in [
            &mut self.x,
            &mut self.y,
            &mut self.theta,
            &mut self.vx,
            &mut self.vy,
            &mut self.omega,
        ] {
            v.resize(n, 0.0);
        }
    }

    fn set_pose(&mut self, i: usize, p: RobotPose) {
        self.x[i] = p.x;
        self.y[i] = p.y;
        self.theta[i] = p.theta;
        self.vx[i] = 0.0;
        self.vy[i] = 0.0;
        self.omega[i] = 0.0;
    }

    /// Slot `i`, pose and velocity.
    fn kin(&self, i: usize) -> Kin {
        Kin {
            x: self.x[i],
            y: self.y[i],
            theta: self.theta[i],
            vx: self.vx[i],
            vy: self.vy[i],
            omega: self.omega[i],
        }
    }

    /// The pose in slot `i`.
    pub fn pose(&self, i: usize) -> RobotPose {
        RobotPose {
            x: self.x[i],
            y: self.y[i],
            theta: self.theta[i],
        }
    }
}

/// A world of ER1 robots: the rapier state plus the per-robot buffers of the wheel model,
/// sensing and odometry.
///
/// Robot slots are indexed by [`RobotId`]; every per-robot buffer here and in the
/// [`SensorFrame`] uses the same index. Iteration is always in slot order.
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
    #[serde(with = "config_as_toml")]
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

    /// Fewest robots for which the world, at its next step, splits into two regions (default
    /// [`SPLIT_MIN_ROBOTS`]; `usize::MAX` never splits). A world splits once and stays split.
    ///
    /// Each region is a rapier world of its own, stepped on its own core: rapier steps serially
    /// (its `parallel` feature gains nothing here, see the README), and its step is most of a large
    /// world's. The cut is a line across the swarm's longer extent through its median robot, so the
    /// halves hold about as many robots; it moves back to the median when one region comes to own
    /// more than 3/5 of them (and 16 more than the other). Each region owns the bodies on its side
    /// (a body changes owner once it is 0.1 m past the cut) and holds dynamic ghosts of the other
    /// side's bodies within a band of the cut (about 1.5 m for an ER1): far enough for any owned
    /// body's contact partners, and theirs, to be there. A ghost takes its owner's state before
    /// each rapier step, so a contact across the cut is solved in both regions from the same state,
    /// each region keeping the result for its own body.
    ///
    /// The split depends on the robots only, never on the threads: a split world steps to the
    /// same bits on any pool, serial or parallel. It is not the same trajectory as one region
    /// (rapier's solver visits bodies in another order, and a ghost's contacts beyond the band
    /// are not modelled), which is why small worlds, and every shipped scenario, stay whole.
    pub fn set_split_min_robots(&mut self, robots: usize) {
        self.split_min_robots = robots;
    }

    /// Where the world is cut: the axis (0 = x, 1 = y) and the coordinate; `None` while it is
    /// one region.
    pub fn cut(&self) -> Option<(usize, f64)> {
        self.cut.map(|c| (c.axis as usize, c.at))
    }

    /// How many ghosts the regions hold (0 while the world is one region).
    pub fn ghost_count(&self) -> usize {
        self.ghosts.iter().filter(|g| g.is_some()).count()
    }

    /// The body and chassis collider of slot `slot` at `pose` with a velocity: everything but
    /// the pose and velocity comes from the configuration, so a ghost is its owner's twin.
    fn robot_body(
        &self,
        slot: usize,
        pose: Pose,
        linvel: Vector,
        angvel: f32,
    ) -> (RigidBody, Collider) {
        let r = &self.config.robot;
        let body = RigidBodyBuilder::dynamic()
            .pose(pose)
            .linvel(linvel)
            .angvel(angvel)
            // Every robot is driven every step; sleeping would only add wake-up bookkeeping.
            .can_sleep(false)
            .user_data(slot as u128)
            .build();
        // Mass properties are set, not computed from the box: the mass is not uniform (battery
        // and motors on the axle), and the wheel model must use exactly the same m, I, com.
        let local_com = Vector::new((r.center_of_mass_x - r.footprint_center_x) as f32, 0.0);
        let collider = ColliderBuilder::cuboid(
            0.5 * r.footprint_length as f32,
            0.5 * r.footprint_width as f32,
        )
        .translation(Vector::new(r.footprint_center_x as f32, 0.0))
        .mass_properties(MassProperties::new(
            local_com,
            r.mass() as f32,
            r.inertia() as f32,
        ))
        .friction(r.chassis_friction as f32)
        .restitution(0.0)
        .user_data(slot as u128)
        .build();
        (body, collider)
    }

    /// Inserts into region `dst` a copy of slot `i`'s body as it is now; its handle.
    fn insert_copy(&mut self, i: usize, dst: usize) -> RigidBodyHandle {
        let h = self.bodies[i].expect("a body to copy");
        let b = &self.regions[self.region[i] as usize].bodies[h];
        let (pose, lv, w) = (*b.position(), b.linvel(), b.angvel());
        let (body, collider) = self.robot_body(i, pose, lv, w);
        self.regions[dst].insert(body, collider).0
    }

    /// Where to cut the world now: across the simulated robots' longer extent, through their
    /// median; `None` with fewer than two.
    fn choose_cut(&self) -> Option<Cut> {
        // Simulated robots' axle centres (quarantined ones stay, disabled, where they are).
        let live: Vec<[f64; 2]> = (0..self.bodies.len())
            .filter(|&i| self.bodies[i].is_some() && !self.is_quarantined[i])
            .map(|i| [self.truth.x[i], self.truth.y[i]])
            .filter(|p| p[0].is_finite() && p[1].is_finite())
            .collect();
        if live.len() < 2 {
            return None;
        }
        let extent = |k: usize| {
            let (lo, hi) = live
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
                    (lo.min(p[k]), hi.max(p[k]))
                });
            hi - lo
        };
        let axis = if extent(0) >= extent(1) { 0 } else { 1 };
        let mut along: Vec<f64> = live.iter().map(|p| p[axis]).collect();
        // The median; for an even count, halfway between the middle two, so that two robots
        // (or two equal halves) end on either side.
        let (mid, even) = (along.len() / 2, along.len().is_multiple_of(2));
        let (below, &mut upper, _) = along.select_nth_unstable_by(mid, f64::total_cmp);
        let at = if even {
            let lower = below.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            0.5 * (lower + upper)
        } else {
            upper
        };
        // Farthest point of the footprint from the axle centre: how far a body reaches.
        let r = &self.config.robot;
        let reach =
            (r.footprint_center_x.abs() + 0.5 * r.footprint_length).hypot(0.5 * r.footprint_width);
        let hysteresis = 0.1;
        Some(Cut {
            axis: axis as u8,
            at,
            hysteresis,
            // An owned body reaches `hysteresis + reach` past the cut; a body touching it has
            // its axle centre up to `reach` beyond that, and that body's own partners another
            // `2 reach`; plus a margin for rapier's contact prediction distance.
            band: hysteresis + 4.0 * reach + 0.1,
        })
    }

    /// Splits a whole world in two regions if it has grown to [`Self::set_split_min_robots`].
    fn split_if_due(&mut self) {
        // Slots first: a cheap bound on the robots, which need a pass to count.
        if self.cut.is_some()
            || self.bodies.len() < self.split_min_robots
            || self.robot_count() < self.split_min_robots
        {
            return;
        }
        let Some(cut) = self.choose_cut() else {
            return;
        };
        let at = cut.at;
        self.cut = Some(cut);
        let mut second = new_region(&self.config);
        second.integration_parameters = self.regions[0].integration_parameters;
        self.regions.push(second);
        // Bodies past the cut move to region 1, in slot order.
        for i in 0..self.bodies.len() {
            if let Some(h) = self.bodies[i]
                && !self.is_quarantined[i]
                && cut.side(self.truth.x[i], self.truth.y[i]) > at
            {
                let g = self.insert_copy(i, 1);
                self.regions[0].remove_body(h);
                self.bodies[i] = Some(g);
                self.region[i] = 1;
            }
        }
        for i in 0..self.bodies.len() {
            self.place(i);
        }
    }

    /// Simulated robots (not quarantined) owned by each region; `[n, 0]` in one region.
    pub fn robots_per_region(&self) -> [usize; 2] {
        let mut owned = [0; 2];
        for i in 0..self.bodies.len() {
            if self.bodies[i].is_some() && !self.is_quarantined[i] {
                owned[self.region[i] as usize] += 1;
            }
        }
        owned
    }

    /// Moves the cut to the swarm's median again once one region owns more than 3/5 of the
    /// robots, and 16 more than the other (the swarm gathered on one side, or robots left one side): the two cores stay
    /// evenly loaded. `owned` is [`Self::robots_per_region`]. Bodies on the wrong side of the new cut change hands like any crossing
    /// body, through a ghost.
    fn rebalance(&mut self, owned: [usize; 2]) {
        let total = owned[0] + owned[1];
        let (more, fewer) = (owned[0].max(owned[1]), owned[0].min(owned[1]));
        // Not for a handful: a few robots more on one side cost nothing worth a new cut.
        if more * 5 <= total * 3 || more - fewer < 16 {
            return;
        }
        if let Some(cut) = self.choose_cut() {
            self.cut = Some(cut);
            for i in 0..self.bodies.len() {
                self.place(i);
            }
        }
    }

    /// Slot `i` in a split world after its body moved: hands it to the other region once it is
    /// past the hysteresis, and makes or drops its ghost as it enters or leaves the band.
    fn place(&mut self, i: usize) {
        let Some(cut) = self.cut else { return };
        let Some(h) = self.bodies[i] else { return };
        let r = self.region[i] as usize;
        // Ground truth: the body's axle centre after the step, read from a compact array (the
        // body itself is read only when it changes hands).
        let c = cut.side(self.truth.x[i], self.truth.y[i]);
        if self.is_quarantined[i] || !c.is_finite() {
            if let Some(g) = self.ghosts[i].take() {
                self.regions[1 - r].remove_body(g);
            }
            return;
        }
        let want = match r {
            0 if c > cut.at + cut.hysteresis => 1,
            1 if c < cut.at - cut.hysteresis => 0,
            _ => r,
        };
        if want != r {
            // The ghost becomes the body, with the owner's state (the ghost's own step result
            // is discarded like every ghost's), and the old body becomes the ghost.
            let g = match self.ghosts[i] {
                Some(g) => g,
                None => self.insert_copy(i, want),
            };
            let b = &self.regions[r].bodies[h];
            let (pos, lv, w) = (*b.position(), b.linvel(), b.angvel());
            let nb = &mut self.regions[want].bodies[g];
            nb.set_position(pos, true);
            nb.set_linvel(lv, true);
            nb.set_angvel(w, true);
            self.bodies[i] = Some(g);
            self.ghosts[i] = Some(h);
            self.region[i] = want as u8;
        }
        let owner = want;
        // A ghost is made inside the band and dropped a little beyond it, so a body moving
        // along the band's edge does not cost a rapier insert and removal every few steps.
        let off = (c - cut.at).abs();
        match (off < cut.band, off < cut.band + GHOST_KEEP, self.ghosts[i]) {
            (true, _, None) => self.ghosts[i] = Some(self.insert_copy(i, 1 - owner)),
            (_, false, Some(g)) => {
                self.regions[1 - owner].remove_body(g);
                self.ghosts[i] = None;
            }
            _ => {}
        }
    }

    /// Gives every ghost its owner's state, just before the regions step. A ghost whose owner
    /// went non-finite is dropped instead (the owner is quarantined by this step).
    /// The step's work before rapier's solve, in chunks of slots (on the pool if `parallel`):
    /// each robot's floor impulses from its own body; then the new velocities written into
    /// rapier.
    fn before_solve_by_chunks(&mut self, parallel: bool) {
        // Before rapier's solve: floor impulses from each robot's own body, in parallel.
        {
            let ctx = step_inputs!(self);
            let sets = body_sets(&self.regions);
            let run = |start: usize, s: &mut [StepScratch], t: &mut [Todo], p: &mut [[f64; 2]]| {
                for (k, ((s, t), p)) in s.iter_mut().zip(t).zip(p).enumerate() {
                    let i = start + k;
                    *t = match ctx.body_in(i, sets) {
                        Some(body) => ctx.before_solve(i, body, s, p),
                        None => Todo::Skip,
                    };
                }
            };
            if parallel {
                (
                    self.scratch.par_chunks_mut(STEP_CHUNK),
                    self.todo.par_chunks_mut(STEP_CHUNK),
                    self.pushes.par_chunks_mut(STEP_CHUNK),
                )
                    .into_par_iter()
                    .enumerate()
                    .for_each(|(c, (s, t, p))| run(c * STEP_CHUNK, s, t, p));
            } else {
                run(0, &mut self.scratch, &mut self.todo, &mut self.pushes);
            }
        }
        // Serial within each region, in slot order: only bodies whose velocity really changes
        // are written (`get_mut` puts a body on rapier's list of user-modified bodies, which
        // its next step walks: islands, change flags, non-finite checks). A split world's two
        // regions are written side by side.
        let (todo, bodies, region) = (&self.todo, &self.bodies, &self.region);
        let write = |r: usize, rapier: &mut RapierWorld| {
            for (i, t) in todo.iter().enumerate() {
                if let Todo::Velocity { linvel, angvel } = *t
                    && region[i] as usize == r
                    && let Some(body) = bodies[i].and_then(|h| rapier.bodies.get_mut(h))
                {
                    body.set_linvel(linvel, true);
                    body.set_angvel(angvel, true);
                }
            }
        };
        match self.regions.as_mut_slice() {
            [a, b] if parallel => {
                rayon::join(|| write(0, a), || write(1, b));
            }
            regions => {
                for (r, rapier) in regions.iter_mut().enumerate() {
                    write(r, rapier);
                }
            }
        }
    }

    /// The step's rapier solve and the work after it, in chunks of slots (on the pool if
    /// `parallel`): the ghosts synced and rapier stepped (a split world's regions side by side);
    /// the robots rapier quarantined recorded (into `newly`); then each robot's tyres' reaction
    /// to contacts, ground truth and, without encoder noise, odometry.
    fn solve_by_chunks(&mut self, parallel: bool, noisy: bool, newly: &mut Vec<RobotId>) {
        if self.cut.is_some() {
            self.sync_ghosts();
            let (a, b) = self.regions.split_at_mut(1);
            // Not side by side with rapier's `parallel` feature: its step blocks a pool thread
            // on a task of its own, so two steps on a two-thread pool would wait for each other.
            if cfg!(feature = "parallel") {
                a[0].step();
                b[0].step();
            } else {
                rayon::join(|| a[0].step(), || b[0].step());
            }
        } else {
            self.regions[0].step();
        }

        for (r, region) in self.regions.iter().enumerate() {
            for &h in region.quarantine().bodies() {
                if let Some(b) = region.bodies.get(h) {
                    let slot = b.user_data as usize;
                    // A ghost's slot is owned elsewhere: only an owner reports.
                    if slot < self.bodies.len()
                        && self.bodies[slot] == Some(h)
                        && self.region[slot] as usize == r
                        && !self.is_quarantined[slot]
                    {
                        self.is_quarantined[slot] = true;
                        newly.push(RobotId(slot as u32));
                    }
                }
            }
        }

        // After rapier's solve: ground truth (and, without encoder noise, odometry), in parallel.
        {
            let ctx = step_inputs!(self);
            let sets = body_sets(&self.regions);
            let run = |start: usize,
                       s: &mut [StepScratch],
                       t: &mut [Todo],
                       g: &mut [[f64; 2]],
                       mut truth: KinematicsMut<'_>,
                       mut estimate: KinematicsMut<'_>| {
                for (k, ((s, t), g)) in s.iter_mut().zip(t).zip(g).enumerate() {
                    let i = start + k;
                    *t = match ctx.body_in(i, sets) {
                        Some(body) => {
                            let mut kin = Kin::default();
                            let t = ctx.after_solve(i, body, s, g, &mut kin);
                            if t.is_live() {
                                truth.set(k, kin);
                            }
                            t
                        }
                        None => Todo::Skip,
                    };
                    if !noisy && t.is_live() {
                        let mut e = estimate.get(k);
                        ctx.odometry(i, s, *g, None, &mut e);
                        estimate.set(k, e);
                    }
                }
            };
            if parallel {
                (
                    self.scratch.par_chunks_mut(STEP_CHUNK),
                    self.todo.par_chunks_mut(STEP_CHUNK),
                    self.wheel_ground_speeds.par_chunks_mut(STEP_CHUNK),
                    self.truth.par_chunks_mut(STEP_CHUNK),
                    self.estimate.par_chunks_mut(STEP_CHUNK),
                )
                    .into_par_iter()
                    .enumerate()
                    .for_each(|(c, (s, t, g, truth, estimate))| {
                        run(c * STEP_CHUNK, s, t, g, truth, estimate)
                    });
            } else {
                run(
                    0,
                    &mut self.scratch,
                    &mut self.todo,
                    &mut self.wheel_ground_speeds,
                    self.truth.as_mut(),
                    self.estimate.as_mut(),
                );
            }
        }
    }

    /// The step's work before rapier's solve in a split world, on a thread per region: each
    /// robot's floor impulses from its own body, and the new velocities written into the
    /// region's rapier world in slot order (the order its list of modified bodies records).
    fn before_solve_by_region(&mut self) {
        let n = self.bodies.len();
        let ctx = step_inputs!(self);
        let scratch = DisjointSlice::new(&mut self.scratch);
        let todo = DisjointSlice::new(&mut self.todo);
        let pushes = DisjointSlice::new(&mut self.pushes);
        let pass = |r: usize, rapier: &mut RapierWorld| {
            for i in (0..n).filter(|&i| ctx.region[i] as usize == r) {
                // SAFETY: slot `i` is region `r`'s, and only this closure works on region `r`;
                // `region` does not change during the join, and each slot is taken once.
                let (s, t, p) = unsafe { (scratch.at_mut(i), todo.at_mut(i), pushes.at_mut(i)) };
                *t = match ctx.body(i, &rapier.bodies) {
                    Some(body) => ctx.before_solve(i, body, s, p),
                    None => Todo::Skip,
                };
                if let Todo::Velocity { linvel, angvel } = *t
                    && let Some(body) = ctx.bodies[i].and_then(|h| rapier.bodies.get_mut(h))
                {
                    body.set_linvel(linvel, true);
                    body.set_angvel(angvel, true);
                }
            }
        };
        let (a, b) = self.regions.split_at_mut(1);
        rayon::join(|| pass(0, &mut a[0]), || pass(1, &mut b[0]));
    }

    /// The step's rapier solve and the work after it in a split world, on a thread per region:
    /// rapier's step; the region's robots rapier quarantined (returned, per region, for the
    /// caller to record); then for every other robot of the region the tyres' reaction to
    /// contacts (its move written into rapier at once, in slot order), ground truth and,
    /// without encoder noise, odometry.
    fn solve_by_region(&mut self, noisy: bool) -> [Vec<usize>; 2] {
        let n = self.bodies.len();
        let ctx = step_inputs!(self);
        let scratch = DisjointSlice::new(&mut self.scratch);
        let todo = DisjointSlice::new(&mut self.todo);
        let ground = DisjointSlice::new(&mut self.wheel_ground_speeds);
        let truth = RegionKinematics::new(&mut self.truth);
        let estimate = RegionKinematics::new(&mut self.estimate);
        let pass = |r: usize, rapier: &mut RapierWorld| -> Vec<usize> {
            rapier.step();
            let mut newly = Vec::new(); // allocates only if something is quarantined
            for &h in rapier.quarantine().bodies() {
                if let Some(b) = rapier.bodies.get(h) {
                    let slot = b.user_data as usize;
                    // A ghost's slot is owned elsewhere: only an owner reports.
                    if slot < n
                        && ctx.bodies[slot] == Some(h)
                        && ctx.region[slot] as usize == r
                        && !ctx.is_quarantined[slot]
                        && !newly.contains(&slot)
                    {
                        newly.push(slot);
                    }
                }
            }
            for i in (0..n).filter(|&i| ctx.region[i] as usize == r) {
                // SAFETY: as in `before_solve_by_region`.
                let (s, t, g) = unsafe { (scratch.at_mut(i), todo.at_mut(i), ground.at_mut(i)) };
                let body = if !newly.is_empty() && newly.contains(&i) {
                    None
                } else {
                    ctx.body(i, &rapier.bodies)
                };
                *t = match body {
                    Some(body) => {
                        let mut kin = Kin::default();
                        let t = ctx.after_solve(i, body, s, g, &mut kin);
                        if t.is_live() {
                            // SAFETY: as above.
                            unsafe { truth.set(i, kin) };
                        }
                        t
                    }
                    None => Todo::Skip,
                };
                if !noisy && t.is_live() {
                    // SAFETY: as above.
                    unsafe {
                        let mut e = estimate.get(i);
                        ctx.odometry(i, s, *g, None, &mut e);
                        estimate.set(i, e);
                    }
                }
                if let Todo::Move {
                    pose,
                    linvel,
                    angvel,
                } = *t
                {
                    if let Some(body) = ctx.bodies[i].and_then(|h| rapier.bodies.get_mut(h)) {
                        body.set_position(pose, true);
                        body.set_linvel(linvel, true);
                        body.set_angvel(angvel, true);
                    }
                    // Written: the serial pass only draws its noise.
                    *t = Todo::Keep;
                }
            }
            newly
        };
        let (a, b) = self.regions.split_at_mut(1);
        let (n0, n1) = rayon::join(|| pass(0, &mut a[0]), || pass(1, &mut b[0]));
        [n0, n1]
    }

    fn sync_ghosts(&mut self) {
        let (a, b) = self.regions.split_at_mut(1);
        let (a, b) = (&mut a[0], &mut b[0]);
        for i in 0..self.ghosts.len() {
            let (Some(g), Some(h)) = (self.ghosts[i], self.bodies[i]) else {
                continue;
            };
            let (from, to) = if self.region[i] == 0 {
                (&a.bodies, &mut b.bodies)
            } else {
                (&b.bodies, &mut a.bodies)
            };
            let o = &from[h];
            let (pos, lv, w) = (*o.position(), o.linvel(), o.angvel());
            let finite = pos.translation.is_finite()
                && pos.rotation.re.is_finite()
                && pos.rotation.im.is_finite()
                && lv.is_finite()
                && w.is_finite();
            if finite {
                let gb = &mut to[g];
                gb.set_position(pos, true);
                gb.set_linvel(lv, true);
                gb.set_angvel(w, true);
            } else {
                let dst = if self.region[i] == 0 {
                    &mut *b
                } else {
                    &mut *a
                };
                dst.remove_body(g);
                self.ghosts[i] = None;
            }
        }
    }

    /// Adds a robot at rest at `pose` and returns its id: the lowest free slot.
    ///
    /// Its odometry starts at the true pose (a robot knows where it was put down).
    pub fn add_robot(&mut self, pose: RobotPose) -> Result<RobotId, WorldError> {
        for (n, v) in [
            ("pose.x", pose.x),
            ("pose.y", pose.y),
            ("pose.theta", pose.theta),
        ] {
            crate::error::finite(n, v)?;
        }
        if !self.config.arena.contains(pose.x, pose.y) {
            return Err(invalid(
                "pose",
                format!("({}, {}) is outside the arena", pose.x, pose.y),
            ));
        }
        let slot = match self.free.pop_first() {
            Some(s) => s as usize,
            None => {
                let n = self.bodies.len() + 1;
                self.bodies.push(None);
                self.is_quarantined.push(false);
                self.commands.push(WheelSpeeds::default());
                self.pushes.push([0.0; 2]);
                self.truth.resize(n);
                self.estimate.resize(n);
                self.wheel_ground_speeds.push([0.0; 2]);
                self.odo_scale.push([0.0; 2]);
                self.scratch.push(StepScratch::default());
                self.todo.push(Todo::Skip);
                self.region.push(0);
                self.ghosts.push(None);
                n - 1
            }
        };
        let theta = wrap_angle(pose.theta);
        let pose = RobotPose { theta, ..pose };
        let at = Pose::new(Vector::new(pose.x as f32, pose.y as f32), theta as f32);
        let (body, collider) = self.robot_body(slot, at, Vector::ZERO, 0.0);
        let r = if self.cut.is_some_and(|c| c.side(pose.x, pose.y) > c.at) {
            1
        } else {
            0
        };
        let (h, _) = self.regions[r].insert(body, collider);
        self.bodies[slot] = Some(h);
        self.region[slot] = r as u8;
        self.ghosts[slot] = None;
        self.is_quarantined[slot] = false;
        self.commands[slot] = WheelSpeeds::default();
        self.pushes[slot] = [0.0; 2];
        self.truth.set_pose(slot, pose);
        self.estimate.set_pose(slot, pose);
        self.wheel_ground_speeds[slot] = [0.0; 2];
        let s = self.config.odometry.scale_error_std;
        self.odo_scale[slot] = [
            s * gaussian(&mut self.odo_rng),
            s * gaussian(&mut self.odo_rng),
        ];
        self.place(slot);
        Ok(RobotId(slot as u32))
    }

    /// Removes a robot (simulated or quarantined); its slot becomes free for the next `add_robot`.
    pub fn remove_robot(&mut self, id: RobotId) -> Result<(), WorldError> {
        let i = id.index();
        let h = self
            .bodies
            .get(i)
            .copied()
            .flatten()
            .ok_or(WorldError::UnknownRobot(id))?;
        self.regions[self.region[i] as usize].remove_body(h);
        if let Some(g) = self.ghosts[i].take() {
            self.regions[1 - self.region[i] as usize].remove_body(g);
        }
        self.bodies[i] = None;
        self.is_quarantined[i] = false;
        self.commands[i] = WheelSpeeds::default();
        self.pushes[i] = [0.0; 2];
        self.quarantined.retain(|&q| q != id);
        self.free.insert(id.0);
        Ok(())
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

    /// The odometry estimate of every slot (what [`Self::sense`] reports when odometry is on).
    pub fn estimated_poses(&self) -> &Kinematics {
        &self.estimate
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
    /// [`Self::set_parallel_min_slots`] slots or more: in chunks on rayon's pool, or, for a
    /// world split in two regions, on one thread per region around its own rapier step. Each
    /// robot's values depend on
    /// its own body and buffers only; what has to happen in robot order (writes into rapier,
    /// which records the bodies it hands out mutably in that order; the encoder noise draws;
    /// the quarantine list) is done by serial passes in between. The results are the same
    /// bits for any number of threads, serial or parallel.
    pub fn step(&mut self) -> Result<(), WorldError> {
        self.split_if_due();
        let dt = self.config.dt;
        let n = self.bodies.len();
        let parallel = n >= self.parallel_min_slots && rayon::current_num_threads() > 1;
        let noisy = self.config.odometry.encoder_noise_std > 0.0;

        // A split world on a pool of two or more threads: each region's thread does all of its
        // robots' work around its own rapier step, in two joins per step instead of four (the
        // ghosts are synced in between). On a loaded two-core machine waking the pool's other thread
        // cost about as much as a 1,000-robot pass itself, so the passes were no faster in
        // parallel than serially. Not with rapier's `parallel` feature (see `solve_by_chunks`).
        let fused = parallel && self.cut.is_some() && !cfg!(feature = "parallel");
        let mut newly: Vec<RobotId> = Vec::new(); // allocates only if something is quarantined
        if fused {
            self.before_solve_by_region();
            self.sync_ghosts();
            for (r, slots) in self.solve_by_region(noisy).into_iter().enumerate() {
                for slot in slots {
                    debug_assert_eq!(self.region[slot] as usize, r);
                    self.is_quarantined[slot] = true;
                    newly.push(RobotId(slot as u32));
                }
            }
        } else {
            self.before_solve_by_chunks(parallel);
            self.solve_by_chunks(parallel, noisy, &mut newly);
        }
        self.time += dt;

        // Serial, in slot order: bodies the tyres moved (unless a region's thread wrote them),
        // the quarantine list, and the encoder noise (one stream, drawn robot by robot, left
        // wheel then right).
        for (i, t) in self.todo.iter().enumerate() {
            match *t {
                Todo::Skip | Todo::Velocity { .. } => continue,
                Todo::Quarantine => {
                    self.is_quarantined[i] = true;
                    newly.push(RobotId(i as u32));
                    continue;
                }
                Todo::Move {
                    pose,
                    linvel,
                    angvel,
                } => {
                    if let Some(body) = self.bodies[i]
                        .and_then(|h| self.regions[self.region[i] as usize].bodies.get_mut(h))
                    {
                        body.set_position(pose, true);
                        body.set_linvel(linvel, true);
                        body.set_angvel(angvel, true);
                    }
                }
                Todo::Keep => {}
            }
            if noisy {
                self.scratch[i].noise = [gaussian(&mut self.odo_rng), gaussian(&mut self.odo_rng)];
            }
        }
        if noisy {
            let ctx = step_inputs!(self);
            let ground = &self.wheel_ground_speeds;
            let run = |start: usize,
                       s: &mut [StepScratch],
                       t: &[Todo],
                       mut estimate: KinematicsMut<'_>| {
                for (k, (s, t)) in s.iter_mut().zip(t).enumerate() {
                    if t.is_live() {
                        let i = start + k;
                        let noise = Some(s.noise);
                        let mut e = estimate.get(k);
                        ctx.odometry(i, s, ground[i], noise, &mut e);
                        estimate.set(k, e);
                    }
                }
            };
            if parallel {
                (
                    self.scratch.par_chunks_mut(STEP_CHUNK),
                    self.todo.par_chunks(STEP_CHUNK),
                    self.estimate.par_chunks_mut(STEP_CHUNK),
                )
                    .into_par_iter()
                    .enumerate()
                    .for_each(|(c, (s, t, estimate))| run(c * STEP_CHUNK, s, t, estimate));
            } else {
                run(0, &mut self.scratch, &self.todo, self.estimate.as_mut());
            }
        }

        newly.sort_unstable();
        newly.dedup();
        for &id in &newly {
            let i = id.index();
            self.commands[i] = WheelSpeeds::default();
            if let Some(b) =
                self.bodies[i].and_then(|h| self.regions[self.region[i] as usize].bodies.get_mut(h))
            {
                b.set_enabled(false);
            }
            self.quarantined.push(id);
        }
        // A split world: bodies that crossed change hands, ghosts follow the band.
        if let Some(cut) = self.cut {
            // Most robots are far from the cut and stay put: a branch-light scan over compact
            // arrays picks the few that `place` must look at.
            let lo = cut.at - cut.hysteresis;
            let hi = cut.at + cut.hysteresis;
            // Robots each region owns after the scan, counted on the way (see `rebalance`).
            let mut owned = [0; 2];
            for i in 0..self.bodies.len() {
                let c = cut.side(self.truth.x[i], self.truth.y[i]);
                let off = (c - cut.at).abs();
                let crossed = if self.region[i] == 0 { c > hi } else { c < lo };
                let ghost_ok = if self.ghosts[i].is_some() {
                    off < cut.band + GHOST_KEEP
                } else {
                    off >= cut.band
                };
                // NaN fails every comparison: `ghost_ok` false, so `place` sees it.
                if self.bodies[i].is_some() && (crossed || !ghost_ok || self.is_quarantined[i]) {
                    self.place(i);
                }
                owned[self.region[i] as usize] +=
                    usize::from(self.bodies[i].is_some() && !self.is_quarantined[i]);
            }
            debug_assert_eq!(owned, self.robots_per_region());
            self.rebalance(owned);
        }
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

    /// Fills `frame` with what each robot knows: its pose and velocity (the odometry estimate,
    /// or ground truth when odometry is disabled) and the neighbours it senses.
    ///
    /// A neighbour is sensed when its axle centre is within `sensing.range` of the robot's
    /// (true positions: range is physics); it is then reported, with Gaussian noise of
    /// `noise_std` on each coordinate and unless dropped out, as a relative position in the
    /// robot's own frame. Up to `min(sensing.max_neighbours, frame.max_neighbours)` are kept,
    /// nearest (as measured) first. Candidates come from a uniform grid over the true positions
    /// (cells of side R, rebuilt at each call), never from a scan over all pairs.
    ///
    /// `frame` is resized to [`Self::slot_count`] if needed; free and quarantined slots are
    /// marked inactive with no neighbours.
    pub fn sense(&mut self, frame: &mut SensorFrame) {
        let n = self.bodies.len();
        // Every array at its size for `n` robots (a no-op when they are; a frame resized by
        // hand is made whole, not indexed out of bounds, and the parallel chunks line up).
        frame.resize(n);
        let params = self.config.sensing;
        let k = params.max_neighbours.min(frame.max_neighbours);
        let fk = frame.max_neighbours;
        let range2 = params.range * params.range;
        let reported = if self.config.odometry.enabled {
            &self.estimate
        } else {
            &self.truth
        };
        self.sensed.clear();
        self.sensed
            .extend((0..n).map(|i| self.bodies[i].is_some() && !self.is_quarantined[i]));
        // Candidates from a uniform grid over the true positions (the ones the range test
        // uses), rebuilt here in O(N): it reads only the world's own position arrays, where a
        // query of rapier's broad-phase BVH walks the tree and reads every candidate collider
        // to learn whose it is. The grid's test is strict (d² < r²) and the range inclusive,
        // so it is built a hair wider and the exact test below decides, as before.
        let reach = params.range * (1.0 + 1e-9) + 1e-12;
        if k > 0 {
            self.grid
                .rebuild(reach, &self.truth.x, &self.truth.y, &self.sensed);
        }
        let ctx = SenseInputs {
            k,
            fk,
            range2,
            reach,
            dropout: params.dropout,
            noise_std: params.noise_std,
            sensed: &self.sensed,
            reported,
            truth: &self.truth,
            grid: &self.grid,
        };
        // Without noise or dropout sensing draws nothing, so robots are sensed side by side,
        // in chunks of slots; the draws of a noisy sensor are one stream, robot by robot.
        let chunks = n.div_ceil(SENSE_CHUNK).max(1);
        let parallel = params.noise_std == 0.0
            && params.dropout == 0.0
            && fk > 0
            && n >= self.parallel_min_slots
            && rayon::current_num_threads() > 1;
        let needed = if parallel { chunks } else { 1 };
        if self.sense_scratch.len() < needed {
            self.sense_scratch
                .resize_with(needed, SenseScratch::default);
        }
        if parallel {
            (
                frame_chunks(frame, SENSE_CHUNK),
                self.sense_scratch.par_iter_mut(),
            )
                .into_par_iter()
                .enumerate()
                .for_each(|(c, (mut out, scratch))| {
                    for j in 0..out.active.len() {
                        ctx.sense_robot(c * SENSE_CHUNK + j, j, &mut out, scratch, None);
                    }
                });
        } else {
            let mut out = FrameChunk::whole(frame);
            let scratch = &mut self.sense_scratch[0];
            for i in 0..n {
                ctx.sense_robot(i, i, &mut out, scratch, Some(&mut self.sense_rng));
            }
        }
    }
}

/// Robots per chunk of noise-free sensing spread over the pool: at 10,000 robots about 40
/// chunks of a few tens of microseconds each.
const SENSE_CHUNK: usize = 256;

/// Per-robot sensing scratch: (true squared distance, slot) of the candidates, and (measured
/// squared distance, dx, dy in the robot frame, rank by true distance) of the readings.
#[derive(Debug, Clone, Default)]
struct SenseScratch {
    candidates: Vec<(f64, u32)>,
    readings: Vec<(f64, f64, f64, u32)>,
}

/// What sensing one robot reads, shared by every chunk.
struct SenseInputs<'a> {
    /// Neighbours reported at most.
    k: usize,
    /// Neighbour slots a robot in the frame.
    fk: usize,
    range2: f64,
    /// Radius of the grid query (a hair over the range; the exact test decides).
    reach: f64,
    dropout: f64,
    noise_std: f64,
    sensed: &'a [bool],
    /// The poses reported (the odometry estimate, or ground truth without odometry).
    reported: &'a Kinematics,
    truth: &'a Kinematics,
    grid: &'a UniformGrid,
}

impl SenseInputs<'_> {
    /// Robot `i`'s readings into `out` at `j`. `rng` draws the dropout and noise; without it
    /// (only used when both are off) nothing is drawn.
    fn sense_robot(
        &self,
        i: usize,
        j: usize,
        out: &mut FrameChunk<'_>,
        scratch: &mut SenseScratch,
        mut rng: Option<&mut ChaCha8Rng>,
    ) {
        let (k, fk) = (self.k, self.fk);
        let active = self.sensed[i];
        out.active[j] = active;
        out.neighbour_count[j] = 0;
        if !active {
            return;
        }
        out.pose.set(j, self.reported.kin(i));
        if k == 0 {
            return;
        }
        let truth = self.truth;
        let (x, y) = (truth.x[i], truth.y[i]);
        let range2 = self.range2;
        scratch.candidates.clear();
        let candidates = &mut scratch.candidates;
        // The grid's d² is `(x_j − x)² + (y_j − y)²` from copies of the same f64 positions:
        // bit for bit the distance the BVH path computed.
        self.grid.for_each_within(x, y, self.reach, |n, _, _, d2| {
            if n != i && d2 <= range2 {
                candidates.push((d2, n as u32));
            }
        });
        // Sorted by true distance (ties by id) so the noise draws do not depend on the
        // grid's traversal order.
        candidates.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let (s, c) = truth.theta[i].sin_cos();
        scratch.readings.clear();
        for (rank, &(_, n)) in scratch.candidates.iter().enumerate() {
            let n = n as usize;
            if self.dropout > 0.0
                && rng
                    .as_deref_mut()
                    .is_some_and(|r| rand::Rng::random_bool(r, self.dropout))
            {
                continue;
            }
            let dx = truth.x[n] - x;
            let dy = truth.y[n] - y;
            // Into the robot's own frame (x forward, y left), where its sensor is mounted.
            let mut rx = c * dx + s * dy;
            let mut ry = -s * dx + c * dy;
            if self.noise_std > 0.0
                && let Some(r) = rng.as_deref_mut()
            {
                rx += self.noise_std * gaussian(r);
                ry += self.noise_std * gaussian(r);
            }
            scratch
                .readings
                .push((rx * rx + ry * ry, rx, ry, rank as u32));
        }
        // Equal measured distances keep the true-distance order. (Unstable sort with an
        // explicit tie-break: the stable sort would allocate a merge buffer.)
        scratch
            .readings
            .sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.3.cmp(&b.3)));
        let m = scratch.readings.len().min(k);
        for (slot, r) in scratch.readings[..m].iter().enumerate() {
            out.neighbour_dx[j * fk + slot] = r.1;
            out.neighbour_dy[j * fk + slot] = r.2;
        }
        out.neighbour_count[j] = m as u32;
    }
}

/// A [`SensorFrame`]'s arrays over a range of slots.
struct FrameChunk<'a> {
    active: &'a mut [bool],
    /// The reported poses and velocities.
    pose: KinematicsMut<'a>,
    neighbour_count: &'a mut [u32],
    neighbour_dx: &'a mut [f64],
    neighbour_dy: &'a mut [f64],
}

impl<'a> FrameChunk<'a> {
    fn whole(f: &'a mut SensorFrame) -> Self {
        Self {
            active: &mut f.active,
            pose: KinematicsMut::new([
                &mut f.x,
                &mut f.y,
                &mut f.theta,
                &mut f.vx,
                &mut f.vy,
                &mut f.omega,
            ]),
            neighbour_count: &mut f.neighbour_count,
            neighbour_dx: &mut f.neighbour_dx,
            neighbour_dy: &mut f.neighbour_dy,
        }
    }
}

/// `frame` in chunks of `chunk` slots (the neighbour arrays in chunks of `chunk` robots'
/// slots). Its arrays must be sized for one number of robots and `max_neighbours` must not be
/// 0: the chunks are zipped, and the neighbour arrays would have none.
fn frame_chunks(
    frame: &mut SensorFrame,
    chunk: usize,
) -> impl IndexedParallelIterator<Item = FrameChunk<'_>> {
    let nc = chunk * frame.max_neighbours;
    let pose = kinematics_chunks(
        [
            &mut frame.x,
            &mut frame.y,
            &mut frame.theta,
            &mut frame.vx,
            &mut frame.vy,
            &mut frame.omega,
        ],
        chunk,
    );
    (
        frame.active.par_chunks_mut(chunk),
        pose,
        frame.neighbour_count.par_chunks_mut(chunk),
        frame.neighbour_dx.par_chunks_mut(nc),
        frame.neighbour_dy.par_chunks_mut(nc),
    )
        .into_par_iter()
        .map(
            |(active, pose, neighbour_count, neighbour_dx, neighbour_dy)| FrameChunk {
                active,
                pose,
                neighbour_count,
                neighbour_dx,
                neighbour_dy,
            },
        )
}

/// First bytes of a [`PhysicsWorld::snapshot`]: format name and version.
const SNAPSHOT_MAGIC: &[u8; 8] = b"ISWORLD2";

/// [`WorldConfig`] through its TOML text (Rust prints floats so that they read back exactly).
mod config_as_toml {
    use super::WorldConfig;
    use serde::{Deserialize, Deserializer, Serializer, de::Error as _, ser::Error as _};

    pub fn serialize<S: Serializer>(c: &WorldConfig, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&toml::to_string(c).map_err(S::Error::custom)?)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<WorldConfig, D::Error> {
        let text = String::deserialize(d)?;
        toml::from_str(&text).map_err(D::Error::custom)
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

impl PhysicsWorld {
    /// The whole state of the world as bytes: the rapier sets, broad and narrow phase (with
    /// their contact caches, which warm-start the solver), the configuration, every per-robot
    /// buffer (commands, pending pushes, ground truth, odometry and its scale errors, quarantine
    /// flags), both noise generators mid-stream, and the time.
    ///
    /// [`Self::restore`] or [`Self::from_snapshot`] of these bytes continues bit for bit as this
    /// world would. The format is postcard behind an 8-byte tag; it is meant for this build (a
    /// rollback, an FMU state), not as an archive format across versions.
    pub fn snapshot(&self) -> Vec<u8> {
        let out = SNAPSHOT_MAGIC.to_vec();
        // Serialising plain data into a Vec cannot fail.
        postcard::to_extend(self, out).expect("the world state is always serialisable")
    }

    /// A world rebuilt from [`Self::snapshot`] bytes (any configuration, any slot count).
    pub fn from_snapshot(bytes: &[u8]) -> Result<Self, WorldError> {
        let bad = |m: String| WorldError::BadSnapshot(m);
        let body = bytes
            .strip_prefix(SNAPSHOT_MAGIC.as_slice())
            .ok_or_else(|| {
                bad(format!(
                    "{} bytes that do not start with the world snapshot tag {:?}",
                    bytes.len(),
                    std::str::from_utf8(SNAPSHOT_MAGIC).unwrap_or_default()
                ))
            })?;
        let mut w: PhysicsWorld = postcard::from_bytes(body)
            .map_err(|e| bad(format!("the {} bytes do not decode: {e}", bytes.len())))?;
        w.config
            .validate()
            .map_err(|e| bad(format!("its configuration is invalid: {e}")))?;
        let n = w.bodies.len();
        let per_slot = [
            ("quarantine flags", w.is_quarantined.len()),
            ("commands", w.commands.len()),
            ("pushes", w.pushes.len()),
            ("ground truth", w.truth.x.len()),
            ("odometry", w.estimate.x.len()),
            ("wheel speeds", w.wheel_ground_speeds.len()),
            ("odometry scale errors", w.odo_scale.len()),
            ("regions", w.region.len()),
            ("ghosts", w.ghosts.len()),
        ];
        if let Some((what, len)) = per_slot.iter().find(|(_, len)| *len != n) {
            return Err(bad(format!(
                "it has {len} {what} for {n} robot slots (corrupt)"
            )));
        }
        let regions = if w.cut.is_some() { 2 } else { 1 };
        if w.regions.len() != regions {
            return Err(bad(format!(
                "it has {} rapier worlds for {regions} regions (corrupt)",
                w.regions.len()
            )));
        }
        for (i, h) in w.bodies.iter().enumerate() {
            let r = w.region[i] as usize;
            let in_region = |r: usize, h: RigidBodyHandle| {
                w.regions.get(r).is_some_and(|w| w.bodies.get(h).is_some())
            };
            if let Some(h) = h
                && !in_region(r, *h)
            {
                return Err(bad(format!(
                    "slot {i} names a body that is not in it (corrupt)"
                )));
            }
            if let Some(g) = w.ghosts[i]
                && (h.is_none() || !in_region(1 - r.min(1), g))
            {
                return Err(bad(format!(
                    "slot {i} names a ghost that is not in it (corrupt)"
                )));
            }
        }
        w.geom = derived(&w.config);
        w.scratch = vec![StepScratch::default(); n];
        w.todo = vec![Todo::Skip; n];
        Ok(w)
    }

    /// Rolls this world back (or forward) to [`Self::snapshot`] bytes of a world with the same
    /// configuration and the same number of robot slots; on error the world is unchanged.
    pub fn restore(&mut self, bytes: &[u8]) -> Result<(), WorldError> {
        let w = Self::from_snapshot(bytes)?;
        if w.bodies.len() != self.bodies.len() {
            return Err(WorldError::BadSnapshot(format!(
                "the snapshot has {} robot slots, this world {}",
                w.bodies.len(),
                self.bodies.len()
            )));
        }
        if w.config != self.config {
            return Err(WorldError::BadSnapshot(format!(
                "the snapshot is of a world with another configuration{}",
                if w.config.seed != self.config.seed {
                    format!(" (seed {}, this world {})", w.config.seed, self.config.seed)
                } else {
                    String::new()
                }
            )));
        }
        let (parallel_min_slots, split_min_robots) =
            (self.parallel_min_slots, self.split_min_robots);
        *self = w;
        self.parallel_min_slots = parallel_min_slots;
        self.split_min_robots = split_min_robots;
        Ok(())
    }
}

/// A heading (rad) with its sine and cosine.
#[derive(Debug, Clone, Copy)]
struct Heading {
    theta: f64,
    sin: f64,
    cos: f64,
}

impl Default for Heading {
    /// No heading: NaN matches no key, so the first lookup computes.
    fn default() -> Self {
        Self {
            theta: f64::NAN,
            sin: f64::NAN,
            cos: f64::NAN,
        }
    }
}

impl Heading {
    fn of(theta: f64) -> Self {
        let (sin, cos) = theta.sin_cos();
        Self { theta, sin, cos }
    }

    /// The heading of a body's rotation (rapier's unit complex number `(re, im)`, in f32): its
    /// angle, with the components, renormalised in f64, as sine and cosine. They are the
    /// orientation rapier has for the body (its collider is placed with them), and they cost a
    /// square root where `theta.sin_cos()` costs a libm call (`sin_cos` took 7% of the
    /// processor time of a coupled 10,000-robot run).
    fn of_rotation(rot: &Rotation) -> Self {
        let theta = rot.angle() as f64;
        let (re, im) = (rot.re as f64, rot.im as f64);
        let inv = 1.0 / (re * re + im * im).sqrt();
        if !inv.is_finite() {
            // Not a rotation (zero or non-finite): the checks after the step quarantine the
            // body; until then its heading is that of its angle.
            return Self::of(theta);
        }
        Self {
            theta,
            sin: im * inv,
            cos: re * inv,
        }
    }

    fn sin_cos(&self) -> (f64, f64) {
        (self.sin, self.cos)
    }

    /// `theta.sin_cos()`, computed only if `theta` is not the heading held (bit for bit). For
    /// headings made by [`Self::of`] only (the odometry's): one made by [`Self::of_rotation`]
    /// holds its rotation's components, not `theta.sin_cos()`.
    fn sin_cos_of(&mut self, theta: f64) -> (f64, f64) {
        if theta.to_bits() != self.theta.to_bits() {
            *self = Self::of(theta);
        }
        self.sin_cos()
    }
}

/// The [`Heading`] of a body's rotation (a unit complex number in f32), with the rotation it
/// came from. Compared bit for bit: ±0 differ (`atan2(±0, −1)` is ±π).
#[derive(Debug, Clone, Copy)]
struct HeadingCache {
    re: u32,
    im: u32,
    heading: Heading,
}

impl Default for HeadingCache {
    fn default() -> Self {
        // A NaN rotation: no body has one that passes the finiteness checks.
        Self {
            re: f32::NAN.to_bits(),
            im: f32::NAN.to_bits(),
            heading: Heading::default(),
        }
    }
}

impl HeadingCache {
    fn heading_of(&mut self, rot: &Rotation) -> Heading {
        let (re, im) = (rot.re.to_bits(), rot.im.to_bits());
        if re != self.re || im != self.im {
            *self = Self {
                re,
                im,
                heading: Heading::of_rotation(rot),
            };
        }
        self.heading
    }
}

/// Where a split world is cut in two regions (see [`PhysicsWorld::set_split_min_robots`]).
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
struct Cut {
    /// 0: the cut is the line x = `at`; 1: y = `at`.
    axis: u8,
    /// The coordinate of the cut (m): the median robot's when the world split.
    at: f64,
    /// How far past the cut a body goes before the other region takes it over (m): a body
    /// on the line does not change hands every step.
    hysteresis: f64,
    /// How far from the cut a body gets a ghost in the other region (m); the ghost is dropped
    /// [`GHOST_KEEP`] beyond.
    band: f64,
}

impl Cut {
    /// A point's coordinate across the cut.
    fn side(&self, x: f64, y: f64) -> f64 {
        if self.axis == 0 { x } else { y }
    }
}

/// How far past its band a ghost is kept before it is dropped (m).
const GHOST_KEEP: f64 = 0.25;

/// Default of [`PhysicsWorld::set_split_min_robots`]: below it rapier's step is too short to
/// pay for the fork-joins of two regions (`examples/coupled_step.rs` compares split and whole).
pub const SPLIT_MIN_ROBOTS: usize = 768;

fn default_split_min_robots() -> usize {
    SPLIT_MIN_ROBOTS
}

/// Robots per chunk of the step's parallel per-robot work: about a hundred microseconds of
/// work each at 10,000 robots (~40 chunks to balance over the pool), and three or four chunks
/// from [`PARALLEL_MIN_SLOTS`], so neither core waits long for the other's last chunk.
const STEP_CHUNK: usize = 256;

/// Default of [`PhysicsWorld::set_parallel_min_slots`]: the same as [`SPLIT_MIN_ROBOTS`],
/// since the two pay together (see there). Alone, the parallel passes took 0.93 of the serial
/// ones' time at 1,000 robots and lost at 600.
pub const PARALLEL_MIN_SLOTS: usize = 768;

fn default_parallel_min_slots() -> usize {
    PARALLEL_MIN_SLOTS
}

/// Per-robot scratch of one step.
#[derive(Debug, Clone, Copy, Default)]
struct StepScratch {
    /// Heading of the body at the start of the current step.
    pre_heading: Heading,
    /// Heading of the body as last computed, keyed by its rotation: a body the step did not
    /// move again starts the next step where the last one ended, without a second `atan2` and
    /// `sin_cos`.
    heading: HeadingCache,
    /// Sine and cosine of the odometry heading, keyed by the heading.
    estimate_heading: Heading,
    /// Velocity of the body after this step's floor impulses, before rapier's solve.
    pre_vel: BodyVelocity,
    /// Centre of mass of the body at the start of the step (m).
    pre_com: [f64; 2],
    /// Floor impulses applied before rapier's solve this step.
    pre_impulses: PatchImpulses,
    /// This step's encoder noise draws, `[left, right]` (standard normal).
    noise: [f64; 2],
}

/// What a serial pass of the step does for one robot after a parallel pass computed it.
#[derive(Debug, Clone, Copy)]
enum Todo {
    /// Not stepped (free slot, quarantined, or no body).
    Skip,
    /// Stepped; nothing to write into rapier.
    Keep,
    /// Before rapier's solve: the velocity after the floor impulses.
    Velocity { linvel: Vector, angvel: f32 },
    /// After rapier's solve: the tyres reacted to a contact, moving the body.
    Move {
        pose: Pose,
        linvel: Vector,
        angvel: f32,
    },
    /// After rapier's solve: its state went non-finite or its body is disabled.
    Quarantine,
}

impl Todo {
    /// Whether the robot got its ground truth this step (and takes odometry).
    fn is_live(&self) -> bool {
        matches!(self, Todo::Keep | Todo::Move { .. })
    }
}

/// One slot of [`Kinematics`].
#[derive(Debug, Clone, Copy, Default)]
struct Kin {
    x: f64,
    y: f64,
    theta: f64,
    vx: f64,
    vy: f64,
    omega: f64,
}

/// Mutable views of [`Kinematics`]' arrays over a range of slots.
struct KinematicsMut<'a> {
    x: &'a mut [f64],
    y: &'a mut [f64],
    theta: &'a mut [f64],
    vx: &'a mut [f64],
    vy: &'a mut [f64],
    omega: &'a mut [f64],
}

impl<'a> KinematicsMut<'a> {
    /// The view of `[x, y, theta, vx, vy, omega]`.
    fn new([x, y, theta, vx, vy, omega]: [&'a mut [f64]; 6]) -> Self {
        Self {
            x,
            y,
            theta,
            vx,
            vy,
            omega,
        }
    }

    fn get(&self, k: usize) -> Kin {
        Kin {
            x: self.x[k],
            y: self.y[k],
            theta: self.theta[k],
            vx: self.vx[k],
            vy: self.vy[k],
            omega: self.omega[k],
        }
    }

    fn set(&mut self, k: usize, v: Kin) {
        self.x[k] = v.x;
        self.y[k] = v.y;
        self.theta[k] = v.theta;
        self.vx[k] = v.vx;
        self.vy[k] = v.vy;
        self.omega[k] = v.omega;
    }
}

impl Kinematics {
    /// The six arrays, in [`KinematicsMut::new`]'s order.
    fn arrays(&mut self) -> [&mut [f64]; 6] {
        [
            &mut self.x,
            &mut self.y,
            &mut self.theta,
            &mut self.vx,
            &mut self.vy,
            &mut self.omega,
        ]
    }

    fn as_mut(&mut self) -> KinematicsMut<'_> {
        KinematicsMut::new(self.arrays())
    }

    /// The arrays in chunks of `chunk` slots.
    fn par_chunks_mut(
        &mut self,
        chunk: usize,
    ) -> impl IndexedParallelIterator<Item = KinematicsMut<'_>> {
        kinematics_chunks(self.arrays(), chunk)
    }
}

/// Six arrays `[x, y, theta, vx, vy, omega]` (of [`Kinematics`], or a [`SensorFrame`]'s pose
/// and velocity) as [`KinematicsMut`] views of `chunk` slots each.
fn kinematics_chunks(
    [x, y, theta, vx, vy, omega]: [&mut [f64]; 6],
    chunk: usize,
) -> impl IndexedParallelIterator<Item = KinematicsMut<'_>> {
    (
        x.par_chunks_mut(chunk),
        y.par_chunks_mut(chunk),
        theta.par_chunks_mut(chunk),
        vx.par_chunks_mut(chunk),
        vy.par_chunks_mut(chunk),
        omega.par_chunks_mut(chunk),
    )
        .into_par_iter()
        .map(|(x, y, theta, vx, vy, omega)| KinematicsMut::new([x, y, theta, vx, vy, omega]))
}

/// [`Kinematics`]' arrays shared by the threads of a split step, one per region. Each slot is
/// owned by one region for the whole join (`PhysicsWorld::region` does not change inside it),
/// and a region's thread takes only its own slots, one at a time: the [`DisjointSlice`]
/// contract. The regions' robots are interleaved in slot order, so the arrays cannot be split.
struct RegionKinematics<'a> {
    x: DisjointSlice<'a, f64>,
    y: DisjointSlice<'a, f64>,
    theta: DisjointSlice<'a, f64>,
    vx: DisjointSlice<'a, f64>,
    vy: DisjointSlice<'a, f64>,
    omega: DisjointSlice<'a, f64>,
}

impl<'a> RegionKinematics<'a> {
    fn new(k: &'a mut Kinematics) -> Self {
        Self {
            x: DisjointSlice::new(&mut k.x),
            y: DisjointSlice::new(&mut k.y),
            theta: DisjointSlice::new(&mut k.theta),
            vx: DisjointSlice::new(&mut k.vx),
            vy: DisjointSlice::new(&mut k.vy),
            omega: DisjointSlice::new(&mut k.omega),
        }
    }

    /// # Safety
    /// As [`DisjointSlice::at_mut`].
    unsafe fn get(&self, i: usize) -> Kin {
        // SAFETY: the caller's contract.
        unsafe {
            Kin {
                x: *self.x.at_mut(i),
                y: *self.y.at_mut(i),
                theta: *self.theta.at_mut(i),
                vx: *self.vx.at_mut(i),
                vy: *self.vy.at_mut(i),
                omega: *self.omega.at_mut(i),
            }
        }
    }

    /// # Safety
    /// As [`DisjointSlice::at_mut`].
    unsafe fn set(&self, i: usize, v: Kin) {
        // SAFETY: the caller's contract.
        unsafe {
            *self.x.at_mut(i) = v.x;
            *self.y.at_mut(i) = v.y;
            *self.theta.at_mut(i) = v.theta;
            *self.vx.at_mut(i) = v.vx;
            *self.vy.at_mut(i) = v.vy;
            *self.omega.at_mut(i) = v.omega;
        }
    }
}

/// What the step's per-robot work reads from world `$w`, borrowed field by field (a method
/// would borrow all of it while the passes write its scratch buffers). Rebuilt per pass: the
/// serial passes in between change `is_quarantined`.
macro_rules! step_inputs {
    ($w:ident) => {
        StepInputs {
            bodies: &$w.bodies,
            is_quarantined: &$w.is_quarantined,
            region: &$w.region,
            commands: &$w.commands,
            odo_scale: &$w.odo_scale,
            geom: $w.geom,
            dt: $w.config.dt,
            track: $w.config.robot.track_width,
            odo: $w.config.odometry,
        }
    };
}
use step_inputs;

/// What the step's per-robot work reads, shared by every chunk.
struct StepInputs<'a> {
    bodies: &'a [Option<RigidBodyHandle>],
    is_quarantined: &'a [bool],
    region: &'a [u8],
    commands: &'a [WheelSpeeds],
    odo_scale: &'a [[f64; 2]],
    geom: WheelGeometry,
    dt: f64,
    track: f64,
    odo: OdometryParams,
}

impl StepInputs<'_> {
    /// The body of slot `i` in `set` (that of its region) if it is stepped.
    fn body<'b>(&self, i: usize, set: &'b RigidBodySet) -> Option<&'b RigidBody> {
        let h = self.bodies[i]?;
        if self.is_quarantined[i] {
            return None;
        }
        set.get(h)
    }

    /// The body of slot `i` if it is stepped, from the body sets of regions 0 and 1 (the same
    /// set twice in a world of one region).
    fn body_in<'b>(&self, i: usize, sets: [&'b RigidBodySet; 2]) -> Option<&'b RigidBody> {
        self.body(i, sets[self.region[i] as usize])
    }

    /// Slot `i` before rapier's solve: the pending push and the floor impulses, from its
    /// `body` as it is (read only; the new velocity is returned for the caller to write).
    fn before_solve(
        &self,
        i: usize,
        body: &RigidBody,
        s: &mut StepScratch,
        push: &mut [f64; 2],
    ) -> Todo {
        let (geom, dt) = (self.geom, self.dt);
        let lv = body.linvel();
        let heading = s.heading.heading_of(body.rotation());
        s.pre_heading = heading;
        let com = body.center_of_mass();
        s.pre_com = [com.x as f64, com.y as f64];
        let (lv32, w32) = (lv, body.angvel());
        let mut v = BodyVelocity {
            vx: lv.x as f64,
            vy: lv.y as f64,
            omega: w32 as f64,
        };
        if *push != [0.0; 2] {
            // Folded into the velocity before the floor impulses so friction sees it in the
            // same step (a force rapier integrated later would get one step of free slide).
            let (s, c) = heading.sin_cos();
            let r = [-c * geom.com_x, -s * geom.com_x];
            v.apply(
                [push[0] * dt, push[1] * dt],
                r,
                1.0 / geom.mass,
                1.0 / geom.inertia,
            );
            *push = [0.0; 2];
        }
        s.pre_impulses =
            apply_wheel_patches_sc(&mut v, heading.sin_cos(), &geom, self.commands[i], dt);
        s.pre_vel = v;
        if v.vx.is_finite() && v.vy.is_finite() && v.omega.is_finite() {
            let (nv, nw) = (Vector::new(v.vx as f32, v.vy as f32), v.omega as f32);
            // The setters change nothing for equal values (rapier compares them), so skipping
            // the write then is exact.
            if nv != lv32 || nw != w32 {
                return Todo::Velocity {
                    linvel: nv,
                    angvel: nw,
                };
            }
        }
        // A non-finite state is left for the checks after the step to quarantine.
        Todo::Keep
    }

    /// Slot `i` after rapier's solve, from its `body`: the tyres' reaction to contacts,
    /// ground truth (into `truth`, for a live result) and the patch ground speeds (into
    /// `ground`).
    fn after_solve(
        &self,
        i: usize,
        body: &RigidBody,
        s: &mut StepScratch,
        ground: &mut [f64; 2],
        truth: &mut Kin,
    ) -> Todo {
        let (geom, dt) = (self.geom, self.dt);
        let pos = body.position();
        let (mut x, mut y) = (pos.translation.x as f64, pos.translation.y as f64);
        // Cached by rotation: the next step starts from this one unless it is moved below.
        let mut heading = s.heading.heading_of(&pos.rotation);
        let mut theta = heading.theta;
        let lv = body.linvel();
        let mut v = BodyVelocity {
            vx: lv.x as f64,
            vy: lv.y as f64,
            omega: body.angvel() as f64,
        };
        let finite = x.is_finite()
            && y.is_finite()
            && theta.is_finite()
            && v.vx.is_finite()
            && v.vy.is_finite()
            && v.omega.is_finite();
        if !finite || !body.is_enabled() {
            return Todo::Quarantine;
        }
        let mut todo = Todo::Keep;
        // If contacts changed the body's motion during rapier's solve, let the tyres react
        // within what is left of this step's grip, and move the body as if they had acted
        // together with the contacts. Without this, a robot shoved by another would slide
        // one step's worth every step (floor friction lagging the contact by a step), so a
        // pusher with less traction than the pushed robot's grip could still shove it along.
        // The motion is taken from the displacement, not the final velocity: rapier's
        // penetration correction moves bodies without leaving velocity behind, and the
        // tyres must resist that push too.
        let pre = s.pre_vel;
        let pc = s.pre_com;
        let pre_heading = s.pre_heading;
        let (sn, c) = heading.sin_cos();
        let com_now = [x + c * geom.com_x, y + sn * geom.com_x];
        let moved = BodyVelocity {
            vx: (com_now[0] - pc[0]) / dt,
            vy: (com_now[1] - pc[1]) / dt,
            omega: wrap_angle(theta - pre_heading.theta) / dt,
        };
        // Positions are f32 in rapier: below this, a displacement difference is rounding.
        let f32_noise = 1e-5 * (1.0 + com_now[0].abs() + com_now[1].abs()) / dt;
        if (moved.vx - pre.vx).abs() + (moved.vy - pre.vy).abs() > f32_noise
            || (v.vx - pre.vx).abs() + (v.vy - pre.vy).abs() + (v.omega - pre.omega).abs() > 1e-6
        {
            let before = moved;
            v = moved;
            continue_wheel_patches_sc(
                &mut v,
                heading.sin_cos(),
                &geom,
                self.commands[i],
                dt,
                &mut s.pre_impulses,
            );
            let (dvx, dvy, dw) = (v.vx - before.vx, v.vy - before.vy, v.omega - before.omega);
            // Centre of mass and heading moved by the velocity change over the step.
            let com = [com_now[0] + dvx * dt, com_now[1] + dvy * dt];
            theta += dw * dt;
            heading = Heading::of(theta);
            let (sn, c) = heading.sin_cos();
            x = com[0] - c * geom.com_x;
            y = com[1] - sn * geom.com_x;
            todo = Todo::Move {
                pose: Pose::new(Vector::new(x as f32, y as f32), theta as f32),
                linvel: Vector::new(v.vx as f32, v.vy as f32),
                angvel: v.omega as f32,
            };
            let wrapped = wrap_angle(theta);
            if wrapped.to_bits() != theta.to_bits() {
                // Otherwise `heading` is already that of `wrapped`.
                heading = Heading::of(wrapped);
            }
            theta = wrapped;
        }
        // Axle-centre velocity: centre-of-mass velocity plus ω × (axle − com).
        let (sn, c) = heading.sin_cos();
        let axle_v = v.at([-c * geom.com_x, -sn * geom.com_x]);
        *truth = Kin {
            x,
            y,
            theta,
            vx: axle_v[0],
            vy: axle_v[1],
            omega: v.omega,
        };

        // Encoders: the velocity that moved the body this step, seen from the wheels'
        // directions at the start of the step (rapier integrates the step with the
        // post-solve velocity from the start pose).
        *ground = patch_ground_speeds_sc(&v, pre_heading.sin_cos(), &geom);
        todo
    }

    /// Odometry of slot `i` (its `estimate` advanced by one step) from its patch ground
    /// speeds and, with encoder noise, this step's standard normal draws.
    fn odometry(
        &self,
        i: usize,
        s: &mut StepScratch,
        ground: [f64; 2],
        noise: Option<[f64; 2]>,
        estimate: &mut Kin,
    ) {
        let (odo, dt) = (self.odo, self.dt);
        let mut meas = ground;
        for (w, (m, scale)) in meas.iter_mut().zip(self.odo_scale[i]).enumerate() {
            *m *= 1.0 + scale;
            if let Some(g) = noise {
                *m += odo.encoder_noise_std * g[w];
            }
        }
        let fwd = 0.5 * (meas[0] + meas[1]);
        let yaw = (meas[1] - meas[0]) / self.track;
        // Forward Euler from the start-of-step heading: the same discretisation the
        // physics uses, so noise-free odometry follows the simulated path step for step.
        let th = estimate.theta;
        let (sn, c) = s.estimate_heading.sin_cos_of(th);
        estimate.x += fwd * c * dt;
        estimate.y += fwd * sn * dt;
        let th = wrap_angle(th + yaw * dt);
        estimate.theta = th;
        // Kept for the next step, which starts from this heading.
        let (sn, c) = s.estimate_heading.sin_cos_of(th);
        estimate.vx = fwd * c;
        estimate.vy = fwd * sn;
        estimate.omega = yaw;
    }
}

/// The body sets of regions 0 and 1 (the same set twice in a world of one region).
fn body_sets(regions: &[RapierWorld]) -> [&RigidBodySet; 2] {
    [&regions[0].bodies, &regions[regions.len() - 1].bodies]
}

/// Wraps an angle to (−π, π].
pub(crate) fn wrap_angle(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    // `rem_euclid` without its `fmod` for the usual |a| < 2π (where `a % t` is exactly `a`):
    // the same result bit for bit.
    let mut r = if a.abs() < t {
        if a < 0.0 { a + t } else { a }
    } else {
        a.rem_euclid(t)
    };
    if r > std::f64::consts::PI {
        r -= t;
    }
    r
}

/// A rapier world for one region: the integration parameters, walls and obstacles of the
/// whole world (every region holds all of them; they are static and cheap).
fn new_region(config: &WorldConfig) -> RapierWorld {
    let mut rapier = RapierWorld::new();
    // Top-down world: the floor is the plane of the simulation, so gravity only enters
    // through the wheel loads, never as a force in the plane.
    rapier.gravity = Vector::ZERO;
    rapier.integration_parameters.dt = config.dt as f32;
    // Robot-robot contacts as firm as robot-wall ones: a robot held by its tyres is, to a
    // pusher, as immovable as a wall, and rapier's softer default for moving pairs lets a
    // pusher with 36 N of traction sink ~7 mm into it (~2 mm at this stiffness).
    rapier.integration_parameters.contact_softness = SpringCoefficients::contact_static_defaults();
    // No continuous collision detection: rapier's CCD acts on a body that moves more than
    // about half its thinnest extent in one step. An ER1 tops out at 0.5 m/s rim speed
    // (models/er1.toml), and no footprint point moves faster than 0.5 + 2.6 rad/s × 0.33 m
    // ≈ 1.4 m/s, i.e. < 2.5 cm per 60 Hz step, against a 0.40 m wide footprint and 1 m
    // walls; rapier's speculative contacts (2 cm prediction distance) catch the rest.
    // CCD never triggered here, so switching it off changes no trajectory (bit for bit in
    // the coupled grasp run), but its per-step fast-body checks cost ~8% of the physics.
    rapier.integration_parameters.max_ccd_substeps = 0;
    add_walls(&mut rapier, config);
    for o in &config.obstacles {
        add_obstacle(&mut rapier, o);
    }
    rapier
}

/// Four thick static walls around the arena, overlapping at the corners so nothing slips out
/// between them.
fn add_walls(rapier: &mut RapierWorld, config: &WorldConfig) {
    let a = config.arena;
    let t = config.wall_thickness;
    let (w, h) = (a.max_x - a.min_x, a.max_y - a.min_y);
    let (cx, cy) = (0.5 * (a.min_x + a.max_x), 0.5 * (a.min_y + a.max_y));
    let walls = [
        (cx, a.min_y - 0.5 * t, 0.5 * w + t, 0.5 * t),
        (cx, a.max_y + 0.5 * t, 0.5 * w + t, 0.5 * t),
        (a.min_x - 0.5 * t, cy, 0.5 * t, 0.5 * h + t),
        (a.max_x + 0.5 * t, cy, 0.5 * t, 0.5 * h + t),
    ];
    for (x, y, hx, hy) in walls {
        let c = ColliderBuilder::cuboid(hx as f32, hy as f32)
            .translation(Vector::new(x as f32, y as f32))
            .friction(config.robot.chassis_friction as f32)
            .user_data(u128::MAX);
        rapier.insert_collider(c, None);
    }
}

fn add_obstacle(rapier: &mut RapierWorld, o: &Obstacle) {
    let builder = match o {
        Obstacle::Circle { x, y, radius } => Some(
            ColliderBuilder::ball(*radius as f32).translation(Vector::new(*x as f32, *y as f32)),
        ),
        Obstacle::Polygon { points } => {
            let pts: Vec<Vector> = points
                .iter()
                .map(|p| Vector::new(p[0] as f32, p[1] as f32))
                .collect();
            if is_convex(points) {
                ColliderBuilder::convex_hull(&pts)
            } else {
                let n = pts.len() as u32;
                let idx: Vec<[u32; 2]> = (0..n).map(|i| [i, (i + 1) % n]).collect();
                Some(ColliderBuilder::convex_decomposition(&pts, &idx))
            }
        }
    };
    if let Some(b) = builder {
        rapier.insert_collider(b.user_data(u128::MAX), None);
    }
}
