//! Replay finds exactly the values that differ, applies recorded parameter changes and shape
//! switches when they happened, and honours the tolerance.
//!
//! The trace is recorded by hand (the recorder's own calls, as `run_recorded` makes them) so
//! that the run can change gains and shapes mid-way, and one recorded output can be altered
//! after the controller computed it.

use std::path::{Path, PathBuf};

use isoswarm_core::Similarity;
use isoswarm_core::scenario::Scenario;
use isoswarm_core::sim::{Plant as _, point_mass_runner};
use isoswarm_trace::record::{RecordOptions, Recorder, RecordingMeta, RobotGlyph};
use isoswarm_trace::replay::{ReplayOptions, replay};

const STEPS: usize = 30;
const ALTERED_STEP: usize = 20;
const ALTERED_ROBOT: usize = 3;
const DELTA: f64 = 1e-6;

/// Records 30 steps of grasp_point_mass: gain k raised at step 10, shape 1 (R) under a
/// transform from step 15, and, if `alter`, `ax` of robot 3 at step 20 nudged by 1e-6 in the
/// file only.
fn record(path: &Path, alter: bool) {
    let s = Scenario::builtin("grasp_point_mass").expect("scenario");
    let (mut runner, _) = point_mass_runner(&s).expect("runner");
    let meta = RecordingMeta::from_scenario(
        &s,
        &runner.controller,
        RobotGlyph::Sphere {
            diameter: 2.0 * s.point_mass.radius,
        },
    );
    let mut rec = Recorder::create(
        path,
        &meta,
        RecordOptions::from_scenario(&s),
        &runner.controller,
    )
    .expect("create");
    rec.log_parameters(0.0, &runner.controller).expect("log");
    for k in 0..STEPS {
        let t = runner.time();
        if k == 10 {
            let mut p = *runner.controller.params();
            p.k *= 1.1;
            runner.controller.set_params(p).expect("params");
        }
        if k == 15 {
            let tr = Similarity {
                tx: 1.0,
                ty: -0.5,
                rotation: 0.3,
                scale: 0.9,
            };
            runner.controller.select(1, tr).expect("select");
        }
        let m = runner.step().expect("step");
        if m.phase_started.is_some() || k == 15 {
            rec.log_function(t, &runner.controller).expect("log");
        }
        rec.log_parameters(t, &runner.controller).expect("log");
        if alter && k == ALTERED_STEP {
            runner.controller.outputs.ax[ALTERED_ROBOT] += DELTA;
        }
        rec.log_controller(t, &runner.controller).expect("log");
        rec.log_truth(m.metrics.t, &runner.plant.truth())
            .expect("log");
        rec.log_metrics(&m.metrics).expect("log");
    }
    rec.finish().expect("finish");
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-replay-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("tmp");
    d.join(name)
}

#[test]
fn an_unaltered_run_with_gain_and_shape_changes_replays_exactly() {
    let path = tmp("clean.mcap");
    record(&path, false);
    let r = replay(&path, &ReplayOptions::default()).expect("replay");
    assert!(r.passed(), "{}", r.summary());
    assert_eq!(r.steps_compared, STEPS as u64);
    assert_eq!(r.values_compared, (STEPS * 55 * 9) as u64);
    // G at step 0, R under the transform at step 15; the initial gains and the raised k.
    assert_eq!(r.function_switches, 2);
    assert_eq!(r.parameter_messages, 2);
    assert_eq!(r.time_range, Some((0.0, 2.9000000000000004)));

    // The period matters: stepping with another dt changes the outputs (damping, limits).
    let other = ReplayOptions {
        dt: Some(0.05),
        ..ReplayOptions::default()
    };
    let r = replay(&path, &other).expect("replay");
    assert!(!r.passed());
    assert!(r.mismatches > 0);
}

#[test]
fn one_altered_value_is_the_one_mismatch_reported() {
    let path = tmp("altered.mcap");
    record(&path, true);
    let r = replay(&path, &ReplayOptions::default()).expect("replay");
    assert!(!r.passed());
    assert_eq!(r.mismatches, 1, "{}", r.summary());
    let m = r.first_divergence.clone().expect("divergence");
    assert_eq!(m.step, ALTERED_STEP as u64);
    assert_eq!(m.t, ALTERED_STEP as f64 * 0.1);
    assert_eq!(m.robot, ALTERED_ROBOT);
    assert_eq!(m.variable, "ax");
    assert_eq!(m.recorded, m.replayed + DELTA);
    assert_eq!(r.listed, vec![m.clone()]);
    let ax = &r.variables[0];
    assert_eq!((ax.variable.as_str(), ax.mismatches), ("ax", 1));
    assert!((ax.max_abs_error - DELTA).abs() < 1e-15);
    assert!(r.variables[1..].iter().all(|v| v.mismatches == 0));
    assert!(r.summary().contains("first at step 20"));

    // The report serialises (the `--report` JSON) and reads back.
    let json = serde_json::to_string(&r).expect("json");
    let back: isoswarm_trace::replay::ReplayReport = serde_json::from_str(&json).expect("back");
    assert_eq!(back, r);

    // Within a tolerance above the change, it passes; just below, it does not.
    let loose = ReplayOptions {
        tolerance: 2.0 * DELTA,
        ..ReplayOptions::default()
    };
    assert!(replay(&path, &loose).expect("replay").passed());
    let tight = ReplayOptions {
        tolerance: 0.5 * DELTA,
        ..ReplayOptions::default()
    };
    assert_eq!(replay(&path, &tight).expect("replay").mismatches, 1);
}

#[test]
fn the_command_line_exits_2_on_a_mismatch_and_writes_the_report() {
    let path = tmp("cli.mcap");
    record(&path, true);
    let report = tmp("cli.json");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .arg("replay")
        .arg(&path)
        .arg("--report")
        .arg(&report)
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("FAIL: 1 mismatch; first at step 20"),
        "{stdout}"
    );
    assert!(stdout.contains(" 1 mismatch, max |error|"), "{stdout}");
    assert!(stdout.contains("robot 3, ax"), "{stdout}");
    let v: serde_json::Value =
        serde_json::from_slice(&std::fs::read(&report).expect("report")).expect("json");
    assert_eq!(v["mismatches"], 1);
    assert_eq!(v["first_divergence"]["step"], 20);
    assert_eq!(v["first_divergence"]["variable"], "ax");

    let ok = std::process::Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args(["replay", "--tolerance", "1e-5"])
        .arg(&path)
        .output()
        .expect("runs");
    assert_eq!(
        ok.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&ok.stdout)
    );
}
