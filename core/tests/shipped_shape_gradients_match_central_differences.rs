//! The analytic gradient of every shipped shape's function matches central differences.

mod common;

#[test]
fn analytic_gradient_matches_central_differences_at_random_points() {
    let mut rng = common::Rng(7);
    for shape in common::shipped() {
        let a = common::arena(&shape.name);
        for _ in 0..200 {
            let x = rng.range(a.min_x, a.max_x);
            let y = rng.range(a.min_y, a.max_y);
            let (_, gx, gy) = shape.function.value_gradient(x, y);
            let h = 1e-5;
            let f = |x: f64, y: f64| shape.function.value(x, y);
            let nx = (f(x + h, y) - f(x - h, y)) / (2.0 * h);
            let ny = (f(x, y + h) - f(x, y - h)) / (2.0 * h);
            let scale = gx.hypot(gy).max(1.0);
            assert!(
                (gx - nx).abs() <= 1e-6 * scale && (gy - ny).abs() <= 1e-6 * scale,
                "{} at ({x:.3}, {y:.3}): ({gx}, {gy}) vs ({nx}, {ny})",
                shape.name
            );
        }
    }
}
