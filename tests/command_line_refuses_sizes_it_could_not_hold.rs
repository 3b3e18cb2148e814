//! Robot counts no run could hold are refused by the command line in one line naming the
//! value, the limit and the flag, with exit code 1 and nothing written.

use std::path::PathBuf;
use std::process::Command;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-sizes-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn isoswarm(args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn an_fmu_for_a_billion_robots_is_refused_before_it_is_built() {
    let d = tmp("fmu");
    let fmu = d.join("big.fmu");
    let (code, err) = isoswarm(&[
        "fmu",
        "--robots",
        "1000000000",
        "--out",
        fmu.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("robots 1000000000 is above the limit"),
        "{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(!fmu.exists());
}

#[test]
fn a_run_of_a_hundred_billion_robots_is_refused_naming_the_flag() {
    let d = tmp("run");
    let (code, err) = isoswarm(&[
        "run",
        "grasp",
        "--robots",
        "99999999999",
        "--out",
        d.join("out").to_str().unwrap(),
    ]);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("--robots") && err.contains("99999999999"),
        "{err}"
    );
    assert!(!d.join("out").exists());
}

#[test]
fn the_robot_limit_is_set_from_the_environment_and_a_bad_setting_is_named() {
    let run = |limit: &str| {
        let d = tmp(&format!("env-{}", limit.len()));
        let out = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
            .args(["run", "grasp", "--duration", "0.1", "--out"])
            .arg(d.join("out"))
            .env("ISOSWARM_MAX_ROBOTS", limit)
            .output()
            .unwrap();
        (
            out.status.code(),
            String::from_utf8_lossy(&out.stderr).into_owned(),
        )
    };
    let (code, err) = run("10");
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("55 is above the limit of 10 robots (ISOSWARM_MAX_ROBOTS"),
        "{err}"
    );
    let (code, err) = run("lots");
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("ISOSWARM_MAX_ROBOTS = \"lots\""), "{err}");
}
