//! §IV's trap escape, and the controller's parallel step against a serial reference.
//!
//! The controller computes most robots' commands in parallel chunks and only the robots the
//! trap logic must see (an escape under way, or a plateau of f away from the curve) in a
//! serial pass that keeps the escape directions' random draws in robot order. These tests
//! hold it to the plain definition: one loop over the robots in index order, in which each
//! robot gets descent, repulsion, the trap escape (drawing from one stream seeded with
//! `seed`) and then the robot model's command.
mod support;

use isoswarm_core::control;
use isoswarm_core::implicit::ImplicitFunction;
use isoswarm_core::params::{Limits, TrapParams};
use isoswarm_core::{ControllerParams, LibraryEntry, RobotKind, SwarmController};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use support::circle;

const K: usize = 8;

fn controller(n: usize, params: ControllerParams, f: &ImplicitFunction) -> SwarmController {
    let library = vec![LibraryEntry {
        name: "circle".into(),
        function: f.clone(),
    }];
    SwarmController::new(n, K, params, library).unwrap()
}

#[test]
fn a_robot_on_a_plateau_escapes_in_a_seeded_direction_for_the_set_duration() {
    // At the centre of a circle of radius 4, f ≈ −4 (far from the curve) and ∇f = 0 by
    // symmetry: the paper's trap. A second robot sits on the curve and must never be trapped.
    let f = circle(4.0);
    let (mut v, mut g, mut h) = ([0.0], [0.0], [0.0]);
    f.eval_batch(&[0.0], &[0.0], &mut v, &mut g, &mut h);
    assert!(
        v[0] < -1.0 && g[0].hypot(h[0]) < 1e-9,
        "the test needs a plateau"
    );
    let trap = TrapParams::default();
    let params = ControllerParams {
        limits: Limits::NONE,
        c: 0.0,
        seed: 7,
        trap,
        ..Default::default()
    };
    let mut ctrl = controller(2, params, &f);
    ctrl.inputs.x.copy_from_slice(&[0.0, 4.0]);
    ctrl.inputs.y.copy_from_slice(&[0.0, 0.0]);
    let dt = 0.5;
    let per_escape = (trap.escape_duration / dt).round() as usize; // 4 steps
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut trapped = Vec::new();
    for escape in 0..2 {
        let a: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        for _ in 0..per_escape {
            ctrl.step(dt).unwrap();
            let o = &ctrl.outputs;
            // The descent term vanishes on the plateau: the command is the escape alone.
            let (ax, ay) = (o.ax[0], o.ay[0]);
            assert!(
                (ax - trap.escape_acceleration * a.cos()).abs() < 1e-9
                    && (ay - trap.escape_acceleration * a.sin()).abs() < 1e-9,
                "escape {escape}: ({ax}, {ay}) is not {} along {a} rad",
                trap.escape_acceleration
            );
            assert!(!o.trapped[1], "the robot on the curve is never trapped");
            trapped.push(o.trapped[0]);
        }
    }
    // Trapped while the timer runs; the step that uses the last of it reports free, and the
    // next step on the plateau starts a new escape in a new direction (the stream's 2nd draw).
    assert_eq!(
        trapped,
        [true, true, true, false, true, true, true, false],
        "escape timing"
    );

    // Disabled: no escape, no draw, never trapped.
    let mut off = controller(
        2,
        ControllerParams {
            trap: TrapParams {
                enabled: false,
                ..trap
            },
            ..params
        },
        &f,
    );
    off.inputs.x.copy_from_slice(&[0.0, 4.0]);
    off.inputs.y.copy_from_slice(&[0.0, 0.0]);
    off.step(dt).unwrap();
    assert!(!off.outputs.trapped[0]);
    assert!(off.outputs.ax[0].hypot(off.outputs.ay[0]) < 1e-9);
}

/// What the controller's outputs must be: one serial loop in robot order.
struct Reference {
    rng: ChaCha8Rng,
    timer: Vec<f64>,
    dir: Vec<(f64, f64)>,
}

#[derive(Debug, PartialEq)]
struct Out {
    ax: Vec<u64>,
    ay: Vec<u64>,
    v: Vec<u64>,
    omega: Vec<u64>,
    wheels: Vec<(u64, u64)>,
    f: Vec<u64>,
    grad_norm: Vec<u64>,
    trapped: Vec<bool>,
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

impl Reference {
    fn new(n: usize, seed: u64) -> Self {
        Self {
            rng: ChaCha8Rng::seed_from_u64(seed),
            timer: vec![0.0; n],
            dir: vec![(0.0, 0.0); n],
        }
    }

    fn step(&mut self, p: &ControllerParams, f: &ImplicitFunction, c: &SwarmController) -> Out {
        let fr = &c.inputs;
        let n = fr.len();
        let (mut fv, mut gx, mut gy) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        f.eval_batch(&fr.x, &fr.y, &mut fv, &mut gx, &mut gy);
        let dt = 0.1;
        let mut o = Out {
            ax: vec![],
            ay: vec![],
            v: vec![],
            omega: vec![],
            wheels: vec![],
            f: vec![],
            grad_norm: vec![],
            trapped: vec![],
        };
        for i in 0..n {
            let mut push = |ax: f64, ay: f64, v: f64, w: f64, wh: (f64, f64), fi, gn, t| {
                o.ax.push(f64::to_bits(ax));
                o.ay.push(f64::to_bits(ay));
                o.v.push(f64::to_bits(v));
                o.omega.push(f64::to_bits(w));
                o.wheels.push((wh.0.to_bits(), wh.1.to_bits()));
                o.f.push(f64::to_bits(fi));
                o.grad_norm.push(f64::to_bits(gn));
                o.trapped.push(t);
            };
            if !fr.active[i] {
                self.timer[i] = 0.0;
                push(0.0, 0.0, 0.0, 0.0, (0.0, 0.0), 0.0, 0.0, false);
                continue;
            }
            let gn = gx[i].mul_add(gx[i], gy[i] * gy[i]).sqrt();
            let (mut ax, mut ay) = control::descent(p.k, fv[i], gx[i], gy[i]);
            let th = fr.theta[i];
            let (s, c) = th.sin_cos();
            let nb = (0..fr.neighbour_count[i] as usize).map(|j| {
                let (dx, dy) = (fr.neighbour_dx[i * K + j], fr.neighbour_dy[i * K + j]);
                (c * dx - s * dy, s * dx + c * dy)
            });
            let (rx, ry) = control::repulsion(&p.repulsion, fv[i], (gx[i], gy[i]), nb);
            ax += rx;
            ay += ry;
            let t = &p.trap;
            if !t.enabled {
                self.timer[i] = 0.0;
            } else {
                if self.timer[i] <= 0.0
                    && gn < t.gradient_threshold
                    && fv[i].abs() > t.value_threshold
                {
                    let a: f64 = self.rng.random_range(0.0..std::f64::consts::TAU);
                    self.dir[i] = (a.cos(), a.sin());
                    self.timer[i] = t.escape_duration;
                }
                if self.timer[i] > 0.0 {
                    ax += t.escape_acceleration * self.dir[i].0;
                    ay += t.escape_acceleration * self.dir[i].1;
                    self.timer[i] -= dt;
                }
            }
            let trapped = t.enabled && self.timer[i] > 0.0;
            match p.robot {
                RobotKind::PointMass => {
                    let u = control::holonomic((ax, ay), p.c, (fr.vx[i], fr.vy[i]), &p.limits, dt);
                    push(u.0, u.1, 0.0, 0.0, (0.0, 0.0), fv[i], gn, trapped);
                }
                RobotKind::Unicycle => {
                    let v = fr.vx[i] * c + fr.vy[i] * s;
                    let (vc, wc) =
                        control::unicycle(&p.unicycle, &p.limits, (ax, ay), th, v, fr.omega[i], dt);
                    let (ws, vr, wr) = control::wheels(vc, wc, &p.limits);
                    push(ax, ay, vr, wr, (ws.left, ws.right), fv[i], gn, trapped);
                }
            }
        }
        o
    }
}

fn outputs(c: &SwarmController) -> Out {
    let o = &c.outputs;
    Out {
        ax: bits(&o.ax),
        ay: bits(&o.ay),
        v: bits(&o.v),
        omega: bits(&o.omega),
        wheels: o
            .wheel_left
            .iter()
            .zip(&o.wheel_right)
            .map(|(l, r)| (l.to_bits(), r.to_bits()))
            .collect(),
        f: bits(&o.f),
        grad_norm: bits(&o.grad_norm),
        trapped: o.trapped.clone(),
    }
}

#[test]
fn the_parallel_step_equals_one_serial_loop_bit_for_bit() {
    // 3,000 robots (twelve parallel chunks): scattered over the circle's disc and beyond, every
    // 97th one on the plateau at the centre, a few inactive, random neighbours, some moving.
    let f = circle(4.0);
    let n = 3000;
    for robot in [RobotKind::PointMass, RobotKind::Unicycle] {
        let params = ControllerParams {
            robot,
            seed: 11,
            ..Default::default()
        };
        let mut ctrl = controller(n, params, &f);
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let fr = &mut ctrl.inputs;
        for i in 0..n {
            let on_plateau = i % 97 == 5;
            fr.x[i] = if on_plateau {
                0.0
            } else {
                rng.random_range(-6.0..6.0)
            };
            fr.y[i] = if on_plateau {
                0.0
            } else {
                rng.random_range(-6.0..6.0)
            };
            fr.active[i] = i % 401 != 7;
            if robot == RobotKind::Unicycle {
                fr.theta[i] = rng.random_range(-3.0..3.0);
                fr.omega[i] = rng.random_range(-0.5..0.5);
            }
            fr.vx[i] = rng.random_range(-0.3..0.3);
            fr.vy[i] = rng.random_range(-0.3..0.3);
            let cnt = rng.random_range(0..=K);
            fr.neighbour_count[i] = cnt as u32;
            for j in 0..cnt {
                fr.neighbour_dx[i * K + j] = rng.random_range(-0.8..0.8);
                fr.neighbour_dy[i * K + j] = rng.random_range(-0.8..0.8);
            }
        }
        let mut reference = Reference::new(n, 11);
        let one_thread = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap();
        let mut serial = ctrl.clone();
        // Thirty steps: escapes start; the trapped robots leave the plateau at step 3 and
        // must keep escaping until their timer (20 steps) runs out; at step 25 they are back
        // on it and start again.
        for step in 0..30 {
            if step == 3 || step == 25 {
                let x = if step == 3 { 1.5 } else { 0.0 };
                for c in [&mut ctrl, &mut serial] {
                    for i in (5..n).step_by(97) {
                        (c.inputs.x[i], c.inputs.y[i]) = (x, 0.0);
                    }
                }
            }
            let want = reference.step(&params, &f, &ctrl);
            ctrl.step(0.1).unwrap();
            one_thread.install(|| serial.step(0.1)).unwrap();
            let got = outputs(&ctrl);
            assert_eq!(
                got, want,
                "{robot:?}, step {step}: parallel step vs serial loop"
            );
            assert_eq!(
                outputs(&serial),
                got,
                "{robot:?}, step {step}: 1 thread vs pool"
            );
            if step == 0 {
                let trapped = got.trapped.iter().filter(|&&t| t).count();
                assert!(
                    trapped >= 30,
                    "{robot:?}: {trapped} robots trapped on the plateau"
                );
            }
        }
    }
}
