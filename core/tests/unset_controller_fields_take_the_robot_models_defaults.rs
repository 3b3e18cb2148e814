//! A scenario that does not set a controller field gets the robot model's default for it: ER1s
//! the settings that form shapes on physical robots, `law = "paper"` the paper's law, and a set
//! field overrides either.
use isoswarm_core::scenario::Scenario;
use isoswarm_core::{ControllerParams, Law, RobotKind};

fn scenario(model: &str, controller: &str) -> Result<Scenario, String> {
    let text = format!(
        "name = \"t\"\nduration = 1.0\n[robots]\ncount = 3\nmodel = \"{model}\"\n\
         initial = {{ kind = \"uniform\", region = {{ min_x = -2.0, min_y = -2.0, max_x = 2.0, \
         max_y = 2.0 }} }}\n[arena]\nmin_x = -3.0\nmin_y = -3.0\nmax_x = 3.0\nmax_y = 3.0\n\
         {controller}\n[[schedule]]\nat = 0.0\nshape = \"er1_ellipse\"\n"
    );
    Scenario::from_toml_str(&text, "t.toml").map_err(|e| e.to_string())
}

#[test]
fn an_er1_scenario_without_a_controller_section_spreads_its_robots() {
    let c = scenario("er1", "").unwrap().controller;
    assert_eq!(c, ControllerParams::unicycle());
    assert_eq!(c.law, Law::Spreading);
    assert!(c.repulsion.along_contour && c.jam.enabled && c.unicycle.bidirectional);
    assert_eq!(
        (c.k, c.c, c.repulsion.range, c.repulsion.gain),
        (2.5, 3.0, 1.2, 1.0)
    );
    assert_eq!(
        (c.unicycle.k_w, c.unicycle.c_w, c.repulsion.slide),
        (12.0, 5.0, 4.0)
    );
}

#[test]
fn the_shipped_letters_run_the_er1_defaults() {
    let g = Scenario::builtin("grasp").unwrap().controller;
    assert_eq!(g, ControllerParams::unicycle());
}

#[test]
fn law_paper_is_the_papers_law_and_set_fields_override_it() {
    let c = scenario("er1", "[controller]\nlaw = \"paper\"\nk = 3.0")
        .unwrap()
        .controller;
    let paper = ControllerParams::preset(RobotKind::Unicycle, Law::Paper);
    assert_eq!(c, ControllerParams { k: 3.0, ..paper });
    assert!(!c.repulsion.along_contour && !c.jam.enabled && !c.unicycle.bidirectional);
    assert_eq!((paper.k, paper.repulsion.range), (2.0, 0.8));
}

#[test]
fn a_nested_field_keeps_the_models_other_defaults() {
    let c = scenario("er1", "[controller.repulsion]\nslide = 2.0")
        .unwrap()
        .controller;
    assert_eq!(c.repulsion.slide, 2.0);
    assert_eq!(
        c.repulsion.range, 1.2,
        "the rest of [controller.repulsion] stays"
    );
    assert!(c.jam.enabled);
}

#[test]
fn point_masses_spread_along_the_contour_by_default() {
    let c = scenario("point-mass", "").unwrap().controller;
    assert_eq!(c, ControllerParams::default());
    assert_eq!(c.robot, RobotKind::PointMass);
    assert!(c.repulsion.along_contour);
    let paper = Scenario::builtin("grasp_point_mass").unwrap().controller;
    assert_eq!(paper.law, Law::Paper);
    assert!(!paper.repulsion.along_contour);
}

#[test]
fn an_unknown_law_is_located_and_the_known_ones_named() {
    let e = scenario("er1", "[controller]\nlaw = \"fast\"").unwrap_err();
    assert!(
        e.starts_with("t.toml:13:7:") && e.contains("fast") && e.contains("paper"),
        "{e}"
    );
}
