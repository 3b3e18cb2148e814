//! §III-B: with repulsion on and nR ≤ Π, ρ ≫ ε ≫ R, "the invariant set … is f(q_i) = 0":
//! every robot ends within δ of the curve, spread along it.
mod support;

use isoswarm_core::ControllerParams;
use isoswarm_core::grid::UniformGrid;
use isoswarm_core::metrics::{distance_estimate, spacing_cv};
use isoswarm_core::pointmass::{InitialDistribution, PointMassParams};
use isoswarm_core::sim::Plant;
use support::*;

#[test]
fn robots_spread_evenly_along_a_long_curve() {
    // ρ = 10 m circle: Π = 62.8 m; 60 robots × R = 0.8 m = 48 m ≤ Π.
    let f = circle(10.0);
    let params = ControllerParams::default();
    let n = 60;
    let initial = InitialDistribution::Disc {
        x: 0.0,
        y: 0.0,
        radius: 8.0,
    };
    let mut run = point_mass_run(
        n,
        params,
        PointMassParams::default(),
        initial,
        vec![(0.0, f)],
        4,
        10.0,
        10,
    );
    for _ in 0..1200 {
        run.step().unwrap();
    }
    let (fs, gn) = run.truth_field();
    let worst = fs
        .iter()
        .zip(gn)
        .map(|(f, g)| distance_estimate(*f, *g))
        .fold(0.0, f64::max);
    assert!(worst <= 0.2, "a robot is {worst} m from the curve");
    let t = run.plant.truth();
    let mut g = UniformGrid::new(1.0);
    let cv = spacing_cv(&mut g, t.x, t.y, t.active, 5.0).unwrap();
    assert!(cv < 0.3, "spacing CV {cv}");
    // Spread: nobody closer than the repulsion leaves room for (well below R, above contact).
    let mut min_d = f64::INFINITY;
    for i in 0..n {
        for j in 0..i {
            min_d = min_d.min((t.x[i] - t.x[j]).hypot(t.y[i] - t.y[j]));
        }
    }
    assert!(min_d > 0.5, "two robots only {min_d} m apart");
}
