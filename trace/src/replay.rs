//! Replay of a recorded trace against a fresh controller: the regression check of a run.
//!
//! [`replay`] streams a trace written by [`crate::record`] (one chunk in memory at a time, one
//! controller step decoded at a time), builds a new [`SwarmController`] from what the trace
//! stores — robot and neighbour slots (metadata `isoswarm`), the shape library (metadata
//! `shape`), the parameters (`/controller/parameters`), the control period (the scenario text in
//! metadata `scenario`) — and for every step on `/controller/inputs` feeds the recorded inputs to
//! it, steps it with [`Component::do_step`], and compares its outputs with the ones recorded on
//! `/controller/outputs`.
//!
//! The function the controller descends follows the recorded `shape` and `transform.*` inputs
//! of each step (a library shape), or the last `/controller/function` broadcast when the shape
//! is −1 (a custom function, whose world-frame parameters the broadcast carries). Parameter
//! messages apply from the next step on, as they did when recorded.
//!
//! With `tolerance = 0` values are compared bit for bit (`f64::to_bits`, so NaN equals NaN
//! only with the same payload and −0 differs from +0): a trace recorded by the same build
//! replays exactly, since the controller is a pure function of its inputs, parameters, seed and
//! step count. A positive tolerance is for traces from other builds or machines (another libm
//! may round `sin`, `atan2` or `exp` differently in the last place).
//!
//! A truncated trace replays up to its last complete chunk; the report says where it ended.
//!
//! Memory stays bounded whatever the trace's length: the reader holds one chunk, the replay one
//! step. Measured (2 shared cores): `isoswarm run grasp_point_mass --robots 10000 --duration 2`
//! then `/usr/bin/time -f %M isoswarm replay out/grasp_point_mass/trace.mcap`: a 44 MB trace
//! (20 steps) replays in 1.2 s with a peak RSS of 37 MB; the 6 s run's 112 MB trace (60 steps)
//! in 3.2 s with the same 37 MB.
//!
//! ```no_run
//! # fn main() -> Result<(), isoswarm_trace::replay::ReplayError> {
//! use isoswarm_trace::replay::{ReplayOptions, replay};
//!
//! let report = replay("run.mcap", &ReplayOptions::default())?;
//! println!("{}", report.summary());
//! assert!(report.passed());
//! # Ok(()) }
//! ```

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::read::{ParameterRecord, TraceError, TraceEvent, TraceReader, Values};
use crate::record::topics;
use isoswarm_core::component::Component;
use isoswarm_core::controller::{LibraryEntry, SwarmController};
use isoswarm_core::frame::{ControlOutput, SensorFrame};
use isoswarm_core::implicit::{ImplicitFunction, Similarity};
use isoswarm_core::params::ControllerParams;
use isoswarm_core::scenario::Scenario;

/// How to replay.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReplayOptions {
    /// Largest accepted |recorded − replayed| per value; 0 compares bit for bit.
    pub tolerance: f64,
    /// How many mismatches the report lists (the first ones, in step order); all are counted.
    pub max_listed: usize,
    /// The control period (s) to step with; `None` reads it from the scenario in the trace.
    pub dt: Option<f64>,
}

impl Default for ReplayOptions {
    fn default() -> Self {
        Self {
            tolerance: 0.0,
            max_listed: 20,
            dt: None,
        }
    }
}

/// Why a trace could not be replayed (a mismatch is not an error: it is in the report).
#[derive(Debug, thiserror::Error)]
pub enum ReplayError {
    /// The trace could not be read.
    #[error(transparent)]
    Trace(#[from] TraceError),
    /// The options are unusable.
    #[error("replay options: {0}")]
    Options(String),
    /// The trace lacks something a replay needs, or holds something inconsistent.
    #[error("{path}: {message}")]
    Content {
        /// The trace.
        path: String,
        /// What is wrong (naming the channel or metadata record).
        message: String,
    },
    /// The fresh controller refused a recorded value or step.
    #[error("{path}: step {step} (t = {t} s): the controller refused it: {message}")]
    Controller {
        /// The trace.
        path: String,
        /// Step index (0-based).
        step: u64,
        /// Simulated time (s).
        t: f64,
        /// The controller's error.
        message: String,
    },
}

/// One value that differs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Mismatch {
    /// Step index (0-based, counting controller steps of the trace).
    pub step: u64,
    /// Simulated time at the start of the step (s).
    pub t: f64,
    /// Robot slot.
    pub robot: usize,
    /// Output variable (`ax`, `v_cmd`, `trapped`, …; booleans as 0/1).
    pub variable: String,
    /// The recorded value.
    pub recorded: f64,
    /// The replayed value.
    pub replayed: f64,
}

/// The comparison of one output variable over the whole trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VariableStats {
    /// Output variable.
    pub variable: String,
    /// Largest |recorded − replayed| over finite pairs (0 when all equal).
    pub max_abs_error: f64,
    /// Values outside the tolerance.
    pub mismatches: u64,
}

/// Where a truncated trace ended.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TruncationInfo {
    /// File length (bytes): the file ends inside a record there.
    pub offset: u64,
    /// Simulated time of the last message read (s).
    pub after_t: Option<f64>,
}

/// The result of a replay, serialisable (the `--report` JSON).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ReplayReport {
    /// The trace.
    pub trace: String,
    /// Scenario name stored in it.
    pub scenario: String,
    /// Version of the crate that recorded it.
    pub recorded_by: String,
    /// Version of the crate that replayed it.
    pub replayed_by: String,
    /// Robot slots.
    pub robots: usize,
    /// Control period used (s).
    pub dt: f64,
    /// Tolerance used (0: bit-exact).
    pub tolerance: f64,
    /// Controller steps compared.
    pub steps_compared: u64,
    /// Output values compared.
    pub values_compared: u64,
    /// Values outside the tolerance.
    pub mismatches: u64,
    /// The first of them.
    pub first_divergence: Option<Mismatch>,
    /// The first [`ReplayOptions::max_listed`] of them.
    pub listed: Vec<Mismatch>,
    /// Per output variable, in table order.
    pub variables: Vec<VariableStats>,
    /// Simulated time of the first and last step compared (s).
    pub time_range: Option<(f64, f64)>,
    /// Shape switches applied (from the recorded `shape`/`transform` inputs).
    pub function_switches: u64,
    /// Parameter messages applied.
    pub parameter_messages: u64,
    /// Messages on other channels that failed to decode and were skipped (not needed here).
    pub skipped_messages: u64,
    /// Set when the trace is truncated: it replayed up to its last complete chunk.
    pub truncated: Option<TruncationInfo>,
}

impl ReplayReport {
    /// Whether every compared value matched within the tolerance and at least one step was
    /// compared.
    pub fn passed(&self) -> bool {
        self.mismatches == 0 && self.steps_compared > 0
    }

    /// A one-screen summary.
    pub fn summary(&self) -> String {
        use std::fmt::Write as _;
        let mut s = String::new();
        let mode = if self.tolerance == 0.0 {
            "bit-exact".to_string()
        } else {
            format!("tolerance {:e}", self.tolerance)
        };
        let _ = writeln!(
            s,
            "{}: scenario {}, {} robots, recorded by isoswarm {}, replayed by {}",
            self.trace, self.scenario, self.robots, self.recorded_by, self.replayed_by
        );
        use isoswarm_core::sim::{count_text, time_text};
        let t = |v: f64| time_text(v, self.dt);
        let range = self
            .time_range
            .map_or("-".into(), |(a, b)| format!("t = {} .. {} s", t(a), t(b)));
        let _ = writeln!(
            s,
            "{} ({range}, dt {} s), {} compared ({mode}); {}, {}",
            count_text(self.steps_compared, "step", "steps"),
            self.dt,
            count_text(self.values_compared, "value", "values"),
            count_text(
                self.function_switches,
                "function switch",
                "function switches"
            ),
            count_text(
                self.parameter_messages,
                "parameter message",
                "parameter messages"
            )
        );
        if let Some(tr) = self.truncated {
            let _ = writeln!(
                s,
                "TRUNCATED: the file ends inside a record at byte {}; replayed up to the last \
                 complete chunk{}",
                tr.offset,
                tr.after_t
                    .map_or(String::new(), |v| format!(" (t = {} s)", t(v)))
            );
        }
        match &self.first_divergence {
            None if self.steps_compared == 0 => {
                let _ = writeln!(s, "FAIL: no controller step to compare");
            }
            None => {
                let _ = writeln!(s, "OK: every output matches");
            }
            Some(m) => {
                let _ = writeln!(
                    s,
                    "FAIL: {}; first at step {} (t = {} s), robot {}, {}: recorded \
                     {:?}, replayed {:?}",
                    count_text(self.mismatches, "mismatch", "mismatches"),
                    m.step,
                    t(m.t),
                    m.robot,
                    m.variable,
                    m.recorded,
                    m.replayed
                );
                for v in self.variables.iter().filter(|v| v.mismatches > 0) {
                    let _ = writeln!(
                        s,
                        "  {:<12} {:>21}, max |error| {:e}",
                        v.variable,
                        count_text(v.mismatches, "mismatch", "mismatches"),
                        v.max_abs_error
                    );
                }
            }
        }
        s
    }
}

/// Output variables in table order: name, and how to read it from a [`ControlOutput`].
const OUTPUTS: [&str; 9] = [
    "ax",
    "ay",
    "v_cmd",
    "omega_cmd",
    "wheel_left",
    "wheel_right",
    "f",
    "grad_norm",
    "trapped",
];

fn real_output(o: &ControlOutput, k: usize) -> &[f64] {
    match k {
        0 => &o.ax,
        1 => &o.ay,
        2 => &o.v,
        3 => &o.omega,
        4 => &o.wheel_left,
        5 => &o.wheel_right,
        6 => &o.f,
        _ => &o.grad_norm,
    }
}

/// Whether `a` and `b` agree: bit for bit at tolerance 0, else within it (NaNs agree only with
/// NaNs, infinities only with the same infinity).
#[inline]
fn agree(a: f64, b: f64, tol: f64) -> bool {
    if a.to_bits() == b.to_bits() {
        return true;
    }
    if tol == 0.0 {
        return false;
    }
    if a.is_nan() || b.is_nan() {
        return a.is_nan() && b.is_nan();
    }
    if a.is_infinite() || b.is_infinite() {
        return a == b;
    }
    (a - b).abs() <= tol
}

/// Controller parameters from a `/controller/parameters` record: the recorded fields are the
/// variable names of the parameter table with `.` → `_`; they are nested back into the
/// [`ControllerParams`] serde layout (`repulsion_gain` → `repulsion.gain`).
fn params_from_record(rec: &ParameterRecord) -> Result<ControllerParams, String> {
    let mut root = serde_json::Map::new();
    for (field, v) in &rec.fields {
        let value = match v {
            Values::Real(x) => x.first().map(|&x| serde_json::json!(x)),
            Values::Integer(x) => x.first().map(|&x| serde_json::json!(x)),
            Values::Boolean(x) => x.first().map(|&x| serde_json::json!(x)),
        };
        let Some(value) = value else {
            return Err(format!("parameter '{field}' has no value"));
        };
        match field.as_str() {
            // Structural: checked against the metadata, not parameters.
            "robots" | "max_neighbours" => {}
            "robot_kind" => {
                let kind = match value.as_i64() {
                    Some(0) => "point-mass",
                    Some(1) => "unicycle",
                    _ => return Err(format!("robot_kind {value} is neither 0 nor 1")),
                };
                root.insert("robot".into(), kind.into());
            }
            "seed" => {
                // Recorded as sint64: the u64 seed's bits.
                let s = value.as_i64().ok_or("seed is not an integer")? as u64;
                root.insert("seed".into(), s.into());
            }
            _ => {
                let (group, name) = match field.split_once('_') {
                    Some((g, n))
                        if ["repulsion", "unicycle", "trap", "jam", "balance", "limits"]
                            .contains(&g) =>
                    {
                        (Some(g), n)
                    }
                    _ => (None, field.as_str()),
                };
                match group {
                    None => {
                        root.insert(name.into(), value);
                    }
                    Some(g) => {
                        let entry = root
                            .entry(g.to_string())
                            .or_insert_with(|| serde_json::Value::Object(Default::default()));
                        if let Some(o) = entry.as_object_mut() {
                            o.insert(name.into(), value);
                        }
                    }
                }
            }
        }
    }
    serde_json::from_value(serde_json::Value::Object(root)).map_err(|e| e.to_string())
}

/// The control period of the scenario stored in a trace.
fn dt_of(path: &str, scenario_text: &str) -> Result<f64, ReplayError> {
    if scenario_text.is_empty() {
        return Err(ReplayError::Content {
            path: path.into(),
            message: "metadata 'scenario' holds no scenario text, so the control period is \
                      unknown: pass it (--dt)"
                .into(),
        });
    }
    let s = Scenario::from_toml_str(scenario_text, &format!("{path} (scenario in the trace)"))
        .map_err(|e| ReplayError::Content {
            path: path.into(),
            message: format!("metadata 'scenario': {e}"),
        })?;
    Ok(isoswarm_core::sim::settings_of(&s).control_dt)
}

/// Replays the trace at `path` (see the [module docs](self)).
pub fn replay(
    path: impl AsRef<Path>,
    options: &ReplayOptions,
) -> Result<ReplayReport, ReplayError> {
    let tol = options.tolerance;
    if !(tol.is_finite() && tol >= 0.0) {
        return Err(ReplayError::Options(format!(
            "tolerance {tol} must be finite and >= 0"
        )));
    }
    let path = path.as_ref();
    let shown = path.display().to_string();
    let mut reader = TraceReader::open(path)?;
    let meta = reader.meta().clone();
    let content = |message: String| ReplayError::Content {
        path: shown.clone(),
        message,
    };
    let dt = match options.dt {
        Some(dt) if dt.is_finite() && dt > 0.0 => dt,
        Some(dt) => return Err(ReplayError::Options(format!("dt {dt} must be > 0"))),
        None => match meta.control_dt {
            Some(dt) => dt,
            None => dt_of(&shown, &meta.scenario_text)?,
        },
    };
    if meta.shapes.is_empty() {
        return Err(content(
            "no 'shape' metadata: the controller's library is unknown".into(),
        ));
    }
    let mut library: Vec<LibraryEntry> = meta
        .shapes
        .iter()
        .map(|s| LibraryEntry {
            name: s.name.clone(),
            function: s.function.clone(),
        })
        .collect();

    let mut report = ReplayReport {
        trace: shown.clone(),
        scenario: meta.scenario_name.clone(),
        recorded_by: meta.crate_version.clone(),
        replayed_by: env!("CARGO_PKG_VERSION").to_string(),
        robots: meta.robots,
        dt,
        tolerance: tol,
        steps_compared: 0,
        values_compared: 0,
        mismatches: 0,
        first_divergence: None,
        listed: Vec::new(),
        variables: OUTPUTS
            .iter()
            .map(|v| VariableStats {
                variable: (*v).to_string(),
                max_abs_error: 0.0,
                mismatches: 0,
            })
            .collect(),
        time_range: None,
        function_switches: 0,
        parameter_messages: 0,
        skipped_messages: 0,
        truncated: None,
    };

    let mut ctrl: Option<SwarmController> = None;
    let mut pending_params: Option<ControllerParams> = None;
    let mut custom: Option<ImplicitFunction> = None;
    let mut custom_changed = false;
    // (shape, transform) the controller currently has; `None` before the first step.
    let mut current: Option<(i64, Similarity)> = None;
    let mut step: u64 = 0;

    for event in &mut reader {
        let event = match event {
            Ok(e) => e,
            Err(TraceError::Truncated { offset, after, .. }) => {
                report.truncated = Some(TruncationInfo {
                    offset,
                    after_t: after,
                });
                break;
            }
            Err(TraceError::Decode { ref topic, .. })
                if ![
                    topics::INPUTS,
                    topics::OUTPUTS,
                    topics::PARAMETERS,
                    topics::FUNCTION,
                ]
                .contains(&topic.as_str()) =>
            {
                report.skipped_messages += 1;
                continue;
            }
            Err(e) => return Err(e.into()),
        };
        match event {
            TraceEvent::Parameters(p) => {
                let params = params_from_record(&p).map_err(|m| {
                    content(format!(
                        "{} message at t = {} s: {m}",
                        topics::PARAMETERS,
                        p.t
                    ))
                })?;
                report.parameter_messages += 1;
                pending_params = Some(params);
            }
            // A library shape's broadcast is followed through the recorded inputs instead.
            TraceEvent::Function(f) if f.shape_index < 0 => {
                custom = Some(f.function);
                custom_changed = true;
            }
            // A shape added to the library during the run arrives with its first broadcast.
            TraceEvent::Function(f) if f.shape_function.is_some() => {
                let entry = LibraryEntry {
                    name: f.name.clone(),
                    function: f.shape_function.expect("checked"),
                };
                let index = match ctrl.as_mut() {
                    Some(c) => c.add_shape(entry.clone()),
                    None => library.len() as i64,
                };
                library.push(entry);
                if index != f.shape_index {
                    return Err(content(format!(
                        "{} at t = {} s adds shape '{}' as index {}, the library holds {}",
                        topics::FUNCTION,
                        f.t,
                        f.name,
                        f.shape_index,
                        index
                    )));
                }
            }
            TraceEvent::Controller(mut rec) => {
                let refused = |step: u64, t: f64, e: isoswarm_core::error::ComponentError| {
                    ReplayError::Controller {
                        path: shown.clone(),
                        step,
                        t,
                        message: e.to_string(),
                    }
                };
                let c = match ctrl.as_mut() {
                    Some(c) => {
                        if let Some(p) = pending_params.take() {
                            c.set_params(p).map_err(|e| refused(step, rec.t, e))?;
                        }
                        c
                    }
                    None => {
                        let Some(p) = pending_params.take() else {
                            return Err(content(format!(
                                "no {} message before the first controller step (t = {} s)",
                                topics::PARAMETERS,
                                rec.t
                            )));
                        };
                        let c = SwarmController::new(
                            meta.robots,
                            meta.max_neighbours,
                            p,
                            library.clone(),
                        )
                        .map_err(|e| {
                            content(format!("cannot build the controller it recorded: {e}"))
                        })?;
                        ctrl.insert(c)
                    }
                };
                let n = c.robots();
                if rec.inputs.len() != n
                    || rec.inputs.max_neighbours != c.inputs.max_neighbours
                    || rec.outputs.len() != n
                {
                    return Err(content(format!(
                        "{} at t = {} s has {} robots × {} neighbours; metadata 'isoswarm' \
                         says {n} × {}",
                        topics::INPUTS,
                        rec.t,
                        rec.inputs.len(),
                        rec.inputs.max_neighbours,
                        c.inputs.max_neighbours
                    )));
                }
                // The broadcast function: follow the recorded shape/transform inputs.
                let key = (rec.shape, rec.transform);
                let same = |a: &(i64, Similarity), b: &(i64, Similarity)| {
                    a.0 == b.0
                        && [
                            (a.1.tx, b.1.tx),
                            (a.1.ty, b.1.ty),
                            (a.1.rotation, b.1.rotation),
                            (a.1.scale, b.1.scale),
                        ]
                        .iter()
                        .all(|(x, y)| x.to_bits() == y.to_bits())
                };
                let changed = current.as_ref().is_none_or(|k| !same(k, &key));
                if rec.shape < 0 {
                    if changed || custom_changed {
                        let Some(f) = custom.clone() else {
                            return Err(content(format!(
                                "step at t = {} s uses a custom function (shape −1) but no \
                                 {} message carried one",
                                rec.t,
                                topics::FUNCTION
                            )));
                        };
                        // The broadcast holds the world-frame function: apply it untransformed.
                        c.select(0, Similarity::IDENTITY)
                            .map_err(|e| refused(step, rec.t, e))?;
                        c.set_function(f);
                        report.function_switches += 1;
                        custom_changed = false;
                    }
                } else if changed {
                    c.select(rec.shape, rec.transform)
                        .map_err(|e| refused(step, rec.t, e))?;
                    report.function_switches += 1;
                }
                current = Some(key);
                std::mem::swap::<SensorFrame>(&mut c.inputs, &mut rec.inputs);
                c.do_step(rec.t, dt).map_err(|e| refused(step, rec.t, e))?;
                compare(&mut report, step, rec.t, &rec.outputs, &c.outputs, options);
                report.steps_compared += 1;
                report.time_range = Some(match report.time_range {
                    None => (rec.t, rec.t),
                    Some((a, _)) => (a, rec.t),
                });
                step += 1;
            }
            _ => {}
        }
    }
    if report.truncated.is_none() {
        report.truncated = reader.truncated().map(|t| TruncationInfo {
            offset: t.offset,
            after_t: t.after,
        });
    }
    Ok(report)
}

/// Compares one step's outputs and updates the report.
fn compare(
    report: &mut ReplayReport,
    step: u64,
    t: f64,
    recorded: &ControlOutput,
    replayed: &ControlOutput,
    options: &ReplayOptions,
) {
    let tol = options.tolerance;
    let n = recorded.len();
    let note = |report: &mut ReplayReport, k: usize, robot: usize, a: f64, b: f64| {
        report.mismatches += 1;
        report.variables[k].mismatches += 1;
        let m = Mismatch {
            step,
            t,
            robot,
            variable: OUTPUTS[k].to_string(),
            recorded: a,
            replayed: b,
        };
        if report.listed.len() < options.max_listed {
            report.listed.push(m.clone());
        }
        if report.first_divergence.is_none() {
            report.first_divergence = Some(m);
        }
    };
    for k in 0..OUTPUTS.len() - 1 {
        let (a, b) = (real_output(recorded, k), real_output(replayed, k));
        let mut max = report.variables[k].max_abs_error;
        for i in 0..n {
            let (x, y) = (a[i], b[i]);
            if x.is_finite() && y.is_finite() {
                max = max.max((x - y).abs());
            }
            if !agree(x, y, tol) {
                note(report, k, i, x, y);
            }
        }
        report.variables[k].max_abs_error = max;
    }
    let k = OUTPUTS.len() - 1;
    for i in 0..n {
        let (x, y) = (recorded.trapped[i], replayed.trapped[i]);
        if x != y {
            report.variables[k].max_abs_error = 1.0;
            note(report, k, i, f64::from(u8::from(x)), f64::from(u8::from(y)));
        }
    }
    report.values_compared += (n * OUTPUTS.len()) as u64;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bitwise_agreement_at_zero_tolerance() {
        assert!(agree(1.0, 1.0, 0.0));
        assert!(!agree(1.0, 1.0 + f64::EPSILON, 0.0));
        assert!(!agree(0.0, -0.0, 0.0));
        assert!(agree(f64::NAN, f64::NAN, 0.0));
        assert!(agree(1.0, 1.0 + 1e-12, 1e-9));
        assert!(!agree(1.0, 1.1, 1e-9));
        assert!(!agree(f64::NAN, 0.0, 1.0));
        assert!(!agree(f64::INFINITY, 1e300, 1e300));
    }

    #[test]
    fn parameters_nest_back_into_the_params_struct() {
        let mut p = ControllerParams::unicycle();
        p.seed = u64::MAX - 3;
        p.k = 2.5;
        p.repulsion.gain = 0.123;
        p.trap.enabled = false;
        p.limits.track = 0.42;
        let c = SwarmController::new(
            3,
            2,
            p,
            vec![LibraryEntry {
                name: "er1_ellipse".into(),
                function: isoswarm_core::shapes::Shape::builtin("er1_ellipse")
                    .expect("shipped")
                    .function,
            }],
        )
        .expect("valid");
        // The same fields the recorder writes: every parameter of the table, by field name.
        let mut fields = Vec::new();
        for v in c.table().variables() {
            use isoswarm_core::component::{Causality, ValueType};
            if !matches!(
                v.causality,
                Causality::Parameter | Causality::StructuralParameter
            ) {
                continue;
            }
            let vals = match v.value_type {
                ValueType::Real => {
                    let mut o = [0.0];
                    c.get_real(v.value_reference, 0, &mut o).expect("get");
                    Values::Real(o.to_vec())
                }
                ValueType::Integer => {
                    let mut o = [0];
                    c.get_integer(v.value_reference, 0, &mut o).expect("get");
                    Values::Integer(o.to_vec())
                }
                ValueType::Boolean => {
                    let mut o = [false];
                    c.get_boolean(v.value_reference, 0, &mut o).expect("get");
                    Values::Boolean(o.to_vec())
                }
            };
            fields.push((crate::record::field_name(&v.name), vals));
        }
        let back = params_from_record(&ParameterRecord { t: 0.0, fields }).expect("parses");
        assert_eq!(back, p);
    }
}
