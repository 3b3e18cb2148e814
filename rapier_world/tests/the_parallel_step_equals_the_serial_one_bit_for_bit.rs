//! The step's per-robot work spread over rayon's pool gives the same bits as the serial loop,
//! for any number of threads: ground truth, odometry (with and without encoder noise), wheel
//! ground speeds, every rapier body, the quarantine reports. The crowd is dense enough that
//! robots collide from the start (the tyres' reaction to contacts moves bodies after rapier's
//! solve), some are pushed, free slots are left in the middle, and one goes non-finite. The same
//! holds for the world split in two regions, each its own rapier world (stepped side by side
//! on a pool of two or more threads).

mod common;

use isoswarm_world::{Arena, OdometryParams, PhysicsWorld, RobotId, WorldConfig, WorldError};
use rapier2d::math::Vector;

/// Six chunks of the parallel pass (256 robots each), the last one partial.
const ROBOTS: usize = 1300;

fn world(noise: f64) -> PhysicsWorld {
    let config = WorldConfig {
        arena: Arena::square(common::crowd_half(ROBOTS)),
        odometry: OdometryParams {
            enabled: true,
            encoder_noise_std: noise,
            scale_error_std: 0.02,
        },
        seed: 11,
        ..WorldConfig::default()
    };
    let mut w = PhysicsWorld::new(config).unwrap();
    common::add_crowd(&mut w, ROBOTS, 5);
    // Free slots inside the chunks.
    for i in [3, 600, 1100] {
        w.remove_robot(RobotId(i)).unwrap();
    }
    w
}

/// Every bit the world shows after a step.
fn record(w: &PhysicsWorld, out: &mut Vec<u64>) {
    common::push_kinematics_bits(w, out);
    for i in 0..w.slot_count() {
        if let Some(b) = w.body(RobotId(i as u32)) {
            let p = b.position();
            let v = b.linvel();
            out.extend(
                [
                    p.translation.x,
                    p.translation.y,
                    p.rotation.re,
                    p.rotation.im,
                    v.x,
                    v.y,
                    b.angvel(),
                ]
                .map(|x| u64::from(x.to_bits())),
            );
        }
    }
}

/// Steps a fresh world 90 times and returns its record and the quarantine reports.
fn run(noise: f64, parallel_min_slots: usize, split: bool) -> (Vec<u64>, Vec<Vec<RobotId>>) {
    let mut w = world(noise);
    w.set_parallel_min_slots(parallel_min_slots);
    // Split in two regions at the first step, or kept whole.
    w.set_split_min_robots(if split { 1000 } else { usize::MAX });
    let mut out = Vec::new();
    let mut reports = Vec::new();
    for k in 0..90 {
        if k % 10 == 0 {
            for i in [7u32, 515, 1299] {
                w.apply_force(RobotId(i), 40.0, -25.0).unwrap();
            }
        }
        if k == 40 {
            // A solver blow-up behind the world's back, in the third chunk.
            w.body_mut(RobotId(700))
                .unwrap()
                .set_linvel(Vector::new(f32::NAN, 0.0), true);
        }
        match w.step() {
            Ok(()) => {}
            Err(WorldError::Quarantined { robots }) => reports.push(robots),
            Err(e) => panic!("{e}"),
        }
        record(&w, &mut out);
        assert_eq!(w.cut().is_some(), split);
        out.push(w.ghost_count() as u64);
    }
    (out, reports)
}

#[test]
fn the_parallel_step_equals_the_serial_one_bit_for_bit() {
    for (noise, split) in [(0.0, false), (0.004, false), (0.0, true), (0.004, true)] {
        let serial = run(noise, usize::MAX, split);
        assert!(
            serial.1.iter().flatten().any(|&id| id == RobotId(700)),
            "the corrupted robot was quarantined: {:?}",
            serial.1
        );
        for threads in [1, 2, 3] {
            let parallel = common::on_threads(threads, || run(noise, 0, split));
            assert_eq!(
                parallel.1, serial.1,
                "quarantine reports, noise {noise}, split {split}, {threads} threads"
            );
            let first = parallel.0.iter().zip(&serial.0).position(|(a, b)| a != b);
            assert!(
                parallel.0.len() == serial.0.len() && first.is_none(),
                "noise {noise}, split {split}, {threads} threads: first difference at word {first:?} of {}",
                serial.0.len()
            );
        }
    }
}
