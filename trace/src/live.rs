//! The live view of a run: a Foxglove WebSocket server (the Foxglove SDK's), fed the same
//! messages as the trace, and the requests that come back from its viewers.
//!
//! [`LiveServer::start`] binds the server (loopback unless asked otherwise, see
//! [`LiveOptions`]); [`crate::record::Recorder::stream_to`] then mirrors every channel of the
//! trace onto it, so each message is produced once and goes to the file and to every viewer.
//! The latest function broadcast, field grid, zero contour and parameters are kept and sent
//! to a viewer as soon as it subscribes, so one that connects mid-run sees the curve at once.
//!
//! Viewers steer through the protocol's own capabilities: parameters (the controller's
//! tunable ones, and δ of the metrics), services (switch the shape, set the formation
//! transform, add or remove a robot, list the shapes) and playback control (pause, resume,
//! speed). Each request is bounded in rate per client, parsed here into a [`Steer`] and queued
//! for the run loop, which applies it at its next controller period (as a scheduled switch)
//! and answers through [`Request::succeed`] or [`Request::fail`]. The server never reads or
//! writes a file on a viewer's behalf.
//!
//! A viewer that falls behind loses its own oldest messages (the SDK's per-client queue);
//! the simulation and the trace never wait for a viewer.

use std::collections::{BTreeMap, HashMap};
use std::net::{IpAddr, SocketAddr};
use std::sync::mpsc::{Receiver, SyncSender, TrySendError, sync_channel};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use foxglove::websocket::service::{Request as ServiceRequest, Responder, Service, ServiceSchema};
use foxglove::websocket::{
    Capability, ChannelView, Client, ClientChannel, ClientId, Parameter, ParameterHandler,
    ParameterValue, PlaybackCommand, PlaybackControlRequest, PlaybackState, PlaybackStatus,
    ServerListener, SetParametersResponder, Status,
};
use foxglove::{
    Context, PartialMetadata, RawChannel, Schema, WebSocketServer, WebSocketServerHandle,
};
use isoswarm_core::shapes::{MAX_DRAWN_POINTS, Stroke};
use serde::Deserialize;

use crate::record::{ChannelSpec, topics};

/// Foxglove's default port, and so the default address of `--live`.
pub const DEFAULT_ADDR: &str = "127.0.0.1:8765";
/// Requests a client may make per second on average (parameters and services together).
pub const REQUESTS_PER_SECOND: f64 = 20.0;
/// Requests a client may make in a burst above that rate.
pub const REQUEST_BURST: f64 = 40.0;
/// Requests waiting for the run loop at most; more are refused as busy.
const QUEUE: usize = 64;
/// Messages queued per viewer before its oldest are dropped (the SDK's backlog; its control
/// queue of the same size disconnects a viewer that lets it fill).
const BACKLOG: usize = 1024;
/// Time messages sent to viewers per wall second at most.
pub const TIME_RATE_HZ: f64 = 20.0;
/// The largest service request accepted (bytes).
pub const MAX_REQUEST_BYTES: usize = 64 * 1024;
/// The largest drawing accepted by `/draw_shape` (bytes): room for
/// [`MAX_DRAWN_POINTS`] points written to the millimetre.
pub const MAX_DRAWING_BYTES: usize = 1 << 20;
/// The topic a viewer publishes clicked points on (the Foxglove 3D panel's default).
pub const CLICK_TOPIC: &str = "/clicked_point";
/// The live-only topic showing the outlines being clicked (a `foxglove.SceneUpdate`).
pub const DRAWING_TOPIC: &str = "/drawing";
/// A click this close (m) to an outline's first point closes it.
pub const CLOSE_RADIUS: f64 = 0.4;

/// Why the live server could not start.
#[derive(Debug, thiserror::Error)]
pub enum LiveError {
    /// The address is not `HOST:PORT`.
    #[error("live address '{0}' is not HOST:PORT with a numeric host (e.g. {DEFAULT_ADDR})")]
    BadAddress(String),
    /// A non-loopback address without the explicit permission.
    #[error(
        "live address {0} is reachable from other machines: bind a loopback address (127.0.0.1), \
         or allow it explicitly (--live-public; Python: public=True)"
    )]
    NotLoopback(SocketAddr),
    /// A speed that is neither a positive number nor `max`.
    #[error("speed '{0}': a positive number of simulated seconds per wall second, or max")]
    BadSpeed(String),
    /// Binding or starting failed.
    #[error("cannot start the live server on {addr}: {message}")]
    Start {
        /// The address.
        addr: SocketAddr,
        /// The SDK's words.
        message: String,
    },
}

/// Where and how to serve.
#[derive(Debug, Clone, PartialEq)]
pub struct LiveOptions {
    /// Address to bind (port 0 picks a free port).
    pub addr: SocketAddr,
    /// Whether an address other than loopback may be bound.
    pub public: bool,
    /// The server's name, shown by viewers.
    pub name: String,
    /// The run's end (s of simulated time), for the viewer's timeline; `None` runs until
    /// stopped.
    pub end_s: Option<f64>,
}

impl LiveOptions {
    /// Options for `addr` (`HOST:PORT`; `None` is [`DEFAULT_ADDR`]), refusing a non-loopback
    /// host unless `public`.
    pub fn parse(addr: Option<&str>, public: bool, name: &str) -> Result<Self, LiveError> {
        let text = addr.unwrap_or(DEFAULT_ADDR);
        let addr: SocketAddr = text
            .parse()
            .map_err(|_| LiveError::BadAddress(text.to_string()))?;
        if !public && !addr.ip().is_loopback() {
            return Err(LiveError::NotLoopback(addr));
        }
        Ok(Self {
            addr,
            public,
            name: name.to_string(),
            end_s: None,
        })
    }

    /// Who can reach the server, in one line for the user.
    pub fn reach(&self, bound: SocketAddr) -> String {
        match bound.ip() {
            ip if ip.is_loopback() => "only programs on this machine can connect".into(),
            IpAddr::V4(v4) if v4.is_unspecified() => {
                "every machine that can reach this one on any of its networks can connect, \
                 and steer the run"
                    .into()
            }
            IpAddr::V6(v6) if v6.is_unspecified() => {
                "every machine that can reach this one on any of its networks can connect, \
                 and steer the run"
                    .into()
            }
            ip => format!(
                "every machine that can reach {ip} can connect, and steer the run (no password)"
            ),
        }
    }
}

/// The pace of `text`: simulated seconds per wall second (a positive number), or `max`
/// (`None`: as fast as the run goes).
pub fn parse_speed(text: &str) -> Result<Option<f64>, LiveError> {
    if text == "max" {
        return Ok(None);
    }
    match text.parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(Some(v)),
        _ => Err(LiveError::BadSpeed(text.to_string())),
    }
}

/// A change a viewer asked for, applied by the run loop at its next controller period.
#[derive(Debug, Clone, PartialEq)]
pub enum Steer {
    /// Set tunable parameters by name (the controller's, or `metrics.delta`).
    SetParameters(Vec<(String, f64)>),
    /// Switch to a shape: a library name, a shipped shape or a shape file the run already
    /// knows (a viewer never names a file to read: see [`Request`]).
    Switch {
        /// The shape's name.
        shape: String,
    },
    /// Set the formation transform; missing parts keep their value.
    Transform {
        /// Translation x (m).
        x: Option<f64>,
        /// Translation y (m).
        y: Option<f64>,
        /// Rotation (rad).
        rotation: Option<f64>,
        /// Uniform scale.
        scale: Option<f64>,
    },
    /// Put a robot at rest at (x, y) heading θ in a free slot.
    AddRobot {
        /// x (m).
        x: f64,
        /// y (m).
        y: f64,
        /// Heading (rad).
        theta: f64,
    },
    /// Take the robot out of slot `slot`.
    RemoveRobot {
        /// The slot.
        slot: usize,
    },
    /// Fit the outlines drawn (m, each closed by itself) as one shape, switch to it and keep
    /// it (see [`isoswarm_core::shapes::drawn_spec`] for what a drawing must be).
    Draw {
        /// The closed outlines, each a list of points.
        outlines: Vec<Vec<[f64; 2]>>,
        /// How the points join.
        stroke: Stroke,
    },
}

/// How a request is answered.
enum Reply {
    Service(Responder),
    Parameters(SetParametersResponder),
    /// Points clicked in a viewer's 3D panel: told through status lines to that viewer.
    Clicks(Client),
}

/// One viewer request, waiting for the run loop.
pub struct Request {
    /// What was asked.
    pub steer: Steer,
    reply: Reply,
    shared: Arc<Shared>,
}

impl std::fmt::Debug for Request {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Request")
            .field("steer", &self.steer)
            .finish_non_exhaustive()
    }
}

#[derive(serde::Serialize)]
struct Answer<'a> {
    ok: bool,
    message: &'a str,
}

fn answer(ok: bool, message: &str) -> Vec<u8> {
    serde_json::to_vec(&Answer { ok, message }).expect("json")
}

impl Request {
    /// Tells the viewer it was done (`message` says what).
    pub fn succeed(self, message: &str) {
        match self.reply {
            Reply::Service(r) => r.respond_ok(answer(true, message)),
            Reply::Parameters(r) => {
                let values = self.shared.parameters();
                r.respond(values);
            }
            // The run loop tells every viewer what was done, this one included.
            Reply::Clicks(_) => {}
        }
    }

    /// Tells the viewer it was refused and why; nothing changed.
    pub fn fail(self, message: &str) {
        match self.reply {
            Reply::Service(r) => r.respond_err(message.to_string()),
            Reply::Parameters(r) => {
                r.client().send_error(message.to_string());
                let values = self.shared.parameters();
                r.respond(values);
            }
            Reply::Clicks(client) => {
                // The outline that failed is dropped; the drawing keeps those before it.
                self.shared.clicks_refused(client.id());
                client.send_status(Status::error(message));
            }
        }
    }
}

/// A tunable parameter as viewers see it.
#[derive(Debug, Clone, PartialEq)]
pub struct TunableParameter {
    /// Name (the controller's variable name, or `metrics.delta`).
    pub name: String,
    /// Current value (booleans as 0 or 1).
    pub value: f64,
    /// Whether it is a boolean.
    pub boolean: bool,
}

fn to_protocol(p: &TunableParameter) -> Parameter {
    if p.boolean {
        Parameter::bool(p.name.clone(), p.value != 0.0)
    } else {
        Parameter::float64(p.name.clone(), p.value)
    }
}

/// Playback as the viewers set it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Playback {
    /// Paused by a viewer.
    pub paused: bool,
    /// Simulated seconds per wall second; `None` runs as fast as it can.
    pub speed: Option<f64>,
}

#[derive(Default)]
struct Latched {
    /// Per topic, the last message that stays true until replaced: (log time, bytes).
    by_topic: BTreeMap<&'static str, (u64, Vec<u8>)>,
}

/// The outlines one viewer is clicking: the open one, and those closed since its drawing began.
#[derive(Default)]
struct Clicks {
    open: Vec<[f64; 2]>,
    closed: Vec<Vec<[f64; 2]>>,
}

impl Clicks {
    fn points(&self) -> usize {
        self.open.len() + self.closed.iter().map(Vec::len).sum::<usize>()
    }
}

/// A token bucket per client.
struct Bucket {
    tokens: f64,
    at: Instant,
}

/// What the server's callbacks and the run loop share.
struct Shared {
    tx: SyncSender<Request>,
    shared_self: std::sync::Weak<Shared>,
    params: Mutex<Vec<TunableParameter>>,
    playback: Mutex<Playback>,
    now_ns: Mutex<u64>,
    latched: Mutex<Latched>,
    channels: Mutex<BTreeMap<&'static str, Arc<RawChannel>>>,
    buckets: Mutex<HashMap<ClientId, Bucket>>,
    shapes: Mutex<Vec<String>>,
    clicks: Mutex<HashMap<ClientId, Clicks>>,
    drawing: Mutex<Option<Arc<RawChannel>>>,
    time_sent: Mutex<Option<Instant>>,
}

impl Shared {
    fn parameters(&self) -> Vec<Parameter> {
        lock(&self.params).iter().map(to_protocol).collect()
    }

    /// Whether client `id` may make one more request now.
    fn admit(&self, id: ClientId) -> bool {
        let mut b = lock(&self.buckets);
        let now = Instant::now();
        let bucket = b.entry(id).or_insert(Bucket {
            tokens: REQUEST_BURST,
            at: now,
        });
        let dt = now.duration_since(bucket.at).as_secs_f64();
        bucket.at = now;
        bucket.tokens = (bucket.tokens + dt * REQUESTS_PER_SECOND).min(REQUEST_BURST);
        if bucket.tokens >= 1.0 {
            bucket.tokens -= 1.0;
            true
        } else {
            false
        }
    }

    /// Queues a request for the run loop, or answers it at once when the queue is full.
    fn queue(&self, steer: Steer, reply: Reply) {
        let Some(me) = self.shared_self.upgrade() else {
            return;
        };
        let req = Request {
            steer,
            reply,
            shared: me,
        };
        match self.tx.try_send(req) {
            Ok(()) => {}
            Err(TrySendError::Full(r)) => r.fail("the run is busy: too many requests waiting"),
            Err(TrySendError::Disconnected(r)) => r.fail("the run has ended"),
        }
    }
}

impl Shared {
    /// A point clicked by `client`: it extends the open outline, or closes it when near its
    /// first point, and the drawing so far is queued for fitting.
    fn click(&self, client: Client, x: f64, y: f64) {
        if !(x.is_finite() && y.is_finite()) {
            client.send_status(Status::error(format!(
                "clicked point ({x}, {y}) is not finite"
            )));
            return;
        }
        // What the click did: closed an outline (the drawing so far), or extended the open one
        // (whether it was the first point).
        let (outlines, started) = {
            let mut all = lock(&self.clicks);
            let c = all.entry(client.id()).or_default();
            if c.points() >= MAX_DRAWN_POINTS {
                client.send_status(Status::error(format!(
                    "a drawing of {MAX_DRAWN_POINTS} points is the most: call /new_drawing to \
                     start again"
                )));
                return;
            }
            let closes = c.open.len() >= 3
                && c.open
                    .first()
                    .is_some_and(|p| (p[0] - x).hypot(p[1] - y) <= CLOSE_RADIUS);
            if closes {
                let outline = std::mem::take(&mut c.open);
                c.closed.push(outline);
                (Some(c.closed.clone()), false)
            } else {
                c.open.push([x, y]);
                (None, c.open.len() == 1)
            }
        };
        self.publish_drawing();
        match outlines {
            Some(outlines) => self.queue(
                Steer::Draw {
                    outlines,
                    stroke: Stroke::Corners,
                },
                Reply::Clicks(client),
            ),
            None if started => client.send_status(Status::info(format!(
                "outline started at ({x:.2}, {y:.2}): click its corners, then near this point \
                 (within {CLOSE_RADIUS} m) to close it"
            ))),
            None => {}
        }
    }

    /// The last outline `id` closed could not be fitted: it leaves the drawing.
    fn clicks_refused(&self, id: ClientId) {
        if let Some(c) = lock(&self.clicks).get_mut(&id) {
            c.closed.pop();
        }
        self.publish_drawing();
    }

    /// Forgets what `id` has clicked: its next click starts a new drawing.
    fn new_drawing(&self, id: ClientId) {
        lock(&self.clicks).remove(&id);
        self.publish_drawing();
    }

    /// Shows every viewer's outlines in progress on [`DRAWING_TOPIC`].
    fn publish_drawing(&self) {
        let Some(ch) = lock(&self.drawing).clone() else {
            return;
        };
        let (open, closed): (Vec<_>, Vec<_>) = {
            let all = lock(&self.clicks);
            (
                all.values().map(|c| c.open.clone()).collect(),
                all.values()
                    .flat_map(|c| c.closed.iter().cloned())
                    .collect(),
            )
        };
        let ns = *lock(&self.now_ns);
        let mut buf = Vec::new();
        crate::scene::encode_drawing(ns, &open, &closed, &mut buf);
        ch.log_with_meta(&buf, PartialMetadata { log_time: Some(ns) });
    }
}

/// The (x, y) of a clicked point as the Foxglove 3D panel publishes it in JSON: a
/// `PointStamped` or `Point3InFrame` (`point`), or a `PoseStamped` (`pose.position`).
fn clicked_xy(payload: &[u8]) -> Result<(f64, f64), String> {
    let v: serde_json::Value = serde_json::from_slice(payload)
        .map_err(|e| format!("a clicked point that is not JSON: {e}"))?;
    let p = v
        .get("point")
        .or_else(|| v.get("pose").and_then(|p| p.get("position")))
        .ok_or("a clicked point needs a 'point' (PointStamped) or 'pose.position' (PoseStamped)")?;
    let num = |k: &str| {
        p.get(k)
            .and_then(serde_json::Value::as_f64)
            .ok_or_else(|| format!("a clicked point's '{k}' must be a number"))
    };
    Ok((num("x")?, num("y")?))
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// The server's callbacks: subscriptions (latched messages), playback.
struct Listener(Arc<Shared>);

impl ServerListener for Listener {
    fn on_subscribe(&self, client: Client, channel: ChannelView) {
        let topic = channel.topic().to_string();
        let latched = lock(&self.0.latched)
            .by_topic
            .iter()
            .find(|(t, _)| **t == topic)
            .map(|(_, v)| v.clone());
        let ch = lock(&self.0.channels)
            .iter()
            .find(|(t, _)| **t == topic)
            .map(|(_, c)| c.clone());
        if let (Some((ns, data)), Some(ch)) = (latched, ch) {
            ch.log_with_meta_to_sink(
                &data,
                PartialMetadata { log_time: Some(ns) },
                client.sink_id(),
            );
        }
    }

    fn on_client_advertise(&self, client: Client, channel: &ClientChannel) {
        if channel.topic != CLICK_TOPIC {
            client.send_status(Status::warning(format!(
                "messages on {} are not read: publish clicked points on {CLICK_TOPIC} (the 3D \
                 panel's publish tool, type point)",
                channel.topic
            )));
        } else if channel.encoding != "json" {
            client.send_status(Status::error(format!(
                "points on {CLICK_TOPIC} must be JSON, not {}",
                channel.encoding
            )));
        }
    }

    fn on_message_data(&self, client: Client, channel: &ClientChannel, payload: &[u8]) {
        if channel.topic != CLICK_TOPIC || channel.encoding != "json" {
            return;
        }
        if !self.0.admit(client.id()) {
            client.send_status(Status::error("too many requests: at most 20 a second"));
            return;
        }
        if payload.len() > MAX_REQUEST_BYTES {
            client.send_status(Status::error(format!(
                "a clicked point of {} bytes: at most {MAX_REQUEST_BYTES}",
                payload.len()
            )));
            return;
        }
        match clicked_xy(payload) {
            Ok((x, y)) => self.0.click(client, x, y),
            Err(e) => client.send_status(Status::error(e)),
        }
    }

    fn on_playback_control_request(
        &self,
        request: PlaybackControlRequest,
    ) -> Option<PlaybackState> {
        let mut p = lock(&self.0.playback);
        p.paused = request.playback_command == PlaybackCommand::Pause;
        let speed = f64::from(request.playback_speed);
        if speed.is_finite() && speed > 0.0 {
            p.speed = Some(speed.clamp(0.01, 1000.0));
        }
        let now = *lock(&self.0.now_ns);
        Some(PlaybackState {
            status: if p.paused {
                PlaybackStatus::Paused
            } else {
                PlaybackStatus::Playing
            },
            current_time: now,
            playback_speed: p.speed.unwrap_or(1000.0) as f32,
            // A live run cannot go back: a seek is answered with the time it is at.
            did_seek: false,
            request_id: Some(request.request_id),
        })
    }
}

struct Params(Arc<Shared>);

impl ParameterHandler for Params {
    fn get(
        &self,
        _client: foxglove::websocket::AnyClient,
        names: Vec<String>,
        _request_id: Option<String>,
        responder: foxglove::websocket::GetParametersResponder,
    ) {
        let all = self.0.parameters();
        responder.respond(if names.is_empty() {
            all
        } else {
            all.into_iter()
                .filter(|p| names.contains(&p.name))
                .collect()
        });
    }

    fn set(
        &self,
        client: foxglove::websocket::AnyClient,
        parameters: Vec<Parameter>,
        _request_id: Option<String>,
        responder: SetParametersResponder,
    ) {
        if !self.0.admit(client.id()) {
            client.send_error("too many requests: at most 20 a second".to_string());
            responder.respond(self.0.parameters());
            return;
        }
        let mut values = Vec::with_capacity(parameters.len());
        for p in parameters {
            let v = match &p.value {
                Some(ParameterValue::Float64(v)) => *v,
                Some(ParameterValue::Integer(v)) => *v as f64,
                Some(ParameterValue::Bool(b)) => f64::from(u8::from(*b)),
                other => {
                    client.send_error(format!(
                        "parameter '{}': a number or a boolean is needed, got {other:?}",
                        p.name
                    ));
                    responder.respond(self.0.parameters());
                    return;
                }
            };
            values.push((p.name, v));
        }
        self.0
            .queue(Steer::SetParameters(values), Reply::Parameters(responder));
    }
}

/// The live channels of one recording: the trace's channels, mirrored onto the server.
pub struct LiveChannels {
    by_topic: Vec<(&'static str, Arc<RawChannel>)>,
    shared: Arc<Shared>,
}

impl std::fmt::Debug for LiveChannels {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LiveChannels").finish_non_exhaustive()
    }
}

impl LiveChannels {
    /// Sends one message of `topic` logged at `ns` to every subscribed viewer; `latch` keeps
    /// it for viewers that subscribe later.
    pub(crate) fn log(&self, topic: &'static str, data: &[u8], ns: u64, latch: bool) {
        if latch {
            lock(&self.shared.latched)
                .by_topic
                .insert(topic, (ns, data.to_vec()));
        }
        if let Some((_, ch)) = self.by_topic.iter().find(|(t, _)| *t == topic) {
            ch.log_with_meta(data, PartialMetadata { log_time: Some(ns) });
        }
    }
}

/// The running server and its request queue.
pub struct LiveServer {
    ctx: Arc<Context>,
    page: Option<crate::page::PageServer>,
    handle: Option<WebSocketServerHandle>,
    /// Behind a lock so that the server can be shared by reference across threads (the run
    /// loop on a pool thread, Python with the GIL released).
    requests: Mutex<Receiver<Request>>,
    shared: Arc<Shared>,
    addr: SocketAddr,
}

impl std::fmt::Debug for LiveServer {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LiveServer")
            .field("addr", &self.addr)
            .finish_non_exhaustive()
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SwitchRequest {
    shape: String,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TransformRequest {
    x: Option<f64>,
    y: Option<f64>,
    rotation: Option<f64>,
    scale: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AddRequest {
    x: f64,
    y: f64,
    #[serde(default)]
    theta: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RemoveRequest {
    slot: usize,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct DrawRequest {
    outlines: Vec<Vec<[f64; 2]>>,
    #[serde(default)]
    freehand: bool,
}

fn json_schema(name: &str, schema: serde_json::Value) -> Schema {
    Schema::new(
        name,
        "jsonschema",
        serde_json::to_vec(&schema).expect("json"),
    )
}

/// A JSON service whose request parses into a [`Steer`] (or is answered at once).
fn service(
    shared: &Arc<Shared>,
    name: &str,
    request: serde_json::Value,
    parse: fn(&[u8]) -> Result<Steer, String>,
) -> Service {
    service_capped(shared, name, request, parse, MAX_REQUEST_BYTES)
}

/// [`service`] taking requests of up to `max_bytes`.
fn service_capped(
    shared: &Arc<Shared>,
    name: &str,
    request: serde_json::Value,
    parse: fn(&[u8]) -> Result<Steer, String>,
    max_bytes: usize,
) -> Service {
    let schema = ServiceSchema::new(name)
        .with_request(
            "json",
            json_schema(&format!("isoswarm{name}Request"), request),
        )
        .with_response(
            "json",
            json_schema(
                &format!("isoswarm{name}Response"),
                serde_json::json!({
                    "type": "object",
                    "properties": {"ok": {"type": "boolean"}, "message": {"type": "string"}}
                }),
            ),
        );
    let shared = shared.clone();
    Service::builder(name, schema).handler(ServiceHandler {
        shared,
        parse,
        max_bytes,
    })
}

struct ServiceHandler {
    shared: Arc<Shared>,
    parse: fn(&[u8]) -> Result<Steer, String>,
    max_bytes: usize,
}

impl foxglove::websocket::service::Handler for ServiceHandler {
    fn call(&self, request: ServiceRequest, responder: Responder) {
        if !self.shared.admit(request.client_id()) {
            responder.respond_err("too many requests: at most 20 a second".to_string());
            return;
        }
        let payload = request.payload();
        if payload.len() > self.max_bytes {
            responder.respond_err(format!(
                "request of {} bytes: at most {}",
                payload.len(),
                self.max_bytes
            ));
            return;
        }
        match (self.parse)(payload) {
            Ok(steer) => self.shared.queue(steer, Reply::Service(responder)),
            Err(e) => responder.respond_err(e),
        }
    }
}

fn parse_json<T: for<'de> Deserialize<'de>>(data: &[u8]) -> Result<T, String> {
    serde_json::from_slice(data).map_err(|e| format!("malformed request: {e}"))
}

fn finite(name: &str, v: Option<f64>) -> Result<Option<f64>, String> {
    match v {
        Some(x) if !x.is_finite() => Err(format!("{name} = {x} must be finite")),
        v => Ok(v),
    }
}

impl LiveServer {
    /// Starts the server, named and bound as `options` say. `parameters` are the tunable
    /// parameters listed to viewers (refresh them with [`Self::set_parameters`]); `shapes` the
    /// names a viewer may switch to.
    pub fn start(
        options: &LiveOptions,
        parameters: Vec<TunableParameter>,
        shapes: Vec<String>,
    ) -> Result<Self, LiveError> {
        if !options.public && !options.addr.ip().is_loopback() {
            return Err(LiveError::NotLoopback(options.addr));
        }
        let (tx, requests) = sync_channel(QUEUE);
        let shared = Arc::new_cyclic(|me| Shared {
            tx,
            shared_self: me.clone(),
            params: Mutex::new(parameters),
            playback: Mutex::new(Playback {
                paused: false,
                speed: Some(1.0),
            }),
            now_ns: Mutex::new(0),
            latched: Mutex::new(Latched::default()),
            channels: Mutex::new(BTreeMap::new()),
            buckets: Mutex::new(HashMap::new()),
            shapes: Mutex::new(shapes),
            clicks: Mutex::new(HashMap::new()),
            drawing: Mutex::new(None),
            time_sent: Mutex::new(None),
        });
        let ctx = Context::new();
        let list = {
            let shared = shared.clone();
            let schema = ServiceSchema::new("/list_shapes").with_response(
                "json",
                json_schema(
                    "isoswarm/list_shapesResponse",
                    serde_json::json!({"type": "object",
                        "properties": {"shapes": {"type": "array", "items": {"type": "string"}}}}),
                ),
            );
            Service::builder("/list_shapes", schema).handler_fn(move |_req| {
                serde_json::to_vec(&serde_json::json!({"shapes": *lock(&shared.shapes)}))
                    .map_err(|e| e.to_string())
            })
        };
        let new_drawing = {
            let shared = shared.clone();
            let schema = ServiceSchema::new("/new_drawing").with_response(
                "json",
                json_schema(
                    "isoswarm/new_drawingResponse",
                    serde_json::json!({"type": "object",
                        "properties": {"ok": {"type": "boolean"}, "message": {"type": "string"}}}),
                ),
            );
            Service::builder("/new_drawing", schema).handler_fn(move |req| {
                shared.new_drawing(req.client_id());
                Ok::<_, String>(answer(
                    true,
                    &format!("the next point clicked on {CLICK_TOPIC} starts a new drawing"),
                ))
            })
        };
        let services = vec![
            service(
                &shared,
                "/switch_shape",
                serde_json::json!({"type": "object", "required": ["shape"],
                    "properties": {"shape": {"type": "string", "description": "a shape name (see /list_shapes)"}}}),
                |d| {
                    let r: SwitchRequest = parse_json(d)?;
                    Ok(Steer::Switch { shape: r.shape })
                },
            ),
            service(
                &shared,
                "/set_transform",
                serde_json::json!({"type": "object", "properties": {
                    "x": {"type": "number"}, "y": {"type": "number"},
                    "rotation": {"type": "number", "description": "rad"},
                    "scale": {"type": "number", "exclusiveMinimum": 0}}}),
                |d| {
                    let r: TransformRequest = parse_json(d)?;
                    Ok(Steer::Transform {
                        x: finite("x", r.x)?,
                        y: finite("y", r.y)?,
                        rotation: finite("rotation", r.rotation)?,
                        scale: finite("scale", r.scale)?,
                    })
                },
            ),
            service(
                &shared,
                "/add_robot",
                serde_json::json!({"type": "object", "required": ["x", "y"], "properties": {
                    "x": {"type": "number"}, "y": {"type": "number"}, "theta": {"type": "number"}}}),
                |d| {
                    let r: AddRequest = parse_json(d)?;
                    for (n, v) in [("x", r.x), ("y", r.y), ("theta", r.theta)] {
                        finite(n, Some(v))?;
                    }
                    Ok(Steer::AddRobot {
                        x: r.x,
                        y: r.y,
                        theta: r.theta,
                    })
                },
            ),
            service(
                &shared,
                "/remove_robot",
                serde_json::json!({"type": "object", "required": ["slot"], "properties": {
                    "slot": {"type": "integer", "minimum": 0}}}),
                |d| {
                    let r: RemoveRequest = parse_json(d)?;
                    Ok(Steer::RemoveRobot { slot: r.slot })
                },
            ),
            service_capped(
                &shared,
                "/draw_shape",
                serde_json::json!({"type": "object", "required": ["outlines"], "properties": {
                    "outlines": {"type": "array", "description": "closed outlines (m), each a list of [x, y]; several make one shape",
                        "items": {"type": "array", "items": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}}},
                    "freehand": {"type": "boolean", "description": "a hand-drawn stroke: simplified and smoothed (default false: corners)"}}}),
                |d| {
                    let r: DrawRequest = parse_json(d)?;
                    Ok(Steer::Draw {
                        outlines: r.outlines,
                        stroke: if r.freehand {
                            Stroke::Freehand
                        } else {
                            Stroke::Corners
                        },
                    })
                },
                MAX_DRAWING_BYTES,
            ),
            new_drawing,
            list,
        ];
        let end_ns = options
            .end_s
            .filter(|e| e.is_finite())
            .map_or(u64::from(u32::MAX) * 1_000_000_000, |e| (e * 1e9) as u64);
        let server = WebSocketServer::new()
            .name(options.name.clone())
            .bind(options.addr.ip().to_string(), options.addr.port())
            .context(&ctx)
            .capabilities([
                Capability::Time,
                Capability::PlaybackControl,
                Capability::ClientPublish,
            ])
            .playback_time_range(0, end_ns)
            .listener(Arc::new(Listener(shared.clone())))
            .parameter_handler(Arc::new(Params(shared.clone())))
            .message_backlog_size(BACKLOG)
            .supported_encodings(["json"])
            .services(services);
        let handle = server.start_blocking().map_err(|e| LiveError::Start {
            addr: options.addr,
            message: e.to_string(),
        })?;
        let addr = SocketAddr::new(options.addr.ip(), handle.port());
        let scene = crate::scene::scene_update_schema();
        *lock(&shared.drawing) = ctx
            .channel_builder(DRAWING_TOPIC)
            .message_encoding("protobuf")
            .schema(Schema::new(scene.name, scene.encoding, scene.data))
            .build_raw()
            .ok();
        // The page on the next port (any free one when that is taken, or when the WebSocket
        // port was picked by the system).
        let next = if addr.port() == 0 || addr.port() == u16::MAX {
            0
        } else {
            addr.port() + 1
        };
        let page = crate::page::PageServer::start(SocketAddr::new(addr.ip(), next), addr.port())
            .or_else(|_| crate::page::PageServer::start(SocketAddr::new(addr.ip(), 0), addr.port()))
            .ok();
        Ok(Self {
            ctx,
            page,
            handle: Some(handle),
            requests: Mutex::new(requests),
            shared,
            addr,
        })
    }

    /// The address bound (with the port picked when 0 was asked for).
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// The page a browser opens to watch and draw (`http://HOST:PORT/`), when it could be
    /// served.
    pub fn page_url(&self) -> Option<String> {
        self.page.as_ref().map(|p| p.url())
    }

    /// Viewers connected now.
    pub fn clients(&self) -> usize {
        self.handle.as_ref().map_or(0, |h| h.client_count())
    }

    /// Channels mirroring `specs` on this server (for [`crate::record::Recorder::stream_to`]).
    pub(crate) fn channels(&self, specs: &[ChannelSpec]) -> LiveChannels {
        let mut by_topic = Vec::with_capacity(specs.len());
        let mut named = lock(&self.shared.channels);
        for c in specs {
            let ch = self
                .ctx
                .channel_builder(c.topic)
                .message_encoding(c.message_encoding)
                .schema(Schema::new(
                    c.schema.name.clone(),
                    c.schema.encoding.clone(),
                    c.schema.data.clone(),
                ))
                .metadata(c.metadata.clone())
                .build_raw();
            // A topic already advertised (a second recording on the same server) keeps its
            // channel.
            let ch = match ch {
                Ok(ch) => ch,
                Err(_) => match self.ctx.get_channel_by_topic(c.topic) {
                    Some(ch) => ch,
                    None => continue,
                },
            };
            named.insert(c.topic, ch.clone());
            by_topic.push((c.topic, ch));
        }
        LiveChannels {
            by_topic,
            shared: self.shared.clone(),
        }
    }

    /// The next request waiting, if any.
    pub fn next_request(&self) -> Option<Request> {
        lock(&self.requests).try_recv().ok()
    }

    /// The parameters listed to viewers from now on; viewers that watch them are told.
    pub fn set_parameters(&self, parameters: Vec<TunableParameter>) {
        let values: Vec<Parameter> = parameters.iter().map(to_protocol).collect();
        *lock(&self.shared.params) = parameters;
        if let Some(h) = &self.handle {
            h.publish_parameter_values(values);
        }
    }

    /// The shape names a viewer may switch to.
    pub fn set_shapes(&self, shapes: Vec<String>) {
        *lock(&self.shared.shapes) = shapes;
    }

    /// Playback as the viewers last set it.
    pub fn playback(&self) -> Playback {
        *lock(&self.shared.playback)
    }

    /// Sets the playback speed (simulated s per wall s; `None` as fast as it can).
    pub fn set_speed(&self, speed: Option<f64>) {
        lock(&self.shared.playback).speed = speed;
    }

    /// Tells the viewers the run's simulated time (ns), at most [`TIME_RATE_HZ`] times a wall
    /// second: time goes on the protocol's control queue, which a viewer may not let fill.
    pub fn broadcast_time(&self, ns: u64) {
        *lock(&self.shared.now_ns) = ns;
        let now = Instant::now();
        {
            let mut last = lock(&self.shared.time_sent);
            if last.is_some_and(|t| now.duration_since(t).as_secs_f64() < 1.0 / TIME_RATE_HZ) {
                return;
            }
            *last = Some(now);
        }
        if let Some(h) = &self.handle {
            h.broadcast_time(ns);
        }
    }

    /// Shows `message` to every viewer as a status line.
    pub fn status(&self, level: StatusLevel, message: &str) {
        if let Some(h) = &self.handle {
            let s = match level {
                StatusLevel::Info => Status::info(message),
                StatusLevel::Warning => Status::warning(message),
                StatusLevel::Error => Status::error(message),
            };
            h.publish_status(s);
        }
    }

    /// Stops the server, closing every connection, and waits for it (at most `timeout`).
    pub fn stop(mut self, timeout: Duration) {
        self.shut(timeout);
    }

    fn shut(&mut self, timeout: Duration) {
        if let Some(h) = self.handle.take() {
            let done = h.stop();
            let (tx, rx) = sync_channel::<()>(1);
            std::thread::spawn(move || {
                done.wait_blocking();
                let _ = tx.send(());
            });
            let _ = rx.recv_timeout(timeout);
        }
        // Requests still queued are answered, so no viewer waits on a run that is gone.
        while let Ok(r) = lock(&self.requests).try_recv() {
            r.fail("the run has ended");
        }
    }
}

impl Drop for LiveServer {
    fn drop(&mut self) {
        self.shut(Duration::from_secs(2));
    }
}

/// How loud a status line is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StatusLevel {
    /// Information.
    Info,
    /// Something to look at.
    Warning,
    /// A failure.
    Error,
}

/// Topics whose last message stays true until replaced: a viewer that subscribes late gets it.
pub(crate) fn latched_topic(topic: &str) -> bool {
    [topics::FUNCTION, topics::GRID, topics::PARAMETERS].contains(&topic)
}
