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
    let t = [c, s]; // wheel rolling direction
    let n = [-s, c]; // wheel axis (lateral) direction
    let long_max = geom.traction_limit * dt;
    let circle = geom.friction_limit * dt;
    // The closed form first: it needs none of the effective masses below, and it is what
    // nearly every robot in a crowd takes every step.
    if warm.is_none()
        && let Some(acc) = exact_unsaturated(vel, t, n, geom, cmd, long_max, circle)
    {
        return acc;
    }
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
    for _ in 0..SWEEPS {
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

/// The fast path, taken by every robot whose tyres grip: the velocity a rolling robot must have
/// is known in closed form (axle centre at the mean rim speed along the heading, no sideways
/// speed, yaw rate `(v_r − v_l) / track`), and so is the least-norm split of the impulse that
/// produces it between the two patches (sideways impulse shared equally, the difference of the
/// longitudinal ones making the torque). If that split is inside every cap, it is what the
/// Gauss–Seidel iteration would converge to, computed exactly and at a tenth of the cost;
/// otherwise `None`, and the iteration handles the saturated case.
fn exact_unsaturated(
    vel: &mut BodyVelocity,
    t: [f64; 2],
    n: [f64; 2],
    geom: &WheelGeometry,
    cmd: WheelSpeeds,
    long_max: f64,
    circle: f64,
) -> Option<PatchImpulses> {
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
    let fits = |a: f64| a.abs() <= long_max && a * a + b * b <= circle * circle;
    if !(fits(a_l) && fits(a_r)) {
        return None;
    }
    vel.vx += (px * t[0] + py * n[0]) / geom.mass;
    vel.vy += (px * t[1] + py * n[1]) / geom.mass;
    vel.omega = w_target;
    Some([[a_l, b], [a_r, b]])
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
        assert!(
            exact_unsaturated(
                &mut fast,
                [c, s],
                [-s, c],
                &g,
                cmd,
                g.traction_limit * dt,
                g.friction_limit * dt
            )
            .is_some()
        );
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
