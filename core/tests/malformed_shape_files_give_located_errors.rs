//! Malformed shape files are refused with an error that names the file and, for syntax and
//! schema errors, the line and column; nothing panics.

use isoswarm_core::ShapeError;
use isoswarm_core::shapes::Shape;

const GOOD_OUTLINE: &str =
    "[[outline]]\npoints = [[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]]\n";

fn err(text: &str) -> String {
    match Shape::from_toml_str(text, "bad.toml") {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn a_syntax_error_names_the_origin_and_line_and_column() {
    let e = err("name = \"x\"\n[sampling\non_curve = 8\n");
    assert!(e.starts_with("bad.toml: "), "{e}");
    assert!(e.contains("line 2, column"), "{e}");
}

#[test]
fn an_unknown_field_is_refused_with_its_location() {
    let e = err(&format!(
        "name = \"x\"\n[sampling]\non_curve = 8\ninsides = 2\n{GOOD_OUTLINE}"
    ));
    assert!(e.starts_with("bad.toml: "), "{e}");
    assert!(e.contains("insides") && e.contains("line 4"), "{e}");
}

#[test]
fn an_outline_with_fewer_than_three_points_is_refused() {
    let text =
        "name = \"x\"\n[sampling]\non_curve = 8\n[[outline]]\npoints = [[0.0, 0.0], [1.0, 0.0]]\n";
    let e = Shape::from_toml_str(text, "bad.toml").unwrap_err();
    assert!(matches!(e, ShapeError::Invalid { .. }), "{e:?}");
    let e = e.to_string();
    assert!(
        e.contains("bad.toml") && e.contains("outline 0") && e.contains("at least 3"),
        "{e}"
    );
}

#[test]
fn a_negative_normal_offset_is_refused() {
    let e = err(&format!(
        "name = \"x\"\n[sampling]\non_curve = 8\ninside = 2\nnormal_offset = -0.5\n{GOOD_OUTLINE}"
    ));
    assert!(
        e.contains("bad.toml") && e.contains("normal_offset = -0.5"),
        "{e}"
    );
}

#[test]
fn other_bad_values_are_refused_by_name() {
    let cases = [
        ("on_curve = 2", "on_curve"),
        ("on_curve = 8\ncurvature_weight = -1.0", "curvature_weight"),
        ("on_curve = 8\ninside = 1\nnormal_offset = 5.0", "too large"),
        (
            "on_curve = 8\nfar_field = { radius = 0.5, count = 4 }",
            "far_field",
        ),
        (
            "on_curve = 8\nfar_field = { radius = 9.0, count = 0 }",
            "count",
        ),
    ];
    for (sampling, needle) in cases {
        let e = err(&format!(
            "name = \"x\"\n[sampling]\n{sampling}\n{GOOD_OUTLINE}"
        ));
        assert!(
            e.starts_with("bad.toml: ") && e.contains(needle),
            "{sampling}: {e}"
        );
    }
    let e = err("name = \"x\"\n[sampling]\non_curve = 8\n");
    assert!(e.contains("outline"), "{e}");
    let e = err(
        "name = \"x\"\n[sampling]\non_curve = 8\n[[outline]]\npoints = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]]\n",
    );
    assert!(e.contains("collinear"), "{e}");
    let e = err(
        "name = \"x\"\n[sampling]\non_curve = 8\n[[outline]]\nellipse = { centre = [0.0, 0.0], semi_axes = [1.0, -1.0] }\n",
    );
    assert!(e.contains("semi_axes"), "{e}");
    let e = err(&format!(
        "name = \"x\"\n[sampling]\non_curve = 8\n{GOOD_OUTLINE}[[constraint]]\nx = 0.5\ny = \"a\"\n"
    ));
    assert!(e.contains("line"), "{e}");
}

#[test]
fn a_missing_file_and_an_unknown_name_are_clear() {
    let e = Shape::from_file("/nonexistent/dir/shape.toml").unwrap_err();
    assert!(
        matches!(e, ShapeError::Io { .. }) && e.to_string().contains("/nonexistent/dir/shape.toml")
    );
    let e = Shape::load("Q").unwrap_err();
    assert!(
        matches!(e, ShapeError::UnknownShape { .. }) && e.to_string().contains("LUIZ"),
        "{e}"
    );
    assert!(Shape::builtin("p").is_err());
}

#[test]
fn garbage_never_panics() {
    let inputs = [
        "",
        "\u{0}",
        "name = 3",
        "[[outline]]\npoints = 7",
        "name=\"a\"\n[sampling]\non_curve=-1",
        "name=\"a\"\n[sampling]\non_curve=1e400",
        "name=\"a\"\n[sampling]\non_curve=5\n[[outline]]\npoints=[[nan,0.0],[1.0,0.0],[0.0,1.0]]",
    ];
    for t in inputs {
        assert!(Shape::from_toml_str(t, "g.toml").is_err(), "{t}");
    }
}
