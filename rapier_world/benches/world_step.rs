//! The physics of the runs users make, beside rapier alone on the same states: the full
//! `grasp` run as shipped, with 1,000 robots over its first 60 s and with 10,000 over 30 s
//! (sensing, controller at 10 Hz, six physics steps at 60 Hz, metrics), crowding onto the
//! letters included; and one physics step plus sensing for N ER1 robots on a 1 m grid, all
//! driving.
//!
//! `cargo bench -p isoswarm-world --bench world_step -- nomatch` prints, for each run, its
//! real-time factor, the world's physics as a ratio to rapier alone stepping copies of the
//! run's states sampled every simulated second in the same invocation, and where the world's
//! physics goes (rapier's step, the wheel model's passes, the writes into rapier, a split
//! world's regions); at 1,000 robots and more, the same run kept in one region beside it. Add
//! `--features parallel` for rapier's multi-threaded pipeline; drop `nomatch` for criterion's
//! own figures of the grid step.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use isoswarm_core::{SensorFrame, WheelSpeeds};
use isoswarm_world::{Arena, PhysicsWorld, RobotPose, SensingParams, WorldConfig};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// N robots on a square grid 1 m apart (footprints 0.45 × 0.40 m: no overlap at the start),
/// random headings, each driving its own circle (rim speeds 0.2–0.5 m/s), so robots bump
/// into their neighbours but the crowd keeps its density. Warmed up for 30 steps. With
/// `whole`, the world never splits in two regions (`PhysicsWorld::set_split_min_robots`).
fn world(n: usize, whole: bool) -> (PhysicsWorld, SensorFrame) {
    let side = (n as f64).sqrt().ceil() as usize;
    let half = 0.5 * side as f64 + 1.0;
    let config = WorldConfig {
        arena: Arena::square(half),
        sensing: SensingParams {
            range: 2.0,
            max_neighbours: 8,
            noise_std: 0.01,
            dropout: 0.05,
        },
        ..WorldConfig::default()
    };
    let mut world = PhysicsWorld::new(config).unwrap();
    if whole {
        world.set_split_min_robots(usize::MAX);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(42);
    for i in 0..n {
        let (gx, gy) = ((i % side) as f64, (i / side) as f64);
        let pose = RobotPose::new(
            -half + 1.5 + gx,
            -half + 1.5 + gy,
            rng.random_range(-3.1..3.1),
        );
        let id = world.add_robot(pose).unwrap();
        let cmd = WheelSpeeds {
            left: rng.random_range(0.2..0.5),
            right: rng.random_range(0.2..0.5),
        };
        world.set_wheel_speeds(id, cmd).unwrap();
    }
    let frame = SensorFrame::new(world.slot_count(), 8);
    for _ in 0..30 {
        world.step().unwrap();
    }
    (world, frame)
}

fn report(n: usize) {
    let (mut w, mut frame) = world(n, false);
    let steps = 120;
    let t0 = Instant::now();
    for _ in 0..steps {
        w.step().unwrap();
    }
    let step_ms = t0.elapsed().as_secs_f64() * 1e3 / steps as f64;
    let t0 = Instant::now();
    for _ in 0..steps {
        w.sense(&mut frame);
    }
    let sense_ms = t0.elapsed().as_secs_f64() * 1e3 / steps as f64;
    let total = step_ms + sense_ms;
    let split = w.cut().map(|(axis, at)| {
        format!(
            "; split in two regions at {} = {at:.1} m, {} ghosts",
            ["x", "y"][axis],
            w.ghost_count()
        )
    });
    // Baselines on the same crowd kept in one region: its whole step, rapier alone, and
    // rapier with every body touched through `get_mut` (what setting wheel velocities costs
    // in rapier's change tracking). Rapier alone is timed on the crowd as it starts (see
    // `RapierAlone`).
    let (mut w, _) = world(n, true);
    let t0 = Instant::now();
    for _ in 0..steps {
        w.step().unwrap();
    }
    let whole_ms = t0.elapsed().as_secs_f64() * 1e3 / steps as f64;
    let mut alone = RapierAlone::new(n);
    let rapier_ms = (0..steps).map(|_| alone.step_ms()).sum::<f64>() / steps as f64;
    let handles: Vec<_> = alone
        .world
        .robot_ids()
        .map(|id| alone.world.body_handle(id).unwrap())
        .collect();
    let touched_ms = (0..steps)
        .map(|_| {
            alone.rewind_if_due();
            let t0 = Instant::now();
            let r = &mut alone.world.regions_mut()[0];
            for &h in &handles {
                let _ = r.bodies.get_mut(h);
            }
            alone.step();
            t0.elapsed().as_secs_f64() * 1e3
        })
        .sum::<f64>()
        / steps as f64;
    let mean_neighbours = frame.neighbour_count.iter().map(|&c| c as f64).sum::<f64>() / n as f64;
    println!(
        "N = {n:>6}: step {step_ms:8.3} ms + sense {sense_ms:7.3} ms = {total:8.3} ms per step; \
         real-time factor at 60 Hz {:7.1}; {mean_neighbours:.1} neighbours per robot{}",
        (1000.0 / 60.0) / total,
        split.clone().unwrap_or_default()
    );
    if split.is_some() {
        println!("           the same crowd in one region: step {whole_ms:8.3} ms");
    }
    println!(
        "           rapier step alone {rapier_ms:8.3} ms; with every body touched by get_mut {touched_ms:8.3} ms"
    );
    if n == 10_000 {
        // What splitting the world into two regions, each its own rapier pipeline on its own
        // core, could reach at best: two independent 5,000-body crowds stepped side by side
        // (no bodies crossing between them, no halo), timed in rounds alternating with the
        // one 10,000-body pipeline so both see the same machine. Not with rapier's `parallel`
        // feature: each of its steps blocks a pool thread on its deferred BVH task, so two
        // steps side by side on a two-thread pool wait for each other forever.
        if cfg!(feature = "parallel") {
            return;
        }
        let (mut a, mut b) = (RapierAlone::new(n / 2), RapierAlone::new(n / 2));
        let (mut one, mut two) = (Vec::new(), Vec::new());
        for _ in 0..5 {
            one.push((0..24).map(|_| alone.step_ms()).sum::<f64>() / 24.0);
            let mut ms = 0.0;
            for _ in 0..24 {
                a.rewind_if_due();
                b.rewind_if_due();
                let t0 = Instant::now();
                rayon::join(|| a.step(), || b.step());
                ms += t0.elapsed().as_secs_f64() * 1e3;
            }
            two.push(ms / 24.0);
        }
        let median = |v: &mut Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        let (one, two) = (median(&mut one), median(&mut two));
        println!(
            "           rapier alone, two 5,000-body crowds side by side on two threads: {two:.2} ms \
             against {one:.2} ms for one of 10,000 ({:.2}x; what a two-region world could reach at best)",
            one / two
        );
    }
}

/// The full run of the shipped `grasp` scenario with `robots` robots (start region and arena
/// grown to keep its density; `None`: as shipped) over its first `seconds` simulated seconds,
/// crowding onto the letters included. From `SPLIT_MIN_ROBOTS` robots on, the same run kept in
/// one rapier world is stepped too, macro step by macro step in turn with the split one, so both
/// see the same machine: what the two regions buy. Every simulated second, rapier alone steps a
/// copy of each run's state (between macro steps, untimed by the run): the ratio of the world's
/// physics to it is our share of a physics step, whatever the machine's speed.
fn report_run(robots: Option<usize>, seconds: f64) {
    let mut s = isoswarm_core::scenario::Scenario::builtin("grasp").unwrap();
    if let Some(n) = robots {
        s.set_robot_count(n);
    }
    let n = *s.robots.count.get_ref();
    let variants: &[bool] = if n >= isoswarm_world::SPLIT_MIN_ROBOTS {
        &[false, true]
    } else {
        &[false]
    };
    struct Run {
        runner: isoswarm_core::sim::Runner<isoswarm_world::Er1Plant>,
        wall: f64,
        alone_ms: Vec<f64>,
    }
    let mut runs: Vec<Run> = variants
        .iter()
        .map(|&whole| {
            let (mut runner, _) = isoswarm_world::er1_runner(&s).unwrap();
            if whole {
                runner.plant.world.set_split_min_robots(usize::MAX);
            }
            Run {
                runner,
                wall: 0.0,
                alone_ms: Vec::new(),
            }
        })
        .collect();
    let control_dt = runs[0].runner.settings.control_dt;
    let steps = (seconds / control_dt).round() as usize;
    let per_second = (1.0 / control_dt).round() as usize;
    // Stepped on a pool thread, as `isoswarm run` steps it (see `sim::on_pool`).
    isoswarm_core::sim::on_pool(|| {
        for k in 0..steps {
            for run in runs.iter_mut() {
                let t0 = Instant::now();
                run.runner.step().unwrap();
                run.wall += t0.elapsed().as_secs_f64();
                if k % per_second == per_second / 2 {
                    run.alone_ms.push(rapier_alone_ms(&run.runner.plant.world));
                }
            }
        }
    });
    let physics_hz = 1.0 / runs[0].runner.plant.world.dt();
    let label = match robots {
        Some(n) => format!("grasp with {n} robots, {seconds:.0} s"),
        None => format!("grasp as shipped ({n} robots), {seconds:.0} s"),
    };
    let mut physics = Vec::new();
    for run in &runs {
        let sim = steps as f64 * control_dt;
        let world = &run.runner.plant.world;
        let t = *world.timings();
        let per = |x: f64| 1e3 * x / (world.time());
        let alone = physics_hz * run.alone_ms.iter().sum::<f64>() / run.alone_ms.len() as f64;
        let regions = match world.cut() {
            Some(_) => format!(
                ", two regions ({:?} robots, {} ghosts at the end)",
                world.robots_per_region(),
                world.ghost_count()
            ),
            None if n >= isoswarm_world::SPLIT_MIN_ROBOTS => ", kept in one region".into(),
            None => String::new(),
        };
        let total = per(t.total_s);
        physics.push(total);
        println!(
            "{label}{regions}: real-time factor {:.1}; physics {total:.1} ms per simulated second, \
             rapier alone on the run's states {alone:.1} ms: the world's physics is {:.2}x rapier alone",
            sim / run.wall,
            total / alone,
        );
        println!(
            "           the physics per simulated second: rapier's step {:.1} ms ({:+.1} ms over rapier alone: its work for the bodies \
             the world wrote), wheel model passes {:.1} ms, writes into rapier {:.1} ms, regions (ghosts, hand-overs) {:.1} ms",
            per(t.rapier_s),
            per(t.rapier_s) - alone,
            per(t.robots_s),
            per(t.writes_s),
            per(t.regions_s),
        );
    }
    if let [split, whole] = physics[..] {
        println!(
            "           two regions against one on the same run: physics {split:.1} against {whole:.1} ms per simulated second ({:.2}x)",
            whole / split
        );
    }
}

/// Rapier alone stepping a copy of `world` (its regions side by side when split, as the world
/// steps them), without wheel model, odometry, ghosts or any pass of the world's own: what a
/// physics step of that state costs rapier. A step first, untimed: the first step after a
/// restore rebuilds rapier's caches that a snapshot does not keep; then the mean of two steps
/// (ms), which coast too little to change the contacts.
fn rapier_alone_ms(world: &PhysicsWorld) -> f64 {
    let mut copy = PhysicsWorld::from_snapshot(&world.snapshot()).unwrap();
    let step = |copy: &mut PhysicsWorld| match copy.regions_mut() {
        // Not side by side under rapier's `parallel` feature (see the two-crowd probe).
        [a, b] if !cfg!(feature = "parallel") => {
            rayon::join(|| a.step(), || b.step());
        }
        regions => regions.iter_mut().for_each(|r| r.step()),
    };
    step(&mut copy);
    let t0 = Instant::now();
    step(&mut copy);
    step(&mut copy);
    t0.elapsed().as_secs_f64() * 1e3 / 2.0
}

/// Rapier alone stepping the bench's crowd of N robots kept in one region, read a step at a
/// time. Rolled back to the crowd as it starts (after
/// the warm-up) every 20 steps: rapier alone applies no floor friction, so the crowd would
/// coast and pile up into another state, each step dearer than the last (2.4× dearer after 120
/// steps, measured).
struct RapierAlone {
    world: PhysicsWorld,
    start: Vec<u8>,
    since_start: usize,
}

impl RapierAlone {
    fn new(n: usize) -> Self {
        let (world, _) = world(n, true);
        let start = world.snapshot();
        Self {
            world,
            start,
            since_start: 0,
        }
    }

    /// Rolls the crowd back to its start once it has taken 20 steps since (not to be timed).
    fn rewind_if_due(&mut self) {
        if self.since_start == 20 {
            self.world.restore(&self.start).unwrap();
            self.since_start = 0;
        }
    }

    /// One rapier step, untimed; call [`Self::rewind_if_due`] first.
    fn step(&mut self) {
        self.since_start += 1;
        self.world.regions_mut()[0].step();
    }

    /// Rewinds if due, then times one step (ms).
    fn step_ms(&mut self) -> f64 {
        self.rewind_if_due();
        let t0 = Instant::now();
        self.step();
        t0.elapsed().as_secs_f64() * 1e3
    }
}

fn bench(c: &mut Criterion) {
    for n in [100, 1_000, 10_000] {
        report(n);
    }
    report_run(None, 300.0);
    report_run(Some(1_000), 60.0);
    report_run(Some(10_000), 30.0);
    let mut group = c.benchmark_group("world");
    group.sample_size(20);
    for n in [100, 1_000, 10_000] {
        let (mut w, mut frame) = world(n, false);
        group.bench_with_input(BenchmarkId::new("step_and_sense", n), &n, |b, _| {
            b.iter(|| {
                w.step().unwrap();
                w.sense(black_box(&mut frame));
            })
        });
        let mut alone = RapierAlone::new(n);
        group.bench_with_input(BenchmarkId::new("rapier_step_only", n), &n, |b, _| {
            // The same bodies stepped by rapier alone, without wheel model, odometry or sensing.
            // Timed step by step, so the roll-backs stay out of the figure.
            b.iter_custom(|iters| {
                (0..iters)
                    .map(|_| Duration::from_secs_f64(alone.step_ms() * 1e-3))
                    .sum()
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
