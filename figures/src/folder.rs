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

/// The caption of a phase figure: the phase's label ([`isoswarm_run::phase_label`]) in two
/// lines.
pub fn phase_caption(robots: usize, phase: &PhaseSummary) -> Vec<String> {
    let label = isoswarm_run::phase_label(robots, phase);
    let (head, tail) = label.split_at(label.len().min(2));
    [head, tail]
        .iter()
        .filter(|l| !l.is_empty())
        .map(|l| l.join("  ·  "))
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
