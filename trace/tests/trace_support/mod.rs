//! Helpers shared by the trace tests: a short recorded point-mass run, and what was logged.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use isoswarm_core::frame::{ControlOutput, SensorFrame};
use isoswarm_core::scenario::Scenario;
use isoswarm_core::sim::point_mass_runner;
use isoswarm_trace::record::{self, RecordOptions, Recorder, RecordingMeta, RobotGlyph};

/// The shipped point-mass GRASP scenario, shortened to `seconds` and `robots` in its text.
pub fn short_scenario(seconds: f64, robots: usize) -> Scenario {
    let base = Scenario::builtin("grasp_point_mass").unwrap();
    let text = base
        .source_text
        .replace("count = 55", &format!("count = {robots}"))
        .replace("duration = 150.0", &format!("duration = {seconds:?}"));
    Scenario::from_toml_str(&text, "short").unwrap()
}

/// What the recorder was given at each controller step.
pub struct Logged {
    pub t: Vec<f64>,
    pub inputs: Vec<SensorFrame>,
    pub outputs: Vec<ControlOutput>,
    pub scenario_text: String,
    pub summary: record::RecordingSummary,
}

/// A fresh path in the target's temporary directory.
pub fn temp_path(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("isoswarm-trace-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Records `seconds` of a `robots`-robot run to `path` with chunks of `chunk_size` bytes.
pub fn record_short_run(path: &Path, seconds: f64, robots: usize, chunk_size: u64) -> Logged {
    let s = short_scenario(seconds, robots);
    let (mut runner, _) = point_mass_runner(&s).unwrap();
    let meta = RecordingMeta::from_scenario(
        &s,
        &runner.controller,
        RobotGlyph::Sphere {
            diameter: 2.0 * s.point_mass.radius,
        },
    );
    let options = RecordOptions {
        chunk_size,
        ..RecordOptions::from_scenario(&s)
    };
    let mut rec = Recorder::create(path, &meta, options, &runner.controller).unwrap();
    let mut logged = Logged {
        t: Vec::new(),
        inputs: Vec::new(),
        outputs: Vec::new(),
        scenario_text: s.source_text.clone(),
        summary: record::RecordingSummary {
            path: path.to_path_buf(),
            bytes: 0,
            messages: Default::default(),
            chunks: 0,
            time_range_ns: (0, 0),
        },
    };
    let dt = runner.settings.control_dt;
    record::run_recorded(
        &mut runner,
        &mut rec,
        s.duration_s(),
        &Default::default(),
        |r, _| {
            logged.t.push((r.steps() - 1) as f64 * dt);
            logged.inputs.push(r.controller.inputs.clone());
            logged.outputs.push(r.controller.outputs.clone());
        },
    )
    .unwrap();
    logged.summary = rec.finish().unwrap();
    logged
}
