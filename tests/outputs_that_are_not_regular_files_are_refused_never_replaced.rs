//! An output path that exists and is not a regular file (a device such as `/dev/full`, a
//! FIFO, a folder) is refused with one line and exit code 1, and left as it was: `replay
//! --report`, `render --out`, `fmu --out` and `import --out` never rename a file over it.

use std::os::unix::fs::FileTypeExt as _;
use std::path::{Path, PathBuf};
use std::process::Command;

mod cli_support;
use cli_support::without_progress;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-outputs-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn isoswarm(args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args(args)
        .output()
        .unwrap();
    (out.status.code(), without_progress(&out.stderr))
}

/// A short point-mass run's trace in `d`.
fn trace(d: &Path) -> PathBuf {
    let run = d.join("run");
    let (code, err) = isoswarm(&[
        "run",
        "grasp_point_mass",
        "--duration",
        "1",
        "--robots",
        "10",
        "--out",
        run.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    run.join("trace.mcap")
}

fn refused(args: &[&str]) {
    let (code, err) = isoswarm(args);
    assert_eq!(code, Some(1), "{args:?}: {err}");
    assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains("is not a regular file"), "{args:?}: {err}");
}

#[test]
fn a_device_a_fifo_and_a_folder_are_refused_as_outputs_and_stay() {
    let d = tmp("special");
    let t = trace(&d);
    let t = t.to_str().unwrap();
    let fifo = d.join("out.gif");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let folder = d.join("folder.gif");
    std::fs::create_dir(&folder).unwrap();
    // A link named like an output, to a device: followed, refused, and the link stays a link.
    let link = d.join("full.gif");
    std::os::unix::fs::symlink("/dev/full", &link).unwrap();
    for out in [&fifo, &folder, &link] {
        let o = out.to_str().unwrap();
        refused(&["replay", t, "--report", o]);
        refused(&["render", t, "--out", o]);
        refused(&["fmu", "--robots", "3", "--out", o]);
        refused(&["import", t, "--out", o]);
    }
    refused(&["replay", t, "--report", "/dev/full"]);
    assert!(std::fs::metadata(&fifo).unwrap().file_type().is_fifo());
    assert!(std::fs::metadata(&folder).unwrap().is_dir());
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert!(
        std::fs::metadata("/dev/full")
            .unwrap()
            .file_type()
            .is_char_device()
    );
    // Nothing else was left in the folder (no hidden partial file).
    let mut names: Vec<String> = std::fs::read_dir(&d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["folder.gif", "full.gif", "out.gif", "run"]);
}

#[test]
fn render_refuses_an_extension_it_does_not_write() {
    let d = tmp("ext");
    let t = trace(&d);
    let png = d.join("x.png");
    let (code, err) = isoswarm(&[
        "render",
        t.to_str().unwrap(),
        "--out",
        png.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("name the file .gif"), "{err}");
    assert!(!png.exists());
}
