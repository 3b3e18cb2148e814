//! isoswarm's pictures, drawn the same way for every face (the `isoswarm` command line and
//! the Python package):
//!
//! - [`PhaseFigure`]: a phase as it ended, like the paper's Fig. 5, fit for a paper: the
//!   function as a heat map in a diverging, colour-blind-safe map centred on 0 and scaled to
//!   the shape, its zero contour, the robots to scale with their heading (dots when the crowd
//!   would hide the shape), axes in metres, a scale bar, a colour bar and a caption; written
//!   as PNG and SVG ([`PhaseFigure::save`]);
//! - [`save_phase_figures`]: every phase of a [`FolderRun`](isoswarm_run::FolderRun) into
//!   its folder, what `isoswarm run` and `isoswarm.run_scenario` both call;
//! - [`GifWriter`]: animations with one palette and frame-difference encoding;
//! - [`fraction_within_plot`]: the seed plot of `isoswarm seeds`;
//! - [`style`]: the colours, font and sizes, shared with the Python package's matplotlib
//!   plots through [`style::matplotlib_rc`].
//!
//! Text is set in DejaVu Sans, embedded in the binary: a picture needs no system font.
//!
//! ```
//! use isoswarm_core::contour::{Bounds, ZeroContour};
//! use isoswarm_core::shapes::Shape;
//! use isoswarm_figures::{Framing, PhaseFigure, RobotGlyph};
//!
//! let shape = Shape::builtin("G").unwrap();
//! let arena = Bounds::square(10.0);
//! let contour = ZeroContour::extract(&shape.function, arena, 0.05);
//! let robots = [[0.0, 0.0, 0.5], [1.0, -2.0, 3.0]];
//! let figure = PhaseFigure {
//!     function: &shape.function,
//!     contour: &contour,
//!     robots: &robots,
//!     glyph: RobotGlyph::Disc(0.15),
//!     caption: vec!["G: two robots".into()],
//!     arena,
//!     framing: Framing::Swarm,
//! };
//! let svg = figure.to_svg(600).unwrap();
//! assert!(svg.contains("x (m)"));
//! let image = figure.to_rgb(600).unwrap();
//! assert_eq!(image.width, 600);
//! ```
#![warn(missing_docs)]

mod anim;
mod colour;
mod folder;
mod phase;
mod seeds;
pub mod style;

use std::path::PathBuf;

pub use anim::GifWriter;
pub use colour::{ColourRange, colour_limit, diverging};
pub use folder::{
    FinishedRun, FolderError, phase_caption, remove_old_pictures, robot_glyph, run_with_pictures,
    save_phase_figures,
};
pub use phase::{Backdrop, Framing, PhaseFigure, RobotGlyph, frame};
pub use seeds::{MAX_SEED_LINES, SeedPanel, fraction_within_plot};

/// The width of the phase figures `isoswarm run` and `run_scenario` write (px).
pub const DEFAULT_WIDTH: u32 = 1200;

/// Checks a figure width (px) before a run spends time on its way to the pictures.
pub fn check_width(width: u32) -> Result<(), FigureError> {
    if (240..=8192).contains(&width) {
        Ok(())
    } else {
        Err(FigureError::Invalid(format!(
            "figure width must be between 240 and 8192 pixels, got {width}"
        )))
    }
}

/// Why a picture could not be drawn or written.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// The drawing backend failed.
    #[error("cannot draw {what}: {message}")]
    Draw {
        /// What was drawn.
        what: String,
        /// The backend's message.
        message: String,
    },
    /// A size or value is out of range.
    #[error("{0}")]
    Invalid(String),
    /// A file cannot be written.
    #[error("cannot write {}: {source}", path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The GIF encoder failed.
    #[error("cannot encode the animation: {0}")]
    Gif(#[from] gif::EncodingError),
    /// The PNG encoder failed.
    #[error("cannot encode the PNG: {0}")]
    Png(#[from] png::EncodingError),
}

/// An RGB image, 3 bytes a pixel, rows top to bottom.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RgbImage {
    /// Width (px).
    pub width: u32,
    /// Height (px).
    pub height: u32,
    /// `width × height × 3` bytes.
    pub data: Vec<u8>,
}

impl RgbImage {
    /// The image as PNG bytes.
    pub fn to_png(&self) -> Result<Vec<u8>, FigureError> {
        let mut out = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut out, self.width, self.height);
            enc.set_color(png::ColorType::Rgb);
            enc.set_depth(png::BitDepth::Eight);
            enc.set_compression(png::Compression::Default);
            let mut w = enc.write_header()?;
            w.write_image_data(&self.data)?;
        }
        Ok(out)
    }
}

/// The embedded font, registered with plotters once per process.
fn register_font() -> Result<(), FigureError> {
    static OK: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *OK.get_or_init(|| {
        let font: &'static [u8] = include_bytes!("../fonts/DejaVuSans.ttf");
        plotters::style::register_font(style::FONT_NAME, plotters::style::FontStyle::Normal, font)
            .is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(FigureError::Invalid(
            "the embedded DejaVu Sans font does not parse".into(),
        ))
    }
}

/// Writes `bytes` to `path` through a temporary file beside it, so a failure leaves no
/// half-written picture.
fn write_file(path: &std::path::Path, bytes: &[u8]) -> Result<(), FigureError> {
    let io = |source| FigureError::Io {
        path: path.to_path_buf(),
        source,
    };
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".partial");
    let tmp = PathBuf::from(tmp);
    std::fs::write(&tmp, bytes).map_err(io)?;
    std::fs::rename(&tmp, path).map_err(io)
}

/// A backend error as a [`FigureError`].
fn draw_err<E: std::fmt::Display>(what: &str) -> impl Fn(E) -> FigureError + '_ {
    move |e| FigureError::Draw {
        what: what.to_string(),
        message: e.to_string(),
    }
}
