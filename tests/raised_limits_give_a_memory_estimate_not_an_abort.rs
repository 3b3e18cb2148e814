//! Counts within a raised limit (`ISOSWARM_MAX_ROBOTS`, `ISOSWARM_MAX_CONSTRAINTS`) or within
//! the documented one but beyond the memory a run may use are refused before anything is
//! allocated, in one line naming the estimate, with exit code 1: never an aborted allocation.

use std::path::PathBuf;
use std::process::Command;

mod cli_support;
use cli_support::without_progress;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-memory-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn isoswarm(env: &[(&str, &str)], args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args(args)
        .envs(env.iter().copied())
        .output()
        .unwrap();
    (out.status.code(), without_progress(&out.stderr))
}

fn assert_refused_with_estimate(code: Option<i32>, err: &str) {
    assert_eq!(code, Some(1), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(
        err.contains("would need an estimated")
            && err.contains("GB")
            && err.contains("ISOSWARM_MAX_MEMORY"),
        "{err}"
    );
}

#[test]
fn eight_million_robots_under_a_raised_robot_limit_are_refused_by_their_estimate() {
    let d = tmp("robots");
    let o = d.join("o");
    let (code, err) = isoswarm(
        &[
            ("ISOSWARM_MAX_ROBOTS", "100000000"),
            ("ISOSWARM_MAX_MEMORY", "16G"),
        ],
        &[
            "run",
            "grasp",
            "--robots",
            "8000000",
            "--out",
            o.to_str().unwrap(),
        ],
    );
    assert_refused_with_estimate(code, &err);
    assert!(err.contains("8000000 ER1 robots × 8 neighbours"), "{err}");
    assert!(
        err.contains("above the 17.2 GB this process may use"),
        "{err}"
    );
    assert!(!o.exists(), "nothing written");
}

#[test]
fn the_documented_robot_limit_is_refused_when_the_memory_budget_is_smaller() {
    let d = tmp("budget");
    let (code, err) = isoswarm(
        &[("ISOSWARM_MAX_MEMORY", "1G")],
        &[
            "run",
            "grasp",
            "--robots",
            "1000000",
            "--out",
            d.join("o").to_str().unwrap(),
        ],
    );
    assert_refused_with_estimate(code, &err);
    assert!(err.contains("the 1.1 GB this process may use"), "{err}");
}

#[test]
fn a_fit_under_a_raised_constraint_limit_is_refused_by_its_estimate() {
    let d = tmp("fit");
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/models/shapes/P.toml"))
            .unwrap()
            .replace("on_curve = 63", "on_curve = 20000")
            .replace("refine = 20", "refine = 0");
    let shape = d.join("big.toml");
    std::fs::write(&shape, text).unwrap();
    let (code, err) = isoswarm(
        &[
            ("ISOSWARM_MAX_CONSTRAINTS", "100000"),
            ("ISOSWARM_MAX_MEMORY", "1G"),
        ],
        &["shape", shape.to_str().unwrap()],
    );
    assert_eq!(code, Some(1), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(
        err.contains("a fit of 20017 constraints would need an estimated 6.5 GB"),
        "{err}"
    );
}

#[test]
fn an_unreadable_memory_budget_is_named() {
    let (code, err) = isoswarm(
        &[("ISOSWARM_MAX_MEMORY", "lots")],
        &["run", "grasp", "--duration", "0.1"],
    );
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("ISOSWARM_MAX_MEMORY = \"lots\""), "{err}");
}
