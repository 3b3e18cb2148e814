//! A shape's signed distance on an L-shaped (non-convex) polygon, at points whose distance is
//! known in closed form: negative inside, zero on the outline, the nearest edge or corner
//! outside, the closing edge (last vertex back to the first) included.

use isoswarm_core::shapes::{Sampling, Shape};

fn l_shape() -> Shape {
    let outline = vec![
        [0.0, 0.0],
        [2.0, 0.0],
        [2.0, 1.0],
        [1.0, 1.0],
        [1.0, 2.0],
        [0.0, 2.0],
    ];
    let mut sampling = Sampling::on_curve(24);
    sampling.inside = 4;
    sampling.outside = 4;
    sampling.normal_offset = 0.2;
    Shape::from_polygons("L", &[outline], &sampling).unwrap()
}

#[test]
fn signed_distance_matches_the_closed_form() {
    let shape = l_shape();
    let cases = [
        // Inside, equidistant from the bottom and left edges.
        ((0.5, 0.5), -0.5),
        // Inside the lower arm, nearest the bottom edge.
        ((1.5, 0.2), -0.2),
        // In the notch: 0.5 from both edges meeting at the inner corner (1, 1).
        ((1.5, 1.5), 0.5),
        // Beyond the outer corner (0, 0): the corner itself is nearest.
        ((-1.0, -1.0), std::f64::consts::SQRT_2),
        // Beyond the outer corner (2, 1).
        ((2.3, 1.4), 0.5),
        // Left of the closing edge, from (0, 2) back to (0, 0).
        ((-0.3, 1.0), 0.3),
        // On an edge.
        ((1.0, 1.5), 0.0),
    ];
    for ((x, y), want) in cases {
        let got = shape.signed_distance(x, y);
        assert!(
            (got - want).abs() < 1e-12,
            "signed distance at ({x}, {y}): {got}, wanted {want}"
        );
    }
}
