//! Eq. (8): with repulsion and collisions off (and no saturation), V = kφ + ½Σ|q̇|² is
//! non-increasing along trajectories of eq. (3), for several shapes and seeded random starts.
mod support;

use isoswarm_core::ControllerParams;
use isoswarm_core::params::{Limits, RepulsionParams, TrapParams};
use isoswarm_core::pointmass::PointMassParams;
use support::*;

#[test]
fn lyapunov_function_never_increases_without_repulsion() {
    let shapes = [
        circle(4.0),
        ellipses(&[(0.0, 0.0, 5.0, 2.5)], 20, 0.5),
        ellipses(&[(0.0, 2.5, 1.5, 0.8), (0.0, -2.5, 1.5, 0.8)], 10, 0.4),
    ];
    for (s, f) in shapes.into_iter().enumerate() {
        for seed in [1, 2, 3] {
            let params = ControllerParams {
                repulsion: RepulsionParams {
                    enabled: false,
                    ..Default::default()
                },
                trap: TrapParams {
                    enabled: false,
                    ..Default::default()
                },
                limits: Limits::NONE,
                k: 0.5,
                c: 1.5,
                ..Default::default()
            };
            let plant = PointMassParams {
                collisions: false,
                ..Default::default()
            };
            // Controller and plant at 1 kHz: the law itself, with integration error O(dt²).
            let mut run = point_mass_run(
                20,
                params,
                plant,
                uniform(6.0, 0.0),
                vec![(0.0, f.clone())],
                seed,
                1000.0,
                1,
            );
            let v0 = run.measure().lyapunov;
            let mut prev = v0;
            for step in 0..20_000 {
                let m = run.step().unwrap().metrics;
                assert!(
                    m.lyapunov <= prev + 1e-9 * v0,
                    "shape {s} seed {seed}: V rose from {prev} to {} at step {step}",
                    m.lyapunov
                );
                prev = m.lyapunov;
            }
            assert!(
                prev < 1e-3 * v0,
                "shape {s} seed {seed}: V only fell from {v0} to {prev}"
            );
        }
    }
}
