//! Over each shape's arena ([-12, 12]² for the letters, [-15, 15] × [-10, 10] for LUIZ,
//! [-6, 6]² for the ER1 shapes) every piece of the zero contour lies near an authored outline:
//! the thin-plate spline's far field grows no extra curve for robots to get caught on.

mod common;

#[test]
fn every_contour_piece_lies_near_an_authored_outline() {
    for shape in common::shipped() {
        let c = common::contour(&shape);
        let tol = common::tolerance(&shape.name) + 0.05;
        for (x, y, piece) in c.sample_along(0.05) {
            let d = shape.signed_distance(x, y).abs();
            assert!(
                d <= tol,
                "{}: contour piece {piece} passes ({x:.2}, {y:.2}), {d:.3} m from any outline",
                shape.name
            );
        }
        // Each outline has its own closed piece and there are no others.
        assert_eq!(c.pieces.len(), shape.outlines.len(), "{}", shape.name);
        assert!(c.pieces.iter().all(|p| p.closed), "{}", shape.name);
    }
}
