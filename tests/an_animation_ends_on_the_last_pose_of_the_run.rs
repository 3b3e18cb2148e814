//! `isoswarm render` draws a frame every `--every` seconds of the recorded run and one more at
//! its last pose, whatever the scenario file's own duration (the run's overrides hold), and
//! the GIF stays under 0.09 bytes per pixel per frame.

use std::process::Command;

#[test]
fn an_animation_ends_on_the_last_pose_of_the_run() {
    let dir = std::env::temp_dir().join(format!("isoswarm-render-end-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let bin = env!("CARGO_BIN_EXE_isoswarm");
    let run = Command::new(bin)
        .args([
            "run",
            "er1_split",
            "--duration",
            "4.05",
            "--robots",
            "12",
            "--out",
        ])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let gif = dir.join("a.gif");
    let out = Command::new(bin)
        .arg("render")
        .arg(dir.join("trace.mcap"))
        .args(["--every", "1.5", "--width", "320", "--fps", "5", "--out"])
        .arg(&gif)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Frames at 0, 1.5 and 3 s, and the run's last pose at 4 s.
    let said = String::from_utf8_lossy(&out.stdout);
    assert!(said.contains("(4 frames)"), "{said}");
    let bytes = std::fs::read(&gif).unwrap();
    let mut d = gif::DecodeOptions::new().read_info(&bytes[..]).unwrap();
    let (w, h) = (d.width() as usize, d.height() as usize);
    assert_eq!(w, 320);
    let mut frames = 0;
    while let Some(f) = d.read_next_frame().unwrap() {
        assert_eq!(f.delay, 20, "--fps 5");
        frames += 1;
    }
    assert_eq!(frames, 4);
    assert!(
        (bytes.len() as f64) < 0.09 * (w * h * frames) as f64,
        "{} bytes",
        bytes.len()
    );
    std::fs::remove_dir_all(&dir).ok();
}
