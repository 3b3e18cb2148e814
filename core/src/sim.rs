//! The fixed-step master that couples a plant with the controller: sense, switch functions on
//! schedule, step the controller at its rate, hold its commands over the plant's substeps.
//!
//! Any plant that implements [`Plant`] runs here: the core's point-mass world, and the rapier
//! world of ER1s in `isoswarm-world`.

use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::contour::{Bounds, ZeroContour};
use crate::controller::{LibraryEntry, SwarmController};
use crate::error::ComponentError;
use crate::frame::{ControlOutput, SensorFrame};
use crate::grid::UniformGrid;
use crate::implicit::Similarity;
use crate::metrics::{
    ConvergenceTracker, StepMetrics, coverage, distance_estimate, largest_gap_ratio, spacing_cv,
    spacing_cv_along_contour, step_metrics,
};
use crate::pointmass::PointMassWorld;
use crate::scenario::{Scenario, ScenarioError};
use crate::shapes::Shape;

/// Resolution (m) of the zero contour extracted at each switch for the metrics: well below δ.
pub const CONTOUR_RESOLUTION: f64 = 0.04;

/// Grid step for extracting a zero contour over `b`: [`CONTOUR_RESOLUTION`], coarser for very
/// large arenas so a grid stays near 1,200 samples a side (the vertices are refined onto the
/// true zero by Newton steps, so the contour stays accurate).
pub fn contour_resolution(b: &Bounds) -> f64 {
    CONTOUR_RESOLUTION.max(b.width().max(b.height()) / 1200.0)
}

/// Robots whose distance estimate is below this many δ get the exact contour distance.
pub const NEAR_FACTOR: f64 = 10.0;

/// Robots per parallel work item of the per-step distance to the contour; fewer run serially.
const METRICS_CHUNK: usize = 256;

/// Spacing of the curve samples used for coverage (m).
pub const COVERAGE_SPACING: f64 = 0.05;

/// Ground truth of a plant, for metrics and logging (never for the controller).
#[derive(Debug, Clone, Copy)]
pub struct Truth<'a> {
    /// x (m).
    pub x: &'a [f64],
    /// y (m).
    pub y: &'a [f64],
    /// Heading (rad).
    pub theta: &'a [f64],
    /// Velocity x (m/s).
    pub vx: &'a [f64],
    /// Velocity y (m/s).
    pub vy: &'a [f64],
    /// Occupied slots.
    pub active: &'a [bool],
}

/// A plant the master can drive.
pub trait Plant {
    /// Number of robot slots.
    fn len(&self) -> usize;
    /// Whether there are no slots.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Fills the controller's inputs with what each robot senses.
    fn sense(&mut self, range: f64, frame: &mut SensorFrame);
    /// Advances one physics step under the held commands.
    fn step(&mut self, commands: &ControlOutput, dt: f64) -> Result<(), ComponentError>;
    /// Ground truth.
    fn truth(&self) -> Truth<'_>;
}

impl Plant for PointMassWorld {
    fn len(&self) -> usize {
        PointMassWorld::len(self)
    }
    fn sense(&mut self, range: f64, frame: &mut SensorFrame) {
        PointMassWorld::sense(self, range, frame)
    }
    fn step(&mut self, commands: &ControlOutput, dt: f64) -> Result<(), ComponentError> {
        PointMassWorld::step(self, &commands.ax, &commands.ay, dt);
        Ok(())
    }
    fn truth(&self) -> Truth<'_> {
        Truth {
            x: &self.x,
            y: &self.y,
            theta: self.zero_headings(),
            vx: &self.vx,
            vy: &self.vy,
            active: &self.active,
        }
    }
}

/// One entry of a resolved schedule.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Phase {
    /// Shape name.
    pub name: String,
    /// Index into the controller's library.
    pub index: i64,
    /// Formation transform.
    pub transform: Similarity,
    /// Start (s).
    pub start: f64,
    /// End (s).
    pub end: f64,
}

/// Rates and thresholds of a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunSettings {
    /// Controller period (s).
    pub control_dt: f64,
    /// Physics substeps per controller period.
    pub substeps: usize,
    /// Sensing range (m).
    pub range: f64,
    /// δ for the metrics (m).
    pub delta: f64,
    /// Where the zero contour is extracted for the metrics; `None` uses the estimate
    /// |f|/|∇f| only.
    pub metric_bounds: Option<Bounds>,
}

/// The figures of one phase (one function of the schedule), as printed and in `summary.json`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PhaseSummary {
    /// Shape name.
    pub shape: String,
    /// Phase start (s).
    pub start_s: f64,
    /// Phase end (s).
    pub end_s: f64,
    /// Time from the switch until the fraction within δ stayed ≥ 95% (s); `None` if it never
    /// settled there.
    pub convergence_time_s: Option<f64>,
    /// Fraction of robots within δ of the curve at the end.
    pub fraction_within_delta: f64,
    /// δ (m).
    pub delta_m: f64,
    /// Coefficient of variation of nearest-neighbour spacing among robots within δ.
    pub spacing_cv: Option<f64>,
    /// The same along each connected piece of the zero contour: each robot within δ is
    /// measured to its nearest neighbour within δ of the same piece, relative to that piece's
    /// mean spacing, so that pieces holding different densities do not count (see
    /// [`spacing_cv_along_contour`]); `None` without an extracted contour.
    #[serde(default)]
    pub spacing_cv_along_contour: Option<f64>,
    /// The largest empty arc along a contour piece over the piece's mean spacing, worst piece
    /// (robots within δ; 1 when evenly spread; see [`largest_gap_ratio`]): where the spacing
    /// CVs cannot see a stretch the robots left empty. `None` without an extracted contour or
    /// with no piece holding two robots.
    #[serde(default)]
    pub largest_gap_ratio: Option<f64>,
    /// Fraction of the curve length within R of a robot.
    pub coverage: f64,
    /// Mean distance to the curve (m).
    pub mean_distance_m: f64,
    /// Largest distance to the curve (m).
    pub max_distance_m: f64,
    /// For each connected piece of the zero contour, how many robots ended within δ of it.
    pub robots_per_contour: Vec<usize>,
    /// `E = ½ Σ f²` at the end (eq. 4).
    pub energy: f64,
}

/// Where a [`Runner`] is in its schedule: what [`Runner::resume_at`] needs besides the plant's
/// and the controller's own state.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RunProgress {
    /// Index of the current phase.
    pub phase: Option<usize>,
    /// Macro steps taken.
    pub steps: u64,
    /// Convergence tracker of the current phase.
    pub tracker: ConvergenceTracker,
}

/// What one macro step did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MacroStep {
    /// Metrics at the end of the step (ground truth).
    pub metrics: StepMetrics,
    /// The phase that just started at the beginning of this step, if any.
    pub phase_started: Option<usize>,
}

/// The master.
#[derive(Debug)]
pub struct Runner<P> {
    /// The plant.
    pub plant: P,
    /// The controller component.
    pub controller: SwarmController,
    /// Settings.
    pub settings: RunSettings,
    /// The schedule.
    pub phases: Vec<Phase>,
    phase: Option<usize>,
    steps: u64,
    tracker: ConvergenceTracker,
    contour: Option<ZeroContour>,
    coverage_samples: Vec<(f64, f64)>,
    tf: Vec<f64>,
    tgx: Vec<f64>,
    tgy: Vec<f64>,
    tgn: Vec<f64>,
    dist: Vec<f64>,
    piece: Vec<usize>,
    grid: UniformGrid,
    within: Vec<bool>,
    timings: StepTimings,
}

/// Wall time a [`Runner`] spent in each part of its macro steps since it was built (s): where
/// the time of a run goes. Reading the clock costs well under a microsecond, five times a
/// macro step.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct StepTimings {
    /// Function switches: selecting the function, extracting its zero contour for the metrics.
    pub switch_s: f64,
    /// The plant's sensing (neighbours, pose estimates) into the controller's inputs.
    pub sense_s: f64,
    /// The controller's step (field, control laws) for every robot.
    pub control_s: f64,
    /// The plant's physics substeps.
    pub physics_s: f64,
    /// Metrics against the ground truth (field at the true positions, distances to the curve).
    pub metrics_s: f64,
}

impl StepTimings {
    /// The sum of all parts (s).
    pub fn total_s(&self) -> f64 {
        self.switch_s + self.sense_s + self.control_s + self.physics_s + self.metrics_s
    }
}

impl<P: Plant> Runner<P> {
    /// Couples `plant` and `controller` (whose library the phases index).
    pub fn new(
        plant: P,
        controller: SwarmController,
        settings: RunSettings,
        phases: Vec<Phase>,
    ) -> Result<Self, ComponentError> {
        if !(settings.control_dt > 0.0 && settings.control_dt.is_finite()) || settings.substeps == 0
        {
            return Err(ComponentError::InvalidStep(format!(
                "control_dt {} and substeps {} must be positive",
                settings.control_dt, settings.substeps
            )));
        }
        if plant.len() != controller.robots() {
            return Err(ComponentError::InvalidParameter {
                field: "robots",
                message: format!(
                    "plant has {} robots, controller {}",
                    plant.len(),
                    controller.robots()
                ),
            });
        }
        let n = plant.len();
        Ok(Self {
            plant,
            controller,
            settings,
            phases,
            phase: None,
            steps: 0,
            tracker: ConvergenceTracker::default(),
            contour: None,
            coverage_samples: Vec::new(),
            tf: vec![0.0; n],
            tgx: vec![0.0; n],
            tgy: vec![0.0; n],
            tgn: vec![0.0; n],
            dist: vec![0.0; n],
            piece: vec![0; n],
            grid: UniformGrid::new(1.0),
            within: vec![false; n],
            timings: StepTimings::default(),
        })
    }

    /// Where the wall time of the steps so far went.
    pub fn timings(&self) -> &StepTimings {
        &self.timings
    }

    /// Simulated time (s): macro steps × control period (no accumulated rounding).
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.settings.control_dt
    }

    /// `t` as a whole number of controller periods over the controller rate, the nearest
    /// double to the decimal a table prints (9.3, not 9.299999999999997).
    pub fn on_period(&self, t: f64) -> f64 {
        let hz = 1.0 / self.settings.control_dt;
        let hz = if (hz - hz.round()).abs() < 1e-9 {
            hz.round()
        } else {
            hz
        };
        (t * hz).round() / hz
    }

    /// Macro steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Index of the current phase.
    pub fn phase(&self) -> Option<usize> {
        self.phase
    }

    /// The convergence tracker of the current phase.
    pub fn tracker(&self) -> &ConvergenceTracker {
        &self.tracker
    }

    /// f and |∇f| of the current function at the true positions, as of the last step.
    pub fn truth_field(&self) -> (&[f64], &[f64]) {
        (&self.tf, &self.tgn)
    }

    /// Distance of each robot to the curve as of the last step (m).
    pub fn distances(&self) -> &[f64] {
        &self.dist
    }

    /// The zero contour of the current function, if metric bounds are set.
    pub fn contour(&self) -> Option<&ZeroContour> {
        self.contour.as_ref()
    }

    /// Runs until `until` (s), calling `observe` after each macro step; returns the summary of
    /// every phase that ended on the way (and of the one running at `until`).
    pub fn run(
        &mut self,
        until: f64,
        mut observe: impl FnMut(&Self, &MacroStep),
    ) -> Result<Vec<PhaseSummary>, ComponentError> {
        Ok(self
            .run_while(until, |r, m| {
                observe(r, m);
                true
            })?
            .0)
    }

    /// [`Self::run`] with an observer that may stop the run early by returning `false`. The
    /// observer may also change the run between two steps (a steered switch with
    /// [`Self::switch_now`], new parameters): what it changes applies from the next step.
    /// Returns the phase summaries (the last one as of the stop) and whether `until` was reached.
    pub fn run_while(
        &mut self,
        until: f64,
        mut observe: impl FnMut(&mut Self, &MacroStep) -> bool,
    ) -> Result<(Vec<PhaseSummary>, bool), ComponentError> {
        let mut out = Vec::new();
        let half = 0.5 * self.settings.control_dt;
        let mut completed = true;
        while self.time() + half < until {
            // A phase ending now is summarised before the next one switches in.
            if let Some(p) = self.phase
                && self
                    .phases
                    .get(p + 1)
                    .is_some_and(|next| next.start <= self.time() + half)
            {
                out.push(self.summarize(p));
            }
            let m = self.step()?;
            if !observe(self, &m) {
                completed = false;
                break;
            }
        }
        if let Some(p) = self.phase {
            out.push(self.summarize(p));
        }
        Ok((out, completed))
    }

    /// Switches to library shape `index` (named `name`) under `transform` at the next step,
    /// as a scheduled switch would: the current phase ends now and the rest of the schedule
    /// is replaced by the new phase, which runs until the next switch.
    pub fn switch_now(&mut self, name: String, index: i64, transform: Similarity) {
        let now = self.time();
        let keep = self.phase.map_or(0, |p| p + 1);
        self.phases.truncate(keep);
        if let Some(p) = self.phases.last_mut() {
            p.end = now;
        }
        self.phases.push(Phase {
            name,
            index,
            transform,
            start: now,
            end: f64::INFINITY,
        });
    }

    /// The figures of phase `p` as of now.
    pub fn summarize(&mut self, p: usize) -> PhaseSummary {
        let (name, start) = (self.phases[p].name.clone(), self.phases[p].start);
        let m = self.measure();
        let truth = self.plant.truth();
        let n = truth.x.len();
        let delta = self.settings.delta;
        self.within.resize(n, false);
        for i in 0..n {
            self.within[i] = truth.active[i] && self.dist[i] <= delta;
        }
        let cv = spacing_cv(
            &mut self.grid,
            truth.x,
            truth.y,
            &self.within,
            4.0 * self.settings.range,
        );
        let (cov, per, along, gap) = match &self.contour {
            Some(c) => {
                let mut per = vec![0usize; c.pieces.len()];
                for i in 0..n {
                    if self.within[i] && self.piece[i] < per.len() {
                        per[self.piece[i]] += 1;
                    }
                }
                let cov = coverage(
                    &mut self.grid,
                    &self.coverage_samples,
                    truth.x,
                    truth.y,
                    truth.active,
                    self.settings.range,
                );
                // Robots the contour search did not reach (piece usize::MAX) belong to none.
                let on_piece: Vec<bool> = (0..n)
                    .map(|i| self.within[i] && self.piece[i] < per.len())
                    .collect();
                let along = spacing_cv_along_contour(
                    &mut self.grid,
                    truth.x,
                    truth.y,
                    &on_piece,
                    &self.piece,
                    4.0 * self.settings.range,
                );
                let gap = largest_gap_ratio(c, truth.x, truth.y, &on_piece);
                (cov, per, along, gap)
            }
            None => (0.0, Vec::new(), None, None),
        };
        PhaseSummary {
            shape: name,
            start_s: self.on_period(start),
            end_s: self.on_period(self.time()),
            convergence_time_s: self
                .tracker
                .converged_since()
                .map(|t| self.on_period((t - start).max(0.0))),
            fraction_within_delta: m.fraction_within,
            delta_m: delta,
            spacing_cv: cv,
            spacing_cv_along_contour: along,
            largest_gap_ratio: gap,
            coverage: cov,
            mean_distance_m: m.mean_distance,
            max_distance_m: m.max_distance,
            robots_per_contour: per,
            energy: m.energy,
        }
    }

    /// One controller period: switch on schedule, sense, control, physics substeps, metrics.
    pub fn step(&mut self) -> Result<MacroStep, ComponentError> {
        let t = self.time();
        let half = 0.5 * self.settings.control_dt;
        let mut started = None;
        let t0 = Instant::now();
        let next = self.phase.map_or(0, |p| p + 1);
        if let Some(ph) = self.phases.get(next)
            && ph.start <= t + half
        {
            {
                self.controller.select(ph.index, ph.transform)?;
                self.phase = Some(next);
                self.tracker = ConvergenceTracker::default();
                started = Some(next);
                self.extract_contour();
            }
        }
        let t1 = Instant::now();
        self.plant
            .sense(self.settings.range, &mut self.controller.inputs);
        let t2 = Instant::now();
        self.controller.step(self.settings.control_dt)?;
        let t3 = Instant::now();
        let dt = self.settings.control_dt / self.settings.substeps as f64;
        for _ in 0..self.settings.substeps {
            self.plant.step(&self.controller.outputs, dt)?;
        }
        self.steps += 1;
        let t4 = Instant::now();
        let metrics = self.measure();
        let t5 = Instant::now();
        let tm = &mut self.timings;
        tm.switch_s += (t1 - t0).as_secs_f64();
        tm.sense_s += (t2 - t1).as_secs_f64();
        tm.control_s += (t3 - t2).as_secs_f64();
        tm.physics_s += (t4 - t3).as_secs_f64();
        tm.metrics_s += (t5 - t4).as_secs_f64();
        self.tracker.observe(metrics.t, metrics.fraction_within);
        Ok(MacroStep {
            metrics,
            phase_started: started,
        })
    }

    /// The zero contour of the controller's current function, and the coverage samples along
    /// it, for the metrics of the phase that starts now.
    fn extract_contour(&mut self) {
        self.contour = self
            .settings
            .metric_bounds
            .map(|b| ZeroContour::extract(self.controller.function(), b, contour_resolution(&b)));
        self.coverage_samples = self
            .contour
            .as_ref()
            .map(|c| {
                c.sample_along(COVERAGE_SPACING)
                    .into_iter()
                    .map(|(x, y, _)| (x, y))
                    .collect()
            })
            .unwrap_or_default();
    }

    /// Where the run is (for a snapshot of the whole run; plant and controller snapshot
    /// themselves).
    pub fn progress(&self) -> RunProgress {
        RunProgress {
            phase: self.phase,
            steps: self.steps,
            tracker: self.tracker,
        }
    }

    /// Puts the run back at `p`, once the plant and the controller have been restored to the
    /// same instant: the current phase's zero contour is extracted again from the controller's
    /// function (deterministic, so the metrics continue exactly), and the metrics recomputed.
    pub fn resume_at(&mut self, p: RunProgress) -> Result<StepMetrics, ComponentError> {
        if let Some(i) = p.phase
            && i >= self.phases.len()
        {
            return Err(ComponentError::BadSnapshot(format!(
                "phase {i} of a schedule of {} phases",
                self.phases.len()
            )));
        }
        self.phase = p.phase;
        self.steps = p.steps;
        self.tracker = p.tracker;
        if self.phase.is_some() {
            self.extract_contour();
        } else {
            self.contour = None;
            self.coverage_samples.clear();
        }
        Ok(self.measure())
    }

    /// Metrics of the current ground truth against the current function.
    pub fn measure(&mut self) -> StepMetrics {
        let truth = self.plant.truth();
        let n = truth.x.len();
        self.tf.resize(n, 0.0);
        self.tgx.resize(n, 0.0);
        self.tgy.resize(n, 0.0);
        self.tgn.resize(n, 0.0);
        // Remembered by the controller: without odometry its next step senses these positions.
        self.controller
            .eval_field(truth.x, truth.y, &mut self.tf, &mut self.tgx, &mut self.tgy);
        self.dist.resize(n, 0.0);
        self.piece.resize(n, 0);
        // The exact distance searches the contour's segment grid ring by ring, which costs the
        // square of the distance: robots the first-order estimate puts far beyond δ keep the
        // estimate (it decides nothing there but the mean distance).
        let far = NEAR_FACTOR * self.settings.delta;
        let contour = self.contour.as_ref().filter(|c| !c.is_empty());
        let (tf, tgx, tgy) = (&self.tf, &self.tgx, &self.tgy);
        let per_robot = |start: usize, tgn: &mut [f64], dist: &mut [f64], piece: &mut [usize]| {
            for (k, ((gn, d), p)) in tgn.iter_mut().zip(dist).zip(piece).enumerate() {
                let i = start + k;
                *gn = tgx[i].hypot(tgy[i]);
                let est = distance_estimate(tf[i], *gn);
                (*d, *p) = match contour {
                    Some(c) if est <= far => c.distance(truth.x[i], truth.y[i]),
                    _ => (est, usize::MAX),
                };
            }
        };
        // Each robot's distance is its own: chunks on the pool give the serial loop's bits.
        if n > METRICS_CHUNK {
            use rayon::prelude::*;
            (
                self.tgn.par_chunks_mut(METRICS_CHUNK),
                self.dist.par_chunks_mut(METRICS_CHUNK),
                self.piece.par_chunks_mut(METRICS_CHUNK),
            )
                .into_par_iter()
                .enumerate()
                .for_each(|(c, (g, d, p))| per_robot(c * METRICS_CHUNK, g, d, p));
        } else {
            per_robot(0, &mut self.tgn, &mut self.dist, &mut self.piece);
        }
        step_metrics(
            self.on_period(self.time()),
            self.controller.params().k,
            self.settings.delta,
            &self.tf,
            &self.dist,
            truth.vx,
            truth.vy,
            truth.active,
        )
    }
}

/// `t` (s) printed at the resolution of a controller period `dt`: as many decimals as `dt`
/// has (three for a period such as 1/60 s that has no short decimal), trailing zeros dropped:
/// `299.9` for 2999 periods of 0.1 s, never `299.90000000000003`.
pub fn time_text(t: f64, dt: f64) -> String {
    let decimals = if dt.is_finite() && dt > 0.0 {
        (0..=6)
            .find(|&d| {
                let scaled = dt * 10f64.powi(d);
                (scaled - scaled.round()).abs() < 1e-9 * scaled.max(1.0)
            })
            .unwrap_or(3)
    } else {
        6
    } as usize;
    let text = format!("{t:.decimals$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    };
    if text == "-0" { "0".to_string() } else { text }
}

/// `n` and the noun, singular for one: `1 function switch`, `2 function switches`.
pub fn count_text(n: u64, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// Runs `f` on a worker thread of rayon's global pool (inline when already on one), and
/// returns its result. Wrap a simulation loop in it.
///
/// A run alternates serial work (rapier's step, the trap escape's draws, logging) with
/// parallel sections (field, sensing, control law, metrics). Stepped from a thread outside
/// the pool, every section is handed to the pool while that thread sleeps: on two cores its
/// workers must wake each time (they have gone to sleep during the serial physics), and a
/// third thread competes for the cores. Stepped from a worker, the loop's own thread takes
/// part in each section (`examples/coupled_step.rs` with and without `IN_POOL=1` compares the
/// two). Results are the same bits either way: each parallel section is deterministic for any
/// number of threads.
pub fn on_pool<R: Send>(f: impl FnOnce() -> R + Send) -> R {
    rayon::scope(|_| f())
}

/// A controller library, the phases that index it, and the shapes behind it.
pub type ResolvedSchedule = (Vec<LibraryEntry>, Vec<Phase>, Vec<Shape>);

/// The shapes of a scenario's schedule, loaded once each: the controller's library, the
/// resolved phases, and the shapes themselves (for drawing).
pub fn resolve_schedule(s: &Scenario) -> Result<ResolvedSchedule, ScenarioError> {
    use rayon::prelude::*;
    let entries = s.phases();
    // Each distinct shape once, in order of first use, with the entry that names it first;
    // and for each entry, the index of its shape in that list.
    let mut first_use: Vec<&crate::scenario::ScheduleEntry> = Vec::new();
    let mut index_of = Vec::with_capacity(entries.len());
    for (_, _, e) in &entries {
        let same = |f: &&crate::scenario::ScheduleEntry| f.shape.get_ref() == e.shape.get_ref();
        index_of.push(first_use.iter().position(same).unwrap_or_else(|| {
            first_use.push(e);
            first_use.len() - 1
        }));
    }
    // Built side by side: refining a letter's constraints takes a few tenths of a second, the
    // largest part of a run's set-up. The first failure in schedule order is the one reported.
    crate::stage::enter(|| {
        let names: Vec<&str> = first_use
            .iter()
            .map(|e| e.shape.get_ref().as_str())
            .collect();
        format!("sampling and fitting the shapes {}", names.join(", "))
    });
    let built: Vec<Result<Shape, _>> = first_use
        .par_iter()
        .map(|e| match s.provided_shapes.get(e.shape.get_ref()) {
            Some(shape) => Ok(shape.clone()),
            None => Shape::load(&s.shape_location(e.shape.get_ref())),
        })
        .collect();
    let mut library: Vec<LibraryEntry> = Vec::with_capacity(built.len());
    let mut shapes: Vec<Shape> = Vec::with_capacity(built.len());
    for (e, shape) in first_use.iter().zip(built) {
        let shape = shape.map_err(|err| s.error_at(Some(e.shape.span()), err.to_string()))?;
        library.push(LibraryEntry {
            name: e.shape.get_ref().clone(),
            function: shape.function.clone(),
        });
        shapes.push(shape);
    }
    let mut phases = Vec::with_capacity(entries.len());
    for ((start, end, e), index) in entries.into_iter().zip(index_of) {
        phases.push(Phase {
            name: e.shape.get_ref().clone(),
            index: index as i64,
            transform: e.transform,
            start,
            end,
        });
    }
    Ok((library, phases, shapes))
}

/// Run settings of a scenario.
pub fn settings_of(s: &Scenario) -> RunSettings {
    RunSettings {
        control_dt: 1.0 / s.rates.controller_hz,
        substeps: s.rates.substeps(),
        range: s.sensing_range(),
        delta: s.metrics.delta,
        metric_bounds: Some(s.arena),
    }
}

/// A point-mass run of a scenario (its `robots.model` must be `point-mass`).
pub fn point_mass_runner(
    s: &Scenario,
) -> Result<(Runner<PointMassWorld>, Vec<Shape>), ScenarioError> {
    let n = s.robot_count();
    let poses = s
        .robots
        .initial
        .sample(n, s.seed)
        .map_err(|e| s.error_at(None, format!("[robots] {e}")))?;
    let (library, phases, shapes) = resolve_schedule(s)?;
    let mut plant = s.point_mass;
    plant.arena = Some(s.arena);
    crate::stage::enter(|| format!("building the point-mass world and controller for {n} robots"));
    let world = PointMassWorld::new(plant, &poses);
    let params = crate::params::ControllerParams {
        seed: s.seed,
        ..s.controller
    };
    let ctrl = SwarmController::new(n, s.sensing.max_neighbours, params, library)
        .map_err(|e| s.error_at(None, e.to_string()))?;
    let runner = Runner::new(world, ctrl, settings_of(s), phases)
        .map_err(|e| s.error_at(None, e.to_string()))?;
    Ok((runner, shapes))
}

#[cfg(test)]
mod tests {
    use super::{count_text, time_text};

    #[test]
    fn times_print_at_the_controllers_resolution() {
        assert_eq!(time_text(2999.0 * 0.1, 0.1), "299.9");
        assert_eq!(time_text(0.0, 0.1), "0");
        assert_eq!(time_text(12.0, 0.1), "12");
        assert_eq!(time_text(3.0 * 0.05, 0.05), "0.15");
        assert_eq!(time_text(7.0 / 60.0, 1.0 / 60.0), "0.117");
        assert_eq!(
            count_text(1, "function switch", "function switches"),
            "1 function switch"
        );
        assert_eq!(
            count_text(0, "function switch", "function switches"),
            "0 function switches"
        );
    }

    #[test]
    fn on_pool_runs_on_a_pool_thread_and_returns_the_result() {
        assert_eq!(rayon::current_thread_index(), None);
        let (on_worker, v) = super::on_pool(|| (rayon::current_thread_index().is_some(), 41 + 1));
        assert!(on_worker);
        assert_eq!(v, 42);
        // Nested: inline on the same worker.
        let nested = super::on_pool(|| {
            let outer = rayon::current_thread_index();
            super::on_pool(move || rayon::current_thread_index() == outer)
        });
        assert!(nested);
    }
}
