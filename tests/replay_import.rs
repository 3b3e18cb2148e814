//! `isoswarm import` of poses written by another tool: the checked-in sample
//! `tests/traces/foreign_poses.mcap` (written by the Python `mcap` writer,
//! tests/python/write_foreign_poses.py: 8 robots, `foxglove.PosesInFrame` in JSON, 10 Hz for
//! 3 s, wall-clock log times) becomes a trace that replays bit for bit.

use std::path::{Path, PathBuf};

use isoswarm_core::scenario::Scenario;
use isoswarm_trace::import::{ImportError, import_poses};
use isoswarm_trace::read::TraceReader;
use isoswarm_trace::replay::{ReplayOptions, replay};

fn sample() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/traces/foreign_poses.mcap")
}

fn glyph(s: &Scenario) -> isoswarm_trace::record::RobotGlyph {
    isoswarm_run::robot_glyph(s, &isoswarm_world::Er1Params::default())
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-import-{}", std::process::id()));
    std::fs::create_dir_all(&d).expect("tmp");
    d.join(name)
}

#[test]
fn foreign_poses_import_into_a_trace_that_replays() {
    let s = Scenario::builtin("grasp_point_mass").expect("scenario");
    let out = tmp("imported.mcap");
    let r = import_poses(sample(), None, &s, glyph(&s), &out).expect("imports");
    assert_eq!((r.robots, r.steps), (8, 30));
    assert_eq!(r.topic, "/robots/poses");
    assert_eq!(r.schema, "foxglove.PosesInFrame");
    assert_eq!(r.encoding, "json");

    let mut t = TraceReader::open(&out).expect("a trace");
    assert_eq!(t.meta().robots, 8);
    let recs: Vec<_> = t
        .controller_records()
        .collect::<Result<_, _>>()
        .expect("records");
    assert_eq!(recs.len(), 30);
    // Simulated time from the first message: 0, 0.1 s, ...
    for (k, rec) in recs.iter().enumerate() {
        assert_eq!(rec.log_time_ns, (k as u64) * 100_000_000);
    }
    // Robot 0 at the first message of the sample: r = 3.0 on the ellipse, angle 0, heading π/2.
    let first = &recs[0].inputs;
    assert!((first.x[0] - 3.0).abs() < 1e-12 && first.y[0].abs() < 1e-12);
    assert!((first.theta[0] - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    // Robot 1 is 0.6 m from robot 0 (inside the 0.8 m range): each senses the other, and the
    // offset in robot 0's frame (heading +y) of (0.6, 0) world is (0, -0.6).
    assert!(first.neighbour_count[0] >= 1 && first.neighbour_count[1] >= 1);
    let k = first.max_neighbours;
    assert!(
        (first.neighbour_dx[0] - 0.0).abs() < 1e-9,
        "{}",
        first.neighbour_dx[0]
    );
    assert!(
        (first.neighbour_dy[0] + 0.6).abs() < 1e-9,
        "{}",
        first.neighbour_dy[0]
    );
    assert!(k > 0);
    // The controller's outputs are there and finite.
    assert!(recs[5].outputs.ax.iter().all(|a| a.is_finite()));
    assert!(recs[5].outputs.f.iter().any(|&f| f != 0.0));

    let rep = replay(&out, &ReplayOptions::default()).expect("replays");
    assert!(rep.passed(), "{}", rep.summary());
    assert_eq!(rep.steps_compared, 30);
}

#[test]
fn a_file_without_pose_channels_names_what_it_has() {
    let s = Scenario::builtin("grasp_point_mass").expect("scenario");
    let golden = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/traces/grasp_short.mcap");
    let e =
        import_poses(&golden, None, &s, glyph(&s), tmp("none.mcap")).expect_err("no pose channel");
    assert!(matches!(e, ImportError::NoChannel { .. }));
    let m = e.to_string();
    assert!(
        m.contains("no channel with schema foxglove.PosesInFrame"),
        "{m}"
    );
    assert!(
        m.contains("/controller/inputs (isoswarm.ControllerInputs, protobuf)"),
        "{m}"
    );
    let e = import_poses(sample(), Some("/log"), &s, glyph(&s), tmp("log.mcap"))
        .expect_err("no schema");
    assert!(e.to_string().contains("channel /log has schema ''"), "{e}");
}
