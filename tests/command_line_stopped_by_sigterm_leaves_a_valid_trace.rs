//! SIGTERM (like Ctrl-C) stops `isoswarm run` at the end of the step under way; the trace it
//! leaves is complete and indexed, and covers the run up to there; the summary says the run
//! was interrupted, by what, and how far it got, and the exit status is the shell's for SIGTERM (143).
use std::process::{Command, Stdio};
use std::time::Duration;

use isoswarm_trace::read::TraceReader;

#[test]
fn sigterm_stops_the_run_and_leaves_a_complete_trace() {
    let dir = std::env::temp_dir().join(format!("isoswarm-sigterm-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    // Long enough that it is still running when the signal arrives on any machine.
    let mut child = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args([
            "run",
            "grasp_point_mass",
            "--robots",
            "2000",
            "--duration",
            "3000",
        ])
        .arg("--out")
        .arg(&dir)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start isoswarm");
    let trace = dir.join("trace.mcap");
    // The trace exists once set-up is done and the run loop is under way.
    while !trace.exists() || std::fs::metadata(&trace).map_or(0, |m| m.len()) < 100_000 {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before the signal"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
    let killed = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(143), "{stderr}");

    let mut reader = TraceReader::open(&trace).unwrap();
    let steps = reader
        .controller_records()
        .collect::<Result<Vec<_>, _>>()
        .unwrap();
    assert!(reader.truncated().is_none(), "the trace was finished");
    assert!(
        !steps.is_empty() && steps.len() < 30_000,
        "{} steps",
        steps.len()
    );
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("summary.json")).expect("summary"))
            .expect("json");
    assert_eq!(summary["interrupted"], true);
    assert_eq!(summary["stopped_by"], "SIGTERM");
    let reached = summary["sim_seconds"].as_f64().expect("sim_seconds");
    let dt = 0.1;
    assert!(
        (reached - steps.len() as f64 * dt).abs() < 1e-6,
        "summary says {reached} s, the trace holds {} steps",
        steps.len()
    );
    let _ = std::fs::remove_dir_all(&dir);
}
