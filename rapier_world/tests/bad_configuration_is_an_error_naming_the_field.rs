//! Bad parameters are errors that name the field, never panics; so are NaN commands and poses.
use isoswarm_core::WheelSpeeds;
use isoswarm_world::{
    Er1Params, Obstacle, PhysicsWorld, RobotPose, SensingParams, WorldConfig, WorldError,
};

fn field_of(e: WorldError) -> String {
    match e {
        WorldError::InvalidParam { field, .. } => field,
        other => panic!("expected InvalidParam, got {other}"),
    }
}

#[test]
fn negative_mass_zero_track_and_nan_are_named() {
    let p = Er1Params {
        chassis_mass: -1.0,
        ..Er1Params::default()
    };
    assert_eq!(field_of(p.validate().unwrap_err()), "chassis_mass");
    let p = Er1Params {
        track_width: 0.0,
        ..Er1Params::default()
    };
    assert_eq!(field_of(p.validate().unwrap_err()), "track_width");
    let p = Er1Params {
        tyre_friction: f64::NAN,
        ..Er1Params::default()
    };
    assert_eq!(field_of(p.validate().unwrap_err()), "tyre_friction");
    let p = Er1Params {
        center_of_mass_x: -0.5,
        ..Er1Params::default()
    }; // behind the caster: the robot would tip
    assert_eq!(field_of(p.validate().unwrap_err()), "center_of_mass_x");
}

#[test]
fn world_config_errors_carry_the_path() {
    let c = WorldConfig {
        robot: Er1Params {
            laptop_mass: -2.0,
            ..Er1Params::default()
        },
        ..WorldConfig::default()
    };
    assert_eq!(
        field_of(PhysicsWorld::new(c).err().unwrap()),
        "robot.laptop_mass"
    );
    let c = WorldConfig {
        dt: f64::NAN,
        ..WorldConfig::default()
    };
    assert_eq!(field_of(PhysicsWorld::new(c).err().unwrap()), "dt");
    for n in [0, 65] {
        let c = WorldConfig {
            solver_iterations: n,
            ..WorldConfig::default()
        };
        let e = PhysicsWorld::new(c).err().unwrap().to_string();
        assert!(
            e.contains("`solver_iterations`") && e.contains(&format!("got {n}")),
            "{e}"
        );
    }
    let c = WorldConfig {
        sensing: SensingParams {
            dropout: 1.5,
            ..SensingParams::default()
        },
        ..WorldConfig::default()
    };
    assert_eq!(
        field_of(PhysicsWorld::new(c).err().unwrap()),
        "sensing.dropout"
    );
    let c = WorldConfig {
        obstacles: vec![
            Obstacle::Circle {
                x: 0.0,
                y: 0.0,
                radius: 1.0,
            },
            Obstacle::Circle {
                x: 0.0,
                y: 0.0,
                radius: -1.0,
            },
        ],
        ..WorldConfig::default()
    };
    assert_eq!(
        field_of(PhysicsWorld::new(c).err().unwrap()),
        "obstacles[1].radius"
    );
    let mut c = WorldConfig::default();
    c.arena.max_x = c.arena.min_x;
    assert_eq!(field_of(PhysicsWorld::new(c).err().unwrap()), "arena.max_x");
}

#[test]
fn parameter_files_are_checked_too() {
    let text =
        include_str!("../../models/er1.toml").replace("track_width = 0.38", "track_width = 0.0");
    assert_eq!(
        field_of(Er1Params::from_toml_str(&text, "test").unwrap_err()),
        "track_width"
    );
    let text = include_str!("../../models/er1.toml").replace("track_width", "track_widht");
    let e = Er1Params::from_toml_str(&text, "test").unwrap_err();
    assert!(
        matches!(e, WorldError::Parse { .. }) && e.to_string().contains("track_widht"),
        "{e}"
    );
    let e = Er1Params::load("/nonexistent/er1.toml").unwrap_err();
    assert!(
        matches!(e, WorldError::Io { .. }) && e.to_string().contains("/nonexistent/er1.toml"),
        "{e}"
    );
    let loaded =
        Er1Params::load(concat!(env!("CARGO_MANIFEST_DIR"), "/../models/er1.toml")).unwrap();
    assert_eq!(loaded, Er1Params::default());
}

#[test]
fn a_nan_wheel_command_stops_the_robot_and_does_not_panic() {
    let mut world = PhysicsWorld::new(WorldConfig::default()).unwrap();
    let id = world.add_robot(RobotPose::new(0.0, 0.0, 0.0)).unwrap();
    world
        .set_wheel_speeds(
            id,
            WheelSpeeds {
                left: 0.3,
                right: 0.3,
            },
        )
        .unwrap();
    for _ in 0..30 {
        world.step().unwrap();
    }
    let e = world
        .set_wheel_speeds(
            id,
            WheelSpeeds {
                left: f64::NAN,
                right: 0.3,
            },
        )
        .unwrap_err();
    assert!(matches!(e, WorldError::NonFiniteCommand { .. }), "{e}");
    assert!(
        world
            .set_commands(&[WheelSpeeds {
                left: 0.1,
                right: f64::INFINITY
            }])
            .is_err()
    );
    for _ in 0..60 {
        world.step().unwrap();
    }
    let p = world.true_pose(id).unwrap();
    assert!(p.x.is_finite() && p.y.is_finite());
    assert!(
        world.true_poses().vx[0].abs() < 1e-6,
        "the robot should have stopped"
    );
    assert_eq!(world.wheel_speeds(id).unwrap(), WheelSpeeds::default());
}

#[test]
fn nan_poses_and_forces_are_rejected() {
    let mut world = PhysicsWorld::new(WorldConfig::default()).unwrap();
    assert_eq!(
        field_of(
            world
                .add_robot(RobotPose::new(f64::NAN, 0.0, 0.0))
                .unwrap_err()
        ),
        "pose.x"
    );
    assert_eq!(
        field_of(
            world
                .add_robot(RobotPose::new(0.0, 0.0, f64::INFINITY))
                .unwrap_err()
        ),
        "pose.theta"
    );
    assert_eq!(
        field_of(world.add_robot(RobotPose::new(50.0, 0.0, 0.0)).unwrap_err()),
        "pose"
    );
    let id = world.add_robot(RobotPose::new(0.0, 0.0, 0.0)).unwrap();
    assert_eq!(
        field_of(world.apply_force(id, f64::NAN, 0.0).unwrap_err()),
        "force.x"
    );
    assert!(matches!(
        world.set_commands(&[]),
        Err(WorldError::LengthMismatch { .. })
    ));
}
