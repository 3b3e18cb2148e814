//! The fit report measures what the controller will feel along the outline and warns where a
//! fit will not hold robots; a zero contour with a piece the outline does not have is an error.
use isoswarm_core::implicit::{Constraint, ImplicitFunction};
use isoswarm_core::shapes::{MIN_WELL_DEPTH, Sampling, Shape};

fn square(h: f64) -> Vec<[f64; 2]> {
    vec![[-h, -h], [h, -h], [h, h], [-h, h]]
}

#[test]
fn on_curve_points_alone_get_inside_and_outside_ones_placed() {
    let s = Shape::from_polygons("sq", &[square(4.0)], &Sampling::on_curve(60)).unwrap();
    assert!(s.constraints.iter().any(|c| c.value < 0.0));
    assert!(s.constraints.iter().any(|c| c.value > 0.0));
    assert!(s.check.warnings.is_empty(), "{:?}", s.check.warnings);
    assert!(s.check.well_depth > 0.5, "{:?}", s.check);
}

#[test]
fn more_offsets_than_on_curve_points_are_placed_not_refused() {
    let sampling = Sampling {
        inside: 80,
        outside: 80,
        ..Sampling::on_curve(80)
    };
    let s = Shape::from_polygons("sq", &[square(4.0)], &sampling).unwrap();
    assert_eq!(s.constraints.len(), 240);
}

#[test]
fn a_fit_the_papers_way_is_too_flat_and_says_so() {
    // On-curve points and far points at ±1: interpolated exactly, yet nearly flat at the curve.
    let mut c: Vec<Constraint> = (0..40)
        .map(|i| {
            let t = i as f64 / 40.0 * std::f64::consts::TAU;
            Constraint::new(5.0 * t.cos(), 5.0 * t.sin(), 0.0)
        })
        .collect();
    c.push(Constraint::new(0.0, 0.0, -1.0));
    for i in 0..4 {
        let t = i as f64 / 4.0 * std::f64::consts::TAU;
        c.push(Constraint::new(20.0 * t.cos(), 20.0 * t.sin(), 1.0));
    }
    let (f, report) = ImplicitFunction::fit(&c).unwrap();
    assert!(report.max_relative_residual < 1e-9);
    let outline: Vec<[f64; 2]> = (0..3000)
        .map(|i| {
            let t = i as f64 / 3000.0 * std::f64::consts::TAU;
            [5.0 * t.cos(), 5.0 * t.sin()]
        })
        .collect();
    let check = isoswarm_core::shapes::check_fit(&f, &[outline]);
    assert!(check.well_depth < MIN_WELL_DEPTH, "{check:?}");
    let w = check.warnings.join(" ");
    assert!(
        w.contains("too weak") && w.contains("sampling.inside"),
        "{w}"
    );
}

#[test]
fn a_cusp_fits_with_shorter_offsets_where_the_full_ones_do_not() {
    let s = Shape::load(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../models/shapes/heart.toml"
    ))
    .unwrap();
    assert!(
        s.check.stray_pieces == 0 && s.check.pieces == 1,
        "{:?}",
        s.check
    );
}

#[test]
fn a_stray_arc_is_an_error_not_a_clean_fit() {
    // A pin valued inside, 2.5 m outside the outline, grows a zero contour round itself.
    let text = "name = \"stray\"\n[sampling]\non_curve = 40\ninside = 10\noutside = 10\n\
                [[outline]]\nellipse = { centre = [0.0, 0.0], semi_axes = [3.0, 3.0] }\n\
                [[constraint]]\nx = 5.5\ny = 0.0\nvalue = -1.0\n";
    let e = Shape::from_toml_str(text, "stray.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("stray.toml") && e.contains("the outline does not have"),
        "{e}"
    );
}
