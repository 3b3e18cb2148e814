//! The golden traces of `tests/traces/` (recorded from the shipped scenarios, see
//! `tests/traces/README.md`): each replays bit for bit against a fresh controller, and
//! re-running its scenario reproduces it message for message.
//!
//! When a change of behaviour is deliberate, re-record them with `tests/traces/bless.sh` and
//! review the diff of the `*.summary.json` files.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use std::sync::atomic::AtomicBool;

use isoswarm_core::scenario::Scenario;
use isoswarm_core::sim::PhaseSummary;
use isoswarm_trace::read::TraceReader;
use isoswarm_trace::replay::{ReplayOptions, replay};

const GOLDEN: [&str; 3] = ["er1_split_short", "grasp_short", "grasp_point_mass_short"];

fn traces_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/traces")
}

/// Runs scenario `s` into `dir` exactly as `isoswarm run` does; returns the trace's path and
/// the summary of every phase.
fn record_like_the_cli(s: &Scenario, dir: &Path) -> (PathBuf, Vec<PhaseSummary>) {
    let run = isoswarm_run::run_in_folder(s, dir, &AtomicBool::new(false), |_| {}).expect("run");
    (run.trace_path, run.summary.phases)
}

/// Every message of an MCAP file: (topic, log time, publish time, payload), in file order.
fn messages(path: &Path) -> Vec<(String, u64, u64, Vec<u8>)> {
    let bytes = std::fs::read(path).expect("read");
    mcap::MessageStream::new(&bytes)
        .expect("stream")
        .map(|m| {
            let m = m.expect("message");
            (
                m.channel.topic.clone(),
                m.log_time,
                m.publish_time,
                m.data.into_owned(),
            )
        })
        .collect()
}

#[test]
fn every_golden_trace_replays_bit_for_bit() {
    for name in GOLDEN {
        let path = traces_dir().join(format!("{name}.mcap"));
        let report = replay(&path, &ReplayOptions::default()).expect("replays");
        assert!(report.passed(), "{name}:\n{}", report.summary());
        assert!(report.truncated.is_none());
        assert_eq!(report.tolerance, 0.0);
        // Every controller step of the file was compared, over all robots and outputs.
        let steps = TraceReader::open(&path)
            .expect("open")
            .controller_records()
            .count() as u64;
        assert_eq!(report.steps_compared, steps, "{name}");
        assert_eq!(report.values_compared, steps * report.robots as u64 * 9);
        assert!(report.variables.iter().all(|v| v.max_abs_error == 0.0));
    }
}

#[test]
fn the_er1_split_golden_trace_switches_function_once() {
    let path = traces_dir().join("er1_split_short.mcap");
    let report = replay(&path, &ReplayOptions::default()).expect("replays");
    // The ellipse at 0 s, the two ellipses at 16 s.
    assert_eq!(report.function_switches, 2);
    assert_eq!(report.robots, 6);
}

#[test]
fn re_running_each_golden_scenario_reproduces_its_trace() {
    let dir = std::env::temp_dir().join(format!("isoswarm-golden-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("tmp");
    for name in GOLDEN {
        let golden = traces_dir().join(format!("{name}.mcap"));
        // The scenario file the golden trace was recorded from; the trace embeds its text.
        let s = Scenario::load(
            traces_dir()
                .join(format!("{name}.toml"))
                .to_str()
                .expect("utf-8"),
        )
        .expect("scenario");
        let embedded = TraceReader::open(&golden)
            .expect("open")
            .meta()
            .scenario_text
            .clone();
        assert_eq!(
            s.source_text, embedded,
            "{name}.toml differs from the scenario in {name}.mcap: re-record with tests/traces/bless.sh"
        );
        let (fresh, phases) = record_like_the_cli(&s, &dir.join(name));
        // The blessed summary is the one of this run (bless.sh writes it from `isoswarm run`).
        let blessed: serde_json::Value = serde_json::from_slice(
            &std::fs::read(traces_dir().join(format!("{name}.summary.json"))).expect("summary"),
        )
        .expect("json");
        assert_eq!(
            blessed["phases"],
            serde_json::to_value(&phases).expect("json"),
            "{name}.summary.json"
        );
        let (a, b) = (messages(&golden), messages(&fresh));
        let count = |m: &[(String, u64, u64, Vec<u8>)]| {
            let mut c = BTreeMap::new();
            for (t, ..) in m {
                *c.entry(t.clone()).or_insert(0) += 1;
            }
            c
        };
        assert_eq!(count(&a), count(&b), "{name}: messages per topic");
        // Bit-exact on the same build: the run is a pure function of scenario and seed (see
        // tests/determinism_traces.rs). The payloads are compared, not the file bytes, which
        // depend on the zstd version.
        for (k, (x, y)) in a.iter().zip(&b).enumerate() {
            assert!(
                x == y,
                "{name}: message {k} on {} at {} ns differs from the golden trace \
                 (re-record with tests/traces/bless.sh if the change is deliberate)",
                x.0,
                x.1
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn golden_traces_stay_small() {
    for name in GOLDEN {
        let bytes = std::fs::metadata(traces_dir().join(format!("{name}.mcap")))
            .expect("golden trace")
            .len();
        assert!(bytes < 450_000, "{name}.mcap is {bytes} bytes");
    }
}
