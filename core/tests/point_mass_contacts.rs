//! The point-mass plant's contacts: the analytic spring-damper force, and the same forces
//! whether they ride on the sensing walk (sense, then step) or are computed by the step
//! itself, including when a caller moves robots between the two.
use isoswarm_core::SensorFrame;
use isoswarm_core::pointmass::{InitialDistribution, PointMassParams, PointMassWorld};

const DT: f64 = 0.01;

fn frame(n: usize) -> SensorFrame {
    let mut f = SensorFrame::new(n, 8);
    f.resize(n);
    f
}

/// Velocities after one step with zero commands: the contact forces times dt.
fn kick(w: &mut PointMassWorld) -> (Vec<f64>, Vec<f64>) {
    let zeros = vec![0.0; w.len()];
    w.step(&zeros, &zeros, DT);
    (w.vx.clone(), w.vy.clone())
}

#[test]
fn two_overlapping_robots_are_pushed_apart_by_the_spring() {
    let p = PointMassParams::default();
    let d = 0.3; // overlap 2r − d = 0.1 m
    for sensed in [false, true] {
        let mut w = PointMassWorld::new(p, &[[0.0, 0.0, 0.0], [d, 0.0, 0.0]]);
        if sensed {
            w.sense(0.8, &mut frame(2));
        }
        let (vx, vy) = kick(&mut w);
        let want = p.contact_stiffness * (2.0 * p.radius - d) * DT;
        assert!((vx[0] + want).abs() < 1e-12, "sensed {sensed}: {vx:?}");
        assert!((vx[1] - want).abs() < 1e-12, "sensed {sensed}: {vx:?}");
        assert_eq!(vy, vec![0.0, 0.0]);
    }
    // Apart: no force at all.
    let mut w = PointMassWorld::new(p, &[[0.0, 0.0, 0.0], [0.41, 0.0, 0.0]]);
    w.sense(0.8, &mut frame(2));
    assert_eq!(kick(&mut w), (vec![0.0; 2], vec![0.0; 2]));
}

fn crowd(n: usize) -> PointMassWorld {
    let poses = InitialDistribution::Disc {
        x: 0.0,
        y: 0.0,
        radius: 0.2 * (n as f64).sqrt(),
    }
    .sample(n, 7)
    .unwrap();
    let mut w = PointMassWorld::new(PointMassParams::default(), &poses);
    for i in 0..n {
        w.vx[i] = (i as f64 * 0.7).sin();
        w.vy[i] = (i as f64 * 1.3).cos();
    }
    w
}

fn assert_close(a: &(Vec<f64>, Vec<f64>), b: &(Vec<f64>, Vec<f64>)) {
    let mut touched = 0;
    for i in 0..a.0.len() {
        for (p, q) in [(a.0[i], b.0[i]), (a.1[i], b.1[i])] {
            assert!(
                (p - q).abs() <= 1e-12 * q.abs().max(1.0),
                "robot {i}: {p} vs {q}"
            );
        }
        touched += usize::from(a.0[i] != crowd_v(i).0);
    }
    assert!(touched > 100, "the crowd should be in contact: {touched}");
}

fn crowd_v(i: usize) -> (f64, f64) {
    ((i as f64 * 0.7).sin(), (i as f64 * 1.3).cos())
}

#[test]
fn forces_from_the_sensing_walk_equal_those_the_step_computes() {
    let n = 2000;
    let alone = kick(&mut crowd(n));
    let mut w = crowd(n);
    w.sense(0.8, &mut frame(n));
    assert_close(&kick(&mut w), &alone);
    // A range shorter than the contact distance cannot carry the contacts: the step does.
    let mut w = crowd(n);
    w.sense(0.1, &mut frame(n));
    assert_close(&kick(&mut w), &alone);
}

#[test]
fn moving_robots_between_sense_and_step_is_seen_by_the_step() {
    let n = 2000;
    let mut moved = crowd(n);
    moved.x[17] += 0.05;
    moved.vy[400] = 3.0;
    moved.remove_robot(5);
    let want = kick(&mut moved.clone());
    let mut w = crowd(n);
    w.sense(0.8, &mut frame(n));
    w.x[17] += 0.05;
    w.vy[400] = 3.0;
    w.remove_robot(5);
    let got = kick(&mut w);
    assert_eq!(got.0.to_vec(), want.0);
    assert_eq!(got.1.to_vec(), want.1);
    // And the contacts change with the move (the check above is not vacuous).
    let mut w = crowd(n);
    w.sense(0.8, &mut frame(n));
    let stale = kick(&mut w);
    assert_ne!(stale.0, want.0);
}
