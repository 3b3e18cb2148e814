//! Shapes: closed outlines in metres, the constraint points sampled from them, and the fitted
//! thin-plate-spline function whose zero contour traces them.
//!
//! A shape is authored as one or more closed outlines. Nested outlines make holes: inside and
//! outside are decided by the even-odd rule over all outlines, so the ring of an `O` is the
//! region inside the outer outline and outside the inner one. From the outlines the sampler
//! places
//!
//! * `on_curve` constraints of value 0 along the outlines, spread by arc length with extra
//!   density where the outline turns (`curvature_weight`),
//! * `inside` and `outside` constraints at `normal_offset` along the outline normal, whose value
//!   is the signed distance to the outline (−d inside, +d outside where the offset point's
//!   nearest outline point is the one it was offset from), so that the fitted function
//!   approximates a signed distance in metres near the curve and |∇f| ≈ 1 on its zero contour;
//!   the controller gains are tuned for that slope,
//! * optionally a `far_field` ring of outside constraints (value: distance to the outline),
//!   which keeps the thin-plate spline's affine part from taking the function negative far
//!   from the shape, where it would grow a spurious zero contour,
//! * and any explicit `[[constraint]]`s.
//!
//! # File format (TOML)
//!
//! ```toml
//! name = "P"
//! source = "authored for isoswarm after Fig. 3 of the paper (37 on the outline + 4 inside)"
//!
//! [sampling]
//! on_curve = 37          # constraints of value 0, spread over all outlines (at least 3 each)
//! curvature_weight = 1.0 # m of extra arc length per radian turned: denser where it bends
//! normal_offset = 0.6    # m, offset of generated inside/outside constraints along the normal
//! inside = 4             # generated inside constraints (value −distance)
//! outside = 0            # generated outside constraints (value +distance)
//!
//! [sampling.far_field]   # optional ring of outside constraints
//! centre = [0.0, 0.0]    # m (default: the centre of the outlines' bounding box)
//! radius = 11.0          # m, must lie outside the shape
//! count = 6
//!
//! [[outline]]            # a closed outline; the last point joins the first
//! points = [[-2.0, -6.0], [-2.0, 6.0], [2.0, 6.0], [2.0, -6.0]]
//! corner_radius = 0.8    # m: straight edges joined by circular arcs of this radius
//!
//! [[outline]]            # a hole (nested in the first outline)
//! points = [[-0.5, 1.0], [0.0, 3.0], [0.5, 1.0]]
//! smooth = true          # a closed centripetal Catmull-Rom spline through the points
//!
//! [[outline]]            # an analytic ellipse (here a second part, outside the first)
//! ellipse = { centre = [5.0, 0.0], semi_axes = [1.2, 0.7], rotation = 0.0 }
//!
//! [[constraint]]         # optional explicit constraints, kept as written
//! x = 0.0
//! y = -4.0
//! value = -1.0
//! ```
//!
//! Every table rejects unknown fields. An outline gives exactly one of `points` (with at most
//! one of `smooth = true` or `corner_radius`) and `ellipse`; a `points` outline needs at least
//! three points. Defaults: `curvature_weight = 0`, `normal_offset = 0.5`, `inside = 0`,
//! `outside = 0`, no far field, no explicit constraints; `source` defaults to empty, `name` is
//! required. Errors name the file (or `shape '<name>'` for a shipped one) and, for syntax and
//! schema errors, the line and column.
//!
//! Outlines must not cross themselves or each other; that is not checked for shape files,
//! but a drawing ([`drawn_spec`]) is refused when it does.
//!
//! # Shipped shapes
//!
//! [`Shape::builtin`] knows the paper's shapes, embedded in the library from `models/shapes/`
//! so that they load from any working directory: the letters `G`, `R`, `A`, `S`, `P` (Fig. 5),
//! the string `LUIZ` (Fig. 6, 7), and the ER1 experiment's `er1_ellipse` and
//! `er1_two_ellipses` (Fig. 9, 10). Each file's `source` says what its figures follow.
//!
//! The paper reports ~40 constraints a letter and 93 for `LUIZ`. With these outlines that is
//! not enough for a zero contour within 5 cm of the outline with |∇f| ≥ 0.4 on it: the shipped
//! letters use 80–101 constraints and `LUIZ` 180 (chosen with `examples/sampling_sweep.rs`).
//! The ER1 shapes keep the paper's 7 and 14 and trace their ellipses to about 15 cm.

mod check;
mod drawn;
mod format;
mod geometry;
mod sampling;

use std::path::Path;

use crate::contour::Bounds;
use crate::error::ShapeError;
use crate::implicit::{Constraint, FitReport, ImplicitFunction};

pub use check::{DELTA as CHECK_DELTA, FitCheck, MIN_WELL_DEPTH, check as check_fit};
pub use drawn::{
    DrawingBounds, MAX_DRAWN_OUTLINES, MAX_DRAWN_POINTS, SIMPLIFY_TOLERANCE, Stroke, drawn_spec,
    simplify_closed, spec_to_toml,
};
pub use format::{EllipseSpec, ExplicitConstraint, FarField, OutlineSpec, Sampling, ShapeSpec};

/// The shapes shipped with the library: (name, TOML text).
pub const BUILTIN: &[(&str, &str)] = &[
    ("G", include_str!("../../../models/shapes/G.toml")),
    ("R", include_str!("../../../models/shapes/R.toml")),
    ("A", include_str!("../../../models/shapes/A.toml")),
    ("S", include_str!("../../../models/shapes/S.toml")),
    ("P", include_str!("../../../models/shapes/P.toml")),
    ("LUIZ", include_str!("../../../models/shapes/LUIZ.toml")),
    (
        "er1_ellipse",
        include_str!("../../../models/shapes/er1_ellipse.toml"),
    ),
    (
        "er1_two_ellipses",
        include_str!("../../../models/shapes/er1_two_ellipses.toml"),
    ),
];

const BUILTIN_NAMES: &[&str] = &[
    "G",
    "R",
    "A",
    "S",
    "P",
    "LUIZ",
    "er1_ellipse",
    "er1_two_ellipses",
];

/// A shape: its authored outlines, the constraints sampled from them and the fitted function.
#[derive(Debug, Clone)]
pub struct Shape {
    /// Name.
    pub name: String,
    /// Where its figures come from.
    pub source: String,
    /// The dense authored curves (m), closed (the last point does not repeat the first), about
    /// 1 cm between points: for tests, drawing and point-in-polygon.
    pub outlines: Vec<Vec<[f64; 2]>>,
    /// The constraints the function interpolates.
    pub constraints: Vec<Constraint>,
    /// The fitted thin-plate-spline function.
    pub function: ImplicitFunction,
    /// What the fit measured.
    pub report: FitReport,
    /// What the controller will feel: the slope and well along the outline, the contour's
    /// pieces and its distance from the outline, and warnings naming their fix.
    pub check: FitCheck,
}

impl Shape {
    /// Names of the shipped shapes.
    pub fn builtin_names() -> &'static [&'static str] {
        BUILTIN_NAMES
    }

    /// A shipped shape by name (exact, case-sensitive).
    pub fn builtin(name: &str) -> Result<Shape, ShapeError> {
        let text = BUILTIN
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, t)| *t)
            .ok_or_else(|| ShapeError::UnknownShape {
                name: name.to_string(),
                known: BUILTIN_NAMES.join(", "),
            })?;
        Self::from_toml_str(text, &format!("shape '{name}'"))
    }

    /// A shipped shape if `name_or_path` names one, otherwise the shape file at that path.
    pub fn load(name_or_path: &str) -> Result<Shape, ShapeError> {
        if BUILTIN_NAMES.contains(&name_or_path) {
            return Self::builtin(name_or_path);
        }
        let p = Path::new(name_or_path);
        if !p.exists() && p.extension().is_none() && !name_or_path.contains(['/', '\\']) {
            // A bare word that is neither a file nor a shipped name: most likely a typo of a name.
            return Err(ShapeError::UnknownShape {
                name: name_or_path.to_string(),
                known: BUILTIN_NAMES.join(", "),
            });
        }
        Self::from_file(p)
    }

    /// Reads and builds the shape file at `path`.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Shape, ShapeError> {
        let path = path.as_ref();
        let shown = path.display().to_string();
        let text = crate::limits::read_text(path).map_err(|source| ShapeError::Io {
            path: shown.clone(),
            source,
        })?;
        Self::from_toml_str(&text, &shown)
    }

    /// Parses and builds a shape from TOML text; `origin` (a path, or a description) prefixes
    /// every error.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Shape, ShapeError> {
        Self::from_spec(&format::parse(text, origin)?, origin)
    }

    /// Builds a shape from a parsed specification.
    pub fn from_spec(spec: &ShapeSpec, origin: &str) -> Result<Shape, ShapeError> {
        let dense = format::dense_outlines(spec, origin)?;
        build(
            &spec.name,
            &spec.source,
            dense,
            &spec.sampling,
            &spec.constraint,
            origin,
        )
    }

    /// Builds a shape from polygon outlines (m, closed, at least three vertices each, straight
    /// edges) with the given sampling: the way to add a shape from code.
    pub fn from_polygons(
        name: &str,
        outlines: &[Vec<[f64; 2]>],
        sampling: &Sampling,
    ) -> Result<Shape, ShapeError> {
        let origin = format!("shape '{name}'");
        let mut dense = Vec::with_capacity(outlines.len());
        for (k, o) in outlines.iter().enumerate() {
            let spec = OutlineSpec {
                points: Some(o.clone()),
                smooth: false,
                rounding: None,
                corner_radius: None,
                ellipse: None,
            };
            dense.push(
                format::densify(&spec).map_err(|message| ShapeError::Invalid {
                    origin: origin.clone(),
                    message: format!("outline {k}: {message}"),
                })?,
            );
        }
        if dense.is_empty() {
            return Err(ShapeError::Invalid {
                origin,
                message: "no outline: a shape needs at least one closed outline".into(),
            });
        }
        build(name, "", dense, sampling, &[], &origin)
    }

    /// A circle of radius `r` (m) centred at (`cx`, `cy`): `n_on_curve` points evenly on it and
    /// one at the centre valued −r (its signed distance).
    pub fn circle(cx: f64, cy: f64, r: f64, n_on_curve: usize) -> Result<Shape, ShapeError> {
        Self::ellipse(cx, cy, r, r, 0.0, n_on_curve)
    }

    /// An ellipse with semi-axes `a`, `b` (m), rotated by `rotation` (rad) about its centre
    /// (`cx`, `cy`): `n_on_curve` points on it spread by arc length, and one at the centre
    /// valued −min(a, b) (its signed distance: the nearest outline points are the ends of the
    /// minor axis).
    pub fn ellipse(
        cx: f64,
        cy: f64,
        a: f64,
        b: f64,
        rotation: f64,
        n_on_curve: usize,
    ) -> Result<Shape, ShapeError> {
        let name = format!("ellipse({cx}, {cy}, {a}, {b}, {rotation})");
        let origin = format!("shape '{name}'");
        let spec = OutlineSpec {
            points: None,
            smooth: false,
            rounding: None,
            corner_radius: None,
            ellipse: Some(EllipseSpec {
                centre: [cx, cy],
                semi_axes: [a, b],
                rotation,
            }),
        };
        let dense = format::densify(&spec).map_err(|message| ShapeError::Invalid {
            origin: origin.clone(),
            message,
        })?;
        let centre = [ExplicitConstraint {
            x: cx,
            y: cy,
            value: Some(-a.min(b)),
        }];
        build(
            &name,
            "generated",
            vec![dense],
            &Sampling::on_curve(n_on_curve),
            &centre,
            &origin,
        )
    }

    /// Whether (`x`, `y`) is inside the shape: an odd number of outlines enclose it.
    pub fn contains(&self, x: f64, y: f64) -> bool {
        geometry::contains(&self.outlines, x, y)
    }

    /// Signed distance (m) from (`x`, `y`) to the authored outlines: negative inside.
    pub fn signed_distance(&self, x: f64, y: f64) -> f64 {
        geometry::signed_distance(&self.outlines, x, y)
    }

    /// Total length of the authored outlines (m).
    pub fn outline_length(&self) -> f64 {
        self.outlines
            .iter()
            .map(|o| geometry::closed_length(o))
            .sum()
    }

    /// Bounding box of the authored outlines.
    pub fn bounds(&self) -> Bounds {
        geometry::bounds_of(&self.outlines)
    }
}

/// Samples and fits the constraints of `dense` outlines into a shape.
fn build(
    name: &str,
    source: &str,
    dense: Vec<Vec<[f64; 2]>>,
    sampling: &Sampling,
    explicit: &[ExplicitConstraint],
    origin: &str,
) -> Result<Shape, ShapeError> {
    let (constraints, function, report) = sampling::fit(&dense, sampling, explicit, origin)?;
    let check = check::check(&function, &dense);
    if check.stray_pieces > 0 {
        return Err(ShapeError::Invalid {
            origin: origin.to_string(),
            message: format!(
                "the fitted zero contour has {} piece(s) the outline does not have (of {} \
                 pieces, each farther than {} m from the outline over most of its length), \
                 where robots would settle: add inside and outside constraints \
                 (sampling.inside, sampling.outside) or explicit ones where the stray arc lies",
                check.stray_pieces,
                check.pieces,
                check::DELTA
            ),
        });
    }
    Ok(Shape {
        name: name.to_string(),
        source: source.to_string(),
        outlines: dense,
        constraints,
        function,
        report,
        check,
    })
}
