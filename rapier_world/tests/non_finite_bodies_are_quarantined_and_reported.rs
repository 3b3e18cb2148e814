//! A robot whose physics state goes NaN is taken out and reported as an error value; the other
//! robots carry on and nothing panics.
use isoswarm_core::{SensorFrame, WheelSpeeds};
use isoswarm_world::{PhysicsWorld, RobotId, RobotPose, WorldConfig, WorldError};
use rapier2d::math::Vector;

#[test]
fn non_finite_bodies_are_quarantined_and_reported() {
    let mut world = PhysicsWorld::new(WorldConfig::default()).unwrap();
    let a = world.add_robot(RobotPose::new(0.0, 0.0, 0.0)).unwrap();
    let b = world.add_robot(RobotPose::new(3.0, 0.0, 0.0)).unwrap();
    for id in [a, b] {
        world
            .set_wheel_speeds(
                id,
                WheelSpeeds {
                    left: 0.2,
                    right: 0.2,
                },
            )
            .unwrap();
    }
    world.step().unwrap();
    // Corrupt robot a behind the world's back, as a solver blow-up would.
    world
        .body_mut(a)
        .unwrap()
        .set_linvel(Vector::new(f32::NAN, 0.0), true);
    match world.step() {
        Err(WorldError::Quarantined { robots }) => assert_eq!(robots, [a]),
        other => panic!("expected a quarantine report, got {other:?}"),
    }
    assert_eq!(world.quarantined(), [a]);
    assert!(!world.is_active(a) && world.is_active(b));
    let before = world.true_pose(b).unwrap().x;
    for _ in 0..30 {
        world.step().unwrap();
    }
    assert!(
        world.true_pose(b).unwrap().x > before + 0.05,
        "the healthy robot kept driving"
    );
    let p = world.true_pose(a).unwrap();
    assert!(
        p.x.is_finite() && p.y.is_finite(),
        "the quarantined robot keeps its last finite pose"
    );
    let mut frame = SensorFrame::new(2, 4);
    world.sense(&mut frame);
    assert_eq!(frame.active, [false, true]);
    // Removing it frees the slot for a fresh robot.
    world.remove_robot(a).unwrap();
    assert!(world.quarantined().is_empty());
    assert_eq!(
        world.add_robot(RobotPose::new(0.0, 0.0, 0.0)).unwrap(),
        RobotId(0)
    );
    world.step().unwrap();
}
