//! A run's phase figures into its folder, for every face at once.

use std::path::{Path, PathBuf};

use isoswarm_core::contour::ZeroContour;
use isoswarm_core::scenario::{RobotModel, Scenario};
use isoswarm_core::sim::{PhaseSummary, contour_resolution};
use isoswarm_run::FolderRun;

use crate::{FigureError, Framing, PhaseFigure, RobotGlyph};

/// How robots of scenario `s` are drawn: the point-mass disc or the ER1 footprint.
pub fn robot_glyph(s: &Scenario) -> RobotGlyph {
    match s.robots.model {
        RobotModel::PointMass => RobotGlyph::Disc(s.point_mass.radius),
        RobotModel::Er1 => {
            // The footprint of the robot `run_in_folder` simulates.
            let r = isoswarm_world::Er1Params::default();
            RobotGlyph::Box(r.footprint_length, r.footprint_width, r.footprint_center_x)
        }
    }
}

/// The caption of a phase figure: the phase's label ([`isoswarm_run::phase_label`]) in three
/// lines: the phase and its robots, convergence and coverage, then the spacing figures.
pub fn phase_caption(robots: usize, phase: &PhaseSummary) -> Vec<String> {
    let label = isoswarm_run::phase_label(robots, phase);
    let lines: [&[usize]; 3] = [&[0, 1], &[2, 4], &[3]];
    lines
        .iter()
        .map(|idx| {
            idx.iter()
                .filter_map(|&i| label.get(i).cloned())
                .collect::<Vec<_>>()
                .join("  ·  ")
        })
        .filter(|l| !l.is_empty())
        .collect()
}

/// Writes each phase as it ended into `out`: `NN_<shape>.png` and `NN_<shape>.svg`, `width`
/// pixels wide. Returns the PNGs written.
pub fn save_phase_figures(
    s: &Scenario,
    run: &FolderRun,
    out: &Path,
    width: u32,
    framing: Framing,
) -> Result<Vec<PathBuf>, FigureError> {
    let glyph = robot_glyph(s);
    let mut written = Vec::new();
    for end in &run.phase_ends {
        let contour = end.contour.clone().unwrap_or_else(|| {
            ZeroContour::extract(&end.function, s.arena, contour_resolution(&s.arena))
        });
        let figure = PhaseFigure {
            function: &end.function,
            contour: &contour,
            robots: &end.poses,
            glyph,
            caption: phase_caption(run.summary.robots, &run.summary.phases[end.phase]),
            arena: s.arena,
            framing,
        };
        // A shape given as a path is named by its file's stem (`sub/sq.toml` is `sq`), made
        // safe for a file name.
        let stem = std::path::Path::new(&end.name)
            .file_stem()
            .map_or(end.name.clone(), |s| s.to_string_lossy().into_owned());
        let path = out.join(format!(
            "{:02}_{}.png",
            end.phase + 1,
            isoswarm_run::safe_name(&stem, "shape")
        ));
        figure.save(&path, width)?;
        written.push(path);
    }
    Ok(written)
}

/// Removes the phase figures (`NN_<shape>.png` and `.svg`) a previous run left in `out`, so
/// none of them sits beside this run's files.
pub fn remove_old_pictures(out: &Path) -> Result<(), FigureError> {
    let Ok(entries) = std::fs::read_dir(out) else {
        return Ok(());
    };
    for e in entries.flatten() {
        let name = e.file_name();
        let name = name.to_string_lossy();
        let b = name.as_bytes();
        if b.len() > 7
            && b[0].is_ascii_digit()
            && b[1].is_ascii_digit()
            && b[2] == b'_'
            && (name.ends_with(".png") || name.ends_with(".svg"))
        {
            std::fs::remove_file(e.path()).map_err(|source| FigureError::Io {
                path: e.path(),
                source,
            })?;
        }
    }
    Ok(())
}

/// A run into a folder with its pictures ([`run_with_pictures`]).
#[derive(Debug)]
pub struct FinishedRun {
    /// The run (its summary's wall times include the pictures).
    pub run: FolderRun,
    /// The phase figures (PNGs; an SVG beside each).
    pub figures: Vec<PathBuf>,
    /// `summary.json`, written after the pictures.
    pub summary_path: PathBuf,
}

/// Why [`run_with_pictures`] stopped.
#[derive(Debug, thiserror::Error)]
pub enum FolderError {
    /// The run.
    #[error(transparent)]
    Run(#[from] isoswarm_run::RunError),
    /// The pictures.
    #[error(transparent)]
    Figure(#[from] FigureError),
}

/// What `isoswarm run` does, for every face: removes the pictures a previous run left in
/// `out`, runs `s` into it ([`isoswarm_run::run_in_folder_live`]: the trace), draws each phase
/// as it ended ([`save_phase_figures`]), and writes `summary.json` with the drawing's wall time
/// counted. Stopped by `stop`, it still draws the phases that started and writes the summary.
#[allow(clippy::too_many_arguments)]
pub fn run_with_pictures(
    s: &Scenario,
    out: &Path,
    stop: &std::sync::atomic::AtomicBool,
    progress: impl FnMut(&isoswarm_run::Progress),
    live: Option<isoswarm_run::live::Live<'_>>,
    width: u32,
    framing: Framing,
) -> Result<FinishedRun, FolderError> {
    crate::check_width(width)?;
    remove_old_pictures(out)?;
    let mut run = isoswarm_run::run_in_folder_live(s, out, stop, progress, live)?;
    let drawing = std::time::Instant::now();
    let figures = save_phase_figures(s, &run, out, width, framing)?;
    let summary = &mut run.summary;
    summary.time.pictures_s = drawing.elapsed().as_secs_f64();
    summary.wall_seconds += summary.time.pictures_s;
    summary.real_time_factor = summary.sim_seconds / summary.wall_seconds.max(1e-9);
    let summary_path = summary.write(out)?;
    Ok(FinishedRun {
        run,
        figures,
        summary_path,
    })
}

impl FinishedRun {
    /// The lines `isoswarm run` prints when the run is over, as every face prints them: the
    /// trace, the table, where the wall time went, the summary, and how far an interrupted
    /// run got.
    pub fn report(&self) -> Vec<String> {
        let run = &self.run;
        let summary = &run.summary;
        let mut lines = vec![format!(
            "wrote {} ({:.1} MB, {} messages)",
            run.trace_path.display(),
            run.trace.bytes as f64 / 1e6,
            run.trace.total_messages()
        )];
        lines.extend(summary.table().lines().map(str::to_string));
        let (time, st) = (&summary.time, &summary.time.steps);
        lines.push(format!(
            "time: set-up {:.2} s, physics {:.2} s, sensing {:.2} s, controller {:.2} s, metrics {:.2} s, \
             switches {:.2} s, logging {:.2} s, pictures {:.2} s{}",
            time.setup_s,
            st.physics_s,
            st.sense_s,
            st.control_s,
            st.metrics_s,
            st.switch_s,
            time.logging_s,
            time.pictures_s,
            if time.pacing_s > 0.0 {
                format!(", live pace and viewers {:.2} s", time.pacing_s)
            } else {
                String::new()
            }
        ));
        lines.push(format!(
            "wrote {} and {}",
            self.summary_path.display(),
            isoswarm_core::sim::count_text(
                self.figures.len() as u64,
                "phase figure",
                "phase figures"
            )
        ));
        if summary.interrupted {
            lines.push(format!(
                "interrupted at t = {:.1} s: the trace and summary cover the run so far",
                summary.sim_seconds
            ));
        }
        lines
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_caption_holds_every_figure_of_the_label_on_lines_that_fit_the_figure() {
        let p = PhaseSummary {
            shape: "LUIZ".into(),
            start_s: 240.0,
            end_s: 300.0,
            convergence_time_s: Some(23.9),
            fraction_within_delta: 1.0,
            delta_m: 0.2,
            spacing_cv: Some(0.25),
            spacing_cv_along_contour: Some(0.23),
            largest_gap_ratio: Some(17.4),
            coverage: 0.894,
            mean_distance_m: 0.001,
            max_distance_m: 0.01,
            robots_per_contour: vec![35, 20],
            energy: 0.0,
        };
        let caption = phase_caption(1000, &p);
        let label = isoswarm_run::phase_label(1000, &p);
        assert_eq!(caption.len(), 3);
        for item in &label {
            assert_eq!(
                caption.iter().filter(|l| l.contains(item)).count(),
                1,
                "{item}"
            );
        }
        // 1200 px at the caption's font holds about 85 characters.
        for line in &caption {
            assert!(line.chars().count() <= 80, "{line}");
        }
    }
}
