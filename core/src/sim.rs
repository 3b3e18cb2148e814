//! The fixed-step master that couples a plant with the controller: sense, switch functions on
//! schedule, step the controller at its rate, hold its commands over the plant's substeps.
//!
//! Any plant that implements [`Plant`] runs here: the core's point-mass world, and the rapier
//! world of ER1s in `isoswarm-world`.

use serde::{Deserialize, Serialize};

use crate::controller::SwarmController;
use crate::error::ComponentError;
use crate::frame::{ControlOutput, SensorFrame};
use crate::implicit::Similarity;
use crate::metrics::{ConvergenceTracker, StepMetrics, step_metrics};
use crate::pointmass::PointMassWorld;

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
    fn step(&mut self, commands: &ControlOutput, dt: f64);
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
    fn step(&mut self, commands: &ControlOutput, dt: f64) {
        PointMassWorld::step(self, &commands.ax, &commands.ay, dt)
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
    tf: Vec<f64>,
    tgx: Vec<f64>,
    tgy: Vec<f64>,
    tgn: Vec<f64>,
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
            tf: vec![0.0; n],
            tgx: vec![0.0; n],
            tgy: vec![0.0; n],
            tgn: vec![0.0; n],
        })
    }

    /// Simulated time (s): macro steps × control period (no accumulated rounding).
    pub fn time(&self) -> f64 {
        self.steps as f64 * self.settings.control_dt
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

    /// One controller period: switch on schedule, sense, control, physics substeps, metrics.
    pub fn step(&mut self) -> Result<MacroStep, ComponentError> {
        let t = self.time();
        let half = 0.5 * self.settings.control_dt;
        let mut started = None;
        let next = self.phase.map_or(0, |p| p + 1);
        if let Some(ph) = self.phases.get(next) {
            if ph.start <= t + half {
                self.controller.select(ph.index, ph.transform)?;
                self.phase = Some(next);
                self.tracker = ConvergenceTracker::default();
                started = Some(next);
            }
        }
        self.plant
            .sense(self.settings.range, &mut self.controller.inputs);
        self.controller.step(self.settings.control_dt)?;
        let dt = self.settings.control_dt / self.settings.substeps as f64;
        for _ in 0..self.settings.substeps {
            self.plant.step(&self.controller.outputs, dt);
        }
        self.steps += 1;
        let metrics = self.measure();
        self.tracker.observe(metrics.t, metrics.fraction_within);
        Ok(MacroStep {
            metrics,
            phase_started: started,
        })
    }

    /// Metrics of the current ground truth against the current function.
    pub fn measure(&mut self) -> StepMetrics {
        let truth = self.plant.truth();
        let n = truth.x.len();
        self.tf.resize(n, 0.0);
        self.tgx.resize(n, 0.0);
        self.tgy.resize(n, 0.0);
        self.tgn.resize(n, 0.0);
        self.controller.function().eval_batch_par(
            truth.x,
            truth.y,
            &mut self.tf,
            &mut self.tgx,
            &mut self.tgy,
        );
        for i in 0..n {
            self.tgn[i] = self.tgx[i].hypot(self.tgy[i]);
        }
        step_metrics(
            self.steps as f64 * self.settings.control_dt,
            self.controller.params().k,
            self.settings.delta,
            &self.tf,
            &self.tgn,
            truth.vx,
            truth.vy,
            truth.active,
        )
    }
}
