//! Shapes a person draws while a run goes on: each accepted drawing is fitted as a shape
//! named `drawn_1`, `drawn_2`, … (the first free name), kept as a shape file in the run's
//! folder (`drawn_1.toml`, which `isoswarm shape` and scenarios read back to the same
//! function), and switched to like any shape, so the trace carries it and replays bit for bit.

use std::path::{Path, PathBuf};

use isoswarm_core::contour::Bounds;
use isoswarm_core::shapes::{DrawingBounds, Shape, Stroke, drawn_spec, spec_to_toml};

/// What drawings must fit in, and where they are kept.
#[derive(Debug, Clone)]
pub struct Drawings {
    folder: Option<PathBuf>,
    bounds: DrawingBounds,
    run: String,
}

/// A drawing fitted as a shape.
#[derive(Debug)]
pub struct Drawn {
    /// The fitted shape.
    pub shape: Shape,
    /// Where its shape file was written, if the run keeps a folder.
    pub file: Option<PathBuf>,
}

impl Drawings {
    /// Drawings of run `run` within `arena`, no outline narrower than `robot_diameter` (m),
    /// kept in `folder` (none: in the run's library and trace only).
    pub fn new(folder: Option<&Path>, arena: Bounds, robot_diameter: f64, run: &str) -> Self {
        Self {
            folder: folder.map(Path::to_path_buf),
            bounds: DrawingBounds {
                arena,
                robot_diameter,
            },
            run: run.to_string(),
        }
    }

    /// The bounds a drawing must keep to.
    pub fn bounds(&self) -> &DrawingBounds {
        &self.bounds
    }

    /// Fits `outlines` drawn as `stroke` at simulated time `t` (s) under the first name
    /// `drawn_N` not in `taken`, and writes its shape file; nothing is written when it fails.
    pub fn fit(
        &self,
        t: f64,
        outlines: &[Vec<[f64; 2]>],
        stroke: Stroke,
        taken: &[String],
    ) -> Result<Drawn, String> {
        let name = (1..)
            .map(|n| format!("drawn_{n}"))
            .find(|n| !taken.contains(n))
            .expect("a free name");
        let how = match stroke {
            Stroke::Corners => "clicked",
            Stroke::Freehand => "drawn freehand",
        };
        let source = format!(
            "{how} in the live view of run '{}' at t = {t:.1} s",
            self.run
        );
        let spec = drawn_spec(&name, &source, outlines, stroke, &self.bounds)?;
        let shape = Shape::from_spec(&spec, &format!("the drawing {name}")).map_err(|e| {
            // The fit's own words, less the origin it repeats.
            e.to_string()
        })?;
        let file = match &self.folder {
            Some(dir) => {
                let path = dir.join(format!("{name}.toml"));
                let text = spec_to_toml(
                    &spec,
                    &format!(
                        "A shape {how} while run '{}' went on (t = {t:.1} s).\nFit it, switch to \
                         it or use it in a scenario as any shape file.",
                        self.run
                    ),
                );
                isoswarm_core::output::write_atomically(&path, text.as_bytes())
                    .map_err(|e| format!("cannot keep the drawing in {}: {e}", path.display()))?;
                Some(path)
            }
            None => None,
        };
        Ok(Drawn { shape, file })
    }
}
