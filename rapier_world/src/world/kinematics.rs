//! Robot poses and velocities, structure-of-arrays, and the views the step writes them
//! through: the whole arrays or chunks of slots on the pool.

use rayon::prelude::*;
use serde::{Deserialize, Serialize};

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

/// Poses and velocities of every robot slot, structure-of-arrays, indexed by
/// [`RobotId::index`](crate::RobotId::index).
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
    pub(super) fn resize(&mut self, n: usize) {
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

    pub(super) fn set_pose(&mut self, i: usize, p: RobotPose) {
        self.x[i] = p.x;
        self.y[i] = p.y;
        self.theta[i] = p.theta;
        self.vx[i] = 0.0;
        self.vy[i] = 0.0;
        self.omega[i] = 0.0;
    }

    /// Slot `i`, pose and velocity.
    pub(super) fn kin(&self, i: usize) -> Kin {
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

/// One slot of [`Kinematics`].
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Kin {
    pub(super) x: f64,
    pub(super) y: f64,
    pub(super) theta: f64,
    pub(super) vx: f64,
    pub(super) vy: f64,
    pub(super) omega: f64,
}

/// Mutable views of [`Kinematics`]' arrays over a range of slots.
pub(super) struct KinematicsMut<'a> {
    x: &'a mut [f64],
    y: &'a mut [f64],
    theta: &'a mut [f64],
    vx: &'a mut [f64],
    vy: &'a mut [f64],
    omega: &'a mut [f64],
}

impl<'a> KinematicsMut<'a> {
    /// The view of `[x, y, theta, vx, vy, omega]`.
    pub(super) fn new([x, y, theta, vx, vy, omega]: [&'a mut [f64]; 6]) -> Self {
        Self {
            x,
            y,
            theta,
            vx,
            vy,
            omega,
        }
    }

    pub(super) fn get(&self, k: usize) -> Kin {
        Kin {
            x: self.x[k],
            y: self.y[k],
            theta: self.theta[k],
            vx: self.vx[k],
            vy: self.vy[k],
            omega: self.omega[k],
        }
    }

    // Always: the pass after the solve calls it for every robot, and a call there cost as much
    // as the stores.
    #[inline(always)]
    pub(super) fn set(&mut self, k: usize, v: Kin) {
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
    pub(super) fn arrays(&mut self) -> [&mut [f64]; 6] {
        [
            &mut self.x,
            &mut self.y,
            &mut self.theta,
            &mut self.vx,
            &mut self.vy,
            &mut self.omega,
        ]
    }

    pub(super) fn as_mut(&mut self) -> KinematicsMut<'_> {
        KinematicsMut::new(self.arrays())
    }

    /// The arrays in chunks of `chunk` slots.
    pub(super) fn par_chunks_mut(
        &mut self,
        chunk: usize,
    ) -> impl IndexedParallelIterator<Item = KinematicsMut<'_>> {
        kinematics_chunks(self.arrays(), chunk)
    }
}

/// Six arrays `[x, y, theta, vx, vy, omega]` (of [`Kinematics`], or a [`SensorFrame`](isoswarm_core::SensorFrame)'s pose
/// and velocity) as [`KinematicsMut`] views of `chunk` slots each.
pub(super) fn kinematics_chunks(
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
