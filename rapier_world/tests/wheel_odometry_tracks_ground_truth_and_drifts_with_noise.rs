//! Noise-free wheel odometry follows the true path of a driven curve; with encoder noise and
//! scale errors it drifts, stays finite, and drifts the same way for the same seed; disabled,
//! there is none, and the world reports ground truth in its place.
mod common;

use isoswarm_core::{SensorFrame, WheelSpeeds};
use isoswarm_world::{OdometryParams, PhysicsWorld, RobotPose, WorldConfig};

fn drive_curve(odometry: OdometryParams, seed: u64) -> (PhysicsWorld, f64) {
    let mut world = PhysicsWorld::new(WorldConfig {
        odometry,
        seed,
        ..WorldConfig::default()
    })
    .unwrap();
    let id = world.add_robot(RobotPose::new(-2.0, -3.0, 0.4)).unwrap();
    let mut worst: f64 = 0.0;
    for k in 0..600 {
        // A curve whose curvature changes: a speed-up and a swerve half way.
        let cmd = if k < 300 {
            WheelSpeeds {
                left: 0.25,
                right: 0.35,
            }
        } else {
            WheelSpeeds {
                left: 0.45,
                right: 0.2,
            }
        };
        world.set_wheel_speeds(id, cmd).unwrap();
        world.step().unwrap();
        let (t, e) = (world.true_poses(), world.estimated_poses());
        worst = worst.max((t.x[0] - e.x[0]).hypot(t.y[0] - e.y[0]));
    }
    (world, worst)
}

#[test]
fn noise_free_odometry_stays_within_a_centimetre_over_ten_seconds() {
    let (mut world, worst) = drive_curve(OdometryParams::default(), 0);
    eprintln!("noise-free odometry: worst position error {worst:.3e} m over 10 s");
    assert!(worst < 0.01, "{worst}");
    let (t, e) = (world.true_poses(), world.estimated_poses());
    let dtheta = (t.theta[0] - e.theta[0]).abs();
    assert!(dtheta < 1e-3, "heading error {dtheta}");
    // The path really is a curve that went somewhere.
    assert!((t.x[0] + 2.0).hypot(t.y[0] + 3.0) > 1.5);
    // The sensor frame reports the estimate.
    let mut frame = SensorFrame::new(1, 4);
    let (ex, ey) = (e.x[0], e.y[0]);
    world.sense(&mut frame);
    assert_eq!((frame.x[0], frame.y[0]), (ex, ey));
}

#[test]
fn noisy_odometry_drifts_but_is_finite_and_reproducible() {
    let noisy = OdometryParams {
        enabled: true,
        encoder_noise_std: 0.02,
        scale_error_std: 0.03,
    };
    let (a, worst_a) = drive_curve(noisy, 11);
    let (b, _) = drive_curve(noisy, 11);
    let (c, _) = drive_curve(noisy, 12);
    eprintln!("noisy odometry: worst position error {worst_a:.3e} m over 10 s");
    assert!(worst_a > 0.01, "expected drift, got {worst_a}");
    assert!(worst_a.is_finite() && worst_a < 2.0);
    assert_eq!(a.estimated_poses(), b.estimated_poses());
    assert_ne!(a.estimated_poses(), c.estimated_poses());
    // The ground truth does not depend on the odometry noise.
    assert_eq!(a.true_poses(), c.true_poses());
}

/// Odometry off, with noise and scale errors set that must have no effect.
fn disabled() -> OdometryParams {
    OdometryParams {
        enabled: false,
        encoder_noise_std: 0.5,
        scale_error_std: 0.5,
    }
}

#[test]
fn disabled_odometry_reports_ground_truth() {
    let off = disabled();
    let (mut world, _) = drive_curve(off, 3);
    let mut frame = SensorFrame::new(1, 4);
    world.sense(&mut frame);
    let t = world.true_poses();
    assert_eq!(
        (frame.x[0], frame.y[0], frame.theta[0]),
        (t.x[0], t.y[0], t.theta[0])
    );
    assert_eq!(
        (frame.vx[0], frame.vy[0], frame.omega[0]),
        (t.vx[0], t.vy[0], t.omega[0])
    );
}

#[test]
fn disabled_odometry_integrates_nothing_and_its_estimate_is_the_truth() {
    let off = disabled();
    let (world, _) = drive_curve(off, 3);
    // The very same numbers, not a close estimate: no odometry was integrated.
    assert_eq!(world.estimated_poses(), world.true_poses());
    // With odometry on (noise-free), the estimate is a dead-reckoned path of its own.
    let (world, _) = drive_curve(OdometryParams::default(), 3);
    assert_ne!(world.estimated_poses(), world.true_poses());
}
