//! Every file input (a scenario, a shape, a schedule's shape, `import --scenario`, a trace) is
//! checked before it is read: a device such as `/dev/zero` or a FIFO is refused as not a
//! regular file, and a text input above the size limit is refused by its size, in one line.

use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::time::Duration;

mod cli_support;
use cli_support::without_progress;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-inputs-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs isoswarm; a run still going after a minute is killed and fails the test (a FIFO read
/// would block forever).
fn isoswarm(args: &[&str]) -> (Option<i32>, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    for _ in 0..600 {
        if child.try_wait().unwrap().is_some() {
            let out = child.wait_with_output().unwrap();
            return (out.status.code(), without_progress(&out.stderr));
        }
        std::thread::sleep(Duration::from_millis(100));
    }
    child.kill().unwrap();
    panic!("isoswarm {args:?} did not finish");
}

fn refused(args: &[&str], want: &str) {
    let (code, err) = isoswarm(args);
    assert_eq!(code, Some(1), "{args:?}: {err}");
    assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(want), "{args:?}: {err}");
}

fn mkfifo(p: &std::path::Path) {
    let ok = Command::new("mkfifo").arg(p).status().unwrap().success();
    assert!(ok, "mkfifo");
}

#[test]
fn devices_and_fifos_are_refused_as_inputs() {
    let d = tmp("special");
    let fifo = d.join("in.toml");
    mkfifo(&fifo);
    let fifo = fifo.to_str().unwrap();
    let out = d.join("o");
    let out = out.to_str().unwrap();
    for input in ["/dev/zero", fifo] {
        refused(&["run", input, "--out", out], "not a regular file");
        refused(&["shape", input], "not a regular file");
        refused(&["replay", input], "not a regular file");
        refused(
            &[
                "import",
                "/dev/null",
                "--scenario",
                input,
                "--out",
                &format!("{out}.mcap"),
            ],
            "not a regular file",
        );
    }
    // A schedule's shape.
    let scenario = d.join("s.toml");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/scenarios/grasp_point_mass.toml"
    ))
    .unwrap()
    .replace("shape = \"G\"", "shape = \"/dev/zero\"");
    std::fs::write(&scenario, text).unwrap();
    refused(
        &["run", scenario.to_str().unwrap(), "--out", out],
        "not a regular file",
    );
}

#[test]
fn a_text_input_above_the_size_limit_is_refused_by_its_size() {
    let d = tmp("large");
    let big = d.join("big.toml");
    let f = std::fs::File::create(&big).unwrap();
    f.set_len(isoswarm_core::limits::MAX_INPUT_BYTES + 1)
        .unwrap();
    let out = d.join("o");
    refused(
        &["run", big.to_str().unwrap(), "--out", out.to_str().unwrap()],
        "above the limit of 16777216 bytes",
    );
    refused(
        &["shape", big.to_str().unwrap()],
        "above the limit of 16777216 bytes",
    );
}

#[test]
fn a_device_or_fifo_given_as_the_poses_to_import_is_refused() {
    let d = tmp("import");
    let fifo = d.join("poses.mcap");
    mkfifo(&fifo);
    let out = d.join("o.mcap");
    for input in ["/dev/zero", fifo.to_str().unwrap()] {
        refused(
            &["import", input, "--out", out.to_str().unwrap()],
            "not a regular file",
        );
    }
    assert!(!out.exists());
}
