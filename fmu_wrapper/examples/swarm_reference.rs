//! The native reference of the swarm FMU: the scenario the FMU is packaged with, run by
//! `isoswarm_world::er1_runner` (the construction `isoswarm run` uses) with the shape switches
//! as a `[[schedule]]`, no FMI layer and no FMU code in the loop.
//!
//! `cargo run --release -p isoswarm-fmu --example swarm_reference -- ROBOTS DT STEPS [SEED]`
//!
//! stdin: one JSON object per schedule entry, `{"at": s, "shape": index, "transform": [x, y,
//! rotation, scale]}` (indices into the FMU's shape list). stdout: one JSON object per
//! communication step of `DT` with the FMU's outputs (`x y theta vx vy active`,
//! `fraction_converged mean_distance max_distance energy`).

use std::io::{BufRead, Write};

use isoswarm_core::implicit::Similarity;
use isoswarm_core::scenario::ScheduleEntry;
use isoswarm_fmu::config::{FmuConfig, ModelKind};
use isoswarm_fmu::swarm_model::{base_scenario, scenario_for};
use serde_json::{Value, json};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 3 {
        eprintln!("usage: swarm_reference ROBOTS DT STEPS [SEED] < schedule.jsonl");
        std::process::exit(2);
    }
    let robots: usize = args[0].parse()?;
    let dt: f64 = args[1].parse()?;
    let steps: usize = args[2].parse()?;
    let config = FmuConfig::new(ModelKind::Swarm, robots);
    let mut s = scenario_for(&base_scenario(None)?, &config)?;
    if let Some(seed) = args.get(3) {
        s.seed = seed.parse()?;
    }
    for line in std::io::stdin().lock().lines() {
        let v: Value = serde_json::from_str(&line?)?;
        let t: Vec<f64> = v["transform"]
            .as_array()
            .map(|a| a.iter().filter_map(Value::as_f64).collect())
            .unwrap_or_else(|| vec![0.0, 0.0, 0.0, 1.0]);
        let shape = config.shapes[v["shape"].as_u64().ok_or("shape")? as usize].clone();
        s.schedule.push(ScheduleEntry {
            at: toml::Spanned::new(0..0, v["at"].as_f64().ok_or("at")?),
            shape: toml::Spanned::new(0..0, shape),
            transform: Similarity {
                tx: t[0],
                ty: t[1],
                rotation: t[2],
                scale: t[3],
            },
        });
    }
    let (mut runner, _shapes) = isoswarm_world::er1_runner(&s)?;
    let periods = (dt * s.rates.controller_hz).round() as usize;
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    for _ in 0..steps {
        let mut m = None;
        for _ in 0..periods {
            m = Some(runner.step()?.metrics);
        }
        let m = m.ok_or("DT is shorter than a controller period")?;
        let k = runner.plant.world.true_poses();
        let active: Vec<bool> = (0..robots)
            .map(|i| {
                runner
                    .plant
                    .world
                    .is_active(isoswarm_world::RobotId(i as u32))
            })
            .collect();
        let o = json!({
            "x": k.x, "y": k.y, "theta": k.theta, "vx": k.vx, "vy": k.vy, "active": active,
            "fraction_converged": m.fraction_within, "mean_distance": m.mean_distance,
            "max_distance": m.max_distance, "energy": m.energy,
        });
        writeln!(out, "{o}")?;
    }
    Ok(())
}
