//! The zero contour the robots converge to follows every shipped shape's authored outline:
//! within 5 cm for the letters, measured as the distance from densely sampled outline points
//! to the extracted contour (not the first-order estimate |f|/|∇f|).

mod common;

#[test]
fn every_point_of_every_outline_is_near_the_zero_contour() {
    let mut failures = Vec::new();
    for shape in common::shipped() {
        let c = common::contour(&shape);
        let tol = common::tolerance(&shape.name);
        let (mut worst, mut at) = (0.0_f64, [0.0, 0.0]);
        for p in common::dense_outline(&shape) {
            let (d, _) = c.distance(p[0], p[1]);
            if d > worst {
                worst = d;
                at = p;
            }
        }
        println!(
            "{}: worst outline-to-contour distance {:.1} mm",
            shape.name,
            worst * 1e3
        );
        if worst > tol {
            failures.push(format!(
                "{}: {:.1} mm at ({:.2}, {:.2}) exceeds {:.0} mm",
                shape.name,
                worst * 1e3,
                at[0],
                at[1],
                tol * 1e3
            ));
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}

#[test]
fn the_letter_tolerance_is_five_centimetres() {
    for name in common::LETTERS {
        assert_eq!(common::tolerance(name), 0.05);
    }
}
