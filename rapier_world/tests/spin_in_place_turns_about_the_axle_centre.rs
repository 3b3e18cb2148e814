//! Opposite rim speeds spin the robot about its axle centre at (v_r − v_l) / track.
mod common;

use isoswarm_world::RobotPose;

#[test]
fn spin_in_place_turns_about_the_axle_centre() {
    let mut world = common::world_in(5.0);
    let start = RobotPose::new(1.0, -0.5, 0.3);
    let id = world.add_robot(start).unwrap();
    let v = 0.2;
    let track = world.config().robot.track_width;
    let rate = 2.0 * v / track;
    // Spin up, then measure one full revolution.
    common::drive(&mut world, id, -v, v, 30);
    let steps = (std::f64::consts::TAU / rate / world.dt()).round() as usize;
    let mut turned = 0.0;
    let mut prev = world.true_pose(id).unwrap().theta;
    let mut drift: f64 = 0.0;
    for _ in 0..steps {
        world.step().unwrap();
        let p = world.true_pose(id).unwrap();
        let omega = world.true_poses().omega[id.index()];
        assert!(
            (omega - rate).abs() < 0.01 * rate,
            "yaw rate {omega} vs {rate}"
        );
        turned += isoswarm_world_angle_diff(p.theta, prev);
        prev = p.theta;
        drift = drift.max(((p.x - start.x).powi(2) + (p.y - start.y).powi(2)).sqrt());
    }
    eprintln!("turned {turned:.5} rad, max axle drift {drift:.3e} m");
    assert!(
        (turned - std::f64::consts::TAU).abs() < 0.02,
        "turned {turned} rad in one period"
    );
    assert!(
        drift < 0.01,
        "axle centre drifted {drift} m during the revolution"
    );
}

fn isoswarm_world_angle_diff(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d - std::f64::consts::TAU
    } else {
        d
    }
}
