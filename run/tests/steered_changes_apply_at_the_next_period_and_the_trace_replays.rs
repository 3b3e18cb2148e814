//! What a live viewer (or a Python caller) changes while a run goes on: each change is
//! checked first (a refused one changes nothing), applies from the next controller step,
//! and is recorded, so the steered run's trace replays bit for bit, a switch to a shape the
//! scenario never scheduled included.

use std::path::PathBuf;

use isoswarm_core::scenario::{Overrides, Scenario};
use isoswarm_core::sim::{Plant, Runner, point_mass_runner};
use isoswarm_run::robot_glyph;
use isoswarm_run::steer::{self, Slots};
use isoswarm_trace::live::Steer;
use isoswarm_trace::read::{TraceEvent, TraceReader};
use isoswarm_trace::record::{self, RecordOptions, Recorder, RecordingMeta};
use isoswarm_trace::replay::{ReplayOptions, replay};
use isoswarm_world::{Er1Params, er1_runner};

fn scenario(name: &str, robots: usize, seconds: f64) -> Scenario {
    let mut s = Scenario::builtin(name).unwrap();
    s.apply(&Overrides {
        robots: Some(robots),
        duration: Some(seconds),
        seed: Some(4),
    })
    .unwrap();
    s
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-steer-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn k_of<P>(r: &Runner<P>) -> f64 {
    steer::tunable_parameters(r)
        .iter()
        .find(|p| p.name == "k")
        .unwrap()
        .value
}

/// Records `s` with `plan(step, runner)` called after every step; returns the trace.
fn record_steered<P: Plant>(
    s: &Scenario,
    mut runner: Runner<P>,
    name: &str,
    mut plan: impl FnMut(u64, &mut Runner<P>),
) -> PathBuf {
    let path = temp(name);
    let meta =
        RecordingMeta::from_scenario(s, &runner.controller, robot_glyph(s, &Er1Params::default()));
    let mut rec = Recorder::create(
        &path,
        &meta,
        RecordOptions::from_scenario(s),
        &runner.controller,
    )
    .unwrap();
    record::run_recorded(
        &mut runner,
        &mut rec,
        s.duration_s(),
        &Default::default(),
        |r, _| plan(r.steps(), r),
    )
    .unwrap();
    rec.finish().unwrap();
    path
}

#[test]
fn parameters_switches_and_transforms_of_point_masses_replay_bit_for_bit() {
    let s = scenario("grasp_point_mass", 20, 5.0);
    let (runner, _) = point_mass_runner(&s).unwrap();
    let path = record_steered(&s, runner, "pm.mcap", |step, r| match step {
        10 => {
            let done = steer::apply(r, &Steer::SetParameters(vec![("k".into(), 2.0)]));
            assert!(done.is_ok(), "{done:?}");
            assert_eq!(k_of(r), 2.0);
        }
        12 => {
            // All or nothing: the good value is not kept when another is refused.
            let e = steer::apply(
                r,
                &Steer::SetParameters(vec![("k".into(), 3.0), ("seed".into(), 9.0)]),
            )
            .unwrap_err();
            assert!(e.contains("'seed' is not tunable"), "{e}");
            assert_eq!(k_of(r), 2.0);
            for bad in [("k", f64::NAN), ("no_gain", 1.0), (steer::DELTA, 0.0)] {
                let e = steer::apply(r, &Steer::SetParameters(vec![(bad.0.into(), bad.1)]))
                    .unwrap_err();
                assert!(!e.is_empty());
            }
            assert_eq!(k_of(r), 2.0);
        }
        20 => {
            let before = r.controller.library().len();
            steer::apply(
                r,
                &Steer::Switch {
                    shape: "er1_ellipse".into(),
                },
            )
            .unwrap();
            assert_eq!(r.controller.library().len(), before + 1);
            let e = steer::apply(
                r,
                &Steer::Switch {
                    shape: "models/shapes/G.toml".into(),
                },
            )
            .unwrap_err();
            assert!(
                e.contains("unknown shape"),
                "a viewer never names a file: {e}"
            );
        }
        30 => {
            let e = steer::apply(
                r,
                &Steer::Transform {
                    x: None,
                    y: None,
                    rotation: None,
                    scale: Some(-1.0),
                },
            )
            .unwrap_err();
            assert!(e.contains("scale"), "{e}");
            steer::apply(
                r,
                &Steer::Transform {
                    x: Some(1.0),
                    y: None,
                    rotation: Some(0.5),
                    scale: None,
                },
            )
            .unwrap();
        }
        35 => {
            steer::apply(r, &Steer::RemoveRobot { slot: 3 }).unwrap();
            let e = steer::apply(r, &Steer::RemoveRobot { slot: 3 }).unwrap_err();
            assert!(e.contains("holds no robot"), "{e}");
        }
        36 => {
            let m = steer::apply(
                r,
                &Steer::AddRobot {
                    x: 0.5,
                    y: 0.5,
                    theta: 0.0,
                },
            )
            .unwrap();
            assert!(m.contains("slot 3"), "{m}");
            let e = steer::apply(
                r,
                &Steer::AddRobot {
                    x: 0.0,
                    y: 0.0,
                    theta: 0.0,
                },
            )
            .unwrap_err();
            assert!(e.contains("no free slot"), "{e}");
        }
        _ => {}
    });
    let report = replay(&path, &ReplayOptions::default()).unwrap();
    assert!(report.passed(), "{}", report.summary());
    assert_eq!(report.parameter_messages, 2, "the start and the one change");
    // The first broadcast, the new shape and the new transform.
    assert_eq!(report.function_switches, 3);
    let mut names = Vec::new();
    for e in &mut TraceReader::open(&path).unwrap() {
        if let TraceEvent::Function(f) = e.unwrap() {
            names.push((f.name.clone(), f.shape_function.is_some()));
        }
    }
    assert_eq!(
        names,
        [
            ("G".to_string(), false),
            ("er1_ellipse".to_string(), true),
            ("er1_ellipse".to_string(), false)
        ]
    );
}

#[test]
fn er1_robots_leave_and_join_through_free_slots_and_replay() {
    let s = scenario("er1_split", 6, 3.0);
    let (runner, _) = er1_runner(&s).unwrap();
    let path = record_steered(&s, runner, "er1.mcap", |step, r| match step {
        5 => {
            r.remove_robot(2).unwrap();
            assert!(!r.occupied(2));
            assert!(steer::apply(r, &Steer::RemoveRobot { slot: 2 }).is_err());
        }
        10 => {
            let slot = r.add_robot(0.0, -2.0, 1.0, false).unwrap();
            assert_eq!(slot, 2);
            assert!(r.add_robot(0.0, 2.0, 1.0, false).is_err());
        }
        _ => {}
    });
    let report = replay(&path, &ReplayOptions::default()).unwrap();
    assert!(report.passed(), "{}", report.summary());
}
