//! A scenario's plant and controller coupled by the core's run loop, whatever the robot model.

use isoswarm_core::pointmass::PointMassWorld;
use isoswarm_core::scenario::{RobotModel, Scenario, ScenarioError};
use isoswarm_core::shapes::Shape;
use isoswarm_core::sim::{Runner, point_mass_runner};
use isoswarm_trace::record::RobotGlyph;
use isoswarm_world::{Er1Params, Er1Plant, er1_runner_with};

/// The coupled run of one plant kind.
pub enum Coupled {
    /// Point masses (the core's plant).
    PointMass(Box<Runner<PointMassWorld>>),
    /// ER1s in the rapier world.
    Er1(Box<Runner<Er1Plant>>),
}

/// Runs `$body` with `$r` bound to the coupled run's [`Runner`], whatever the plant.
#[macro_export]
macro_rules! with_runner {
    ($coupled:expr, $r:ident => $body:expr) => {
        match $coupled {
            $crate::Coupled::PointMass($r) => $body,
            $crate::Coupled::Er1($r) => $body,
        }
    };
}

impl Coupled {
    /// The run `s` describes, with the default ER1 model; also returns the scheduled shapes.
    pub fn new(s: &Scenario) -> Result<(Self, Vec<Shape>), ScenarioError> {
        Self::with_robot(s, Er1Params::default())
    }

    /// [`Self::new`] with a given ER1 model (unused for point masses).
    pub fn with_robot(s: &Scenario, robot: Er1Params) -> Result<(Self, Vec<Shape>), ScenarioError> {
        Ok(match s.robots.model {
            RobotModel::PointMass => {
                let (r, shapes) = point_mass_runner(s)?;
                (Self::PointMass(Box::new(r)), shapes)
            }
            RobotModel::Er1 => {
                let (r, shapes) = er1_runner_with(s, robot)?;
                (Self::Er1(Box::new(r)), shapes)
            }
        })
    }

    /// Simulated time (s).
    pub fn time(&self) -> f64 {
        with_runner!(self, r => r.time())
    }
}

/// How a scenario's robots are drawn in its trace: a sphere of the point-mass radius, or the
/// ER1's footprint box at its height.
pub fn robot_glyph(s: &Scenario, robot: &Er1Params) -> RobotGlyph {
    match s.robots.model {
        RobotModel::PointMass => RobotGlyph::Sphere {
            diameter: 2.0 * s.point_mass.radius,
        },
        RobotModel::Er1 => RobotGlyph::Box {
            length: robot.footprint_length,
            width: robot.footprint_width,
            height: robot.height,
        },
    }
}
