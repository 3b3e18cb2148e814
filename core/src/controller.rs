//! `SwarmController`: the paper's decentralised controller for N robot slots, as a stepping
//! component.
//!
//! Each robot's command depends only on its own slot of the [`SensorFrame`] (pose estimate,
//! velocity, sensed neighbours) and the broadcast function parameters (which shape, its
//! transform, the gains). The loop over robots is written per robot precisely so that nothing
//! leaks between them; only the field evaluation is batched, and it is per-position too.

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::balance::{self, Pieces};
use crate::component::{
    Causality, Component, TableBuilder, ValueType, Variability, VariableTable, check_access,
};
use crate::control;
use crate::disjoint::DisjointSlice;
use crate::error::ComponentError;
use crate::frame::{ControlOutput, SensorFrame};
use crate::implicit::{ImplicitFunction, Similarity};
use crate::params::{ControllerParams, RobotKind};

/// Robots per parallel work item of the control loop; fewer robots than this run serially.
/// Small enough that 1,000 robots (the coupled world's mid-size case) use both cores: at 1,024
/// they ran on one (a rayon task costs a few µs, 256 robots of field and law about 100).
const CONTROL_CHUNK: usize = 256;

/// Runs `body` over `0..n` in index chunks, on the rayon pool when there is more than one
/// chunk. `body` must only write its own chunk, so the result is independent of threads.
fn for_each_chunk(n: usize, body: impl Fn(std::ops::Range<usize>) + Sync + Send) {
    use rayon::prelude::*;
    let chunks = n.div_ceil(CONTROL_CHUNK);
    let range = |c: usize| c * CONTROL_CHUNK..((c + 1) * CONTROL_CHUNK).min(n);
    if chunks <= 1 {
        body(0..n);
    } else {
        (0..chunks).into_par_iter().for_each(|c| body(range(c)));
    }
}

/// The robot model's command for robot `i` from its wanted acceleration `a` (world frame),
/// with `sc` the sine and cosine of its heading: `(ax, ay, v, omega, wheel_left, wheel_right)`,
/// the unused ones zero (a point mass has no wheels; a unicycle's ax, ay stay the wanted ones).
#[inline(always)]
fn command(
    p: &ControllerParams,
    fr: &SensorFrame,
    i: usize,
    a: (f64, f64),
    (s, c): (f64, f64),
    dt: f64,
) -> (f64, f64, f64, f64, f64, f64) {
    match p.robot {
        RobotKind::PointMass => {
            let (ux, uy) = control::holonomic(a, p.c, (fr.vx[i], fr.vy[i]), &p.limits, dt);
            (ux, uy, 0.0, 0.0, 0.0, 0.0)
        }
        RobotKind::Unicycle => {
            let v = fr.vx[i] * c + fr.vy[i] * s;
            let (vc, wc) = control::unicycle_with(
                &p.unicycle,
                &p.limits,
                a,
                fr.theta[i],
                (s, c),
                v,
                fr.omega[i],
                dt,
            );
            let (ws, vr, wrr) = control::wheels(vc, wc, &p.limits);
            (a.0, a.1, vr, wrr, ws.left, ws.right)
        }
    }
}

/// A function the controller can be switched to, by index.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LibraryEntry {
    /// Shape name.
    pub name: String,
    /// Its implicit function in the shape frame.
    pub function: ImplicitFunction,
}

type ParamAccess = fn(&mut ControllerParams) -> &mut f64;

/// Real-valued tunable parameters: name, unit, description, field.
const REAL_PARAMS: &[(&str, &str, &str, ParamAccess)] = &[
    (
        "k",
        "1/s2",
        "gradient gain k of -k grad(f^2), eq. (3)",
        |p| &mut p.k,
    ),
    ("c", "1/s", "damping C of -C dq/dt, eq. (3)", |p| &mut p.c),
    (
        "repulsion.gain",
        "m2/s2",
        "repulsion gain k_r of k_r (1/d - 1/R)",
        |p| &mut p.repulsion.gain,
    ),
    (
        "repulsion.range",
        "m",
        "sensing range R: repulsion acts below it",
        |p| &mut p.repulsion.range,
    ),
    (
        "repulsion.epsilon",
        "m",
        "repulsion acts while |f| < epsilon",
        |p| &mut p.repulsion.epsilon,
    ),
    (
        "repulsion.max",
        "m/s2",
        "cap on one neighbour's repulsion",
        |p| &mut p.repulsion.max,
    ),
    (
        "repulsion.slide",
        "1",
        "slide along the contour past a neighbour in the way, per unit of its repulsion",
        |p| &mut p.repulsion.slide,
    ),
    ("unicycle.k_v", "1", "K_v of eq. (11)", |p| {
        &mut p.unicycle.k_v
    }),
    ("unicycle.c_v", "1/s", "C_v of eq. (11)", |p| {
        &mut p.unicycle.c_v
    }),
    ("unicycle.k_w", "1/s2", "K_w of eq. (11)", |p| {
        &mut p.unicycle.k_w
    }),
    ("unicycle.c_w", "1/s", "C_w of eq. (11)", |p| {
        &mut p.unicycle.c_w
    }),
    (
        "trap.gradient_threshold",
        "1",
        "trapped when |grad f| is below this",
        |p| &mut p.trap.gradient_threshold,
    ),
    ("trap.value_threshold", "m", "and |f| is above this", |p| {
        &mut p.trap.value_threshold
    }),
    (
        "trap.escape_acceleration",
        "m/s2",
        "random escape acceleration",
        |p| &mut p.trap.escape_acceleration,
    ),
    ("trap.escape_duration", "s", "duration of one escape", |p| {
        &mut p.trap.escape_duration
    }),
    (
        "jam.value_threshold",
        "m",
        "a robot can be jammed while |f| is above this",
        |p| &mut p.jam.value_threshold,
    ),
    (
        "jam.progress",
        "m",
        "jammed when |f| has not fallen by this much",
        |p| &mut p.jam.progress,
    ),
    ("jam.window", "s", "over this long, with neighbours", |p| {
        &mut p.jam.window
    }),
    (
        "jam.acceleration",
        "m/s2",
        "slide acceleration along the contour",
        |p| &mut p.jam.acceleration,
    ),
    ("jam.duration", "s", "duration of one slide", |p| {
        &mut p.jam.duration
    }),
    ("limits.speed", "m/s", "maximum speed", |p| {
        &mut p.limits.speed
    }),
    ("limits.acceleration", "m/s2", "maximum acceleration", |p| {
        &mut p.limits.acceleration
    }),
    (
        "limits.yaw_rate",
        "rad/s",
        "maximum yaw rate (unicycle)",
        |p| &mut p.limits.yaw_rate,
    ),
    (
        "limits.wheel_speed",
        "m/s",
        "maximum wheel rim speed (unicycle)",
        |p| &mut p.limits.wheel_speed,
    ),
    (
        "limits.track",
        "m",
        "distance between the wheels (unicycle)",
        |p| &mut p.limits.track,
    ),
];

type FlagAccess = fn(&mut ControllerParams) -> &mut bool;

const BOOL_PARAMS: &[(&str, &str, FlagAccess)] = &[
    ("repulsion.enabled", "whether neighbours repel", |p| {
        &mut p.repulsion.enabled
    }),
    (
        "repulsion.along_contour",
        "near the curve, spread along the contour instead of pushing robots off it",
        |p| &mut p.repulsion.along_contour,
    ),
    (
        "unicycle.bidirectional",
        "drive backwards when the target is behind",
        |p| &mut p.unicycle.bidirectional,
    ),
    (
        "trap.enabled",
        "whether trapped robots escape at random",
        |p| &mut p.trap.enabled,
    ),
    (
        "jam.enabled",
        "whether robots blocked by neighbours slide along the contour",
        |p| &mut p.jam.enabled,
    ),
];

/// Balancing across contour pieces: last in the table, after the outputs, so that the value
/// references of everything before them are those of the paper's law and its extensions alone.
const BALANCE_REALS: &[(&str, &str, &str, ParamAccess)] = &[
    (
        "balance.margin",
        "1",
        "leave a piece when the spacing is below (1 - margin) of the even spacing",
        |p| &mut p.balance.margin,
    ),
    (
        "balance.settle",
        "s",
        "time on the curve before a robot first decides",
        |p| &mut p.balance.settle,
    ),
    ("balance.period", "s", "time between two decisions", |p| {
        &mut p.balance.period
    }),
    (
        "balance.band",
        "m",
        "on the curve while |f| is below this",
        |p| &mut p.balance.band,
    ),
    (
        "balance.acceleration",
        "m/s2",
        "acceleration towards the point on the other piece",
        |p| &mut p.balance.acceleration,
    ),
    (
        "balance.arrival",
        "m",
        "descend the function again within this distance of that point",
        |p| &mut p.balance.arrival,
    ),
];

const BALANCE_FLAGS: &[(&str, &str, FlagAccess)] = &[(
    "balance.enabled",
    "move between contour pieces so that density follows their length",
    |p| &mut p.balance.enabled,
)];

/// Real parameter `i`: the paper's and its extensions' first, then the balancing ones.
fn real_param(i: usize) -> &'static (&'static str, &'static str, &'static str, ParamAccess) {
    REAL_PARAMS
        .get(i)
        .unwrap_or_else(|| &BALANCE_REALS[i - REAL_PARAMS.len()])
}

/// Flag parameter `i`, in the same order.
fn flag_param(i: usize) -> &'static (&'static str, &'static str, FlagAccess) {
    BOOL_PARAMS
        .get(i)
        .unwrap_or_else(|| &BALANCE_FLAGS[i - BOOL_PARAMS.len()])
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Binding {
    Real(usize),
    Flag(usize),
    Robots,
    MaxNeighbours,
    RobotKindVar,
    Seed,
    Shape,
    Transform(usize),
    Active,
    InReal(usize),
    NeighbourCount,
    NeighbourDx,
    NeighbourDy,
    OutReal(usize),
    Trapped,
}

const IN_REALS: &[(&str, &str, &str)] = &[
    ("x", "m", "pose estimate x, world frame"),
    ("y", "m", "pose estimate y, world frame"),
    ("theta", "rad", "heading estimate"),
    ("vx", "m/s", "velocity estimate x, world frame"),
    ("vy", "m/s", "velocity estimate y, world frame"),
    ("omega", "rad/s", "yaw rate estimate"),
];

const OUT_REALS: &[(&str, &str, &str)] = &[
    (
        "ax",
        "m/s2",
        "commanded acceleration x (point mass), world frame",
    ),
    (
        "ay",
        "m/s2",
        "commanded acceleration y (point mass), world frame",
    ),
    ("v_cmd", "m/s", "commanded forward speed (unicycle)"),
    ("omega_cmd", "rad/s", "commanded yaw rate (unicycle)"),
    (
        "wheel_left",
        "m/s",
        "commanded left wheel rim speed (unicycle)",
    ),
    (
        "wheel_right",
        "m/s",
        "commanded right wheel rim speed (unicycle)",
    ),
    ("f", "m", "f at the pose estimate"),
    ("grad_norm", "1", "|grad f| at the pose estimate"),
];

const TRANSFORM: &[(&str, &str, &str, f64)] = &[
    ("transform.x", "m", "formation translation x", 0.0),
    ("transform.y", "m", "formation translation y", 0.0),
    ("transform.rotation", "rad", "formation rotation", 0.0),
    ("transform.scale", "1", "formation uniform scale", 1.0),
];

/// The swarm controller component.
#[derive(Debug, Clone)]
pub struct SwarmController {
    params: ControllerParams,
    initial_params: ControllerParams,
    library: Vec<LibraryEntry>,
    shape: i64,
    transform: Similarity,
    custom: Option<ImplicitFunction>,
    function: ImplicitFunction,
    /// Inputs: what each robot senses. Write it directly, or through the variable table.
    pub inputs: SensorFrame,
    /// Outputs of the last step.
    pub outputs: ControlOutput,
    escape_timer: Vec<f64>,
    escape_x: Vec<f64>,
    escape_y: Vec<f64>,
    jam_ref: Vec<f64>,
    jam_age: Vec<f64>,
    jam_slide: Vec<f64>,
    rng: ChaCha8Rng,
    balance: BalanceState,
    /// The current function's contour pieces, computed when balancing first needs them.
    pieces: Option<std::sync::Arc<Pieces>>,
    /// Per step: each robot's spacing when it decides whether to leave its piece, else NaN.
    spacing: Vec<f64>,
    time: f64,
    table: VariableTable,
    bindings: Vec<Binding>,
    gx: Vec<f64>,
    gy: Vec<f64>,
    /// Per step: robots whose trap logic runs in the serial pass.
    deferred: Vec<bool>,
    /// The field last evaluated through [`Self::eval_field`], kept for the next step.
    memo: FieldMemo,
}

/// The current function's value and gradient at positions evaluated for the run's metrics
/// (the true poses after the physics), kept because the next step senses exactly those
/// positions when the plant reports its truth: a chunk whose every position is the same bits
/// takes the values instead of a second evaluation (the kernel computes each position on its
/// own, so they are the bits it would compute). Emptied with every new function.
#[derive(Debug, Clone, Default)]
struct FieldMemo {
    x: Vec<f64>,
    y: Vec<f64>,
    f: Vec<f64>,
    gx: Vec<f64>,
    gy: Vec<f64>,
}

impl FieldMemo {
    fn clear(&mut self) {
        for v in [
            &mut self.x,
            &mut self.y,
            &mut self.f,
            &mut self.gx,
            &mut self.gy,
        ] {
            v.clear();
        }
    }

    /// The remembered value and gradients of `range` if `xs`, `ys` there are the remembered
    /// positions, bit for bit.
    fn get(
        &self,
        range: std::ops::Range<usize>,
        xs: &[f64],
        ys: &[f64],
    ) -> Option<(&[f64], &[f64], &[f64])> {
        if self.x.len() < range.end || xs.len() != range.len() {
            return None;
        }
        let same = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(a, b)| a.to_bits() == b.to_bits());
        if !(same(&self.x[range.clone()], xs) && same(&self.y[range.clone()], ys)) {
            return None;
        }
        Some((
            &self.f[range.clone()],
            &self.gx[range.clone()],
            &self.gy[range],
        ))
    }
}

/// The controller's serialisable state (what FMI's FMU state and Python's rollback carry).
#[derive(Debug, Clone, Serialize, Deserialize)]
struct ControllerState {
    params: ControllerParams,
    shape: i64,
    transform: Similarity,
    custom: Option<ImplicitFunction>,
    inputs: SensorFrame,
    outputs: ControlOutput,
    escape_timer: Vec<f64>,
    escape_x: Vec<f64>,
    escape_y: Vec<f64>,
    jam_ref: Vec<f64>,
    jam_age: Vec<f64>,
    jam_slide: Vec<f64>,
    rng: ChaCha8Rng,
    balance: BalanceState,
    time: f64,
}

/// Each robot's part in balancing the pieces (see [`crate::balance`]).
#[derive(Debug, Clone, Serialize, Deserialize)]
struct BalanceState {
    /// Time (s) on the curve left before the robot next decides.
    clock: Vec<f64>,
    /// The destination of a robot on its way to another piece; NaN when it is not.
    to_x: Vec<f64>,
    to_y: Vec<f64>,
    /// Time (s) left for that trip before the robot gives up and descends where it is.
    left: Vec<f64>,
    /// The draws of the decisions, apart from the trap escape's so that either stream is
    /// the same whether or not the other is in use.
    rng: ChaCha8Rng,
    /// A broadcast since the robots last started their clocks.
    pending: bool,
}

impl BalanceState {
    fn new(robots: usize, seed: u64) -> Self {
        Self {
            clock: vec![0.0; robots],
            to_x: vec![f64::NAN; robots],
            to_y: vec![f64::NAN; robots],
            left: vec![0.0; robots],
            rng: ChaCha8Rng::seed_from_u64(seed ^ BALANCE_STREAM),
            pending: true,
        }
    }

    fn resize(&mut self, robots: usize) {
        self.clock.resize(robots, 0.0);
        self.to_x.resize(robots, f64::NAN);
        self.to_y.resize(robots, f64::NAN);
        self.left.resize(robots, 0.0);
    }

    fn len_is(&self, n: usize) -> bool {
        [&self.clock, &self.to_x, &self.to_y, &self.left]
            .iter()
            .all(|v| v.len() == n)
    }
}

/// Mixed into the seed for the balancing draws' stream.
const BALANCE_STREAM: u64 = 0x6261_6c61_6e63_6521;

const STATE_TAG: [u8; 4] = *b"ISCT";
const STATE_FORMAT: u32 = 4;

impl SwarmController {
    /// A controller for `robots` slots (all active), sensing up to `max_neighbours` each,
    /// switching among the functions of `library` (at least one), starting on entry 0.
    pub fn new(
        robots: usize,
        max_neighbours: usize,
        params: ControllerParams,
        library: Vec<LibraryEntry>,
    ) -> Result<Self, ComponentError> {
        params.validate()?;
        // Before anything sized by the counts is allocated. No robots is fine: the controller
        // grows with its plant.
        if robots > 0 {
            crate::limits::check_robots("robots", robots).map_err(|message| {
                ComponentError::InvalidParameter {
                    field: "robots",
                    message,
                }
            })?;
        }
        crate::limits::check_neighbours("max_neighbours", max_neighbours, robots).map_err(
            |message| ComponentError::InvalidParameter {
                field: "max_neighbours",
                message,
            },
        )?;
        let footprint = crate::limits::Footprint {
            robots,
            neighbours: max_neighbours,
            ..Default::default()
        };
        crate::limits::check_memory("the controller", &footprint).map_err(|message| {
            ComponentError::InvalidParameter {
                field: "robots",
                message,
            }
        })?;
        if library.is_empty() {
            return Err(ComponentError::InvalidParameter {
                field: "library",
                message: "the controller needs at least one function".into(),
            });
        }
        let (table, bindings) = build_table(robots, max_neighbours, &params);
        let function = library[0].function.clone();
        Ok(Self {
            params,
            initial_params: params,
            shape: 0,
            transform: Similarity::IDENTITY,
            custom: None,
            function,
            library,
            inputs: SensorFrame::new(robots, max_neighbours),
            outputs: ControlOutput::new(robots),
            escape_timer: vec![0.0; robots],
            escape_x: vec![0.0; robots],
            escape_y: vec![0.0; robots],
            jam_ref: vec![-1.0; robots],
            jam_age: vec![0.0; robots],
            jam_slide: vec![0.0; robots],
            rng: ChaCha8Rng::seed_from_u64(params.seed),
            balance: BalanceState::new(robots, params.seed),
            pieces: None,
            spacing: vec![f64::NAN; robots],
            time: 0.0,
            table,
            bindings,
            gx: vec![0.0; robots],
            gy: vec![0.0; robots],
            deferred: vec![false; robots],
            memo: FieldMemo::default(),
        })
    }

    /// Number of robot slots.
    pub fn robots(&self) -> usize {
        self.inputs.len()
    }

    /// Current parameters.
    pub fn params(&self) -> &ControllerParams {
        &self.params
    }

    /// Replaces the parameters (a broadcast of new gains), validating them first.
    pub fn set_params(&mut self, p: ControllerParams) -> Result<(), ComponentError> {
        p.validate()?;
        if p.robot != self.params.robot || p.seed != self.params.seed {
            return Err(ComponentError::InvalidParameter {
                field: "robot",
                message: "the robot kind and seed are fixed at instantiation".into(),
            });
        }
        if p.balance.enabled && !self.params.balance.enabled {
            self.balance.pending = true;
        }
        self.params = p;
        Ok(())
    }

    /// The shape library.
    pub fn library(&self) -> &[LibraryEntry] {
        &self.library
    }

    /// Adds `entry` to the library (a function broadcast to the robots for the first time);
    /// returns its index. Nothing else changes: the robots descend it once selected.
    pub fn add_shape(&mut self, entry: LibraryEntry) -> i64 {
        self.library.push(entry);
        self.library.len() as i64 - 1
    }

    /// Index of the selected library shape (−1 while a custom function is broadcast).
    pub fn shape_index(&self) -> i64 {
        if self.custom.is_some() {
            -1
        } else {
            self.shape
        }
    }

    /// The formation transform.
    pub fn transform(&self) -> Similarity {
        self.transform
    }

    /// The function the robots currently descend (library shape or custom, transformed).
    pub fn function(&self) -> &ImplicitFunction {
        &self.function
    }

    /// The current function's value and gradient at `xs, ys` (as
    /// [`ImplicitFunction::eval_batch_par`]), remembered until the function changes: the next
    /// [`Self::step`] takes them for robots whose inputs are exactly these positions instead of
    /// evaluating the field again (a run's metrics evaluate it at the true poses, which the
    /// controller senses next when the plant reports truth).
    ///
    /// # Panics
    /// If the slices differ in length (a programming error, as in `eval_batch`).
    pub fn eval_field(
        &mut self,
        xs: &[f64],
        ys: &[f64],
        f: &mut [f64],
        gx: &mut [f64],
        gy: &mut [f64],
    ) {
        self.function.eval_batch_par(xs, ys, f, gx, gy);
        let m = &mut self.memo;
        for (to, from) in [
            (&mut m.x, xs),
            (&mut m.y, ys),
            (&mut m.f, &*f),
            (&mut m.gx, &*gx),
            (&mut m.gy, &*gy),
        ] {
            to.clear();
            to.extend_from_slice(from);
        }
    }

    /// Simulated time (s) reached by the steps so far.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Switches to library shape `index` under `transform` (a broadcast of new parameters).
    pub fn select(&mut self, index: i64, transform: Similarity) -> Result<(), ComponentError> {
        if index < 0 || index as usize >= self.library.len() {
            return Err(ComponentError::InvalidValue {
                name: "shape".into(),
                message: format!("{index} is not a shape index (0..{})", self.library.len()),
            });
        }
        if !transform.is_valid() {
            return Err(ComponentError::InvalidValue {
                name: "transform".into(),
                message: format!("{transform:?} must be finite with scale > 0"),
            });
        }
        self.shape = index;
        self.transform = transform;
        self.custom = None;
        self.broadcast();
        Ok(())
    }

    /// Broadcasts an arbitrary function (in the shape frame; the transform still applies).
    pub fn set_function(&mut self, f: ImplicitFunction) {
        self.custom = Some(f);
        self.broadcast();
    }

    /// A new function broadcast: the descended function, and new jam windows (progress
    /// towards the old curve says nothing about the new one).
    fn broadcast(&mut self) {
        self.jam_ref.fill(-1.0);
        self.balance.pending = true;
        self.refresh_function();
    }

    fn refresh_function(&mut self) {
        self.memo.clear();
        self.pieces = None;
        let base = self
            .custom
            .as_ref()
            .unwrap_or(&self.library[self.shape as usize].function);
        self.function = if self.transform == Similarity::IDENTITY {
            base.clone()
        } else {
            base.transformed(&self.transform)
        };
    }

    /// Computes every active robot's command from [`Self::inputs`] into [`Self::outputs`].
    ///
    /// Fails only on a non-positive or non-finite `dt` or a non-finite input of an active
    /// robot (naming it); allocates nothing.
    pub fn step(&mut self, dt: f64) -> Result<(), ComponentError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(ComponentError::InvalidStep(format!(
                "dt = {dt} must be finite and > 0"
            )));
        }
        let n = self.inputs.len();
        let fr = &self.inputs;
        let poses = [
            ("x", &fr.x),
            ("y", &fr.y),
            ("theta", &fr.theta),
            ("vx", &fr.vx),
            ("vy", &fr.vy),
            ("omega", &fr.omega),
        ];
        if let Some((name, i, v)) = first_non_finite(&poses, &fr.active) {
            return Err(ComponentError::InvalidValue {
                name: format!("{name}[{i}]"),
                message: format!("{v} is not finite"),
            });
        }
        let p = self.params;
        let pieces = self.balance_pieces();
        let bal = p.balance;
        let balancing = pieces.is_some();
        if balancing && self.balance.pending {
            // Clocks started at random within a period, so that a piece's robots decide one
            // after another and each sees what the departures before it left.
            let b = &mut self.balance;
            for i in 0..n {
                b.clock[i] = bal.settle + bal.period * b.rng.random::<f64>();
                (b.to_x[i], b.to_y[i]) = (f64::NAN, f64::NAN);
            }
            b.pending = false;
        }
        self.spacing.resize(n, f64::NAN);
        let out = &mut self.outputs;
        let fr = &self.inputs;
        let k = fr.max_neighbours;
        let function = &self.function;
        let memo = &self.memo;
        let trap = p.trap;
        self.deferred.resize(n, false);
        // Two passes, so the per-robot work runs on every core while the trap escape's random
        // draws stay in robot order (one shared seeded stream): the result is bit for bit that
        // of one serial loop, for any number of threads.
        // Pass 1 (parallel): the field on the chunk (while its positions are in cache), then
        // descent, repulsion and the robot model's command. A robot the trap logic must see
        // (an escape under way, or a plateau of f away from the curve that starts one) is left
        // with its wanted acceleration in ax, ay and marked `deferred` for pass 2; for every
        // other robot the trap logic would change nothing, so its command is final here.
        {
            let ax = DisjointSlice::new(&mut out.ax);
            let ay = DisjointSlice::new(&mut out.ay);
            let gnorm = DisjointSlice::new(&mut out.grad_norm);
            let fv = DisjointSlice::new(&mut out.f);
            let vo = DisjointSlice::new(&mut out.v);
            let wo = DisjointSlice::new(&mut out.omega);
            let wl = DisjointSlice::new(&mut out.wheel_left);
            let wr = DisjointSlice::new(&mut out.wheel_right);
            let trapped = DisjointSlice::new(&mut out.trapped);
            let timer = DisjointSlice::new(&mut self.escape_timer);
            let jref = DisjointSlice::new(&mut self.jam_ref);
            let jage = DisjointSlice::new(&mut self.jam_age);
            let jslide = DisjointSlice::new(&mut self.jam_slide);
            let deferred = DisjointSlice::new(&mut self.deferred);
            let gxs = DisjointSlice::new(&mut self.gx);
            let gys = DisjointSlice::new(&mut self.gy);
            let bclock = DisjointSlice::new(&mut self.balance.clock);
            let btx = DisjointSlice::new(&mut self.balance.to_x);
            let bty = DisjointSlice::new(&mut self.balance.to_y);
            let bleft = DisjointSlice::new(&mut self.balance.left);
            let bspacing = DisjointSlice::new(&mut self.spacing);
            for_each_chunk(n, |r| {
                let (at, len) = (r.start, r.len());
                // SAFETY: chunks are disjoint index ranges.
                let (ax, ay, gnorm, fv, gxs, gys, vo, wo, wl, wr, trapped, timer, deferred) = unsafe {
                    (
                        ax.range_mut(at, len),
                        ay.range_mut(at, len),
                        gnorm.range_mut(at, len),
                        fv.range_mut(at, len),
                        gxs.range_mut(at, len),
                        gys.range_mut(at, len),
                        vo.range_mut(at, len),
                        wo.range_mut(at, len),
                        wl.range_mut(at, len),
                        wr.range_mut(at, len),
                        trapped.range_mut(at, len),
                        timer.range_mut(at, len),
                        deferred.range_mut(at, len),
                    )
                };
                // SAFETY: as above.
                let (jref, jage, jslide) = unsafe {
                    (
                        jref.range_mut(at, len),
                        jage.range_mut(at, len),
                        jslide.range_mut(at, len),
                    )
                };
                // SAFETY: as above.
                let (bclock, btx, bty, bleft, bspacing) = unsafe {
                    (
                        bclock.range_mut(at, len),
                        btx.range_mut(at, len),
                        bty.range_mut(at, len),
                        bleft.range_mut(at, len),
                        bspacing.range_mut(at, len),
                    )
                };
                let (xs, ys) = (&fr.x[r.clone()], &fr.y[r.clone()]);
                match memo.get(r.clone(), xs, ys) {
                    Some((mf, mgx, mgy)) => {
                        fv.copy_from_slice(mf);
                        gxs.copy_from_slice(mgx);
                        gys.copy_from_slice(mgy);
                    }
                    None => function.eval_batch(xs, ys, fv, gxs, gys),
                }
                for (o, i) in r.enumerate() {
                    if !fr.active[i] {
                        (ax[o], ay[o], gnorm[o], fv[o]) = (0.0, 0.0, 0.0, 0.0);
                        (vo[o], wo[o], wl[o], wr[o]) = (0.0, 0.0, 0.0, 0.0);
                        (timer[o], trapped[o], deferred[o]) = (0.0, false, false);
                        (jref[o], jage[o], jslide[o]) = (-1.0, 0.0, 0.0);
                        if balancing {
                            (btx[o], bty[o], bclock[o]) = (f64::NAN, f64::NAN, bal.settle);
                            bspacing[o] = f64::NAN;
                        }
                        continue;
                    }
                    let f = fv[o];
                    let (gx, gy) = (gxs[o], gys[o]);
                    // No overflow to guard against (|∇f| of a fitted shape is of order 1),
                    // so the plain root rather than libm's slower `hypot`.
                    let gn = gx.mul_add(gx, gy * gy).sqrt();
                    gnorm[o] = gn;
                    let here = (fr.x[i], fr.y[i]);
                    let mut travelling = balancing && !btx[o].is_nan();
                    if travelling {
                        bleft[o] -= dt;
                        let to = (btx[o], bty[o]);
                        if (to.0 - here.0).hypot(to.1 - here.1) < bal.arrival || bleft[o] <= 0.0 {
                            // Arrived (or given up): the function's descent takes over.
                            (btx[o], bty[o], bclock[o]) = (f64::NAN, f64::NAN, bal.settle);
                            travelling = false;
                        }
                    }
                    let (mut dax, mut day) = if travelling {
                        balance::towards(bal.acceleration, here, (btx[o], bty[o]))
                    } else {
                        control::descent(p.k, f, gx, gy)
                    };
                    // Point masses sense in the world frame (θ = 0): skip the libm call
                    // (sin ±0 = ±0 and cos ±0 = 1 exactly, so the pair is sin_cos's own).
                    let th = fr.theta[i];
                    let sc = if th == 0.0 { (th, 1.0) } else { th.sin_cos() };
                    let (s, c) = if th == 0.0 { (0.0, 1.0) } else { sc };
                    let cnt = (fr.neighbour_count[i] as usize).min(k);
                    let nb = (0..cnt).map(|j| {
                        let (dx, dy) = (fr.neighbour_dx[i * k + j], fr.neighbour_dy[i * k + j]);
                        (c * dx - s * dy, s * dx + c * dy)
                    });
                    let (rx, ry) = control::repulsion(&p.repulsion, f, (gx, gy), nb.clone());
                    dax += rx;
                    day += ry;
                    if balancing {
                        bspacing[o] = f64::NAN;
                        if !travelling {
                            if f.abs() < bal.band {
                                bclock[o] -= dt;
                            }
                            if bclock[o] <= 0.0 {
                                let value_at =
                                    |wx: f64, wy: f64| function.value(here.0 + wx, here.1 + wy);
                                bspacing[o] = balance::spacing_on_curve(
                                    bal.band,
                                    (gx, gy),
                                    nb.clone(),
                                    value_at,
                                );
                                bclock[o] = bal.period;
                            }
                        }
                    }
                    if p.jam.enabled && p.repulsion.enabled && !travelling {
                        let st = control::JamState {
                            reference: &mut jref[o],
                            age: &mut jage[o],
                            slide: &mut jslide[o],
                        };
                        let (sx, sy) = control::jam(&p.jam, st, f, (gx, gy), nb, dt);
                        dax += sx;
                        day += sy;
                    } else {
                        (jref[o], jage[o], jslide[o]) = (-1.0, 0.0, 0.0);
                    }
                    if travelling {
                        timer[o] = 0.0;
                    }
                    let watched = trap.enabled
                        && !travelling
                        && (timer[o] > 0.0
                            || (gn < trap.gradient_threshold && f.abs() > trap.value_threshold));
                    deferred[o] = watched;
                    if watched {
                        (ax[o], ay[o]) = (dax, day);
                        continue;
                    }
                    if !trap.enabled {
                        timer[o] = 0.0;
                    }
                    trapped[o] = false;
                    let c = command(&p, fr, i, (dax, day), sc, dt);
                    (ax[o], ay[o], vo[o], wo[o], wl[o], wr[o]) = c;
                }
            });
        }
        // Pass 2 (serial, robot order): trap escape (§IV) for the deferred robots, then their
        // command.
        for i in 0..n {
            if !self.deferred[i] {
                continue;
            }
            let (f, gn) = (out.f[i], out.grad_norm[i]);
            if self.escape_timer[i] <= 0.0
                && gn < trap.gradient_threshold
                && f.abs() > trap.value_threshold
            {
                let a: f64 = self.rng.random_range(0.0..std::f64::consts::TAU);
                self.escape_x[i] = a.cos();
                self.escape_y[i] = a.sin();
                self.escape_timer[i] = trap.escape_duration;
            }
            if self.escape_timer[i] > 0.0 {
                out.ax[i] += trap.escape_acceleration * self.escape_x[i];
                out.ay[i] += trap.escape_acceleration * self.escape_y[i];
                self.escape_timer[i] -= dt;
            }
            out.trapped[i] = self.escape_timer[i] > 0.0;
            let th = fr.theta[i];
            let sc = if th == 0.0 { (th, 1.0) } else { th.sin_cos() };
            let c = command(&p, fr, i, (out.ax[i], out.ay[i]), sc, dt);
            (out.ax[i], out.ay[i], out.v[i], out.omega[i]) = (c.0, c.1, c.2, c.3);
            (out.wheel_left[i], out.wheel_right[i]) = (c.4, c.5);
        }
        // Finite inputs can still overflow (a gain, a position or a transform near f64::MAX):
        // an error naming the robot, never a command no plant can follow.
        let commands = [
            ("ax", &out.ax),
            ("ay", &out.ay),
            ("v", &out.v),
            ("omega", &out.omega),
            ("wheel_left", &out.wheel_left),
            ("wheel_right", &out.wheel_right),
            ("f", &out.f),
        ];
        if let Some((name, i, v)) = first_non_finite(&commands, &fr.active) {
            let t = &self.transform;
            return Err(ComponentError::InvalidValue {
                name: format!("{name}[{i}]"),
                message: format!(
                    "the output is {v} from finite inputs (x[{i}] = {:e}, y[{i}] = {:e}, \
                     vx[{i}] = {:e}, vy[{i}] = {:e}) with k = {:e}, transform (x {:e}, \
                     y {:e}, scale {:e}): a value too large for the field or the gains",
                    fr.x[i], fr.y[i], fr.vx[i], fr.vy[i], p.k, t.tx, t.ty, t.scale
                ),
            });
        }
        if let Some(pieces) = pieces {
            self.decide_balance(&pieces);
        }
        self.time += dt;
        Ok(())
    }

    /// The pieces to balance across when balancing is on and the function has several.
    fn balance_pieces(&mut self) -> Option<std::sync::Arc<Pieces>> {
        if !self.params.balance.enabled {
            return None;
        }
        let pieces = self
            .pieces
            .get_or_insert_with(|| std::sync::Arc::new(Pieces::of(&self.function)));
        (pieces.len() >= 2).then(|| pieces.clone())
    }

    /// The decisions of the robots whose clock ran out this step, in robot order (one seeded
    /// stream, so the same for any number of threads): leave for another piece or stay.
    fn decide_balance(&mut self, pieces: &Pieces) {
        let fr = &self.inputs;
        let active = fr.active.iter().filter(|a| **a).count();
        if active == 0 {
            return;
        }
        let even = pieces.total_length() / active as f64;
        let bal = self.params.balance;
        let b = &mut self.balance;
        for (i, s) in self.spacing.iter().enumerate() {
            if s.is_nan() {
                continue;
            }
            let leave = balance::leave_probability(&bal, *s, even);
            if leave <= 0.0 || b.rng.random::<f64>() >= leave {
                continue;
            }
            let (u_piece, u_along) = (b.rng.random::<f64>(), b.rng.random::<f64>());
            let (x, y) = (fr.x[i], fr.y[i]);
            if let Some((tx, ty)) = pieces.destination(x, y, u_piece, u_along) {
                (b.to_x[i], b.to_y[i]) = (tx, ty);
                // Time enough at half the top speed, then the descent takes over wherever
                // the robot is (a destination it cannot reach through a crowd).
                let d = (tx - x).hypot(ty - y);
                b.left[i] = d / (0.5 * self.params.limits.speed) + bal.settle;
                self.jam_ref[i] = -1.0;
            }
        }
    }

    /// Changes the number of robot slots (a Rust-API convenience; FMI and the variable table
    /// keep a fixed size and use the `active` flags instead). New slots are inactive.
    pub fn resize(&mut self, robots: usize) {
        self.inputs.resize(robots);
        self.outputs.resize(robots);
        self.escape_timer.resize(robots, 0.0);
        self.escape_x.resize(robots, 0.0);
        self.escape_y.resize(robots, 0.0);
        self.jam_ref.resize(robots, -1.0);
        self.jam_age.resize(robots, 0.0);
        self.jam_slide.resize(robots, 0.0);
        self.balance.resize(robots);
        self.spacing.resize(robots, f64::NAN);
        self.gx.resize(robots, 0.0);
        self.gy.resize(robots, 0.0);
        self.deferred.resize(robots, false);
        let (table, bindings) = build_table(robots, self.inputs.max_neighbours, &self.params);
        self.table = table;
        self.bindings = bindings;
    }

    /// The controller's own buffer behind real array variable `vr` (an input such as `x` or
    /// `neighbour_dx`, or an output such as `ax`), for zero-copy access. The buffers keep
    /// their address for the controller's life unless [`Self::resize`] changes the robot
    /// count (reset and restore copy in place). Scalars and non-real variables are an error.
    pub fn real_buffer(&self, vr: u32) -> Result<&[f64], ComponentError> {
        let (idx, b) = self.binding(vr)?;
        Ok(match b {
            Binding::InReal(i) => &in_real(&self.inputs, i)[..],
            Binding::NeighbourDx => &self.inputs.neighbour_dx,
            Binding::NeighbourDy => &self.inputs.neighbour_dy,
            Binding::OutReal(i) => &out_real(&self.outputs, i)[..],
            _ => return Err(self.no_buffer(idx)),
        })
    }

    /// [`Self::real_buffer`] for writing: real array inputs only. Values written here skip
    /// `set_real`'s checks; [`Self::step`] still rejects a non-finite pose of an active robot.
    pub fn real_buffer_mut(&mut self, vr: u32) -> Result<&mut [f64], ComponentError> {
        let (idx, b) = self.binding(vr)?;
        Ok(match b {
            Binding::InReal(i) => &mut in_real_mut(&mut self.inputs, i)[..],
            Binding::NeighbourDx => &mut self.inputs.neighbour_dx,
            Binding::NeighbourDy => &mut self.inputs.neighbour_dy,
            Binding::OutReal(_) => return Err(self.not_settable(idx)),
            _ => return Err(self.no_buffer(idx)),
        })
    }

    /// The buffer of any array input or output, of its own element type: [`Self::real_buffer`]
    /// for the real arrays, and `active`, `trapped` (flags) and `neighbour_count` (`u32`, the
    /// component's integer values). Same lifetime rules as [`Self::real_buffer`]; scalars are
    /// an error.
    pub fn array_buffer(&self, vr: u32) -> Result<ArrayBuffer<'_>, ComponentError> {
        let (idx, b) = self.binding(vr)?;
        Ok(match b {
            Binding::Active => ArrayBuffer::Flags(&self.inputs.active),
            Binding::Trapped => ArrayBuffer::Flags(&self.outputs.trapped),
            Binding::NeighbourCount => ArrayBuffer::Counts(&self.inputs.neighbour_count),
            Binding::InReal(_)
            | Binding::NeighbourDx
            | Binding::NeighbourDy
            | Binding::OutReal(_) => ArrayBuffer::Real(self.real_buffer(vr)?),
            _ => return Err(self.no_buffer(idx)),
        })
    }

    fn no_buffer(&self, idx: usize) -> ComponentError {
        let v = &self.table.variables()[idx];
        ComponentError::InvalidValue {
            name: v.name.clone(),
            message: if v.is_array() {
                "has no real array buffer (read it with get or get_into)".into()
            } else {
                "is a scalar, not an array with a buffer".into()
            },
        }
    }

    fn binding(&self, vr: u32) -> Result<(usize, Binding), ComponentError> {
        let i = self.table.index_of(vr)?;
        Ok((i, self.bindings[i]))
    }

    fn not_settable(&self, idx: usize) -> ComponentError {
        let v = &self.table.variables()[idx];
        ComponentError::NotSettable {
            name: v.name.clone(),
            causality: v.causality.as_str(),
        }
    }
}

/// A controller array's own buffer, of its element type ([`SwarmController::array_buffer`]).
#[derive(Debug, Clone, Copy)]
pub enum ArrayBuffer<'a> {
    /// A real array (`x`, `neighbour_dx`, `ax`, …).
    Real(&'a [f64]),
    /// Flags per robot (`active`, `trapped`).
    Flags(&'a [bool]),
    /// Counts per robot (`neighbour_count`), at most `max_neighbours` each where they are
    /// read.
    Counts(&'a [u32]),
}

/// The first non-finite value of an active robot, as (array name, robot, value): the first
/// robot in index order, then its first array in the order given. A vectorisable scan runs
/// first; the search that names the culprit only when it finds one.
fn first_non_finite<'a>(
    arrays: &[(&'a str, &Vec<f64>)],
    active: &[bool],
) -> Option<(&'a str, usize, f64)> {
    let any_bad = |v: &[f64]| v.iter().zip(active).any(|(x, &a)| a & !x.is_finite());
    if !arrays.iter().any(|(_, v)| any_bad(v)) {
        return None;
    }
    (0..active.len()).find_map(|i| {
        arrays
            .iter()
            .find(|(_, v)| active[i] & !v[i].is_finite())
            .map(|(name, v)| (*name, i, v[i]))
    })
}

fn build_table(n: usize, k: usize, p: &ControllerParams) -> (VariableTable, Vec<Binding>) {
    use Causality::*;
    use ValueType::*;
    use Variability::*;
    let mut b = TableBuilder::new();
    let mut bind = Vec::new();
    let robots = [(n, "robots")];
    let nk = [(n, "robots"), (k, "max_neighbours")];
    b.add(
        "robots",
        StructuralParameter,
        Fixed,
        Integer,
        None,
        n as f64,
        "number of robot slots",
        &[],
    );
    bind.push(Binding::Robots);
    b.add(
        "max_neighbours",
        StructuralParameter,
        Fixed,
        Integer,
        None,
        k as f64,
        "neighbours sensed per robot (K)",
        &[],
    );
    bind.push(Binding::MaxNeighbours);
    let kind = match p.robot {
        RobotKind::PointMass => 0.0,
        RobotKind::Unicycle => 1.0,
    };
    b.add(
        "robot_kind",
        Parameter,
        Fixed,
        Integer,
        None,
        kind,
        "0 = point mass, 1 = unicycle (ER1)",
        &[],
    );
    bind.push(Binding::RobotKindVar);
    b.add(
        "seed",
        Parameter,
        Fixed,
        Integer,
        None,
        p.seed as f64,
        "seed of the escape RNG",
        &[],
    );
    bind.push(Binding::Seed);
    let mut pc = *p;
    add_tunables(&mut b, &mut bind, &mut pc, REAL_PARAMS, BOOL_PARAMS, (0, 0));
    b.add(
        "shape",
        Input,
        Discrete,
        Integer,
        None,
        0.0,
        "index of the broadcast shape in the library",
        &[],
    );
    bind.push(Binding::Shape);
    for (i, (name, unit, desc, start)) in TRANSFORM.iter().enumerate() {
        b.add(name, Input, Discrete, Real, Some(unit), *start, desc, &[]);
        bind.push(Binding::Transform(i));
    }
    b.add(
        "active",
        Input,
        Discrete,
        Boolean,
        None,
        1.0,
        "whether the slot holds a robot",
        &robots,
    );
    bind.push(Binding::Active);
    for (i, (name, unit, desc)) in IN_REALS.iter().enumerate() {
        b.add(
            name,
            Input,
            Continuous,
            Real,
            Some(unit),
            0.0,
            desc,
            &robots,
        );
        bind.push(Binding::InReal(i));
    }
    b.add(
        "neighbour_count",
        Input,
        Discrete,
        Integer,
        None,
        0.0,
        "neighbours sensed within R",
        &robots,
    );
    bind.push(Binding::NeighbourCount);
    b.add(
        "neighbour_dx",
        Input,
        Continuous,
        Real,
        Some("m"),
        0.0,
        "sensed neighbour offset, robot frame x, nearest first",
        &nk,
    );
    bind.push(Binding::NeighbourDx);
    b.add(
        "neighbour_dy",
        Input,
        Continuous,
        Real,
        Some("m"),
        0.0,
        "sensed neighbour offset, robot frame y",
        &nk,
    );
    bind.push(Binding::NeighbourDy);
    for (i, (name, unit, desc)) in OUT_REALS.iter().enumerate() {
        b.add(
            name,
            Output,
            Continuous,
            Real,
            Some(unit),
            0.0,
            desc,
            &robots,
        );
        bind.push(Binding::OutReal(i));
    }
    b.add(
        "trapped",
        Output,
        Discrete,
        Boolean,
        None,
        0.0,
        "trapped on a plateau and escaping",
        &robots,
    );
    bind.push(Binding::Trapped);
    let first = (REAL_PARAMS.len(), BOOL_PARAMS.len());
    add_tunables(
        &mut b,
        &mut bind,
        &mut pc,
        BALANCE_REALS,
        BALANCE_FLAGS,
        first,
    );
    (b.build(), bind)
}

/// Adds `reals` and `flags` as tunable parameters starting at `p`'s values, bound to the real
/// and flag parameters numbered from `first` ([`real_param`], [`flag_param`]).
fn add_tunables(
    b: &mut TableBuilder,
    bind: &mut Vec<Binding>,
    p: &mut ControllerParams,
    reals: &[(&str, &str, &str, ParamAccess)],
    flags: &[(&str, &str, FlagAccess)],
    first: (usize, usize),
) {
    use Causality::Parameter;
    use Variability::Tunable;
    for (j, (name, unit, desc, acc)) in reals.iter().enumerate() {
        let start = *acc(p);
        b.add(
            name,
            Parameter,
            Tunable,
            ValueType::Real,
            Some(unit),
            start,
            desc,
            &[],
        );
        bind.push(Binding::Real(first.0 + j));
    }
    for (j, (name, desc, acc)) in flags.iter().enumerate() {
        let v = if *acc(p) { 1.0 } else { 0.0 };
        b.add(
            name,
            Parameter,
            Tunable,
            ValueType::Boolean,
            None,
            v,
            desc,
            &[],
        );
        bind.push(Binding::Flag(first.1 + j));
    }
}

fn in_real(f: &SensorFrame, i: usize) -> &Vec<f64> {
    [&f.x, &f.y, &f.theta, &f.vx, &f.vy, &f.omega][i]
}

fn in_real_mut(f: &mut SensorFrame, i: usize) -> &mut Vec<f64> {
    match i {
        0 => &mut f.x,
        1 => &mut f.y,
        2 => &mut f.theta,
        3 => &mut f.vx,
        4 => &mut f.vy,
        _ => &mut f.omega,
    }
}

fn out_real(o: &ControlOutput, i: usize) -> &Vec<f64> {
    [
        &o.ax,
        &o.ay,
        &o.v,
        &o.omega,
        &o.wheel_left,
        &o.wheel_right,
        &o.f,
        &o.grad_norm,
    ][i]
}

fn transform_field(t: &mut Similarity, i: usize) -> &mut f64 {
    match i {
        0 => &mut t.tx,
        1 => &mut t.ty,
        2 => &mut t.rotation,
        _ => &mut t.scale,
    }
}

impl Component for SwarmController {
    fn table(&self) -> &VariableTable {
        &self.table
    }

    fn get_real(&self, vr: u32, start: usize, out: &mut [f64]) -> Result<(), ComponentError> {
        let (idx, b) = self.binding(vr)?;
        check_access(
            &self.table.variables()[idx],
            ValueType::Real,
            start,
            out.len(),
        )?;
        let end = start + out.len();
        match b {
            Binding::Real(i) => {
                let mut p = self.params;
                out[0] = *(real_param(i).3)(&mut p);
            }
            Binding::Transform(i) => {
                let mut t = self.transform;
                out[0] = *transform_field(&mut t, i);
            }
            Binding::InReal(i) => out.copy_from_slice(&in_real(&self.inputs, i)[start..end]),
            Binding::NeighbourDx => out.copy_from_slice(&self.inputs.neighbour_dx[start..end]),
            Binding::NeighbourDy => out.copy_from_slice(&self.inputs.neighbour_dy[start..end]),
            Binding::OutReal(i) => out.copy_from_slice(&out_real(&self.outputs, i)[start..end]),
            _ => unreachable!("check_access guarantees a real variable"),
        }
        Ok(())
    }

    fn set_real(&mut self, vr: u32, start: usize, values: &[f64]) -> Result<(), ComponentError> {
        let (idx, b) = self.binding(vr)?;
        check_access(
            &self.table.variables()[idx],
            ValueType::Real,
            start,
            values.len(),
        )?;
        let name = &self.table.variables()[idx].name;
        if let Some(j) = values.iter().position(|v| !v.is_finite())
            && !matches!(b, Binding::Real(_))
        {
            return Err(ComponentError::InvalidValue {
                name: format!("{name}[{}]", start + j),
                message: format!("{} is not finite", values[j]),
            });
        }
        let end = start + values.len();
        match b {
            Binding::Real(i) => {
                let mut p = self.params;
                *(real_param(i).3)(&mut p) = values[0];
                self.set_params(p)?;
            }
            Binding::Transform(i) => {
                let mut t = self.transform;
                *transform_field(&mut t, i) = values[0];
                if !t.is_valid() {
                    return Err(ComponentError::InvalidValue {
                        name: name.clone(),
                        message: format!(
                            "{} gives an invalid transform (scale must be > 0)",
                            values[0]
                        ),
                    });
                }
                self.transform = t;
                self.broadcast();
            }
            Binding::InReal(i) => {
                in_real_mut(&mut self.inputs, i)[start..end].copy_from_slice(values)
            }
            Binding::NeighbourDx => self.inputs.neighbour_dx[start..end].copy_from_slice(values),
            Binding::NeighbourDy => self.inputs.neighbour_dy[start..end].copy_from_slice(values),
            _ => return Err(self.not_settable(idx)),
        }
        Ok(())
    }

    fn get_integer(&self, vr: u32, start: usize, out: &mut [i64]) -> Result<(), ComponentError> {
        let (idx, b) = self.binding(vr)?;
        check_access(
            &self.table.variables()[idx],
            ValueType::Integer,
            start,
            out.len(),
        )?;
        match b {
            Binding::Robots => out[0] = self.inputs.len() as i64,
            Binding::MaxNeighbours => out[0] = self.inputs.max_neighbours as i64,
            Binding::RobotKindVar => {
                out[0] = matches!(self.params.robot, RobotKind::Unicycle) as i64
            }
            Binding::Seed => out[0] = self.params.seed as i64,
            Binding::Shape => out[0] = self.shape_index(),
            Binding::NeighbourCount => {
                for (o, c) in out.iter_mut().zip(&self.inputs.neighbour_count[start..]) {
                    *o = *c as i64;
                }
            }
            _ => unreachable!("check_access guarantees an integer variable"),
        }
        Ok(())
    }

    fn set_integer(&mut self, vr: u32, start: usize, values: &[i64]) -> Result<(), ComponentError> {
        let (idx, b) = self.binding(vr)?;
        check_access(
            &self.table.variables()[idx],
            ValueType::Integer,
            start,
            values.len(),
        )?;
        match b {
            Binding::Shape => self.select(values[0], self.transform)?,
            Binding::NeighbourCount => {
                let k = self.inputs.max_neighbours as i64;
                if let Some(j) = values.iter().position(|&c| c < 0 || c > k) {
                    return Err(ComponentError::InvalidValue {
                        name: format!("neighbour_count[{}]", start + j),
                        message: format!("{} is outside 0..={k}", values[j]),
                    });
                }
                for (d, &c) in self.inputs.neighbour_count[start..].iter_mut().zip(values) {
                    *d = c as u32;
                }
            }
            _ => return Err(self.not_settable(idx)),
        }
        Ok(())
    }

    fn get_boolean(&self, vr: u32, start: usize, out: &mut [bool]) -> Result<(), ComponentError> {
        let (idx, b) = self.binding(vr)?;
        check_access(
            &self.table.variables()[idx],
            ValueType::Boolean,
            start,
            out.len(),
        )?;
        let end = start + out.len();
        match b {
            Binding::Flag(i) => {
                let mut p = self.params;
                out[0] = *(flag_param(i).2)(&mut p);
            }
            Binding::Active => out.copy_from_slice(&self.inputs.active[start..end]),
            Binding::Trapped => out.copy_from_slice(&self.outputs.trapped[start..end]),
            _ => unreachable!("check_access guarantees a boolean variable"),
        }
        Ok(())
    }

    fn set_boolean(
        &mut self,
        vr: u32,
        start: usize,
        values: &[bool],
    ) -> Result<(), ComponentError> {
        let (idx, b) = self.binding(vr)?;
        check_access(
            &self.table.variables()[idx],
            ValueType::Boolean,
            start,
            values.len(),
        )?;
        let end = start + values.len();
        match b {
            Binding::Flag(i) => {
                let mut p = self.params;
                *(flag_param(i).2)(&mut p) = values[0];
                self.set_params(p)?;
            }
            Binding::Active => self.inputs.active[start..end].copy_from_slice(values),
            _ => return Err(self.not_settable(idx)),
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, dt: f64) -> Result<(), ComponentError> {
        if !t.is_finite() {
            return Err(ComponentError::InvalidStep(format!(
                "t = {t} is not finite"
            )));
        }
        self.step(dt)?;
        self.time = t + dt;
        Ok(())
    }

    fn reset(&mut self) {
        let n = self.inputs.len();
        let k = self.inputs.max_neighbours;
        self.params = self.initial_params;
        self.shape = 0;
        self.transform = Similarity::IDENTITY;
        self.custom = None;
        self.refresh_function();
        // In place: the buffers (and any views of them) survive a reset.
        self.inputs.assign_from(&SensorFrame::new(n, k));
        self.outputs.assign_from(&ControlOutput::new(n));
        self.escape_timer.fill(0.0);
        self.escape_x.fill(0.0);
        self.escape_y.fill(0.0);
        self.jam_ref.fill(-1.0);
        self.jam_age.fill(0.0);
        self.jam_slide.fill(0.0);
        self.rng = ChaCha8Rng::seed_from_u64(self.params.seed);
        self.balance = BalanceState::new(n, self.params.seed);
        self.spacing.fill(f64::NAN);
        self.time = 0.0;
    }

    fn snapshot(&self) -> Vec<u8> {
        let s = ControllerState {
            params: self.params,
            shape: self.shape,
            transform: self.transform,
            custom: self.custom.clone(),
            inputs: self.inputs.clone(),
            outputs: self.outputs.clone(),
            escape_timer: self.escape_timer.clone(),
            escape_x: self.escape_x.clone(),
            escape_y: self.escape_y.clone(),
            jam_ref: self.jam_ref.clone(),
            jam_age: self.jam_age.clone(),
            jam_slide: self.jam_slide.clone(),
            rng: self.rng.clone(),
            balance: self.balance.clone(),
            time: self.time,
        };
        // Serialising plain data into a Vec cannot fail.
        let out = postcard::to_extend(&s, crate::sealed::begin(STATE_TAG, STATE_FORMAT))
            .expect("controller state is always serialisable");
        crate::sealed::finish(out)
    }

    fn restore(&mut self, bytes: &[u8]) -> Result<(), ComponentError> {
        let body = crate::sealed::open(STATE_TAG, STATE_FORMAT, "controller", bytes)
            .map_err(ComponentError::BadSnapshot)?;
        let s: ControllerState =
            postcard::from_bytes(body).map_err(|e| ComponentError::BadSnapshot(e.to_string()))?;
        let n = self.inputs.len();
        if s.inputs.len() != n
            || s.inputs.max_neighbours != self.inputs.max_neighbours
            || s.outputs.len() != n
            || s.escape_timer.len() != n
            || s.jam_ref.len() != n
            || s.jam_age.len() != n
            || s.jam_slide.len() != n
            || !s.balance.len_is(n)
        {
            return Err(ComponentError::BadSnapshot(format!(
                "snapshot has {} robots / {} neighbours, this controller {n} / {}",
                s.inputs.len(),
                s.inputs.max_neighbours,
                self.inputs.max_neighbours
            )));
        }
        if s.shape < 0 || s.shape as usize >= self.library.len() {
            return Err(ComponentError::BadSnapshot(format!(
                "shape index {} out of range",
                s.shape
            )));
        }
        s.params
            .validate()
            .map_err(|e| ComponentError::BadSnapshot(e.to_string()))?;
        self.params = s.params;
        self.shape = s.shape;
        self.transform = s.transform;
        self.custom = s.custom;
        // In place: the buffers (and any views of them) survive a restore.
        self.inputs.assign_from(&s.inputs);
        self.outputs.assign_from(&s.outputs);
        self.escape_timer = s.escape_timer;
        self.escape_x = s.escape_x;
        self.escape_y = s.escape_y;
        self.jam_ref = s.jam_ref;
        self.jam_age = s.jam_age;
        self.jam_slide = s.jam_slide;
        self.rng = s.rng;
        self.balance = s.balance;
        self.time = s.time;
        self.refresh_function();
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::FieldMemo;

    #[test]
    fn the_memo_answers_only_for_the_same_bits_over_the_whole_range() {
        let memo = FieldMemo {
            x: vec![0.0, 1.0, 2.0],
            y: vec![5.0, 6.0, 7.0],
            f: vec![10.0, 11.0, 12.0],
            gx: vec![20.0, 21.0, 22.0],
            gy: vec![30.0, 31.0, 32.0],
        };
        let got = memo.get(1..3, &[1.0, 2.0], &[6.0, 7.0]);
        assert_eq!(
            got,
            Some((&[11.0, 12.0][..], &[21.0, 22.0][..], &[31.0, 32.0][..]))
        );
        // −0 is not +0; one position off; a range past the memo; an empty memo.
        assert!(memo.get(0..1, &[-0.0], &[5.0]).is_none());
        assert!(memo.get(1..3, &[1.0, 2.0], &[6.0, 7.5]).is_none());
        assert!(memo.get(2..4, &[2.0, 3.0], &[7.0, 8.0]).is_none());
        assert!(FieldMemo::default().get(0..1, &[0.0], &[5.0]).is_none());
    }
}
