//! Two robots driven into each other at full speed meet and stay apart (rapier contacts), within
//! rapier's tolerance, whatever the number of solver iterations a world is given.
mod common;

use isoswarm_world::{Arena, PhysicsWorld, RobotPose, WorldConfig};

/// The closest the two robots came and their gap at the end, for a world of `iterations`.
fn head_on(iterations: usize) -> (f64, f64, [f64; 2]) {
    let mut world = PhysicsWorld::new(WorldConfig {
        arena: Arena::square(10.0),
        solver_iterations: iterations,
        ..WorldConfig::default()
    })
    .unwrap();
    assert_eq!(
        world.integration_parameters().num_solver_iterations,
        iterations
    );
    let a = world.add_robot(RobotPose::new(-1.5, 0.0, 0.0)).unwrap();
    let b = world
        .add_robot(RobotPose::new(1.5, 0.02, std::f64::consts::PI))
        .unwrap();
    let top = world.config().robot.max_wheel_speed;
    for id in [a, b] {
        world
            .set_wheel_speeds(
                id,
                isoswarm_core::WheelSpeeds {
                    left: top,
                    right: top,
                },
            )
            .unwrap();
    }
    let mut min_gap = f64::INFINITY;
    for _ in 0..600 {
        world.step().unwrap();
        min_gap = min_gap.min(common::gap(&world, a, b));
    }
    for id in [a, b] {
        let p = world.true_pose(id).unwrap();
        assert!(p.x.is_finite() && p.y.is_finite() && p.theta.is_finite());
    }
    let pa = world.true_pose(a).unwrap();
    (min_gap, common::gap(&world, a, b), [pa.x, pa.y])
}

#[test]
fn robots_driven_head_on_collide_without_interpenetrating() {
    let mut ends = Vec::new();
    for iterations in [4, 2, 1] {
        let (min_gap, final_gap, end) = head_on(iterations);
        eprintln!(
            "{iterations} solver iterations: min gap {min_gap:.4e} m, final gap {final_gap:.4e} m"
        );
        assert!(final_gap < 0.01, "they never met: gap {final_gap} m");
        assert!(
            min_gap > -0.005,
            "interpenetrated by {} m with {iterations} solver iterations",
            -min_gap
        );
        ends.push(end);
    }
    // The setting reaches rapier's solver: the pushing match ends elsewhere with fewer.
    assert_ne!(ends[0], ends[2], "one solver iteration stepped like four");
}
