//! Equal rim speeds drive the robot straight at that speed, with no sideways slip.
mod common;

use isoswarm_world::RobotPose;

#[test]
fn straight_drive_reaches_the_commanded_speed_without_lateral_slip() {
    let mut world = common::world_in(20.0);
    let heading = 0.6;
    let id = world
        .add_robot(RobotPose::new(-5.0, -5.0, heading))
        .unwrap();
    let v = 0.3;
    common::drive(&mut world, id, v, v, 60); // 1 s: accelerating takes ~0.1 s
    let mut worst_lat: f64 = 0.0;
    for _ in 0..300 {
        world.step().unwrap();
        let (fwd, lat) = common::body_velocity(&world, id);
        assert!(
            (fwd - v).abs() < 0.02 * v,
            "forward speed {fwd} vs commanded {v}"
        );
        worst_lat = worst_lat.max(lat.abs());
        for s in world.wheel_ground_speeds()[id.index()] {
            assert!((s - v).abs() < 0.02 * v, "wheel ground speed {s}");
        }
    }
    eprintln!("worst lateral slip {worst_lat:.3e} m/s");
    assert!(worst_lat < 1e-4, "lateral slip {worst_lat} m/s");
    let p = world.true_pose(id).unwrap();
    assert!(
        (p.theta - heading).abs() < 1e-4,
        "heading drifted to {}",
        p.theta
    );
    // The path stays on the line through the start along the heading.
    let (dx, dy) = (p.x + 5.0, p.y + 5.0);
    let off_line = -heading.sin() * dx + heading.cos() * dy;
    assert!(
        off_line.abs() < 1e-3,
        "left the straight line by {off_line} m"
    );
}

#[test]
fn commands_beyond_the_top_speed_are_clamped() {
    let mut world = common::world_in(20.0);
    let id = world.add_robot(RobotPose::new(-15.0, 0.0, 0.0)).unwrap();
    common::drive(&mut world, id, 3.0, 3.0, 120);
    let top = world.config().robot.max_wheel_speed;
    let (fwd, _) = common::body_velocity(&world, id);
    assert!((fwd - top).abs() < 0.02 * top, "{fwd}");
}
