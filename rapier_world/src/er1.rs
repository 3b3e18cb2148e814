//! The Evolution Robotics ER1: its parameters (from `models/er1.toml`) and the quantities the
//! wheel model derives from them (mass, inertia, wheel and caster loads, traction limits).

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::error::{WorldError, finite, invalid, non_negative, positive};

/// The embedded default parameter file, so `Er1Params::default()` needs no file system.
const EMBEDDED: &str = include_str!("../../models/er1.toml");

/// Physical parameters of one ER1 robot (SI units). The body frame has its origin at the axle
/// centre, +x forward, +y left; every `*_x` position is along body x.
///
/// Where each figure comes from is written next to it in `models/er1.toml`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Er1Params {
    /// Where the figures come from (free text).
    #[serde(default)]
    pub source: String,
    /// Mass of the robot without its laptop (kg).
    pub chassis_mass: f64,
    /// Mass of the laptop it carries (kg); 0 for none.
    pub laptop_mass: f64,
    /// Length of the rectangular footprint along body x (m).
    pub footprint_length: f64,
    /// Width of the rectangular footprint along body y (m).
    pub footprint_width: f64,
    /// Body-x position of the footprint's centre relative to the axle centre (m).
    pub footprint_center_x: f64,
    /// Height of the robot (m); only drawn, the physics is planar.
    pub height: f64,
    /// Drive wheel radius (m).
    pub wheel_radius: f64,
    /// Distance between the two drive-wheel contact patches (m).
    pub track_width: f64,
    /// Body-x position of the caster's contact point (m).
    pub caster_x: f64,
    /// Body-x position of the centre of mass (m); must lie between the axle and the caster.
    pub center_of_mass_x: f64,
    /// Largest wheel rim speed the drive accepts (m/s); commands are clamped to it.
    pub max_wheel_speed: f64,
    /// Torque limit of each wheel's drive, at the wheel (N m).
    pub motor_torque_limit: f64,
    /// Coulomb friction coefficient between tyre and floor.
    pub tyre_friction: f64,
    /// Friction coefficient of the chassis against walls and other robots (rapier contacts).
    pub chassis_friction: f64,
    /// Gravitational acceleration (m/s²), which sets the wheel and caster loads.
    pub gravity: f64,
}

impl Default for Er1Params {
    /// The parameters of `models/er1.toml`, embedded at compile time.
    fn default() -> Self {
        // The embedded file is checked by a unit test, so this cannot fail in a released build.
        Self::from_toml_str(EMBEDDED, "embedded models/er1.toml")
            .expect("embedded models/er1.toml is valid (checked by a unit test)")
    }
}

impl Er1Params {
    /// Parses and validates parameters from TOML text; `origin` names the text in errors.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, WorldError> {
        let p: Self = toml::from_str(text).map_err(|e| WorldError::Parse {
            origin: origin.to_string(),
            message: e.to_string(),
        })?;
        p.validate()?;
        Ok(p)
    }

    /// Reads, parses and validates a parameter file.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, WorldError> {
        let path = path.as_ref();
        let text = isoswarm_core::limits::read_text(path).map_err(|source| WorldError::Io {
            path: path.to_path_buf(),
            source,
        })?;
        Self::from_toml_str(&text, &path.display().to_string())
    }

    /// Checks every field; the error names the first bad one.
    pub fn validate(&self) -> Result<(), WorldError> {
        self.validate_at("")
    }

    /// As [`Self::validate`], with `prefix` (e.g. `robot.`) put before field names.
    pub(crate) fn validate_at(&self, prefix: &str) -> Result<(), WorldError> {
        let f = |name: &str| format!("{prefix}{name}");
        positive(&f("chassis_mass"), self.chassis_mass)?;
        non_negative(&f("laptop_mass"), self.laptop_mass)?;
        positive(&f("footprint_length"), self.footprint_length)?;
        positive(&f("footprint_width"), self.footprint_width)?;
        finite(&f("footprint_center_x"), self.footprint_center_x)?;
        positive(&f("height"), self.height)?;
        positive(&f("wheel_radius"), self.wheel_radius)?;
        positive(&f("track_width"), self.track_width)?;
        finite(&f("caster_x"), self.caster_x)?;
        finite(&f("center_of_mass_x"), self.center_of_mass_x)?;
        positive(&f("max_wheel_speed"), self.max_wheel_speed)?;
        positive(&f("motor_torque_limit"), self.motor_torque_limit)?;
        positive(&f("tyre_friction"), self.tyre_friction)?;
        non_negative(&f("chassis_friction"), self.chassis_friction)?;
        positive(&f("gravity"), self.gravity)?;
        if self.caster_x == 0.0 {
            return Err(invalid(
                f("caster_x"),
                "the caster cannot sit on the axle (the robot would tip)",
            ));
        }
        // The robot stands on three points; with the centre of mass outside the segment from
        // the axle to the caster it would tip over and the load split below would go negative.
        let s = self.center_of_mass_x / self.caster_x;
        if !(0.0..1.0).contains(&s) {
            return Err(invalid(
                f("center_of_mass_x"),
                format!(
                    "must lie between the axle (0) and the caster ({}), got {}",
                    self.caster_x, self.center_of_mass_x
                ),
            ));
        }
        // The axle centre is the pose point: the footprint must contain it, so the broad phase
        // always holds a robot's pose point inside its collider's bounding box.
        let half = 0.5 * self.footprint_length;
        if (self.footprint_center_x).abs() > half {
            return Err(invalid(
                f("footprint_center_x"),
                format!(
                    "the footprint must contain the axle centre, got centre {} for length {}",
                    self.footprint_center_x, self.footprint_length
                ),
            ));
        }
        Ok(())
    }

    /// Total mass, chassis plus laptop (kg).
    pub fn mass(&self) -> f64 {
        self.chassis_mass + self.laptop_mass
    }

    /// Moment of inertia about the vertical axis through the centre of mass (kg m²): the mass
    /// spread uniformly over the footprint (the usual first guess for a box-frame robot), moved
    /// to the centre of mass with the parallel-axis theorem.
    pub fn inertia(&self) -> f64 {
        let m = self.mass();
        let l = self.footprint_length;
        let w = self.footprint_width;
        let d = self.footprint_center_x - self.center_of_mass_x;
        m * (l * l + w * w) / 12.0 + m * d * d
    }

    /// Normal loads (N): `(each drive wheel, caster)`, from the moment balance of the weight
    /// about the axle. The robot is symmetric left-right, so the wheels share equally.
    pub fn normal_loads(&self) -> (f64, f64) {
        let w = self.mass() * self.gravity;
        let caster = w * self.center_of_mass_x / self.caster_x;
        (0.5 * (w - caster), caster)
    }

    /// Largest longitudinal force one wheel can put on the floor (N): the motor's torque over
    /// the wheel radius, or the tyre's friction μ·N, whichever is smaller.
    pub fn traction_limit(&self) -> f64 {
        let (n, _) = self.normal_loads();
        (self.motor_torque_limit / self.wheel_radius).min(self.tyre_friction * n)
    }

    /// Largest total floor force one wheel can take, in any direction (N): μ·N.
    pub fn wheel_friction_limit(&self) -> f64 {
        self.tyre_friction * self.normal_loads().0
    }

    /// Largest lateral force both wheels together hold before the robot slides sideways (N).
    /// Less than μ·m·g: the caster is frictionless and carries part of the weight.
    pub fn lateral_holding_force(&self) -> f64 {
        2.0 * self.wheel_friction_limit()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_file_parses_and_validates() {
        let p = Er1Params::from_toml_str(EMBEDDED, "embedded").unwrap();
        assert_eq!(p.wheel_radius, 0.055);
        assert_eq!(p.track_width, 0.38);
        assert!((p.mass() - 11.5).abs() < 1e-12);
    }

    #[test]
    fn loads_sum_to_the_weight() {
        let p = Er1Params::default();
        let (n, c) = p.normal_loads();
        assert!((2.0 * n + c - p.mass() * p.gravity).abs() < 1e-9);
        assert!(c > 0.0 && n > c);
    }
}
