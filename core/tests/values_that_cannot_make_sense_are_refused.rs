//! Lengths, rates and positions that cannot make sense (NaN, negative, infinite) are refused
//! when the scenario is read, naming the table and the value, rather than placing robots at
//! NaN or logging at a NaN rate.

use isoswarm_core::scenario::Scenario;

fn grasp_edited(edit: impl Fn(&mut toml::Table)) -> String {
    let mut doc: toml::Table = Scenario::builtin("grasp")
        .unwrap()
        .source_text
        .parse()
        .unwrap();
    edit(&mut doc);
    Scenario::from_toml_str(&toml::to_string(&doc).unwrap(), "edited.toml")
        .map(|_| String::new())
        .unwrap_or_else(|e| e.to_string())
}

fn set(doc: &mut toml::Table, path: &[&str], value: toml::Value) {
    let mut t = doc;
    for k in &path[..path.len() - 1] {
        t = t
            .entry(k.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()))
            .as_table_mut()
            .unwrap();
    }
    t.insert(path[path.len() - 1].to_string(), value);
}

#[test]
fn a_nan_or_negative_min_separation_is_refused() {
    for v in [f64::NAN, -0.5, f64::INFINITY] {
        let e = grasp_edited(|d| {
            set(
                d,
                &["robots", "initial", "min_separation"],
                toml::Value::Float(v),
            )
        });
        assert!(
            e.contains("[robots] initial") && e.contains("min_separation"),
            "{v}: {e}"
        );
    }
}

#[test]
fn a_disc_start_of_negative_radius_is_refused() {
    let e = grasp_edited(|d| {
        let disc: toml::Table = "kind = \"disc\"\nx = 0.0\ny = 0.0\nradius = -2.0"
            .parse()
            .unwrap();
        set(d, &["robots", "initial"], toml::Value::Table(disc));
    });
    assert!(e.contains("radius = -2"), "{e}");
}

#[test]
fn obstacles_of_negative_radius_or_too_few_points_are_refused() {
    let e = grasp_edited(|d| {
        let o: toml::Table = "kind = \"circle\"\nx = 0.0\ny = 0.0\nradius = -1.0"
            .parse()
            .unwrap();
        d.insert(
            "obstacles".into(),
            toml::Value::Array(vec![toml::Value::Table(o)]),
        );
    });
    assert!(
        e.contains("[[obstacles]] 0") && e.contains("radius -1"),
        "{e}"
    );
    let e = grasp_edited(|d| {
        let o: toml::Table = "kind = \"polygon\"\npoints = [[0.0, 0.0], [1.0, 0.0]]"
            .parse()
            .unwrap();
        d.insert(
            "obstacles".into(),
            toml::Value::Array(vec![toml::Value::Table(o)]),
        );
    });
    assert!(e.contains("at least 3 points"), "{e}");
}

#[test]
fn nan_or_negative_logging_rates_are_refused() {
    for key in ["ground_truth_hz", "scene_hz"] {
        for v in [f64::NAN, -1.0] {
            let e = grasp_edited(|d| set(d, &["logging", key], toml::Value::Float(v)));
            assert!(e.contains("[logging]") && e.contains(key), "{key} {v}: {e}");
        }
    }
    // 0 is a rate: every step.
    let e = grasp_edited(|d| set(d, &["logging", "scene_hz"], toml::Value::Float(0.0)));
    assert_eq!(e, "");
}
