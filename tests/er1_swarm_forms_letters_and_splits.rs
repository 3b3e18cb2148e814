//! End to end with physical ER1 robots (rapier world, wheel contact, collisions): the swarm
//! forms every letter of the GRASP scenario and LUIZ, and in the ER1 experiment the group
//! splits onto the two ellipses with no command to any robot (the paper's Fig. 5, 7 and 10).
use std::process::Command;

fn run(args: &[&str], dir: &std::path::Path) -> serde_json::Value {
    let out = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args(args)
        .args(["--out", dir.to_str().unwrap()])
        .output()
        .expect("run isoswarm");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap()
}

#[test]
fn er1_robots_form_every_letter_of_grasp() {
    let dir = std::env::temp_dir().join(format!("isoswarm-er1-grasp-{}", std::process::id()));
    let s = run(&["run", "grasp", "--seed", "3"], &dir);
    let phases = s["phases"].as_array().unwrap();
    let names: Vec<&str> = phases
        .iter()
        .map(|p| p["shape"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["G", "R", "A", "S", "P"]);
    for p in phases {
        let frac = p["fraction_within_delta"].as_f64().unwrap();
        let conv = p["convergence_time_s"].as_f64();
        assert!(
            frac >= 0.95 && conv.is_some_and(|t| t <= 60.0),
            "{}: {:.1}% of 55 ER1s within δ, converged {conv:?}",
            p["shape"],
            100.0 * frac
        );
    }
    assert!(dir.join("trace.mcap").exists() && dir.join("01_G.png").exists());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn eighty_er1_robots_form_luiz_within_a_minute() {
    let dir = std::env::temp_dir().join(format!("isoswarm-er1-luiz-{}", std::process::id()));
    let s = run(&["run", "luiz", "--seed", "2"], &dir);
    let p = &s["phases"][0];
    let frac = p["fraction_within_delta"].as_f64().unwrap();
    let conv = p["convergence_time_s"].as_f64();
    assert!(
        frac >= 0.95 && conv.is_some_and(|t| t <= 60.0),
        "{:.1}% of 80 ER1s within δ of LUIZ, converged {conv:?}",
        100.0 * frac
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn er1_group_splits_onto_two_ellipses() {
    let dir = std::env::temp_dir().join(format!("isoswarm-er1-split-{}", std::process::id()));
    let s = run(&["run", "er1_split"], &dir);
    let one = &s["phases"][0];
    assert_eq!(
        one["robots_per_contour"],
        serde_json::json!([6]),
        "all six on the first ellipse"
    );
    let two = s["phases"][1]["robots_per_contour"].as_array().unwrap();
    assert_eq!(two.len(), 2, "the second function has two contours");
    for (i, c) in two.iter().enumerate() {
        assert!(
            c.as_u64().unwrap() >= 2,
            "contour {i} holds {c} robots: no split"
        );
    }
    // The trace renders as an animation.
    let gif = dir.join("split.gif");
    let out = Command::new(env!("CARGO_BIN_EXE_isoswarm"))
        .args([
            "render",
            dir.join("trace.mcap").to_str().unwrap(),
            "--out",
            gif.to_str().unwrap(),
            "--width",
            "240",
        ])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let mut decoder = gif::DecodeOptions::new();
    decoder.set_color_output(gif::ColorOutput::RGBA);
    let mut d = decoder
        .read_info(std::fs::File::open(&gif).unwrap())
        .unwrap();
    assert_eq!(d.width(), 240);
    let mut frames = 0;
    while let Some(f) = d.read_next_frame().unwrap() {
        assert!(f.left + f.width <= 240 && f.top + f.height <= d.height());
        frames += 1;
    }
    assert!(frames >= 100, "{frames} frames");
    std::fs::remove_dir_all(&dir).ok();
}
