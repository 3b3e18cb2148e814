//! The circle and ellipse generators trace their analytic curves, and shapes built from code
//! with `from_polygons` work like shipped ones.

use isoswarm_core::contour::{Bounds, ZeroContour};
use isoswarm_core::shapes::{Sampling, Shape};

#[test]
fn a_circle_traces_its_radius() {
    let (cx, cy, r) = (1.0, -2.0, 3.0);
    let s = Shape::circle(cx, cy, r, 24).unwrap();
    let c = ZeroContour::extract(
        &s.function,
        Bounds {
            min_x: -4.0,
            min_y: -7.0,
            max_x: 6.0,
            max_y: 3.0,
        },
        0.03,
    );
    assert_eq!(c.pieces.len(), 1);
    for (x, y, _) in c.sample_along(0.05) {
        assert!(((x - cx).hypot(y - cy) - r).abs() < 2e-3);
    }
    assert!(s.function.value(cx, cy) < 0.0 && s.contains(cx, cy));
    assert!(
        ((s.outline_length() - std::f64::consts::TAU * r) / (std::f64::consts::TAU * r)).abs()
            < 1e-3
    );
}

#[test]
fn an_ellipse_traces_its_curve() {
    let (a, b, rot) = (2.0, 1.2, 0.4);
    let s = Shape::ellipse(0.5, 0.5, a, b, rot, 24).unwrap();
    let c = ZeroContour::extract(&s.function, Bounds::square(4.0), 0.03);
    assert_eq!(c.pieces.len(), 1);
    let (sin, cos) = rot.sin_cos();
    for (x, y, _) in c.sample_along(0.05) {
        let (dx, dy) = (x - 0.5, y - 0.5);
        let (u, v) = (cos * dx + sin * dy, -sin * dx + cos * dy);
        // Implicit ellipse residual to first order: distance ≈ (ρ − 1) · local radius.
        let rho = ((u / a).powi(2) + (v / b).powi(2)).sqrt();
        assert!((rho - 1.0).abs() < 0.01, "({x}, {y}): {rho}");
    }
    // Every outline point is near the contour.
    for p in &s.outlines[0] {
        assert!(c.distance(p[0], p[1]).0 < 0.02);
    }
}

#[test]
fn polygon_shapes_from_code_are_sampled_as_asked() {
    let square = vec![[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]];
    let hole = vec![[-0.8, -0.8], [0.8, -0.8], [0.8, 0.8], [-0.8, 0.8]];
    let sampling = Sampling {
        inside: 4,
        outside: 4,
        normal_offset: 0.3,
        ..Sampling::on_curve(32)
    };
    let s = Shape::from_polygons("frame", &[square, hole], &sampling).unwrap();
    assert_eq!(s.constraints.len(), 40);
    assert_eq!(s.constraints.iter().filter(|c| c.value < 0.0).count(), 4);
    assert!(s.contains(1.5, 0.0) && !s.contains(0.0, 0.0) && !s.contains(3.0, 0.0));
    assert!((s.outline_length() - 22.4).abs() < 1e-6);
    assert!(s.function.value(1.5, 0.0) < 0.0);
    let b = s.bounds();
    assert_eq!((b.min_x, b.max_y), (-2.0, 2.0));
}

#[test]
fn bad_generator_arguments_are_errors() {
    assert!(Shape::circle(0.0, 0.0, -1.0, 12).is_err());
    assert!(Shape::circle(0.0, 0.0, 1.0, 2).is_err());
    assert!(Shape::ellipse(0.0, f64::NAN, 1.0, 1.0, 0.0, 12).is_err());
    assert!(Shape::from_polygons("empty", &[], &Sampling::on_curve(8)).is_err());
}
