//! Scenario files (`models/scenarios/*.toml`): robots, arena, obstacles, gains, sensing,
//! odometry, rates, duration, seed and the schedule of functions.
//!
//! ```toml
//! name = "grasp"
//! seed = 1
//! duration = 150.0
//! [robots]
//! count = 55
//! model = "er1"                     # or "point-mass"
//! initial = { kind = "uniform", region = { min_x = -10.0, min_y = -10.0, max_x = 10.0, max_y = 10.0 }, min_separation = 0.6 }
//! [arena]
//! min_x = -12.0
//! min_y = -12.0
//! max_x = 12.0
//! max_y = 12.0
//! [rates]
//! physics_hz = 60.0
//! controller_hz = 10.0
//! [[schedule]]
//! at = 0.0
//! shape = "G"
//! [[schedule]]
//! at = 30.0
//! shape = "R"
//! transform = { tx = 1.0, rotation = 0.2 }
//! ```
//!
//! Every section but `robots` and `schedule` has defaults. Errors carry the file, line and
//! column of the offending value.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use toml::Spanned;

use crate::implicit::Similarity;
use crate::limits;
use crate::params::{ControllerParams, RobotKind};
use crate::pointmass::{Bounds, InitialDistribution, PointMassParams};

/// Shipped scenarios, embedded so they run from any directory.
pub const BUILTIN: &[(&str, &str)] = &[
    ("grasp", include_str!("../../models/scenarios/grasp.toml")),
    (
        "grasp_point_mass",
        include_str!("../../models/scenarios/grasp_point_mass.toml"),
    ),
    ("luiz", include_str!("../../models/scenarios/luiz.toml")),
    (
        "er1_split",
        include_str!("../../models/scenarios/er1_split.toml"),
    ),
];

/// A scenario error: where (origin, line, column when known) and what.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{origin}{}: {message}", location(*.line, *.column))]
pub struct ScenarioError {
    /// File path or `scenario '<name>'`.
    pub origin: String,
    /// 1-based line, if known.
    pub line: Option<usize>,
    /// 1-based column, if known.
    pub column: Option<usize>,
    /// What is wrong.
    pub message: String,
}

fn location(line: Option<usize>, col: Option<usize>) -> String {
    match (line, col) {
        (Some(l), Some(c)) => format!(":{l}:{c}"),
        (Some(l), None) => format!(":{l}"),
        _ => String::new(),
    }
}

/// What a run may change of a scenario, from a command line or a keyword argument.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Overrides {
    /// Number of robots; more than the scenario has grow its start region and arena.
    pub robots: Option<usize>,
    /// Simulated duration (s).
    pub duration: Option<f64>,
    /// Seed of every random generator of the run.
    pub seed: Option<u64>,
}

/// Robot model of a scenario.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RobotModel {
    /// The ER1 in the rapier world.
    Er1,
    /// The point-mass plant of the core.
    PointMass,
}

/// The robots of a scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotsSpec {
    /// How many.
    pub count: Spanned<usize>,
    /// Which model.
    pub model: RobotModel,
    /// Where they start.
    pub initial: InitialDistribution,
}

/// A static obstacle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Obstacle {
    /// A disc.
    Circle {
        /// Centre x (m).
        x: f64,
        /// Centre y (m).
        y: f64,
        /// Radius (m).
        radius: f64,
    },
    /// A polygon (its convex hull is used if it is not convex).
    Polygon {
        /// Vertices (m), counter-clockwise.
        points: Vec<[f64; 2]>,
    },
}

impl Obstacle {
    /// Refuses a disc of no or negative radius, and coordinates that are not finite.
    pub fn validate(&self) -> Result<(), String> {
        match self {
            Self::Circle { x, y, radius } => {
                if !(x.is_finite() && y.is_finite() && radius.is_finite() && *radius > 0.0) {
                    return Err(format!(
                        "circle at ({x}, {y}) of radius {radius} m: the centre must be finite \
                         and the radius finite and > 0"
                    ));
                }
            }
            Self::Polygon { points } => {
                if points.len() < 3 {
                    return Err(format!(
                        "a polygon needs at least 3 points, got {}",
                        points.len()
                    ));
                }
                if let Some(i) = points
                    .iter()
                    .position(|p| !(p[0].is_finite() && p[1].is_finite()))
                {
                    return Err(format!("polygon point {i} {:?} is not finite", points[i]));
                }
            }
        }
        Ok(())
    }
}

/// Local sensing of neighbours.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SensingParams {
    /// Range R (m). Defaults to the controller's repulsion range when absent.
    pub range: Option<f64>,
    /// Most neighbours reported per robot.
    pub max_neighbours: usize,
    /// Gaussian noise on each relative coordinate (m, standard deviation).
    pub noise_std: f64,
    /// Probability that a neighbour within range goes unseen in a step.
    pub dropout: f64,
}

impl Default for SensingParams {
    fn default() -> Self {
        Self {
            range: None,
            max_neighbours: 8,
            noise_std: 0.0,
            dropout: 0.0,
        }
    }
}

/// Wheel-encoder odometry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OdometryParams {
    /// If false, the controller sees ground truth.
    pub enabled: bool,
    /// Additive noise on each wheel's measured rim speed (m/s, standard deviation).
    pub encoder_noise_std: f64,
    /// Per-robot multiplicative wheel scale error (standard deviation, dimensionless), drawn
    /// once: a slightly wrong wheel radius, the classic source of odometry drift.
    pub scale_error_std: f64,
}

impl Default for OdometryParams {
    fn default() -> Self {
        Self {
            enabled: true,
            encoder_noise_std: 0.0,
            scale_error_std: 0.0,
        }
    }
}

/// Stepping rates.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Rates {
    /// Physics rate (Hz); must be a whole multiple of the controller rate.
    pub physics_hz: f64,
    /// Controller rate (Hz).
    pub controller_hz: f64,
    /// Iterations of rapier's contact solver in each physics step of ER1 robots (rapier's
    /// default, 4). Fewer are faster in crowds and change the physics (docs/performance.md).
    pub solver_iterations: u32,
}

impl Default for Rates {
    fn default() -> Self {
        Self {
            physics_hz: 60.0,
            controller_hz: 10.0,
            solver_iterations: 4,
        }
    }
}

impl Rates {
    /// Physics substeps per controller step.
    pub fn substeps(&self) -> usize {
        (self.physics_hz / self.controller_hz).round() as usize
    }
}

/// Metric settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MetricsSpec {
    /// δ (m): a robot within δ of the curve counts as on it.
    pub delta: f64,
}

impl Default for MetricsSpec {
    fn default() -> Self {
        Self { delta: 0.2 }
    }
}

/// Recording settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LoggingSpec {
    /// Rate of ground-truth pose messages (Hz); 0 means every physics step.
    pub ground_truth_hz: f64,
    /// Rate of the Foxglove scene (Hz).
    pub scene_hz: f64,
}

impl Default for LoggingSpec {
    fn default() -> Self {
        Self {
            ground_truth_hz: 10.0,
            scene_hz: 10.0,
        }
    }
}

/// One entry of the schedule: from time `at`, the robots descend `shape` under `transform`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScheduleEntry {
    /// Switch time (s).
    pub at: Spanned<f64>,
    /// Shape name (shipped) or path.
    pub shape: Spanned<String>,
    /// Formation transform.
    #[serde(default)]
    pub transform: Similarity,
}

/// A whole scenario.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Name (used for the default output folder).
    pub name: String,
    /// What it reproduces.
    #[serde(default)]
    pub description: String,
    /// Seed of every random draw of the run.
    #[serde(default)]
    pub seed: u64,
    /// Simulated duration (s).
    pub duration: Spanned<f64>,
    /// Robots.
    pub robots: RobotsSpec,
    /// Arena walls.
    pub arena: Bounds,
    /// Static obstacles.
    #[serde(default)]
    pub obstacles: Vec<Obstacle>,
    /// Controller gains (the robot kind follows `robots.model`).
    #[serde(default)]
    pub controller: ControllerParams,
    /// Point-mass plant parameters (point-mass scenarios).
    #[serde(default)]
    pub point_mass: PointMassParams,
    /// Sensing.
    #[serde(default)]
    pub sensing: SensingParams,
    /// Odometry (ER1 scenarios).
    #[serde(default)]
    pub odometry: OdometryParams,
    /// Rates.
    #[serde(default)]
    pub rates: Rates,
    /// Metrics.
    #[serde(default)]
    pub metrics: MetricsSpec,
    /// Recording.
    #[serde(default)]
    pub logging: LoggingSpec,
    /// Function schedule, in time order; the first entry must be at 0.
    pub schedule: Vec<ScheduleEntry>,
    /// The text the scenario was read from (kept for error locations and for the trace).
    #[serde(skip)]
    pub source_text: String,
    /// Where it was read from.
    #[serde(skip)]
    pub origin: String,
    /// Shapes given as values rather than names (Python's `Simulation([shape])`): a schedule
    /// entry naming one of them by [`Shape::name`](crate::shapes::Shape) takes it before any
    /// shipped shape or file.
    #[serde(skip)]
    pub provided_shapes: ProvidedShapes,
}

/// Shapes a scenario carries as values. Two are equal when their names and constraints are.
#[derive(Debug, Clone, Default)]
pub struct ProvidedShapes(pub Vec<crate::shapes::Shape>);

impl ProvidedShapes {
    /// The shape of that name, if one was provided.
    pub fn get(&self, name: &str) -> Option<&crate::shapes::Shape> {
        self.0.iter().find(|s| s.name == name)
    }
}

impl PartialEq for ProvidedShapes {
    fn eq(&self, other: &Self) -> bool {
        self.0.len() == other.0.len()
            && self
                .0
                .iter()
                .zip(&other.0)
                .all(|(a, b)| a.name == b.name && a.constraints == b.constraints)
    }
}

/// Set from `robots.model`, never by a value.
const SET_BY_MODEL: &str = "controller.robot";

/// The parts of a dotted key.
fn split_key(key: &str) -> Vec<&str> {
    key.split('.').collect()
}

/// A value as TOML writes it inline.
fn inline(v: &toml::Value) -> String {
    v.to_string()
}

fn check_key_in(known: &serde_json::Value, key: &str) -> Result<(), String> {
    let parts = split_key(key);
    if parts.iter().any(|p| p.is_empty()) {
        return Err(format!("`{key}` is not a dotted key (empty part)"));
    }
    let mut here = known;
    for (i, part) in parts.iter().enumerate() {
        let next = match here {
            serde_json::Value::Object(m) => m.get(*part),
            serde_json::Value::Array(a) => part.parse::<usize>().ok().and_then(|i| a.get(i)),
            _ => None,
        };
        let Some(next) = next else {
            let table = if i == 0 {
                "the scenario".to_string()
            } else {
                format!("`{}`", parts[..i].join("."))
            };
            let has = match here {
                serde_json::Value::Object(m) => {
                    let names: Vec<&str> = m
                        .keys()
                        .map(String::as_str)
                        .filter(|k| format!("{}.{k}", parts[..i].join(".")) != SET_BY_MODEL)
                        .collect();
                    format!("{table} has {}", names.join(", "))
                }
                serde_json::Value::Array(a) => {
                    format!("{table} has entries 0 to {}", a.len().saturating_sub(1))
                }
                _ => format!("{table} is a value, not a table"),
            };
            return Err(format!("unknown key `{key}`: {has}"));
        };
        here = next;
    }
    Ok(())
}

/// Sets `value` at `path` (the rest of `full`) in a parsed document, creating the tables on
/// the way.
fn set_in(
    here: &mut toml::Value,
    path: &[&str],
    full: &[&str],
    value: toml::Value,
) -> Result<(), String> {
    let (first, rest) = path.split_first().ok_or("empty key")?;
    let depth = full.len() - path.len();
    let above = || full[..depth].join(".");
    let slot = match here {
        toml::Value::Table(t) => {
            if rest.is_empty() {
                t.insert(first.to_string(), value);
                return Ok(());
            }
            t.entry(first.to_string())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()))
        }
        toml::Value::Array(a) => {
            let len = a.len();
            let e = first
                .parse::<usize>()
                .ok()
                .and_then(|i| a.get_mut(i))
                .ok_or_else(|| {
                    format!("`{}` has entries 0 to {}", above(), len.saturating_sub(1))
                })?;
            if rest.is_empty() {
                *e = value;
                return Ok(());
            }
            e
        }
        _ => return Err(format!("`{}` is a value, not a table", above())),
    };
    set_in(slot, rest, full, value)
}

/// Line and column (1-based) of `path`'s key in TOML `text`: the last part's key, or for an
/// index into an array, its element. `None` when the text does not set it.
pub fn locate_key(text: &str, path: &[&str]) -> Option<(usize, usize)> {
    use toml::de::{DeTable, DeValue};
    type Found<'a, 'i> = (std::ops::Range<usize>, &'a DeValue<'i>);
    fn find<'a, 'i>(t: &'a DeTable<'i>, part: &str) -> Option<Found<'a, 'i>> {
        t.iter()
            .find(|(k, _)| k.get_ref().as_ref() == part)
            .map(|(k, v)| (k.span(), v.get_ref()))
    }
    let doc = DeTable::parse(text).ok()?;
    let mut span = None;
    let mut here: Option<&DeValue<'_>> = None;
    for part in path {
        let (s, v) = match here {
            None => find(doc.get_ref(), part)?,
            Some(DeValue::Table(t)) => find(t, part)?,
            Some(DeValue::Array(a)) => {
                let v = a.get(part.parse::<usize>().ok()?)?;
                (v.span(), v.get_ref())
            }
            Some(_) => return None,
        };
        span = Some(s);
        here = Some(v);
    }
    span.map(|s| line_col(text, s.start))
}

fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.len() - before.rfind('\n').map_or(0, |p| p + 1) + 1;
    (line, col)
}

impl Scenario {
    /// Names of the shipped scenarios.
    pub fn builtin_names() -> Vec<&'static str> {
        BUILTIN.iter().map(|(n, _)| *n).collect()
    }

    /// A shipped scenario by name.
    pub fn builtin(name: &str) -> Result<Self, ScenarioError> {
        let text = BUILTIN
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, t)| *t)
            .ok_or_else(|| ScenarioError {
                origin: format!("scenario '{name}'"),
                line: None,
                column: None,
                message: format!(
                    "no such shipped scenario (shipped: {})",
                    Self::builtin_names().join(", ")
                ),
            })?;
        Self::from_toml_str(text, &format!("models/scenarios/{name}.toml"))
    }

    /// A shipped name, else a file path.
    pub fn load(name_or_path: &str) -> Result<Self, ScenarioError> {
        if BUILTIN.iter().any(|(n, _)| *n == name_or_path) {
            return Self::builtin(name_or_path);
        }
        let text = limits::read_text(name_or_path.as_ref()).map_err(|e| ScenarioError {
            origin: name_or_path.to_string(),
            line: None,
            column: None,
            message: format!(
                "cannot read: {e} (shipped scenarios: {})",
                Self::builtin_names().join(", ")
            ),
        })?;
        let mut s = Self::from_toml_str(&text, name_or_path)?;
        s.resolve_shape_paths(Path::new(name_or_path).parent().unwrap_or(Path::new("")));
        Ok(s)
    }

    /// The scenario as it runs: its source text with every change made since it was read
    /// applied ([`Self::apply`]'s seed, duration and robot count with the start region and
    /// arena they grew, [`Self::resolve_shape_paths`]' shape paths), the text a trace stores
    /// so that it holds what was run. The source text itself when nothing changed.
    pub fn effective_text(&self) -> String {
        let Ok(read) = Scenario::from_toml_str(&self.source_text, &self.origin) else {
            return self.source_text.clone();
        };
        use toml::Value as V;
        let mut edits: Vec<(String, V)> = Vec::new();
        let bounds = |edits: &mut Vec<(String, V)>, key: &str, b: &Bounds| {
            for (k, v) in [
                ("min_x", b.min_x),
                ("min_y", b.min_y),
                ("max_x", b.max_x),
                ("max_y", b.max_y),
            ] {
                edits.push((format!("{key}.{k}"), V::Float(v)));
            }
        };
        if self.seed != read.seed
            && let Ok(seed) = i64::try_from(self.seed)
        {
            edits.push(("seed".into(), V::Integer(seed)));
        }
        if self.duration_s() != read.duration_s() {
            edits.push(("duration".into(), V::Float(self.duration_s())));
        }
        if self.robot_count() != read.robot_count() {
            edits.push(("robots.count".into(), V::Integer(self.robot_count() as i64)));
        }
        if self.arena != read.arena {
            bounds(&mut edits, "arena", &self.arena);
        }
        if let (
            InitialDistribution::Uniform { region, .. },
            InitialDistribution::Uniform { region: was, .. },
        ) = (&self.robots.initial, &read.robots.initial)
            && region != was
        {
            bounds(&mut edits, "robots.initial.region", region);
        }
        for (i, (e, was)) in self.schedule.iter().zip(&read.schedule).enumerate() {
            if e.shape.get_ref() != was.shape.get_ref() {
                edits.push((
                    format!("schedule.{i}.shape"),
                    V::String(e.shape.get_ref().clone()),
                ));
            }
        }
        if edits.is_empty() {
            return self.source_text.clone();
        }
        let Ok(doc) = self.source_text.parse::<toml::Table>() else {
            return self.source_text.clone();
        };
        let mut doc = V::Table(doc);
        for (key, value) in edits {
            let path = split_key(&key);
            if set_in(&mut doc, &path, &path, value).is_err() {
                return self.source_text.clone();
            }
        }
        toml::to_string(&doc).unwrap_or_else(|_| self.source_text.clone())
    }

    /// The files this scenario was read from: its own file (when it was read from one) and
    /// the shape files of its schedule. An output must be none of them.
    pub fn input_files(&self) -> Vec<PathBuf> {
        let mut out: Vec<PathBuf> = Vec::new();
        let own = Path::new(&self.origin);
        if !BUILTIN
            .iter()
            .any(|(n, _)| self.origin == format!("models/scenarios/{n}.toml"))
            && own.is_file()
        {
            out.push(own.to_path_buf());
        }
        for e in &self.schedule {
            let name = e.shape.get_ref();
            if !crate::shapes::Shape::builtin_names().contains(&name.as_str())
                && Path::new(name).is_file()
            {
                out.push(PathBuf::from(name));
            }
        }
        out
    }

    /// Makes the schedule's relative shape paths relative to `folder` (the scenario file's),
    /// as a scenario file means them: `shape = "sub/sq.toml"` beside the scenario, wherever
    /// the run starts. Shipped names, absolute paths, and bare words that name no file there
    /// (most likely a misspelt shipped name) are left as they are.
    pub fn resolve_shape_paths(&mut self, folder: &Path) {
        if folder.as_os_str().is_empty() {
            return;
        }
        for e in &mut self.schedule {
            let name = e.shape.get_ref();
            let p = Path::new(name);
            if crate::shapes::Shape::builtin_names().contains(&name.as_str()) || p.is_absolute() {
                continue;
            }
            let looks_like_path = p.extension().is_some() || name.contains(['/', '\\']);
            let joined = folder.join(p);
            if looks_like_path || joined.is_file() {
                let span = e.shape.span();
                e.shape = Spanned::new(span, joined.to_string_lossy().into_owned());
            }
        }
    }

    /// Parses and validates scenario text.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, ScenarioError> {
        let mut s: Scenario = toml::from_str(text).map_err(|e| {
            let (line, column) = match e.span() {
                Some(r) => {
                    let (l, c) = line_col(text, r.start);
                    (Some(l), Some(c))
                }
                None => (None, None),
            };
            ScenarioError {
                origin: origin.to_string(),
                line,
                column,
                message: e.message().trim().to_string(),
            }
        })?;
        s.source_text = text.to_string();
        s.origin = origin.to_string();
        let robot = match s.robots.model {
            RobotModel::Er1 => RobotKind::Unicycle,
            RobotModel::PointMass => RobotKind::PointMass,
        };
        // Unset controller fields take the robot model's defaults, not one set for all.
        let table = toml::from_str::<toml::Table>(text)
            .ok()
            .and_then(|mut t| match t.remove("controller") {
                Some(toml::Value::Table(c)) => Some(c),
                _ => None,
            })
            .unwrap_or_default();
        let span = locate_key(text, &["controller"]);
        s.controller =
            ControllerParams::from_table(robot, &table).map_err(|message| ScenarioError {
                origin: origin.to_string(),
                line: span.map(|p| p.0),
                column: span.map(|p| p.1),
                message: format!("[controller] {message}"),
            })?;
        s.validate()?;
        Ok(s)
    }

    /// Where a schedule entry's shape is read from: a shipped name as it is; a path as written
    /// when it names a file, else relative to the folder of the scenario file (so a scenario
    /// next to its shapes runs from any working directory).
    pub fn shape_location(&self, shape: &str) -> String {
        let path = std::path::Path::new(shape);
        if crate::shapes::Shape::builtin_names().contains(&shape)
            || path.is_absolute()
            || path.is_file()
        {
            return shape.to_string();
        }
        match std::path::Path::new(&self.origin).parent() {
            Some(dir) if dir.join(path).is_file() => dir.join(path).to_string_lossy().into_owned(),
            _ => shape.to_string(),
        }
    }

    /// An error located at a span of the source text.
    pub fn error_at(
        &self,
        span: Option<std::ops::Range<usize>>,
        message: impl Into<String>,
    ) -> ScenarioError {
        let (line, column) = match span {
            Some(r) => {
                let (l, c) = line_col(&self.source_text, r.start);
                (Some(l), Some(c))
            }
            None => (None, None),
        };
        ScenarioError {
            origin: self.origin.clone(),
            line,
            column,
            message: message.into(),
        }
    }

    fn validate(&self) -> Result<(), ScenarioError> {
        let d = *self.duration.get_ref();
        if !(d.is_finite() && d > 0.0) {
            return Err(self.error_at(
                Some(self.duration.span()),
                format!("duration {d} must be > 0"),
            ));
        }
        if !self.arena.is_valid() {
            return Err(self.error_at(
                None,
                format!("arena {:?} is empty or not finite", self.arena),
            ));
        }
        self.controller
            .validate()
            .map_err(|e| self.error_at(None, format!("[controller] {e}")))?;
        limits::check_robots("[robots] count", self.robot_count())
            .map_err(|e| self.error_at(Some(self.robots.count.span()), e))?;
        limits::check_neighbours(
            "[sensing] max_neighbours",
            self.sensing.max_neighbours,
            self.robot_count(),
        )
        .map_err(|e| self.error_at(None, e))?;
        let r = self.rates;
        if !(r.physics_hz > 0.0 && r.controller_hz > 0.0 && r.physics_hz.is_finite()) {
            return Err(self.error_at(None, "[rates] physics_hz and controller_hz must be > 0"));
        }
        self.check_steps("duration")?;
        limits::check_rates(r.controller_hz, r.physics_hz)
            .map_err(|e| self.error_at(None, format!("[rates] {e}")))?;
        limits::check_solver_iterations(i64::from(r.solver_iterations))
            .map_err(|e| self.error_at(None, format!("[rates] solver_iterations {e}")))?;
        self.check_memory()?;
        if self.robots.model == RobotModel::PointMass && !self.obstacles.is_empty() {
            return Err(self.error_at(
                None,
                "[[obstacles]] are walls for ER1 robots in the rapier world; point masses \
                 ignore them: remove them or set [robots] model = \"er1\"",
            ));
        }
        let ratio = r.physics_hz / r.controller_hz;
        if (ratio - ratio.round()).abs() > 1e-9 || ratio.round() < 1.0 {
            return Err(self.error_at(
                None,
                format!(
                    "[rates] physics_hz ({}) must be a whole multiple of controller_hz ({})",
                    r.physics_hz, r.controller_hz
                ),
            ));
        }
        let m = self.metrics.delta;
        if !(m.is_finite() && m > 0.0) {
            return Err(self.error_at(None, format!("[metrics] delta {m} must be > 0")));
        }
        let sn = self.sensing;
        if !(sn.noise_std >= 0.0 && (0.0..=1.0).contains(&sn.dropout))
            || sn.range.is_some_and(|r| !(r > 0.0 && r.is_finite()))
        {
            return Err(self.error_at(
                None,
                "[sensing] range must be > 0, noise_std >= 0, dropout in [0, 1]",
            ));
        }
        if self.schedule.is_empty() {
            return Err(self.error_at(
                None,
                "the schedule is empty: add at least one [[schedule]] entry at 0",
            ));
        }
        let mut prev = -1.0;
        for e in &self.schedule {
            let at = *e.at.get_ref();
            if !(at.is_finite() && at >= 0.0) || at <= prev {
                return Err(self.error_at(
                    Some(e.at.span()),
                    format!("schedule time {at} must be >= 0 and after the previous entry"),
                ));
            }
            if prev < 0.0 && at != 0.0 {
                return Err(
                    self.error_at(Some(e.at.span()), "the first schedule entry must be at 0")
                );
            }
            if !e.transform.is_valid() {
                return Err(self.error_at(
                    Some(e.shape.span()),
                    "transform must be finite with scale > 0",
                ));
            }
            prev = at;
        }
        self.robots
            .initial
            .validate()
            .map_err(|m| self.error_at(None, format!("[robots] initial: {m}")))?;
        self.check_start_inside_arena()?;
        for (i, o) in self.obstacles.iter().enumerate() {
            o.validate()
                .map_err(|m| self.error_at(None, format!("[[obstacles]] {i}: {m}")))?;
        }
        let l = self.logging;
        let rate = |hz: f64| hz.is_finite() && hz >= 0.0;
        if !(rate(l.ground_truth_hz) && rate(l.scene_hz)) {
            return Err(self.error_at(
                None,
                format!(
                    "[logging] ground_truth_hz = {} and scene_hz = {} must be finite and ≥ 0 \
                     (0: every step)",
                    l.ground_truth_hz, l.scene_hz
                ),
            ));
        }
        if !(sn.noise_std.is_finite() && sn.range.is_none_or(f64::is_finite)) {
            return Err(self.error_at(None, "[sensing] noise_std and range must be finite"));
        }
        let p = self.point_mass;
        if !(p.radius > 0.0 && p.contact_stiffness >= 0.0 && p.contact_damping >= 0.0) {
            return Err(self.error_at(
                None,
                "[point_mass] radius must be > 0 and contact gains >= 0",
            ));
        }
        Ok(())
    }

    /// Refuses a start region (or disc, or an explicit pose) reaching outside the arena: its
    /// robots would be placed where the walls are, or clamped somewhere else unsaid.
    fn check_start_inside_arena(&self) -> Result<(), ScenarioError> {
        let a = self.arena;
        let inside = |x: f64, y: f64| x >= a.min_x && x <= a.max_x && y >= a.min_y && y <= a.max_y;
        let arena = format!(
            "the arena x {}..{}, y {}..{}",
            a.min_x, a.max_x, a.min_y, a.max_y
        );
        let outside = match &self.robots.initial {
            InitialDistribution::Uniform { region: r, .. } => {
                (!(inside(r.min_x, r.min_y) && inside(r.max_x, r.max_y))).then(|| {
                    format!(
                        "the start region x {}..{}, y {}..{} reaches outside {arena}",
                        r.min_x, r.max_x, r.min_y, r.max_y
                    )
                })
            }
            InitialDistribution::Disc { x, y, radius } => (!(inside(x - radius, y - radius)
                && inside(x + radius, y + radius)))
            .then(|| {
                format!("the start disc at ({x}, {y}) of radius {radius} reaches outside {arena}")
            }),
            InitialDistribution::Poses { poses } => {
                poses.iter().position(|p| !inside(p[0], p[1])).map(|i| {
                    format!(
                        "start pose {i} ({}, {}) is outside {arena}",
                        poses[i][0], poses[i][1]
                    )
                })
            }
            InitialDistribution::Grid { .. } => None,
        };
        match outside {
            Some(m) => Err(self.error_at(None, format!("[robots] initial: {m}"))),
            None => Ok(()),
        }
    }

    /// The counts this scenario's run grows with: its robots and neighbours, and the function
    /// grids sampled over its arena (the trace's grid of f, the metrics' zero contour).
    pub fn footprint(&self) -> limits::Footprint {
        let (w, h) = (self.arena.width(), self.arena.height());
        // The recorder's default grid cell (0.2 m), and the contour's grid of at most 4096².
        let trace = limits::grid_cells(w, h, 0.2);
        let c = crate::sim::contour_resolution(&self.arena);
        let side = |l: f64| ((l / c).ceil() + 1.0).clamp(2.0, 4096.0);
        limits::Footprint {
            robots: self.robot_count(),
            neighbours: self.sensing.max_neighbours,
            physics: self.robots.model == RobotModel::Er1,
            grid_cells: trace + (side(w) * side(h)) as usize,
            constraints: 0,
        }
    }

    /// Refuses a run whose estimated memory ([`Self::footprint`]) is above
    /// [`limits::max_memory`].
    fn check_memory(&self) -> Result<(), ScenarioError> {
        limits::check_memory(&format!("scenario '{}'", self.name), &self.footprint())
            .map_err(|e| self.error_at(Some(self.robots.count.span()), e))
    }

    /// Refuses a run of no controller step, or of more than [`limits::MAX_STEPS`]; `what`
    /// names the input that set the duration.
    fn check_steps(&self, what: &str) -> Result<(), ScenarioError> {
        let steps = self.duration_s() * self.rates.controller_hz;
        if steps < 1.0 - 1e-9 {
            return Err(self.error_at(
                Some(self.duration.span()),
                format!(
                    "{what} {} s holds no controller step at controller_hz {}",
                    self.duration_s(),
                    self.rates.controller_hz
                ),
            ));
        }
        if steps > limits::MAX_STEPS {
            return Err(self.error_at(
                Some(self.duration.span()),
                format!(
                    "{what} {} s at controller_hz {} makes {steps:.3e} controller steps, above \
                     the limit of {:.0e}",
                    self.duration_s(),
                    self.rates.controller_hz,
                    limits::MAX_STEPS
                ),
            ));
        }
        Ok(())
    }

    /// Sensing range: `[sensing] range`, or the repulsion range.
    pub fn sensing_range(&self) -> f64 {
        self.sensing
            .range
            .unwrap_or(self.controller.repulsion.range)
    }

    /// Number of robots.
    pub fn robot_count(&self) -> usize {
        *self.robots.count.get_ref()
    }

    /// Sets the number of robots. More robots than the scenario was drawn for keep its
    /// density: a uniform start region and the arena grow about their centres by
    /// `k = sqrt(n / before)` (the shapes keep their size). Returns `k` when they grew.
    pub fn set_robot_count(&mut self, n: usize) -> Option<f64> {
        let before = self.robot_count();
        self.robots.count = toml::Spanned::new(0..0, n);
        if n <= before || before == 0 {
            return None;
        }
        let InitialDistribution::Uniform { region, .. } = &mut self.robots.initial else {
            return None;
        };
        let k = (n as f64 / before as f64).sqrt();
        let grow = |b: &mut Bounds| {
            let (cx, cy) = (0.5 * (b.min_x + b.max_x), 0.5 * (b.min_y + b.max_y));
            let (hw, hh) = (0.5 * k * b.width(), 0.5 * k * b.height());
            *b = Bounds {
                min_x: cx - hw,
                min_y: cy - hh,
                max_x: cx + hw,
                max_y: cy + hh,
            };
        };
        grow(region);
        grow(&mut self.arena);
        Some(k)
    }

    /// Applies a run's overrides, with the same meaning for every face (`isoswarm run
    /// --robots`, `python -m isoswarm run --robots`, `Simulation.from_scenario(robots=…)`).
    /// Returns the factor the start region and arena grew by, if they did
    /// (see [`Self::set_robot_count`]).
    pub fn apply(&mut self, o: &Overrides) -> Result<Option<f64>, ScenarioError> {
        let bad = |message: String| ScenarioError {
            origin: format!("scenario '{}'", self.name),
            line: None,
            column: None,
            message,
        };
        if let Some(n) = o.robots {
            limits::check_robots("robots", n).map_err(bad)?;
            limits::check_neighbours("max_neighbours", self.sensing.max_neighbours, n)
                .map_err(|e| bad(format!("robots {n}: {e}")))?;
        }
        if let Some(d) = o.duration
            && !(d.is_finite() && d > 0.0)
        {
            return Err(bad(format!(
                "duration must be a positive number of seconds, got {d}"
            )));
        }
        if let Some(seed) = o.seed {
            self.seed = seed;
        }
        if let Some(d) = o.duration {
            self.duration = Spanned::new(0..0, d);
            self.check_steps("duration").map_err(|e| bad(e.message))?;
        }
        let grew = o.robots.and_then(|n| self.set_robot_count(n));
        if let Some(n) = o.robots {
            let what = format!("robots {n}");
            limits::check_memory(&what, &self.footprint()).map_err(|message| ScenarioError {
                origin: format!("scenario '{}'", self.name),
                line: None,
                column: None,
                message,
            })?;
        }
        Ok(grew)
    }

    /// The dotted keys ([`Self::with_values`]) this scenario has a value for, its defaults
    /// included: `controller.k`, `robots.initial.region.min_x`, `schedule.1.shape`, … (one per
    /// leaf; an array of tables is indexed from 0, an array of numbers is one leaf).
    pub fn keys(&self) -> Vec<String> {
        fn walk(prefix: &str, v: &serde_json::Value, out: &mut Vec<String>) {
            let join = |k: &str| {
                if prefix.is_empty() {
                    k.to_string()
                } else {
                    format!("{prefix}.{k}")
                }
            };
            match v {
                serde_json::Value::Object(m) => {
                    for (k, v) in m {
                        walk(&join(k), v, out);
                    }
                }
                serde_json::Value::Array(a) if a.iter().all(|e| e.is_object()) && !a.is_empty() => {
                    for (i, v) in a.iter().enumerate() {
                        walk(&join(&i.to_string()), v, out);
                    }
                }
                _ => out.push(prefix.to_string()),
            }
        }
        let mut out = Vec::new();
        walk("", &self.as_json(), &mut out);
        out.retain(|k| k != SET_BY_MODEL);
        out
    }

    /// The scenario as JSON, defaults filled in: what [`Self::keys`] and
    /// [`Self::check_key`] look keys up in.
    fn as_json(&self) -> serde_json::Value {
        // Plain numbers, strings, options and tagged enums: serialising cannot fail.
        serde_json::to_value(self).expect("a scenario is plain data")
    }

    /// Checks that `key` (dotted, see [`Self::keys`]) names a setting of this scenario or a
    /// table of settings; the error says which part is unknown and what its table has.
    pub fn check_key(&self, key: &str) -> Result<(), String> {
        check_key_in(&self.as_json(), key)
    }

    /// A copy of this scenario with values set by dotted key (`controller.k`,
    /// `controller.repulsion.range`, `odometry.encoder_noise_std`, `schedule.1.at`, …), as
    /// if they had been written in its file: the scenario's parsed source text is edited and
    /// parsed again, so every value meets the same rules as in a file (an unknown key or a
    /// value of the wrong type or range is refused with the key's name and value).
    ///
    /// `robots.count` means what `--robots` means ([`Self::apply`]): more robots than the file
    /// has grow the start region and the arena to keep the density. `seed` and `duration`
    /// mean what they do in [`Overrides`]. Overrides already applied to `self` are kept
    /// unless `values` sets the same key. The copy keeps `self`'s origin; its
    /// [`Self::source_text`] is the edited text (what a trace records).
    pub fn with_values(&self, values: &[(&str, toml::Value)]) -> Result<Scenario, ScenarioError> {
        let bad = |key: &str, value: Option<&toml::Value>, message: String| {
            let (line, column) = locate_key(&self.source_text, &split_key(key))
                .map_or((None, None), |(l, c)| (Some(l), Some(c)));
            let shown = value.map_or(String::new(), |v| format!(" = {}", inline(v)));
            ScenarioError {
                origin: self.origin.clone(),
                line,
                column,
                message: format!("{key}{shown}: {message}"),
            }
        };
        let known = self.as_json();
        let doc: toml::Table = self
            .source_text
            .parse()
            .map_err(|e: toml::de::Error| self.error_at(e.span(), e.message().trim()))?;
        let doc = toml::Value::Table(doc);
        let mut robots = None;
        for (key, value) in values {
            if *key == SET_BY_MODEL {
                return Err(bad(key, None, "is set by robots.model".into()));
            }
            check_key_in(&known, key).map_err(|m| bad(key, None, m))?;
            let path = split_key(key);
            set_in(&mut doc.clone(), &path, &path, value.clone())
                .map_err(|m| bad(key, Some(value), m))?;
            if *key == "robots.count" {
                robots = match value.as_integer() {
                    Some(n) if n >= 1 => Some(n as usize),
                    _ => {
                        return Err(bad(key, Some(value), "must be a whole number >= 1".into()));
                    }
                };
            }
        }
        let read = Scenario::from_toml_str(&self.source_text, &self.origin)?;
        let set = |k: &str| values.iter().any(|(key, _)| *key == k);
        let carried = Overrides {
            robots: robots
                .or_else(|| (self.robot_count() != read.robot_count()).then(|| self.robot_count())),
            duration: (!set("duration") && self.duration_s() != read.duration_s())
                .then(|| self.duration_s()),
            seed: (!set("seed") && self.seed != read.seed).then_some(self.seed),
        };
        let edited = |values: &[&(&str, toml::Value)]| -> Result<Scenario, ScenarioError> {
            let mut doc = doc.clone();
            for (key, value) in values {
                if *key != "robots.count" {
                    let path = split_key(key);
                    set_in(&mut doc, &path, &path, (*value).clone())
                        .map_err(|m| bad(key, Some(value), m))?;
                }
            }
            let text = toml::to_string(&doc).map_err(|e| self.error_at(None, e.to_string()))?;
            Scenario::from_toml_str(&text, &self.origin)
        };
        let all: Vec<_> = values.iter().collect();
        let mut s = match edited(&all) {
            Ok(s) => s,
            Err(e) => {
                // The message of a value refused alone names its key; one refused only with
                // the others gets them all.
                for v in values {
                    if let Err(alone) = edited(&[v]) {
                        return Err(bad(v.0, Some(&v.1), alone.message));
                    }
                }
                let with: Vec<String> = values
                    .iter()
                    .map(|(k, v)| format!("{k} = {}", inline(v)))
                    .collect();
                return Err(ScenarioError {
                    message: format!("with {}: {}", with.join(", "), e.message),
                    line: None,
                    column: None,
                    ..e
                });
            }
        };
        s.apply(&carried)
            .map_err(|e| bad("robots.count", None, e.message))?;
        s.provided_shapes = self.provided_shapes.clone();
        Ok(s)
    }

    /// Duration (s).
    pub fn duration_s(&self) -> f64 {
        *self.duration.get_ref()
    }

    /// Phases: (start, end, entry) for each schedule entry that starts before the end.
    pub fn phases(&self) -> Vec<(f64, f64, &ScheduleEntry)> {
        let end = self.duration_s();
        let mut out = Vec::new();
        for (i, e) in self.schedule.iter().enumerate() {
            let start = *e.at.get_ref();
            if start >= end {
                break;
            }
            let stop = self
                .schedule
                .get(i + 1)
                .map_or(end, |n| (*n.at.get_ref()).min(end));
            out.push((start, stop, e));
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn split() -> Scenario {
        Scenario::builtin("er1_split").unwrap()
    }

    fn float(v: f64) -> toml::Value {
        toml::Value::Float(v)
    }

    #[test]
    fn values_by_dotted_key_are_set_as_if_written_in_the_file() {
        let base = split();
        let s = base
            .with_values(&[
                ("controller.k", float(3.5)),
                ("controller.repulsion.range", float(0.9)),
                ("odometry.encoder_noise_std", float(0.01)),
                ("schedule.1.at", float(40.0)),
                ("sensing.range", float(2.0)),
            ])
            .unwrap();
        assert_eq!(s.controller.k, 3.5);
        assert_eq!(s.controller.repulsion.range, 0.9);
        assert!(
            !s.controller.repulsion.enabled,
            "the file's other values stay"
        );
        assert_eq!(s.odometry.encoder_noise_std, 0.01);
        assert_eq!(s.odometry.scale_error_std, base.odometry.scale_error_std);
        assert_eq!(*s.schedule[1].at.get_ref(), 40.0);
        assert_eq!(s.sensing.range, Some(2.0));
        assert_eq!(s.origin, base.origin);
        assert_eq!(s.controller.robot, base.controller.robot);
        let again = Scenario::from_toml_str(&s.source_text, &s.origin).unwrap();
        assert_eq!(again, s, "the source text is what ran");
        let same = base.with_values(&[]).unwrap();
        assert_eq!(
            Scenario {
                source_text: base.source_text.clone(),
                ..same
            },
            base
        );
    }

    #[test]
    fn an_integer_is_taken_for_a_number_of_seconds_or_a_gain() {
        let s = split()
            .with_values(&[
                ("controller.k", toml::Value::Integer(3)),
                ("duration", toml::Value::Integer(12)),
            ])
            .unwrap();
        assert_eq!((s.controller.k, s.duration_s()), (3.0, 12.0));
    }

    #[test]
    fn an_unknown_key_is_refused_with_what_its_table_has() {
        let e = split()
            .with_values(&[("controller.kk", float(1.0))])
            .unwrap_err();
        let m = e.to_string();
        assert!(
            m.contains("controller.kk: unknown key `controller.kk`"),
            "{m}"
        );
        let has = m.split("`controller` has ").nth(1).unwrap();
        let has: Vec<&str> = has.split(", ").collect();
        assert!(has.contains(&"k") && has.contains(&"repulsion"), "{m}");
        assert!(
            !has.contains(&"robot"),
            "controller.robot is not offered: {m}"
        );
        for key in [
            "odometry.noise",
            "nonsense",
            "duration.x",
            "schedule.2.at",
            "controller..k",
        ] {
            let e = split().with_values(&[(key, float(1.0))]).unwrap_err();
            assert!(e.message.starts_with(&format!("{key}: ")), "{e}");
        }
        let e = split()
            .with_values(&[("controller.robot", toml::Value::String("point-mass".into()))])
            .unwrap_err();
        assert!(e.message.contains("set by robots.model"), "{e}");
    }

    #[test]
    fn a_bad_value_is_refused_with_its_key_value_and_where_the_file_sets_it() {
        let base = split();
        let e = base
            .with_values(&[("controller.k", float(2.0)), ("metrics.delta", float(-1.0))])
            .unwrap_err();
        assert!(e.message.starts_with("metrics.delta = -1.0: "), "{e}");
        assert!(e.message.contains("delta -1 must be > 0"), "{e}");
        let (line, col) = locate_key(&base.source_text, &["metrics", "delta"]).unwrap();
        assert_eq!(
            (e.origin.as_str(), e.line, e.column),
            (base.origin.as_str(), Some(line), Some(col))
        );
        assert_eq!(
            &base.source_text.lines().nth(line - 1).unwrap()[col - 1..],
            "delta = 0.2"
        );

        let e = base
            .with_values(&[("controller.k", toml::Value::String("fast".into()))])
            .unwrap_err();
        assert!(
            e.message
                .starts_with("controller.k = \"fast\": invalid type"),
            "{e}"
        );
        assert_eq!(e.line, None, "er1_split does not set controller.k");

        let e = base
            .with_values(&[("controller.repulsion.range", float(-0.5))])
            .unwrap_err();
        assert!(e.message.contains("repulsion.range"), "{e}");
        for bad in [toml::Value::Integer(0), float(3.0)] {
            let e = base.with_values(&[("robots.count", bad)]).unwrap_err();
            assert!(e.message.contains("whole number >= 1"), "{e}");
        }
    }

    #[test]
    fn solver_iterations_default_to_rapiers_and_are_checked_in_range() {
        let base = split();
        assert_eq!(base.rates.solver_iterations, 4);
        let one = base
            .with_values(&[("rates.solver_iterations", toml::Value::Integer(1))])
            .unwrap();
        assert_eq!(one.rates.solver_iterations, 1);
        for bad in [0, 65] {
            let e = base
                .with_values(&[("rates.solver_iterations", toml::Value::Integer(bad))])
                .unwrap_err();
            assert!(
                e.message.contains(&format!(
                    "[rates] solver_iterations must be 1 to 64 solver iterations per physics \
                     step, got {bad}"
                )),
                "{e}"
            );
        }
        let e = base
            .with_values(&[("rates.solver_iterations", toml::Value::Integer(-1))])
            .unwrap_err();
        assert!(e.message.contains("solver_iterations"), "{e}");
    }

    #[test]
    fn values_refused_only_together_are_named_together() {
        // 50 Hz over 10 Hz and 60 Hz over 20 Hz are whole multiples; 50 over 20 is not.
        let e = split()
            .with_values(&[
                ("rates.physics_hz", float(50.0)),
                ("rates.controller_hz", float(20.0)),
            ])
            .unwrap_err();
        assert!(
            e.message
                .starts_with("with rates.physics_hz = 50.0, rates.controller_hz = 20.0: [rates]"),
            "{e}"
        );
    }

    #[test]
    fn robots_count_means_what_the_robots_override_means() {
        let base = Scenario::builtin("grasp").unwrap();
        let n = 4 * base.robot_count();
        let by_value = base
            .with_values(&[("robots.count", toml::Value::Integer(n as i64))])
            .unwrap();
        let mut by_override = base.clone();
        by_override
            .apply(&Overrides {
                robots: Some(n),
                ..Overrides::default()
            })
            .unwrap();
        assert_eq!(by_value.robot_count(), n);
        assert_eq!(by_value.arena, by_override.arena);
        assert_eq!(by_value.robots.initial, by_override.robots.initial);
        assert!((by_value.arena.width() - 2.0 * base.arena.width()).abs() < 1e-9);
    }

    #[test]
    fn overrides_applied_before_are_kept_unless_a_value_sets_them() {
        let mut s = split();
        s.apply(&Overrides {
            seed: Some(9),
            duration: Some(7.0),
            robots: Some(12),
        })
        .unwrap();
        let v = s.with_values(&[("controller.k", float(1.0))]).unwrap();
        assert_eq!((v.seed, v.duration_s(), v.robot_count()), (9, 7.0, 12));
        assert_eq!(v.arena, s.arena);
        let v = s
            .with_values(&[("seed", toml::Value::Integer(4)), ("duration", float(3.0))])
            .unwrap();
        assert_eq!((v.seed, v.duration_s(), v.robot_count()), (4, 3.0, 12));
    }

    #[test]
    fn keys_list_every_setting_with_its_defaults() {
        let keys = split().keys();
        for k in [
            "seed",
            "duration",
            "robots.count",
            "robots.initial.region.min_x",
            "controller.k",
            "controller.repulsion.range",
            "odometry.encoder_noise_std",
            "sensing.range",
            "schedule.1.shape",
            "schedule.1.transform.rotation",
        ] {
            assert!(keys.iter().any(|x| x == k), "{k} in {keys:?}");
            split().check_key(k).unwrap();
        }
        assert!(!keys.iter().any(|x| x == "controller.robot"));
        split().check_key("controller.repulsion").unwrap();
    }

    #[test]
    fn keys_are_located_however_the_file_writes_them() {
        let text = "a = 1\n[b]\nc = 2\nd.e = 3\n[b.f]\ng = { h = 4 }\n[[s]]\nat = 0\n[[s]]\nat = 5\n\"q.r\" = 6\n";
        let at = |p: &[&str]| locate_key(text, p);
        assert_eq!(at(&["a"]), Some((1, 1)));
        assert_eq!(at(&["b", "c"]), Some((3, 1)));
        assert_eq!(at(&["b", "d", "e"]), Some((4, 3)));
        assert_eq!(at(&["b", "f", "g", "h"]), Some((6, 7)));
        assert_eq!(at(&["s", "1", "at"]), Some((10, 1)));
        assert_eq!(at(&["s", "1", "q.r"]), Some((11, 1)));
        assert_eq!(at(&["b", "x"]), None);
        assert_eq!(at(&["s", "2"]), None);
        assert_eq!(locate_key("not = [toml", &["not"]), None);
    }
}
