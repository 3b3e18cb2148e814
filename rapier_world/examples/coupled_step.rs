//! The coupled `grasp` run with N robots for a given number of controller steps, for profiling
//! (`perf record -g`): `cargo run --release -p isoswarm-world --example coupled_step -- 10000 60`.
//! Prints the real-time factor and the runner's time split.

use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let n: usize = args.next().map_or(1000, |a| a.parse().expect("N"));
    let steps: usize = args.next().map_or(100, |a| a.parse().expect("steps"));
    let mut s = isoswarm_core::scenario::Scenario::builtin("grasp").unwrap();
    s.set_robot_count(n);
    let (mut runner, _) = isoswarm_world::er1_runner(&s).unwrap();
    // Knobs for A/B runs of rapier's integration parameters (profiling only).
    let ip = &mut runner.plant.world.rapier.integration_parameters;
    let env = |k: &str| std::env::var(k).ok().map(|v| v.parse::<usize>().expect(k));
    if let Some(v) = env("ITERS") {
        ip.num_solver_iterations = v;
    }
    if let Some(v) = env("PGS") {
        ip.num_internal_pgs_iterations = v;
    }
    if let Some(v) = env("STAB") {
        ip.num_internal_stabilization_iterations = v;
    }
    if let Some(v) = env("CCD") {
        ip.max_ccd_substeps = v;
    }
    if let Some(v) = env("RECYCLE") {
        ip.contact_recycling = v != 0;
    }
    for _ in 0..10 {
        runner.step().unwrap();
    }
    let before = *runner.timings();
    let t0 = Instant::now();
    for _ in 0..steps {
        runner.step().unwrap();
    }
    let wall = t0.elapsed().as_secs_f64();
    let sim = steps as f64 * runner.settings.control_dt;
    let after = *runner.timings();
    let per = |a: f64, b: f64| 1e3 * (a - b) / sim;
    println!(
        "N = {n}: real-time factor {:.1}; per simulated second: physics {:.1} ms, sensing {:.1} ms, \
         controller {:.1} ms, metrics {:.1} ms",
        sim / wall,
        per(after.physics_s, before.physics_s),
        per(after.sense_s, before.sense_s),
        per(after.control_s, before.control_s),
        per(after.metrics_s, before.metrics_s),
    );
}
