//! A run that receives SIGTERM stops at the next step and still finishes a complete, indexed
//! trace (the flag `record::interrupted` that a run loop checks).

mod trace_support;

use isoswarm_core::record::{self, RecordOptions, Recorder, RecordingMeta, RobotGlyph};
use isoswarm_core::sim::point_mass_runner;
use isoswarm_core::trace::{TraceEvent, TraceReader};
use trace_support::{short_scenario, temp_path};

#[test]
fn recording_interrupted_by_sigterm_still_finishes_a_valid_file() {
    let s = short_scenario(60.0, 6);
    let (mut runner, _) = point_mass_runner(&s).unwrap();
    let meta = RecordingMeta::from_scenario(&s, &runner.controller, RobotGlyph::for_scenario(&s));
    let path = temp_path("interrupted.mcap");
    let mut rec = Recorder::create(
        &path,
        &meta,
        RecordOptions::from_scenario(&s),
        &runner.controller,
    )
    .unwrap();
    record::install_interrupt_handler().unwrap();
    assert!(!record::interrupted());
    let (out, _) = record::run_recorded(&mut runner, &mut rec, s.duration_s(), |r, _| {
        if r.steps() == 25 {
            signal_hook::low_level::raise(signal_hook::consts::SIGTERM).unwrap();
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
