//! Shared set-up for the controller tests: analytic shapes fitted directly with
//! `ImplicitFunction::fit`, so these tests do not depend on the shipped shape files.
#![allow(dead_code)]

use isoswarm_core::implicit::{Constraint, ImplicitFunction};
use isoswarm_core::pointmass::{Bounds, InitialDistribution, PointMassParams, PointMassWorld};
use isoswarm_core::sim::{Phase, RunSettings, Runner};
use isoswarm_core::{ControllerParams, LibraryEntry, Similarity, SwarmController};

/// Constraints for ellipses: `n` points on each, plus normal offsets of ±`off` every other
/// point with values ∓/± `off`, so that f approximates a signed distance in metres.
pub fn ellipses(list: &[(f64, f64, f64, f64)], n: usize, off: f64) -> ImplicitFunction {
    let mut c = Vec::new();
    for &(cx, cy, a, b) in list {
        for i in 0..n {
            let t = i as f64 / n as f64 * std::f64::consts::TAU;
            let (x, y) = (cx + a * t.cos(), cy + b * t.sin());
            c.push(Constraint::new(x, y, 0.0));
            if i % 2 == 0 {
                // Outward normal of the ellipse at t.
                let (nx, ny) = (b * t.cos(), a * t.sin());
                let l = nx.hypot(ny);
                let (nx, ny) = (nx / l, ny / l);
                c.push(Constraint::new(x + off * nx, y + off * ny, off));
                c.push(Constraint::new(x - off * nx, y - off * ny, -off));
            }
        }
    }
    ImplicitFunction::fit(&c).expect("test shape fits").0
}

pub fn circle(r: f64) -> ImplicitFunction {
    ellipses(&[(0.0, 0.0, r, r)], 24, 0.5)
}

#[allow(clippy::too_many_arguments)]
/// A point-mass run of `n` robots from `initial`, on `functions` switched at `starts`.
pub fn point_mass_run(
    n: usize,
    params: ControllerParams,
    plant: PointMassParams,
    initial: InitialDistribution,
    functions: Vec<(f64, ImplicitFunction)>,
    seed: u64,
    control_hz: f64,
    substeps: usize,
) -> Runner<PointMassWorld> {
    let poses = initial.sample(n, seed).unwrap();
    let world = PointMassWorld::new(plant, &poses);
    let library: Vec<LibraryEntry> = functions
        .iter()
        .enumerate()
        .map(|(i, (_, f))| LibraryEntry {
            name: format!("f{i}"),
            function: f.clone(),
        })
        .collect();
    let phases = functions
        .iter()
        .enumerate()
        .map(|(i, (t, _))| Phase {
            name: format!("f{i}"),
            index: i as i64,
            transform: Similarity::IDENTITY,
            start: *t,
            end: functions.get(i + 1).map_or(f64::INFINITY, |n| n.0),
        })
        .collect();
    let ctrl = SwarmController::new(n, 8, params, library).unwrap();
    let settings = RunSettings {
        control_dt: 1.0 / control_hz,
        substeps,
        range: params.repulsion.range,
        delta: 0.2,
        metric_bounds: None,
    };
    Runner::new(world, ctrl, settings, phases).unwrap()
}

pub fn uniform(h: f64, sep: f64) -> InitialDistribution {
    InitialDistribution::Uniform {
        region: Bounds::square(h),
        min_separation: sep,
    }
}
