//! A world snapshot restored, in the same world or a freshly built one, continues exactly as
//! the uninterrupted run: every bit of truth, odometry and sensing, through contacts, noisy
//! sensing with dropout, noisy odometry and pushes. Bad bytes and mismatched worlds are clear
//! errors that leave the world as it was.

mod common;

use isoswarm_core::component::Component;
use isoswarm_core::{SensorFrame, WheelSpeeds};
use isoswarm_world::{
    OdometryParams, PhysicsWorld, RobotId, RobotPose, SensingParams, WorldComponent, WorldConfig,
    WorldError,
};

fn config(seed: u64) -> WorldConfig {
    WorldConfig {
        sensing: SensingParams {
            range: 1.5,
            max_neighbours: 4,
            noise_std: 0.01,
            dropout: 0.2,
        },
        odometry: OdometryParams {
            enabled: true,
            encoder_noise_std: 0.005,
            scale_error_std: 0.02,
        },
        seed,
        ..WorldConfig::default()
    }
}

/// Eight robots in two rows facing each other, close enough to collide head on.
fn poses() -> Vec<RobotPose> {
    (0..8)
        .map(|i| {
            let row = (i / 4) as f64;
            let x = (i % 4) as f64 * 0.7 - 1.0;
            RobotPose::new(x, -0.4 + 0.8 * row, if row == 0.0 { 1.5 } else { -1.6 })
        })
        .collect()
}

fn world(seed: u64) -> PhysicsWorld {
    let mut w = PhysicsWorld::new(config(seed)).unwrap();
    for p in poses() {
        w.add_robot(p).unwrap();
    }
    w
}

/// Deterministic, step-dependent commands and a push, so the continuation is not steady.
fn drive(w: &mut PhysicsWorld, k: usize) {
    let cmds: Vec<WheelSpeeds> = (0..w.slot_count())
        .map(|i| {
            let a = 0.3 + 0.1 * ((k + i) as f64 * 0.37).sin();
            WheelSpeeds {
                left: a,
                right: a + 0.05 * (i as f64 - 3.5),
            }
        })
        .collect();
    w.set_commands(&cmds).unwrap();
    if k.is_multiple_of(7) {
        w.apply_force(RobotId(2), 15.0, -4.0).unwrap();
    }
    w.step().unwrap();
}

/// Every bit of what a run shows: truth, estimate, wheel speeds, the sensed frame.
fn record(w: &mut PhysicsWorld, frame: &mut SensorFrame) -> Vec<u64> {
    w.sense(frame);
    let mut out = Vec::new();
    common::push_kinematics_bits(w, &mut out);
    out.extend(frame.neighbour_count.iter().map(|&c| c as u64));
    out.extend(frame.neighbour_dx.iter().map(|x| x.to_bits()));
    out.extend(frame.neighbour_dy.iter().map(|x| x.to_bits()));
    out.push(w.time().to_bits());
    out
}

fn continue_run(w: &mut PhysicsWorld, from: usize, steps: usize) -> Vec<Vec<u64>> {
    let mut frame = SensorFrame::new(w.slot_count(), 4);
    (from..from + steps)
        .map(|k| {
            drive(w, k);
            record(w, &mut frame)
        })
        .collect()
}

#[test]
fn restore_then_continue_is_bit_identical_in_the_same_and_a_fresh_world() {
    let (n, m) = (90, 120);
    let mut w = world(7);
    let mut frame = SensorFrame::new(w.slot_count(), 4);
    for k in 0..n {
        drive(&mut w, k);
        w.sense(&mut frame); // sensing draws noise: the snapshot must carry the generator
    }
    let snap = w.snapshot();
    let reference = continue_run(&mut w, n, m);
    // The run is not trivial: robots met (contacts) and sensed each other.
    let t = w.true_poses();
    let min_gap = (0..8)
        .flat_map(|i| (0..i).map(move |j| (i, j)))
        .map(|(i, j)| (t.x[i] - t.x[j]).hypot(t.y[i] - t.y[j]))
        .fold(f64::INFINITY, f64::min);
    assert!(min_gap < 0.6, "robots never came close: {min_gap}");

    w.restore(&snap).unwrap();
    assert_eq!(continue_run(&mut w, n, m), reference, "restored in place");

    let mut fresh = world(7);
    fresh.restore(&snap).unwrap();
    assert_eq!(
        continue_run(&mut fresh, n, m),
        reference,
        "restored into a fresh world"
    );

    let mut rebuilt = PhysicsWorld::from_snapshot(&snap).unwrap();
    assert_eq!(continue_run(&mut rebuilt, n, m), reference, "from_snapshot");
}

#[test]
fn garbage_and_mismatched_snapshots_are_errors_that_change_nothing() {
    let mut w = world(3);
    for k in 0..10 {
        drive(&mut w, k);
    }
    let before = w.snapshot();
    let err = |r: Result<(), WorldError>| r.unwrap_err().to_string();

    let e = err(w.restore(b"not a snapshot"));
    assert!(e.contains("not a world snapshot"), "{e}");
    let mut truncated = before.clone();
    truncated.truncate(before.len() / 2);
    let e = err(w.restore(&truncated));
    assert!(e.contains("checksum"), "{e}");

    let mut other = PhysicsWorld::new(config(3)).unwrap();
    for p in &poses()[..5] {
        other.add_robot(*p).unwrap();
    }
    let e = err(w.restore(&other.snapshot()));
    assert!(e.contains("5 robot slots, this world 8"), "{e}");
    let e = err(w.restore(&world(4).snapshot()));
    assert!(e.contains("seed 4, this world 3"), "{e}");

    assert_eq!(w.snapshot(), before, "a refused restore changed the world");
}

#[test]
fn the_world_component_snapshot_round_trips_through_the_component_contract() {
    let mut c = WorldComponent::new(config(11), &poses()).unwrap();
    let wl = c.variable("wheel_left").unwrap().value_reference;
    let wr = c.variable("wheel_right").unwrap().value_reference;
    let fx = c.variable("force_x").unwrap().value_reference;
    let nx = c.variable("neighbour_dx").unwrap().value_reference;
    let tx = c.variable("true_x").unwrap().value_reference;
    let step = |c: &mut WorldComponent, k: usize| -> Vec<u64> {
        let l: Vec<f64> = (0..8).map(|i| 0.2 + 0.01 * (i + k % 5) as f64).collect();
        c.set_real(wl, 0, &l).unwrap();
        c.set_real(wr, 0, &[0.25; 8]).unwrap();
        c.set_real(fx, 0, &[if k.is_multiple_of(3) { 5.0 } else { 0.0 }; 8])
            .unwrap();
        c.do_step(k as f64 * 0.1, 0.1).unwrap();
        let mut out = vec![0.0; 8 * 4 + 8];
        c.get_real(nx, 0, &mut out[..32]).unwrap();
        c.get_real(tx, 0, &mut out[32..]).unwrap();
        out.iter().map(|x| x.to_bits()).collect()
    };
    for k in 0..10 {
        step(&mut c, k);
    }
    let snap = c.snapshot();
    let reference: Vec<_> = (10..25).map(|k| step(&mut c, k)).collect();
    let mut fresh = WorldComponent::new(config(11), &poses()).unwrap();
    fresh.restore(&snap).unwrap();
    assert_eq!(fresh.time(), 1.0);
    let again: Vec<_> = (10..25).map(|k| step(&mut fresh, k)).collect();
    assert_eq!(again, reference);

    let e = fresh.restore(&[1, 2, 3]).unwrap_err().to_string();
    assert!(e.contains("not a world component snapshot"), "{e}");
    let small = WorldComponent::new(config(11), &poses()[..6]).unwrap();
    let e = fresh.restore(&small.snapshot()).unwrap_err().to_string();
    assert!(e.contains("6 robots") && e.contains("this world 8"), "{e}");
}
