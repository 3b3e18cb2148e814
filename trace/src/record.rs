//! MCAP recording of a run: the one module that owns the MCAP writer.
//!
//! A [`Recorder`] writes a self-contained, indexed, zstd-chunked MCAP file. Every timestamp
//! (`log_time` and `publish_time`) is **simulated** time in nanoseconds, never the wall clock.
//! [`Recorder::finish`] must be called and its error handled: the MCAP writer's `Drop` would
//! finish the file too but swallow any error.
//!
//! # What a trace holds
//!
//! Metadata records (written before any message, so a streaming reader has them first):
//!
//! | name | keys |
//! | --- | --- |
//! | `isoswarm` | `crate_version`, `format_version` ([`TRACE_FORMAT_VERSION`]), `robots`, `max_neighbours`, `control_dt` (s, the controller's step, when known; older traces lack it) |
//! | `scenario` | `name`, `toml` (the scenario file's text) |
//! | `shape` (one per library entry) | `index`, `name`, `function` (the [`ImplicitFunction`] as JSON), `source_toml` (if known) |
//!
//! The scenario text and each shape's source TOML are also attachments (`scenario.toml`,
//! `shapes/<name>.toml`, media type `application/toml`) so that viewers list them.
//!
//! Channels:
//!
//! | topic | schema (encoding) | message encoding | when |
//! | --- | --- | --- | --- |
//! | `/controller/inputs` | `isoswarm.ControllerInputs` (protobuf) | protobuf | every macro step |
//! | `/controller/outputs` | `isoswarm.ControllerOutputs` (protobuf) | protobuf | every macro step |
//! | `/controller/parameters` | `isoswarm.ControllerParameters` (protobuf) | protobuf | at start and on change |
//! | `/controller/function` | `isoswarm.FunctionBroadcast` (jsonschema) | json | at each function switch |
//! | `/truth/poses` | `isoswarm.TruthPoses` (protobuf) | protobuf | at [`RecordOptions::truth_hz`] |
//! | `/scene` | `foxglove.SceneUpdate` (jsonschema) | json | robots at [`RecordOptions::scene_hz`], the zero contour at each switch |
//! | `/function/grid` | `foxglove.Grid` (jsonschema) | json | at each function switch |
//! | `/metrics` | `isoswarm.StepMetrics` (jsonschema) | json | every macro step |
//!
//! The three controller schemas are generated at run time from the component's
//! [`VariableTable`](isoswarm_core::VariableTable): field 1 is `double t` (simulated time, s); then every variable of the
//! message's causality (inputs; outputs; parameters and structural parameters) in table order,
//! numbered from 2. The field name is the variable name with `.` replaced by `_`
//! (`transform.x` → `transform_x`). Reals are `double`, integers `sint64`, booleans `bool`;
//! array variables are `repeated` and packed. Reals go on the wire as their IEEE-754 bits, so
//! decoding is bit-exact.
//!
//! # Stopping cleanly
//!
//! A run loop checks a stop flag after each macro step (the command line sets it on Ctrl-C or
//! SIGTERM), stops when it is set and calls [`Recorder::finish`]; the file is then complete and
//! indexed.
//!
//! ```no_run
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! use isoswarm_trace::record::{self, RecordOptions, Recorder, RecordingMeta, RobotGlyph};
//! use isoswarm_core::scenario::Scenario;
//! use isoswarm_core::sim::{Plant, point_mass_runner};
//!
//! let s = Scenario::builtin("grasp_point_mass")?;
//! let (mut runner, _) = point_mass_runner(&s)?;
//! let meta = RecordingMeta::from_scenario(&s, &runner.controller, RobotGlyph::Sphere { diameter: 2.0 * s.point_mass.radius });
//! let mut rec = Recorder::create("run.mcap", &meta, RecordOptions::from_scenario(&s),
//!     &runner.controller)?;
//! let stop = std::sync::atomic::AtomicBool::new(false); // set by a signal handler, say
//! rec.log_parameters(0.0, &runner.controller)?;
//! while runner.time() < s.duration_s() && !stop.load(std::sync::atomic::Ordering::Relaxed) {
//!     let t = runner.time();
//!     let m = runner.step()?;
//!     if m.phase_started.is_some() {
//!         rec.log_function(t, &runner.controller)?;
//!     }
//!     rec.log_controller(t, &runner.controller)?;
//!     rec.log_truth(m.metrics.t, &runner.plant.truth())?;
//!     rec.log_scene(m.metrics.t, &runner.plant.truth())?;
//!     rec.log_metrics(&m.metrics)?;
//! }
//! let summary = rec.finish()?;
//! println!("{} bytes", summary.bytes);
//! # Ok(()) }
//! ```

use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Write as _};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;

use mcap::McapError;
use mcap::records::{MessageHeader, Metadata};
use serde_json::json;

pub use crate::proto::field_name;
use crate::proto::*;
use isoswarm_core::component::{Causality, Component};
use isoswarm_core::contour::{Bounds, ZeroContour};
use isoswarm_core::controller::SwarmController;
use isoswarm_core::error::ComponentError;
use isoswarm_core::implicit::ImplicitFunction;
use isoswarm_core::metrics::StepMetrics;
use isoswarm_core::scenario::Scenario;
use isoswarm_core::sim::{PhaseSummary, Plant, Runner, Truth};

/// Version of the trace layout (channels, schemas, metadata). A reader refuses other versions.
pub const TRACE_FORMAT_VERSION: u32 = 1;

/// Channel topics.
pub mod topics {
    /// Controller inputs, every macro step (protobuf).
    pub const INPUTS: &str = "/controller/inputs";
    /// Controller outputs, every macro step (protobuf).
    pub const OUTPUTS: &str = "/controller/outputs";
    /// Controller parameters, at start and on change (protobuf).
    pub const PARAMETERS: &str = "/controller/parameters";
    /// Function broadcasts (JSON).
    pub const FUNCTION: &str = "/controller/function";
    /// Ground-truth poses (protobuf).
    pub const TRUTH: &str = "/truth/poses";
    /// Foxglove scene: robots and zero contour (JSON).
    pub const SCENE: &str = "/scene";
    /// Foxglove grid of f over the arena (JSON).
    pub const GRID: &str = "/function/grid";
    /// Per-step metrics (JSON).
    pub const METRICS: &str = "/metrics";
    /// Every topic a recorder writes, in channel-id order.
    pub const ALL: [&str; 8] = [
        INPUTS, OUTPUTS, PARAMETERS, FUNCTION, TRUTH, SCENE, GRID, METRICS,
    ];
}

/// Schema names (protobuf: the fully-qualified message name).
pub mod schema_names {
    /// Controller inputs.
    pub const INPUTS: &str = "isoswarm.ControllerInputs";
    /// Controller outputs.
    pub const OUTPUTS: &str = "isoswarm.ControllerOutputs";
    /// Controller parameters.
    pub const PARAMETERS: &str = "isoswarm.ControllerParameters";
    /// Function broadcast.
    pub const FUNCTION: &str = "isoswarm.FunctionBroadcast";
    /// Ground-truth poses.
    pub const TRUTH: &str = "isoswarm.TruthPoses";
    /// Foxglove scene update.
    pub const SCENE: &str = "foxglove.SceneUpdate";
    /// Foxglove grid.
    pub const GRID: &str = "foxglove.Grid";
    /// Step metrics.
    pub const METRICS: &str = "isoswarm.StepMetrics";
}

/// Metadata record names.
pub mod metadata_names {
    /// Crate and format versions, robot counts.
    pub const ISOSWARM: &str = "isoswarm";
    /// The scenario text.
    pub const SCENARIO: &str = "scenario";
    /// One shape of the library (one record each).
    pub const SHAPE: &str = "shape";
}

/// The coordinate frame every Foxglove message is expressed in.
pub const FRAME_ID: &str = "world";

/// Why recording failed.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// Creating or writing the file failed.
    #[error("{path}: {source}")]
    Io {
        /// The trace path.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The MCAP writer failed.
    #[error("{path}: MCAP writer failed while {context}: {source}")]
    Mcap {
        /// The trace path.
        path: String,
        /// What was being written.
        context: String,
        /// The writer's error.
        source: mcap::McapError,
    },
    /// The variable table cannot be turned into a protobuf schema.
    #[error("cannot generate the {message} schema: {reason}")]
    Schema {
        /// The message being generated.
        message: &'static str,
        /// Why.
        reason: String,
    },
    /// A timestamp that is not a finite non-negative simulated time.
    #[error("simulated time {t} s on {topic} is not finite and >= 0")]
    BadTime {
        /// The time (s).
        t: f64,
        /// The channel.
        topic: &'static str,
    },
    /// Reading a value from the component failed.
    #[error("reading the component for {topic}: {source}")]
    Component {
        /// The channel.
        topic: &'static str,
        /// The component's error.
        source: ComponentError,
    },
    /// A message earlier than the last one on its channel.
    #[error("{topic}: time {t} s is before the last message's {last} s: time cannot go backwards")]
    BackInTime {
        /// The channel.
        topic: &'static str,
        /// The message's time (s).
        t: f64,
        /// The last message's time on that channel (s).
        last: f64,
    },
    /// A component whose variables differ from those of the one the recording was created for.
    #[error(
        "{topic}: the component's variable {name} holds {got} values, the recording was created for {want}"
    )]
    WrongComponent {
        /// The channel.
        topic: &'static str,
        /// The first variable that differs.
        name: String,
        /// Its length now.
        got: usize,
        /// Its length when the recording was created.
        want: usize,
    },
    /// A step of the run failed.
    #[error("run step failed: {0}")]
    Step(#[from] ComponentError),
}

/// How robots are drawn in the Foxglove scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RobotGlyph {
    /// A sphere (point masses); the heading arrow follows the velocity.
    Sphere {
        /// Diameter (m).
        diameter: f64,
    },
    /// An oriented box (a differential robot's footprint); the arrow follows the heading.
    Box {
        /// Along the heading (m).
        length: f64,
        /// Across (m).
        width: f64,
        /// Height (m).
        height: f64,
    },
}

/// One shape of the controller's library, as stored in the trace.
#[derive(Debug, Clone, PartialEq)]
pub struct ShapeRecord {
    /// Name (as in the scenario's schedule).
    pub name: String,
    /// Its implicit function in the shape frame (the broadcast parameters).
    pub function: ImplicitFunction,
    /// The shape file's TOML text, if known.
    pub source: Option<String>,
}

/// What makes a trace self-contained.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordingMeta {
    /// Scenario name.
    pub scenario_name: String,
    /// The scenario file's text.
    pub scenario_text: String,
    /// Every shape the controller can be switched to, in library order.
    pub shapes: Vec<ShapeRecord>,
    /// How robots are drawn.
    pub robot_glyph: RobotGlyph,
    /// The arena: the extent of the grid of f and of the contour extraction.
    pub arena: Bounds,
    /// The controller's step (s), stored so that a replay needs nothing else; `None` when the
    /// recording caller does not know it.
    pub control_dt: Option<f64>,
}

impl RecordingMeta {
    /// Metadata of a run of scenario `s` with `controller` (whose library gives the shapes;
    /// a shipped shape's TOML is embedded, a shape file's text is read if the file exists).
    pub fn from_scenario(s: &Scenario, controller: &SwarmController, glyph: RobotGlyph) -> Self {
        let shapes = controller
            .library()
            .iter()
            .map(|e| ShapeRecord {
                name: e.name.clone(),
                function: e.function.clone(),
                source: shape_source_text(&e.name),
            })
            .collect();
        Self {
            scenario_name: s.name.clone(),
            scenario_text: s.effective_text(),
            shapes,
            robot_glyph: glyph,
            arena: s.arena,
            control_dt: Some(isoswarm_core::sim::settings_of(s).control_dt),
        }
    }
}

/// The TOML text of shape `name`: a shipped shape's embedded text, else the file at that path.
pub fn shape_source_text(name: &str) -> Option<String> {
    if let Some((_, t)) = isoswarm_core::shapes::BUILTIN
        .iter()
        .find(|(n, _)| *n == name)
    {
        return Some((*t).to_string());
    }
    let p = Path::new(name);
    if p.is_file() {
        isoswarm_core::limits::read_text(p).ok()
    } else {
        None
    }
}

/// Rates and resolutions of a recording.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordOptions {
    /// Ground-truth pose rate (Hz); 0 logs every [`Recorder::log_truth`] call.
    pub truth_hz: f64,
    /// Robot scene rate (Hz); 0 logs every [`Recorder::log_scene`] call.
    pub scene_hz: f64,
    /// Cell size of the `/function/grid` grid (m).
    pub grid_resolution: f64,
    /// Resolution of the zero contour drawn in the scene (m).
    pub contour_resolution: f64,
    /// Target uncompressed chunk size (bytes). A truncated file keeps every complete chunk.
    pub chunk_size: u64,
}

impl Default for RecordOptions {
    fn default() -> Self {
        Self {
            truth_hz: 10.0,
            scene_hz: 10.0,
            grid_resolution: 0.2,
            contour_resolution: isoswarm_core::sim::CONTOUR_RESOLUTION,
            chunk_size: 1024 * 1024,
        }
    }
}

impl RecordOptions {
    /// The rates of the scenario's `[logging]` section.
    pub fn from_scenario(s: &Scenario) -> Self {
        Self {
            truth_hz: s.logging.ground_truth_hz,
            scene_hz: s.logging.scene_hz,
            ..Self::default()
        }
    }
}

/// What a finished recording wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordingSummary {
    /// The file.
    pub path: PathBuf,
    /// Its size (bytes).
    pub bytes: u64,
    /// Messages written, by topic.
    pub messages: BTreeMap<String, u64>,
    /// Chunks written.
    pub chunks: usize,
    /// First and last log time (ns of simulated time).
    pub time_range_ns: (u64, u64),
}

impl RecordingSummary {
    /// Total messages.
    pub fn total_messages(&self) -> u64 {
        self.messages.values().sum()
    }
}

// ---------------------------------------------------------------------------------------------
// JSON schemas

fn js_num(desc: &str) -> serde_json::Value {
    json!({"type": "number", "description": desc})
}

fn js_time(desc: &str) -> serde_json::Value {
    json!({
        "type": "object", "title": "time", "description": desc,
        "properties": {
            "sec": {"type": "integer", "minimum": 0},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}
        }
    })
}

fn js_duration(desc: &str) -> serde_json::Value {
    json!({
        "type": "object", "title": "duration", "description": desc,
        "properties": {
            "sec": {"type": "integer"},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}
        }
    })
}

fn js_vector3(desc: &str) -> serde_json::Value {
    json!({
        "title": "foxglove.Vector3", "description": desc, "type": "object",
        "properties": {
            "x": js_num("x coordinate length"),
            "y": js_num("y coordinate length"),
            "z": js_num("z coordinate length")
        }
    })
}

fn js_point3() -> serde_json::Value {
    json!({
        "title": "foxglove.Point3",
        "description": "A point representing a position in 3D space",
        "type": "object",
        "properties": {
            "x": js_num("x coordinate position"),
            "y": js_num("y coordinate position"),
            "z": js_num("z coordinate position")
        }
    })
}

fn js_pose(desc: &str) -> serde_json::Value {
    json!({
        "title": "foxglove.Pose", "description": desc, "type": "object",
        "properties": {
            "position": js_vector3("Point denoting position in 3D space"),
            "orientation": {
                "title": "foxglove.Quaternion",
                "description": "Quaternion denoting orientation in 3D space",
                "type": "object",
                "properties": {
                    "x": js_num("x value"), "y": js_num("y value"),
                    "z": js_num("z value"), "w": js_num("w value")
                }
            }
        }
    })
}

fn js_color(desc: &str) -> serde_json::Value {
    json!({
        "title": "foxglove.Color", "description": desc, "type": "object",
        "properties": {
            "r": js_num("Red value between 0 and 1"),
            "g": js_num("Green value between 0 and 1"),
            "b": js_num("Blue value between 0 and 1"),
            "a": js_num("Alpha value between 0 and 1")
        }
    })
}

fn js_array(items: serde_json::Value, desc: &str) -> serde_json::Value {
    json!({"type": "array", "items": items, "description": desc})
}

/// The `foxglove.SceneUpdate` JSON Schema, with the field names of Foxglove's published schema
/// (the primitives this recorder writes in full; cylinders, triangles, texts and models as
/// arrays of objects, which it leaves empty).
pub fn scene_update_schema() -> serde_json::Value {
    let other = |title: &str, desc: &str| {
        js_array(
            json!({"title": title, "type": "object"}),
            &format!("{desc} primitives"),
        )
    };
    let entity = json!({
        "title": "foxglove.SceneEntity",
        "description": "A visual element in a 3D scene. An entity may be composed of multiple primitives which all share the same frame of reference.",
        "type": "object",
        "properties": {
            "timestamp": js_time("Timestamp of the entity"),
            "frame_id": {"type": "string", "description": "Frame of reference"},
            "id": {"type": "string", "description": "Identifier for the entity. A entity will replace any prior entity on the same topic with the same `id`."},
            "lifetime": js_duration("Length of time (relative to `timestamp`) after which the entity should be automatically removed. Zero value indicates the entity should remain visible until it is replaced or deleted."),
            "frame_locked": {"type": "boolean", "description": "Whether the entity should keep its location in the fixed frame (false) or follow the frame specified in `frame_id` as it moves relative to the fixed frame (true)"},
            "metadata": js_array(json!({
                "title": "foxglove.KeyValuePair",
                "description": "A key with its associated value",
                "type": "object",
                "properties": {
                    "key": {"type": "string", "description": "Key"},
                    "value": {"type": "string", "description": "Value"}
                }
            }), "Additional user-provided metadata associated with the entity. Keys must be unique."),
            "arrows": js_array(json!({
                "title": "foxglove.ArrowPrimitive",
                "description": "A primitive representing an arrow",
                "type": "object",
                "properties": {
                    "pose": js_pose("Position of the arrow's tail and orientation of the arrow. Identity orientation means the arrow points in the +x direction."),
                    "shaft_length": js_num("Length of the arrow shaft"),
                    "shaft_diameter": js_num("Diameter of the arrow shaft"),
                    "head_length": js_num("Length of the arrow head"),
                    "head_diameter": js_num("Diameter of the arrow head"),
                    "color": js_color("Color of the arrow")
                }
            }), "Arrow primitives"),
            "cubes": js_array(json!({
                "title": "foxglove.CubePrimitive",
                "description": "A primitive representing a cube or rectangular prism",
                "type": "object",
                "properties": {
                    "pose": js_pose("Position of the center of the cube and orientation of the cube"),
                    "size": js_vector3("Size of the cube along each axis"),
                    "color": js_color("Color of the cube")
                }
            }), "Cube primitives"),
            "spheres": js_array(json!({
                "title": "foxglove.SpherePrimitive",
                "description": "A primitive representing a sphere or ellipsoid",
                "type": "object",
                "properties": {
                    "pose": js_pose("Position of the center of the sphere and orientation of the sphere"),
                    "size": js_vector3("Size (diameter) of the sphere along each axis"),
                    "color": js_color("Color of the sphere")
                }
            }), "Sphere primitives"),
            "cylinders": other("foxglove.CylinderPrimitive", "Cylinder"),
            "lines": js_array(json!({
                "title": "foxglove.LinePrimitive",
                "description": "A primitive representing a series of points connected by lines",
                "type": "object",
                "properties": {
                    "type": {
                        "title": "foxglove.LineType",
                        "description": "Drawing primitive to use for lines",
                        "oneOf": [
                            {"title": "LINE_STRIP", "const": 0, "description": "Connected line segments: 0-1, 1-2, ..., (n-1)-n"},
                            {"title": "LINE_LOOP", "const": 1, "description": "Closed polygon: 0-1, 1-2, ..., (n-1)-n, n-0"},
                            {"title": "LINE_LIST", "const": 2, "description": "Individual line segments: 0-1, 2-3, 4-5, ..."}
                        ]
                    },
                    "pose": js_pose("Origin of lines relative to reference frame"),
                    "thickness": js_num("Line thickness"),
                    "scale_invariant": {"type": "boolean", "description": "Indicates whether `thickness` is a fixed size in screen pixels (true), or specified in world coordinates and scales with distance from the camera (false)"},
                    "points": js_array(js_point3(), "Points along the line"),
                    "color": js_color("Solid color to use for the whole line. One of `color` or `colors` must be provided."),
                    "colors": js_array(js_color("A color in RGBA format"), "Per-point colors (if specified, must have the same length as `points`). One of `color` or `colors` must be provided."),
                    "indices": js_array(json!({"type": "integer", "minimum": 0}), "Indices into the `points` and `colors` attribute arrays, which can be used to avoid duplicating attribute data.")
                }
            }), "Line primitives"),
            "triangles": other("foxglove.TriangleListPrimitive", "Triangle list"),
            "texts": other("foxglove.TextPrimitive", "Text"),
            "models": other("foxglove.ModelPrimitive", "Model")
        }
    });
    json!({
        "title": "foxglove.SceneUpdate",
        "description": "An update to the entities displayed in a 3D scene",
        "type": "object",
        "properties": {
            "deletions": js_array(json!({
                "title": "foxglove.SceneEntityDeletion",
                "description": "Command to remove previously published entities",
                "type": "object",
                "properties": {
                    "timestamp": js_time("Timestamp of the deletion. Only matching entities earlier than this timestamp will be deleted."),
                    "type": {
                        "title": "foxglove.SceneEntityDeletionType",
                        "description": "Type of deletion action to perform",
                        "oneOf": [
                            {"title": "MATCHING_ID", "const": 0, "description": "Delete the existing entity on the same topic that has the provided `id`"},
                            {"title": "ALL", "const": 1, "description": "Delete all existing entities on the same topic"}
                        ]
                    },
                    "id": {"type": "string", "description": "Identifier which must match if `type` is `MATCHING_ID`."}
                }
            }), "Scene entities to delete"),
            "entities": js_array(entity, "Scene entities to add or replace")
        }
    })
}

/// The `foxglove.Grid` JSON Schema (Foxglove's published field names).
pub fn grid_schema() -> serde_json::Value {
    json!({
        "title": "foxglove.Grid",
        "description": "A 2D grid of data",
        "type": "object",
        "properties": {
            "timestamp": js_time("Timestamp of grid"),
            "frame_id": {"type": "string", "description": "Frame of reference"},
            "pose": js_pose("Origin of grid's corner relative to frame of reference; grid is positioned in the x-y plane relative to this origin"),
            "column_count": {"type": "integer", "minimum": 0, "description": "Number of grid columns"},
            "cell_size": {
                "title": "foxglove.Vector2",
                "description": "Size of single grid cell along x and y axes, relative to `pose`",
                "type": "object",
                "properties": {
                    "x": js_num("x coordinate length"),
                    "y": js_num("y coordinate length")
                }
            },
            "row_stride": {"type": "integer", "minimum": 0, "description": "Number of bytes between rows in `data`"},
            "cell_stride": {"type": "integer", "minimum": 0, "description": "Number of bytes between cells within a row in `data`"},
            "fields": js_array(json!({
                "title": "foxglove.PackedElementField",
                "description": "A field present within each element in a byte array of packed elements.",
                "type": "object",
                "properties": {
                    "name": {"type": "string", "description": "Name of the field"},
                    "offset": {"type": "integer", "minimum": 0, "description": "Byte offset from start of data buffer"},
                    "type": {
                        "title": "foxglove.NumericType",
                        "description": "Type of data in the field. Integers are stored using little-endian byte order.",
                        "oneOf": [
                            {"title": "UNKNOWN", "const": 0}, {"title": "UINT8", "const": 1},
                            {"title": "INT8", "const": 2}, {"title": "UINT16", "const": 3},
                            {"title": "INT16", "const": 4}, {"title": "UINT32", "const": 5},
                            {"title": "INT32", "const": 6}, {"title": "FLOAT32", "const": 7},
                            {"title": "FLOAT64", "const": 8}
                        ]
                    }
                }
            }), "Fields in `data`"),
            "data": {"type": "string", "contentEncoding": "base64", "description": "Grid cell data, interpreted using `fields`, in row-major (y-major) order"}
        }
    })
}

/// The `isoswarm.StepMetrics` JSON Schema (non-finite values are written as `null`).
pub fn metrics_schema() -> serde_json::Value {
    let num = |d: &str| json!({"type": ["number", "null"], "description": d});
    json!({
        "title": "isoswarm.StepMetrics",
        "description": "Per-step formation metrics (ground truth)",
        "type": "object",
        "required": ["t", "robots", "energy", "lyapunov", "mean_distance", "max_distance", "fraction_within"],
        "properties": {
            "t": {"type": "number", "description": "simulated time (s)"},
            "robots": {"type": "integer", "minimum": 0, "description": "active robots"},
            "energy": num("E = 1/2 sum f^2 (eq. 4)"),
            "lyapunov": num("V = k sum f^2 + 1/2 sum |dq/dt|^2 (eq. 6)"),
            "mean_distance": num("mean distance to the curve (m)"),
            "max_distance": num("largest distance to the curve (m); null when infinite"),
            "fraction_within": num("fraction of active robots within delta of the curve")
        }
    })
}

/// The `isoswarm.FunctionBroadcast` JSON Schema.
pub fn function_schema() -> serde_json::Value {
    let reals = |d: &str| json!({"type": "array", "items": {"type": "number"}, "description": d});
    json!({
        "title": "isoswarm.FunctionBroadcast",
        "description": "The function parameters broadcast to the swarm",
        "type": "object",
        "required": ["t", "shape_index", "name", "transform", "function"],
        "properties": {
            "t": {"type": "number", "description": "simulated time (s)"},
            "shape_index": {"type": "integer", "description": "library index; -1 for a custom function"},
            "name": {"type": "string", "description": "shape name"},
            "transform": {
                "type": "object",
                "required": ["tx", "ty", "rotation", "scale"],
                "properties": {
                    "tx": js_num("translation x (m)"),
                    "ty": js_num("translation y (m)"),
                    "rotation": js_num("rotation (rad)"),
                    "scale": js_num("uniform scale")
                }
            },
            "function": {
                "type": "object",
                "description": "the world-frame thin-plate spline the robots descend",
                "required": ["centres_x", "centres_y", "weights", "affine"],
                "properties": {
                    "centres_x": reals("RBF centres x (m)"),
                    "centres_y": reals("RBF centres y (m)"),
                    "weights": reals("RBF weights"),
                    "affine": {"type": "array", "items": {"type": "number"}, "minItems": 3, "maxItems": 3}
                }
            }
        }
    })
}

// ---------------------------------------------------------------------------------------------
// Hand-written JSON for the per-step messages (no allocation beyond the reused buffer)

fn jnum(buf: &mut Vec<u8>, v: f64) {
    // ryu writes the shortest form that reads back to the same number, with an exponent for
    // tiny or huge values, which JSON accepts; scene geometry never carries non-finite
    // values. (`{v:?}` writes the same numbers, at several times the cost: the formatting of
    // the robots' scene was a tenth of a 1,000-robot run's processor time.)
    jfinite(buf, if v.is_finite() { v } else { 0.0 });
}

fn jnum_or_null(buf: &mut Vec<u8>, v: f64) {
    if v.is_finite() {
        jfinite(buf, v);
    } else {
        buf.extend_from_slice(b"null");
    }
}

/// A finite number in its shortest round-trip form.
fn jfinite(buf: &mut Vec<u8>, v: impl ryu::Float) {
    buf.extend_from_slice(ryu::Buffer::new().format_finite(v).as_bytes());
}

fn jtime(buf: &mut Vec<u8>, ns: u64) {
    let _ = write!(
        buf,
        "{{\"sec\":{},\"nsec\":{}}}",
        ns / 1_000_000_000,
        ns % 1_000_000_000
    );
}

fn jvec3(buf: &mut Vec<u8>, x: f64, y: f64, z: f64) {
    buf.extend_from_slice(b"{\"x\":");
    jnum(buf, x);
    buf.extend_from_slice(b",\"y\":");
    jnum(buf, y);
    buf.extend_from_slice(b",\"z\":");
    jnum(buf, z);
    buf.push(b'}');
}

/// A pose at (x, y, z) with heading `yaw` about +z.
fn jpose(buf: &mut Vec<u8>, x: f64, y: f64, z: f64, yaw: f64) {
    buf.extend_from_slice(b"{\"position\":");
    jvec3(buf, x, y, z);
    let (s, c) = (0.5 * yaw).sin_cos();
    buf.extend_from_slice(b",\"orientation\":{\"x\":0.0,\"y\":0.0,\"z\":");
    jnum(buf, s);
    buf.extend_from_slice(b",\"w\":");
    jnum(buf, c);
    buf.extend_from_slice(b"}}");
}

fn jcolor(buf: &mut Vec<u8>, [r, g, b, a]: [f64; 4]) {
    let _ = write!(buf, "{{\"r\":{r:?},\"g\":{g:?},\"b\":{b:?},\"a\":{a:?}}}");
}

/// Opens a scene update with one entity `id`; the caller writes the primitive arrays, then
/// [`jentity_close`].
fn jentity_open(buf: &mut Vec<u8>, ns: u64, id: &str) {
    buf.extend_from_slice(b"{\"deletions\":[],\"entities\":[{\"timestamp\":");
    jtime(buf, ns);
    let _ = write!(
        buf,
        ",\"frame_id\":\"{FRAME_ID}\",\"id\":\"{id}\",\"lifetime\":{{\"sec\":0,\"nsec\":0}},\
         \"frame_locked\":false,\"metadata\":[]"
    );
}

fn jentity_close(buf: &mut Vec<u8>, written: &[&str]) {
    for key in [
        "arrows",
        "cubes",
        "spheres",
        "cylinders",
        "lines",
        "triangles",
        "texts",
        "models",
    ] {
        if !written.contains(&key) {
            let _ = write!(buf, ",\"{key}\":[]");
        }
    }
    buf.extend_from_slice(b"}]}");
}

const BASE64: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Standard base64 (with padding) of `data`, appended to `out`.
fn base64_into(out: &mut Vec<u8>, data: &[u8]) {
    for c in data.chunks(3) {
        let b = [c[0], *c.get(1).unwrap_or(&0), *c.get(2).unwrap_or(&0)];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        out.push(BASE64[(n >> 18) as usize & 63]);
        out.push(BASE64[(n >> 12) as usize & 63]);
        out.push(if c.len() > 1 {
            BASE64[(n >> 6) as usize & 63]
        } else {
            b'='
        });
        out.push(if c.len() > 2 {
            BASE64[n as usize & 63]
        } else {
            b'='
        });
    }
}

const ROBOT_COLOR: [f64; 4] = [0.2, 0.55, 0.95, 1.0];
const ARROW_COLOR: [f64; 4] = [0.95, 0.6, 0.1, 1.0];
const CONTOUR_COLOR: [f64; 4] = [0.1, 0.8, 0.3, 1.0];

// ---------------------------------------------------------------------------------------------
// The recorder

#[derive(Debug, Clone, Copy)]
struct ChannelIds {
    inputs: u16,
    outputs: u16,
    parameters: u16,
    function: u16,
    truth: u16,
    scene: u16,
    grid: u16,
    metrics: u16,
}

type McapWriter = mcap::Writer<BufWriter<File>>;

/// One message on its way to the writer thread.
struct Outgoing {
    header: MessageHeader,
    data: Vec<u8>,
    context: &'static str,
}

/// What the writer thread ends with: its writer, or the first write that failed (the topic
/// and the error; nothing after it was written).
type WriterEnd = Result<McapWriter, (&'static str, McapError)>;

/// The MCAP writer on a thread of its own. Chunk compression (zstd) is most of a trace's cost,
/// and on this thread it runs beside the simulation instead of inside its loop; the messages,
/// their order and so the file are the same bytes as when written in place. The queue is
/// bounded, so a writer that falls behind holds the simulation back rather than filling the
/// memory, and buffers travel back for reuse, so a warmed-up recording allocates nothing.
struct Sink {
    tx: Option<SyncSender<Outgoing>>,
    recycled: Receiver<Vec<u8>>,
    thread: Option<JoinHandle<WriterEnd>>,
    /// The write that failed, once the thread reported it: the topic, and the I/O error's
    /// kind and text.
    failed: Option<(&'static str, std::io::ErrorKind, String)>,
}

/// Messages queued for the writer thread at most (a few macro steps' worth).
const SINK_QUEUE: usize = 32;

impl Sink {
    fn spawn(mut writer: McapWriter) -> std::io::Result<Self> {
        let (tx, rx) = sync_channel::<Outgoing>(SINK_QUEUE);
        let (back, recycled) = sync_channel::<Vec<u8>>(SINK_QUEUE + 2);
        let thread = std::thread::Builder::new()
            .name("isoswarm-trace".into())
            .spawn(move || {
                for m in rx {
                    if let Err(e) = writer.write_to_known_channel(&m.header, &m.data) {
                        // Dropping the receiver tells the simulation at its next message.
                        return Err((m.context, e));
                    }
                    let _ = back.try_send(m.data);
                }
                Ok(writer)
            })?;
        Ok(Self {
            tx: Some(tx),
            recycled,
            thread: Some(thread),
            failed: None,
        })
    }

    /// Waits for the writer thread to write everything queued, and takes its writer back; or
    /// the write that failed, again for every later call (a run that met an error while
    /// logging still calls `finish`, which must report the same failure).
    fn join(&mut self) -> WriterEnd {
        self.tx = None;
        let Some(thread) = self.thread.take() else {
            let (context, kind, text) = self.failed.clone().unwrap_or((
                "the trace",
                std::io::ErrorKind::Other,
                "the trace is already closed".into(),
            ));
            return Err((context, McapError::Io(std::io::Error::new(kind, text))));
        };
        let end = thread.join().unwrap_or_else(|payload| {
            // The thread only runs the mcap writer; should it panic, say so, with its words.
            let why = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            Err((
                "the trace",
                McapError::Io(std::io::Error::other(format!(
                    "the trace writer stopped: {why}"
                ))),
            ))
        });
        if let Err((context, e)) = &end {
            self.failed = Some(match e {
                McapError::Io(io) => (*context, io.kind(), io.to_string()),
                other => (*context, std::io::ErrorKind::Other, other.to_string()),
            });
        }
        end
    }

    /// [`Self::join`], its failure as the error naming the file and the message it failed on.
    fn writer_back(&mut self, path: &Path) -> Result<McapWriter, RecordError> {
        self.join().map_err(|(failed, source)| RecordError::Mcap {
            path: path.display().to_string(),
            context: format!("writing {failed}"),
            source,
        })
    }
}

/// Writes one run to an MCAP file. See the [module docs](self) for the layout.
///
/// The file is written, and its chunks compressed, on a thread of its own (`isoswarm-trace`),
/// so a log call only encodes its message and queues it. A write that fails there is reported
/// by the next log call, naming the message it failed on, and again by [`Self::finish`], which
/// waits for everything queued to be written.
pub struct Recorder {
    sink: Sink,
    path: PathBuf,
    ids: ChannelIds,
    /// Per channel: the next sequence number and the last log time (ns).
    sequence: BTreeMap<u16, (u32, u64)>,
    /// The length of each variable of the component the recording was created for.
    lengths: Vec<usize>,
    inputs: Vec<PlanField>,
    outputs: Vec<PlanField>,
    parameters: Vec<PlanField>,
    buf: Vec<u8>,
    last_parameters: Option<Vec<u8>>,
    scratch: Scratch,
    options: RecordOptions,
    glyph: RobotGlyph,
    scene_text: SceneText,
    arena: Bounds,
    next_truth: Option<u64>,
    next_scene: Option<u64>,
    /// Whether [`log_start`] has recorded the starting state.
    started: bool,
}

/// The parts of a robot's scene primitives that are the same for every robot and every
/// message, formatted once: per robot only the pose (and a point mass's arrow length) is left
/// to format, which is what keeps the scene cheap for thousands of robots.
#[derive(Debug, Clone)]
struct SceneText {
    /// `"spheres"` or `"cubes"`.
    key: &'static str,
    /// `,"z":<z>}` closing the glyph's position.
    z: Vec<u8>,
    /// `,"z":<z>}` closing the arrow's position (above the glyph).
    z_arrow: Vec<u8>,
    /// `,"size":…,"color":…}` closing a glyph.
    glyph_tail: Vec<u8>,
    /// `,"shaft_diameter":…,"color":…}` closing an arrow (after its shaft length).
    arrow_tail: Vec<u8>,
}

impl SceneText {
    fn new(glyph: RobotGlyph) -> Self {
        let (key, size, z) = match glyph {
            RobotGlyph::Sphere { diameter } => ("spheres", [diameter; 3], 0.5 * diameter),
            RobotGlyph::Box {
                length,
                width,
                height,
            } => ("cubes", [length, width, height], 0.5 * height),
        };
        let close_z = |z: f64| {
            let mut b = b",\"z\":".to_vec();
            jnum(&mut b, z);
            b.push(b'}');
            b
        };
        let mut glyph_tail = b",\"size\":".to_vec();
        jvec3(&mut glyph_tail, size[0], size[1], size[2]);
        glyph_tail.extend_from_slice(b",\"color\":");
        jcolor(&mut glyph_tail, ROBOT_COLOR);
        glyph_tail.push(b'}');
        let d = 0.25 * size[1];
        let mut arrow_tail = b",\"shaft_diameter\":".to_vec();
        jnum(&mut arrow_tail, 0.4 * d);
        arrow_tail.extend_from_slice(b",\"head_length\":");
        jnum(&mut arrow_tail, d);
        arrow_tail.extend_from_slice(b",\"head_diameter\":");
        jnum(&mut arrow_tail, d);
        arrow_tail.extend_from_slice(b",\"color\":");
        jcolor(&mut arrow_tail, ARROW_COLOR);
        arrow_tail.push(b'}');
        Self {
            key,
            z: close_z(z),
            z_arrow: close_z(2.0 * z),
            glyph_tail,
            arrow_tail,
        }
    }
}

/// A scene coordinate in single precision (shortest form, at most 9 significant digits):
/// ample for drawing (1e-5 m at 100 m), half the text, and quicker to format; the exact
/// poses are on `/truth/poses`.
fn jnum32(buf: &mut Vec<u8>, v: f64) {
    jfinite(buf, if v.is_finite() { v as f32 } else { 0.0 });
}

/// `{"pose":{"position":{"x":…,"y":…` + `z_close` + the orientation of heading `yaw`.
fn jpose32(buf: &mut Vec<u8>, x: f64, y: f64, z_close: &[u8], yaw: f64) {
    buf.extend_from_slice(b"{\"pose\":{\"position\":{\"x\":");
    jnum32(buf, x);
    buf.extend_from_slice(b",\"y\":");
    jnum32(buf, y);
    buf.extend_from_slice(z_close);
    let (s, c) = (0.5 * yaw).sin_cos();
    buf.extend_from_slice(b",\"orientation\":{\"x\":0.0,\"y\":0.0,\"z\":");
    jnum32(buf, s);
    buf.extend_from_slice(b",\"w\":");
    jnum32(buf, c);
    buf.extend_from_slice(b"}}");
}

impl std::fmt::Debug for Recorder {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Recorder")
            .field("path", &self.path)
            .field("options", &self.options)
            .finish_non_exhaustive()
    }
}

/// Simulated time (s) to nanoseconds.
pub fn time_ns(t: f64, topic: &'static str) -> Result<u64, RecordError> {
    if !(0.0..1.8e10).contains(&t) {
        return Err(RecordError::BadTime { t, topic });
    }
    Ok((t * 1e9).round() as u64)
}

impl Recorder {
    /// Creates the file at `path` and writes the metadata, attachments, schemas and channels.
    /// `component` is the controller whose variable table the protobuf schemas come from.
    pub fn create<C: Component + ?Sized>(
        path: impl AsRef<Path>,
        meta: &RecordingMeta,
        options: RecordOptions,
        component: &C,
    ) -> Result<Self, RecordError> {
        let path = path.as_ref().to_path_buf();
        let shown = path.display().to_string();
        let table = component.table();
        let (inputs, inputs_desc) = generate(table, &[Causality::Input], schema_names::INPUTS)?;
        let (outputs, outputs_desc) = generate(table, &[Causality::Output], schema_names::OUTPUTS)?;
        let (parameters, parameters_desc) = generate(
            table,
            &[Causality::StructuralParameter, Causality::Parameter],
            schema_names::PARAMETERS,
        )?;
        let file = File::create(&path).map_err(|source| RecordError::Io {
            path: shown.clone(),
            source,
        })?;
        let opts = mcap::WriteOptions::new()
            .compression(Some(mcap::Compression::Zstd))
            .chunk_size(Some(options.chunk_size.max(1024)))
            .compression_threads(0)
            // zstd level 1 rather than the default 3: measured on a 1,000-robot grasp run
            // (20 s, 29 MB), logging took 1.09 s against 1.47–1.59 s, for a file 7% larger.
            .compression_level(1)
            .library(format!(
                "isoswarm-core/{} {}",
                env!("CARGO_PKG_VERSION"),
                mcap::LIBRARY_IDENTIFIER
            ));
        let mcap_err = |context: &str| {
            let path = shown.clone();
            let context = context.to_string();
            move |source| RecordError::Mcap {
                path,
                context,
                source,
            }
        };
        let mut writer = opts
            .create(BufWriter::with_capacity(1 << 16, file))
            .map_err(mcap_err("writing the header"))?;

        // Metadata and attachments first: a streaming reader meets them before any message.
        let robots = table.by_name("robots").map_or(0.0, |v| v.start);
        let max_nb = table.by_name("max_neighbours").map_or(0.0, |v| v.start);
        let counts = BTreeMap::from([
            ("robots".to_string(), format!("{robots}")),
            ("max_neighbours".to_string(), format!("{max_nb}")),
        ]);
        let mut md = counts.clone();
        md.insert(
            "crate_version".into(),
            env!("CARGO_PKG_VERSION").to_string(),
        );
        md.insert("format_version".into(), TRACE_FORMAT_VERSION.to_string());
        if let Some(dt) = meta.control_dt {
            // `{:?}` is the shortest text that parses back to the same bits.
            md.insert("control_dt".into(), format!("{dt:?}"));
        }
        writer
            .write_metadata(&Metadata {
                name: metadata_names::ISOSWARM.into(),
                metadata: md,
            })
            .map_err(mcap_err("writing metadata"))?;
        writer
            .write_metadata(&Metadata {
                name: metadata_names::SCENARIO.into(),
                metadata: BTreeMap::from([
                    ("name".to_string(), meta.scenario_name.clone()),
                    ("toml".to_string(), meta.scenario_text.clone()),
                ]),
            })
            .map_err(mcap_err("writing metadata"))?;
        for (i, s) in meta.shapes.iter().enumerate() {
            let mut m = BTreeMap::from([
                ("index".to_string(), i.to_string()),
                ("name".to_string(), s.name.clone()),
                (
                    "function".to_string(),
                    serde_json::to_string(&s.function).expect("functions serialise"),
                ),
            ]);
            if let Some(src) = &s.source {
                m.insert("source_toml".into(), src.clone());
            }
            writer
                .write_metadata(&Metadata {
                    name: metadata_names::SHAPE.into(),
                    metadata: m,
                })
                .map_err(mcap_err("writing metadata"))?;
        }
        let mut attach = |name: String, data: &[u8]| {
            writer.attach(&mcap::Attachment {
                log_time: 0,
                create_time: 0,
                name,
                media_type: "application/toml".into(),
                data: std::borrow::Cow::Borrowed(data),
            })
        };
        attach("scenario.toml".into(), meta.scenario_text.as_bytes())
            .map_err(mcap_err("writing attachments"))?;
        for s in &meta.shapes {
            if let Some(src) = &s.source {
                attach(format!("shapes/{}.toml", s.name), src.as_bytes())
                    .map_err(mcap_err("writing attachments"))?;
            }
        }

        let json_schema = |v: serde_json::Value| serde_json::to_vec_pretty(&v).expect("json");
        let schemas: [(&str, &str, Vec<u8>, &str); 8] = [
            (schema_names::INPUTS, "protobuf", inputs_desc, "protobuf"),
            (schema_names::OUTPUTS, "protobuf", outputs_desc, "protobuf"),
            (
                schema_names::PARAMETERS,
                "protobuf",
                parameters_desc,
                "protobuf",
            ),
            (
                schema_names::FUNCTION,
                "jsonschema",
                json_schema(function_schema()),
                "json",
            ),
            (
                schema_names::TRUTH,
                "protobuf",
                truth_descriptor(),
                "protobuf",
            ),
            (
                schema_names::SCENE,
                "jsonschema",
                json_schema(scene_update_schema()),
                "json",
            ),
            (
                schema_names::GRID,
                "jsonschema",
                json_schema(grid_schema()),
                "json",
            ),
            (
                schema_names::METRICS,
                "jsonschema",
                json_schema(metrics_schema()),
                "json",
            ),
        ];
        let mut ids = [0u16; 8];
        for (k, (name, enc, data, msg_enc)) in schemas.iter().enumerate() {
            let sid = writer
                .add_schema(name, enc, data)
                .map_err(mcap_err("adding schemas"))?;
            let md = if k <= 2 {
                counts.clone()
            } else {
                BTreeMap::new()
            };
            ids[k] = writer
                .add_channel(sid, topics::ALL[k], msg_enc, &md)
                .map_err(mcap_err("adding channels"))?;
        }
        let [
            inputs_id,
            outputs_id,
            parameters_id,
            function,
            truth,
            scene,
            grid,
            metrics,
        ] = ids;
        let sink = Sink::spawn(writer).map_err(|source| RecordError::Io {
            path: shown.clone(),
            source,
        })?;
        Ok(Self {
            sink,
            path,
            ids: ChannelIds {
                inputs: inputs_id,
                outputs: outputs_id,
                parameters: parameters_id,
                function,
                truth,
                scene,
                grid,
                metrics,
            },
            sequence: BTreeMap::new(),
            lengths: table.variables().iter().map(|v| v.len()).collect(),
            inputs,
            outputs,
            parameters,
            buf: Vec::with_capacity(1 << 14),
            last_parameters: None,
            scratch: Scratch::default(),
            options,
            glyph: meta.robot_glyph,
            scene_text: SceneText::new(meta.robot_glyph),
            arena: meta.arena,
            next_truth: None,
            next_scene: None,
            started: false,
        })
    }

    /// Refuses a component whose variables do not have the lengths the recording was created
    /// for (another robot count, another component).
    fn check_component<C: Component + ?Sized>(
        &self,
        c: &C,
        topic: &'static str,
    ) -> Result<(), RecordError> {
        let vars = c.table().variables();
        let differs = vars.len() != self.lengths.len()
            || vars.iter().zip(&self.lengths).any(|(v, &n)| v.len() != n);
        if !differs {
            return Ok(());
        }
        let (name, got, want) = vars
            .iter()
            .zip(&self.lengths)
            .find(|(v, n)| v.len() != **n)
            .map_or(
                (
                    "(the variable count)".to_string(),
                    vars.len(),
                    self.lengths.len(),
                ),
                |(v, &n)| (v.name.clone(), v.len(), n),
            );
        Err(RecordError::WrongComponent {
            topic,
            name,
            got,
            want,
        })
    }

    /// The file being written.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Queues the message in `self.buf` for the writer thread, leaving a cleared buffer in its
    /// place. A write that failed on the thread is reported here, at the next message.
    fn emit(&mut self, id: u16, ns: u64, context: &'static str) -> Result<(), RecordError> {
        let (seq, last) = self.sequence.entry(id).or_insert((0, 0));
        if ns < *last {
            return Err(RecordError::BackInTime {
                topic: context,
                t: ns as f64 * 1e-9,
                last: *last as f64 * 1e-9,
            });
        }
        *last = ns;
        let header = MessageHeader {
            channel_id: id,
            sequence: *seq,
            log_time: ns,
            publish_time: ns,
        };
        *seq = seq.wrapping_add(1);
        let mut spare = self
            .sink
            .recycled
            .try_recv()
            .unwrap_or_else(|_| Vec::with_capacity(self.buf.len()));
        spare.clear();
        let data = std::mem::replace(&mut self.buf, spare);
        let sent = self.sink.tx.as_ref().map(|tx| {
            tx.send(Outgoing {
                header,
                data,
                context,
            })
        });
        if let Some(Ok(())) = sent {
            return Ok(());
        }
        // The thread has stopped, so on a failed write: that is the error to report.
        match self.sink.writer_back(&self.path) {
            Err(e) => Err(e),
            Ok(_) => Err(RecordError::Mcap {
                path: self.path.display().to_string(),
                context: format!("writing {context}"),
                source: McapError::Io(std::io::Error::other("the trace was already closed")),
            }),
        }
    }

    /// Logs the controller's parameters at `t` (s) if they differ from the last logged ones
    /// (always the first time). Returns whether a message was written.
    pub fn log_parameters<C: Component + ?Sized>(
        &mut self,
        t: f64,
        c: &C,
    ) -> Result<bool, RecordError> {
        let ns = time_ns(t, topics::PARAMETERS)?;
        self.check_component(c, topics::PARAMETERS)?;
        self.buf.clear();
        put_double(&mut self.buf, 1, t); // 9 bytes: tag and value
        encode_vars(
            &mut self.buf,
            &self.parameters,
            c,
            &mut self.scratch,
            topics::PARAMETERS,
        )?;
        if self.last_parameters.as_deref() == Some(&self.buf[9..]) {
            return Ok(false);
        }
        let last = self.last_parameters.get_or_insert_with(Vec::new);
        last.clear();
        last.extend_from_slice(&self.buf[9..]);
        self.emit(self.ids.parameters, ns, topics::PARAMETERS)?;
        Ok(true)
    }

    /// Logs the controller's inputs and outputs at `t` (s): call it after each controller step,
    /// with the time at the start of that step.
    pub fn log_controller<C: Component + ?Sized>(
        &mut self,
        t: f64,
        c: &C,
    ) -> Result<(), RecordError> {
        let ns = time_ns(t, topics::INPUTS)?;
        self.check_component(c, topics::INPUTS)?;
        self.buf.clear();
        put_double(&mut self.buf, 1, t);
        encode_vars(
            &mut self.buf,
            &self.inputs,
            c,
            &mut self.scratch,
            topics::INPUTS,
        )?;
        self.emit(self.ids.inputs, ns, topics::INPUTS)?;
        self.buf.clear();
        put_double(&mut self.buf, 1, t);
        encode_vars(
            &mut self.buf,
            &self.outputs,
            c,
            &mut self.scratch,
            topics::OUTPUTS,
        )?;
        self.emit(self.ids.outputs, ns, topics::OUTPUTS)
    }

    /// Logs a function broadcast at `t` (s): the shape index, name, transform and the
    /// world-frame function parameters on `/controller/function`, the grid of f over the arena
    /// on `/function/grid`, and the zero contour as line strips (entity `contour`) on `/scene`.
    pub fn log_function(&mut self, t: f64, c: &SwarmController) -> Result<(), RecordError> {
        self.log_function_with(t, c, None)
    }

    /// The arena the recorder draws the field and the contour over.
    pub fn arena(&self) -> Bounds {
        self.arena
    }

    /// [`Self::log_function`] reusing `contour` when given: the zero contour of
    /// `c.function()` over [`Self::arena`] that the caller already extracted (the run loop
    /// does, for its metrics), so a switch of a large arena costs one extraction, not two.
    pub fn log_function_with(
        &mut self,
        t: f64,
        c: &SwarmController,
        contour: Option<&ZeroContour>,
    ) -> Result<(), RecordError> {
        let ns = time_ns(t, topics::FUNCTION)?;
        let index = c.shape_index();
        let name = usize::try_from(index)
            .ok()
            .and_then(|i| c.library().get(i))
            .map_or("custom", |e| e.name.as_str());
        let tr = c.transform();
        let msg = json!({
            "t": t,
            "shape_index": index,
            "name": name,
            "transform": {"tx": tr.tx, "ty": tr.ty, "rotation": tr.rotation, "scale": tr.scale},
            "function": c.function(),
        });
        self.buf.clear();
        serde_json::to_writer(&mut self.buf, &msg).expect("json");
        self.emit(self.ids.function, ns, topics::FUNCTION)?;

        // Grid of f at cell centres, FLOAT32, row-major with y outer.
        let a = self.arena;
        // Coarsened for a scaled-up arena to at most limits::MAX_GRID_CELLS cells.
        let res =
            isoswarm_core::limits::grid_cell(a.width(), a.height(), self.options.grid_resolution);
        let nx = ((a.width() / res).ceil() as usize).max(1);
        let ny = ((a.height() / res).ceil() as usize).max(1);
        let values =
            c.function()
                .sample_grid(a.min_x + 0.5 * res, a.min_y + 0.5 * res, res, res, nx, ny);
        let bytes: Vec<u8> = values
            .iter()
            .flat_map(|&v| (v as f32).to_le_bytes())
            .collect();
        self.buf.clear();
        self.buf.extend_from_slice(b"{\"timestamp\":");
        jtime(&mut self.buf, ns);
        let _ = write!(self.buf, ",\"frame_id\":\"{FRAME_ID}\",\"pose\":");
        jpose(&mut self.buf, a.min_x, a.min_y, -0.01, 0.0);
        let _ = write!(
            self.buf,
            ",\"column_count\":{nx},\"cell_size\":{{\"x\":{res:?},\"y\":{res:?}}},\
             \"row_stride\":{},\"cell_stride\":4,\
             \"fields\":[{{\"name\":\"f\",\"offset\":0,\"type\":7}}],\"data\":\"",
            nx * 4
        );
        base64_into(&mut self.buf, &bytes);
        self.buf.extend_from_slice(b"\"}");
        self.emit(self.ids.grid, ns, topics::GRID)?;

        // The zero contour as line strips (a closed piece repeats its first point).
        let extracted;
        let contour = match contour {
            Some(k) => k,
            None => {
                extracted = ZeroContour::extract(
                    c.function(),
                    a,
                    self.options
                        .contour_resolution
                        .max(isoswarm_core::sim::contour_resolution(&a)),
                );
                &extracted
            }
        };
        self.buf.clear();
        jentity_open(&mut self.buf, ns, "contour");
        self.buf.extend_from_slice(b",\"lines\":[");
        for (k, piece) in contour.pieces.iter().enumerate() {
            if k > 0 {
                self.buf.push(b',');
            }
            self.buf.extend_from_slice(b"{\"type\":0,\"pose\":");
            jpose(&mut self.buf, 0.0, 0.0, 0.0, 0.0);
            self.buf
                .extend_from_slice(b",\"thickness\":0.04,\"scale_invariant\":false,\"points\":[");
            let first = piece.points.first().copied();
            let closing = if piece.closed { first } else { None };
            for (j, p) in piece.points.iter().chain(closing.iter()).enumerate() {
                if j > 0 {
                    self.buf.push(b',');
                }
                jvec3(&mut self.buf, p[0], p[1], 0.0);
            }
            self.buf.extend_from_slice(b"],\"color\":");
            jcolor(&mut self.buf, CONTOUR_COLOR);
            self.buf
                .extend_from_slice(b",\"colors\":[],\"indices\":[]}");
        }
        self.buf.push(b']');
        jentity_close(&mut self.buf, &["lines"]);
        self.emit(self.ids.scene, ns, topics::SCENE)
    }

    /// Whether a rate-limited channel is due at `ns`; advances its schedule when it is. Due
    /// times step by exactly one period (no drift), with half a microsecond of slack for the
    /// rounding of `t · 1e9`; a caller that fell behind restarts the schedule at `ns`.
    fn due(next: &mut Option<u64>, ns: u64, hz: f64) -> bool {
        const SLACK: u64 = 500;
        let period = if hz > 0.0 && hz.is_finite() {
            (1e9 / hz).round() as u64
        } else {
            0
        };
        let base = match *next {
            Some(n) if ns + SLACK < n => return false,
            Some(n) => n,
            None => ns,
        };
        let mut n = base + period;
        if n + SLACK <= ns {
            n = ns + period;
        }
        *next = Some(n);
        true
    }

    /// Logs ground-truth poses at `t` (s), at most at [`RecordOptions::truth_hz`]. Returns
    /// whether a message was written.
    pub fn log_truth(&mut self, t: f64, truth: &Truth<'_>) -> Result<bool, RecordError> {
        let ns = time_ns(t, topics::TRUTH)?;
        if !Self::due(&mut self.next_truth, ns, self.options.truth_hz) {
            return Ok(false);
        }
        self.buf.clear();
        put_double(&mut self.buf, 1, t);
        for (k, v) in [truth.x, truth.y, truth.theta, truth.vx, truth.vy]
            .iter()
            .enumerate()
        {
            put_doubles(&mut self.buf, k as u32 + 2, v);
        }
        put_bools(&mut self.buf, 7, truth.active);
        self.emit(self.ids.truth, ns, topics::TRUTH)?;
        Ok(true)
    }

    /// Logs the robots (entity `robots`: a cube or sphere each, and heading arrows) on
    /// `/scene` at `t` (s), at most at [`RecordOptions::scene_hz`]. Returns whether a message
    /// was written.
    pub fn log_scene(&mut self, t: f64, truth: &Truth<'_>) -> Result<bool, RecordError> {
        let ns = time_ns(t, topics::SCENE)?;
        if !Self::due(&mut self.next_scene, ns, self.options.scene_hz) {
            return Ok(false);
        }
        let b = &mut self.buf;
        b.clear();
        jentity_open(b, ns, "robots");
        let active = |i: usize| truth.active.get(i).copied().unwrap_or(false);
        let n = truth.x.len();
        let st = &self.scene_text;
        let glyph_key = st.key;
        let _ = write!(b, ",\"{glyph_key}\":[");
        let mut first = true;
        for i in (0..n).filter(|&i| active(i)) {
            if !first {
                b.push(b',');
            }
            first = false;
            jpose32(b, truth.x[i], truth.y[i], &st.z, truth.theta[i]);
            b.extend_from_slice(&st.glyph_tail);
        }
        b.extend_from_slice(b"],\"arrows\":[");
        let mut first = true;
        for i in (0..n).filter(|&i| active(i)) {
            let (yaw, shaft) = match self.glyph {
                RobotGlyph::Sphere { diameter } => {
                    let speed = truth.vx[i].hypot(truth.vy[i]);
                    if speed < 1e-3 {
                        continue;
                    }
                    (truth.vy[i].atan2(truth.vx[i]), speed.max(0.5 * diameter))
                }
                RobotGlyph::Box { length, .. } => (truth.theta[i], 0.6 * length),
            };
            if !first {
                b.push(b',');
            }
            first = false;
            jpose32(b, truth.x[i], truth.y[i], &st.z_arrow, yaw);
            b.extend_from_slice(b",\"shaft_length\":");
            jnum32(b, shaft);
            b.extend_from_slice(&st.arrow_tail);
        }
        b.push(b']');
        jentity_close(b, &[glyph_key, "arrows"]);
        self.emit(self.ids.scene, ns, topics::SCENE)?;
        Ok(true)
    }

    /// Logs one step's metrics at `m.t` (non-finite values as `null`).
    pub fn log_metrics(&mut self, m: &StepMetrics) -> Result<(), RecordError> {
        let ns = time_ns(m.t, topics::METRICS)?;
        let b = &mut self.buf;
        b.clear();
        b.extend_from_slice(b"{\"t\":");
        jnum_or_null(b, m.t);
        let _ = write!(b, ",\"robots\":{}", m.robots);
        for (k, v) in [
            ("energy", m.energy),
            ("lyapunov", m.lyapunov),
            ("mean_distance", m.mean_distance),
            ("max_distance", m.max_distance),
            ("fraction_within", m.fraction_within),
        ] {
            let _ = write!(b, ",\"{k}\":");
            jnum_or_null(b, v);
        }
        b.push(b'}');
        self.emit(self.ids.metrics, ns, topics::METRICS)
    }

    /// Writes the summary and index and closes the file, reporting any error.
    pub fn finish(mut self) -> Result<RecordingSummary, RecordError> {
        let shown = self.path.display().to_string();
        let mut writer = self.sink.writer_back(&self.path)?;
        let summary = writer.finish().map_err(|source| RecordError::Mcap {
            path: shown.clone(),
            context: "finishing the file".into(),
            source,
        })?;
        let io = |source| RecordError::Io {
            path: shown.clone(),
            source,
        };
        let file = writer
            .into_inner()
            .into_inner()
            .map_err(|e| io(e.into_error()))?;
        file.sync_all().map_err(io)?;
        let bytes = file.metadata().map_err(io)?.len();
        let stats = summary.stats.unwrap_or_default();
        let mut messages = BTreeMap::new();
        for (id, count) in &stats.channel_message_counts {
            if let Some(ch) = summary.channels.get(id) {
                messages.insert(ch.topic.clone(), *count);
            }
        }
        Ok(RecordingSummary {
            path: self.path,
            bytes,
            messages,
            chunks: summary.chunk_indexes.len(),
            time_range_ns: (stats.message_start_time, stats.message_end_time),
        })
    }
}

/// How a recorded run ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunOutcome {
    /// Macro steps taken.
    pub steps: u64,
    /// Simulated time reached (s).
    pub t_end: f64,
    /// Whether it stopped early because the stop flag was set.
    pub interrupted: bool,
}

/// Runs `runner` until `until` (s), recording everything: the starting state (unless
/// [`log_start`] already did), the parameters on change, each function switch, the controller's inputs and outputs every step, truth and
/// scene at their rates, and the metrics; `observe` is called after each step. Stops early,
/// with a complete file still to [`Recorder::finish`], once `stop` is set.
/// Returns how the run ended and the summary of every phase (as [`Runner::run`]).
pub fn run_recorded<P: Plant>(
    runner: &mut Runner<P>,
    rec: &mut Recorder,
    until: f64,
    stop: &AtomicBool,
    mut observe: impl FnMut(&Runner<P>, &isoswarm_core::sim::MacroStep),
) -> Result<(RunOutcome, Vec<PhaseSummary>), RecordError> {
    log_start(rec, runner)?;
    let dt = runner.settings.control_dt;
    let mut steps = 0;
    let mut failed = None;
    let (summaries, completed) = runner.run_while(until, |r, m| {
        steps += 1;
        // The step started at (steps − 1)·dt: the master's own time convention, bit for bit.
        if let Err(e) = log_step(rec, r, m, (r.steps() - 1) as f64 * dt) {
            failed = Some(e);
            return false;
        }
        observe(r, m);
        !stop.load(Ordering::Relaxed)
    })?;
    if let Some(e) = failed {
        return Err(e);
    }
    let outcome = RunOutcome {
        steps,
        t_end: runner.time(),
        interrupted: !completed,
    };
    Ok((outcome, summaries))
}

/// Records the state a recording starts from: the parameters, truth and scene at the
/// runner's current time, once per recording (later calls do nothing). [`run_recorded`]
/// calls it first; so does anyone who records a [`Runner`] they step themselves, before their
/// first [`log_step`].
pub fn log_start<P: Plant>(rec: &mut Recorder, runner: &Runner<P>) -> Result<(), RecordError> {
    if rec.started {
        return Ok(());
    }
    rec.started = true;
    let t0 = runner.time();
    rec.log_parameters(t0, &runner.controller)?;
    let truth = runner.plant.truth();
    rec.log_truth(t0, &truth)?;
    rec.log_scene(t0, &truth)?;
    Ok(())
}

/// Records one macro step that started at `t` (s): the function broadcast if a phase started,
/// the parameters if they changed, the controller's inputs and outputs, truth and scene at
/// their rates, and the metrics. [`run_recorded`] calls it after every step; a caller stepping
/// a [`Runner`] itself (the Python `Simulation`) calls it the same way, so both write the
/// same trace.
pub fn log_step<P: Plant>(
    rec: &mut Recorder,
    r: &Runner<P>,
    m: &isoswarm_core::sim::MacroStep,
    t: f64,
) -> Result<(), RecordError> {
    if m.phase_started.is_some() {
        // The run loop's own contour, when it is exactly the one the recorder would extract:
        // same function, same arena, same grid step.
        let a = rec.arena();
        let shared = r.contour().filter(|_| {
            r.settings.metric_bounds == Some(a)
                && rec.options.contour_resolution <= isoswarm_core::sim::contour_resolution(&a)
        });
        rec.log_function_with(t, &r.controller, shared)?;
    }
    rec.log_parameters(t, &r.controller)?;
    rec.log_controller(t, &r.controller)?;
    let truth = r.plant.truth();
    rec.log_truth(m.metrics.t, &truth)?;
    rec.log_scene(m.metrics.t, &truth)?;
    rec.log_metrics(&m.metrics)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn varint_lengths_match_the_encoding() {
        for v in [0u64, 1, 127, 128, 300, 16_383, 16_384, u64::MAX] {
            let mut b = Vec::new();
            put_varint(&mut b, v);
            assert_eq!(b.len(), varint_len(v), "{v}");
        }
        assert_eq!(zigzag(0), 0);
        assert_eq!(zigzag(-1), 1);
        assert_eq!(zigzag(1), 2);
        assert_eq!(zigzag(i64::MIN), u64::MAX);
    }

    #[test]
    fn base64_matches_known_vectors() {
        for (i, o) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foobar", "Zm9vYmFy"),
        ] {
            let mut b = Vec::new();
            base64_into(&mut b, i.as_bytes());
            assert_eq!(String::from_utf8(b).unwrap(), o);
        }
    }

    #[test]
    fn every_shipped_shape_has_its_source_text() {
        for n in isoswarm_core::shapes::Shape::builtin_names() {
            assert!(shape_source_text(n).is_some(), "{n}");
        }
    }

    #[test]
    fn rate_limit_keeps_the_requested_period() {
        let mut next = None;
        let hits: Vec<u64> = (0..100u64)
            .map(|k| k * 10_000_000) // 100 Hz calls
            .filter(|&ns| Recorder::due(&mut next, ns, 10.0))
            .collect();
        assert_eq!(hits.len(), 10);
        assert_eq!(hits[1] - hits[0], 100_000_000);
        let mut every = None;
        assert!((0..5).all(|k| Recorder::due(&mut every, k, 0.0)));
    }
}
