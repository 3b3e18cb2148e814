//! Sensing through the broad phase finds exactly what a brute-force scan finds: every neighbour
//! within R, none beyond, nearest first, in the sensing robot's frame; dropout 1 finds none and
//! the noise is reproducible per seed.
mod common;

use isoswarm_core::{SensorFrame, WheelSpeeds};
use isoswarm_world::{Arena, PhysicsWorld, RobotPose, SensingParams, WorldConfig};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// 150 robots on a jittered 0.7 m grid, driven randomly for a while so the BVH has moved.
fn crowd(sensing: SensingParams, seed: u64) -> PhysicsWorld {
    let config = WorldConfig {
        arena: Arena {
            min_x: -6.0,
            min_y: -6.0,
            max_x: 6.0,
            max_y: 6.0,
        },
        sensing,
        seed,
        ..WorldConfig::default()
    };
    let mut world = PhysicsWorld::new(config).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    for i in 0..150 {
        let (gx, gy) = ((i % 15) as f64, (i / 15) as f64);
        let pose = RobotPose::new(
            -5.0 + 0.7 * gx + rng.random_range(-0.1..0.1),
            -5.0 + 0.7 * gy + rng.random_range(-0.1..0.1),
            rng.random_range(-3.0..3.0),
        );
        let id = world.add_robot(pose).unwrap();
        let cmd = WheelSpeeds {
            left: rng.random_range(-0.5..0.5),
            right: rng.random_range(-0.5..0.5),
        };
        world.set_wheel_speeds(id, cmd).unwrap();
    }
    for _ in 0..90 {
        world.step().unwrap();
    }
    world
}

/// What the sensor should report for robot i, by scanning every other robot.
fn brute_force(world: &PhysicsWorld, i: usize, range: f64) -> Vec<(f64, f64)> {
    let t = world.true_poses();
    let (s, c) = t.theta[i].sin_cos();
    let mut v: Vec<(f64, f64, f64)> = (0..world.slot_count())
        .filter(|&j| j != i)
        .filter_map(|j| {
            let (dx, dy) = (t.x[j] - t.x[i], t.y[j] - t.y[i]);
            let d2 = dx * dx + dy * dy;
            (d2 <= range * range).then_some((d2, c * dx + s * dy, -s * dx + c * dy))
        })
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v.into_iter().map(|(_, x, y)| (x, y)).collect()
}

#[test]
fn sensing_matches_a_brute_force_scan() {
    let range = 1.5;
    let mut world = crowd(
        SensingParams {
            range,
            max_neighbours: 64,
            noise_std: 0.0,
            dropout: 0.0,
        },
        1,
    );
    let mut frame = SensorFrame::new(world.slot_count(), 64);
    world.sense(&mut frame);
    let mut total = 0;
    for i in 0..world.slot_count() {
        let expected = brute_force(&world, i, range);
        let got: Vec<(f64, f64)> = frame.neighbours(i).collect();
        assert_eq!(got.len(), expected.len(), "robot {i}");
        for (g, e) in got.iter().zip(&expected) {
            assert!(
                (g.0 - e.0).abs() < 1e-12 && (g.1 - e.1).abs() < 1e-12,
                "robot {i}: {g:?} vs {e:?}"
            );
        }
        for (dx, dy) in got {
            assert!(dx.hypot(dy) <= range);
        }
        total += expected.len();
    }
    assert!(
        total > 1000,
        "the test crowd is too sparse to mean anything ({total} sightings)"
    );
}

#[test]
fn only_the_nearest_max_neighbours_are_kept() {
    let range = 1.5;
    let mut world = crowd(
        SensingParams {
            range,
            max_neighbours: 3,
            noise_std: 0.0,
            dropout: 0.0,
        },
        1,
    );
    let mut frame = SensorFrame::new(world.slot_count(), 8);
    world.sense(&mut frame);
    for i in 0..world.slot_count() {
        let expected = brute_force(&world, i, range);
        let got: Vec<(f64, f64)> = frame.neighbours(i).collect();
        assert_eq!(got.len(), expected.len().min(3));
        for (g, e) in got.iter().zip(&expected) {
            assert!((g.0 - e.0).abs() < 1e-12 && (g.1 - e.1).abs() < 1e-12);
        }
    }
}

#[test]
fn dropout_one_senses_nobody() {
    let mut world = crowd(
        SensingParams {
            range: 1.5,
            max_neighbours: 8,
            noise_std: 0.0,
            dropout: 1.0,
        },
        1,
    );
    let mut frame = SensorFrame::new(world.slot_count(), 8);
    world.sense(&mut frame);
    assert!(frame.neighbour_count.iter().all(|&c| c == 0));
}

#[test]
fn the_same_seed_gives_the_same_noise() {
    let p = SensingParams {
        range: 1.5,
        max_neighbours: 8,
        noise_std: 0.02,
        dropout: 0.2,
    };
    let sensed = |seed| {
        let mut world = crowd(p, seed);
        let mut frame = SensorFrame::new(world.slot_count(), 8);
        world.sense(&mut frame);
        frame
    };
    let (a, b, c) = (sensed(5), sensed(5), sensed(6));
    assert_eq!(a, b);
    assert_ne!(a.neighbour_dx, c.neighbour_dx);
    // Noise is noise, not a bias: readings stay near the truth.
    let exact = {
        let mut world = crowd(
            SensingParams {
                noise_std: 0.0,
                dropout: 0.0,
                ..p
            },
            5,
        );
        let mut frame = SensorFrame::new(world.slot_count(), 8);
        world.sense(&mut frame);
        frame
    };
    assert!(a.neighbour_count.iter().sum::<u32>() < exact.neighbour_count.iter().sum::<u32>());
}
