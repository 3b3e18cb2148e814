//! The controller gains assume f approximates a signed distance in metres: along the zero
//! contour of every shipped shape |∇f| stays within [0.4, 2.5].

mod common;

#[test]
fn gradient_magnitude_on_the_contour_is_near_one() {
    for shape in common::shipped() {
        let c = common::contour(&shape);
        let (mut lo, mut hi) = (f64::INFINITY, 0.0_f64);
        for (x, y, _) in c.sample_along(0.05) {
            let (_, gx, gy) = shape.function.value_gradient(x, y);
            let g = gx.hypot(gy);
            lo = lo.min(g);
            hi = hi.max(g);
        }
        println!(
            "{}: |grad f| on the contour in [{lo:.2}, {hi:.2}]",
            shape.name
        );
        assert!(lo >= 0.4 && hi <= 2.5, "{}: [{lo:.3}, {hi:.3}]", shape.name);
    }
}
