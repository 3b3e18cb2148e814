//! The coupled `grasp` run with N robots for a given number of controller steps, for profiling
//! (`perf record -g`) and A/B runs of rapier's integration parameters:
//!
//! `cargo run --release -p isoswarm-world --example coupled_step -- 10000 60` prints the
//! real-time factor and the runner's time split. With `B_ITERS=2` (or `B_PGS`, `B_STAB`,
//! `B_CCD`, `B_RECYCLE`, and `A_…` alike) it steps two copies of the run, A and B, in lockstep,
//! one macro step each in turn, and prints both: on a shared, noisy machine the pairing keeps
//! the comparison fair. `A_PAR_MIN=1000000000 B_PAR_MIN=0` compares the world step's per-robot
//! work serial (A) and spread over rayon's pool (B); see `PhysicsWorld::set_parallel_min_slots`.
//! `A_SPLIT=1000000000` keeps A in one rapier world while B splits in two regions; see
//! `PhysicsWorld::set_split_min_robots`.

use std::time::Instant;

use isoswarm_core::sim::Runner;
use isoswarm_world::Er1Plant;

fn runner(n: usize, prefix: &str) -> (Runner<Er1Plant>, bool) {
    let mut s = isoswarm_core::scenario::Scenario::builtin("grasp").unwrap();
    s.set_robot_count(n);
    let (mut runner, _) = isoswarm_world::er1_runner(&s).unwrap();
    let mut ip = *runner.plant.world.integration_parameters();
    let env = |k: &str| {
        std::env::var(format!("{prefix}{k}"))
            .ok()
            .map(|v| v.parse::<usize>().expect(k))
    };
    let mut any = false;
    if let Some(v) = env("ITERS") {
        ip.num_solver_iterations = v;
        any = true;
    }
    if let Some(v) = env("PGS") {
        ip.num_internal_pgs_iterations = v;
        any = true;
    }
    if let Some(v) = env("STAB") {
        ip.num_internal_stabilization_iterations = v;
        any = true;
    }
    if let Some(v) = env("CCD") {
        ip.max_ccd_substeps = v;
        any = true;
    }
    if let Some(v) = env("RECYCLE") {
        ip.contact_recycling = v != 0;
        any = true;
    }
    runner.plant.world.set_integration_parameters(ip);
    if let Some(v) = env("SPLIT") {
        runner.plant.world.set_split_min_robots(v);
        any = true;
    }
    if let Some(v) = env("PAR_MIN") {
        runner.plant.world.set_parallel_min_slots(v);
        any = true;
    }
    for _ in 0..10 {
        runner.step().unwrap();
    }
    (runner, any)
}

fn split(
    name: &str,
    r: &Runner<Er1Plant>,
    before: isoswarm_core::sim::StepTimings,
    wall: f64,
    sim: f64,
) {
    let after = *r.timings();
    let per = |a: f64, b: f64| 1e3 * (a - b) / sim;
    println!(
        "{name}: real-time factor {:.1}; per simulated second: physics {:.1} ms, sensing {:.1} ms, \
         controller {:.1} ms, metrics {:.1} ms",
        sim / wall,
        per(after.physics_s, before.physics_s),
        per(after.sense_s, before.sense_s),
        per(after.control_s, before.control_s),
        per(after.metrics_s, before.metrics_s),
    );
}

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().map_or(1000, |a| a.parse().expect("N"));
    let steps: usize = args.next().map_or(100, |a| a.parse().expect("steps"));
    let (mut a, _) = runner(n, "A_");
    let (mut b, paired) = runner(n, "B_");
    let runners: Vec<&mut Runner<Er1Plant>> = if paired {
        vec![&mut a, &mut b]
    } else {
        vec![&mut a]
    };
    let mut runners = runners;
    let before: Vec<_> = runners.iter().map(|r| *r.timings()).collect();
    let mut wall = vec![0.0; runners.len()];
    // Physics B/A of each macro step pair: its median shrugs off a burst of the machine's noise
    // that lands on one side only, where the ratio of the sums does not.
    let mut ratios = Vec::with_capacity(steps);
    let mut body = || {
        for _ in 0..steps {
            let mut physics = [0.0; 2];
            for (k, r) in runners.iter_mut().enumerate() {
                let (t0, p0) = (Instant::now(), r.timings().physics_s);
                r.step().unwrap();
                wall[k] += t0.elapsed().as_secs_f64();
                physics[k] = r.timings().physics_s - p0;
            }
            ratios.push(physics[1] / physics[0]);
        }
    };
    // IN_POOL=1: the loop on a pool thread, as `isoswarm run` steps it (see `on_pool`).
    if std::env::var_os("IN_POOL").is_some() {
        isoswarm_core::sim::on_pool(body);
    } else {
        body();
    }
    let sim = steps as f64 * runners[0].settings.control_dt;
    for (k, r) in runners.iter().enumerate() {
        split(
            &format!("N = {n} {}", ["A", "B"][k]),
            r,
            before[k],
            wall[k],
            sim,
        );
    }
    if paired {
        let (pa, pb) = (
            runners[0].timings().physics_s - before[0].physics_s,
            runners[1].timings().physics_s - before[1].physics_s,
        );
        let (ta, tb) = (
            runners[0].plant.world.true_poses(),
            runners[1].plant.world.true_poses(),
        );
        let diff =
            ta.x.iter()
                .zip(&tb.x)
                .chain(ta.y.iter().zip(&tb.y))
                .map(|(p, q)| (p - q).abs())
                .fold(0.0, f64::max);
        ratios.sort_by(f64::total_cmp);
        let q = |f: f64| ratios[((ratios.len() - 1) as f64 * f).round() as usize];
        println!(
            "physics B/A = {:.3} (per macro step: median {:.3}, quartiles {:.3}–{:.3}); \
             largest position difference B − A {diff:.3e} m",
            pb / pa,
            q(0.5),
            q(0.25),
            q(0.75),
        );
    }
}
