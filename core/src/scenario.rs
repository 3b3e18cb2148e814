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
}

impl Default for Rates {
    fn default() -> Self {
        Self {
            physics_hz: 60.0,
            controller_hz: 10.0,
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
        let text = std::fs::read_to_string(name_or_path).map_err(|e| ScenarioError {
            origin: name_or_path.to_string(),
            line: None,
            column: None,
            message: format!(
                "cannot read: {e} (shipped scenarios: {})",
                Self::builtin_names().join(", ")
            ),
        })?;
        Self::from_toml_str(&text, name_or_path)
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
        s.controller.robot = match s.robots.model {
            RobotModel::Er1 => RobotKind::Unicycle,
            RobotModel::PointMass => RobotKind::PointMass,
        };
        s.validate()?;
        Ok(s)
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
        if r.physics_hz / r.controller_hz > limits::MAX_SUBSTEPS as f64 {
            return Err(self.error_at(
                None,
                format!(
                    "[rates] physics_hz ({}) is more than {} physics steps per controller period",
                    r.physics_hz,
                    limits::MAX_SUBSTEPS
                ),
            ));
        }
        self.check_steps("duration")?;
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
        let p = self.point_mass;
        if !(p.radius > 0.0 && p.contact_stiffness >= 0.0 && p.contact_damping >= 0.0) {
            return Err(self.error_at(
                None,
                "[point_mass] radius must be > 0 and contact gains >= 0",
            ));
        }
        Ok(())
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
        Ok(o.robots.and_then(|n| self.set_robot_count(n)))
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
