//! The data that crosses between a plant and the controller each macro step.
//!
//! Plain structure-of-arrays structs with public fields: the FMU value-reference map, the NumPy
//! views and the MCAP payloads all read and write these directly. One index per robot slot;
//! a slot whose `active` flag is false is ignored by the controller and gets zero commands, which
//! is how robots join and leave a component whose variable table is fixed.

use serde::{Deserialize, Serialize};

/// What each robot knows at the start of a controller step: its own pose estimate and velocity,
/// and the neighbours it senses within range R. Nothing else reaches the controller.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SensorFrame {
    /// Maximum neighbours reported per robot (K); the neighbour arrays hold `K` slots a robot.
    pub max_neighbours: usize,
    /// Whether slot i holds a robot.
    pub active: Vec<bool>,
    /// Pose estimate, x (m), world frame.
    pub x: Vec<f64>,
    /// Pose estimate, y (m), world frame.
    pub y: Vec<f64>,
    /// Heading estimate (rad), counter-clockwise from +x. Point masses report 0.
    pub theta: Vec<f64>,
    /// Velocity estimate, x (m/s), world frame.
    pub vx: Vec<f64>,
    /// Velocity estimate, y (m/s), world frame.
    pub vy: Vec<f64>,
    /// Yaw rate estimate (rad/s).
    pub omega: Vec<f64>,
    /// Number of neighbours sensed by robot i (at most `max_neighbours`).
    pub neighbour_count: Vec<u32>,
    /// Sensed neighbour positions relative to robot i, in robot i's frame (x forward), (m).
    /// Entry `i * max_neighbours + k` for k < `neighbour_count[i]`, nearest first.
    pub neighbour_dx: Vec<f64>,
    /// Sensed neighbour positions relative to robot i, robot frame y (left), (m).
    pub neighbour_dy: Vec<f64>,
}

impl SensorFrame {
    /// Copies `other` into `self`, keeping `self`'s buffers (no reallocation when the sizes
    /// agree), so views of them — the Python package's NumPy views — stay valid.
    pub fn assign_from(&mut self, other: &Self) {
        self.max_neighbours = other.max_neighbours;
        self.active.clone_from(&other.active);
        for (a, b) in [
            (&mut self.x, &other.x),
            (&mut self.y, &other.y),
            (&mut self.theta, &other.theta),
            (&mut self.vx, &other.vx),
            (&mut self.vy, &other.vy),
            (&mut self.omega, &other.omega),
            (&mut self.neighbour_dx, &other.neighbour_dx),
            (&mut self.neighbour_dy, &other.neighbour_dy),
        ] {
            a.clone_from(b);
        }
        self.neighbour_count.clone_from(&other.neighbour_count);
    }

    /// A frame for `n` robot slots, all active, at the origin, with room for `k` neighbours each.
    pub fn new(n: usize, k: usize) -> Self {
        Self {
            max_neighbours: k,
            active: vec![true; n],
            x: vec![0.0; n],
            y: vec![0.0; n],
            theta: vec![0.0; n],
            vx: vec![0.0; n],
            vy: vec![0.0; n],
            omega: vec![0.0; n],
            neighbour_count: vec![0; n],
            neighbour_dx: vec![0.0; n * k],
            neighbour_dy: vec![0.0; n * k],
        }
    }

    /// Number of robot slots.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether there are no slots.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Changes the number of slots, keeping existing robots; new slots are inactive.
    pub fn resize(&mut self, n: usize) {
        let k = self.max_neighbours;
        self.active.resize(n, false);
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
        self.neighbour_count.resize(n, 0);
        self.neighbour_dx.resize(n * k, 0.0);
        self.neighbour_dy.resize(n * k, 0.0);
    }

    /// Neighbours of robot `i` as (dx, dy) pairs in its frame.
    pub fn neighbours(&self, i: usize) -> impl Iterator<Item = (f64, f64)> + '_ {
        let k = self.max_neighbours;
        let c = (self.neighbour_count[i] as usize).min(k);
        (0..c).map(move |s| (self.neighbour_dx[i * k + s], self.neighbour_dy[i * k + s]))
    }
}

/// Commanded speeds of a differential-drive robot's two wheels, as rim speeds (m/s): the ground
/// speed each wheel would have without slip.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct WheelSpeeds {
    /// Left wheel rim speed (m/s).
    pub left: f64,
    /// Right wheel rim speed (m/s).
    pub right: f64,
}

/// What the controller produces each macro step, one entry per robot slot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControlOutput {
    /// Commanded acceleration, x (m/s²), world frame: the holonomic law's `u` (eq. 3).
    pub ax: Vec<f64>,
    /// Commanded acceleration, y (m/s²), world frame.
    pub ay: Vec<f64>,
    /// Commanded forward speed (m/s) of a unicycle / ER1 (eq. 11, `v1`).
    pub v: Vec<f64>,
    /// Commanded yaw rate (rad/s) of a unicycle / ER1 (eq. 11, `v2`).
    pub omega: Vec<f64>,
    /// Commanded left wheel rim speed (m/s).
    pub wheel_left: Vec<f64>,
    /// Commanded right wheel rim speed (m/s).
    pub wheel_right: Vec<f64>,
    /// Diagnostic: f at the pose estimate.
    pub f: Vec<f64>,
    /// Diagnostic: |∇f| at the pose estimate.
    pub grad_norm: Vec<f64>,
    /// Diagnostic: whether the robot is in a trap (|∇f| ≈ 0, f ≠ 0) and escaping.
    pub trapped: Vec<bool>,
}

impl ControlOutput {
    /// Copies `other` into `self`, keeping `self`'s buffers (see [`SensorFrame::assign_from`]).
    pub fn assign_from(&mut self, other: &Self) {
        for (a, b) in [
            (&mut self.ax, &other.ax),
            (&mut self.ay, &other.ay),
            (&mut self.v, &other.v),
            (&mut self.omega, &other.omega),
            (&mut self.wheel_left, &other.wheel_left),
            (&mut self.wheel_right, &other.wheel_right),
            (&mut self.f, &other.f),
            (&mut self.grad_norm, &other.grad_norm),
        ] {
            a.clone_from(b);
        }
        self.trapped.clone_from(&other.trapped);
    }

    /// Zeroed outputs for `n` slots.
    pub fn new(n: usize) -> Self {
        Self {
            ax: vec![0.0; n],
            ay: vec![0.0; n],
            v: vec![0.0; n],
            omega: vec![0.0; n],
            wheel_left: vec![0.0; n],
            wheel_right: vec![0.0; n],
            f: vec![0.0; n],
            grad_norm: vec![0.0; n],
            trapped: vec![false; n],
        }
    }

    /// Number of robot slots.
    pub fn len(&self) -> usize {
        self.ax.len()
    }

    /// Whether there are no slots.
    pub fn is_empty(&self) -> bool {
        self.ax.is_empty()
    }

    /// Changes the number of slots.
    pub fn resize(&mut self, n: usize) {
        for v in [
            &mut self.ax,
            &mut self.ay,
            &mut self.v,
            &mut self.omega,
            &mut self.wheel_left,
            &mut self.wheel_right,
            &mut self.f,
            &mut self.grad_norm,
        ] {
            v.resize(n, 0.0);
        }
        self.trapped.resize(n, false);
    }

    /// Wheel speeds of robot `i`.
    pub fn wheels(&self, i: usize) -> WheelSpeeds {
        WheelSpeeds {
            left: self.wheel_left[i],
            right: self.wheel_right[i],
        }
    }
}
