//! Counts and rates that could not be run are refused with one line naming the value, the
//! limit and where the value came from, before anything sized by them is allocated (a
//! billion robots would otherwise abort the process, or the FMU's or Python's host).

use isoswarm_core::LibraryEntry;
use isoswarm_core::SwarmController;
use isoswarm_core::implicit::{Constraint, ImplicitFunction};
use isoswarm_core::limits::{MAX_CONSTRAINTS, MAX_NEIGHBOURS, MAX_ROBOTS};
use isoswarm_core::params::ControllerParams;
use isoswarm_core::scenario::{Overrides, Scenario};
use isoswarm_core::shapes::Shape;

/// The text of a shipped shape file.
fn shape_text(name: &str) -> String {
    let path = format!(
        "{}/../models/shapes/{name}.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    std::fs::read_to_string(path).unwrap()
}

/// The error of shipped shape `name` with its line `from` replaced by `to`.
fn shape_error_with(name: &str, from: &str, to: &str) -> String {
    let text = shape_text(name);
    assert!(text.contains(from), "{name}.toml has no `{from}`");
    Shape::from_toml_str(&text.replace(from, to), &format!("{name}.toml"))
        .unwrap_err()
        .to_string()
}

/// `grasp` with `key = value` set in `[table]`.
fn grasp_with(table: &str, key: &str, value: &str) -> Result<Scenario, String> {
    let mut doc: toml::Table = Scenario::builtin("grasp")
        .unwrap()
        .source_text
        .parse()
        .unwrap();
    let v: toml::Table = format!("v = {value}")
        .parse()
        .map_err(|e| format!("edited.toml: {e}"))?;
    doc.entry(table)
        .or_insert_with(|| toml::Value::Table(toml::Table::new()))
        .as_table_mut()
        .unwrap()
        .insert(key.into(), v["v"].clone());
    Scenario::from_toml_str(&toml::to_string(&doc).unwrap(), "edited.toml")
        .map_err(|e| e.to_string())
}

#[test]
fn a_billion_robots_is_refused_with_the_limit_and_the_line() {
    let text = Scenario::builtin("grasp").unwrap().source_text;
    let e = Scenario::from_toml_str(&text.replace("count = 55", "count = 1000000000"), "g.toml")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("g.toml:9:"), "{e}");
    assert!(
        e.contains("1000000000") && e.contains(&MAX_ROBOTS.to_string()),
        "{e}"
    );
    let e = grasp_with("robots", "count", "0").unwrap_err();
    assert!(e.contains("at least 1"), "{e}");
}

#[test]
fn absurd_neighbour_counts_are_refused() {
    let e = grasp_with("sensing", "max_neighbours", "10000000").unwrap_err();
    assert!(e.contains("[sensing] max_neighbours 10000000"), "{e}");
    assert!(e.contains(&MAX_NEIGHBOURS.to_string()), "{e}");
    // Beyond TOML's integers: a parse error, located.
    let e = grasp_with("sensing", "max_neighbours", "18446744073709551615").unwrap_err();
    assert!(e.starts_with("edited.toml:"), "{e}");
}

#[test]
fn rates_that_never_step_or_never_end_are_refused() {
    let e = grasp_with("rates", "controller_hz", "1e-9").unwrap_err();
    assert!(e.contains("no controller step"), "{e}");
    let e = grasp_with("rates", "physics_hz", "1e9").unwrap_err();
    assert!(
        e.contains("physics_hz 1000000000 Hz is above the limit of 1e6 Hz"),
        "{e}"
    );
    let e = grasp_with("rates", "physics_hz", "2e5").unwrap_err();
    assert!(e.contains("physics steps per controller period"), "{e}");
    let e = grasp_with("rates", "physics_hz", "nan").unwrap_err();
    assert!(e.contains("physics_hz"), "{e}");
}

#[test]
fn overrides_meet_the_same_limits() {
    let mut s = Scenario::builtin("grasp").unwrap();
    let e = s
        .apply(&Overrides {
            robots: Some(99_999_999_999),
            ..Overrides::default()
        })
        .unwrap_err();
    assert!(
        e.message.starts_with("robots 99999999999 is above"),
        "{}",
        e.message
    );
    let e = s
        .apply(&Overrides {
            duration: Some(1e300),
            ..Overrides::default()
        })
        .unwrap_err();
    assert!(e.message.contains("controller steps"), "{}", e.message);
}

#[test]
fn point_masses_do_not_silently_ignore_obstacles() {
    let text = Scenario::builtin("grasp_point_mass").unwrap().source_text
        + "\n[[obstacles]]\nkind = \"circle\"\nx = 0.0\ny = 0.0\nradius = 1.0\n";
    let e = Scenario::from_toml_str(&text, "pm.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("[[obstacles]]") && e.contains("er1"), "{e}");
}

#[test]
fn a_controller_for_a_billion_robots_is_refused() {
    let g = Shape::builtin("G").unwrap();
    let lib = vec![LibraryEntry {
        name: "G".into(),
        function: g.function,
    }];
    let e = SwarmController::new(1_000_000_000, 8, ControllerParams::default(), lib.clone())
        .unwrap_err()
        .to_string();
    assert!(e.contains("1000000000"), "{e}");
    let e = SwarmController::new(55, usize::MAX, ControllerParams::default(), lib)
        .unwrap_err()
        .to_string();
    assert!(e.contains("max_neighbours"), "{e}");
}

#[test]
fn shapes_and_fits_of_more_constraints_than_one_fit_takes_are_refused() {
    let e = shape_error_with("G", "on_curve = 80", "on_curve = 100000");
    assert!(
        e.contains("G.toml") && e.contains("on_curve") && e.contains(&MAX_CONSTRAINTS.to_string()),
        "{e}"
    );
    let text = shape_text("G");
    let ring = text.replace(
        "[sampling]\n",
        "[sampling]\nfar_field = { radius = 40.0, count = 1000000000 }\n",
    );
    let e = Shape::from_toml_str(&ring, "G.toml")
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("far_field.count") && e.contains("1000000"),
        "{e}"
    );
    // Any fit, whatever built its constraints.
    let many: Vec<Constraint> = (0..MAX_CONSTRAINTS + 1)
        .map(|i| Constraint::new(i as f64, (i * i % 7) as f64, (i % 3) as f64))
        .collect();
    let e = ImplicitFunction::fit(&many).unwrap_err().to_string();
    assert!(e.contains("4097") && e.contains("4096"), "{e}");
}

#[test]
fn outlines_that_would_densify_into_billions_of_points_are_refused() {
    let e = shape_error_with("G", "rounding = 0.6", "rounding = 1e-300");
    assert!(
        e.contains("rounding = 1e-300") && e.contains("limit"),
        "{e}"
    );
    let huge = "name = \"huge\"\n[sampling]\non_curve = 6\n[[outline]]\npoints = [[0.0, 0.0], [1e300, 0.0], [0.0, 1e300]]\n";
    let e = Shape::from_toml_str(huge, "huge.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("points, above the limit"), "{e}");
}

#[test]
fn offset_counts_whose_sum_overflows_are_refused() {
    let e = shape_error_with("G", "inside = 14", "inside = 18446744073709551615");
    assert!(
        e.contains("sampling.inside = 18446744073709551615") && e.contains("at most"),
        "{e}"
    );
}

#[test]
fn a_refinement_that_would_refit_for_ever_is_refused() {
    let e = shape_error_with("R", "refine = 20", "refine = 18446744073709551615");
    assert!(
        e.contains("sampling.refine") && e.contains("limit of 200"),
        "{e}"
    );
}
