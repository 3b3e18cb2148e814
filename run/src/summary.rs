//! What a run reports: `summary.json` and the per-phase table, the same for every face.

use std::path::Path;

use isoswarm_core::metrics::CONVERGED_FRACTION;
use isoswarm_core::scenario::RobotModel;
use isoswarm_core::sim::{PhaseSummary, StepTimings};
use serde::{Deserialize, Serialize};

use crate::RunError;

/// A run's summary, as `summary.json` holds it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunSummary {
    /// Scenario name.
    pub scenario: String,
    /// Robot count.
    pub robots: usize,
    /// Robot model.
    pub model: RobotModel,
    /// Seed.
    pub seed: u64,
    /// Simulated time reached (s): the scenario's duration unless interrupted.
    pub sim_seconds: f64,
    /// Whether the run was stopped before its end (Ctrl-C, SIGTERM, a stop flag, a write
    /// that failed).
    pub interrupted: bool,
    /// Why an interrupted run stopped: the signal, or the write that failed (a full disk, a
    /// file-size cap). Absent for a run that reached its end.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stopped_by: Option<String>,
    /// Wall time of the whole run (s).
    pub wall_seconds: f64,
    /// Simulated over wall time.
    pub real_time_factor: f64,
    /// Where the wall time went (s).
    pub time: WallTime,
    /// Every phase that started, the last one up to where the run stopped.
    pub phases: Vec<PhaseSummary>,
}

/// Where the wall time of a run went (s).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct WallTime {
    /// Building the world, the controller and the shapes; creating the trace.
    pub setup_s: f64,
    /// The run loop's parts (see [`StepTimings`]).
    #[serde(flatten)]
    pub steps: StepTimings,
    /// Writing the trace (encoding, compression) and progress reports: the rest of the loop.
    pub logging_s: f64,
    /// A live run's waiting: for the pace set by its viewers (wall time × speed), while they
    /// paused it, and answering their requests (0 without `--live`).
    #[serde(default)]
    pub pacing_s: f64,
    /// Drawing the pictures of each phase (0 when none are drawn).
    pub pictures_s: f64,
}

impl RunSummary {
    /// The summary as `summary.json` holds it (pretty JSON and a final newline).
    pub fn to_json(&self) -> String {
        // Plain numbers, strings and options: serialising cannot fail.
        serde_json::to_string_pretty(self).expect("a run summary is plain data") + "\n"
    }

    /// Parses `summary.json` text.
    pub fn from_json(text: &str) -> Result<Self, serde_json::Error> {
        serde_json::from_str(text)
    }

    /// Writes `summary.json` into `dir`, through a temporary file renamed into place, so a
    /// reader never sees half a summary.
    pub fn write(&self, dir: &Path) -> Result<std::path::PathBuf, RunError> {
        let path = dir.join("summary.json");
        isoswarm_trace::output::write_atomically(&path, self.to_json().as_bytes()).map_err(
            |source| RunError::Io {
                path: path.clone(),
                source,
            },
        )?;
        Ok(path)
    }

    /// The table every face prints: a heading line, then a row per phase.
    pub fn table(&self) -> String {
        let model = match self.model {
            RobotModel::Er1 => "ER1",
            RobotModel::PointMass => "point-mass",
        };
        let mut out = format!(
            "{}: {} {model} robots, seed {}, {:.0} s simulated in {:.1} s (real-time factor {:.1}){}\n",
            self.scenario,
            self.robots,
            self.seed,
            self.sim_seconds,
            self.wall_seconds,
            self.real_time_factor,
            match (&self.stopped_by, self.interrupted) {
                (Some(why), true) => format!(", interrupted ({why})"),
                (None, true) => ", interrupted".to_string(),
                _ => String::new(),
            }
        );
        out += &format!(
            "{:<18} {:>8} {:>8} {:>9} {:>10} {:>9} {:>9} {:>9} {:>9} {:>9}  per contour\n",
            "shape",
            "start s",
            "conv. s",
            "within δ",
            "δ m",
            "mean d m",
            "spacing",
            "along",
            "gap",
            "coverage"
        );
        for p in &self.phases {
            out += &format!(
                "{:<18} {:>8.1} {:>8} {:>9} {:>10.2} {:>9.3} {:>9} {:>9} {:>9} {:>8.1}%  {:?}\n",
                p.shape,
                p.start_s,
                fmt_opt(p.convergence_time_s, 1),
                percent(p.fraction_within_delta),
                p.delta_m,
                p.mean_distance_m,
                fmt_opt(p.spacing_cv, 2),
                fmt_opt(p.spacing_cv_along_contour, 2),
                fmt_opt(p.largest_gap_ratio, 1),
                100.0 * p.coverage,
                p.robots_per_contour
            );
        }
        out
    }

    /// The lines drawn on a phase's picture.
    pub fn phase_label(&self, p: &PhaseSummary) -> Vec<String> {
        phase_label(self.robots, p)
    }
}

/// The line every face prints when `--robots` grew the start region and the arena by `k`.
pub fn density_note(robots: usize, k: f64) -> String {
    format!(
        "{robots} robots: start region and arena scaled by {k:.2} to keep the scenario's density"
    )
}

/// The lines drawn on the picture of phase `p` of a run of `robots` robots.
pub fn phase_label(robots: usize, p: &PhaseSummary) -> Vec<String> {
    vec![
        format!("{}  t = {:.0}-{:.0} s", p.shape, p.start_s, p.end_s),
        format!(
            "{} robots, {} within {:.2} m",
            robots,
            percent(p.fraction_within_delta),
            p.delta_m
        ),
        format!(
            "converged: {}",
            p.convergence_time_s
                .map_or("no".to_string(), |t| format!("{t:.1} s"))
        ),
        format!(
            "spacing CV {} (along contours {}), largest gap {} spacings",
            fmt_opt(p.spacing_cv, 2),
            fmt_opt(p.spacing_cv_along_contour, 2),
            fmt_opt(p.largest_gap_ratio, 1)
        ),
        format!("coverage {:.0}%", 100.0 * p.coverage),
    ]
}

/// `v` with `digits` decimals, `-` for none.
pub fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "-".to_string(), |x| format!("{x:.digits$}"))
}

/// A fraction as a percentage with one decimal, never rounded across the convergence
/// threshold: 94.96% reads 94.9%, so "converged" and the number agree.
pub fn percent(f: f64) -> String {
    let mut v = (f * 1000.0).floor() / 10.0;
    let t = 100.0 * CONVERGED_FRACTION;
    if f >= CONVERGED_FRACTION {
        v = v.max(t);
    } else {
        v = v.min(t - 0.1);
    }
    format!("{v:.1}%")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn percentages_never_round_across_the_threshold() {
        assert_eq!(percent(52.0 / 55.0), "94.5%");
        assert_eq!(percent(0.9499), "94.9%");
        assert_eq!(percent(0.94999999), "94.9%");
        assert_eq!(percent(19.0 / 20.0), "95.0%");
        assert_eq!(percent(1.0), "100.0%");
    }

    #[test]
    fn a_summary_survives_its_own_json() {
        let s = RunSummary {
            scenario: "x".into(),
            robots: 3,
            model: RobotModel::Er1,
            seed: 7,
            sim_seconds: 1.5,
            interrupted: true,
            stopped_by: Some("SIGTERM".into()),
            wall_seconds: 0.25,
            real_time_factor: 6.0,
            time: WallTime::default(),
            phases: vec![PhaseSummary {
                shape: "G".into(),
                start_s: 0.0,
                end_s: 1.5,
                convergence_time_s: None,
                fraction_within_delta: 0.5,
                delta_m: 0.2,
                spacing_cv: Some(0.1),
                spacing_cv_along_contour: Some(0.07),
                largest_gap_ratio: Some(3.25),
                coverage: 0.25,
                mean_distance_m: 0.3,
                max_distance_m: 0.9,
                robots_per_contour: vec![2, 1],
                energy: 1.25,
            }],
        };
        assert_eq!(RunSummary::from_json(&s.to_json()).unwrap(), s);
        let table = s.table();
        assert!(table.contains("interrupted (SIGTERM)"), "{table}");
        assert!(table.contains("50.0%"), "{table}");
        assert!(table.contains("along") && table.contains("0.07"), "{table}");
        assert!(table.contains("gap") && table.contains(" 3.2 "), "{table}");
    }
}
