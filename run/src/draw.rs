//! Shapes a person draws while a run goes on: each accepted drawing is fitted as a shape
//! named `drawn_1`, `drawn_2`, … (the first free name), kept as a shape file in the run's
//! folder (`drawn_1.toml`, which `isoswarm shape` and scenarios read back to the same
//! function), and switched to like any shape, so the trace carries it and replays bit for bit;
//! its shape file is also attached to the trace (`shapes/drawn_1.toml`).

use std::path::{Path, PathBuf};
use std::sync::Mutex;

use isoswarm_core::contour::Bounds;
use isoswarm_core::shapes::{DrawingBounds, Shape, Stroke, drawn_spec, spec_to_toml};

/// What drawings must fit in, and where they are kept.
#[derive(Debug)]
pub struct Drawings {
    folder: Option<PathBuf>,
    bounds: DrawingBounds,
    run: String,
    /// Every drawing fitted so far: (name, shape file text).
    kept: Mutex<Vec<(String, String)>>,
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
            kept: Mutex::new(Vec::new()),
        }
    }

    /// Every drawing fitted so far, in order: (shape name, shape file text).
    pub fn kept(&self) -> Vec<(String, String)> {
        self.kept.lock().unwrap_or_else(|e| e.into_inner()).clone()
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
        let shape =
            Shape::from_spec(&spec, &format!("the drawing {name}")).map_err(|e| e.to_string())?;
        let text = spec_to_toml(
            &spec,
            &format!(
                "A shape {how} while run '{}' went on (t = {t:.1} s).\nFit it, switch to it or \
                 use it in a scenario as any shape file.",
                self.run
            ),
        );
        let file = match &self.folder {
            Some(dir) => {
                let path = dir.join(format!("{name}.toml"));
                isoswarm_core::output::write_atomically(&path, text.as_bytes())
                    .map_err(|e| format!("cannot keep the drawing in {}: {e}", path.display()))?;
                Some(path)
            }
            None => None,
        };
        self.kept
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push((name, text));
        Ok(Drawn { shape, file })
    }
}
