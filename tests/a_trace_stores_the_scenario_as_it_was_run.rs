//! The scenario a trace stores is the one that ran, every override applied: after `--robots`,
//! `--duration` and `--seed` it reads the new count, the grown start region and arena, the new
//! duration and seed, so `render` draws the frames it promises over the arena that was used.

use std::path::PathBuf;
use std::process::Command;

use isoswarm_core::pointmass::InitialDistribution;
use isoswarm_core::scenario::Scenario;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("isoswarm-effective-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn a_run_with_overrides_stores_the_overridden_scenario() {
    let d = tmp("overrides");
    let out = d.join("o");
    let run = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args([
            "run",
            "grasp_point_mass",
            "--robots",
            "220",
            "--duration",
            "2",
            "--seed",
            "7",
        ])
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let reader = isoswarm_trace::read::TraceReader::open(out.join("trace.mcap")).unwrap();
    let stored = Scenario::from_toml_str(&reader.meta().scenario_text, "stored").unwrap();
    let base = Scenario::builtin("grasp_point_mass").unwrap();
    assert_eq!(
        (stored.seed, stored.duration_s(), stored.robot_count()),
        (7, 2.0, 220)
    );
    // 4× the robots at the same density: twice the width.
    let (w, base_w) = (stored.arena.width(), base.arena.width());
    assert!((w - 2.0 * base_w).abs() < 1e-9, "{w} vs {base_w}");
    let (
        InitialDistribution::Uniform { region, .. },
        InitialDistribution::Uniform { region: r0, .. },
    ) = (&stored.robots.initial, &base.robots.initial)
    else {
        panic!("grasp_point_mass starts uniform")
    };
    assert!((region.width() - 2.0 * r0.width()).abs() < 1e-9);
    // Everything else as shipped.
    assert_eq!(stored.controller, base.controller);
    assert_eq!(stored.schedule.len(), base.schedule.len());
}

#[test]
fn a_run_without_overrides_stores_its_file_unchanged() {
    let s = Scenario::builtin("grasp").unwrap();
    assert_eq!(s.effective_text(), s.source_text);
}
