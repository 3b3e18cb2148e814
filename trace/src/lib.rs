//! # isoswarm-trace
//!
//! MCAP traces of isoswarm runs: [`record`] writes them (Foxglove opens them with no custom
//! panel; the controller's channels carry protobuf schemas generated from its variable table),
//! [`read`] streams them back, [`replay`] feeds a trace's recorded inputs to a fresh
//! controller and compares every output, and [`import`] runs the controller open-loop on poses
//! that other tools logged; [`live`] serves a running trace to Foxglove and takes its
//! viewers' requests, and [`page`] serves the page a browser watches and draws from. The run loop and the controller live in `isoswarm-core`, which
//! knows no file format; this crate is the only one that links the MCAP writer.
//!
//! ```
//! use std::sync::atomic::AtomicBool;
//! use isoswarm_core::scenario::Scenario;
//! use isoswarm_core::sim::point_mass_runner;
//! use isoswarm_trace::record::{self, RecordOptions, Recorder, RecordingMeta, RobotGlyph};
//! use isoswarm_trace::replay::{ReplayOptions, replay};
//!
//! let mut s = Scenario::builtin("grasp_point_mass").unwrap();
//! s.duration = toml::Spanned::new(0..0, 1.0);
//! let (mut runner, _) = point_mass_runner(&s).unwrap();
//! let path = std::env::temp_dir().join(format!("isoswarm-doc-{}.mcap", std::process::id()));
//! let meta = RecordingMeta::from_scenario(&s, &runner.controller, RobotGlyph::Sphere { diameter: 2.0 * s.point_mass.radius });
//! let mut rec = Recorder::create(&path, &meta, RecordOptions::from_scenario(&s), &runner.controller)
//!     .unwrap();
//! let stop = AtomicBool::new(false);
//! record::run_recorded(&mut runner, &mut rec, s.duration_s(), &stop, |_, _| {}).unwrap();
//! rec.finish().unwrap();
//! // The same controller, fed the recorded inputs, gives the recorded outputs bit for bit.
//! assert!(replay(&path, &ReplayOptions::default()).unwrap().passed());
//! # std::fs::remove_file(&path).ok();
//! ```
#![warn(missing_docs)]

pub mod import;
pub mod live;
pub mod output;
pub mod page;
mod proto;
pub mod read;
pub mod record;
pub mod replay;
pub mod scene;
mod source;
