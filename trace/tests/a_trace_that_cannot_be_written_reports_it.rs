//! A recording whose file cannot take the bytes (a full disk: Linux's `/dev/full` fails every
//! write with "no space left on device") reports it as an error naming the file, from the
//! message or the `finish` that met it, instead of losing the run silently. The writer runs on
//! a thread of its own, so the failure surfaces at the next message, or at `finish`.

use isoswarm_core::scenario::Scenario;
use isoswarm_core::sim::point_mass_runner;
use isoswarm_trace::record::{RecordError, RecordOptions, Recorder, RecordingMeta, RobotGlyph};

#[test]
fn a_full_disk_is_reported_with_the_file_and_never_panics() {
    let full = std::path::Path::new("/dev/full");
    if !full.exists() {
        eprintln!("no /dev/full on this system: nothing to test");
        return;
    }
    let s = Scenario::builtin("grasp_point_mass").unwrap();
    let (mut runner, _) = point_mass_runner(&s).unwrap();
    let meta = RecordingMeta::from_scenario(
        &s,
        &runner.controller,
        RobotGlyph::Sphere {
            diameter: 2.0 * s.point_mass.radius,
        },
    );
    // Small chunks: the first chunk is written (and fails) after a few messages.
    let options = RecordOptions {
        chunk_size: 4096,
        ..RecordOptions::from_scenario(&s)
    };
    // Creating the file buffers its header; its failure may show here already.
    let mut rec = match Recorder::create(full, &meta, options, &runner.controller) {
        Ok(rec) => rec,
        Err(e) => return check(&e),
    };
    let mut failed = None;
    for _ in 0..200 {
        let t = runner.time();
        let m = runner.step().unwrap();
        let logged = rec
            .log_controller(t, &runner.controller)
            .and_then(|()| rec.log_metrics(&m.metrics));
        if let Err(e) = logged {
            failed = Some(e);
            break;
        }
    }
    let e = match failed {
        Some(e) => e,
        None => rec
            .finish()
            .expect_err("a recording on a full disk cannot finish"),
    };
    check(&e);
}

fn check(e: &RecordError) {
    let text = e.to_string();
    assert!(
        text.contains("/dev/full"),
        "the error names the file: {text}"
    );
    let mut source: Option<&dyn std::error::Error> = Some(e);
    let mut chain = String::new();
    while let Some(s) = source {
        chain.push_str(&s.to_string());
        chain.push('\n');
        source = s.source();
    }
    assert!(
        chain.to_lowercase().contains("no space left"),
        "the cause is the full disk: {chain}"
    );
}
