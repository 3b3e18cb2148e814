//! The thin-plate-spline fit itself: interpolation, affine reproduction, gradients, similarity
//! transforms, and every refusal with its message.

use isoswarm_core::FitError;
use isoswarm_core::implicit::{Constraint, ImplicitFunction, Similarity};

mod common;

fn scattered(n: usize, seed: u64, value: impl Fn(f64, f64) -> f64) -> Vec<Constraint> {
    let mut rng = common::Rng(seed);
    (0..n)
        .map(|_| {
            let (x, y) = (rng.range(-5.0, 5.0), rng.range(-3.0, 4.0));
            Constraint::new(x, y, value(x, y))
        })
        .collect()
}

#[test]
fn every_constraint_value_is_reproduced_to_1e9_of_the_value_scale() {
    let c = scattered(60, 1, |x, y| (0.7 * x).sin() + 0.3 * y * y - 1.0);
    let (f, report) = ImplicitFunction::fit(&c).unwrap();
    let scale = c.iter().fold(0.0_f64, |s, c| s.max(c.value.abs()));
    for (i, c) in c.iter().enumerate() {
        assert!(
            (f.value(c.x, c.y) - c.value).abs() <= 1e-9 * scale,
            "constraint {i}"
        );
    }
    assert!(report.max_relative_residual <= 1e-9);
    assert_eq!(report.constraints, 60);
}

#[test]
fn affine_data_is_reproduced_exactly_everywhere() {
    let aff = |x: f64, y: f64| 0.4 - 1.5 * x + 0.25 * y;
    let (f, _) = ImplicitFunction::fit(&scattered(25, 2, aff)).unwrap();
    let wmax = f.weights().iter().fold(0.0_f64, |s, w| s.max(w.abs()));
    assert!(wmax < 1e-9, "weights {wmax}");
    let mut rng = common::Rng(3);
    for _ in 0..200 {
        let (x, y) = (rng.range(-20.0, 20.0), rng.range(-20.0, 20.0));
        assert!((f.value(x, y) - aff(x, y)).abs() < 1e-8 * (1.0 + aff(x, y).abs()));
        let (_, gx, gy) = f.value_gradient(x, y);
        assert!((gx + 1.5).abs() < 1e-9 && (gy - 0.25).abs() < 1e-9);
    }
}

#[test]
fn gradient_matches_central_differences() {
    let (f, _) = ImplicitFunction::fit(&scattered(40, 4, |x, y| x * y * 0.1 - 0.5)).unwrap();
    let mut rng = common::Rng(5);
    for _ in 0..300 {
        let (x, y) = (rng.range(-8.0, 8.0), rng.range(-8.0, 8.0));
        let (_, gx, gy) = f.value_gradient(x, y);
        let h = 1e-5;
        let nx = (f.value(x + h, y) - f.value(x - h, y)) / (2.0 * h);
        let ny = (f.value(x, y + h) - f.value(x, y - h)) / (2.0 * h);
        let scale = gx.hypot(gy).max(1.0);
        assert!((gx - nx).abs() <= 1e-6 * scale && (gy - ny).abs() <= 1e-6 * scale);
    }
}

#[test]
fn similarity_transforms_commute_with_evaluation() {
    let (f, _) =
        ImplicitFunction::fit(&scattered(30, 6, |x, y| (x * x + y * y).sqrt() - 3.0)).unwrap();
    let transforms = [
        Similarity {
            tx: 3.0,
            ty: -1.5,
            rotation: 0.0,
            scale: 1.0,
        },
        Similarity {
            tx: 0.0,
            ty: 0.0,
            rotation: 0.9,
            scale: 1.0,
        },
        Similarity {
            tx: 0.0,
            ty: 0.0,
            rotation: 0.0,
            scale: 2.5,
        },
        Similarity {
            tx: -4.0,
            ty: 2.0,
            rotation: -2.2,
            scale: 0.6,
        },
    ];
    let mut rng = common::Rng(7);
    for t in transforms {
        let g = f.transformed(&t);
        for _ in 0..100 {
            let (x, y) = (rng.range(-6.0, 6.0), rng.range(-6.0, 6.0));
            let (qx, qy) = t.apply(x, y);
            let want = t.scale * f.value(x, y);
            assert!(
                (g.value(qx, qy) - want).abs() <= 1e-9 * want.abs().max(1.0),
                "{t:?}"
            );
        }
    }
}

fn tri() -> Vec<Constraint> {
    vec![
        Constraint::new(0.0, 0.0, 0.0),
        Constraint::new(1.0, 0.0, 0.0),
        Constraint::new(0.0, 1.0, -1.0),
    ]
}

#[test]
fn fewer_than_three_points_is_refused() {
    let e = ImplicitFunction::fit(&tri()[..2]).unwrap_err();
    assert_eq!(e, FitError::TooFewPoints { count: 2 });
    assert_eq!(e.to_string(), "need at least 3 constraint points, got 2");
}

#[test]
fn collinear_points_are_refused() {
    let c: Vec<Constraint> = (0..5)
        .map(|i| Constraint::new(i as f64, 2.0 * i as f64, i as f64))
        .collect();
    let e = ImplicitFunction::fit(&c).unwrap_err();
    assert_eq!(e, FitError::Collinear { count: 5 });
    assert!(e.to_string().contains("collinear"));
}

#[test]
fn nan_is_refused_naming_its_index() {
    let mut c = tri();
    c.push(Constraint::new(2.0, f64::NAN, 0.0));
    let e = ImplicitFunction::fit(&c).unwrap_err();
    assert_eq!(e, FitError::NonFinite { index: 3 });
    assert_eq!(
        e.to_string(),
        "constraint 3 has a non-finite coordinate or value"
    );
}

#[test]
fn duplicate_points_are_refused_naming_both_indices() {
    let mut c = tri();
    c.push(Constraint::new(2.0, 2.0, 1.0));
    c.push(Constraint::new(1.0, 0.0, 0.5));
    let e = ImplicitFunction::fit(&c).unwrap_err();
    assert!(
        matches!(
            e,
            FitError::Duplicate {
                first: 1,
                second: 4,
                ..
            }
        ),
        "{e:?}"
    );
    assert!(
        e.to_string()
            .starts_with("constraints 1 and 4 are at the same point")
    );
}

#[test]
fn all_zero_values_are_refused() {
    let mut c = tri();
    c[2].value = 0.0;
    let e = ImplicitFunction::fit(&c).unwrap_err();
    assert_eq!(e, FitError::NoOffCurveConstraint { count: 3 });
    assert!(
        e.to_string()
            .contains("add at least one inside (negative) or outside (positive)")
    );
}
