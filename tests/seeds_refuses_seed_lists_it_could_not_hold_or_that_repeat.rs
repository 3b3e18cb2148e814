//! `isoswarm seeds` counts its seeds before listing them (a range of 10¹² is one line, not an
//! 8 TB allocation) and refuses a seed given twice, as sweeps do.

use std::process::Command;

mod cli_support;
use cli_support::without_progress;

fn seeds(list: &str) -> (Option<i32>, String) {
    let d = std::env::temp_dir().join(format!("isoswarm-seedlist-{}", std::process::id()));
    let out = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args([
            "seeds",
            "grasp_point_mass",
            "--duration",
            "0.1",
            "--seeds",
            list,
        ])
        .arg("--out")
        .arg(&d)
        .output()
        .unwrap();
    assert!(!d.exists(), "nothing written for {list}");
    (out.status.code(), without_progress(&out.stderr))
}

#[test]
fn a_trillion_seeds_are_refused_naming_the_limit() {
    let (code, err) = seeds("1..1000000000000");
    assert_eq!(code, Some(1), "{err}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(
        err.contains("--seeds 1..1000000000000 makes 1000000000000 seeds")
            && err.contains(&isoswarm_core::limits::MAX_SEEDS.to_string()),
        "{err}"
    );
}

#[test]
fn a_seed_listed_twice_is_refused() {
    let (code, err) = seeds("1,1");
    assert_eq!(code, Some(1), "{err}");
    assert!(err.contains("seed 1 is listed twice"), "{err}");
}
