//! Static obstacles, circles and concave polygons, are walls to the robots.
mod common;

use isoswarm_core::WheelSpeeds;
use isoswarm_world::{Obstacle, PhysicsWorld, RobotPose, WorldConfig};

#[test]
fn obstacles_stop_robots() {
    let config = WorldConfig {
        obstacles: vec![
            Obstacle::Circle {
                x: 3.0,
                y: 0.0,
                radius: 0.5,
            },
            // An L-shaped (concave) block, decomposed into convex parts.
            Obstacle::Polygon {
                points: vec![
                    [0.0, 3.0],
                    [2.0, 3.0],
                    [2.0, 3.5],
                    [0.5, 3.5],
                    [0.5, 5.0],
                    [0.0, 5.0],
                ],
            },
        ],
        ..WorldConfig::default()
    };
    let mut world = PhysicsWorld::new(config).unwrap();
    let a = world.add_robot(RobotPose::new(0.0, 0.0, 0.0)).unwrap();
    let b = world
        .add_robot(RobotPose::new(1.0, 1.0, std::f64::consts::FRAC_PI_2))
        .unwrap();
    for id in [a, b] {
        world
            .set_wheel_speeds(
                id,
                WheelSpeeds {
                    left: 0.5,
                    right: 0.5,
                },
            )
            .unwrap();
    }
    for _ in 0..(60 * 20) {
        world.step().unwrap();
    }
    let pa = world.true_pose(a).unwrap();
    let front_a = common::footprint_corners(&world, pa)
        .iter()
        .map(|c| c[0])
        .fold(f64::MIN, f64::max);
    assert!(
        front_a < 2.5 + 0.005,
        "robot a went into the disc: front at x = {front_a}"
    );
    assert!(front_a > 2.4, "robot a stopped short at {front_a}");
    let pb = world.true_pose(b).unwrap();
    let front_b = common::footprint_corners(&world, pb)
        .iter()
        .map(|c| c[1])
        .fold(f64::MIN, f64::max);
    assert!(
        front_b < 3.0 + 0.005,
        "robot b went into the L: front at y = {front_b}"
    );
}
