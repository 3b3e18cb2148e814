//! §V, Fig. 9–10: robots gathered on one ellipse, switched to a function with two separate
//! ellipses, split onto both with no command to any robot.
mod support;

use isoswarm_core::ControllerParams;
use isoswarm_core::params::RepulsionParams;
use isoswarm_core::pointmass::PointMassParams;
use isoswarm_core::sim::Plant;
use support::*;

#[test]
fn swarm_splits_onto_two_contours() {
    let one = ellipses(&[(0.0, 0.0, 2.5, 1.5)], 12, 0.4);
    let two = ellipses(&[(0.0, 2.5, 1.2, 0.7), (0.0, -2.5, 1.2, 0.7)], 8, 0.3);
    let params = ControllerParams {
        repulsion: RepulsionParams {
            enabled: false,
            ..Default::default()
        },
        ..Default::default()
    };
    let plant = PointMassParams {
        radius: 0.15,
        ..Default::default()
    };
    let mut run = point_mass_run(
        12,
        params,
        plant,
        uniform(4.0, 0.4),
        vec![(0.0, one.clone()), (40.0, two.clone())],
        9,
        10.0,
        10,
    );
    for _ in 0..400 {
        run.step().unwrap();
    }
    // Gathered on the first ellipse.
    let t = run.plant.truth();
    for i in 0..12 {
        assert!(
            one.value(t.x[i], t.y[i]).abs() < 0.2,
            "robot {i} not on the first curve"
        );
    }
    for _ in 0..400 {
        run.step().unwrap();
    }
    let t = run.plant.truth();
    let (mut top, mut bottom) = (0, 0);
    for i in 0..12 {
        assert!(
            two.value(t.x[i], t.y[i]).abs() < 0.2,
            "robot {i} not on a new curve"
        );
        if t.y[i] > 0.0 { top += 1 } else { bottom += 1 }
    }
    assert!(top >= 3 && bottom >= 3, "split {top}/{bottom}");
}
