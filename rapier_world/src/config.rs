//! Plain, serde-deserialisable configuration of a world: arena, obstacles, sensing, odometry.

use serde::{Deserialize, Serialize};

use crate::er1::Er1Params;
use crate::error::{WorldError, finite, invalid, non_negative, positive};

/// The rectangular arena the robots live in, closed by static walls (m, world frame).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Arena {
    /// Left edge (m).
    pub min_x: f64,
    /// Bottom edge (m).
    pub min_y: f64,
    /// Right edge (m).
    pub max_x: f64,
    /// Top edge (m).
    pub max_y: f64,
}

impl Default for Arena {
    /// A 20 m × 20 m arena centred on the origin.
    fn default() -> Self {
        Self {
            min_x: -10.0,
            min_y: -10.0,
            max_x: 10.0,
            max_y: 10.0,
        }
    }
}

impl Arena {
    /// A square arena of half-size `half` (m) centred on the origin.
    ///
    /// ```
    /// let a = isoswarm_world::Arena::square(5.0);
    /// assert!(a.contains(-5.0, 4.9) && !a.contains(5.1, 0.0));
    /// ```
    pub fn square(half: f64) -> Self {
        Self {
            min_x: -half,
            min_y: -half,
            max_x: half,
            max_y: half,
        }
    }

    /// Whether the point lies inside the arena (edges included).
    pub fn contains(&self, x: f64, y: f64) -> bool {
        x >= self.min_x && x <= self.max_x && y >= self.min_y && y <= self.max_y
    }

    fn validate(&self) -> Result<(), WorldError> {
        for (n, v) in [
            ("arena.min_x", self.min_x),
            ("arena.min_y", self.min_y),
            ("arena.max_x", self.max_x),
            ("arena.max_y", self.max_y),
        ] {
            finite(n, v)?;
        }
        if self.max_x <= self.min_x {
            return Err(invalid(
                "arena.max_x",
                format!("must exceed min_x ({}), got {}", self.min_x, self.max_x),
            ));
        }
        if self.max_y <= self.min_y {
            return Err(invalid(
                "arena.max_y",
                format!("must exceed min_y ({}), got {}", self.min_y, self.max_y),
            ));
        }
        Ok(())
    }
}

/// A static obstacle inside the arena (m, world frame).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum Obstacle {
    /// A disc.
    Circle {
        /// Centre x (m).
        x: f64,
        /// Centre y (m).
        y: f64,
        /// Radius (m).
        radius: f64,
    },
    /// A simple polygon, vertices in order (either winding). Convex polygons become one convex
    /// collider; concave ones are decomposed into convex parts.
    Polygon {
        /// Vertices `[x, y]` (m).
        points: Vec<[f64; 2]>,
    },
}

impl Obstacle {
    pub(crate) fn validate(&self, i: usize) -> Result<(), WorldError> {
        match self {
            Obstacle::Circle { x, y, radius } => {
                finite(&format!("obstacles[{i}].x"), *x)?;
                finite(&format!("obstacles[{i}].y"), *y)?;
                positive(&format!("obstacles[{i}].radius"), *radius)
            }
            Obstacle::Polygon { points } => {
                let field = format!("obstacles[{i}].points");
                if points.len() < 3 {
                    return Err(invalid(
                        field,
                        format!("a polygon needs at least 3 points, got {}", points.len()),
                    ));
                }
                if let Some(k) = points
                    .iter()
                    .position(|p| !(p[0].is_finite() && p[1].is_finite()))
                {
                    return Err(invalid(format!("{field}[{k}]"), "must be finite"));
                }
                if signed_area(points).abs() < 1e-9 {
                    return Err(invalid(field, "the polygon has (almost) zero area"));
                }
                Ok(())
            }
        }
    }
}

/// The signed area of a polygon (shoelace formula), positive when counter-clockwise.
pub(crate) fn signed_area(points: &[[f64; 2]]) -> f64 {
    let n = points.len();
    let mut a = 0.0;
    for i in 0..n {
        let p = points[i];
        let q = points[(i + 1) % n];
        a += p[0] * q[1] - q[0] * p[1];
    }
    0.5 * a
}

/// Whether a polygon (either winding) is convex: all turns go the same way.
pub(crate) fn is_convex(points: &[[f64; 2]]) -> bool {
    let n = points.len();
    let mut sign = 0.0f64;
    for i in 0..n {
        let a = points[i];
        let b = points[(i + 1) % n];
        let c = points[(i + 2) % n];
        let cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
        if cross.abs() < 1e-12 {
            continue;
        }
        if sign == 0.0 {
            sign = cross.signum();
        } else if cross.signum() != sign {
            return false;
        }
    }
    true
}

/// How robots sense each other: the range-and-bearing sensor the paper assumes.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SensingParams {
    /// Sensing range R (m): a neighbour is seen when its pose point (axle centre) is within R
    /// of the sensing robot's.
    pub range: f64,
    /// Most neighbours reported per robot (the nearest ones).
    pub max_neighbours: usize,
    /// Standard deviation of the Gaussian noise added to each coordinate of a sensed relative
    /// position (m); 0 for exact sensing.
    pub noise_std: f64,
    /// Probability that a neighbour within range is missed in a given sensing call.
    pub dropout: f64,
}

impl Default for SensingParams {
    /// R = 2 m, 8 neighbours, no noise, no dropout.
    fn default() -> Self {
        Self {
            range: 2.0,
            max_neighbours: 8,
            noise_std: 0.0,
            dropout: 0.0,
        }
    }
}

impl SensingParams {
    fn validate(&self) -> Result<(), WorldError> {
        positive("sensing.range", self.range)?;
        non_negative("sensing.noise_std", self.noise_std)?;
        if !(self.dropout.is_finite() && (0.0..=1.0).contains(&self.dropout)) {
            return Err(invalid(
                "sensing.dropout",
                format!("must be a probability in [0, 1], got {}", self.dropout),
            ));
        }
        Ok(())
    }
}

/// Wheel-encoder odometry: how each robot estimates its own pose.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OdometryParams {
    /// If false, the world integrates no odometry: the sensor frame and
    /// [`PhysicsWorld::estimated_poses`](crate::PhysicsWorld::estimated_poses) report ground
    /// truth, and the encoder noise and scale errors have no effect.
    pub enabled: bool,
    /// Standard deviation of the additive noise on each measured wheel speed, per step (m/s).
    pub encoder_noise_std: f64,
    /// Standard deviation of each wheel's multiplicative scale error (dimensionless), drawn
    /// once per robot when it is added: the calibration error of wheel radius and slip.
    pub scale_error_std: f64,
}

impl Default for OdometryParams {
    /// Enabled, noise-free.
    fn default() -> Self {
        Self {
            enabled: true,
            encoder_noise_std: 0.0,
            scale_error_std: 0.0,
        }
    }
}

impl OdometryParams {
    fn validate(&self) -> Result<(), WorldError> {
        non_negative("odometry.encoder_noise_std", self.encoder_noise_std)?;
        non_negative("odometry.scale_error_std", self.scale_error_std)
    }
}

/// Everything needed to build a [`crate::PhysicsWorld`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WorldConfig {
    /// Fixed physics step (s).
    pub dt: f64,
    /// The arena.
    pub arena: Arena,
    /// Thickness of the arena walls (m); thick walls cannot be tunnelled through.
    pub wall_thickness: f64,
    /// Static obstacles.
    pub obstacles: Vec<Obstacle>,
    /// The robot model.
    pub robot: Er1Params,
    /// Neighbour sensing.
    pub sensing: SensingParams,
    /// Odometry.
    pub odometry: OdometryParams,
    /// Seed of the sensing and odometry noise (two independent ChaCha8 streams).
    pub seed: u64,
    /// Iterations of rapier's contact solver in each step (rapier's default, 4): fewer are
    /// faster where robots crowd, and change how contacts resolve.
    pub solver_iterations: usize,
}

impl Default for WorldConfig {
    /// 60 Hz, the default arena, no obstacles, the embedded ER1, default sensing and odometry.
    fn default() -> Self {
        Self {
            dt: 1.0 / 60.0,
            arena: Arena::default(),
            wall_thickness: 1.0,
            obstacles: Vec::new(),
            robot: Er1Params::default(),
            sensing: SensingParams::default(),
            odometry: OdometryParams::default(),
            seed: 0,
            solver_iterations: 4,
        }
    }
}

impl WorldConfig {
    /// Checks every field; the error names the first bad one (with its path, e.g. `robot.track_width`).
    pub fn validate(&self) -> Result<(), WorldError> {
        positive("dt", self.dt)?;
        positive("wall_thickness", self.wall_thickness)?;
        let n = i64::try_from(self.solver_iterations).unwrap_or(i64::MAX);
        isoswarm_core::limits::check_solver_iterations(n)
            .map_err(|e| invalid("solver_iterations", e))?;
        self.arena.validate()?;
        for (i, o) in self.obstacles.iter().enumerate() {
            o.validate(i)?;
        }
        self.robot.validate_at("robot.")?;
        self.sensing.validate()?;
        self.odometry.validate()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_world_config_reads_from_toml_with_defaults_filled_in() {
        let text = r#"
            dt = 0.01
            seed = 7
            [arena]
            min_x = -5.0
            min_y = -4.0
            max_x = 5.0
            max_y = 4.0
            [sensing]
            range = 1.5
            [[obstacles]]
            type = "circle"
            x = 1.0
            y = 2.0
            radius = 0.3
            [[obstacles]]
            type = "polygon"
            points = [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]
        "#;
        let c: WorldConfig = toml::from_str(text).unwrap();
        c.validate().unwrap();
        assert_eq!(c.dt, 0.01);
        assert_eq!(c.sensing.range, 1.5);
        assert_eq!(
            c.sensing.max_neighbours,
            SensingParams::default().max_neighbours
        );
        assert_eq!(c.obstacles.len(), 2);
        assert_eq!(c.robot, Er1Params::default());
        assert!(matches!(c.obstacles[0], Obstacle::Circle { radius, .. } if radius == 0.3));
        let err =
            toml::from_str::<WorldConfig>("[sensing]\nrange = 1.0\nrnage = 2.0\n").unwrap_err();
        assert!(err.to_string().contains("rnage"), "{err}");
    }

    #[test]
    fn convexity_and_area() {
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert!(is_convex(&square));
        assert!((signed_area(&square) - 1.0).abs() < 1e-12);
        let l = [
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ];
        assert!(!is_convex(&l));
    }
}
