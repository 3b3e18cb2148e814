//! Traces written in format 1 (JSON scene, grid and metrics) still read and replay bit for
//! bit: `tests/traces/format1/` keeps one, recorded before the scene moved to the Foxglove
//! SDK's protobuf messages.

use std::path::PathBuf;

use isoswarm_trace::read::{TraceEvent, TraceReader};
use isoswarm_trace::replay::{ReplayOptions, replay};

fn fixture() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../tests/traces/format1/er1_split_short.mcap")
}

#[test]
fn a_format_1_trace_reads_its_metrics_and_truth() {
    let mut r = TraceReader::open(fixture()).unwrap();
    assert_eq!(r.meta().format_version, 1);
    let (mut metrics, mut truth, mut steps) = (0, 0, 0);
    let mut last_fraction = f64::NAN;
    for e in &mut r {
        match e.unwrap() {
            TraceEvent::Metrics(m) => {
                metrics += 1;
                last_fraction = m.fraction_within;
                assert_eq!(m.robots, 6);
            }
            TraceEvent::Truth(t) => {
                truth += 1;
                assert_eq!(t.x.len(), 6);
            }
            TraceEvent::Controller(_) => steps += 1,
            _ => {}
        }
    }
    assert_eq!(metrics, steps);
    assert!(
        truth > 10 && steps > 300,
        "{truth} truth messages, {steps} steps"
    );
    assert!((0.0..=1.0).contains(&last_fraction));
}

#[test]
fn a_format_1_trace_replays_bit_for_bit() {
    let report = replay(fixture(), &ReplayOptions::default()).unwrap();
    assert!(report.passed(), "{}", report.summary());
    assert!(report.steps_compared > 300);
    assert_eq!(report.function_switches, 2);
}
