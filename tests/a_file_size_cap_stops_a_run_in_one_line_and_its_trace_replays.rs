//! A run that hits a file-size cap (RLIMIT_FSIZE, as a full disk would stop it) ends with one
//! error line and exit code 1, not a signal; the trace it leaves replays up to its last
//! complete chunk, and the summary, which the cap leaves room for, says how far the run got
//! and why it stopped. An FMU packaged, a trace rendered and poses imported under the cap fail
//! the same way, and leave the file that was there intact and no temporary file.

use std::path::PathBuf;
use std::process::Command;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-fsize-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// isoswarm under `ulimit -f blocks` (512- or 1024-byte blocks, by shell: both far below
/// what the commands write).
fn capped(blocks: u32, args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -f {blocks} && exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_isoswarm"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn error_lines(err: &str) -> Vec<&str> {
    err.lines()
        .filter(|l| l.starts_with("isoswarm: error"))
        .collect()
}

#[test]
fn a_run_stopped_by_a_file_size_cap_says_so_and_its_trace_replays() {
    let d = tmp("run");
    let out = d.join("o");
    let (code, err) = capped(
        8000,
        &[
            "run",
            "grasp_point_mass",
            "--duration",
            "150",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    assert_eq!(code, Some(1), "{err}");
    let lines = error_lines(&err);
    assert_eq!(lines.len(), 1, "{err}");
    assert!(lines[0].contains("File too large"), "{err}");
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(out.join("summary.json")).expect("a summary"))
            .expect("json");
    assert_eq!(summary["interrupted"], true);
    let why = summary["stopped_by"].as_str().expect("stopped_by");
    assert!(
        why.contains("trace.mcap") && why.contains("File too large"),
        "{why}"
    );
    let reached = summary["sim_seconds"].as_f64().expect("sim_seconds");
    assert!(reached > 0.0 && reached < 150.0, "{reached}");
    let replay = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args(["replay", out.join("trace.mcap").to_str().unwrap()])
        .output()
        .unwrap();
    let rerr = String::from_utf8_lossy(&replay.stderr);
    assert_eq!(replay.status.code(), Some(0), "{rerr}");
    assert!(rerr.contains("last complete chunk"), "{rerr}");
}

#[test]
fn an_fmu_packaged_under_a_file_size_cap_fails_and_the_old_one_stays() {
    let d = tmp("fmu");
    let fmu = d.join("x.fmu");
    std::fs::write(&fmu, b"a good FMU").unwrap();
    let (code, err) = capped(
        100,
        &["fmu", "--robots", "3", "--out", fmu.to_str().unwrap()],
    );
    assert_eq!(code, Some(1), "{err}");
    assert_eq!(error_lines(&err).len(), 1, "{err}");
    assert_eq!(std::fs::read(&fmu).unwrap(), b"a good FMU");
    assert_eq!(
        std::fs::read_dir(&d).unwrap().count(),
        1,
        "no partial file left"
    );
}

/// `output` held `before`, a command writing it under a cap failed in one line, and it still
/// holds `before`, with nothing else left in its folder but `keep`.
fn refused_and_kept(
    code: Option<i32>,
    err: &str,
    output: &std::path::Path,
    before: &[u8],
    keep: usize,
) {
    assert_eq!(code, Some(1), "{err}");
    let lines = error_lines(err);
    assert_eq!(lines.len(), 1, "{err}");
    assert!(lines[0].contains("File too large"), "{err}");
    assert_eq!(std::fs::read(output).unwrap(), before);
    let d = output.parent().unwrap();
    assert_eq!(
        std::fs::read_dir(d).unwrap().count(),
        keep,
        "no partial file left"
    );
}

#[test]
fn a_render_under_a_file_size_cap_fails_and_the_old_animation_stays() {
    let d = tmp("render");
    let gif = d.join("x.gif");
    std::fs::write(&gif, b"a good GIF").unwrap();
    let trace = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/traces/grasp_point_mass_short.mcap"
    );
    let (code, err) = capped(20, &["render", trace, "--out", gif.to_str().unwrap()]);
    refused_and_kept(code, &err, &gif, b"a good GIF", 1);
}

#[test]
fn an_import_under_a_file_size_cap_fails_and_the_old_trace_stays() {
    let d = tmp("import");
    let out = d.join("imported.mcap");
    std::fs::write(&out, b"a good trace").unwrap();
    let poses = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/traces/foreign_poses.mcap"
    );
    let (code, err) = capped(8, &["import", poses, "--out", out.to_str().unwrap()]);
    refused_and_kept(code, &err, &out, b"a good trace", 1);
}
