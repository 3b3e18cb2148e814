//! Every shipped shape's function reproduces its constraints, follows the sign convention at
//! its inside and outside constraints, and reports a fit condition below the limit.

use isoswarm_core::implicit::MAX_CONDITION;

mod common;

#[test]
fn constraint_values_are_reproduced_to_1e9_relative() {
    for shape in common::shipped() {
        let scale = shape
            .constraints
            .iter()
            .fold(0.0_f64, |s, c| s.max(c.value.abs()));
        for (i, c) in shape.constraints.iter().enumerate() {
            let v = shape.function.value(c.x, c.y);
            assert!(
                (v - c.value).abs() <= 1e-9 * scale,
                "{} constraint {i}: f = {v}, wanted {}",
                shape.name,
                c.value
            );
        }
        assert!(shape.report.max_relative_residual <= 1e-9, "{}", shape.name);
    }
}

#[test]
fn inside_constraints_are_inside_and_outside_ones_outside() {
    for shape in common::shipped() {
        let mut inside = 0;
        for (i, c) in shape.constraints.iter().enumerate() {
            if c.value < 0.0 {
                inside += 1;
                assert!(
                    shape.contains(c.x, c.y),
                    "{} constraint {i} negative outside",
                    shape.name
                );
                assert!(shape.function.value(c.x, c.y) < 0.0);
            } else if c.value > 0.0 {
                assert!(
                    !shape.contains(c.x, c.y),
                    "{} constraint {i} positive inside",
                    shape.name
                );
                assert!(shape.function.value(c.x, c.y) > 0.0);
            } else {
                // On-curve constraints lie on the authored outline.
                assert!(
                    shape.signed_distance(c.x, c.y).abs() < 1e-6,
                    "{} {i}",
                    shape.name
                );
            }
        }
        assert!(inside > 0, "{}: no inside constraint", shape.name);
    }
}

#[test]
fn offset_constraints_are_valued_at_their_signed_distance() {
    // So that f approximates a signed distance (m) near the curve.
    for shape in common::shipped() {
        for c in shape.constraints.iter().filter(|c| c.value != 0.0) {
            let sd = shape.signed_distance(c.x, c.y);
            assert!(
                // The dense authored polyline stands for the curve to a few micrometres.
                (c.value - sd).abs() < 1e-4,
                "{}: {} vs {sd}",
                shape.name,
                c.value
            );
        }
    }
}

#[test]
fn fit_condition_is_reported_and_below_the_limit() {
    for shape in common::shipped() {
        println!(
            "{}: {} constraints, condition {:.3e}",
            shape.name, shape.report.constraints, shape.report.condition
        );
        assert_eq!(shape.report.constraints, shape.constraints.len());
        assert!(shape.report.condition.is_finite() && shape.report.condition >= 1.0);
        assert!(shape.report.condition < MAX_CONDITION, "{}", shape.name);
    }
}
