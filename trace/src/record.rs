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
//! | `/scene` | `foxglove.SceneUpdate` (protobuf, the SDK's) | protobuf | robots at [`RecordOptions::scene_hz`], the zero contour at each switch |
//! | `/function/grid` | `foxglove.Grid` (protobuf, the SDK's) | protobuf | at each function switch |
//! | `/metrics` | `isoswarm.StepMetrics` (protobuf) | protobuf | every macro step |
//!
//! The scene and the grid are the Foxglove SDK's well-known messages, built and encoded by
//! [`crate::scene`]; Foxglove has no well-known type for a row of scalars, so the metrics
//! are a message of their own that the Plot panel reads field by field. Format 1 traces (JSON
//! scene, grid and metrics) still read, replay and render.
//!
//! Each message is produced once and goes to the file and, with [`Recorder::stream_to`], to a
//! live viewer. The file is written here with the `mcap` crate (the one the SDK writes with)
//! rather than through the SDK's own MCAP sink, which logs a failed write as a warning and
//! goes on: a full disk must stop the run with an error, and the chunks are compressed on a
//! thread of their own.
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
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;

use mcap::McapError;
use mcap::records::{MessageHeader, Metadata};
use serde_json::json;

pub use crate::proto::field_name;
use crate::proto::*;
pub use crate::scene::SchemaSpec;
use isoswarm_core::component::{Causality, Component};
use isoswarm_core::contour::{Bounds, ZeroContour};
use isoswarm_core::controller::SwarmController;
use isoswarm_core::error::ComponentError;
use isoswarm_core::implicit::ImplicitFunction;
use isoswarm_core::metrics::StepMetrics;
use isoswarm_core::scenario::Scenario;
use isoswarm_core::sim::{PhaseSummary, Plant, Runner, Truth};

/// Version of the trace layout (channels, schemas, metadata). Readers take this one and every
/// earlier one, and refuse later ones.
pub const TRACE_FORMAT_VERSION: u32 = 2;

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

/// One channel of a trace: what the MCAP file declares and a live viewer is advertised.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelSpec {
    /// The topic.
    pub topic: &'static str,
    /// The schema.
    pub schema: SchemaSpec,
    /// `protobuf` or `json`.
    pub message_encoding: &'static str,
    /// Channel metadata.
    pub metadata: BTreeMap<String, String>,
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
    /// Every channel's topic, schema and metadata, in [`topics::ALL`] order.
    specs: Vec<ChannelSpec>,
    /// The live viewers' mirror of every channel, when streaming.
    live: Option<crate::live::LiveChannels>,
    /// Library shapes the trace holds so far (the metadata's, then those broadcast in full).
    library_len: usize,
    /// Shape files given to the run while it went on, attached when it is finished.
    late_shapes: Vec<(String, String)>,
    /// Whether the next message stays true until replaced (the zero contour on `/scene`).
    latch_next: bool,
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
    scene: crate::scene::SceneBuilder,
    arena: Bounds,
    next_truth: Option<u64>,
    next_scene: Option<u64>,
    /// Whether [`log_start`] has recorded the starting state.
    started: bool,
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

/// The `isoswarm.StepMetrics` message of `m` (protobuf: `t` 1, `robots` 2, then `energy`,
/// `lyapunov`, `mean_distance`, `max_distance` and `fraction_within`; infinite and NaN values
/// are written as they are).
fn encode_metrics(m: &StepMetrics, buf: &mut Vec<u8>) {
    buf.clear();
    put_double(buf, 1, m.t);
    put_tag(buf, 2, 0);
    put_varint(buf, zigzag(m.robots as i64));
    for (k, v) in [
        m.energy,
        m.lyapunov,
        m.mean_distance,
        m.max_distance,
        m.fraction_within,
    ]
    .into_iter()
    .enumerate()
    {
        put_double(buf, k as u32 + 3, v);
    }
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

        let proto = |name: &str, data: Vec<u8>| SchemaSpec {
            name: name.into(),
            encoding: "protobuf".into(),
            data,
        };
        let schemas = [
            proto(schema_names::INPUTS, inputs_desc),
            proto(schema_names::OUTPUTS, outputs_desc),
            proto(schema_names::PARAMETERS, parameters_desc),
            SchemaSpec {
                name: schema_names::FUNCTION.into(),
                encoding: "jsonschema".into(),
                data: serde_json::to_vec_pretty(&function_schema()).expect("json"),
            },
            proto(schema_names::TRUTH, truth_descriptor()),
            crate::scene::scene_update_schema(),
            crate::scene::grid_schema(),
            proto(schema_names::METRICS, metrics_descriptor()),
        ];
        let specs: Vec<ChannelSpec> = schemas
            .into_iter()
            .enumerate()
            .map(|(k, schema)| ChannelSpec {
                topic: topics::ALL[k],
                message_encoding: if schema.encoding == "protobuf" {
                    "protobuf"
                } else {
                    "json"
                },
                // The controller channels say how many robot and neighbour slots they carry.
                metadata: if k <= 2 {
                    counts.clone()
                } else {
                    BTreeMap::new()
                },
                schema,
            })
            .collect();
        let mut ids = [0u16; 8];
        for (k, c) in specs.iter().enumerate() {
            let sid = writer
                .add_schema(&c.schema.name, &c.schema.encoding, &c.schema.data)
                .map_err(mcap_err("adding schemas"))?;
            ids[k] = writer
                .add_channel(sid, c.topic, c.message_encoding, &c.metadata)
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
            specs,
            live: None,
            library_len: meta.shapes.len(),
            late_shapes: Vec::new(),
            latch_next: false,
            sequence: BTreeMap::new(),
            lengths: table.variables().iter().map(|v| v.len()).collect(),
            inputs,
            outputs,
            parameters,
            buf: Vec::with_capacity(1 << 14),
            last_parameters: None,
            scratch: Scratch::default(),
            options,
            scene: crate::scene::SceneBuilder::new(meta.robot_glyph),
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

    /// Every channel the recording writes, in [`topics::ALL`] order.
    pub fn channels(&self) -> &[ChannelSpec] {
        &self.specs
    }

    /// From now on every message also goes to the viewers of `live`, on channels with the
    /// same topics and schemas as the file's. The file gets every message whatever the
    /// viewers do; a viewer that falls behind loses its oldest messages, never the file.
    pub fn stream_to(&mut self, live: &crate::live::LiveServer) {
        self.live = Some(live.channels(&self.specs));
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
        let latch = std::mem::take(&mut self.latch_next) || crate::live::latched_topic(context);
        if let Some(live) = &self.live {
            live.log(context, &self.buf, ns, latch);
        }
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

    /// Attaches the shape file `text` of shape `name`, given to the run while it went on (a
    /// drawing), as `shapes/<name>.toml` when the trace is finished, beside the scenario's own.
    pub fn attach_shape(&mut self, name: &str, text: &str) {
        self.late_shapes.push((name.to_string(), text.to_string()));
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
        let mut msg = json!({
            "t": t,
            "shape_index": index,
            "name": name,
            "transform": {"tx": tr.tx, "ty": tr.ty, "rotation": tr.rotation, "scale": tr.scale},
            "function": c.function(),
        });
        // Library shapes added during the run (switched to by name, drawn, steered) are not in
        // the metadata written at the start: their first broadcast carries them in full, in
        // the shape frame, so that a replay can add them to its library.
        if let Ok(i) = usize::try_from(index)
            && i >= self.library_len
            && let Some(entry) = c.library().get(i)
        {
            msg["shape_function"] = json!(entry.function);
            self.library_len = c.library().len();
        }
        self.buf.clear();
        serde_json::to_writer(&mut self.buf, &msg).expect("json");
        self.emit(self.ids.function, ns, topics::FUNCTION)?;

        let a = self.arena;
        // Coarsened for a scaled-up arena to at most limits::MAX_GRID_CELLS cells.
        let res =
            isoswarm_core::limits::grid_cell(a.width(), a.height(), self.options.grid_resolution);
        crate::scene::encode_grid(ns, c.function(), &a, res, &mut self.buf);
        self.emit(self.ids.grid, ns, topics::GRID)?;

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
        crate::scene::encode_contour(ns, contour, &mut self.buf);
        self.latch_next = true;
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
        self.scene.encode_robots(ns, truth, &mut self.buf);
        self.emit(self.ids.scene, ns, topics::SCENE)?;
        Ok(true)
    }

    /// Logs one step's metrics at `m.t` (non-finite values as `null`).
    pub fn log_metrics(&mut self, m: &StepMetrics) -> Result<(), RecordError> {
        let ns = time_ns(m.t, topics::METRICS)?;
        encode_metrics(m, &mut self.buf);
        self.emit(self.ids.metrics, ns, topics::METRICS)
    }

    /// Writes the summary and index and closes the file, reporting any error.
    pub fn finish(mut self) -> Result<RecordingSummary, RecordError> {
        let shown = self.path.display().to_string();
        let mut writer = self.sink.writer_back(&self.path)?;
        for (name, text) in std::mem::take(&mut self.late_shapes) {
            writer
                .attach(&mcap::Attachment {
                    log_time: 0,
                    create_time: 0,
                    name: format!("shapes/{name}.toml"),
                    media_type: "application/toml".into(),
                    data: std::borrow::Cow::Borrowed(text.as_bytes()),
                })
                .map_err(|source| RecordError::Mcap {
                    path: shown.clone(),
                    context: "writing attachments".into(),
                    source,
                })?;
        }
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
    observe: impl FnMut(&mut Runner<P>, &isoswarm_core::sim::MacroStep),
) -> Result<(RunOutcome, Vec<PhaseSummary>), RecordError> {
    match run_recorded_until_a_write_fails(runner, rec, until, stop, observe)? {
        (_, _, Some(e)) => Err(e),
        (outcome, phases, None) => Ok((outcome, phases)),
    }
}

/// [`run_recorded`], where a write that fails (a full disk, a file-size cap) stops the run as
/// a stop flag would: returns what ran up to it (interrupted), and the write's error. An error
/// of the run itself, or of the first records, is still an error.
pub fn run_recorded_until_a_write_fails<P: Plant>(
    runner: &mut Runner<P>,
    rec: &mut Recorder,
    until: f64,
    stop: &AtomicBool,
    mut observe: impl FnMut(&mut Runner<P>, &isoswarm_core::sim::MacroStep),
) -> Result<(RunOutcome, Vec<PhaseSummary>, Option<RecordError>), RecordError> {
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
    let outcome = RunOutcome {
        steps,
        t_end: runner.on_period(runner.time()),
        interrupted: !completed,
    };
    Ok((outcome, summaries, failed))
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
