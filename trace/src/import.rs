//! Import of poses recorded by other tools: run the controller open-loop on them and write an
//! isoswarm trace.
//!
//! [`import_poses`] streams an MCAP file (one chunk in memory at a time) and takes the
//! messages of one channel with a well-known Foxglove schema:
//!
//! | schema | message encodings | robots |
//! | --- | --- | --- |
//! | `foxglove.PosesInFrame` | `json`, `protobuf` | one per entry of `poses`, in order |
//! | `foxglove.FrameTransforms` | `json`, `protobuf` | one per `child_frame_id`, in order of first appearance in the first message; later messages update the robots they name |
//!
//! Every message is one controller step at its log time (relative to the first message): the
//! pose is the robot's estimate (`x`, `y`, heading = yaw of the orientation quaternion), the
//! velocity and yaw rate are finite differences over the previous message (zero at the first),
//! and the neighbours are the robots within the scenario's sensing range, nearest first, in the
//! robot's frame (as the plants sense them). The controller — parameters, shape library,
//! schedule and control period from `scenario` — is stepped with its control period at each
//! message, and its inputs and outputs are recorded with [`crate::record::Recorder`], as well
//! as the imported poses as `/truth/poses` and the function broadcasts. The output is an
//! ordinary trace: `isoswarm replay` replays it.
//!
//! Protobuf messages are decoded with the field numbers of Foxglove's published `.proto`
//! files (`foxglove/PosesInFrame.proto`, `foxglove/FrameTransforms.proto`, `Pose`, `Vector3`,
//! `Quaternion`, `google.protobuf.Timestamp`).

use std::collections::HashMap;
use std::fs::File;
use std::path::Path;

use prost::Message as _;

use crate::source::{Rec, Source, SourceError};
use serde::Deserialize;

use crate::record::{RecordError, RecordOptions, Recorder, RecordingMeta, RecordingSummary};
use isoswarm_core::component::Component;
use isoswarm_core::controller::SwarmController;
use isoswarm_core::grid::{UniformGrid, k_nearest};
use isoswarm_core::params::ControllerParams;
use isoswarm_core::scenario::Scenario;
use isoswarm_core::sim::{Truth, resolve_schedule, settings_of};

/// The schemas an import reads.
pub const POSES_IN_FRAME: &str = "foxglove.PosesInFrame";
/// See [`POSES_IN_FRAME`].
pub const FRAME_TRANSFORMS: &str = "foxglove.FrameTransforms";

/// Why an import failed.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    /// The input could not be read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The input's MCAP structure is damaged or cut.
    #[error("{path}: {what} near byte {offset}")]
    Mcap {
        /// The file.
        path: String,
        /// Bytes read so far.
        offset: u64,
        /// What is wrong.
        what: String,
    },
    /// No channel to import.
    #[error("{path}: {message}")]
    NoChannel {
        /// The file.
        path: String,
        /// What was looked for and what was found.
        message: String,
    },
    /// One message could not be used.
    #[error("{path}: message on {topic} at log time {log_time} ns: {message}")]
    Message {
        /// The file.
        path: String,
        /// Its channel.
        topic: String,
        /// Its log time (ns).
        log_time: u64,
        /// What is wrong.
        message: String,
    },
    /// The scenario or controller refused.
    #[error("{0}")]
    Controller(String),
    /// Writing the output trace failed.
    #[error(transparent)]
    Record(#[from] RecordError),
}

/// What an import did.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportSummary {
    /// The channel imported.
    pub topic: String,
    /// Its schema.
    pub schema: String,
    /// Its message encoding.
    pub encoding: String,
    /// Robots (poses per message).
    pub robots: usize,
    /// Controller steps (messages imported).
    pub steps: u64,
    /// The output trace.
    pub recording: RecordingSummary,
}

// ---------------------------------------------------------------------------------------------
// Foxglove messages (JSON field names and protobuf field numbers of the published schemas)

#[derive(Clone, PartialEq, Deserialize, prost::Message)]
struct Vector3 {
    #[prost(double, tag = "1")]
    #[serde(default)]
    x: f64,
    #[prost(double, tag = "2")]
    #[serde(default)]
    y: f64,
    #[prost(double, tag = "3")]
    #[serde(default)]
    z: f64,
}

#[derive(Clone, PartialEq, Deserialize, prost::Message)]
struct Quaternion {
    #[prost(double, tag = "1")]
    #[serde(default)]
    x: f64,
    #[prost(double, tag = "2")]
    #[serde(default)]
    y: f64,
    #[prost(double, tag = "3")]
    #[serde(default)]
    z: f64,
    #[prost(double, tag = "4")]
    #[serde(default = "one")]
    w: f64,
}

fn one() -> f64 {
    1.0
}

#[derive(Clone, PartialEq, Deserialize, prost::Message)]
struct Pose {
    #[prost(message, optional, tag = "1")]
    position: Option<Vector3>,
    #[prost(message, optional, tag = "2")]
    orientation: Option<Quaternion>,
}

#[derive(Clone, PartialEq, Deserialize, prost::Message)]
struct PosesInFrame {
    #[prost(string, tag = "2")]
    #[serde(default)]
    frame_id: String,
    #[prost(message, repeated, tag = "3")]
    #[serde(default)]
    poses: Vec<Pose>,
}

#[derive(Clone, PartialEq, Deserialize, prost::Message)]
struct FrameTransform {
    #[prost(string, tag = "2")]
    #[serde(default)]
    parent_frame_id: String,
    #[prost(string, tag = "3")]
    #[serde(default)]
    child_frame_id: String,
    #[prost(message, optional, tag = "4")]
    translation: Option<Vector3>,
    #[prost(message, optional, tag = "5")]
    rotation: Option<Quaternion>,
}

#[derive(Clone, PartialEq, Deserialize, prost::Message)]
struct FrameTransforms {
    #[prost(message, repeated, tag = "1")]
    #[serde(default)]
    transforms: Vec<FrameTransform>,
}

/// Yaw (rad) of a unit quaternion (rotation about z of the ZYX Euler angles).
fn yaw(q: &Quaternion) -> f64 {
    (2.0 * (q.w * q.z + q.x * q.y)).atan2(1.0 - 2.0 * (q.y * q.y + q.z * q.z))
}

/// One pose: (x, y, yaw).
fn pose_of(p: Option<&Vector3>, q: Option<&Quaternion>) -> (f64, f64, f64) {
    let (x, y) = p.map_or((0.0, 0.0), |v| (v.x, v.y));
    (x, y, q.map_or(0.0, yaw))
}

#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Poses,
    Transforms,
}

/// Picks the channel: `topic` if given, else the only channel with a known schema.
struct Chosen {
    id: u16,
    topic: String,
    schema: String,
    encoding: String,
    kind: Kind,
}

// ---------------------------------------------------------------------------------------------
// The import

/// The robots' poses of one message, decoded into `x`, `y`, `theta` (one slot per robot).
struct Poses {
    kind: Kind,
    json: bool,
    names: HashMap<String, usize>,
    x: Vec<f64>,
    y: Vec<f64>,
    theta: Vec<f64>,
}

impl Poses {
    /// Decodes one message; the first one fixes the robots.
    fn update(&mut self, data: &[u8]) -> Result<(), String> {
        let first = self.x.is_empty();
        match self.kind {
            Kind::Poses => {
                let m: PosesInFrame = if self.json {
                    serde_json::from_slice(data).map_err(|e| format!("not a PosesInFrame: {e}"))?
                } else {
                    PosesInFrame::decode(data).map_err(|e| format!("not a PosesInFrame: {e}"))?
                };
                if m.poses.is_empty() {
                    return Err("no poses".into());
                }
                if !first && m.poses.len() != self.x.len() {
                    return Err(format!(
                        "{} poses; the first message had {}",
                        m.poses.len(),
                        self.x.len()
                    ));
                }
                if first {
                    self.resize(m.poses.len());
                }
                for (i, p) in m.poses.iter().enumerate() {
                    let (x, y, t) = pose_of(p.position.as_ref(), p.orientation.as_ref());
                    (self.x[i], self.y[i], self.theta[i]) = (x, y, t);
                }
            }
            Kind::Transforms => {
                let m: FrameTransforms = if self.json {
                    serde_json::from_slice(data)
                        .map_err(|e| format!("not a FrameTransforms: {e}"))?
                } else {
                    FrameTransforms::decode(data)
                        .map_err(|e| format!("not a FrameTransforms: {e}"))?
                };
                if first {
                    for tf in &m.transforms {
                        let n = self.names.len();
                        self.names.entry(tf.child_frame_id.clone()).or_insert(n);
                    }
                    if self.names.is_empty() {
                        return Err("no transforms".into());
                    }
                    self.resize(self.names.len());
                }
                for tf in &m.transforms {
                    let Some(&i) = self.names.get(&tf.child_frame_id) else {
                        return Err(format!(
                            "child frame '{}' was not in the first message",
                            tf.child_frame_id
                        ));
                    };
                    let (x, y, t) = pose_of(tf.translation.as_ref(), tf.rotation.as_ref());
                    (self.x[i], self.y[i], self.theta[i]) = (x, y, t);
                }
            }
        }
        if let Some(i) = (0..self.x.len()).find(|&i| {
            !(self.x[i].is_finite() && self.y[i].is_finite() && self.theta[i].is_finite())
        }) {
            return Err(format!("robot {i} has a non-finite pose"));
        }
        Ok(())
    }

    fn resize(&mut self, n: usize) {
        self.x = vec![0.0; n];
        self.y = vec![0.0; n];
        self.theta = vec![0.0; n];
    }
}

/// Imports the poses of `input` (channel `topic`, or the only one with a known schema) into a
/// new trace at `output`, controlled as `scenario` says (see the [module docs](self)).
pub fn import_poses(
    input: impl AsRef<Path>,
    topic: Option<&str>,
    scenario: &Scenario,
    glyph: crate::record::RobotGlyph,
    output: impl AsRef<Path>,
) -> Result<ImportSummary, ImportError> {
    let input = input.as_ref();
    let output = output.as_ref();
    let shown = input.display().to_string();
    let io = |source| ImportError::Io {
        path: shown.clone(),
        source,
    };
    if crate::output::same_file(input, output) {
        return Err(ImportError::Io {
            path: output.display().to_string(),
            source: std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                "the output would overwrite the input: choose another --out",
            ),
        });
    }
    crate::output::check_output(output).map_err(|source| ImportError::Io {
        path: output.display().to_string(),
        source,
    })?;
    // A FIFO would block the open and a device never end: refused before opening.
    let m = std::fs::metadata(input).map_err(io)?;
    if !m.is_file() {
        return Err(io(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!(
                "not a regular file ({}): give an MCAP file",
                isoswarm_core::limits::file_kind(&m)
            ),
        )));
    }
    let file = File::open(input).map_err(io)?;
    // Written under a temporary name and renamed once complete: an input that turns bad half
    // way leaves an existing output as it was.
    let partial = crate::output::Partial::new(output);
    let mut source = Source::new(file);
    let mut schemas: HashMap<u16, (String, String)> = HashMap::new();
    let mut channels: Vec<(u16, String, String, String)> = Vec::new();
    let mut chosen: Option<Chosen> = None;

    let (library, phases, _) =
        resolve_schedule(scenario).map_err(|e| ImportError::Controller(e.to_string()))?;
    let settings = settings_of(scenario);
    let dt = settings.control_dt;
    let range = settings.range;
    let params = ControllerParams {
        seed: scenario.seed,
        ..scenario.controller
    };
    let mut poses = Poses {
        kind: Kind::Poses,
        json: true,
        names: HashMap::new(),
        x: Vec::new(),
        y: Vec::new(),
        theta: Vec::new(),
    };
    let mut state: Option<Run> = None;
    let mut steps = 0u64;

    loop {
        let rec = match source.next() {
            Ok(Some(rec)) => rec,
            Ok(None) => break,
            Err(SourceError::Eof) => {
                return Err(ImportError::Mcap {
                    path: shown.clone(),
                    offset: source.offset,
                    what: "truncated: the file ends inside a record".into(),
                });
            }
            Err(SourceError::Mcap(e)) => {
                return Err(ImportError::Mcap {
                    path: shown.clone(),
                    offset: source.offset,
                    what: format!("corrupt MCAP ({e})"),
                });
            }
            Err(SourceError::Io(e)) => return Err(io(e)),
        };
        match rec {
            Rec::Schema {
                id, name, encoding, ..
            } => {
                schemas.insert(id, (name, encoding));
            }
            Rec::Channel(c) => {
                let (schema, _) = schemas.get(&c.schema_id).cloned().unwrap_or_default();
                channels.push((c.id, c.topic, schema, c.message_encoding));
            }
            Rec::Message {
                channel_id,
                log_time,
                data,
            } => {
                if chosen.is_none() {
                    chosen = Some(choose(&shown, topic, &channels)?);
                    let c = chosen.as_ref().expect("just chosen");
                    poses.kind = c.kind;
                    poses.json = c.encoding == "json";
                }
                let c = chosen.as_ref().expect("chosen above");
                if channel_id != c.id {
                    continue;
                }
                let bad = |message: String| ImportError::Message {
                    path: shown.clone(),
                    topic: c.topic.clone(),
                    log_time,
                    message,
                };
                poses.update(&data).map_err(&bad)?;
                let run = match state.as_mut() {
                    Some(r) => r,
                    None => {
                        let n = poses.x.len();
                        let ctrl = SwarmController::new(
                            n,
                            scenario.sensing.max_neighbours,
                            params,
                            library.clone(),
                        )
                        .map_err(|e| ImportError::Controller(e.to_string()))?;
                        let meta = RecordingMeta::from_scenario(scenario, &ctrl, glyph);
                        let mut rec = Recorder::create(
                            partial.path(),
                            &meta,
                            RecordOptions::from_scenario(scenario),
                            &ctrl,
                        )?;
                        rec.log_parameters(0.0, &ctrl)?;
                        state.insert(Run {
                            t0: log_time,
                            last: None,
                            rec,
                            grid: UniformGrid::new(range),
                            vx: vec![0.0; n],
                            vy: vec![0.0; n],
                            d2: vec![0.0; scenario.sensing.max_neighbours],
                            phase: None,
                            ctrl,
                        })
                    }
                };
                let t = (log_time.saturating_sub(run.t0)) as f64 * 1e-9;
                if let Some((lt, _)) = run.last
                    && log_time <= lt
                {
                    return Err(bad(format!(
                        "log time not after the previous message's ({lt} ns)"
                    )));
                }
                // The schedule: the phase whose start is due (as the run loop does it).
                let next = run.phase.map_or(0, |p| p + 1);
                let mut switched = false;
                if let Some(ph) = phases.get(next)
                    && ph.start <= t + 0.5 * dt
                {
                    run.ctrl
                        .select(ph.index, ph.transform)
                        .map_err(|e| ImportError::Controller(e.to_string()))?;
                    run.phase = Some(next);
                    switched = true;
                }
                run.sense(&poses, t, range);
                run.ctrl
                    .do_step(t, dt)
                    .map_err(|e| bad(format!("the controller refused it: {e}")))?;
                if switched {
                    run.rec.log_function(t, &run.ctrl)?;
                }
                run.rec.log_controller(t, &run.ctrl)?;
                let active = vec![true; poses.x.len()];
                let truth = Truth {
                    x: &poses.x,
                    y: &poses.y,
                    theta: &poses.theta,
                    vx: &run.vx,
                    vy: &run.vy,
                    active: &active,
                };
                run.rec.log_truth(t, &truth)?;
                run.rec.log_scene(t, &truth)?;
                run.last = Some((log_time, t));
                steps += 1;
            }
            _ => {}
        }
    }
    let Some(c) = chosen else {
        return Err(choose(&shown, topic, &channels).err().unwrap_or_else(|| {
            ImportError::NoChannel {
                path: shown.clone(),
                message: "no message in the file".into(),
            }
        }));
    };
    let Some(run) = state else {
        return Err(ImportError::NoChannel {
            path: shown,
            message: format!("no message on {}", c.topic),
        });
    };
    let mut recording = run.rec.finish()?;
    recording.path = partial.commit().map_err(|source| ImportError::Io {
        path: output.display().to_string(),
        source,
    })?;
    Ok(ImportSummary {
        topic: c.topic,
        schema: c.schema,
        encoding: c.encoding,
        robots: poses.x.len(),
        steps,
        recording,
    })
}

/// The state of an import in progress.
struct Run {
    t0: u64,
    /// Log time (ns) and relative time (s) of the previous message.
    last: Option<(u64, f64)>,
    rec: Recorder,
    grid: UniformGrid,
    vx: Vec<f64>,
    vy: Vec<f64>,
    d2: Vec<f64>,
    phase: Option<usize>,
    ctrl: SwarmController,
}

impl Run {
    /// Fills the controller's inputs from the poses: velocities by finite differences over
    /// the previous message, neighbours within `range` in each robot's frame.
    fn sense(&mut self, p: &Poses, t: f64, range: f64) {
        let f = &mut self.ctrl.inputs;
        let n = p.x.len();
        match self.last {
            Some((_, t_prev)) if t > t_prev => {
                let h = t - t_prev;
                for i in 0..n {
                    self.vx[i] = (p.x[i] - f.x[i]) / h;
                    self.vy[i] = (p.y[i] - f.y[i]) / h;
                    let dth = (p.theta[i] - f.theta[i] + std::f64::consts::PI)
                        .rem_euclid(std::f64::consts::TAU)
                        - std::f64::consts::PI;
                    f.omega[i] = dth / h;
                }
            }
            _ => {
                self.vx.fill(0.0);
                self.vy.fill(0.0);
                f.omega.fill(0.0);
            }
        }
        f.active.fill(true);
        f.x.copy_from_slice(&p.x);
        f.y.copy_from_slice(&p.y);
        f.theta.copy_from_slice(&p.theta);
        f.vx.copy_from_slice(&self.vx);
        f.vy.copy_from_slice(&self.vy);
        let k = f.max_neighbours;
        if k == 0 {
            f.neighbour_count.fill(0);
            return;
        }
        self.grid.rebuild(range, &p.x, &p.y, &f.active);
        for i in 0..n {
            let slots = i * k..(i + 1) * k;
            let c = k_nearest(
                &self.grid,
                &p.x,
                &p.y,
                i,
                range,
                &mut f.neighbour_dx[slots.clone()],
                &mut f.neighbour_dy[slots.clone()],
                &mut self.d2,
            );
            // World offsets to the robot's frame (the controller rotates them back).
            let (s, co) = p.theta[i].sin_cos();
            for j in slots.clone().take(c) {
                let (dx, dy) = (f.neighbour_dx[j], f.neighbour_dy[j]);
                f.neighbour_dx[j] = co * dx + s * dy;
                f.neighbour_dy[j] = -s * dx + co * dy;
            }
            for j in slots.skip(c) {
                f.neighbour_dx[j] = 0.0;
                f.neighbour_dy[j] = 0.0;
            }
            f.neighbour_count[i] = c as u32;
        }
    }
}

fn choose(
    path: &str,
    topic: Option<&str>,
    channels: &[(u16, String, String, String)],
) -> Result<Chosen, ImportError> {
    let kind = |schema: &str| match schema {
        POSES_IN_FRAME => Some(Kind::Poses),
        FRAME_TRANSFORMS => Some(Kind::Transforms),
        _ => None,
    };
    let listing = || {
        channels
            .iter()
            .map(|(_, t, s, e)| format!("{t} ({s}, {e})"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let candidates: Vec<_> = channels
        .iter()
        .filter(|(_, t, s, _)| topic.map_or(kind(s).is_some(), |want| t == want))
        .collect();
    let (id, t, s, e) = match candidates.as_slice() {
        [one] => *one,
        [] => {
            return Err(ImportError::NoChannel {
                path: path.into(),
                message: match topic {
                    Some(want) => format!("no channel {want}; channels: {}", listing()),
                    None => format!(
                        "no channel with schema {POSES_IN_FRAME} or {FRAME_TRANSFORMS}; \
                         channels: {}",
                        listing()
                    ),
                },
            });
        }
        _ => {
            return Err(ImportError::NoChannel {
                path: path.into(),
                message: format!("several pose channels; name one (--topic): {}", listing()),
            });
        }
    };
    let Some(k) = kind(s) else {
        return Err(ImportError::NoChannel {
            path: path.into(),
            message: format!(
                "channel {t} has schema '{s}'; expected {POSES_IN_FRAME} or {FRAME_TRANSFORMS}"
            ),
        });
    };
    if e != "json" && e != "protobuf" {
        return Err(ImportError::NoChannel {
            path: path.into(),
            message: format!("channel {t} has message encoding '{e}'; expected json or protobuf"),
        });
    }
    Ok(Chosen {
        id: *id,
        topic: t.clone(),
        schema: s.clone(),
        encoding: e.clone(),
        kind: k,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn yaw_of_rotations_about_z() {
        for a in [-3.0, -1.0, 0.0, 0.5, 2.0, 3.1] {
            let q = Quaternion {
                x: 0.0,
                y: 0.0,
                z: (0.5f64 * a).sin(),
                w: (0.5f64 * a).cos(),
            };
            assert!((yaw(&q) - a).abs() < 1e-12, "{a}");
        }
    }

    /// Protobuf bytes written by hand from the published field numbers decode to the poses.
    #[test]
    fn protobuf_poses_in_frame_decode_by_the_published_field_numbers() {
        fn tag(b: &mut Vec<u8>, n: u8, w: u8) {
            b.push((n << 3) | w);
        }
        fn double(b: &mut Vec<u8>, n: u8, v: f64) {
            tag(b, n, 1);
            b.extend_from_slice(&v.to_le_bytes());
        }
        fn sub(b: &mut Vec<u8>, n: u8, m: &[u8]) {
            tag(b, n, 2);
            b.push(m.len() as u8);
            b.extend_from_slice(m);
        }
        let mut pos = Vec::new();
        double(&mut pos, 1, 1.5);
        double(&mut pos, 2, -2.0);
        let mut q = Vec::new();
        double(&mut q, 3, (0.25f64).sin());
        double(&mut q, 4, (0.25f64).cos());
        let mut pose = Vec::new();
        sub(&mut pose, 1, &pos);
        sub(&mut pose, 2, &q);
        let mut msg = Vec::new();
        sub(&mut msg, 1, &[8, 7]); // timestamp { seconds: 7 }
        sub(&mut msg, 2, b"world");
        sub(&mut msg, 3, &pose);
        sub(&mut msg, 3, &pose);
        let mut p = Poses {
            kind: Kind::Poses,
            json: false,
            names: HashMap::new(),
            x: vec![],
            y: vec![],
            theta: vec![],
        };
        p.update(&msg).expect("decodes");
        assert_eq!(p.x, vec![1.5, 1.5]);
        assert_eq!(p.y, vec![-2.0, -2.0]);
        assert!((p.theta[0] - 0.5).abs() < 1e-12);
    }

    /// FrameTransforms by the published field numbers: robots in order of first appearance,
    /// later messages update the frames they name, an unknown frame is refused.
    #[test]
    fn protobuf_frame_transforms_name_the_robots_by_child_frame() {
        fn tf(child: &str, x: f64, yaw: f64) -> Vec<u8> {
            let mut t = vec![1 << 3 | 1];
            t.extend_from_slice(&x.to_le_bytes());
            let mut q = vec![3 << 3 | 1];
            q.extend_from_slice(&(0.5 * yaw).sin().to_le_bytes());
            q.push(4 << 3 | 1);
            q.extend_from_slice(&(0.5 * yaw).cos().to_le_bytes());
            let mut m = vec![2 << 3 | 2, 5];
            m.extend_from_slice(b"world");
            m.extend_from_slice(&[3 << 3 | 2, child.len() as u8]);
            m.extend_from_slice(child.as_bytes());
            m.extend_from_slice(&[4 << 3 | 2, t.len() as u8]);
            m.extend_from_slice(&t);
            m.extend_from_slice(&[5 << 3 | 2, q.len() as u8]);
            m.extend_from_slice(&q);
            let mut out = vec![1 << 3 | 2, m.len() as u8];
            out.extend_from_slice(&m);
            out
        }
        let mut p = Poses {
            kind: Kind::Transforms,
            json: false,
            names: HashMap::new(),
            x: vec![],
            y: vec![],
            theta: vec![],
        };
        let first = [tf("robot_b", 1.0, 0.1), tf("robot_a", 2.0, -0.2)].concat();
        p.update(&first).expect("decodes");
        assert_eq!(p.x, vec![1.0, 2.0]);
        assert!((p.theta[1] + 0.2).abs() < 1e-12);
        p.update(&tf("robot_a", 5.0, 0.0))
            .expect("an update of one frame");
        assert_eq!(p.x, vec![1.0, 5.0]);
        let e = p
            .update(&tf("robot_c", 0.0, 0.0))
            .expect_err("unknown frame");
        assert!(e.contains("robot_c"), "{e}");
    }
}
