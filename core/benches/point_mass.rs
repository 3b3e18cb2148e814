//! A full point-mass step — field, neighbour search, control law, contacts and integration —
//! for N = 1,000, 10,000 and 100,000 robots, from a uniform start and gathered on the curve
//! (where the neighbour search has the most to do). The function has 93 centres, the
//! paper's LUIZ size. One step = sense + controller step + one plant step.
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use isoswarm_core::implicit::{Constraint, ImplicitFunction, Similarity};
use isoswarm_core::pointmass::{Bounds, InitialDistribution, PointMassParams, PointMassWorld};
use isoswarm_core::{ControllerParams, LibraryEntry, SwarmController};
use std::time::{Duration, Instant};

/// A wavy closed curve through 92 centres around a 10 m circle, plus one inside.
fn wavy() -> (ImplicitFunction, Vec<(f64, f64)>) {
    let m = 92;
    let pts: Vec<(f64, f64)> = (0..m)
        .map(|i| {
            let a = i as f64 / m as f64 * std::f64::consts::TAU;
            let r = 10.0 + (5.0 * a).sin();
            (r * a.cos(), r * a.sin())
        })
        .collect();
    let mut c: Vec<Constraint> = pts
        .iter()
        .map(|&(x, y)| Constraint::new(x, y, 0.0))
        .collect();
    c.push(Constraint::new(0.0, 0.0, -10.0));
    (ImplicitFunction::fit(&c).unwrap().0, pts)
}

struct Setup {
    world: PointMassWorld,
    ctrl: SwarmController,
}

fn setup(n: usize, gathered: bool) -> Setup {
    let (f, pts) = wavy();
    let perimeter: f64 = (0..pts.len())
        .map(|i| {
            let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
            (a.0 - b.0).hypot(a.1 - b.1)
        })
        .sum();
    // Density: a uniform start about one robot per m²; gathered robots 0.5 m apart along the
    // curve, the shape scaled to hold them.
    let (function, poses) = if gathered {
        let scale = 0.5 * n as f64 / perimeter;
        let t = Similarity {
            scale,
            ..Similarity::IDENTITY
        };
        let poses = (0..n)
            .map(|i| {
                let s = i as f64 / n as f64 * pts.len() as f64;
                let (k, fr) = (s.floor() as usize, s.fract());
                let (a, b) = (pts[k], pts[(k + 1) % pts.len()]);
                let (x, y) = t.apply(a.0 + fr * (b.0 - a.0), a.1 + fr * (b.1 - a.1));
                [x, y, 0.0]
            })
            .collect();
        (f.transformed(&t), poses)
    } else {
        let h = 0.5 * (n as f64).sqrt();
        let region = Bounds::square(h);
        let poses = InitialDistribution::Uniform {
            region,
            min_separation: 0.5,
        }
        .sample(n, 1)
        .unwrap();
        (
            f.transformed(&Similarity {
                scale: h / 12.0,
                ..Similarity::IDENTITY
            }),
            poses,
        )
    };
    let world = PointMassWorld::new(PointMassParams::default(), &poses);
    let library = vec![LibraryEntry {
        name: "wavy".into(),
        function,
    }];
    let ctrl = SwarmController::new(n, 8, ControllerParams::default(), library).unwrap();
    Setup { world, ctrl }
}

fn step(s: &mut Setup, range: f64) {
    s.world.sense(range, &mut s.ctrl.inputs);
    s.ctrl.step(0.1).unwrap();
    s.world.step(&s.ctrl.outputs.ax, &s.ctrl.outputs.ay, 0.1);
}

/// `iters` steps on a pool thread, as a simulation loop runs them (`sim::on_pool`), each from
/// the configuration the benchmark names: the robots' state is put back (untimed) before every
/// step, since thousands of steps would otherwise carry a uniform start onto the curve, and
/// crowd a curve too short for N robots into a dense pile that is neither configuration.
fn steps_on_pool(s: &mut Setup, start: &[Vec<f64>; 4], range: f64, iters: u64) -> Duration {
    isoswarm_core::sim::on_pool(|| {
        let mut total = Duration::ZERO;
        for _ in 0..iters {
            let w = &mut s.world;
            for (dst, src) in [&mut w.x, &mut w.y, &mut w.vx, &mut w.vy]
                .into_iter()
                .zip(start)
            {
                dst.copy_from_slice(src);
            }
            let t0 = Instant::now();
            step(s, range);
            total += t0.elapsed();
        }
        total
    })
}

/// The step time beside the plain scalar field loop over the same robots
/// ([`ImplicitFunction::eval_batch_reference`], one pass of the shape's function over every
/// robot), timed in rounds that alternate the two so both see the same machine: a shared
/// machine's speed drifts within a minute. Returns the medians of the step (ms), of the
/// scalar pass (ms) and of their ratio round by round.
fn interleaved(s: &mut Setup, start: &[Vec<f64>; 4], range: f64) -> [f64; 3] {
    let steps = (200_000 / s.world.x.len()).clamp(2, 20) as u64;
    let function = s.ctrl.function().clone();
    let (xs, ys) = (start[0].clone(), start[1].clone());
    let terms = (xs.len() * function.len()) as f64;
    let (mut step_ms, mut scalar_ms, mut ratio) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..21 {
        let r = 1e3 * terms / function.reference_rate(&xs, &ys, 1);
        let t = 1e3 * steps_on_pool(s, start, range, steps).as_secs_f64() / steps as f64;
        step_ms.push(t);
        scalar_ms.push(r);
        ratio.push(t / r);
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    [
        median(&mut step_ms),
        median(&mut scalar_ms),
        median(&mut ratio),
    ]
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("point_mass_step");
    g.sample_size(20);
    for &n in &[1_000usize, 10_000, 100_000] {
        for gathered in [false, true] {
            let mut s = setup(n, gathered);
            let range = s.ctrl.params().repulsion.range;
            for _ in 0..3 {
                step(&mut s, range); // warm-up: buffers reach their size
            }
            let w = &s.world;
            let start = [w.x.clone(), w.y.clone(), w.vx.clone(), w.vy.clone()];
            g.throughput(Throughput::Elements(n as u64));
            let label = if gathered { "gathered" } else { "uniform" };
            g.bench_with_input(BenchmarkId::new(label, n), &n, |b, _| {
                b.iter_custom(|iters| steps_on_pool(&mut s, &start, range, iters))
            });
            let [ms, scalar, ratio] = interleaved(&mut s, &start, range);
            println!(
                "point_mass_step/{label}/{n}: {ms:.3} ms per step; the plain scalar field loop \
                 over the same robots {scalar:.3} ms beside it; the step costs {ratio:.2}x that"
            );
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
