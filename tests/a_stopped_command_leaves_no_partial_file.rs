//! A command stopped by Ctrl-C or SIGTERM while it writes an output (`render` drawing its
//! frames) removes its hidden temporary file and exits with the shell's status for the
//! signal; an earlier output stays as it was. A temporary file that a killed process left (by
//! SIGKILL, which no handler sees) is removed by the next command that writes that output.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-partial-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn isoswarm() -> Command {
    Command::new(env!("CARGO_BIN_EXE_isoswarm"))
}

/// A trace of 60 s of the point-mass letters: drawn every 0.1 s at full width, its 600
/// frames take long enough that the render is still under way when the signal comes.
fn long_trace(d: &Path) -> PathBuf {
    let out = d.join("run");
    let st = isoswarm()
        .args(["run", "grasp_point_mass", "--duration", "60", "--out"])
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .unwrap();
    assert!(st.success());
    out.join("trace.mcap")
}

fn partials(d: &Path) -> Vec<String> {
    std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".partial"))
        .collect()
}

fn render_stopped_by(signal: &str, status: i32) {
    let d = tmp(signal);
    let trace = long_trace(&d);
    let gif = d.join("a.gif");
    std::fs::write(&gif, b"an earlier animation").unwrap();
    let mut child = isoswarm()
        .arg("render")
        .arg(&trace)
        .arg("--out")
        .arg(&gif)
        .args(["--every", "0.1", "--width", "1200"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // The frames are under way once the temporary file holds some of them.
    loop {
        let started = partials(&d)
            .iter()
            .any(|p| std::fs::metadata(d.join(p)).is_ok_and(|m| m.len() > 10_000));
        if started {
            break;
        }
        assert!(
            child.try_wait().unwrap().is_none(),
            "render ended before the signal"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    let sent = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    let out = child.wait_with_output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(status),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(partials(&d), Vec::<String>::new(), "no temporary file left");
    assert_eq!(std::fs::read(&gif).unwrap(), b"an earlier animation");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn a_render_stopped_by_sigterm_removes_its_temporary_file() {
    render_stopped_by("TERM", 143);
}

#[test]
fn a_render_stopped_by_ctrl_c_removes_its_temporary_file() {
    render_stopped_by("INT", 130);
}

#[test]
fn a_temporary_file_left_by_a_killed_command_is_removed_by_the_next_one() {
    let d = tmp("stale");
    let trace = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/traces/grasp_short.mcap");
    // Named as `render` names its temporary file, by a process id above the kernel's
    // largest (2^22): a process that no longer runs.
    let stale = d.join(".a.gif.4194305.partial");
    let commands = d.join(".commands.mcap.4194305.partial");
    std::fs::write(&stale, b"half a GIF").unwrap();
    std::fs::write(&commands, b"half a trace").unwrap();
    let st = isoswarm()
        .arg("render")
        .arg(&trace)
        .arg("--out")
        .arg(d.join("a.gif"))
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert!(st.success());
    assert!(
        !stale.exists(),
        "the killed render's temporary file is gone"
    );
    assert!(
        commands.exists(),
        "another output's temporary file is not this run's to remove"
    );
    let st = isoswarm()
        .arg("import")
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/traces/foreign_poses.mcap"))
        .arg("--out")
        .arg(d.join("commands.mcap"))
        .stdout(Stdio::null())
        .status()
        .unwrap();
    assert!(st.success());
    assert_eq!(partials(&d), Vec::<String>::new());
    let _ = std::fs::remove_dir_all(&d);
}
