//! Balancing across contour pieces: robots that all start by the small one of two circles
//! spread over both in proportion to their lengths, where without it the small one keeps them
//! all; a balancing run continues bit for bit from a snapshot.
mod support;

use isoswarm_core::Component;
use isoswarm_core::ControllerParams;
use isoswarm_core::params::{BalanceParams, RepulsionParams};
use isoswarm_core::pointmass::{Bounds, InitialDistribution, PointMassParams, PointMassWorld};
use isoswarm_core::sim::{Plant, Runner};
use support::*;

const ROBOTS: usize = 18;

/// A circle of radius 1 at (−3, 0) and one of radius 2 at (4, 0): 6.3 m and 12.6 m of
/// contour, 6 and 12 robots at the even spacing of 1.05 m.
fn two_circles() -> isoswarm_core::ImplicitFunction {
    ellipses(&[(-3.0, 0.0, 1.0, 1.0), (4.0, 0.0, 2.0, 2.0)], 24, 0.4)
}

fn run(balance: bool, seed: u64) -> Runner<PointMassWorld> {
    let params = ControllerParams {
        // The even spacing must be within sensing range for a robot to see it is crowded.
        repulsion: RepulsionParams {
            range: 1.5,
            ..ControllerParams::default().repulsion
        },
        balance: BalanceParams {
            enabled: balance,
            ..Default::default()
        },
        seed,
        ..Default::default()
    };
    let plant = PointMassParams {
        radius: 0.15,
        ..Default::default()
    };
    // Every robot starts by the small circle, in its catchment.
    let start = InitialDistribution::Uniform {
        region: Bounds {
            min_x: -4.2,
            min_y: -1.2,
            max_x: -1.8,
            max_y: 1.2,
        },
        min_separation: 0.3,
    };
    point_mass_run(
        ROBOTS,
        params,
        plant,
        start,
        vec![(0.0, two_circles())],
        seed,
        10.0,
        10,
    )
}

/// Robots on the small and on the large circle, every robot within 0.2 m of one.
fn on_each(r: &Runner<PointMassWorld>) -> (usize, usize) {
    let f = two_circles();
    let t = r.plant.truth();
    let (mut small, mut large) = (0, 0);
    for i in 0..ROBOTS {
        assert!(
            f.value(t.x[i], t.y[i]).abs() < 0.2,
            "robot {i} at ({:.2}, {:.2}) is on neither circle",
            t.x[i],
            t.y[i]
        );
        if t.x[i] < 0.5 { small += 1 } else { large += 1 }
    }
    (small, large)
}

#[test]
fn robots_move_to_the_longer_piece_until_density_follows_length() {
    for seed in 1..=6 {
        let mut off = run(false, seed);
        let mut on = run(true, seed);
        for _ in 0..2000 {
            off.step().unwrap();
            on.step().unwrap();
        }
        assert_eq!(
            on_each(&off),
            (ROBOTS, 0),
            "seed {seed}: without balancing every robot stays where it started"
        );
        let (small, large) = on_each(&on);
        assert!(
            (5..=7).contains(&small) && (11..=13).contains(&large),
            "seed {seed}: {small} on the small circle and {large} on the large, want 6 and 12"
        );
    }
}

#[test]
fn a_balancing_run_continues_bit_for_bit_from_a_snapshot() {
    let mut a = run(true, 4);
    // Midway: some robots are on their way to the other circle.
    for _ in 0..250 {
        a.step().unwrap();
    }
    let snap = a.controller.snapshot();
    let mut b = run(true, 4);
    for _ in 0..250 {
        b.step().unwrap();
    }
    // Scramble b's controller state, then restore a's into it.
    for _ in 0..37 {
        b.controller.step(0.1).unwrap();
    }
    b.controller.restore(&snap).unwrap();
    assert_eq!(b.controller.snapshot(), snap);
    for _ in 0..200 {
        a.controller.step(0.1).unwrap();
        b.controller.step(0.1).unwrap();
        assert_eq!(a.controller.outputs, b.controller.outputs);
    }
}
