//! A run whose stop flag is set (as the command line sets it on Ctrl-C or SIGTERM) stops at the
//! end of that step and still finishes a complete, indexed trace.

mod trace_support;

use isoswarm_core::sim::point_mass_runner;
use isoswarm_trace::read::{TraceEvent, TraceReader};
use isoswarm_trace::record::{self, RecordOptions, Recorder, RecordingMeta, RobotGlyph};
use trace_support::{short_scenario, temp_path};

#[test]
fn a_recording_stopped_by_its_flag_still_finishes_a_valid_file() {
    let s = short_scenario(60.0, 6);
    let (mut runner, _) = point_mass_runner(&s).unwrap();
    let meta = RecordingMeta::from_scenario(
        &s,
        &runner.controller,
        RobotGlyph::Sphere {
            diameter: 2.0 * s.point_mass.radius,
        },
    );
    let path = temp_path("interrupted.mcap");
    let mut rec = Recorder::create(
        &path,
        &meta,
        RecordOptions::from_scenario(&s),
        &runner.controller,
    )
    .unwrap();
    let stop = std::sync::atomic::AtomicBool::new(false);
    let (out, _) = record::run_recorded(&mut runner, &mut rec, s.duration_s(), &stop, |r, _| {
        if r.steps() == 25 {
            stop.store(true, std::sync::atomic::Ordering::Relaxed);
        }
    })
    .unwrap();
    assert!(out.interrupted);
    assert_eq!(out.steps, 25);
    let summary = rec.finish().unwrap();
    assert_eq!(summary.messages["/controller/inputs"], 25);

    let mut trace = TraceReader::open(&path).unwrap();
    let steps = trace
        .controller_records()
        .collect::<Result<Vec<_>, _>>()
        .unwrap()
        .len();
    assert_eq!(steps, 25);
    assert!(trace.truncated().is_none());
    // The summary section is intact: the mcap crate finds it.
    let bytes = std::fs::read(&path).unwrap();
    let idx = mcap::Summary::read(&bytes).unwrap().expect("a summary");
    assert!(!idx.chunk_indexes.is_empty());
    let _ = TraceEvent::Other {
        topic: String::new(),
        log_time_ns: 0,
        bytes: 0,
    };
}
