//! One robot's share of a step, from its own body and buffers only: the floor impulses before
//! rapier's solve, the tyres' reaction to contacts after it, ground truth and odometry.

use isoswarm_core::WheelSpeeds;
use rapier2d::math::{Pose, Vector};
use rapier2d::prelude::{RigidBody, RigidBodyHandle, RigidBodySet};

use super::heading::{Heading, wrap_angle};
use super::kinematics::Kin;
use super::step::{StepScratch, Todo};
use crate::config::OdometryParams;
use crate::wheel::{
    BodyVelocity, WheelGeometry, apply_wheel_patches_sc, continue_wheel_patches_sc,
    patch_ground_speeds_sc,
};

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
pub(super) use step_inputs;

/// What the step's per-robot work reads, shared by every chunk.
pub(super) struct StepInputs<'a> {
    pub(super) bodies: &'a [Option<RigidBodyHandle>],
    pub(super) is_quarantined: &'a [bool],
    pub(super) region: &'a [u8],
    pub(super) commands: &'a [WheelSpeeds],
    pub(super) odo_scale: &'a [[f64; 2]],
    pub(super) geom: WheelGeometry,
    pub(super) dt: f64,
    pub(super) track: f64,
    pub(super) odo: OdometryParams,
}

impl StepInputs<'_> {
    /// The body of slot `i` in `set` (that of its region) if it is stepped.
    pub(super) fn body<'b>(&self, i: usize, set: &'b RigidBodySet) -> Option<&'b RigidBody> {
        let h = self.bodies[i]?;
        if self.is_quarantined[i] {
            return None;
        }
        set.get(h)
    }

    /// The body of slot `i` if it is stepped, from the body sets of regions 0 and 1 (the same
    /// set twice in a world of one region).
    pub(super) fn body_in<'b>(
        &self,
        i: usize,
        sets: [&'b RigidBodySet; 2],
    ) -> Option<&'b RigidBody> {
        self.body(i, sets[self.region[i] as usize])
    }

    /// Slot `i` before rapier's solve: the pending push and the floor impulses, from its
    /// `body` as it is (read only; the new velocity is returned for the caller to write).
    pub(super) fn before_solve(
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
    pub(super) fn after_solve(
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
        // If contacts changed the body's motion during rapier's solve, the tyres react within
        // what is left of this step's grip, and the body moves as if they had acted together
        // with the contacts: otherwise floor friction would lag every contact by a step. The
        // motion is the displacement, not the final velocity, because rapier's penetration
        // correction moves bodies without leaving velocity behind.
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
    pub(super) fn odometry(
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
