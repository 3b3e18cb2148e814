//! The passes of a step around rapier's solve: per-robot work in chunks on the pool, rapier's
//! step (a split world's two regions side by side), and the serial passes in slot order that
//! write back into rapier, draw the encoder noise and record quarantined robots.

use isoswarm_core::WheelSpeeds;
use rapier2d::math::{Pose, Vector};
use rapier2d::pipeline::PhysicsWorld as RapierWorld;
use rapier2d::prelude::RigidBodySet;
use rayon::prelude::*;
use std::time::Instant;

use super::PhysicsWorld;
use super::heading::{Heading, HeadingCache};
use super::kinematics::{Kin, KinematicsMut};
use super::robot_step::{StepInputs, step_inputs};
use super::timings::Part;
use crate::error::RobotId;
use crate::noise::gaussian;
use crate::wheel::{BodyVelocity, PatchImpulses};

/// Robots per chunk of the step's parallel per-robot work: about a hundred microseconds of
/// work each at 10,000 robots (~40 chunks to balance over the pool), and three or four chunks
/// from [`PARALLEL_MIN_SLOTS`], so neither core waits long for the other's last chunk.
const STEP_CHUNK: usize = 256;

/// Default of [`PhysicsWorld::set_parallel_min_slots`]: the same as
/// [`SPLIT_MIN_ROBOTS`](super::SPLIT_MIN_ROBOTS), since the two pay together (see there): below
/// it the pool's overhead outweighs the per-robot work.
pub const PARALLEL_MIN_SLOTS: usize = 768;

pub(super) fn default_parallel_min_slots() -> usize {
    PARALLEL_MIN_SLOTS
}

/// Per-robot scratch of one step.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct StepScratch {
    /// Heading of the body at the start of the current step.
    pub(super) pre_heading: Heading,
    /// Heading of the body as last computed, keyed by its rotation: a body the step did not
    /// move again starts the next step where the last one ended, without a second `atan2` and
    /// `sin_cos`.
    pub(super) heading: HeadingCache,
    /// Sine and cosine of the odometry heading, keyed by the heading.
    pub(super) estimate_heading: Heading,
    /// Velocity of the body after this step's floor impulses, before rapier's solve.
    pub(super) pre_vel: BodyVelocity,
    /// Centre of mass of the body at the start of the step (m).
    pub(super) pre_com: [f64; 2],
    /// Floor impulses applied before rapier's solve this step.
    pub(super) pre_impulses: PatchImpulses,
    /// This step's encoder noise draws, `[left, right]` (standard normal).
    pub(super) noise: [f64; 2],
}

/// The wheel odometry a step integrates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Odometry {
    /// None: odometry is disabled, and the world reports ground truth in its place.
    Off,
    /// Noise-free, in the pass after rapier's solve.
    Exact,
    /// With encoder noise: after the serial pass that draws it.
    Noisy,
}

impl Odometry {
    pub(super) fn of(p: &crate::config::OdometryParams) -> Self {
        match (p.enabled, p.encoder_noise_std > 0.0) {
            (false, _) => Self::Off,
            (true, false) => Self::Exact,
            (true, true) => Self::Noisy,
        }
    }
}

/// What a serial pass of the step does for one robot after a parallel pass computed it.
#[derive(Debug, Clone, Copy)]
pub(super) enum Todo {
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
    pub(super) fn is_live(&self) -> bool {
        matches!(self, Todo::Keep | Todo::Move { .. })
    }
}

/// The body sets of regions 0 and 1 (the same set twice in a world of one region).
fn body_sets(regions: &[RapierWorld]) -> [&RigidBodySet; 2] {
    [&regions[0].bodies, &regions[regions.len() - 1].bodies]
}

impl PhysicsWorld {
    /// The step's work before rapier's solve, in chunks of slots (on the pool if `parallel`):
    /// each robot's floor impulses from its own body; then the new velocities written into
    /// rapier.
    pub(super) fn before_solve_by_chunks(&mut self, parallel: bool) {
        // Before rapier's solve: floor impulses from each robot's own body, in parallel.
        let t0 = Instant::now();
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
        self.timings.add(Part::Robots, t0.elapsed());
        let t0 = Instant::now();
        // Serial within each region, in slot order: only bodies whose velocity really changes
        // are written, since `get_mut` puts a body on the list of modified bodies that rapier's
        // next step walks. A split world's two regions are written side by side.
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
        self.timings.add(Part::Writes, t0.elapsed());
    }

    /// The step's rapier solve and the work after it, in chunks of slots (on the pool if
    /// `parallel`): the ghosts synced and rapier stepped (a split world's regions side by side);
    /// the robots rapier quarantined recorded (into `newly`); then each robot's tyres' reaction
    /// to contacts, ground truth and, without encoder noise, odometry.
    pub(super) fn solve_by_chunks(
        &mut self,
        parallel: bool,
        odometry: Odometry,
        newly: &mut Vec<RobotId>,
    ) {
        if self.cut.is_some() {
            self.timed(Part::Regions, Self::sync_ghosts);
        }
        self.timed(Part::Rapier, |w| match w.regions.as_mut_slice() {
            // Not side by side with rapier's `parallel` feature: its step blocks a pool thread
            // on a task of its own, so two steps on a two-thread pool would wait for each other.
            [a, b] if !cfg!(feature = "parallel") => {
                rayon::join(|| a.step(), || b.step());
            }
            regions => regions.iter_mut().for_each(|r| r.step()),
        });
        let t0 = Instant::now();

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
                    if odometry == Odometry::Exact && t.is_live() {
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
        self.timings.add(Part::Robots, t0.elapsed());
    }

    /// Serial, in slot order, after rapier's solve: bodies the tyres moved, the robots to
    /// quarantine (into `newly`), and, with encoder noise, its draws (one stream, robot by
    /// robot, left wheel then right).
    pub(super) fn write_back(&mut self, odometry: Odometry, newly: &mut Vec<RobotId>) {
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
            if odometry == Odometry::Noisy {
                self.scratch[i].noise = [gaussian(&mut self.odo_rng), gaussian(&mut self.odo_rng)];
            }
        }
    }

    /// Odometry with encoder noise, from the draws [`Self::write_back`] made, in chunks of
    /// slots (on the pool if `parallel`).
    pub(super) fn noisy_odometry(&mut self, parallel: bool) {
        let ctx = step_inputs!(self);
        let ground = &self.wheel_ground_speeds;
        let run =
            |start: usize, s: &mut [StepScratch], t: &[Todo], mut estimate: KinematicsMut<'_>| {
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

    /// Quarantines the robots in `newly` (sorted, without repeats, on return): stopped, their
    /// bodies disabled, and added to the quarantine list in slot order.
    pub(super) fn quarantine(&mut self, newly: &mut Vec<RobotId>) {
        newly.sort_unstable();
        newly.dedup();
        for &id in newly.iter() {
            let i = id.index();
            self.commands[i] = WheelSpeeds::default();
            if let Some(b) =
                self.bodies[i].and_then(|h| self.regions[self.region[i] as usize].bodies.get_mut(h))
            {
                b.set_enabled(false);
            }
            self.quarantined.push(id);
        }
    }
}
