//! Two robots driven into each other at full speed meet and stay apart (rapier contacts), within
//! rapier's tolerance.
mod common;

use isoswarm_world::RobotPose;

#[test]
fn robots_driven_head_on_collide_without_interpenetrating() {
    let mut world = common::world_in(10.0);
    let a = world.add_robot(RobotPose::new(-1.5, 0.0, 0.0)).unwrap();
    let b = world
        .add_robot(RobotPose::new(1.5, 0.02, std::f64::consts::PI))
        .unwrap();
    let top = world.config().robot.max_wheel_speed;
    world
        .set_wheel_speeds(
            a,
            isoswarm_core::WheelSpeeds {
                left: top,
                right: top,
            },
        )
        .unwrap();
    world
        .set_wheel_speeds(
            b,
            isoswarm_core::WheelSpeeds {
                left: top,
                right: top,
            },
        )
        .unwrap();
    let mut min_gap = f64::INFINITY;
    for _ in 0..600 {
        world.step().unwrap();
        min_gap = min_gap.min(common::gap(&world, a, b));
    }
    let final_gap = common::gap(&world, a, b);
    eprintln!("min gap {min_gap:.4e} m, final gap {final_gap:.4e} m");
    assert!(final_gap < 0.01, "they never met: gap {final_gap} m");
    assert!(min_gap > -0.005, "interpenetrated by {} m", -min_gap);
    for id in [a, b] {
        let p = world.true_pose(id).unwrap();
        assert!(p.x.is_finite() && p.y.is_finite() && p.theta.is_finite());
    }
}
