//! Helpers shared by the integration tests (each test file uses some of them).
#![allow(dead_code)]

use isoswarm_core::WheelSpeeds;
use isoswarm_world::{Arena, PhysicsWorld, RobotId, RobotPose, WorldConfig};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The half-size (m) of the square arena that holds `n` robots on a 0.6 m grid with 1 m to
/// spare on every side.
pub fn crowd_half(n: usize) -> f64 {
    0.3 * crowd_side(n) as f64 + 1.0
}

fn crowd_side(n: usize) -> usize {
    (n as f64).sqrt().ceil() as usize
}

/// Adds `n` robots 0.6 m apart in rows from the arena's lower left corner (the arena being
/// `Arena::square(crowd_half(n))`), each with a random heading and random wheel speeds in
/// −0.3..0.5 m/s drawn from `seed`. 0.45 × 0.40 m footprints overlap here and there, so the
/// crowd has contacts from its first step.
pub fn add_crowd(w: &mut PhysicsWorld, n: usize, seed: u64) {
    let side = crowd_side(n);
    let half = crowd_half(n);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    for i in 0..n {
        let (gx, gy) = ((i % side) as f64, (i / side) as f64);
        let pose = RobotPose::new(
            -half + 1.0 + 0.6 * gx,
            -half + 1.0 + 0.6 * gy,
            rng.random_range(-3.1..3.1),
        );
        let id = w.add_robot(pose).unwrap();
        let cmd = WheelSpeeds {
            left: rng.random_range(-0.3..0.5),
            right: rng.random_range(-0.3..0.5),
        };
        w.set_wheel_speeds(id, cmd).unwrap();
    }
}

/// A world in an arena of half-size `half` (m) with default everything else.
pub fn world_in(half: f64) -> PhysicsWorld {
    let config = WorldConfig {
        arena: Arena::square(half),
        ..WorldConfig::default()
    };
    PhysicsWorld::new(config).unwrap()
}

/// Sets a command and steps `n` times.
pub fn drive(world: &mut PhysicsWorld, id: RobotId, left: f64, right: f64, n: usize) {
    world
        .set_wheel_speeds(id, WheelSpeeds { left, right })
        .unwrap();
    for _ in 0..n {
        world.step().unwrap();
    }
}

/// True axle-centre velocity of a robot in its own frame: (forward, lateral) (m/s).
pub fn body_velocity(world: &PhysicsWorld, id: RobotId) -> (f64, f64) {
    let t = world.true_poses();
    let i = id.index();
    let (s, c) = t.theta[i].sin_cos();
    (c * t.vx[i] + s * t.vy[i], -s * t.vx[i] + c * t.vy[i])
}

/// The four corners of a robot's footprint in the world frame (m).
pub fn footprint_corners(world: &PhysicsWorld, pose: RobotPose) -> [[f64; 2]; 4] {
    let r = &world.config().robot;
    let (hl, hw) = (0.5 * r.footprint_length, 0.5 * r.footprint_width);
    let cx = r.footprint_center_x;
    let (s, c) = pose.theta.sin_cos();
    let mut out = [[0.0; 2]; 4];
    for (k, (bx, by)) in [(cx - hl, -hw), (cx + hl, -hw), (cx + hl, hw), (cx - hl, hw)]
        .into_iter()
        .enumerate()
    {
        out[k] = [pose.x + c * bx - s * by, pose.y + s * bx + c * by];
    }
    out
}

/// Signed distance between two robots' colliders (m); negative when they overlap.
pub fn gap(world: &PhysicsWorld, a: RobotId, b: RobotId) -> f64 {
    let ca = collider_of(world, a);
    let cb = collider_of(world, b);
    let c =
        rapier2d::parry::query::contact(ca.position(), ca.shape(), cb.position(), cb.shape(), 1.0)
            .unwrap();
    c.map_or(f64::INFINITY, |c| c.dist as f64)
}

fn collider_of(world: &PhysicsWorld, id: RobotId) -> &rapier2d::geometry::Collider {
    world.collider(id).unwrap()
}

/// Appends the bits of every robot's ground truth, odometry estimate and wheel ground speeds:
/// what two runs must agree on to be the same run.
pub fn push_kinematics_bits(w: &PhysicsWorld, out: &mut Vec<u64>) {
    for k in [w.true_poses(), w.estimated_poses()] {
        for v in [&k.x, &k.y, &k.theta, &k.vx, &k.vy, &k.omega] {
            out.extend(v.iter().map(|x| x.to_bits()));
        }
    }
    out.extend(
        w.wheel_ground_speeds()
            .iter()
            .flatten()
            .map(|x| x.to_bits()),
    );
}

/// `f` run on a fresh rayon pool of `threads` threads.
pub fn on_threads<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}
