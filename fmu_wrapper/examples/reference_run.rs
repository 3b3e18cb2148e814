//! The native reference for the FMU tests: the same component the FMU wraps, stepped without
//! any FMI layer. Reads one JSON object of inputs per line on stdin (`shape`, `transform`
//! `[x, y, rotation, scale]`, and arrays `x y theta vx vy omega active`), steps by `DT`, and
//! prints one JSON object of outputs per line.
//!
//! `cargo run --release -p isoswarm-fmu --example reference_run -- controller ROBOTS DT`

use std::io::{BufRead, Write};

use isoswarm_core::component::Component;
use isoswarm_fmu::config::{FmuConfig, ModelKind};
use isoswarm_fmu::model;
use serde_json::{Map, Value};

fn vr(c: &dyn Component, name: &str) -> u32 {
    c.variable(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let model = ModelKind::parse(&args[0])?;
    let robots: usize = args[1].parse()?;
    let dt: f64 = args[2].parse()?;
    let config = FmuConfig::new(model, robots);
    let mut c = model::instantiate(&config, model::fit_library(&config, None)?)?;
    let stdout = std::io::stdout();
    let mut out = stdout.lock();
    let mut t = 0.0;
    for (k, line) in std::io::stdin().lock().lines().enumerate() {
        let line = line?;
        let v: Value = serde_json::from_str(&line)?;
        let reals = |name: &str| -> Vec<f64> {
            v[name]
                .as_array()
                .map(|a| a.iter().map(|x| x.as_f64().unwrap()).collect())
                .unwrap_or_default()
        };
        if let Some(s) = v.get("shape") {
            c.set_integer(vr(&*c, "shape"), 0, &[s.as_i64().unwrap()])?;
        }
        let tr = reals("transform");
        for (i, n) in [
            "transform.x",
            "transform.y",
            "transform.rotation",
            "transform.scale",
        ]
        .iter()
        .enumerate()
        {
            if let Some(x) = tr.get(i) {
                c.set_real(vr(&*c, n), 0, &[*x])?;
            }
        }
        for n in ["x", "y", "theta", "vx", "vy", "omega"] {
            let a = reals(n);
            if !a.is_empty() {
                c.set_real(vr(&*c, n), 0, &a)?;
            }
        }
        if let Some(a) = v["active"].as_array() {
            let b: Vec<bool> = a.iter().map(|x| x.as_bool().unwrap()).collect();
            c.set_boolean(vr(&*c, "active"), 0, &b)?;
        }
        let h = v.get("dt").and_then(Value::as_f64).unwrap_or(dt);
        if let Some(t0) = v.get("t").and_then(Value::as_f64) {
            t = t0;
        }
        c.do_step(t, h)?;
        t = (k + 1) as f64 * dt;
        let mut o = Map::new();
        for n in [
            "wheel_left",
            "wheel_right",
            "v_cmd",
            "omega_cmd",
            "f",
            "grad_norm",
        ] {
            let mut buf = vec![0.0; robots];
            c.get_real(vr(&*c, n), 0, &mut buf)?;
            o.insert(n.into(), serde_json::json!(buf));
        }
        let mut tr = vec![false; robots];
        c.get_boolean(vr(&*c, "trapped"), 0, &mut tr)?;
        o.insert("trapped".into(), serde_json::json!(tr));
        writeln!(out, "{}", Value::Object(o))?;
    }
    Ok(())
}
