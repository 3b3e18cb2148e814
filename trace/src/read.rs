//! Reading traces written by [`crate::record`] back, for replay and tests.
//!
//! [`TraceReader`] streams the file from start to end (one chunk in memory at a time, so it
//! works on files of any size) and decodes the controller channels with the protobuf
//! descriptors stored in the file itself, looking fields up by name: a trace from a build whose
//! variable table lists fields in another order still decodes.
//!
//! ```no_run
//! # fn main() -> Result<(), isoswarm_trace::read::TraceError> {
//! use isoswarm_trace::read::{TraceEvent, TraceReader};
//!
//! let mut trace = TraceReader::open("run.mcap")?;
//! println!("scenario {}", trace.meta().scenario_name);
//! for event in &mut trace {
//!     if let TraceEvent::Controller(rec) = event? {
//!         println!("t = {} s, f[0] = {}", rec.t, rec.outputs.f[0]);
//!     }
//! }
//! # Ok(()) }
//! ```
//!
//! Bad input gives a one-line [`TraceError`] naming the file and the problem (and the channel
//! or byte offset), never a panic. A truncated file (a run killed before
//! [`crate::record::Recorder::finish`]) yields every message of its complete chunks, then one
//! [`TraceError::Truncated`], after which [`TraceReader::truncated`] reports where it ended.

use std::collections::{HashMap, VecDeque};
use std::fs::File;
use std::io::Read as _;
use std::path::Path;

use mcap::records;
use serde::Deserialize;

use crate::proto::*;
use crate::record::{
    ShapeRecord, TRACE_FORMAT_VERSION, field_name, metadata_names, schema_names, topics,
};
use crate::source::{Rec, Source, SourceError, read_summary};
use isoswarm_core::component::ValueType;
use isoswarm_core::frame::{ControlOutput, SensorFrame};
use isoswarm_core::implicit::{ImplicitFunction, Similarity};
use isoswarm_core::metrics::StepMetrics;

/// Why a trace could not be read.
#[derive(Debug, thiserror::Error)]
pub enum TraceError {
    /// The file could not be opened or read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The file does not start with the MCAP magic.
    #[error("{path}: not an MCAP file (no MCAP magic at byte 0)")]
    NotMcap {
        /// The file.
        path: String,
    },
    /// The file ends inside a record: the run was cut off before the recorder finished.
    #[error(
        "{path}: truncated: the file ends at byte {offset} inside a record{}",
        after.map_or(String::new(), |t| format!("; messages up to t = {t} s were read"))
    )]
    Truncated {
        /// The file.
        path: String,
        /// Its length (bytes).
        offset: u64,
        /// Simulated time (s) of the last message read, if any.
        after: Option<f64>,
    },
    /// The MCAP structure is damaged.
    #[error("{path}: corrupt MCAP near byte {offset}: {}", one_line(source))]
    Corrupt {
        /// The file.
        path: String,
        /// Bytes read so far.
        offset: u64,
        /// The MCAP reader's error.
        source: mcap::McapError,
    },
    /// A channel every trace has is missing.
    #[error("{path}: no {topic} channel: not an isoswarm controller trace")]
    MissingChannel {
        /// The file.
        path: String,
        /// The missing topic.
        topic: &'static str,
    },
    /// A channel has a schema this reader does not know.
    #[error(
        "{path}: channel {topic} has schema '{schema}' (encoding '{encoding}'); expected '{expected}'"
    )]
    UnknownSchema {
        /// The file.
        path: String,
        /// The channel.
        topic: String,
        /// Its schema name.
        schema: String,
        /// Its schema encoding.
        encoding: String,
        /// What this reader expects.
        expected: String,
    },
    /// A schema is of the right kind but unusable (a missing field, a wrong field type).
    #[error("{path}: channel {topic}: {message}")]
    BadSchema {
        /// The file.
        path: String,
        /// The channel.
        topic: String,
        /// What is wrong.
        message: String,
    },
    /// The trace was written in a format version this build does not read.
    #[error(
        "{path}: trace format version {found} (written by isoswarm {writer}); this build reads versions 1 to {TRACE_FORMAT_VERSION}"
    )]
    IncompatibleVersion {
        /// The file.
        path: String,
        /// The version found.
        found: String,
        /// The crate version that wrote it.
        writer: String,
    },
    /// A metadata record every trace has is missing or malformed.
    #[error("{path}: metadata '{name}': {message}")]
    BadMetadata {
        /// The file.
        path: String,
        /// The metadata record name.
        name: &'static str,
        /// What is wrong.
        message: String,
    },
    /// One message could not be decoded (reading may go on with the next).
    #[error("{path}: message on {topic} at log time {log_time} ns: {message}")]
    Decode {
        /// The file.
        path: String,
        /// The channel.
        topic: String,
        /// Its log time (ns).
        log_time: u64,
        /// What is wrong.
        message: String,
    },
}

/// What the trace says about itself.
#[derive(Debug, Clone, PartialEq)]
pub struct TraceMeta {
    /// Trace format version.
    pub format_version: u32,
    /// Version of the crate that wrote it.
    pub crate_version: String,
    /// Scenario name.
    pub scenario_name: String,
    /// The scenario file's text.
    pub scenario_text: String,
    /// The controller's shape library, in index order.
    pub shapes: Vec<ShapeRecord>,
    /// Robot slots.
    pub robots: usize,
    /// Neighbour slots per robot.
    pub max_neighbours: usize,
    /// The controller's step (s), if the trace records it.
    pub control_dt: Option<f64>,
}

/// One channel of the file.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChannelInfo {
    /// Channel id.
    pub id: u16,
    /// Topic.
    pub topic: String,
    /// Schema name (empty without a schema).
    pub schema_name: String,
    /// Schema encoding (`protobuf`, `jsonschema`, …).
    pub schema_encoding: String,
    /// Message encoding (`protobuf`, `json`, …).
    pub message_encoding: String,
}

/// Decoded values of one protobuf field.
#[derive(Debug, Clone, PartialEq)]
pub enum Values {
    /// Real values.
    Real(Vec<f64>),
    /// Integer values.
    Integer(Vec<i64>),
    /// Boolean values.
    Boolean(Vec<bool>),
}

impl Values {
    pub(crate) fn empty(ty: ValueType) -> Self {
        match ty {
            ValueType::Real => Self::Real(Vec::new()),
            ValueType::Integer => Self::Integer(Vec::new()),
            ValueType::Boolean => Self::Boolean(Vec::new()),
        }
    }
}

/// The controller's inputs and outputs of one macro step.
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerRecord {
    /// Simulated time at the start of the step (s).
    pub t: f64,
    /// The message log time (ns).
    pub log_time_ns: u64,
    /// The `shape` input (library index).
    pub shape: i64,
    /// The `transform.*` inputs.
    pub transform: Similarity,
    /// The sensor inputs.
    pub inputs: SensorFrame,
    /// The outputs.
    pub outputs: ControlOutput,
}

/// A logged set of controller parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterRecord {
    /// Simulated time (s).
    pub t: f64,
    /// (protobuf field name, values) in schema order; field names are variable names with `.`
    /// replaced by `_`.
    pub fields: Vec<(String, Values)>,
}

impl ParameterRecord {
    fn get(&self, name: &str) -> Option<&Values> {
        let f = field_name(name);
        self.fields.iter().find(|(n, _)| *n == f).map(|(_, v)| v)
    }

    /// A real parameter by variable name (`repulsion.gain`) or field name (`repulsion_gain`).
    pub fn real(&self, name: &str) -> Option<f64> {
        match self.get(name)? {
            Values::Real(v) => v.first().copied(),
            _ => None,
        }
    }

    /// An integer parameter by variable or field name.
    pub fn integer(&self, name: &str) -> Option<i64> {
        match self.get(name)? {
            Values::Integer(v) => v.first().copied(),
            _ => None,
        }
    }

    /// A boolean parameter by variable or field name.
    pub fn boolean(&self, name: &str) -> Option<bool> {
        match self.get(name)? {
            Values::Boolean(v) => v.first().copied(),
            _ => None,
        }
    }
}

/// A function broadcast.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct FunctionRecord {
    /// Simulated time (s).
    pub t: f64,
    /// Library index (−1 for a custom function).
    pub shape_index: i64,
    /// Shape name.
    pub name: String,
    /// Formation transform.
    pub transform: Similarity,
    /// The world-frame function the robots descend.
    pub function: ImplicitFunction,
    /// A library shape added during the run, at its first broadcast: its function in the
    /// shape frame (the library entry; older traces never carry it).
    #[serde(default)]
    pub shape_function: Option<ImplicitFunction>,
}

/// Ground-truth poses.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TruthRecord {
    /// Simulated time (s).
    pub t: f64,
    /// x (m).
    pub x: Vec<f64>,
    /// y (m).
    pub y: Vec<f64>,
    /// Heading (rad).
    pub theta: Vec<f64>,
    /// Velocity x (m/s).
    pub vx: Vec<f64>,
    /// Velocity y (m/s).
    pub vy: Vec<f64>,
    /// Occupied slots.
    pub active: Vec<bool>,
}

/// One decoded message.
#[derive(Debug, Clone, PartialEq)]
pub enum TraceEvent {
    /// Inputs and outputs of one controller step.
    Controller(Box<ControllerRecord>),
    /// A parameter change (or the initial parameters).
    Parameters(ParameterRecord),
    /// A function broadcast.
    Function(Box<FunctionRecord>),
    /// Ground-truth poses.
    Truth(TruthRecord),
    /// Step metrics (`null`s read back as +∞).
    Metrics(StepMetrics),
    /// A message on another channel (scene, grid, foreign topics), not decoded.
    Other {
        /// Topic.
        topic: String,
        /// Log time (ns).
        log_time_ns: u64,
        /// Payload size (bytes).
        bytes: usize,
    },
}

/// Where a truncated file ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Truncation {
    /// File length (bytes): it ends inside a record there.
    pub offset: u64,
    /// Simulated time (s) of the last message read.
    pub after: Option<f64>,
}

const METRICS_FIELDS: &[(&str, ValueType)] = &[
    ("t", ValueType::Real),
    ("robots", ValueType::Integer),
    ("energy", ValueType::Real),
    ("lyapunov", ValueType::Real),
    ("mean_distance", ValueType::Real),
    ("max_distance", ValueType::Real),
    ("fraction_within", ValueType::Real),
];

const TRUTH_FIELDS: &[(&str, ValueType)] = &[
    ("t", ValueType::Real),
    ("x", ValueType::Real),
    ("y", ValueType::Real),
    ("theta", ValueType::Real),
    ("vx", ValueType::Real),
    ("vy", ValueType::Real),
    ("active", ValueType::Boolean),
];

// ---------------------------------------------------------------------------------------------
// The reader

/// What a known channel must carry: schema name, schema encoding, required fields.
type Expected = (
    &'static str,
    &'static str,
    &'static [(&'static str, ValueType)],
);

#[derive(Debug, Clone)]
enum Decoder {
    Inputs(ProtoDecoder),
    Outputs(ProtoDecoder),
    Parameters(ProtoDecoder),
    Truth(ProtoDecoder),
    Function,
    /// Format 1: JSON.
    MetricsJson,
    /// Format 2: protobuf.
    Metrics(ProtoDecoder),
    Other,
}

#[derive(Debug, Clone)]
struct ChannelState {
    info: ChannelInfo,
    decoder: Decoder,
}

struct SchemaRec {
    name: String,
    encoding: String,
    data: Vec<u8>,
}

struct Pending {
    channel_id: u16,
    log_time: u64,
    data: Vec<u8>,
}

/// A streaming reader of a trace. Iterate it for the decoded messages, in file order (which is
/// log-time order for traces the recorder wrote).
pub struct TraceReader {
    path: String,
    src: Source,
    meta: TraceMeta,
    schemas: HashMap<u16, SchemaRec>,
    channels: HashMap<u16, ChannelState>,
    channel_schema: HashMap<u16, u16>,
    unbound: Vec<u16>,
    queue: VecDeque<Pending>,
    eof_at: Option<u64>,
    pending_inputs: Option<(u64, ControllerRecord)>,
    last_t: Option<f64>,
    done: bool,
    truncated: Option<Truncation>,
}

impl std::fmt::Debug for TraceReader {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TraceReader")
            .field("path", &self.path)
            .field("meta", &self.meta)
            .finish_non_exhaustive()
    }
}

/// A parser's error as one plain line: its first non-empty line, without terminal colour
/// codes (the MCAP reader's binary parser reports a multi-line, coloured backtrace).
pub fn one_line(e: &dyn std::fmt::Display) -> String {
    let text = e.to_string();
    let mut plain = String::with_capacity(text.len());
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        if c == '\u{1b}' {
            // CSI: ESC [ parameters final-byte.
            if chars.peek() == Some(&'[') {
                chars.next();
                for d in chars.by_ref() {
                    if ('@'..='~').contains(&d) {
                        break;
                    }
                }
            }
            continue;
        }
        plain.push(c);
    }
    plain
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty())
        .unwrap_or("")
        .trim_end_matches(':')
        .to_string()
}

impl TraceReader {
    /// Opens a trace: reads its metadata and channels (which precede every message), and
    /// checks the format version and the controller channels' schemas.
    pub fn open(path: impl AsRef<Path>) -> Result<Self, TraceError> {
        let path = path.as_ref();
        let shown = path.display().to_string();
        let io = {
            let path = shown.clone();
            move |source| TraceError::Io {
                path: path.clone(),
                source,
            }
        };
        // A FIFO would block the open and a device never end: refused before opening.
        let m = std::fs::metadata(path).map_err(&io)?;
        if !m.is_file() {
            return Err(io(std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                format!(
                    "not a regular file ({}): give a trace file",
                    isoswarm_core::limits::file_kind(&m)
                ),
            )));
        }
        let mut file = File::open(path).map_err(&io)?;
        let mut magic = [0u8; 8];
        let mut got = 0;
        while got < magic.len() {
            match file.read(&mut magic[got..]).map_err(&io)? {
                0 => break,
                n => got += n,
            }
        }
        if got < magic.len() || magic != mcap::MAGIC {
            return Err(TraceError::NotMcap { path: shown });
        }
        let summary = read_summary(path);
        let file = File::open(path).map_err(&io)?;
        let mut r = Self {
            path: shown,
            src: Source::new(file),
            meta: TraceMeta {
                format_version: 0,
                crate_version: String::new(),
                scenario_name: String::new(),
                scenario_text: String::new(),
                shapes: Vec::new(),
                robots: 0,
                max_neighbours: 0,
                control_dt: None,
            },
            schemas: HashMap::new(),
            channels: HashMap::new(),
            channel_schema: HashMap::new(),
            unbound: Vec::new(),
            queue: VecDeque::new(),
            eof_at: None,
            pending_inputs: None,
            last_t: None,
            done: false,
            truncated: None,
        };
        // A complete file's summary lists every channel, wherever it was first declared.
        if let Some(sm) = summary {
            let mut chans: Vec<_> = sm.channels.values().collect();
            chans.sort_by_key(|c| c.id);
            for c in chans {
                let schema_id = c.schema.as_ref().map_or(0, |sc| sc.id);
                if let Some(sc) = &c.schema {
                    r.register(Rec::Schema {
                        id: sc.id,
                        name: sc.name.clone(),
                        encoding: sc.encoding.clone(),
                        data: sc.data.to_vec(),
                    });
                }
                r.register(Rec::Channel(records::Channel {
                    id: c.id,
                    schema_id,
                    topic: c.topic.clone(),
                    message_encoding: c.message_encoding.clone(),
                    metadata: c.metadata.clone(),
                }));
            }
        }
        let mut metadata: Vec<records::Metadata> = Vec::new();
        // Everything before the first message: metadata, schemas, channels.
        let mut eof_error = None;
        loop {
            match r.src.next() {
                Ok(Some(Rec::Message {
                    channel_id,
                    log_time,
                    data,
                })) => {
                    r.queue.push_back(Pending {
                        channel_id,
                        log_time,
                        data,
                    });
                    break;
                }
                Ok(Some(Rec::Metadata(m))) => metadata.push(m),
                Ok(Some(rec)) => r.register(rec),
                Ok(None) => {
                    r.done = true;
                    break;
                }
                Err(SourceError::Eof) => {
                    eof_error = Some(r.src.offset);
                    break;
                }
                Err(SourceError::Mcap(source)) => {
                    return Err(TraceError::Corrupt {
                        path: r.path,
                        offset: r.src.offset,
                        source,
                    });
                }
                Err(SourceError::Io(e)) => return Err(io(e)),
            }
        }
        r.read_metadata(&metadata)?;
        for topic in [topics::INPUTS, topics::OUTPUTS] {
            if !r.channels.values().any(|c| c.info.topic == topic) {
                if let Some(offset) = eof_error {
                    return Err(TraceError::Truncated {
                        path: r.path,
                        offset,
                        after: None,
                    });
                }
                return Err(TraceError::MissingChannel {
                    path: r.path,
                    topic,
                });
            }
        }
        if metadata.iter().all(|m| m.name != metadata_names::ISOSWARM) {
            return Err(TraceError::BadMetadata {
                path: r.path,
                name: metadata_names::ISOSWARM,
                message: "missing: not written by isoswarm's recorder".into(),
            });
        }
        r.bind_new()?;
        r.eof_at = eof_error;
        Ok(r)
    }

    /// Metadata, shapes and scenario.
    pub fn meta(&self) -> &TraceMeta {
        &self.meta
    }

    /// The channels found so far (all of them, for traces the recorder wrote), by id.
    pub fn channels(&self) -> Vec<ChannelInfo> {
        let mut v: Vec<ChannelInfo> = self.channels.values().map(|c| c.info.clone()).collect();
        v.sort_by_key(|c| c.id);
        v
    }

    /// Whether (and where) the file turned out to be truncated; known once iteration reached
    /// the cut.
    pub fn truncated(&self) -> Option<Truncation> {
        self.truncated
    }

    /// The remaining controller records, skipping other messages (errors still come through).
    pub fn controller_records(
        &mut self,
    ) -> impl Iterator<Item = Result<ControllerRecord, TraceError>> + '_ {
        self.filter_map(|e| match e {
            Ok(TraceEvent::Controller(r)) => Some(Ok(*r)),
            Ok(_) => None,
            Err(e) => Some(Err(e)),
        })
    }

    fn register(&mut self, rec: Rec) {
        match rec {
            Rec::Schema {
                id,
                name,
                encoding,
                data,
            } => {
                self.schemas.insert(
                    id,
                    SchemaRec {
                        name,
                        encoding,
                        data,
                    },
                );
            }
            Rec::Channel(c) => {
                let (schema_name, schema_encoding) = self
                    .schemas
                    .get(&c.schema_id)
                    .map(|s| (s.name.clone(), s.encoding.clone()))
                    .unwrap_or_default();
                let info = ChannelInfo {
                    id: c.id,
                    topic: c.topic,
                    schema_name,
                    schema_encoding,
                    message_encoding: c.message_encoding,
                };
                let known = self.channels.get(&c.id).map(|s| s.info == info);
                if known != Some(true) {
                    self.channels.insert(
                        c.id,
                        ChannelState {
                            info,
                            decoder: Decoder::Other,
                        },
                    );
                    self.channel_schema.insert(c.id, c.schema_id);
                    self.unbound.push(c.id);
                }
            }
            _ => {}
        }
    }

    /// Binds every channel registered since the last call.
    fn bind_new(&mut self) -> Result<(), TraceError> {
        let mut ids = std::mem::take(&mut self.unbound);
        ids.sort_unstable();
        ids.dedup();
        for id in ids {
            self.bind(id)?;
        }
        Ok(())
    }

    /// Chooses the decoder of channel `id` from its topic and schema.
    fn bind(&mut self, id: u16) -> Result<(), TraceError> {
        let st = &self.channels[&id];
        let info = st.info.clone();
        let expected: Option<Expected> = match info.topic.as_str() {
            topics::INPUTS => Some((schema_names::INPUTS, "protobuf", INPUT_FIELDS)),
            topics::OUTPUTS => Some((schema_names::OUTPUTS, "protobuf", OUTPUT_FIELDS)),
            topics::PARAMETERS => Some((schema_names::PARAMETERS, "protobuf", &[])),
            topics::TRUTH => Some((schema_names::TRUTH, "protobuf", TRUTH_FIELDS)),
            topics::FUNCTION => Some((schema_names::FUNCTION, "jsonschema", &[])),
            // JSON in format 1, protobuf since.
            topics::METRICS if info.schema_encoding == "jsonschema" => {
                Some((schema_names::METRICS, "jsonschema", &[]))
            }
            topics::METRICS => Some((schema_names::METRICS, "protobuf", METRICS_FIELDS)),
            _ => None,
        };
        let Some((schema, encoding, required)) = expected else {
            return Ok(());
        };
        let msg_encoding = if encoding == "protobuf" {
            "protobuf"
        } else {
            "json"
        };
        if info.schema_name != schema
            || info.schema_encoding != encoding
            || info.message_encoding != msg_encoding
        {
            return Err(TraceError::UnknownSchema {
                path: self.path.clone(),
                topic: info.topic,
                schema: info.schema_name,
                encoding: info.schema_encoding,
                expected: format!("{schema}' ({encoding}, {msg_encoding} messages)"),
            });
        }
        let bad = |message: String| TraceError::BadSchema {
            path: self.path.clone(),
            topic: info.topic.clone(),
            message,
        };
        let decoder = if encoding == "protobuf" {
            let data = self
                .schema_data_of(id)
                .ok_or_else(|| bad("its schema record is missing".into()))?;
            let d = ProtoDecoder::from_schema(data, schema).map_err(bad)?;
            for (name, ty) in required {
                d.require(name, *ty).map_err(bad)?;
            }
            match info.topic.as_str() {
                topics::INPUTS => Decoder::Inputs(d),
                topics::OUTPUTS => Decoder::Outputs(d),
                topics::PARAMETERS => Decoder::Parameters(d),
                topics::METRICS => Decoder::Metrics(d),
                _ => Decoder::Truth(d),
            }
        } else if info.topic == topics::FUNCTION {
            Decoder::Function
        } else {
            Decoder::MetricsJson
        };
        self.channels
            .get_mut(&id)
            .expect("bound channel exists")
            .decoder = decoder;
        Ok(())
    }

    fn schema_data_of(&self, id: u16) -> Option<&[u8]> {
        let sid = *self.channel_schema.get(&id)?;
        self.schemas.get(&sid).map(|s| s.data.as_slice())
    }

    fn read_metadata(&mut self, all: &[records::Metadata]) -> Result<(), TraceError> {
        let bad = |name, message: String| TraceError::BadMetadata {
            path: self.path.clone(),
            name,
            message,
        };
        if let Some(m) = all.iter().find(|m| m.name == metadata_names::ISOSWARM) {
            let v = m
                .metadata
                .get("format_version")
                .cloned()
                .unwrap_or_default();
            let writer = m.metadata.get("crate_version").cloned().unwrap_or_default();
            let version = v.parse::<u32>();
            match version {
                Ok(1..=TRACE_FORMAT_VERSION) => {}
                _ => {
                    return Err(TraceError::IncompatibleVersion {
                        path: self.path.clone(),
                        found: if v.is_empty() { "(none)".into() } else { v },
                        writer,
                    });
                }
            }
            self.meta.format_version = version.unwrap_or(TRACE_FORMAT_VERSION);
            self.meta.crate_version = writer;
            let count = |k: &str| {
                m.metadata
                    .get(k)
                    .and_then(|s| s.parse::<f64>().ok())
                    .map_or(0, |v| v as usize)
            };
            self.meta.robots = count("robots");
            self.meta.max_neighbours = count("max_neighbours");
            // Counts that size the reader's and a replay's buffers, checked before either
            // allocates (0: not recorded).
            if self.meta.robots > 0 {
                isoswarm_core::limits::check_robots("robots", self.meta.robots)
                    .and_then(|()| {
                        isoswarm_core::limits::check_neighbours(
                            "max_neighbours",
                            self.meta.max_neighbours,
                            self.meta.robots,
                        )
                    })
                    .map_err(|e| bad(metadata_names::ISOSWARM, e))?;
            }
            self.meta.control_dt = match m.metadata.get("control_dt") {
                None => None,
                Some(v) => match v.parse::<f64>() {
                    Ok(dt) if dt.is_finite() && dt > 0.0 => Some(dt),
                    _ => {
                        return Err(bad(
                            metadata_names::ISOSWARM,
                            format!("control_dt '{v}' is not a positive number of seconds"),
                        ));
                    }
                },
            };
        }
        if let Some(m) = all.iter().find(|m| m.name == metadata_names::SCENARIO) {
            self.meta.scenario_name = m.metadata.get("name").cloned().unwrap_or_default();
            self.meta.scenario_text = m.metadata.get("toml").cloned().unwrap_or_default();
        }
        let mut shapes: Vec<(usize, ShapeRecord)> = Vec::new();
        for m in all.iter().filter(|m| m.name == metadata_names::SHAPE) {
            let name = m.metadata.get("name").cloned().unwrap_or_default();
            let index = m
                .metadata
                .get("index")
                .and_then(|s| s.parse().ok())
                .unwrap_or(shapes.len());
            let function: ImplicitFunction = m
                .metadata
                .get("function")
                .ok_or_else(|| {
                    bad(
                        metadata_names::SHAPE,
                        format!("shape '{name}' has no function"),
                    )
                })
                .and_then(|s| {
                    serde_json::from_str(s).map_err(|e| {
                        bad(
                            metadata_names::SHAPE,
                            format!("shape '{name}' function: {e}"),
                        )
                    })
                })?;
            shapes.push((
                index,
                ShapeRecord {
                    name,
                    function,
                    source: m.metadata.get("source_toml").cloned(),
                },
            ));
        }
        shapes.sort_by_key(|(i, _)| *i);
        self.meta.shapes = shapes.into_iter().map(|(_, s)| s).collect();
        Ok(())
    }

    fn decode_error(&self, topic: &str, log_time: u64, message: String) -> TraceError {
        TraceError::Decode {
            path: self.path.clone(),
            topic: topic.to_string(),
            log_time,
            message,
        }
    }

    /// Decodes one message; `Ok(None)` when it completes nothing yet (inputs awaiting their
    /// outputs).
    fn decode(&mut self, p: Pending) -> Result<Option<TraceEvent>, TraceError> {
        let Some(st) = self.channels.get(&p.channel_id) else {
            return Err(self.decode_error(
                &format!("channel {}", p.channel_id),
                p.log_time,
                "message on an undefined channel".into(),
            ));
        };
        let topic = st.info.topic.clone();
        let path = self.path.clone();
        let err = |message: String| TraceError::Decode {
            path: path.clone(),
            topic: topic.clone(),
            log_time: p.log_time,
            message,
        };
        let event = match &st.decoder {
            Decoder::Inputs(d) => {
                let mut f = d.decode(&p.data).map_err(err)?;
                let x = take_reals(&mut f, d, "x");
                let n = x.len();
                let neighbour_dx = take_reals(&mut f, d, "neighbour_dx");
                let k = neighbour_dx
                    .len()
                    .checked_div(n)
                    .unwrap_or(self.meta.max_neighbours);
                let inputs = SensorFrame {
                    max_neighbours: k,
                    active: take_bools(&mut f, d, "active"),
                    x,
                    y: take_reals(&mut f, d, "y"),
                    theta: take_reals(&mut f, d, "theta"),
                    vx: take_reals(&mut f, d, "vx"),
                    vy: take_reals(&mut f, d, "vy"),
                    omega: take_reals(&mut f, d, "omega"),
                    neighbour_count: take_ints(&mut f, d, "neighbour_count")
                        .into_iter()
                        .map(|c| c.clamp(0, u32::MAX as i64) as u32)
                        .collect(),
                    neighbour_dx,
                    neighbour_dy: take_reals(&mut f, d, "neighbour_dy"),
                };
                let lens = [
                    inputs.active.len(),
                    inputs.y.len(),
                    inputs.theta.len(),
                    inputs.vx.len(),
                    inputs.vy.len(),
                    inputs.omega.len(),
                    inputs.neighbour_count.len(),
                ];
                if lens.iter().any(|&l| l != n) || inputs.neighbour_dy.len() != k * n {
                    return Err(err(format!(
                        "array lengths disagree: {n} robots, per-robot arrays {lens:?}, \
                         neighbour arrays {} / {}",
                        inputs.neighbour_dx.len(),
                        inputs.neighbour_dy.len()
                    )));
                }
                let rec = ControllerRecord {
                    t: scalar_real(&mut f, d, "t", 0.0),
                    log_time_ns: p.log_time,
                    shape: take_ints(&mut f, d, "shape").last().copied().unwrap_or(0),
                    transform: Similarity {
                        tx: scalar_real(&mut f, d, "transform_x", 0.0),
                        ty: scalar_real(&mut f, d, "transform_y", 0.0),
                        rotation: scalar_real(&mut f, d, "transform_rotation", 0.0),
                        scale: scalar_real(&mut f, d, "transform_scale", 1.0),
                    },
                    inputs,
                    outputs: ControlOutput::new(0),
                };
                self.pending_inputs = Some((p.log_time, rec));
                return Ok(None);
            }
            Decoder::Outputs(d) => {
                let mut f = d.decode(&p.data).map_err(err)?;
                let outputs = ControlOutput {
                    ax: take_reals(&mut f, d, "ax"),
                    ay: take_reals(&mut f, d, "ay"),
                    v: take_reals(&mut f, d, "v_cmd"),
                    omega: take_reals(&mut f, d, "omega_cmd"),
                    wheel_left: take_reals(&mut f, d, "wheel_left"),
                    wheel_right: take_reals(&mut f, d, "wheel_right"),
                    f: take_reals(&mut f, d, "f"),
                    grad_norm: take_reals(&mut f, d, "grad_norm"),
                    trapped: take_bools(&mut f, d, "trapped"),
                };
                let Some((lt, mut rec)) = self.pending_inputs.take() else {
                    return Err(err("outputs without the inputs of the same step".into()));
                };
                if lt != p.log_time {
                    return Err(err(format!(
                        "outputs follow inputs logged at {lt} ns, not at the same time"
                    )));
                }
                let n = rec.inputs.len();
                let lens = [
                    outputs.ay.len(),
                    outputs.v.len(),
                    outputs.omega.len(),
                    outputs.wheel_left.len(),
                    outputs.wheel_right.len(),
                    outputs.f.len(),
                    outputs.grad_norm.len(),
                    outputs.trapped.len(),
                ];
                if outputs.ax.len() != n || lens.iter().any(|&l| l != n) {
                    return Err(err(format!(
                        "output arrays have lengths {} and {lens:?}, inputs {n} robots",
                        outputs.ax.len()
                    )));
                }
                rec.outputs = outputs;
                TraceEvent::Controller(Box::new(rec))
            }
            Decoder::Parameters(d) => {
                let f = d.decode(&p.data).map_err(err)?;
                let mut t = 0.0;
                let mut fields = Vec::with_capacity(f.len());
                for (desc, v) in d.fields.iter().zip(f) {
                    match (&*desc.name, v) {
                        ("t", Values::Real(v)) => t = v.last().copied().unwrap_or(0.0),
                        (_, v) => fields.push((desc.name.clone(), v)),
                    }
                }
                TraceEvent::Parameters(ParameterRecord { t, fields })
            }
            Decoder::Truth(d) => {
                let mut f = d.decode(&p.data).map_err(err)?;
                TraceEvent::Truth(TruthRecord {
                    t: scalar_real(&mut f, d, "t", 0.0),
                    x: take_reals(&mut f, d, "x"),
                    y: take_reals(&mut f, d, "y"),
                    theta: take_reals(&mut f, d, "theta"),
                    vx: take_reals(&mut f, d, "vx"),
                    vy: take_reals(&mut f, d, "vy"),
                    active: take_bools(&mut f, d, "active"),
                })
            }
            Decoder::Function => {
                let r: FunctionRecord =
                    serde_json::from_slice(&p.data).map_err(|e| err(e.to_string()))?;
                TraceEvent::Function(Box::new(r))
            }
            Decoder::Metrics(d) => {
                let mut f = d.decode(&p.data).map_err(err)?;
                let robots = take_ints(&mut f, d, "robots").first().copied().unwrap_or(0);
                let [
                    energy,
                    lyapunov,
                    mean_distance,
                    max_distance,
                    fraction_within,
                ] = METRICS_REALS.map(|k| scalar_real(&mut f, d, k, f64::NAN));
                TraceEvent::Metrics(StepMetrics {
                    t: scalar_real(&mut f, d, "t", 0.0),
                    robots: usize::try_from(robots).unwrap_or(0),
                    energy,
                    lyapunov,
                    mean_distance,
                    max_distance,
                    fraction_within,
                })
            }
            Decoder::MetricsJson => {
                let v: serde_json::Value =
                    serde_json::from_slice(&p.data).map_err(|e| err(e.to_string()))?;
                let num = |k: &str| v.get(k).and_then(|x| x.as_f64()).unwrap_or(f64::INFINITY);
                TraceEvent::Metrics(StepMetrics {
                    t: num("t"),
                    robots: v.get("robots").and_then(|x| x.as_u64()).unwrap_or(0) as usize,
                    energy: num("energy"),
                    lyapunov: num("lyapunov"),
                    mean_distance: num("mean_distance"),
                    max_distance: num("max_distance"),
                    fraction_within: num("fraction_within"),
                })
            }
            Decoder::Other => TraceEvent::Other {
                topic,
                log_time_ns: p.log_time,
                bytes: p.data.len(),
            },
        };
        Ok(Some(event))
    }
}

impl Iterator for TraceReader {
    type Item = Result<TraceEvent, TraceError>;

    fn next(&mut self) -> Option<Self::Item> {
        loop {
            let p = match self.queue.pop_front() {
                Some(p) => p,
                None if self.done => return None,
                None if self.eof_at.is_some() => {
                    self.done = true;
                    let tr = Truncation {
                        offset: self.eof_at.take().unwrap_or(0),
                        after: self.last_t,
                    };
                    self.truncated = Some(tr);
                    return Some(Err(TraceError::Truncated {
                        path: self.path.clone(),
                        offset: tr.offset,
                        after: tr.after,
                    }));
                }
                None => match self.src.next() {
                    Ok(Some(Rec::Message {
                        channel_id,
                        log_time,
                        data,
                    })) => Pending {
                        channel_id,
                        log_time,
                        data,
                    },
                    Ok(Some(Rec::DataEnd)) | Ok(None) => {
                        self.done = true;
                        return None;
                    }
                    Ok(Some(rec @ (Rec::Schema { .. } | Rec::Channel(_)))) => {
                        self.register(rec);
                        if let Err(e) = self.bind_new() {
                            return Some(Err(e));
                        }
                        continue;
                    }
                    Ok(Some(_)) => continue,
                    Err(SourceError::Eof) => {
                        self.eof_at = Some(self.src.offset);
                        continue;
                    }
                    Err(SourceError::Mcap(source)) => {
                        self.done = true;
                        return Some(Err(TraceError::Corrupt {
                            path: self.path.clone(),
                            offset: self.src.offset,
                            source,
                        }));
                    }
                    Err(SourceError::Io(source)) => {
                        self.done = true;
                        return Some(Err(TraceError::Io {
                            path: self.path.clone(),
                            source,
                        }));
                    }
                },
            };
            self.last_t = Some(p.log_time as f64 * 1e-9);
            match self.decode(p) {
                Ok(Some(e)) => return Some(Ok(e)),
                Ok(None) => continue,
                Err(e) => return Some(Err(e)),
            }
        }
    }
}
