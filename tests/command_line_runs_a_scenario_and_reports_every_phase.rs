//! End to end: `isoswarm run` on a shipped scenario writes summary.json with every required
//! figure and a picture per phase; bad input is one clear line and a non-zero exit.
use std::process::Command;

fn isoswarm(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args(args)
        .output()
        .expect("run isoswarm")
}

#[test]
fn command_line_runs_a_scenario_and_reports_every_phase() {
    let dir = std::env::temp_dir().join(format!("isoswarm-cli-{}", std::process::id()));
    let out = isoswarm(&[
        "run",
        "grasp_point_mass",
        "--duration",
        "40",
        "--robots",
        "30",
        "--seed",
        "5",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("G ") && stdout.contains("R "), "{stdout}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    for key in [
        "scenario",
        "robots",
        "seed",
        "sim_seconds",
        "wall_seconds",
        "real_time_factor",
        "phases",
    ] {
        assert!(summary.get(key).is_some(), "summary.json lacks {key}");
    }
    assert_eq!(summary["robots"], 30);
    assert_eq!(summary["seed"], 5);
    let phases = summary["phases"].as_array().unwrap();
    assert_eq!(phases.len(), 2, "G then R within 40 s");
    for p in phases {
        for key in [
            "shape",
            "start_s",
            "end_s",
            "convergence_time_s",
            "fraction_within_delta",
            "delta_m",
            "spacing_cv",
            "spacing_cv_along_contour",
            "largest_gap_ratio",
            "coverage",
            "mean_distance_m",
            "robots_per_contour",
        ] {
            assert!(p.get(key).is_some(), "phase lacks {key}");
        }
    }
    assert_eq!(
        phases[1]["robots_per_contour"].as_array().unwrap().len(),
        2,
        "R has an outline and a hole"
    );
    assert!(dir.join("01_G.png").exists() && dir.join("02_R.png").exists());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_input_is_one_line_and_a_non_zero_exit() {
    let dir = std::env::temp_dir().join(format!("isoswarm-cli-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.toml");
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/scenarios/grasp_point_mass.toml"
    ))
    .unwrap()
    .replace("shape = \"R\"", "shape = \"nonesuch\"");
    std::fs::write(&bad, &text).unwrap();
    let line = 1 + text.lines().position(|l| l.contains("nonesuch")).unwrap();
    for (args, needle) in [
        (vec!["run", bad.to_str().unwrap()], "nonesuch"),
        (vec!["run", "no/such/file.toml"], "cannot read"),
        (
            vec!["run", "grasp_point_mass", "--duration=-3"],
            "--duration",
        ),
        (vec!["shape", "nonesuch"], "nonesuch"),
    ] {
        let out = isoswarm(&args);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        // A set-up stage that outlasts a second is named on its own line first (a loaded
        // machine); the error itself is one line.
        let err = String::from_utf8_lossy(&out.stderr);
        let err: String = err
            .lines()
            .filter(|l| !l.starts_with("set-up: "))
            .collect::<Vec<_>>()
            .join("\n");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(
            err.contains(needle) && !err.contains("panicked"),
            "{args:?}: {err}"
        );
    }
    // The unknown shape is located at its line in the file.
    let out = isoswarm(&["run", bad.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(&format!("bad.toml:{line}:")), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}
