//! Times a model's component `do_step` natively (no FMI layer), for the FMPy bench:
//! `cargo run --release -p isoswarm-fmu --example native_step_bench -- ROBOTS STEPS [MODEL]`
//! (`controller`, the default, or `swarm`) prints the mean seconds per 0.1 s step.

use std::time::Instant;

use isoswarm_core::component::Component;
use isoswarm_fmu::config::{FmuConfig, ModelKind};
use isoswarm_fmu::model;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args[0].parse()?;
    let steps: usize = args[1].parse()?;
    let kind = ModelKind::parse(args.get(2).map_or("controller", String::as_str))?;
    let config = FmuConfig::new(kind, n);
    let mut c = model::instantiate(&config, model::fit_library(&config, None)?)?;
    let vr = |c: &dyn Component, name: &str| c.variable(name).unwrap().value_reference;
    let side = (n as f64).sqrt().ceil() as usize;
    let xs: Vec<f64> = (0..n).map(|i| (i % side) as f64 * 0.6 - 6.0).collect();
    let ys: Vec<f64> = (0..n).map(|i| (i / side) as f64 * 0.6 - 6.0).collect();
    if kind == ModelKind::Controller {
        // The swarm's poses are its world's outputs; the controller's are inputs.
        let (vx, vy) = (vr(&*c, "x"), vr(&*c, "y"));
        c.set_real(vx, 0, &xs)?;
        c.set_real(vy, 0, &ys)?;
    }
    c.do_step(0.0, 0.1)?; // warm-up (the swarm extracts its shape's zero contour here)
    let t0 = Instant::now();
    for k in 0..steps {
        c.do_step(k as f64 * 0.1, 0.1)?;
    }
    println!("{:.9}", t0.elapsed().as_secs_f64() / steps as f64);
    Ok(())
}
