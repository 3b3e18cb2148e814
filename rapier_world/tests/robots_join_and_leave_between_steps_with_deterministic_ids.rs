//! Robots can be added and removed between steps; ids are the lowest free slot, so the same
//! calls give the same ids, and a removed robot is neither simulated nor sensed.
use isoswarm_core::{SensorFrame, WheelSpeeds};
use isoswarm_world::{PhysicsWorld, RobotId, RobotPose, WorldConfig, WorldError};

#[test]
fn robots_join_and_leave_between_steps_with_deterministic_ids() {
    let mut world = PhysicsWorld::new(WorldConfig::default()).unwrap();
    let ids: Vec<RobotId> = (0..4)
        .map(|i| world.add_robot(RobotPose::new(i as f64, 0.0, 0.0)).unwrap())
        .collect();
    assert_eq!(ids, [RobotId(0), RobotId(1), RobotId(2), RobotId(3)]);
    for &id in &ids {
        world
            .set_wheel_speeds(
                id,
                WheelSpeeds {
                    left: 0.1,
                    right: 0.1,
                },
            )
            .unwrap();
    }
    world.step().unwrap();
    world.remove_robot(RobotId(1)).unwrap();
    world.remove_robot(RobotId(2)).unwrap();
    assert!(matches!(
        world.remove_robot(RobotId(2)),
        Err(WorldError::UnknownRobot(RobotId(2)))
    ));
    assert!(matches!(
        world.set_wheel_speeds(RobotId(9), WheelSpeeds::default()),
        Err(WorldError::UnknownRobot(_))
    ));
    assert_eq!(world.robot_count(), 2);
    world.step().unwrap();

    // Sensing right after a change sees the change (no step in between needed).
    let mut frame = SensorFrame::new(0, 4);
    world.sense(&mut frame);
    assert_eq!(frame.len(), 4);
    assert_eq!(frame.active, [true, false, false, true]);
    assert_eq!(
        frame.neighbour_count[0], 0,
        "robot 3 is 3 m away and 1, 2 are gone"
    );
    let new = world.add_robot(RobotPose::new(0.0, 1.0, 0.0)).unwrap();
    assert_eq!(new, RobotId(1), "the lowest free slot is reused");
    world.sense(&mut frame);
    assert_eq!(frame.active, [true, true, false, true]);
    assert_eq!(frame.neighbour_count[0], 1);
    assert_eq!(
        world.add_robot(RobotPose::new(5.0, 5.0, 0.0)).unwrap(),
        RobotId(2)
    );
    assert_eq!(
        world.add_robot(RobotPose::new(-5.0, 5.0, 0.0)).unwrap(),
        RobotId(4)
    );
    assert_eq!(
        world.robot_ids().collect::<Vec<_>>(),
        (0..5).map(RobotId).collect::<Vec<_>>()
    );
    for _ in 0..10 {
        world.step().unwrap();
    }
    // The new robot starts at rest and the old ones kept driving.
    assert!(world.true_poses().vx[0] > 0.09);
    assert!(world.true_poses().vx[1].abs() < 1e-9);
}

#[test]
fn the_same_history_gives_the_same_trace() {
    let run = || {
        let mut world = PhysicsWorld::new(WorldConfig::default()).unwrap();
        for i in 0..6 {
            let id = world
                .add_robot(RobotPose::new(
                    0.6 * i as f64,
                    0.1 * i as f64,
                    0.3 * i as f64,
                ))
                .unwrap();
            world
                .set_wheel_speeds(
                    id,
                    WheelSpeeds {
                        left: 0.4,
                        right: -0.1 * i as f64,
                    },
                )
                .unwrap();
        }
        for k in 0..240 {
            if k == 60 {
                world.remove_robot(RobotId(2)).unwrap();
            }
            if k == 120 {
                world.add_robot(RobotPose::new(-2.0, -2.0, 1.0)).unwrap();
            }
            world.step().unwrap();
        }
        world.true_poses().clone()
    };
    assert_eq!(run(), run());
}
