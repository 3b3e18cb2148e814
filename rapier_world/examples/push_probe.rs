//! Probe: robot A drives into robot B's side; how far does B move?
use isoswarm_core::WheelSpeeds;
use isoswarm_world::{PhysicsWorld, RobotPose, WorldConfig};

fn main() {
    let mut w = PhysicsWorld::new(WorldConfig::default()).unwrap();
    let a = w.add_robot(RobotPose::new(-1.0, 0.0, 0.0)).unwrap();
    let b = w
        .add_robot(RobotPose::new(0.0, 0.0, std::f64::consts::FRAC_PI_2))
        .unwrap();
    w.set_wheel_speeds(
        a,
        WheelSpeeds {
            left: 0.5,
            right: 0.5,
        },
    )
    .unwrap();
    for k in 0..600 {
        w.step().unwrap();
        if k % 60 == 0 {
            let pa = w.true_pose(a).unwrap();
            let pb = w.true_pose(b).unwrap();
            println!(
                "t={:.1} a.x={:.4} b=({:.4},{:.4},{:.3})",
                w.time(),
                pa.x,
                pb.x,
                pb.y,
                pb.theta
            );
        }
    }
}
