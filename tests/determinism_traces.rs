//! Same scenario, same seed, same build: the same trace, message for message, whether the run
//! uses one thread or two, and every timestamp is simulated time.
//!
//! The decoded message payloads are compared byte for byte (not the file bytes, which depend on
//! the zstd version). The parallel parts of a step (field evaluation, grid sampling) write each
//! robot's result to its own slot, so the thread count cannot change a value; rapier's
//! integration is sequential here. Both plants are covered: point masses and ER1s in rapier2d.

use std::path::Path;

use isoswarm_core::scenario::{RobotModel, Scenario};
use isoswarm_core::sim::point_mass_runner;
use isoswarm_trace::record::{self, RecordOptions, Recorder, RecordingMeta, RobotGlyph, topics};

/// Records `s` to `path` as `isoswarm run` does.
fn record_scenario(s: &Scenario, path: &Path) {
    fn go<P: isoswarm_core::sim::Plant>(
        mut runner: isoswarm_core::sim::Runner<P>,
        s: &Scenario,
        path: &Path,
    ) {
        let meta = RecordingMeta::from_scenario(s, &runner.controller, RobotGlyph::for_scenario(s));
        let mut rec = Recorder::create(
            path,
            &meta,
            RecordOptions::from_scenario(s),
            &runner.controller,
        )
        .expect("create");
        record::run_recorded(
            &mut runner,
            &mut rec,
            s.duration_s(),
            &Default::default(),
            |_, _| {},
        )
        .expect("run");
        rec.finish().expect("finish");
    }
    match s.robots.model {
        RobotModel::PointMass => go(point_mass_runner(s).expect("runner").0, s, path),
        RobotModel::Er1 => go(
            isoswarm_world::er1_runner_with(s, isoswarm_world::Er1Params::default())
                .expect("runner")
                .0,
            s,
            path,
        ),
    }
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
fn run_with_threads(s: &Scenario, threads: usize, path: &Path) -> Vec<Msg> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool")
        .install(|| record_scenario(s, path));
    messages(path)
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
    s.duration = toml::Spanned::new(0..0, duration);
    if let Some(n) = robots {
        // As `isoswarm run --robots`: grow the start region and arena to keep the density.
        let k = (n as f64 / s.robot_count() as f64).sqrt().max(1.0);
        s.robots.count = toml::Spanned::new(0..0, n);
        let grow = |b: &mut isoswarm_core::contour::Bounds| {
            let (cx, cy) = (0.5 * (b.min_x + b.max_x), 0.5 * (b.min_y + b.max_y));
            let (hw, hh) = (0.5 * k * b.width(), 0.5 * k * b.height());
            *b = isoswarm_core::contour::Bounds {
                min_x: cx - hw,
                min_y: cy - hh,
                max_x: cx + hw,
                max_y: cy + hh,
            };
        };
        if let isoswarm_core::pointmass::InitialDistribution::Uniform { region, .. } =
            &mut s.robots.initial
        {
            grow(region);
        }
        grow(&mut s.arena);
    }
    let dir = std::env::temp_dir().join(format!(
        "isoswarm-determinism-{}-{name}-{}",
        std::process::id(),
        robots.unwrap_or(0)
    ));
    std::fs::create_dir_all(&dir).expect("tmp");
    let one = run_with_threads(&s, 1, &dir.join("one.mcap"));
    let two = run_with_threads(&s, 2, &dir.join("two.mcap"));
    let again = run_with_threads(&s, 2, &dir.join("again.mcap"));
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
