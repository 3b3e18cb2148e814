//! A robot driven at a wall at full speed, for a long time, stays inside the arena.
mod common;

use isoswarm_world::RobotPose;

#[test]
fn a_robot_driven_at_a_wall_cannot_leave_the_arena() {
    let half = 2.0;
    let mut world = common::world_in(half);
    // One straight into the wall, one at a slant (it scrapes along the wall into a corner),
    // one turning (it grinds the wall with its corners).
    let ids = [
        world.add_robot(RobotPose::new(0.0, 0.0, 0.0)).unwrap(),
        world.add_robot(RobotPose::new(0.0, -1.0, -0.4)).unwrap(),
        world.add_robot(RobotPose::new(-1.0, 1.0, 2.0)).unwrap(),
    ];
    let top = world.config().robot.max_wheel_speed;
    let cmds = [(top, top), (top, top), (top, 0.8 * top)];
    for (id, (l, r)) in ids.iter().zip(cmds) {
        world
            .set_wheel_speeds(*id, isoswarm_core::WheelSpeeds { left: l, right: r })
            .unwrap();
    }
    let tolerance = 0.005;
    let mut worst: f64 = 0.0;
    for _ in 0..(60 * 120) {
        world.step().unwrap();
        for &id in &ids {
            let pose = world.true_pose(id).unwrap();
            for [x, y] in common::footprint_corners(&world, pose) {
                worst = worst.max(x.abs() - half).max(y.abs() - half);
            }
        }
    }
    eprintln!("worst wall overshoot {worst:.4e} m");
    assert!(
        worst < tolerance,
        "a footprint corner went {worst} m through a wall"
    );
}
