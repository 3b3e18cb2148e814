//! # isoswarm-core
//!
//! The mathematics and the controller of *Controlling Swarms of Robots Using Interpolated
//! Implicit Functions* (Chaimowicz, Michael, Kumar): thin-plate-spline implicit functions
//! fitted from constraint points, the paper's holonomic (eq. 1–3) and nonholonomic ER1
//! (eq. 10–11) control laws, the controller as a stepping component with a variable table, a
//! point-mass plant, and the paper's metrics. It knows no physics engine.
//!
//! ```
//! use isoswarm_core::implicit::{Constraint, ImplicitFunction};
//!
//! // A circle of radius 2 m: eight points on it, one inside.
//! let mut c: Vec<Constraint> = (0..8)
//!     .map(|i| {
//!         let a = i as f64 * std::f64::consts::TAU / 8.0;
//!         Constraint::new(2.0 * a.cos(), 2.0 * a.sin(), 0.0)
//!     })
//!     .collect();
//! c.push(Constraint::new(0.0, 0.0, -2.0));
//! let (f, report) = ImplicitFunction::fit(&c).unwrap();
//! assert!(report.condition < 1e12);
//! assert!(f.value(0.0, 0.0) < 0.0); // inside is negative
//! assert!(f.value(5.0, 0.0) > 0.0); // outside is positive
//! ```
#![warn(missing_docs)]

pub mod balance;
pub mod component;
pub mod contour;
pub mod control;
pub mod controller;
pub mod disjoint;
pub mod error;
pub mod fastmath;
pub mod frame;
pub mod grid;
pub mod implicit;
pub mod limits;
pub mod metrics;
pub mod output;
pub mod params;
pub mod pointmass;
pub mod scenario;
pub mod sealed;
pub mod sensing;
pub mod shapes;
pub mod sim;
pub mod stage;

pub use component::{Component, Variable, VariableTable};
pub use controller::{ArrayBuffer, LibraryEntry, SwarmController};
pub use error::{ComponentError, FitError, ShapeError};
pub use frame::{ControlOutput, SensorFrame, WheelSpeeds};
pub use implicit::{Constraint, FitReport, ImplicitFunction, Similarity};
pub use params::{ControllerParams, Law, RobotKind};
