//! Eq. (10)–(11): a kinematic unicycle driven by the nonholonomic law reaches the curve from
//! any start, including facing away from it.
use isoswarm_core::implicit::{Constraint, ImplicitFunction};
use isoswarm_core::params::RepulsionParams;
use isoswarm_core::{ControllerParams, LibraryEntry, SwarmController};

#[test]
fn unicycle_law_drives_a_differential_robot_to_the_curve() {
    let mut c: Vec<Constraint> = (0..16)
        .map(|i| {
            let a = i as f64 / 16.0 * std::f64::consts::TAU;
            Constraint::new(3.0 * a.cos(), 3.0 * a.sin(), 0.0)
        })
        .collect();
    c.push(Constraint::new(0.0, 0.0, -3.0));
    c.push(Constraint::new(8.0, 0.0, 5.0));
    c.push(Constraint::new(-8.0, 0.0, 5.0));
    c.push(Constraint::new(0.0, 8.0, 5.0));
    let f = ImplicitFunction::fit(&c).unwrap().0;
    let starts = [
        [6.0, 0.0, 0.0],
        [0.0, -6.0, 1.0],
        [0.5, 0.5, 2.0],
        [-5.0, 4.0, -2.5],
    ];
    let n = starts.len();
    let params = ControllerParams {
        repulsion: RepulsionParams {
            enabled: false,
            ..Default::default()
        },
        ..ControllerParams::unicycle()
    };
    let mut ctrl = SwarmController::new(
        n,
        4,
        params,
        vec![LibraryEntry {
            name: "c".into(),
            function: f.clone(),
        }],
    )
    .unwrap();
    let mut pose = starts;
    let (mut v, mut w) = (vec![0.0; n], vec![0.0; n]);
    let dt = 0.1;
    for _ in 0..1200 {
        for i in 0..n {
            ctrl.inputs.x[i] = pose[i][0];
            ctrl.inputs.y[i] = pose[i][1];
            ctrl.inputs.theta[i] = pose[i][2];
            ctrl.inputs.vx[i] = v[i] * pose[i][2].cos();
            ctrl.inputs.vy[i] = v[i] * pose[i][2].sin();
            ctrl.inputs.omega[i] = w[i];
        }
        ctrl.step(dt).unwrap();
        for i in 0..n {
            // Exact unicycle kinematics from the wheel commands, eq. (10).
            let (l, r) = (ctrl.outputs.wheel_left[i], ctrl.outputs.wheel_right[i]);
            assert!(
                l.abs() <= 0.5 + 1e-12 && r.abs() <= 0.5 + 1e-12,
                "wheel speed limit"
            );
            v[i] = 0.5 * (l + r);
            w[i] = (r - l) / 0.38;
            let sub = 10;
            for _ in 0..sub {
                pose[i][0] += v[i] * pose[i][2].cos() * dt / sub as f64;
                pose[i][1] += v[i] * pose[i][2].sin() * dt / sub as f64;
                pose[i][2] += w[i] * dt / sub as f64;
            }
        }
    }
    for (i, p) in pose.iter().enumerate() {
        let r = p[0].hypot(p[1]);
        assert!((r - 3.0).abs() < 0.1, "robot {i} ended at radius {r}");
    }
}
