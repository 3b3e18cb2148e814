//! Headings with their sine and cosine, cached so that a robot the step did not turn costs no
//! second `atan2` or `sin_cos`; and the wrap of angles to (−π, π].

use rapier2d::math::Rotation;

/// A heading (rad) with its sine and cosine.
#[derive(Debug, Clone, Copy)]
pub(super) struct Heading {
    pub(super) theta: f64,
    sin: f64,
    cos: f64,
}

impl Default for Heading {
    /// No heading: NaN matches no key, so the first lookup computes.
    fn default() -> Self {
        Self {
            theta: f64::NAN,
            sin: f64::NAN,
            cos: f64::NAN,
        }
    }
}

impl Heading {
    pub(super) fn of(theta: f64) -> Self {
        let (sin, cos) = theta.sin_cos();
        Self { theta, sin, cos }
    }

    /// The heading of a body's rotation (rapier's unit complex number `(re, im)`, in f32): its
    /// angle, with the components, renormalised in f64, as sine and cosine. They are the
    /// orientation rapier has for the body (its collider is placed with them), and they cost a
    /// square root where `theta.sin_cos()` costs a libm call.
    pub(super) fn of_rotation(rot: &Rotation) -> Self {
        let theta = rot.angle() as f64;
        let (re, im) = (rot.re as f64, rot.im as f64);
        let inv = 1.0 / (re * re + im * im).sqrt();
        if !inv.is_finite() {
            // Not a rotation (zero or non-finite): the checks after the step quarantine the
            // body; until then its heading is that of its angle.
            return Self::of(theta);
        }
        Self {
            theta,
            sin: im * inv,
            cos: re * inv,
        }
    }

    pub(super) fn sin_cos(&self) -> (f64, f64) {
        (self.sin, self.cos)
    }

    /// `theta.sin_cos()`, computed only if `theta` is not the heading held (bit for bit). For
    /// headings made by [`Self::of`] only (the odometry's): one made by [`Self::of_rotation`]
    /// holds its rotation's components, not `theta.sin_cos()`.
    pub(super) fn sin_cos_of(&mut self, theta: f64) -> (f64, f64) {
        if theta.to_bits() != self.theta.to_bits() {
            *self = Self::of(theta);
        }
        self.sin_cos()
    }
}

/// The [`Heading`] of a body's rotation (a unit complex number in f32), with the rotation it
/// came from. Compared bit for bit: ±0 differ (`atan2(±0, −1)` is ±π).
#[derive(Debug, Clone, Copy)]
pub(super) struct HeadingCache {
    re: u32,
    im: u32,
    heading: Heading,
}

impl Default for HeadingCache {
    fn default() -> Self {
        // A NaN rotation: no body has one that passes the finiteness checks.
        Self {
            re: f32::NAN.to_bits(),
            im: f32::NAN.to_bits(),
            heading: Heading::default(),
        }
    }
}

impl HeadingCache {
    pub(super) fn heading_of(&mut self, rot: &Rotation) -> Heading {
        let (re, im) = (rot.re.to_bits(), rot.im.to_bits());
        if re != self.re || im != self.im {
            *self = Self {
                re,
                im,
                heading: Heading::of_rotation(rot),
            };
        }
        self.heading
    }
}

/// Wraps an angle to (−π, π].
pub(super) fn wrap_angle(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    // `rem_euclid` without its `fmod` for the usual |a| < 2π (where `a % t` is exactly `a`):
    // the same result bit for bit.
    let mut r = if a.abs() < t {
        if a < 0.0 { a + t } else { a }
    } else {
        a.rem_euclid(t)
    };
    if r > std::f64::consts::PI {
        r -= t;
    }
    r
}
