//! Writes an MCAP trace of a short point-mass run of the shipped `grasp_point_mass` scenario.
//!
//! ```text
//! cargo run --release -p isoswarm-trace --example record_sample -- OUT.mcap [SECONDS] [ROBOTS]
//! ```
//!
//! Defaults: 8 s of simulated time, 12 robots. Ctrl-C or SIGTERM stops the run early and still
//! leaves a complete, indexed file.

use isoswarm_core::scenario::Scenario;
use isoswarm_core::sim::point_mass_runner;
use isoswarm_trace::record::{self, RecordOptions, Recorder, RecordingMeta, RobotGlyph};

fn main() {
    if let Err(e) = run() {
        eprintln!("record_sample: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let path = args
        .next()
        .ok_or("usage: record_sample OUT.mcap [SECONDS] [ROBOTS]")?;
    let seconds: f64 = args.next().map_or(Ok(8.0), |s| s.parse())?;
    let robots: usize = args.next().map_or(Ok(12), |s| s.parse())?;

    // Shorten the shipped scenario in its text, so the trace's embedded scenario is the one run.
    let base = Scenario::builtin("grasp_point_mass")?;
    let text = base
        .source_text
        .replace("count = 55", &format!("count = {robots}"))
        .replace("duration = 150.0", &format!("duration = {seconds:?}"));
    let s = Scenario::from_toml_str(&text, "grasp_point_mass (shortened)")?;
    let (mut runner, _) = point_mass_runner(&s)?;
    let meta = RecordingMeta::from_scenario(
        &s,
        &runner.controller,
        RobotGlyph::Sphere {
            diameter: 2.0 * s.point_mass.radius,
        },
    );
    let mut rec = Recorder::create(
        &path,
        &meta,
        RecordOptions::from_scenario(&s),
        &runner.controller,
    )?;
    let (out, _) = record::run_recorded(
        &mut runner,
        &mut rec,
        s.duration_s(),
        &Default::default(),
        |_, _| {},
    )?;
    let summary = rec.finish()?;
    let per = summary.bytes as f64 / (robots as f64 * out.steps.max(1) as f64);
    println!(
        "{path}: {} bytes, {} messages, {} steps to t = {:.1} s ({per:.1} bytes per robot per step)",
        summary.bytes,
        summary.total_messages(),
        out.steps,
        out.t_end,
    );
    Ok(())
}
