//! The wheel model: two drive wheels as floor contact patches, solved as velocity-level
//! constraints with Coulomb and motor-torque caps (the "top-down car" pattern).
//!
//! Each physics step, before rapier integrates, every robot's velocity is corrected by impulses
//! at its two wheel contact points:
//!
//! * **longitudinal** (along the wheel): drive the patch's ground speed to the commanded rim
//!   speed, the impulse capped by `min(τ_max / r, μ N) · dt` — a velocity-controlled motor
//!   with a torque limit that cannot push harder than the tyre grips;
//! * **lateral** (across the wheel): cancel the patch's sideways speed, the impulse capped by
//!   `μ N · dt` — the no-side-slip constraint, which gives way when something pushes harder;
//! * the two impulses of one wheel together stay inside the friction circle `μ N · dt`.
//!
//! The four scalar constraints share one rigid body, so they are solved together by projected
//! Gauss–Seidel (sequential impulses with accumulated, clamped impulses), like a contact
//! solver. The caster is passive: it carries part of the weight and exerts no floor force.

use isoswarm_core::WheelSpeeds;

/// Planar velocity of a rigid body: its centre of mass's velocity and its yaw rate (world frame).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyVelocity {
    /// Centre-of-mass velocity, x (m/s).
    pub vx: f64,
    /// Centre-of-mass velocity, y (m/s).
    pub vy: f64,
    /// Yaw rate (rad/s).
    pub omega: f64,
}

impl BodyVelocity {
    /// Velocity of the body point at offset `r` (world frame) from the centre of mass.
    pub fn at(&self, r: [f64; 2]) -> [f64; 2] {
        [self.vx - self.omega * r[1], self.vy + self.omega * r[0]]
    }

    /// Applies impulse `j` (N s, world frame) at offset `r` from the centre of mass.
    pub(crate) fn apply(&mut self, j: [f64; 2], r: [f64; 2], inv_mass: f64, inv_inertia: f64) {
        self.vx += j[0] * inv_mass;
        self.vy += j[1] * inv_mass;
        self.omega += cross(r, j) * inv_inertia;
    }
}

/// What the wheel model needs to know about a robot (SI units).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelGeometry {
    /// Mass (kg).
    pub mass: f64,
    /// Moment of inertia about the centre of mass (kg m²).
    pub inertia: f64,
    /// Half the track width: each wheel's patch sits at body y = ±`half_track` on the axle (m).
    pub half_track: f64,
    /// Body-x position of the centre of mass relative to the axle centre (m).
    pub com_x: f64,
    /// Largest longitudinal force of one wheel (N): `min(τ_max / r, μ N)`.
    pub traction_limit: f64,
    /// Largest total floor force of one wheel (N): `μ N`.
    pub friction_limit: f64,
}

/// Most Gauss–Seidel sweeps. The coupling between the four constraints is weak for an ER1 (the
/// off-diagonal terms are a few percent of the diagonal), so a few sweeps converge; the loop
/// stops as soon as a sweep changes nothing.
const SWEEPS: usize = 8;

/// Floor impulses applied to one robot in one step (N s): `[left, right]`, each
/// `[longitudinal, lateral]` in the robot frame.
pub type PatchImpulses = [[f64; 2]; 2];

/// Corrects `vel` (the robot's velocity before this step's rapier solve) with the floor
/// impulses of both wheels, and returns them.
///
/// `theta` is the heading, `cmd` the commanded rim speeds (already clamped to the drive's
/// range), `dt` the step. Non-finite inputs are the caller's to reject: this function is the
/// hot path and does no checks.
pub fn apply_wheel_patches(
    vel: &mut BodyVelocity,
    theta: f64,
    geom: &WheelGeometry,
    cmd: WheelSpeeds,
    dt: f64,
) -> PatchImpulses {
    solve(vel, theta.sin_cos(), geom, cmd, dt, None)
}

/// [`apply_wheel_patches`] with the heading given as `theta.sin_cos()`, for a caller that
/// already has it (the world's step computes each heading's sine and cosine once).
pub(crate) fn apply_wheel_patches_sc(
    vel: &mut BodyVelocity,
    sin_cos: (f64, f64),
    geom: &WheelGeometry,
    cmd: WheelSpeeds,
    dt: f64,
) -> PatchImpulses {
    solve(vel, sin_cos, geom, cmd, dt, None)
}

/// Continues the floor solve of this step after something else (rapier's contacts) changed
/// `vel`: `acc` holds the floor impulses already applied this step and is updated in place.
/// The caps apply to the step's total, so a robot whose tyres were already at their limit
/// gets nothing more, and one standing still can resist a shove with its full grip.
pub fn continue_wheel_patches(
    vel: &mut BodyVelocity,
    theta: f64,
    geom: &WheelGeometry,
    cmd: WheelSpeeds,
    dt: f64,
    acc: &mut PatchImpulses,
) {
    continue_wheel_patches_sc(vel, theta.sin_cos(), geom, cmd, dt, acc);
}

/// [`continue_wheel_patches`] with the heading given as `theta.sin_cos()`.
pub(crate) fn continue_wheel_patches_sc(
    vel: &mut BodyVelocity,
    sin_cos: (f64, f64),
    geom: &WheelGeometry,
    cmd: WheelSpeeds,
    dt: f64,
    acc: &mut PatchImpulses,
) {
    *acc = solve(vel, sin_cos, geom, cmd, dt, Some(*acc));
}

fn solve(
    vel: &mut BodyVelocity,
    (s, c): (f64, f64),
    geom: &WheelGeometry,
    cmd: WheelSpeeds,
    dt: f64,
    warm: Option<PatchImpulses>,
) -> PatchImpulses {
    // The closed form first: it needs none of the effective masses of the iteration, and it
    // is what nearly every robot in a crowd takes every step (and most robots a contact
    // shoved).
    let p = Patches::new((s, c), geom, cmd, dt, warm);
    if let Some(acc) = exact_unsaturated(vel, &p) {
        return acc;
    }
    // Then the closed form with one or both motors at their cap: a robot accelerating after a
    // command change, or pushing back against a shove.
    if let Some(acc) = exact_motor_capped(vel, &p) {
        return acc;
    }
    iterate(vel, &p, SWEEPS)
}

/// Projected Gauss–Seidel over the four patch constraints, from the impulses `warm` (none:
/// zero), for at most `sweeps` sweeps; stops early once a sweep changes nothing.
fn iterate(vel: &mut BodyVelocity, p: &Patches<'_>, sweeps: usize) -> PatchImpulses {
    let (t, n, geom, cmd) = (p.t, p.n, p.geom, p.cmd);
    let (long_max, circle, warm) = (p.long_max, p.circle, p.warm);
    let (c, s) = (t[0], t[1]);
    let inv_m = 1.0 / geom.mass;
    let inv_i = 1.0 / geom.inertia;
    // Patch offsets from the centre of mass, world frame: body (−com_x, ±half_track) rotated.
    let offset = |y: f64| {
        let bx = -geom.com_x;
        [c * bx - s * y, s * bx + c * y]
    };
    let r = [offset(geom.half_track), offset(-geom.half_track)];
    // r[0] is the left wheel (+y), r[1] the right one.
    let target = [cmd.left, cmd.right];
    // Effective masses along each direction at each patch: 1 / (1/m + (r × d)² / I).
    let mut k_inv = [[0.0; 2]; 2];
    for w in 0..2 {
        for (d, dir) in [t, n].iter().enumerate() {
            let rc = cross(r[w], *dir);
            k_inv[w][d] = 1.0 / (inv_m + rc * rc * inv_i);
        }
    }
    let mut acc: PatchImpulses = warm.unwrap_or_default();
    for _ in 0..sweeps {
        let mut change: f64 = 0.0;
        for w in 0..2 {
            let old = acc[w];
            // Longitudinal: toward the commanded rim speed, within the motor's and tyre's cap.
            let vp = vel.at(r[w]);
            let err = dot(vp, t) - target[w];
            let long = (old[0] - err * k_inv[w][0]).clamp(-long_max, long_max);
            vel.apply(scale(t, long - old[0]), r[w], inv_m, inv_i);
            // Lateral: no side slip, within the tyre's grip.
            let vp = vel.at(r[w]);
            let err = dot(vp, n);
            let mut lat = (old[1] - err * k_inv[w][1]).clamp(-circle, circle);
            // Friction circle: traction and side grip share the same μ N (isotropic Coulomb
            // friction), so a wheel that is both driving and holding sideways slides sooner.
            let mut long_c = long;
            let norm = (long * long + lat * lat).sqrt();
            if norm > circle {
                let f = circle / norm;
                long_c *= f;
                lat *= f;
                vel.apply(scale(t, long_c - long), r[w], inv_m, inv_i);
            }
            vel.apply(scale(n, lat - old[1]), r[w], inv_m, inv_i);
            acc[w] = [long_c, lat];
            change = change
                .max((long_c - old[0]).abs())
                .max((lat - old[1]).abs());
        }
        // Converged: a further sweep would move no velocity by more than ~1e-9 m/s.
        if change < 1e-9 * geom.mass {
            break;
        }
    }
    acc
}

/// One robot's floor problem in a step, as the closed forms take it.
#[derive(Debug, Clone, Copy)]
struct Patches<'a> {
    /// Rolling direction of the wheels, `(cos θ, sin θ)`.
    t: [f64; 2],
    /// Wheel axis (sideways), `(−sin θ, cos θ)`.
    n: [f64; 2],
    geom: &'a WheelGeometry,
    cmd: WheelSpeeds,
    /// Cap on a wheel's longitudinal impulse over the step (N s).
    long_max: f64,
    /// Friction circle of a wheel's impulse over the step (N s).
    circle: f64,
    /// Floor impulses this step already applied (a solve continued after a contact).
    warm: Option<PatchImpulses>,
}

impl<'a> Patches<'a> {
    fn new(
        (s, c): (f64, f64),
        geom: &'a WheelGeometry,
        cmd: WheelSpeeds,
        dt: f64,
        warm: Option<PatchImpulses>,
    ) -> Self {
        Self {
            t: [c, s],
            n: [-s, c],
            geom,
            cmd,
            long_max: geom.traction_limit * dt,
            circle: geom.friction_limit * dt,
            warm,
        }
    }
}

/// The fast path, taken by every robot whose tyres grip: the velocity a rolling robot must have
/// is known in closed form (axle centre at the mean rim speed along the heading, no sideways
/// speed, yaw rate `(v_r − v_l) / track`), and so is the least-norm split of the impulse that
/// produces it between the two patches (sideways impulse shared equally, the difference of the
/// longitudinal ones making the torque). If that split is inside every cap, it is what the
/// Gauss–Seidel iteration would converge to, computed exactly and at a tenth of the cost;
/// otherwise `None`, and the iteration handles the saturated case.
///
/// With `warm` (the floor impulses this step already applied, before a contact changed the
/// velocity) the split is of the further impulse, and the caps apply to the totals: the
/// iteration from `warm` reaches the same velocity whenever those totals fit, since a rolling
/// robot's velocity is unique. (Its split between the patches may differ: the two sideways
/// impulses act on the body alike, so only their sum is fixed, and the least-norm split is
/// the one taken here.)
fn exact_unsaturated(vel: &mut BodyVelocity, p: &Patches<'_>) -> Option<PatchImpulses> {
    let (t, n, geom, cmd) = (p.t, p.n, p.geom, p.cmd);
    let (long_max, circle, warm) = (p.long_max, p.circle, p.warm);
    let h = geom.half_track;
    let cx = geom.com_x;
    // Current centre-of-mass velocity in the body frame.
    let ux = dot([vel.vx, vel.vy], t);
    let uy = dot([vel.vx, vel.vy], n);
    let w_target = (cmd.right - cmd.left) / (2.0 * h);
    let v_target = 0.5 * (cmd.left + cmd.right);
    // Centre of mass velocity of the rolling robot: axle velocity plus ω × (com − axle).
    let (px, py) = (
        geom.mass * (v_target - ux),
        geom.mass * (w_target * cx - uy),
    );
    let dl = geom.inertia * (w_target - vel.omega);
    // Patches at (−cx, ±h) from the centre of mass: the torque of the impulses is
    // −cx (b_l + b_r) + h (a_r − a_l) = ΔL.
    let diff = (dl + cx * py) / h;
    let (a_l, a_r) = (0.5 * (px - diff), 0.5 * (px + diff));
    let b = 0.5 * py;
    let total = match warm {
        None => [[a_l, b], [a_r, b]],
        Some(w) => [[w[0][0] + a_l, w[0][1] + b], [w[1][0] + a_r, w[1][1] + b]],
    };
    let fits = |[a, b]: [f64; 2]| a.abs() <= long_max && a * a + b * b <= circle * circle;
    if !(fits(total[0]) && fits(total[1])) {
        return None;
    }
    vel.vx += (px * t[0] + py * n[0]) / geom.mass;
    vel.vy += (px * t[1] + py * n[1]) / geom.mass;
    vel.omega = w_target;
    Some(total)
}

/// The exact solve when one or both motors are at their cap (`±long_max` for the step's total
/// longitudinal impulse of that wheel) and the tyres still grip sideways. In the robot frame
/// the unknowns are the further longitudinal impulses `a_l`, `a_r` and the total sideways one
/// `B` (the two sideways impulses act on the body alike); the constraints are the two patches'
/// rim speeds and no sideways speed, `K x = rhs` with `K` the constraints' effective inverse
/// mass (symmetric, positive definite). With box bounds on `a_l` and `a_r` this is a small
/// convex problem whose velocity is unique: each of the eight patterns of capped motors (the
/// unsaturated one is [`exact_unsaturated`]) is solved, and the one meeting its optimality
/// conditions is the answer: free impulses inside their bounds, a capped motor short of (or
/// past, when braking) its rim speed. If its impulses, `B` split equally, leave a wheel outside
/// the friction circle, `None`: the iteration handles a tyre that slides.
fn exact_motor_capped(vel: &mut BodyVelocity, p: &Patches<'_>) -> Option<PatchImpulses> {
    let (t, n, geom, cmd) = (p.t, p.n, p.geom, p.cmd);
    let (long_max, circle, warm) = (p.long_max, p.circle, p.warm);
    let (im, ii) = (1.0 / geom.mass, 1.0 / geom.inertia);
    let (h, cx) = (geom.half_track, geom.com_x);
    let ux = dot([vel.vx, vel.vy], t);
    let uy = dot([vel.vx, vel.vy], n);
    let w = vel.omega;
    // Rows: left rim speed, right rim speed, sideways speed of the patches (the same at
    // both: they sit on the axle, across the heading). Patches at (−cx, ±h) from the centre
    // of mass, so a patch's rim speed is ux ∓ h ω and its sideways speed uy − cx ω.
    let (hh, hc) = (h * h * ii, h * cx * ii);
    let k = [
        [im + hh, im - hh, hc],
        [im - hh, im + hh, -hc],
        [hc, -hc, im + cx * cx * ii],
    ];
    let rhs = [cmd.left - ux + h * w, cmd.right - ux - h * w, cx * w - uy];
    let w0 = warm.unwrap_or_default();
    // Bounds of the further longitudinal impulses: the totals stay within the motor's cap.
    let lo = [-long_max - w0[0][0], -long_max - w0[1][0]];
    let hi = [long_max - w0[0][0], long_max - w0[1][0]];
    // 0: free, 1: at its lower bound, 2: at its upper bound; (0, 0) is not tried here.
    for pattern in 1..9 {
        let cap = [pattern % 3, pattern / 3];
        let mut x = [0.0; 3];
        for wheel in 0..2 {
            x[wheel] = match cap[wheel] {
                1 => lo[wheel],
                2 => hi[wheel],
                _ => 0.0,
            };
        }
        // The free unknowns' equations, with the capped impulses moved to the right.
        let r = |row: usize, x: &[f64; 3]| {
            rhs[row]
                - (0..2)
                    .filter(|&j| cap[j] != 0)
                    .map(|j| k[row][j] * x[j])
                    .sum::<f64>()
        };
        match cap {
            [0, _] => {
                // Unknowns a_l and B.
                let (b0, b2) = (r(0, &x), r(2, &x));
                let det = k[0][0] * k[2][2] - k[0][2] * k[2][0];
                x[0] = (b0 * k[2][2] - k[0][2] * b2) / det;
                x[2] = (k[0][0] * b2 - k[2][0] * b0) / det;
            }
            [_, 0] => {
                // Unknowns a_r and B.
                let (b1, b2) = (r(1, &x), r(2, &x));
                let det = k[1][1] * k[2][2] - k[1][2] * k[2][1];
                x[1] = (b1 * k[2][2] - k[1][2] * b2) / det;
                x[2] = (k[1][1] * b2 - k[2][1] * b1) / det;
            }
            _ => x[2] = r(2, &x) / k[2][2],
        }
        let optimal = (0..2).all(|j| {
            let residual = (0..3).map(|c| k[j][c] * x[c]).sum::<f64>() - rhs[j];
            match cap[j] {
                0 => x[j] >= lo[j] && x[j] <= hi[j],
                // Braking as hard as it may and still faster than commanded, or driving as
                // hard as it may and still slower.
                1 => residual >= 0.0,
                _ => residual <= 0.0,
            }
        });
        if !optimal {
            continue;
        }
        let total = [
            [w0[0][0] + x[0], w0[0][1] + 0.5 * x[2]],
            [w0[1][0] + x[1], w0[1][1] + 0.5 * x[2]],
        ];
        if total.iter().any(|&[a, b]| a * a + b * b > circle * circle) {
            return None;
        }
        let s = x[0] + x[1];
        vel.vx += (s * t[0] + x[2] * n[0]) * im;
        vel.vy += (s * t[1] + x[2] * n[1]) * im;
        vel.omega += (h * (x[1] - x[0]) - cx * x[2]) * ii;
        return Some(total);
    }
    None
}

/// Longitudinal ground speed of each wheel patch (m/s) for a body with velocity `vel` and
/// heading `theta`: what the wheel encoders of a robot measure when its tyres do not spin on
/// the floor. Lateral slip is invisible to them. Returns `[left, right]`.
pub fn patch_ground_speeds(vel: &BodyVelocity, theta: f64, geom: &WheelGeometry) -> [f64; 2] {
    patch_ground_speeds_sc(vel, theta.sin_cos(), geom)
}

/// [`patch_ground_speeds`] with the heading given as `theta.sin_cos()`.
pub(crate) fn patch_ground_speeds_sc(
    vel: &BodyVelocity,
    (s, c): (f64, f64),
    geom: &WheelGeometry,
) -> [f64; 2] {
    let t = [c, s];
    let bx = -geom.com_x;
    let mut out = [0.0; 2];
    for (w, y) in [geom.half_track, -geom.half_track].into_iter().enumerate() {
        let r = [c * bx - s * y, s * bx + c * y];
        out[w] = dot(vel.at(r), t);
    }
    out
}

fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
fn scale(a: [f64; 2], k: f64) -> [f64; 2] {
    [a[0] * k, a[1] * k]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn geom() -> WheelGeometry {
        WheelGeometry {
            mass: 11.5,
            inertia: 0.38,
            half_track: 0.19,
            com_x: -0.05,
            traction_limit: 18.0,
            friction_limit: 32.0,
        }
    }

    #[test]
    fn unsaturated_command_is_met_exactly_in_one_step() {
        let mut v = BodyVelocity {
            vx: 0.0,
            vy: 0.0,
            omega: 0.0,
        };
        // A big dt makes the caps irrelevant.
        apply_wheel_patches(
            &mut v,
            0.3,
            &geom(),
            WheelSpeeds {
                left: 0.2,
                right: 0.3,
            },
            10.0,
        );
        let s = patch_ground_speeds(&v, 0.3, &geom());
        assert!(
            (s[0] - 0.2).abs() < 1e-9 && (s[1] - 0.3).abs() < 1e-9,
            "{s:?}"
        );
        assert!((v.omega - 0.1 / 0.38).abs() < 1e-9);
    }

    #[test]
    fn the_closed_form_agrees_with_the_iteration() {
        let g = geom();
        let dt = 1.0 / 60.0;
        let theta: f64 = 0.7;
        let (s, c) = theta.sin_cos();
        // Rolling a little slower and straighter than commanded, and slipping sideways a bit.
        let start = BodyVelocity {
            vx: 0.23 * c + 0.005 * s,
            vy: 0.23 * s - 0.005 * c,
            omega: 0.06,
        };
        let cmd = WheelSpeeds {
            left: 0.22,
            right: 0.25,
        };
        let mut fast = start;
        assert!(exact_unsaturated(&mut fast, &Patches::new((s, c), &g, cmd, dt, None)).is_some());
        // The iteration alone, from the same start.
        let mut slow = start;
        let mut acc: PatchImpulses = [[0.0; 2]; 2];
        let r = |y: f64| [c * -g.com_x - s * y, s * -g.com_x + c * y];
        for _ in 0..200 {
            for (w, y) in [g.half_track, -g.half_track].into_iter().enumerate() {
                let target = if w == 0 { cmd.left } else { cmd.right };
                for (d, dir) in [[c, s], [-s, c]].into_iter().enumerate() {
                    let rc = cross(r(y), dir);
                    let k = 1.0 / (1.0 / g.mass + rc * rc / g.inertia);
                    let err = dot(slow.at(r(y)), dir) - if d == 0 { target } else { 0.0 };
                    let dl = -err * k;
                    acc[w][d] += dl;
                    slow.apply(scale(dir, dl), r(y), 1.0 / g.mass, 1.0 / g.inertia);
                }
            }
        }
        assert!(
            (fast.vx - slow.vx).abs() < 1e-9
                && (fast.vy - slow.vy).abs() < 1e-9
                && (fast.omega - slow.omega).abs() < 1e-9,
            "{fast:?} vs {slow:?}"
        );
    }

    /// The iteration alone (no closed form) from `start` and the impulses `warm`, run until a
    /// sweep changes nothing: the velocity and the accumulated impulses.
    fn converged(
        start: BodyVelocity,
        theta: f64,
        g: &WheelGeometry,
        cmd: WheelSpeeds,
        dt: f64,
        warm: Option<PatchImpulses>,
    ) -> (BodyVelocity, PatchImpulses) {
        let mut v = start;
        let acc = iterate(
            &mut v,
            &Patches::new(theta.sin_cos(), g, cmd, dt, warm),
            100_000,
        );
        (v, acc)
    }

    #[test]
    fn after_a_shove_the_closed_form_agrees_with_the_iteration_from_the_impulses_applied() {
        let g = geom();
        let dt = 1.0 / 60.0;
        let theta: f64 = -2.1;
        let (s, c) = theta.sin_cos();
        let cmd = WheelSpeeds {
            left: 0.31,
            right: 0.27,
        };
        // Rolling as commanded, then a contact shoved the robot sideways and slowed it.
        let shoved = BodyVelocity {
            vx: 0.25 * c + 0.03 * s,
            vy: 0.25 * s - 0.03 * c,
            omega: -0.15,
        };
        // What the tyres had already spent this step, from the solve before the contact.
        let warm = [[0.05, -0.02], [0.04, 0.03]];
        let mut fast = shoved;
        let total = exact_unsaturated(&mut fast, &Patches::new((s, c), &g, cmd, dt, Some(warm)))
            .expect("within the caps: the closed form applies");
        let (slow, slow_acc) = converged(shoved, theta, &g, cmd, dt, Some(warm));
        assert!(
            (fast.vx - slow.vx).abs() < 1e-9
                && (fast.vy - slow.vy).abs() < 1e-9
                && (fast.omega - slow.omega).abs() < 1e-9,
            "{fast:?} vs {slow:?}"
        );
        // It rolls as commanded: the patches' ground speeds are the rim speeds.
        let speeds = patch_ground_speeds(&fast, theta, &g);
        assert!((speeds[0] - cmd.left).abs() < 1e-9 && (speeds[1] - cmd.right).abs() < 1e-9);
        // The totals fit the caps; the longitudinal ones are unique and match the iteration's,
        // and only the sum of the sideways ones is (the two act on the body alike).
        for w in 0..2 {
            assert!(total[w][0].abs() <= g.traction_limit * dt);
            assert!(total[w][0].hypot(total[w][1]) <= g.friction_limit * dt);
            assert!(
                (total[w][0] - slow_acc[w][0]).abs() < 1e-9,
                "{total:?} vs {slow_acc:?}"
            );
        }
        let lateral = |a: PatchImpulses| a[0][1] + a[1][1];
        assert!((lateral(total) - lateral(slow_acc)).abs() < 1e-9);
    }

    #[test]
    fn after_a_shove_past_what_the_tyres_have_left_the_iteration_takes_over() {
        let g = geom();
        let dt = 1.0 / 60.0;
        let circle = g.friction_limit * dt;
        let cmd = WheelSpeeds {
            left: 0.0,
            right: 0.0,
        };
        // Standing still, shoved sideways at 0.3 m/s: holding it takes 11.5 × 0.3 = 3.45 N s,
        // more than both tyres' 2 × 32 / 60 ≈ 1.07 N s of grip for the step.
        let shoved = BodyVelocity {
            vx: 0.0,
            vy: 0.3,
            omega: 0.0,
        };
        let mut v = shoved;
        assert!(
            exact_unsaturated(
                &mut v,
                &Patches::new((0.0, 1.0), &g, cmd, dt, Some([[0.0; 2]; 2]))
            )
            .is_none()
        );
        assert_eq!(v, shoved, "the closed form left the velocity alone");
        // Spent grip counts too: the same shove at a tenth, once the tyres spent nearly all
        // their grip before the contact.
        let small = BodyVelocity { vy: 0.03, ..shoved };
        let spent = [[0.0, -0.95 * circle], [0.0, -0.95 * circle]];
        let mut v = small;
        assert!(
            exact_unsaturated(&mut v, &Patches::new((0.0, 1.0), &g, cmd, dt, Some(spent)))
                .is_none()
        );
        let mut v = small;
        let total = solve(&mut v, (0.0, 1.0), &g, cmd, dt, Some(spent));
        for w in total {
            assert!(w[0].hypot(w[1]) <= circle * (1.0 + 1e-12), "{total:?}");
        }
        assert!(v.vy > 0.0, "the robot slides on: {v:?}");
    }

    /// Over many random states, commands and impulses already applied: wherever a closed form
    /// applies, it ends at the velocity the iteration converges to, and the closed form for
    /// capped motors applies in a good share of them; whatever path the solve takes, the
    /// impulses stay within the motor's cap and the friction circle. (Where a tyre slides, the
    /// solve's eight sweeps stop short of full convergence, up to ~1e-4 m/s here: that is the
    /// iteration's own accuracy, not checked against its limit.)
    #[test]
    fn every_closed_form_ends_where_the_iteration_converges() {
        use rand::{Rng, SeedableRng};
        let g = geom();
        let dt = 1.0 / 60.0;
        let (long_max, circle) = (g.traction_limit * dt, g.friction_limit * dt);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
        let (mut unsaturated, mut capped) = (0, 0);
        let cases = 4000;
        for case in 0..cases {
            let theta: f64 = rng.random_range(-3.1..3.1);
            let (s, c) = theta.sin_cos();
            let (fwd, side) = (rng.random_range(-0.6..0.6), rng.random_range(-0.08..0.08));
            let start = BodyVelocity {
                vx: fwd * c - side * s,
                vy: fwd * s + side * c,
                omega: rng.random_range(-2.5..2.5),
            };
            // Half the commands are close to how the robot rolls now, half anywhere.
            let [l, r] = patch_ground_speeds(&start, theta, &g);
            let near = case % 4 < 2;
            let mut pick = |now: f64| {
                if near {
                    (now + rng.random_range(-0.03..0.03)).clamp(-0.5, 0.5)
                } else {
                    rng.random_range(-0.5..0.5)
                }
            };
            let cmd = WheelSpeeds {
                left: pick(l),
                right: pick(r),
            };
            // Half the cases continue after a contact, with impulses inside the caps.
            let warm = (case % 2 == 1).then(|| {
                let mut w = [[0.0; 2]; 2];
                for wheel in &mut w {
                    wheel[0] = rng.random_range(-1.0..1.0) * long_max;
                    wheel[1] = rng.random_range(-0.5..0.5) * circle;
                }
                w
            });
            let mut v = start;
            let total = solve(&mut v, (s, c), &g, cmd, dt, warm);
            for [a, b] in total {
                assert!(
                    a.abs() <= long_max * (1.0 + 1e-12),
                    "case {case}: {total:?}"
                );
                assert!(
                    a.hypot(b) <= circle * (1.0 + 1e-9),
                    "case {case}: {total:?}"
                );
            }
            let (slow, _) = converged(start, theta, &g, cmd, dt, warm);
            let off = |v: BodyVelocity| {
                (v.vx - slow.vx)
                    .abs()
                    .max((v.vy - slow.vy).abs())
                    .max((v.omega - slow.omega).abs())
            };
            let problem = Patches::new((s, c), &g, cmd, dt, warm);
            let mut v = start;
            if exact_unsaturated(&mut v, &problem).is_some() {
                unsaturated += 1;
                assert!(off(v) < 1e-7, "case {case}, unsaturated: {v:?} vs {slow:?}");
                continue;
            }
            let mut v = start;
            if exact_motor_capped(&mut v, &problem).is_some() {
                capped += 1;
                assert!(off(v) < 1e-7, "case {case}, capped: {v:?} vs {slow:?}");
            }
        }
        assert!(
            unsaturated > cases / 10 && capped > cases / 5,
            "of {cases} cases, {unsaturated} took the unsaturated closed form and {capped} the capped one"
        );
    }

    #[test]
    fn traction_is_capped_by_the_motor() {
        let mut v = BodyVelocity::default();
        let g = geom();
        let dt = 1.0 / 60.0;
        let imp = apply_wheel_patches(
            &mut v,
            0.0,
            &g,
            WheelSpeeds {
                left: 0.5,
                right: 0.5,
            },
            dt,
        );
        assert!((imp[0][0] - g.traction_limit * dt).abs() < 1e-12);
        assert!((v.vx - 2.0 * g.traction_limit * dt / g.mass).abs() < 1e-9);
    }
}
