//! A run whose trace outgrows what the file may hold (here a file-size limit of 1 MiB, set
//! with `ulimit -f` and its SIGXFSZ ignored, so that a write past it fails with "File too
//! large" as on a full disk) stops with one clear line naming the file, the message being
//! written and the cause, and a non-zero exit: the trace's writer runs on a thread of its own,
//! and its failure must still reach the user, never be lost or become a panic.
use std::process::Command;

#[test]
fn a_trace_that_cannot_be_written_stops_the_run_with_one_clear_line() {
    let dir = std::env::temp_dir().join(format!("isoswarm-full-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let out = Command::new("bash")
        .args([
            "-c",
            r#"trap "" XFSZ; ulimit -f 1024; exec "$0" "$@""#,
            env!("CARGO_BIN_EXE_isoswarm"),
            "run",
            "grasp_point_mass",
            "--robots",
            "200",
            "--duration",
            "30",
            "--out",
            dir.to_str().unwrap(),
        ])
        .output()
        .expect("run bash");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "the run cannot succeed: {stderr}");
    assert_eq!(
        out.status.code(),
        Some(1),
        "an error exit, not a signal: {stderr}"
    );
    let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 1, "one line: {stderr}");
    let line = lines[0];
    assert!(line.starts_with("isoswarm: error: "), "{line}");
    assert!(line.contains("trace.mcap"), "names the file: {line}");
    assert!(
        line.contains("writing /"),
        "names the message being written: {line}"
    );
    assert!(line.contains("File too large"), "gives the cause: {line}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    let _ = std::fs::remove_dir_all(&dir);
}
