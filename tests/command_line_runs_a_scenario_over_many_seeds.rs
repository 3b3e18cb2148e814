//! `isoswarm seeds`: a scenario over several seeds writes the per-phase table, the JSON and
//! the picture of the fraction within δ against time, with one row per seed.
use std::process::Command;

#[test]
fn command_line_runs_a_scenario_over_many_seeds() {
    let dir = std::env::temp_dir().join(format!("isoswarm-seeds-{}", std::process::id()));
    let out = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args([
            "seeds",
            "grasp_point_mass",
            "--seeds",
            "4..6",
            "--robots",
            "12",
            "--duration",
            "34",
            "--out",
            dir.to_str().unwrap(),
        ])
        .output()
        .expect("run isoswarm");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let table = std::fs::read_to_string(dir.join("table.md")).unwrap();
    assert!(table.contains("| G | 30 |"), "{table}");
    assert!(table.contains("| R | 4 |"), "{table}");
    for seed in ["| 4 |", "| 5 |", "| 6 |"] {
        assert!(table.contains(seed), "no row {seed}: {table}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("seeds.json")).unwrap()).unwrap();
    assert_eq!(json["seeds"], serde_json::json!([4, 5, 6]));
    let phases = json["phases"].as_array().unwrap();
    assert_eq!(phases.len(), 2, "G, then the first 4 s of R");
    assert_eq!(phases[0]["seeds"], 3);
    // Three seeds: each median count is one run's own count, an integer in the JSON too.
    let counts = phases[0]["median_robots_per_contour"].as_array().unwrap();
    assert!(
        !counts.is_empty() && counts.iter().all(|c| c.is_u64()),
        "{counts:?}"
    );
    // The phase ends are whole controller periods, never float noise.
    for r in json["runs"].as_array().unwrap() {
        let end = r["phases"][1]["end_s"].as_f64().unwrap();
        assert_eq!(end, 34.0, "{r}");
    }
    // The table's counts are the runs' own: converged seeds are those whose summary has a
    // convergence time.
    let runs = json["runs"].as_array().unwrap();
    let converged = runs
        .iter()
        .filter(|r| !r["phases"][0]["convergence_time_s"].is_null())
        .count();
    assert_eq!(phases[0]["converged"], converged);
    // Both spacing figures, pooled and along each contour, are medians of the runs' own.
    assert!(
        table.contains("median spacing CV along contours"),
        "{table}"
    );
    assert!(table.contains("median largest gap / spacing"), "{table}");
    for key in [
        "spacing_cv",
        "spacing_cv_along_contour",
        "largest_gap_ratio",
    ] {
        let mut v: Vec<f64> = runs
            .iter()
            .filter_map(|r| r["phases"][0][key].as_f64())
            .collect();
        v.sort_by(f64::total_cmp);
        assert_eq!(v.len(), 3, "{key} in every run");
        assert_eq!(
            phases[0][format!("median_{key}")].as_f64(),
            Some(v[1]),
            "{key}"
        );
    }
    let png = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(dir.join("fraction_within.png")).unwrap(),
    ))
    .read_info()
    .unwrap();
    // Two phases, two panels side by side; the vector twin beside it.
    assert_eq!((png.info().width, png.info().height), (2 * 460, 330));
    assert!(dir.join("fraction_within.svg").exists());
    std::fs::remove_dir_all(&dir).ok();
}
