//! A recording is one run of one component: a message earlier than the last on its channel,
//! or a component with other variable lengths than the one it was created for, is an error
//! naming the channel, and the file still finishes valid.

use isoswarm_core::SwarmController;
use isoswarm_core::scenario::Scenario;
use isoswarm_core::sim::point_mass_runner;
use isoswarm_trace::read::TraceReader;
use isoswarm_trace::record::{RecordError, RecordOptions, Recorder, RecordingMeta, RobotGlyph};

#[test]
fn time_cannot_go_back_and_the_robot_count_cannot_change() {
    let s = Scenario::builtin("grasp_point_mass").unwrap();
    let (runner, _) = point_mass_runner(&s).unwrap();
    let c = &runner.controller;
    let meta = RecordingMeta::from_scenario(&s, c, RobotGlyph::Sphere { diameter: 0.4 });
    let path = std::env::temp_dir().join(format!("isoswarm-back-{}.mcap", std::process::id()));
    let mut rec = Recorder::create(&path, &meta, RecordOptions::from_scenario(&s), c).unwrap();
    rec.log_controller(0.0, c).unwrap();
    rec.log_controller(0.1, c).unwrap();
    // The same time again is fine (a switch and a step at one instant); earlier is not.
    rec.log_controller(0.1, c).unwrap();
    let e = rec.log_controller(0.05, c).unwrap_err();
    assert!(matches!(e, RecordError::BackInTime { .. }), "{e}");
    assert!(e.to_string().contains("/controller/inputs"), "{e}");
    assert!(e.to_string().contains("backwards"), "{e}");

    let more = SwarmController::new(
        c.robots() + 1,
        c.inputs.max_neighbours,
        *c.params(),
        c.library().to_vec(),
    )
    .unwrap();
    let e = rec.log_controller(0.2, &more).unwrap_err();
    assert!(matches!(e, RecordError::WrongComponent { .. }), "{e}");
    let msg = e.to_string();
    assert!(
        msg.contains(&format!("holds {} values", c.robots() + 1)),
        "{msg}"
    );
    let e = rec.log_parameters(0.2, &more).unwrap_err();
    assert!(matches!(e, RecordError::WrongComponent { .. }), "{e}");

    rec.log_controller(0.2, c).unwrap();
    rec.finish().unwrap();
    let steps = TraceReader::open(&path)
        .unwrap()
        .controller_records()
        .count();
    assert_eq!(steps, 4);
    let _ = std::fs::remove_file(&path);
}
