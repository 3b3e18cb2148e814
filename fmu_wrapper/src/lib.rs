//! # isoswarm-fmu
//!
//! The isoswarm controller, and the swarm of ER1 robots with it, as FMI 2.0 and 3.0
//! co-simulation FMUs: one cdylib exporting both standards' C API, a `modelDescription.xml`
//! generated from the component's variable table, and [`build_fmu`] to package them.
//!
//! The C entry points are thin: each goes through [`instance::guard`] (null checks, the state
//! machine, `catch_unwind`, error to status and a message to the importer's logger) and then
//! calls the same [`isoswarm_core::Component`] methods every other face uses.
//!
//! ```
//! use isoswarm_fmu::config::{FmiVersion, FmuConfig, ModelKind};
//! use isoswarm_fmu::{description, model};
//!
//! let config = FmuConfig::new(ModelKind::Controller, 3);
//! let library = model::fit_library(&config, None).unwrap();
//! let component = model::instantiate(&config, library).unwrap();
//! let xml = description::model_description(&config, FmiVersion::Fmi2, component.table());
//! assert!(xml.contains("name=\"wheel_left[3]\""));
//! ```
#![warn(missing_docs)]

pub mod bindings;
pub mod config;
pub mod controller_model;
pub mod description;
pub mod error;
pub mod fmi2;
pub mod fmi3;
pub mod instance;
pub mod model;
pub mod package;
pub mod swarm_model;

pub use config::{FmiVersion, FmuConfig, ModelKind};
pub use error::FmuError;
pub use package::{PackageOptions, build_fmu, build_fmu_with};
