//! Robots are anonymous and may join or leave between steps; the rest keep converging.
mod support;

use isoswarm_core::ControllerParams;
use isoswarm_core::metrics::distance_estimate;
use isoswarm_core::pointmass::PointMassParams;
use support::*;

#[test]
fn robots_join_and_leave_mid_run() {
    let f = circle(6.0);
    let mut run = point_mass_run(
        30,
        ControllerParams::default(),
        PointMassParams::default(),
        uniform(8.0, 0.5),
        vec![(0.0, f)],
        3,
        10.0,
        10,
    );
    for _ in 0..100 {
        run.step().unwrap();
    }
    // Ten leave, five join at the centre (the controller sees inactive slots; new slots too).
    for i in 0..10 {
        run.plant.remove_robot(i * 3);
    }
    for j in 0..5 {
        let slot = run.plant.add_robot(0.3 * j as f64, 0.0);
        assert!(slot < 30, "a freed slot is reused");
    }
    for _ in 0..400 {
        run.step().unwrap();
    }
    let (fs, gn) = run.truth_field();
    let active = run.plant.active.clone();
    assert_eq!(active.iter().filter(|a| **a).count(), 25);
    for i in 0..30 {
        if active[i] {
            assert!(
                distance_estimate(fs[i], gn[i]) < 0.2,
                "robot {i} off the curve"
            );
        } else {
            assert_eq!(run.controller.outputs.ax[i], 0.0);
        }
    }
    // Filling the five free slots, then growing past the capacity: the Rust API resizes plant
    // and controller together.
    for j in 0..6 {
        run.plant.add_robot(-0.4 * j as f64, 0.5);
    }
    assert_eq!(run.plant.len(), 31);
    run.controller.resize(31);
    for _ in 0..400 {
        run.step().unwrap();
    }
    let (fs, gn) = run.truth_field();
    for i in 0..31 {
        assert!(
            distance_estimate(fs[i], gn[i]) < 0.2,
            "robot {i} off the curve after growing"
        );
    }
}
