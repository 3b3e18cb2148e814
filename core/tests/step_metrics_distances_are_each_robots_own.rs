//! The per-step distance to the curve, computed in parallel chunks for large swarms, is for
//! every robot exactly what the rule gives from that robot alone: the exact distance to the
//! zero contour within `NEAR_FACTOR`·δ by the first-order estimate, the estimate beyond.

use isoswarm_core::metrics::distance_estimate;
use isoswarm_core::scenario::Scenario;
use isoswarm_core::sim::{NEAR_FACTOR, Plant, point_mass_runner};

#[test]
fn every_robots_distance_follows_the_rule_bit_for_bit() {
    let mut s = Scenario::builtin("grasp_point_mass").unwrap();
    // Several parallel chunks, some robots on the curve by the end, some still far.
    s.set_robot_count(1500);
    let (mut runner, _) = point_mass_runner(&s).unwrap();
    let far = NEAR_FACTOR * runner.settings.delta;
    let (mut near, mut beyond) = (0, 0);
    for _ in 0..40 {
        runner.step().unwrap();
    }
    let truth = runner.plant.truth();
    let (f, gn) = runner.truth_field();
    let contour = runner.contour().expect("the scenario sets metric bounds");
    assert!(!contour.is_empty());
    for i in 0..truth.x.len() {
        let est = distance_estimate(f[i], gn[i]);
        let want = if est <= far {
            near += 1;
            contour.distance(truth.x[i], truth.y[i]).0
        } else {
            beyond += 1;
            est
        };
        assert_eq!(
            runner.distances()[i].to_bits(),
            want.to_bits(),
            "robot {i}: {} against {want}",
            runner.distances()[i]
        );
    }
    assert!(near > 0 && beyond > 0, "{near} near, {beyond} beyond");
}
