//! The paper's control laws as pure functions of one robot's local information.
//!
//! # How the laws are read
//!
//! **Holonomic, eq. (3)**: `u = −k ∇(f²) − C q̇ + Σ F_r + Σ F_c`, with `∇(f²) = 2 f ∇f`.
//! `F_c` (collisions) is physics and lives in the plant (a contact model for point masses,
//! rapier contacts for ER1s), so the controller computes the other three terms.
//!
//! **Repulsion `F_r`**: for each sensed neighbour at distance `d < R`, while `|f(q_i)| < ε`,
//! `F_r = min(k_r (1/d − 1/R), F_max) · (q_i − q_j)/d`. The paper asks for a magnitude
//! "inversely proportional to the distance", active below `R`; subtracting `1/R` keeps that
//! shape while making the force vanish continuously at `R`, which removes the chattering that a
//! force jumping from `k_r/R` to 0 causes as neighbours cross the range. The cap keeps two
//! touching robots from launching each other.
//!
//! **Spreading along the contour** (`along_contour`, off by default): the paper's `F_r` is
//! isotropic, so a robot that arrives behind one already on the curve pushes it off the curve
//! and is pushed back out itself: physical robots stack two deep on the outer side of a stroke,
//! and the new equilibria off the curve that §III-B warns of are exactly these stacks. Near the
//! curve each robot therefore keeps only the component of every neighbour's `F_r` along its own
//! tangent `t = (−n_y, n_x)`, `n = ∇f/|∇f|`, so neighbours spread it along the curve and never
//! off it. It also estimates the neighbour's `f` to first order, `f_j ≈ f + ∇f·r` (r the
//! neighbour's offset): a neighbour *nearer* the curve is in the robot's way, and adds a slide
//! `s · |F_r| · w` along `±t`, away from the neighbour's side (`+t` when it is dead ahead),
//! where `w = (|f| − |f_j|)/(|∇f| d) ∈ (0, 1]` is how squarely it blocks the way.
//!
//! Both are parts of the repulsion term: with repulsion off the law is the paper's, and the
//! Lyapunov argument of eq. (8) is untouched.
//!
//! **Nonholonomic ER1, eq. (10)–(11)**: the paper writes `v1 = −K_v ∇f − C_v v1`,
//! `v2 = K_w(ψ − θ) − C_w v2`, which is only meaningful as a second-order law like eq. (3): the
//! right-hand sides are the *rates* of the commanded forward speed and yaw rate, and the damping
//! acts on the robot's own (measured) speeds. We read it as
//!
//! ```text
//! a   = −k ∇(f²) + Σ F_r (+ escape)          the holonomic command without damping
//! ψ   = atan2(a_y, a_x)                        "the direction of the inverse of the gradient"
//! v̇1  = K_v (a · e_θ) − C_v v                  e_θ = (cos θ, sin θ)
//! v̇2  = K_w wrap(ψ − θ) − C_w ω                wrap to (−π, π]
//! ```
//!
//! so that with repulsion off `a = −k ∇(f²)` and the forward term is the paper's `−K_v ∇f²`
//! projected on the heading. The commanded speeds are `v + v̇1·Δt` and `ω + v̇2·Δt`, saturated,
//! then turned into wheel rim speeds `v ∓ ω·b/2` and scaled together if a wheel exceeds its
//! limit (which keeps the path curvature). Where `a ≈ 0` (on the curve with no neighbours), ψ is
//! undefined and only the yaw damping acts.

use crate::frame::WheelSpeeds;
use crate::params::{JamParams, Limits, RepulsionParams, UnicycleGains};

/// Wraps an angle to (−π, π].
#[inline]
pub fn wrap_angle(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    // `a % t` is `a` itself for |a| < 2π (fmod is exact); skip the libm call there.
    let mut r = if a.abs() < t { a } else { a % t };
    if r <= -std::f64::consts::PI {
        r += t;
    } else if r > std::f64::consts::PI {
        r -= t;
    }
    r
}

/// The gradient-descent term `−k ∇(f²) = −2 k f ∇f`.
#[inline]
pub fn descent(k: f64, f: f64, gx: f64, gy: f64) -> (f64, f64) {
    (-2.0 * k * f * gx, -2.0 * k * f * gy)
}

/// Repulsion on a robot from neighbours at world-frame offsets `(wx, wy)` (neighbour minus
/// robot), given the robot's own `f` and `∇f`. Zero outside the band `|f| < ε`. With
/// `along_contour` off it is the paper's isotropic `F_r`; on, it spreads robots along the
/// contour (see the module docs).
#[inline]
pub fn repulsion(
    p: &RepulsionParams,
    f: f64,
    (gx, gy): (f64, f64),
    neighbours: impl Iterator<Item = (f64, f64)>,
) -> (f64, f64) {
    if !p.enabled || f.abs() >= p.epsilon {
        return (0.0, 0.0);
    }
    let inv_r = 1.0 / p.range;
    let gn = gx.mul_add(gx, gy * gy).sqrt();
    // Without a usable gradient there is no tangent: the isotropic law.
    let along = p.along_contour && gn > 1e-9;
    let (nx, ny) = if along {
        (gx / gn, gy / gn)
    } else {
        (0.0, 0.0)
    };
    let (tx, ty) = (-ny, nx);
    let (mut fx, mut fy) = (0.0, 0.0);
    for (wx, wy) in neighbours {
        let d2 = wx * wx + wy * wy;
        if d2 <= 0.0 || d2 >= p.range * p.range {
            continue;
        }
        let inv_d = 1.0 / d2.sqrt();
        let mag = (p.gain * (inv_d - inv_r)).min(p.max);
        let (rx, ry) = (-mag * inv_d * wx, -mag * inv_d * wy);
        if !along {
            fx += rx;
            fy += ry;
            continue;
        }
        // Along the tangent only: near the curve no neighbour pushes a robot off it.
        let mut ft = rx * tx + ry * ty;
        let fj = f + gx * wx + gy * wy;
        let ahead = f.abs() - fj.abs();
        if ahead > 0.0 {
            // The neighbour is nearer the curve, in the way: slide past it, to the side away
            // from it.
            let side = if wx * tx + wy * ty > 0.0 { -1.0 } else { 1.0 };
            let w = (ahead * inv_d / gn).min(1.0);
            ft += p.slide * mag * w * side;
        }
        fx += ft * tx;
        fy += ft * ty;
    }
    (fx, fy)
}

/// One robot's jam watch: |f| at the start of the current window (negative: none yet), the
/// time since, and the slide under way (signed: `+` along `t = (−n_y, n_x)`, `−` against it; its magnitude is the
/// time left, s).
#[derive(Debug)]
pub struct JamState<'a> {
    /// |f| when the window started (m).
    pub reference: &'a mut f64,
    /// Time since the window started (s).
    pub age: &'a mut f64,
    /// Slide under way: direction sign times the time left (s); 0 when none.
    pub slide: &'a mut f64,
}

/// Jam detection and slide along the contour for one robot (see [`JamParams`]): updates its
/// watch and returns the slide acceleration (world frame; zero unless a slide is under way).
/// `neighbours` are world-frame offsets of the sensed neighbours.
#[inline]
pub fn jam(
    p: &JamParams,
    st: JamState<'_>,
    f: f64,
    (gx, gy): (f64, f64),
    neighbours: impl Iterator<Item = (f64, f64)>,
    dt: f64,
) -> (f64, f64) {
    let af = f.abs();
    let gn = gx.mul_add(gx, gy * gy).sqrt();
    let (tx, ty) = if gn > 1e-9 {
        (-gy / gn, gx / gn)
    } else {
        (0.0, 0.0)
    };
    if *st.slide == 0.0 {
        let (mut count, mut side) = (0usize, 0.0);
        for (wx, wy) in neighbours {
            count += 1;
            side += wx * tx + wy * ty;
        }
        // A negative reference: no window yet (a new robot, or a new function broadcast).
        let fresh = *st.reference < 0.0;
        if fresh || af <= p.value_threshold || count == 0 || af < *st.reference - p.progress {
            // Near the curve, alone, or getting closer: not jammed; a new window starts.
            (*st.reference, *st.age) = (af, 0.0);
            return (0.0, 0.0);
        }
        *st.age += dt;
        if *st.age + 1e-9 < p.window || p.duration <= 0.0 || gn <= 1e-9 {
            return (0.0, 0.0);
        }
        // Jammed: slide towards the side with fewer neighbours (+t when they balance).
        *st.slide = if side > 0.0 { -p.duration } else { p.duration };
    }
    let sign = st.slide.signum();
    let left = st.slide.abs() - dt;
    *st.slide = if left > 0.0 { sign * left } else { 0.0 };
    (*st.reference, *st.age) = (af, 0.0);
    (sign * p.acceleration * tx, sign * p.acceleration * ty)
}

/// Scales `(x, y)` down to magnitude `max` if it is longer.
#[inline]
pub fn clamp_norm(x: f64, y: f64, max: f64) -> (f64, f64) {
    let n2 = x * x + y * y;
    if n2 > max * max {
        let s = max / n2.sqrt();
        (x * s, y * s)
    } else {
        (x, y)
    }
}

/// Point-mass acceleration command: `a − C v`, limited so that `|u| ≤ a_max` and the velocity
/// after one controller period stays within `v_max`.
#[inline]
pub fn holonomic(a: (f64, f64), c: f64, v: (f64, f64), limits: &Limits, dt: f64) -> (f64, f64) {
    let (ux, uy) = clamp_norm(a.0 - c * v.0, a.1 - c * v.1, limits.acceleration);
    if !limits.speed.is_finite() {
        return (ux, uy);
    }
    let (nvx, nvy) = clamp_norm(v.0 + ux * dt, v.1 + uy * dt, limits.speed);
    ((nvx - v.0) / dt, (nvy - v.1) / dt)
}

/// Unicycle command (forward speed, yaw rate) from the desired acceleration `a` (world frame),
/// the robot's heading and measured speeds. See the module docs for the reading of eq. (11).
#[inline]
pub fn unicycle(
    g: &UnicycleGains,
    limits: &Limits,
    a: (f64, f64),
    theta: f64,
    v: f64,
    omega: f64,
    dt: f64,
) -> (f64, f64) {
    unicycle_with(g, limits, a, theta, theta.sin_cos(), v, omega, dt)
}

/// [`unicycle`] with the heading's `(sin θ, cos θ)` already computed by the caller.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn unicycle_with(
    g: &UnicycleGains,
    limits: &Limits,
    a: (f64, f64),
    theta: f64,
    (s, c): (f64, f64),
    v: f64,
    omega: f64,
    dt: f64,
) -> (f64, f64) {
    let along = a.0 * c + a.1 * s;
    let dv = (g.k_v * along - g.c_v * v).clamp(-limits.acceleration, limits.acceleration);
    let dw = if a.0 * a.0 + a.1 * a.1 > 1e-18 {
        let mut err = wrap_angle(a.1.atan2(a.0) - theta);
        if g.bidirectional && err.abs() > std::f64::consts::FRAC_PI_2 {
            err = wrap_angle(err + std::f64::consts::PI);
        }
        g.k_w * err - g.c_w * omega
    } else {
        -g.c_w * omega
    };
    let v_cmd = (v + dv * dt).clamp(-limits.speed, limits.speed);
    let w_cmd = (omega + dw * dt).clamp(-limits.yaw_rate, limits.yaw_rate);
    (v_cmd, w_cmd)
}

/// Wheel rim speeds for a unicycle command, scaled together so neither exceeds the limit.
/// Returns the wheels and the (v, ω) they actually realise.
#[inline]
pub fn wheels(v: f64, omega: f64, limits: &Limits) -> (WheelSpeeds, f64, f64) {
    let half = 0.5 * limits.track;
    let (mut l, mut r) = (v - omega * half, v + omega * half);
    let m = l.abs().max(r.abs());
    if m > limits.wheel_speed {
        let s = limits.wheel_speed / m;
        l *= s;
        r *= s;
    }
    (
        WheelSpeeds { left: l, right: r },
        0.5 * (l + r),
        (r - l) / limits.track,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_angle_lands_in_half_open_interval() {
        use std::f64::consts::PI;
        assert_eq!(wrap_angle(PI), PI);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
        assert!((wrap_angle(0.5 + 4.0 * PI) - 0.5).abs() < 1e-12);
        assert!((wrap_angle(-0.5 - 6.0 * PI) + 0.5).abs() < 1e-12);
    }

    #[test]
    fn descent_points_to_the_curve_from_both_sides() {
        // f = x (a half plane): outside (x>0) the descent points to −x, inside to +x.
        assert!(descent(1.0, 2.0, 1.0, 0.0).0 < 0.0);
        assert!(descent(1.0, -2.0, 1.0, 0.0).0 > 0.0);
        assert_eq!(descent(1.0, 0.0, 1.0, 0.0), (0.0, 0.0));
    }

    #[test]
    fn repulsion_is_inverse_distance_capped_and_banded() {
        let p = RepulsionParams {
            enabled: true,
            gain: 1.0,
            range: 1.0,
            epsilon: 0.5,
            max: 10.0,
            along_contour: false,
            slide: 0.0,
        };
        // Neighbour at +x, 0.5 m: force (1/0.5 − 1) = 1 towards −x.
        let (fx, fy) = repulsion(&p, 0.0, (1.0, 0.0), [(0.5, 0.0)].into_iter());
        assert!((fx + 1.0).abs() < 1e-12 && fy.abs() < 1e-12);
        // Outside the range: nothing. Outside the band: nothing.
        assert_eq!(
            repulsion(&p, 0.0, (1.0, 0.0), [(1.5, 0.0)].into_iter()),
            (0.0, 0.0)
        );
        assert_eq!(
            repulsion(&p, 0.6, (1.0, 0.0), [(0.5, 0.0)].into_iter()),
            (0.0, 0.0)
        );
        // Very close: capped.
        let (fx, _) = repulsion(&p, 0.0, (1.0, 0.0), [(1e-4, 0.0)].into_iter());
        assert!((fx + 10.0).abs() < 1e-12);
        // Continuous at R.
        let (fx, _) = repulsion(&p, 0.0, (1.0, 0.0), [(0.999_999, 0.0)].into_iter());
        assert!(fx.abs() < 1e-5);
    }

    fn along() -> RepulsionParams {
        RepulsionParams {
            enabled: true,
            gain: 1.0,
            range: 1.0,
            epsilon: 0.5,
            max: 10.0,
            along_contour: true,
            slide: 2.0,
        }
    }

    #[test]
    fn along_the_contour_a_neighbour_behind_cannot_push_a_robot_off_the_curve() {
        // f = x − 5 near x = 5 (a distance-like f, ∇f = +x, tangent +y). The robot is on the
        // curve; a neighbour 0.5 m farther out (+x) is behind it.
        let iso = RepulsionParams {
            along_contour: false,
            ..along()
        };
        let (fx, _) = repulsion(&iso, 0.0, (1.0, 0.0), [(0.5, 0.0)].into_iter());
        assert!(
            fx < -0.9,
            "the paper's F_r pushes it inside, off the curve: {fx}"
        );
        let (fx, fy) = repulsion(&along(), 0.0, (1.0, 0.0), [(0.5, 0.0)].into_iter());
        assert_eq!((fx, fy), (0.0, 0.0), "no push off the curve");
        // A neighbour beside it on the curve pushes along the curve exactly as F_r does.
        let n = [(0.0, 0.5)];
        let a = repulsion(&along(), 0.0, (1.0, 0.0), n.into_iter());
        let b = repulsion(&iso, 0.0, (1.0, 0.0), n.into_iter());
        assert!((a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-12 && a.1 < 0.0);
    }

    #[test]
    fn a_robot_blocked_by_a_neighbour_nearer_the_curve_slides_past_it() {
        // The robot is 0.4 m outside (f = 0.4); its neighbour sits on the curve, 0.4 m in.
        let p = along();
        let mag = 1.0 / 0.4 - 1.0;
        let (fx, fy) = repulsion(&p, 0.4, (1.0, 0.0), [(-0.4, 0.0)].into_iter());
        // Dead ahead: no normal push, a slide of s·|F_r| along +t (= +y).
        assert!(fx.abs() < 1e-12, "{fx}");
        assert!((fy - p.slide * mag).abs() < 1e-12, "{fy}");
        // Slightly to the +t side: it slides the other way, past it.
        let (_, fy) = repulsion(&p, 0.4, (1.0, 0.0), [(-0.4, 0.05)].into_iter());
        assert!(fy < -1.0, "{fy}");
        // Without the slide, only F_r's (here tiny) tangential part is left.
        let p0 = RepulsionParams { slide: 0.0, ..p };
        let (_, fy) = repulsion(&p0, 0.4, (1.0, 0.0), [(-0.4, 0.05)].into_iter());
        assert!(fy < 0.0 && fy > -0.5, "{fy}");
        // Off the band, nothing.
        assert_eq!(
            repulsion(&p, 0.6, (1.0, 0.0), [(-0.4, 0.0)].into_iter()),
            (0.0, 0.0)
        );
    }

    fn watch(p: &JamParams, st: &mut (f64, f64, f64), f: f64, nb: &[(f64, f64)]) -> (f64, f64) {
        let (reference, age, slide) = (&mut st.0, &mut st.1, &mut st.2);
        let s = JamState {
            reference,
            age,
            slide,
        };
        jam(p, s, f, (1.0, 0.0), nb.iter().copied(), 0.5)
    }

    #[test]
    fn a_robot_that_makes_no_progress_beside_neighbours_slides_along_the_contour() {
        let p = JamParams {
            enabled: true,
            ..JamParams::default()
        };
        let steps = (p.window / 0.5).round() as usize; // the window in steps of 0.5 s
        // Stuck at f = 0.5 with a neighbour on the +t side: after the window, a slide along −t
        // for the set duration, then a new window.
        let mut st = (-1.0, 0.0, 0.0);
        let nb = [(-0.3, 0.2)];
        let mut out = Vec::new();
        for _ in 0..steps + 7 {
            out.push(watch(&p, &mut st, 0.5, &nb));
        }
        for (k, a) in out.iter().enumerate() {
            let sliding = (steps..steps + 6).contains(&k);
            let want = if sliding {
                (0.0, -p.acceleration)
            } else {
                (0.0, 0.0)
            };
            assert_eq!(*a, want, "step {k}");
        }
        // Alone, near the curve, or getting closer: never.
        let mut st = (-1.0, 0.0, 0.0);
        for _ in 0..3 * steps {
            assert_eq!(watch(&p, &mut st, 0.5, &[]), (0.0, 0.0));
        }
        let mut st = (-1.0, 0.0, 0.0);
        for _ in 0..3 * steps {
            assert_eq!(watch(&p, &mut st, 0.1, &nb), (0.0, 0.0));
        }
        let mut st = (-1.0, 0.0, 0.0);
        for k in 0..3 * steps {
            let f = 2.0 - 0.1 * k as f64;
            assert_eq!(watch(&p, &mut st, f, &nb), (0.0, 0.0), "step {k}");
        }
    }

    #[test]
    fn unicycle_turns_towards_the_descent_direction() {
        let g = UnicycleGains::default();
        let l = Limits::default();
        // Facing +x, target direction +y: positive yaw command, no forward push.
        let (v, w) = unicycle(&g, &l, (0.0, 1.0), 0.0, 0.0, 0.0, 0.1);
        assert!(w > 0.0 && v.abs() < 1e-12);
        // Facing the target: forward, no turn.
        let (v, w) = unicycle(&g, &l, (1.0, 0.0), 0.0, 0.0, 0.0, 0.1);
        assert!(v > 0.0 && w.abs() < 1e-12);
        // Bidirectional: target behind, drive backwards without turning round.
        let gb = UnicycleGains {
            bidirectional: true,
            ..g
        };
        let (v, w) = unicycle(&gb, &l, (-1.0, 0.0), 0.0, 0.0, 0.0, 0.1);
        assert!(v < 0.0 && w.abs() < 1e-12);
    }

    #[test]
    fn wheels_keep_curvature_when_saturating() {
        let l = Limits {
            wheel_speed: 0.5,
            track: 0.4,
            ..Limits::default()
        };
        let (ws, v, w) = wheels(1.0, 1.0, &l);
        assert!(ws.right <= 0.5 + 1e-12 && ws.left.abs() <= 0.5);
        assert!((w / v - 1.0).abs() < 1e-12);
    }

    #[test]
    fn holonomic_respects_speed_and_acceleration_limits() {
        let l = Limits {
            speed: 1.0,
            acceleration: 2.0,
            ..Limits::default()
        };
        let (ux, uy) = holonomic((100.0, 0.0), 0.0, (0.0, 0.0), &l, 0.1);
        assert!(((ux * ux + uy * uy).sqrt() - 2.0).abs() < 1e-12);
        let (ux, _) = holonomic((100.0, 0.0), 0.0, (0.95, 0.0), &l, 0.1);
        assert!((0.95 + ux * 0.1 - 1.0).abs() < 1e-12);
    }
}
