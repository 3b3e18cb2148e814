//! Where a point-mass step spends its time (sense, controller, plant), for N robots.
//! `cargo run --release -p isoswarm-core --example profile_step -- 10000`
use isoswarm_core::implicit::{Constraint, ImplicitFunction, Similarity};
use isoswarm_core::pointmass::{Bounds, InitialDistribution, PointMassParams, PointMassWorld};
use isoswarm_core::{ControllerParams, LibraryEntry, SwarmController};
use std::time::Instant;

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(10_000);
    let mut c: Vec<Constraint> = (0..92)
        .map(|i| {
            let a = i as f64 / 92.0 * std::f64::consts::TAU;
            let r = 10.0 + (5.0 * a).sin();
            Constraint::new(r * a.cos(), r * a.sin(), 0.0)
        })
        .collect();
    c.push(Constraint::new(0.0, 0.0, -10.0));
    let h = 0.5 * (n as f64).sqrt();
    let f = ImplicitFunction::fit(&c)
        .unwrap()
        .0
        .transformed(&Similarity {
            scale: h / 12.0,
            ..Similarity::IDENTITY
        });
    let poses = InitialDistribution::Uniform {
        region: Bounds::square(h),
        min_separation: 0.5,
    }
    .sample(n, 1)
    .unwrap();
    let mut world = PointMassWorld::new(PointMassParams::default(), &poses);
    let mut ctrl = SwarmController::new(
        n,
        8,
        ControllerParams::default(),
        vec![LibraryEntry {
            name: "w".into(),
            function: f,
        }],
    )
    .unwrap();
    // Mean and minimum per phase: the minimum is the figure to compare between builds when
    // something else shares the machine (interference only ever adds time).
    let mut t = [[0.0, f64::INFINITY]; 3];
    let reps = 50;
    for r in 0..reps + 3 {
        let t0 = Instant::now();
        world.sense(0.8, &mut ctrl.inputs);
        let t1 = Instant::now();
        ctrl.step(0.1).unwrap();
        let t2 = Instant::now();
        world.step(&ctrl.outputs.ax, &ctrl.outputs.ay, 0.1);
        let t3 = Instant::now();
        if r >= 3 {
            for (k, d) in [t1 - t0, t2 - t1, t3 - t2].into_iter().enumerate() {
                t[k][0] += d.as_secs_f64() / reps as f64;
                t[k][1] = t[k][1].min(d.as_secs_f64());
            }
        }
    }
    let ms = |k: usize| (t[k][0] * 1e3, t[k][1] * 1e3);
    let (s, c, p) = (ms(0), ms(1), ms(2));
    println!(
        "N = {n}: sense {:.3} ms, controller {:.3} ms, plant {:.3} ms per step (mean; total {:.3})",
        s.0,
        c.0,
        p.0,
        s.0 + c.0 + p.0
    );
    println!(
        "         min: sense {:.3}, controller {:.3}, plant {:.3} (total of minima {:.3})",
        s.1,
        c.1,
        p.1,
        s.1 + c.1 + p.1
    );
}
