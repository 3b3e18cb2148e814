//! The fit's reported condition number (from the symmetric eigensolver) equals the 2-norm
//! condition of its system computed independently here, from the constraints, with an SVD.

use isoswarm_core::implicit::{Constraint, ImplicitFunction};
use nalgebra::DMatrix;

mod common;

/// σ_max / σ_min of the (m+3)×(m+3) thin-plate system in coordinates normalised to the
/// constraints' bounding box (centre at the origin, half the larger side as unit).
fn svd_condition(constraints: &[Constraint]) -> f64 {
    let (mut minx, mut maxx, mut miny, mut maxy) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for c in constraints {
        (minx, maxx) = (minx.min(c.x), maxx.max(c.x));
        (miny, maxy) = (miny.min(c.y), maxy.max(c.y));
    }
    let (ox, oy) = (0.5 * (minx + maxx), 0.5 * (miny + maxy));
    let l = 0.5 * (maxx - minx).max(maxy - miny);
    let p: Vec<(f64, f64)> = constraints
        .iter()
        .map(|c| ((c.x - ox) / l, (c.y - oy) / l))
        .collect();
    let m = p.len();
    let a = DMatrix::from_fn(m + 3, m + 3, |i, j| match (i < m, j < m) {
        (true, true) if i == j => 0.0,
        (true, true) => {
            let r2 = (p[i].0 - p[j].0).powi(2) + (p[i].1 - p[j].1).powi(2);
            0.5 * r2 * r2.ln()
        }
        (true, false) => [1.0, p[i].0, p[i].1][j - m],
        (false, true) => [1.0, p[j].0, p[j].1][i - m],
        (false, false) => 0.0,
    });
    let sv = a.singular_values();
    sv.max() / sv.min()
}

#[test]
fn every_shipped_shape_reports_the_svd_condition() {
    for shape in common::shipped() {
        let want = svd_condition(&shape.constraints);
        let got = shape.report.condition;
        assert!(
            (got - want).abs() <= 1e-6 * want,
            "{}: reported condition {got:.6e}, SVD {want:.6e}",
            shape.name
        );
    }
}

#[test]
fn a_small_fit_reports_the_svd_condition() {
    // A square with its centre: five constraints, the smallest kind of shape a user writes.
    let c = [
        Constraint::new(-1.0, -1.0, 0.0),
        Constraint::new(1.0, -1.0, 0.0),
        Constraint::new(1.0, 1.0, 0.0),
        Constraint::new(-1.0, 1.0, 0.0),
        Constraint::new(0.0, 0.0, -1.0),
    ];
    let (_, report) = ImplicitFunction::fit(&c).unwrap();
    let want = svd_condition(&c);
    assert!(
        (report.condition - want).abs() <= 1e-9 * want,
        "reported {}, SVD {want}",
        report.condition
    );
}
