//! # isoswarm-world
//!
//! The plant of isoswarm: Evolution Robotics ER1 differential-drive robots as rigid bodies in
//! [rapier2d], in a walled arena with static obstacles, with the sensing and the wheel
//! odometry a real ER1 swarm would have. It speaks the controller's language at its boundary:
//! it takes [`WheelSpeeds`](isoswarm_core::WheelSpeeds) (rim speeds, m/s) and fills a
//! [`SensorFrame`](isoswarm_core::SensorFrame).
//!
//! ```
//! use isoswarm_core::{SensorFrame, WheelSpeeds};
//! use isoswarm_world::{PhysicsWorld, RobotPose, WorldConfig};
//!
//! let mut world = PhysicsWorld::new(WorldConfig::default()).unwrap();
//! let a = world.add_robot(RobotPose::new(0.0, 0.0, 0.0)).unwrap();
//! let b = world.add_robot(RobotPose::new(1.0, 0.0, 0.0)).unwrap();
//! world.set_wheel_speeds(a, WheelSpeeds { left: 0.2, right: 0.2 }).unwrap();
//! for _ in 0..60 {
//!     world.step().unwrap(); // one second at 60 Hz
//! }
//! let x = world.true_pose(a).unwrap().x;
//! assert!(x > 0.15 && x < 0.2, "{x}"); // accelerated, then drove at 0.2 m/s
//!
//! let mut frame = SensorFrame::new(world.slot_count(), 4);
//! world.sense(&mut frame);
//! assert_eq!(frame.neighbour_count[a.index()], 1);
//! let (dx, _dy) = frame.neighbours(a.index()).next().unwrap();
//! assert!((dx - (1.0 - x)).abs() < 1e-3); // b straight ahead, in a's frame
//! # let _ = b;
//! ```
//!
//! ## The wheel model, and why this one
//!
//! rapier2d simulates the plane of the floor seen from above, so it has no floor, no wheels and
//! no gravity to press them down. Each robot is one dynamic body (its footprint box, its mass
//! and inertia about a centre of mass behind the axle); its two drive wheels are **contact
//! patches with the floor** handled by this crate ([`wheel`]): every step, before rapier
//! solves contacts and integrates, per-wheel impulses at the wheel contact points
//!
//! * drive each patch's longitudinal ground speed to the commanded rim speed, capped by
//!   `min(τ_max / r, μ N) · dt` (a velocity-controlled motor with a torque limit on a tyre);
//! * cancel each patch's lateral speed, capped by `μ N · dt` (no side slip, until pushed harder);
//! * keep each wheel's two impulses inside its friction circle `μ N · dt`;
//!
//! solved together by projected Gauss–Seidel. `N` comes from the weight `m g` split between the
//! wheels and the passive, frictionless caster by the moment balance about the axle. Because
//! the impulses act at the patches, yaw comes out of the physics, not out of a kinematic model:
//! equal and opposite rim speeds spin the robot about its axle centre at `(v_r − v_l) / track`.
//! The controller commands rim speeds only, never forces at the centre.
//!
//! This is the top-down-car pattern. The alternative considered was ARGoS's (its 2D dynamics
//! engine drives a differential-drive robot through a kinematic *control body* tied to the
//! chassis by joints whose force and torque are capped). It was not taken because its caps act
//! on the whole robot, a linear and an angular one, not on each wheel: it cannot tell a push at
//! the axle from one at the nose, gives no per-wheel slip for the encoders, and in rapier would
//! add a second body and two capped joints per robot to the solver. Per-wheel impulses are
//! exact Coulomb friction per step, cost a few dozen flops per robot (a closed form while the
//! tyres grip, a small projected Gauss–Seidel loop when they slide), and leave rapier's solver
//! with only the real contacts. (rapier's joint motors were also considered as
//! solver-integrated patches; but a free-axis joint applies its force on the first body at the
//! second body's anchor, in the first body's axes, so every wheel joint would need its frames
//! rewritten every step.)
//!
//! Floor and contacts are solved in two passes around rapier's step, sharing one budget per
//! wheel per step: before it, the impulses that drive toward the commanded rim speeds (and
//! absorb pushes from [`PhysicsWorld::apply_force`], so the static-friction threshold is exact
//! for them); after it, for robots whose motion rapier changed through contacts, the same
//! accumulated impulses continue against that change — including the displacement of rapier's
//! penetration correction, which moves bodies without showing in their final velocity — and
//! the body is moved as if the tyres had acted together with the contact. Without the second
//! pass, floor friction would lag every contact by a step and a robot with 36 N of traction
//! could shove a robot whose tyres hold 65 N sideways along at 5 cm/s (the regression test
//! `a_pusher_weaker_than_the_tyres_grip_cannot_shove_a_robot_sideways`). Robot–robot contacts
//! use rapier's firmer wall-contact softness, since a robot held by its tyres is, to a pusher,
//! as immovable as a wall.
//!
//! ## Large worlds: two regions
//!
//! rapier steps serially, and its step is most of a large world's. From
//! [`SPLIT_MIN_ROBOTS`] robots on, a world therefore splits itself in two regions, each its own
//! rapier world stepped on its own core, with dynamic ghosts of the bodies near the cut. See
//! [`PhysicsWorld::set_split_min_robots`] for how contacts across the cut are solved and why
//! the result does not depend on the threads.
//!
//! ## Sensing and odometry
//!
//! [`PhysicsWorld::sense`] finds neighbours within range R with a uniform grid over the true
//! positions (`isoswarm_core::grid`, cells of side R, rebuilt at each call), keeps
//! the nearest `max_neighbours`, in the robot's frame, with optional seeded noise and dropout
//! ([`SensingParams`]). The pose the frame reports is the robot's own estimate from wheel
//! odometry ([`OdometryParams`]): the encoders read the longitudinal ground speed of each wheel
//! patch (so sideways sliding is invisible to them), with a per-robot scale error and per-step
//! noise. Ground truth stays available ([`PhysicsWorld::true_poses`]) for logs and metrics.
//!
//! All randomness comes from two ChaCha8 streams seeded by [`WorldConfig::seed`]; robot order is
//! slot order everywhere. The step and sensing loops reuse their buffers and allocate nothing
//! once every slot has been seen (in a split world, a ghost made or dropped as a body enters or
//! leaves the band is a rapier insert or removal, which may allocate).
//!
//! [rapier2d]: https://rapier.rs
#![warn(missing_docs)]

pub mod component;
pub mod config;
pub mod er1;
pub mod error;
mod noise;
pub mod run;
pub mod wheel;
pub mod world;

pub use component::WorldComponent;
pub use config::{Arena, Obstacle, OdometryParams, SensingParams, WorldConfig};
pub use er1::Er1Params;
pub use error::{RobotId, WorldError};
pub use run::{Er1Plant, er1_runner, er1_runner_over, er1_runner_with};
pub use world::{
    Kinematics, PARALLEL_MIN_SLOTS, PhysicsTimings, PhysicsWorld, RobotPose, SPLIT_MIN_ROBOTS,
};
