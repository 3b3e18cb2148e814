//! Memory under load: a run of many controller steps keeps its resident memory flat once warm
//! (within 5% of what it held after the warm-up), and reading, replaying and rendering a
//! trace take memory that does not grow with the trace's length (a trace ten times as long
//! peaks within a few MB of the short one's).
//!
//! Sized for CI; `ISOSWARM_LONG_FAULTS=1` runs 10⁶ controller steps and traces of 600 s and
//! 6,000 s, and prints the figures.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

use isoswarm_core::scenario::{Overrides, Scenario};
use isoswarm_run::{Coupled, with_runner};

/// The tests measure this process's memory: one at a time.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn long() -> bool {
    std::env::var("ISOSWARM_LONG_FAULTS").is_ok_and(|v| v == "1")
}

/// A `/proc/<pid>/status` field in kB.
fn status_kb(pid: &str, field: &str) -> Option<u64> {
    let text = std::fs::read_to_string(format!("/proc/{pid}/status")).ok()?;
    let line = text.lines().find(|l| l.starts_with(field))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

#[test]
fn many_controller_steps_keep_resident_memory_flat() {
    let _alone = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let steps: u64 = if long() { 1_000_000 } else { 60_000 };
    let warm_up = steps / 10;
    let mut s = Scenario::load("grasp_point_mass").unwrap();
    s.apply(&Overrides {
        robots: Some(12),
        duration: Some(steps as f64 * 0.1 + 10.0),
        seed: Some(3),
    })
    .unwrap();
    let (mut coupled, _) = Coupled::new(&s).unwrap();
    let mut after_warm_up = 0;
    let mut highest = 0;
    with_runner!(&mut coupled, r => {
        for k in 1..=steps {
            r.step().unwrap();
            if k.is_multiple_of(5_000) || k == warm_up {
                let rss = status_kb("self", "VmRSS:").expect("VmRSS");
                if k == warm_up {
                    after_warm_up = rss;
                }
                if k > warm_up {
                    highest = highest.max(rss);
                }
            }
        }
    });
    eprintln!(
        "{steps} controller steps: resident {after_warm_up} kB after {warm_up} steps, at most {highest} kB after ({:+.2}%)",
        100.0 * (highest as f64 / after_warm_up as f64 - 1.0)
    );
    assert!(after_warm_up > 0);
    assert!(
        highest as f64 <= after_warm_up as f64 * 1.05,
        "resident memory grew from {after_warm_up} kB to {highest} kB"
    );
}

fn isoswarm() -> Command {
    Command::new(env!("CARGO_BIN_EXE_isoswarm"))
}

/// Runs `cmd` and returns its peak resident memory (kB), read from `/proc` while it runs
/// (VmHWM only grows, so the last reading is within a poll of the peak).
fn peak_kb(mut cmd: Command) -> u64 {
    let mut child = cmd
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let pid = child.id().to_string();
    let mut peak = 0;
    loop {
        if let Some(hwm) = status_kb(&pid, "VmHWM:") {
            peak = peak.max(hwm);
        }
        if child.try_wait().unwrap().is_some() {
            break;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
    let out = child.wait_with_output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    peak
}

fn trace_of(dir: &Path, seconds: u32) -> PathBuf {
    let out = dir.join(format!("run{seconds}"));
    let st = isoswarm()
        .args(["run", "grasp_point_mass", "--robots", "12", "--duration"])
        .arg(seconds.to_string())
        .arg("--out")
        .arg(&out)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .unwrap();
    assert!(st.success());
    out.join("trace.mcap")
}

#[test]
fn reading_replaying_and_rendering_a_trace_take_memory_that_does_not_grow_with_its_length() {
    let _alone = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let dir = std::env::temp_dir().join(format!("isoswarm-memory-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let (short_s, long_s) = if long() { (600, 6000) } else { (120, 1200) };
    let short = trace_of(&dir, short_s);
    let long_trace = trace_of(&dir, long_s);
    let mb = |p: &Path| std::fs::metadata(p).unwrap().len() as f64 / 1e6;
    // In-process reading: every controller record streamed through, memory sampled.
    let mut read_rss = Vec::new();
    for trace in [&short, &long_trace] {
        let mut reader = isoswarm_trace::read::TraceReader::open(trace).unwrap();
        let mut n = 0u64;
        let mut highest = 0;
        for rec in reader.controller_records() {
            rec.unwrap();
            n += 1;
            if n.is_multiple_of(500) {
                highest = highest.max(status_kb("self", "VmRSS:").unwrap());
            }
        }
        read_rss.push((n, highest));
    }
    let replay = |t: &Path| {
        let mut c = isoswarm();
        c.arg("replay").arg(t);
        peak_kb(c)
    };
    let render = |t: &Path, out: &str| {
        let mut c = isoswarm();
        c.arg("render")
            .arg(t)
            .arg("--out")
            .arg(dir.join(out))
            .args(["--width", "240"]);
        peak_kb(c)
    };
    let (replay_short, replay_long) = (replay(&short), replay(&long_trace));
    let (render_short, render_long) = (render(&short, "s.gif"), render(&long_trace, "l.gif"));
    eprintln!(
        "traces of {short_s} s ({:.1} MB) and {long_s} s ({:.1} MB): reading {} and {} steps at most {} and {} kB resident; \
         replay peaks {replay_short} and {replay_long} kB; render peaks {render_short} and {render_long} kB",
        mb(&short),
        mb(&long_trace),
        read_rss[0].0,
        read_rss[1].0,
        read_rss[0].1,
        read_rss[1].1,
    );
    // Ten times the trace: at most 8 MB more (allocator noise, one chunk's buffers), where
    // holding the trace would add its whole size several times over.
    let slack = 8 * 1024;
    assert!(read_rss[1].1 <= read_rss[0].1 + slack, "{read_rss:?}");
    assert!(
        replay_long <= replay_short + slack,
        "replay: {replay_short} → {replay_long} kB"
    );
    assert!(
        render_long <= render_short + slack,
        "render: {render_short} → {render_long} kB"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
