//! Robot A drives into robot B's side. A's drive can push with at most 2 τ/r = 36 N, less than
//! the 65 N B's tyres hold sideways: after the impact B must stay where it is, and the two must
//! not sink into each other (floor friction that lags rapier's contacts by a step lets A shove
//! B along at about 5 cm/s).
mod common;

use isoswarm_core::WheelSpeeds;
use isoswarm_world::RobotPose;

#[test]
fn a_pusher_weaker_than_the_tyres_grip_cannot_shove_a_robot_sideways() {
    let mut world = common::world_in(10.0);
    let a = world.add_robot(RobotPose::new(-1.0, 0.0, 0.0)).unwrap();
    let b = world
        .add_robot(RobotPose::new(0.0, 0.0, std::f64::consts::FRAC_PI_2))
        .unwrap();
    let r = world.config().robot.clone();
    assert!(2.0 * r.traction_limit() < r.lateral_holding_force());
    world
        .set_wheel_speeds(
            a,
            WheelSpeeds {
                left: 0.5,
                right: 0.5,
            },
        )
        .unwrap();
    // Drive in and let the impact settle.
    for _ in 0..150 {
        world.step().unwrap();
    }
    let settled = world.true_pose(b).unwrap();
    let mut min_gap = f64::INFINITY;
    for _ in 0..300 {
        world.step().unwrap();
        min_gap = min_gap.min(common::gap(&world, a, b));
    }
    let end = world.true_pose(b).unwrap();
    let crept = (end.x - settled.x).hypot(end.y - settled.y);
    eprintln!(
        "B crept {crept:.2e} m in 5 s of pushing; min gap {min_gap:.2e} m; impact shove {:.3} m",
        settled.x
    );
    assert!(crept < 1e-3, "B was shoved {crept} m in 5 s");
    assert!((end.theta - settled.theta).abs() < 1e-3);
    assert!(min_gap > -0.005, "A sank {} m into B", -min_gap);
    assert!(common::gap(&world, a, b) < 0.005, "A is not pressing on B");
}
