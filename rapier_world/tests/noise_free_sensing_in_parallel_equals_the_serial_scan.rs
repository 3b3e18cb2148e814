//! Without noise or dropout, sensing spreads its robots over rayon's pool in chunks of 256
//! slots. The frame it fills is the serial scan's, bit for bit, on any number of threads: with
//! free slots and a quarantined robot among the chunks, fewer neighbours kept than the frame
//! holds, and a frame whose arrays a caller resized by hand. With noise it stays one stream
//! of draws, robot by robot, whatever the pool.

mod common;

use isoswarm_core::SensorFrame;
use isoswarm_world::{Arena, PhysicsWorld, RobotId, SensingParams, WorldConfig, WorldError};
use rapier2d::math::Vector;

/// Five chunks of 256 robots, the last one partial.
const ROBOTS: usize = 1200;

fn world(sensing: SensingParams) -> PhysicsWorld {
    let config = WorldConfig {
        arena: Arena::square(common::crowd_half(ROBOTS)),
        sensing,
        seed: 3,
        ..WorldConfig::default()
    };
    let mut w = PhysicsWorld::new(config).unwrap();
    common::add_crowd(&mut w, ROBOTS, 9);
    for i in [0, 255, 256, 700] {
        w.remove_robot(RobotId(i)).unwrap();
    }
    // One robot blows up and is quarantined: a slot that holds a body but is not sensed.
    w.body_mut(RobotId(900))
        .unwrap()
        .set_linvel(Vector::new(f32::NAN, 0.0), true);
    for _ in 0..30 {
        match w.step() {
            Ok(()) | Err(WorldError::Quarantined { .. }) => {}
            Err(e) => panic!("{e}"),
        }
    }
    assert_eq!(w.quarantined(), &[RobotId(900)]);
    w
}

fn params(noise_std: f64, dropout: f64) -> SensingParams {
    SensingParams {
        range: 1.3,
        max_neighbours: 6,
        noise_std,
        dropout,
    }
}

/// The frames of two senses in a row, from a fresh world each time.
fn sensed(sensing: SensingParams, parallel_min_slots: usize, frame_k: usize) -> Vec<SensorFrame> {
    let mut w = world(sensing);
    w.set_parallel_min_slots(parallel_min_slots);
    let mut frame = SensorFrame::new(w.slot_count(), frame_k);
    let mut out = Vec::new();
    for _ in 0..2 {
        w.sense(&mut frame);
        out.push(frame.clone());
        // A caller shrinking one array by hand: the next sense makes the frame whole again.
        frame.neighbour_dy.truncate(10);
        w.step().unwrap();
    }
    out
}

#[test]
fn noise_free_sensing_in_parallel_equals_the_serial_scan() {
    let p = params(0.0, 0.0);
    // The frame holds more neighbour slots (8) than the sensor reports (6).
    let serial = sensed(p, usize::MAX, 8);
    let seen: u32 = serial[0].neighbour_count.iter().sum();
    assert!(
        seen > 3 * ROBOTS as u32,
        "too sparse to mean anything: {seen} sightings"
    );
    assert!(!serial[0].active[900] && !serial[0].active[700] && serial[0].active[1]);
    for threads in [1, 2, 3] {
        let parallel = common::on_threads(threads, || sensed(p, 0, 8));
        for (k, (a, b)) in parallel.iter().zip(&serial).enumerate() {
            assert!(
                a == b,
                "sense {k} on {threads} threads differs from the serial scan"
            );
        }
    }
}

#[test]
fn noisy_sensing_is_one_stream_whatever_the_pool() {
    let p = params(0.01, 0.1);
    let serial = sensed(p, usize::MAX, 6);
    for threads in [2, 3] {
        let pooled = common::on_threads(threads, || sensed(p, 0, 6));
        assert!(pooled == serial, "noisy sensing on {threads} threads");
    }
    // And the noise is there: the noise-free frame differs.
    assert!(sensed(params(0.0, 0.0), 0, 6)[0] != serial[0]);
}
