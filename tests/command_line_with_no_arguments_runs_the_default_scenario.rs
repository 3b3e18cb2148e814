//! `isoswarm` with no command (what `cargo run --release` runs) is `isoswarm run` with every
//! default: the embedded `grasp` scenario into `out/grasp/`, its figures among the outputs.

use std::process::Command;

#[test]
fn the_bare_command_runs_grasp_with_the_run_defaults() {
    let dir = std::env::temp_dir().join(format!("isoswarm-bare-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .current_dir(&dir)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    let folder = dir.join("out/grasp");
    for f in [
        "summary.json",
        "trace.mcap",
        "01_G.png",
        "01_G.svg",
        "05_P.png",
    ] {
        assert!(folder.join(f).is_file(), "{f} missing; stderr: {err}");
    }
    let table = String::from_utf8_lossy(&out.stdout);
    assert!(table.contains("grasp: 55 ER1 robots"), "{table}");
    std::fs::remove_dir_all(&dir).ok();
}
