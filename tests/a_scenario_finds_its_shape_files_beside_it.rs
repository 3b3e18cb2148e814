//! A shape given as a path in a scenario's schedule is found beside the scenario file,
//! wherever the command runs, and the run's picture of it is named from the file's stem
//! (`01_sq.png`), so the run finishes with its summary.

use std::path::PathBuf;
use std::process::Command;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-shapepath-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn a_relative_shape_path_resolves_against_the_scenario_folder() {
    let d = tmp("relative");
    let root = env!("CARGO_MANIFEST_DIR");
    std::fs::create_dir_all(d.join("scn/sub")).unwrap();
    std::fs::copy(
        format!("{root}/models/shapes/P.toml"),
        d.join("scn/sub/sq.toml"),
    )
    .unwrap();
    let text = std::fs::read_to_string(format!("{root}/models/scenarios/grasp_point_mass.toml"))
        .unwrap()
        .replace("shape = \"G\"", "shape = \"sub/sq.toml\"");
    std::fs::write(d.join("scn/s.toml"), text).unwrap();
    // Run from a folder where `sub/sq.toml` does not exist.
    let elsewhere = d.join("elsewhere");
    std::fs::create_dir_all(&elsewhere).unwrap();
    let out = d.join("out");
    let run = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .current_dir(&elsewhere)
        .args(["run", "../scn/s.toml", "--duration", "2", "--robots", "10"])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(out.join("01_sq.png").is_file());
    assert!(out.join("summary.json").is_file());
}
