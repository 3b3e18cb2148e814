//! Same scenario, same seed, same build: the same trace, message for message, whether the run
//! uses one thread or two, and every timestamp is simulated time.
//!
//! The decoded message payloads are compared byte for byte (not the file bytes, which depend on
//! the zstd version). The parallel parts of a step (field evaluation, grid sampling) write each
//! robot's result to its own slot, so the thread count cannot change a value; rapier's
//! integration is sequential here. Both plants are covered: point masses and ER1s in rapier2d.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;

use isoswarm_core::scenario::{Overrides, Scenario};
use isoswarm_trace::record::topics;

/// Records `s` into `dir` as `isoswarm run` does; returns the trace's path.
fn record_scenario(s: &Scenario, dir: &Path) -> PathBuf {
    let stop = AtomicBool::new(false);
    isoswarm_run::run_in_folder(s, dir, &stop, |_| {})
        .expect("run")
        .trace_path
}

type Msg = (String, u64, u64, u32, Vec<u8>);

fn messages(path: &Path) -> Vec<Msg> {
    let bytes = std::fs::read(path).expect("read");
    mcap::MessageStream::new(&bytes)
        .expect("stream")
        .map(|m| {
            let m = m.expect("message");
            (
                m.channel.topic.clone(),
                m.log_time,
                m.publish_time,
                m.sequence,
                m.data.into_owned(),
            )
        })
        .collect()
}

/// Runs `s` in a rayon pool of `threads` threads and returns its messages.
fn run_with_threads(s: &Scenario, threads: usize, dir: &Path) -> Vec<Msg> {
    let path = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool")
        .install(|| record_scenario(s, dir));
    messages(&path)
}

fn assert_same(name: &str, what: &str, a: &[Msg], b: &[Msg]) {
    assert_eq!(a.len(), b.len(), "{name} {what}: message count");
    for (k, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            x == y,
            "{name} {what}: message {k} ({} at {} ns) differs",
            x.0,
            x.1
        );
    }
}

fn check(name: &str, duration: f64, robots: Option<usize>) {
    let mut s = Scenario::builtin(name).expect("scenario");
    // As `isoswarm run --robots`: more robots grow the start region and arena.
    s.apply(&Overrides {
        robots,
        duration: Some(duration),
        seed: None,
    })
    .expect("overrides");
    let dir = std::env::temp_dir().join(format!(
        "isoswarm-determinism-{}-{name}-{}",
        std::process::id(),
        robots.unwrap_or(0)
    ));
    std::fs::create_dir_all(&dir).expect("tmp");
    let one = run_with_threads(&s, 1, &dir.join("one"));
    let two = run_with_threads(&s, 2, &dir.join("two"));
    let again = run_with_threads(&s, 2, &dir.join("again"));
    assert_same(name, "1 vs 2 threads", &one, &two);
    assert_same(name, "run twice", &two, &again);

    // Timestamps are simulated time: controller step k is logged at k·dt, and nothing later
    // than the run's end (a wall-clock stamp would be ~1.7e18 ns).
    let dt = 1.0 / s.rates.controller_hz;
    let steps: Vec<u64> = one
        .iter()
        .filter(|m| m.0 == topics::INPUTS)
        .map(|m| m.1)
        .collect();
    assert_eq!(steps.len() as f64, (duration / dt).round());
    for (k, &ns) in steps.iter().enumerate() {
        assert_eq!(ns, (k as f64 * dt * 1e9).round() as u64, "step {k}");
    }
    let end = (duration * 1e9).round() as u64;
    assert!(one.iter().all(|m| m.1 <= end && m.1 == m.2));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn point_mass_runs_are_bit_identical_across_runs_and_thread_counts() {
    check("grasp_point_mass", 3.0, None);
}

/// Above 2048 robots the field evaluation and the point-mass sensing split the robots among
/// the pool's threads (core/src/implicit.rs `eval_batch_par`), so two threads really run in
/// parallel here.
#[test]
fn large_point_mass_runs_are_bit_identical_with_one_and_two_threads() {
    check("grasp_point_mass", 0.5, Some(3000));
}

#[test]
fn er1_runs_are_bit_identical_across_runs_and_thread_counts() {
    check("grasp", 2.0, Some(20));
}
