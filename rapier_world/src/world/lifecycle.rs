//! Robots joining and leaving: a robot's rapier body and collider, and the slot bookkeeping
//! of adding and removing one.

use isoswarm_core::WheelSpeeds;
use rapier2d::geometry::{Collider, ColliderBuilder};
use rapier2d::math::{Pose, Vector};
use rapier2d::parry::mass_properties::MassProperties;
use rapier2d::prelude::{RigidBody, RigidBodyBuilder};

use super::PhysicsWorld;
use super::heading::wrap_angle;
use super::kinematics::RobotPose;
use super::step::{StepScratch, Todo};
use crate::error::{RobotId, WorldError, invalid};
use crate::noise::gaussian;

impl PhysicsWorld {
    /// The body and chassis collider of slot `slot` at `pose` with a velocity: everything but
    /// the pose and velocity comes from the configuration, so a ghost is its owner's twin.
    pub(super) fn robot_body(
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
}
