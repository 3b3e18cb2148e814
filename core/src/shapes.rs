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
//! Outlines must not cross themselves or each other; that is not checked.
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

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::contour::Bounds;
use crate::error::ShapeError;
use crate::implicit::{Constraint, FitReport, ImplicitFunction};

/// The shapes shipped with the library: (name, TOML text).
pub const BUILTIN: &[(&str, &str)] = &[
    ("G", include_str!("../../models/shapes/G.toml")),
    ("R", include_str!("../../models/shapes/R.toml")),
    ("A", include_str!("../../models/shapes/A.toml")),
    ("S", include_str!("../../models/shapes/S.toml")),
    ("P", include_str!("../../models/shapes/P.toml")),
    ("LUIZ", include_str!("../../models/shapes/LUIZ.toml")),
    (
        "er1_ellipse",
        include_str!("../../models/shapes/er1_ellipse.toml"),
    ),
    (
        "er1_two_ellipses",
        include_str!("../../models/shapes/er1_two_ellipses.toml"),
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

/// Spacing of the dense authored curve (m): fine enough that it stands for the true outline in
/// centimetre-level tests.
const DENSE_SPACING: f64 = 0.01;

/// How constraints are sampled from a shape's outlines. See the [module docs](self).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sampling {
    /// Number of value-0 constraints spread along all outlines (at least 3 per outline).
    pub on_curve: usize,
    /// Extra arc length (m) counted per radian of turning when spreading the on-curve points:
    /// 0 spreads them by arc length alone.
    #[serde(default)]
    pub curvature_weight: f64,
    /// Distance (m) of generated inside and outside constraints from the outline, along its
    /// normal.
    #[serde(default = "default_offset")]
    pub normal_offset: f64,
    /// Number of generated inside constraints.
    #[serde(default)]
    pub inside: usize,
    /// Number of generated outside constraints.
    #[serde(default)]
    pub outside: usize,
    /// Optional ring of outside constraints far from the shape.
    #[serde(default)]
    pub far_field: Option<FarField>,
    /// Rounds of error equidistribution after the authored placement: each round fits, measures
    /// |f|/|∇f| along the dense outline and moves on-curve points towards the intervals where
    /// it is largest; the placement with the smallest worst deviation is kept. 0 keeps the
    /// authored placement. The count of constraints never changes.
    #[serde(default)]
    pub refine: usize,
}

fn default_offset() -> f64 {
    0.5
}

impl Sampling {
    /// `on_curve` points by arc length, nothing else.
    pub fn on_curve(n: usize) -> Self {
        Self {
            on_curve: n,
            curvature_weight: 0.0,
            normal_offset: default_offset(),
            inside: 0,
            outside: 0,
            far_field: None,
            refine: 0,
        }
    }
}

/// A ring of outside constraints, each valued at its distance to the outlines.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FarField {
    /// Ring centre (m); default the centre of the outlines' bounding box.
    #[serde(default)]
    pub centre: Option<[f64; 2]>,
    /// Ring radius (m).
    pub radius: f64,
    /// Number of constraints on the ring.
    pub count: usize,
}

/// An analytic ellipse outline.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EllipseSpec {
    /// Centre (m).
    pub centre: [f64; 2],
    /// Semi-axes `[a, b]` (m), along the rotated x and y axes.
    pub semi_axes: [f64; 2],
    /// Rotation (rad), counter-clockwise.
    #[serde(default)]
    pub rotation: f64,
}

/// One authored closed outline, as written in a shape file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutlineSpec {
    /// Polygon vertices or spline control points (m); the outline closes by itself.
    #[serde(default)]
    pub points: Option<Vec<[f64; 2]>>,
    /// Whether the points are control points of a closed centripetal Catmull-Rom spline.
    #[serde(default)]
    pub smooth: bool,
    /// With `smooth = true`: the points are polygon corners to be rounded. Every corner that
    /// turns by more than 20° is replaced by two control points `rounding` m along its edges
    /// (at most a third of either edge), and edges longer than `2·rounding` get evenly spaced
    /// control points, so the spline keeps straight edges straight and bends smoothly, with
    /// continuous tangent, through each corner over about `2·rounding` of arc.
    #[serde(default)]
    pub rounding: Option<f64>,
    /// Radius (m) of the circular arcs that round every polygon corner (clamped where an edge
    /// is too short for it).
    #[serde(default)]
    pub corner_radius: Option<f64>,
    /// An analytic ellipse instead of points.
    #[serde(default)]
    pub ellipse: Option<EllipseSpec>,
}

/// An explicit constraint as written in a shape file.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExplicitConstraint {
    /// x (m).
    pub x: f64,
    /// y (m).
    pub y: f64,
    /// Value: 0 on the curve, negative inside, positive outside. Omitted: the signed distance
    /// from (x, y) to the outlines.
    #[serde(default)]
    pub value: Option<f64>,
}

/// A whole shape file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShapeSpec {
    /// Shape name.
    pub name: String,
    /// Where the shape's figures come from.
    #[serde(default)]
    pub source: String,
    /// How constraints are sampled from the outlines.
    pub sampling: Sampling,
    /// The closed outlines.
    #[serde(default)]
    pub outline: Vec<OutlineSpec>,
    /// Explicit extra constraints.
    #[serde(default)]
    pub constraint: Vec<ExplicitConstraint>,
}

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
        let text = std::fs::read_to_string(path).map_err(|source| ShapeError::Io {
            path: shown.clone(),
            source,
        })?;
        Self::from_toml_str(&text, &shown)
    }

    /// Parses and builds a shape from TOML text; `origin` (a path, or a description) prefixes
    /// every error.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Shape, ShapeError> {
        let spec: ShapeSpec = toml::from_str(text).map_err(|e| ShapeError::Parse {
            origin: origin.to_string(),
            message: e.to_string().trim_end().to_string(),
        })?;
        Self::from_spec(&spec, origin)
    }

    /// Builds a shape from a parsed specification.
    pub fn from_spec(spec: &ShapeSpec, origin: &str) -> Result<Shape, ShapeError> {
        let invalid = |message: String| ShapeError::Invalid {
            origin: origin.to_string(),
            message,
        };
        if spec.outline.is_empty() {
            return Err(invalid(
                "no [[outline]]: a shape needs at least one closed outline".into(),
            ));
        }
        let mut dense = Vec::with_capacity(spec.outline.len());
        for (k, o) in spec.outline.iter().enumerate() {
            dense.push(densify(o).map_err(|m| invalid(format!("outline {k}: {m}")))?);
        }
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
            dense.push(densify(&spec).map_err(|message| ShapeError::Invalid {
                origin: origin.clone(),
                message: format!("outline {k}: {message}"),
            })?);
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
        let dense = densify(&spec).map_err(|message| ShapeError::Invalid {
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
        contains(&self.outlines, x, y)
    }

    /// Signed distance (m) from (`x`, `y`) to the authored outlines: negative inside.
    pub fn signed_distance(&self, x: f64, y: f64) -> f64 {
        signed_distance(&self.outlines, x, y)
    }

    /// Total length of the authored outlines (m).
    pub fn outline_length(&self) -> f64 {
        self.outlines.iter().map(|o| closed_length(o)).sum()
    }

    /// Bounding box of the authored outlines.
    pub fn bounds(&self) -> Bounds {
        bounds_of(&self.outlines)
    }
}

fn build(
    name: &str,
    source: &str,
    dense: Vec<Vec<[f64; 2]>>,
    sampling: &Sampling,
    explicit: &[ExplicitConstraint],
    origin: &str,
) -> Result<Shape, ShapeError> {
    let invalid = |message: String| ShapeError::Invalid {
        origin: origin.to_string(),
        message,
    };
    validate_sampling(sampling, dense.len()).map_err(invalid)?;
    // Fixed constraints: the far-field ring and the explicit ones.
    let mut fixed = Vec::new();
    if let Some(ff) = &sampling.far_field {
        let b = bounds_of(&dense);
        let [cx, cy] = ff
            .centre
            .unwrap_or([0.5 * (b.min_x + b.max_x), 0.5 * (b.min_y + b.max_y)]);
        for i in 0..ff.count {
            let a = i as f64 / ff.count as f64 * std::f64::consts::TAU;
            let (x, y) = (cx + ff.radius * a.cos(), cy + ff.radius * a.sin());
            let sd = signed_distance(&dense, x, y);
            if sd <= 0.0 {
                return Err(invalid(format!(
                    "far_field point {i} at ({x:.3}, {y:.3}) m is inside the shape: the ring \
                     (radius {} m) must enclose every outline",
                    ff.radius
                )));
            }
            fixed.push(Constraint::new(x, y, sd));
        }
    }
    for (i, c) in explicit.iter().enumerate() {
        let value = match c.value {
            Some(v) => v,
            None => signed_distance(&dense, c.x, c.y),
        };
        if !(c.x.is_finite() && c.y.is_finite() && value.is_finite()) {
            return Err(invalid(format!(
                "constraint {i} has a non-finite coordinate or value"
            )));
        }
        fixed.push(Constraint::new(c.x, c.y, value));
    }

    // Base density: arc length plus `curvature_weight` per radian turned, per dense segment.
    let base: Vec<Vec<f64>> = dense
        .iter()
        .map(|o| {
            let m = o.len();
            (0..m)
                .map(|i| {
                    let (a, b) = (o[i], o[(i + 1) % m]);
                    let ds = (b[0] - a[0]).hypot(b[1] - a[1]);
                    // The turning at both ends, split equally between their two segments.
                    ds + sampling.curvature_weight * 0.5 * (turning(o, i) + turning(o, (i + 1) % m))
                })
                .collect()
        })
        .collect();
    let mut density = base.clone();
    let mut best: Option<(f64, Vec<Constraint>, ImplicitFunction, FitReport)> = None;
    for iteration in 0..=sampling.refine {
        let on = place_on_curve(&dense, sampling.on_curve, &density);
        let constraints = match offset_constraints(&dense, &on, sampling) {
            Ok(mut c) => {
                c.extend_from_slice(&fixed);
                c
            }
            // Only the authored placement must work; a refinement step that would need an
            // unusable offset point ends the refinement.
            Err(m) if iteration == 0 => return Err(invalid(m)),
            Err(_) => break,
        };
        let (function, report) = match ImplicitFunction::fit(&constraints) {
            Ok(r) => r,
            Err(source) if iteration == 0 => {
                return Err(ShapeError::Fit {
                    origin: origin.to_string(),
                    source,
                });
            }
            Err(_) => break,
        };
        if sampling.refine == 0 {
            best = Some((0.0, constraints, function, report));
            break;
        }
        let errors: Vec<Vec<f64>> = dense
            .iter()
            .map(|o| first_order_distance(&function, o))
            .collect();
        let worst = errors.iter().flatten().fold(0.0_f64, |a, &b| a.max(b));
        if best.as_ref().is_none_or(|b| worst < b.0) {
            best = Some((worst, constraints, function, report));
        }
        equidistribute(&mut density, &base, &on, &errors);
    }
    let (_, constraints, function, report) = best.expect("iteration 0 either returns or sets best");
    Ok(Shape {
        name: name.to_string(),
        source: source.to_string(),
        outlines: dense,
        constraints,
        function,
        report,
    })
}

/// |f| / |∇f| at every vertex: the first-order distance from the vertex to the zero contour.
fn first_order_distance(f: &ImplicitFunction, o: &[[f64; 2]]) -> Vec<f64> {
    let xs: Vec<f64> = o.iter().map(|p| p[0]).collect();
    let ys: Vec<f64> = o.iter().map(|p| p[1]).collect();
    let n = xs.len();
    let (mut v, mut gx, mut gy) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    f.eval_batch(&xs, &ys, &mut v, &mut gx, &mut gy);
    (0..n)
        .map(|i| v[i].abs() / gx[i].hypot(gy[i]).max(1e-12))
        .collect()
}

/// One step of error equidistribution: between each pair of consecutive on-curve points the
/// density is scaled by the square root of that interval's worst error relative to the
/// geometric mean over all intervals, so points migrate to where the contour strays (for a
/// smooth curve the deviation falls roughly with the square of the spacing). The scale stays
/// within [1/20, 20] of the authored density.
fn equidistribute(
    density: &mut [Vec<f64>],
    base: &[Vec<f64>],
    on: &[OnCurve],
    errors: &[Vec<f64>],
) {
    let mut intervals: Vec<(usize, usize, usize, f64)> = Vec::new();
    for (oi, o) in errors.iter().enumerate() {
        let idx: Vec<usize> = on
            .iter()
            .filter(|p| p.outline == oi)
            .map(|p| p.index)
            .collect();
        let m = o.len();
        for k in 0..idx.len() {
            let (a, b) = (idx[k], idx[(k + 1) % idx.len()]);
            let len = if b > a { b - a } else { b + m - a };
            let worst = (0..=len).map(|d| o[(a + d) % m]).fold(0.0_f64, f64::max);
            intervals.push((oi, a, len, worst.max(1e-6)));
        }
    }
    if intervals.is_empty() {
        return;
    }
    let log_mean = intervals.iter().map(|i| i.3.ln()).sum::<f64>() / intervals.len() as f64;
    for &(oi, a, len, worst) in &intervals {
        let m = density[oi].len();
        let factor = ((worst.ln() - log_mean) * 0.5).exp();
        for d in 0..len {
            let i = (a + d) % m;
            density[oi][i] =
                (density[oi][i] * factor).clamp(base[oi][i] / 20.0, base[oi][i] * 20.0);
        }
    }
}

/// The generated inside and outside constraints, at `normal_offset` from on-curve points spread
/// evenly over them, valued at their signed distance to the outlines.
fn offset_constraints(
    dense: &[Vec<[f64; 2]>],
    on: &[OnCurve],
    sampling: &Sampling,
) -> Result<Vec<Constraint>, String> {
    let mut constraints: Vec<Constraint> =
        on.iter().map(|p| Constraint::new(p.x, p.y, 0.0)).collect();
    for (kind, count, sign) in [
        ("inside", sampling.inside, -1.0),
        ("outside", sampling.outside, 1.0),
    ] {
        // The outside ones half a step later than the inside ones, so that inside and outside
        // pins alternate along the outline.
        let phase = if sign > 0.0 && sampling.inside > 0 {
            0.5
        } else {
            0.0
        };
        for i in 0..count {
            let k = (((i as f64 + phase) * on.len() as f64 / count as f64).floor() as usize)
                .min(on.len() - 1);
            let p = &on[k];
            let (nx, ny) = oriented_normal(dense, p, sign);
            let (x, y) = (
                p.x + sampling.normal_offset * nx,
                p.y + sampling.normal_offset * ny,
            );
            let sd = signed_distance(dense, x, y);
            if sd * sign < 0.25 * sampling.normal_offset {
                return Err(format!(
                    "generated {kind} constraint {i} at ({x:.3}, {y:.3}) m is only {:.3} m from \
                     the outline, on the {} side: normal_offset {} m is too large for the \
                     outline there",
                    sd.abs(),
                    if sd < 0.0 { "inside" } else { "outside" },
                    sampling.normal_offset
                ));
            }
            constraints.push(Constraint::new(x, y, sd));
        }
    }
    Ok(constraints)
}

fn validate_sampling(s: &Sampling, outlines: usize) -> Result<(), String> {
    if s.on_curve < 3 * outlines {
        return Err(format!(
            "sampling.on_curve = {} is too few for {outlines} outline(s): each needs at least 3",
            s.on_curve
        ));
    }
    if !(s.curvature_weight.is_finite() && s.curvature_weight >= 0.0) {
        return Err(format!(
            "sampling.curvature_weight = {} m must be finite and ≥ 0",
            s.curvature_weight
        ));
    }
    if (s.inside > 0 || s.outside > 0) && !(s.normal_offset.is_finite() && s.normal_offset > 0.0) {
        return Err(format!(
            "sampling.normal_offset = {} m must be finite and > 0 for generated inside/outside \
             constraints",
            s.normal_offset
        ));
    }
    if s.inside + s.outside > s.on_curve {
        return Err(format!(
            "sampling.inside + sampling.outside = {} exceeds sampling.on_curve = {}: the \
             offsets are placed at on-curve points",
            s.inside + s.outside,
            s.on_curve
        ));
    }
    if let Some(ff) = &s.far_field {
        if !(ff.radius.is_finite() && ff.radius > 0.0) {
            return Err(format!(
                "sampling.far_field.radius = {} m must be finite and > 0",
                ff.radius
            ));
        }
        if ff.count == 0 {
            return Err("sampling.far_field.count must be at least 1".into());
        }
        if let Some(c) = ff.centre
            && !(c[0].is_finite() && c[1].is_finite())
        {
            return Err("sampling.far_field.centre must be finite".into());
        }
    }
    Ok(())
}

/// An on-curve sample: position and the outline it lies on, with its dense index.
struct OnCurve {
    x: f64,
    y: f64,
    outline: usize,
    index: usize,
}

/// Spreads `n` points over the outlines at equal steps of cumulative `density` (one weight
/// per dense segment), allotting each outline a share proportional to its total (largest
/// remainder, at least 3 each). Each outline's points start half a step in.
fn place_on_curve(dense: &[Vec<[f64; 2]>], n: usize, density: &[Vec<f64>]) -> Vec<OnCurve> {
    let cum: Vec<Vec<f64>> = density
        .iter()
        .map(|d| {
            let mut c = Vec::with_capacity(d.len() + 1);
            c.push(0.0);
            let mut acc = 0.0;
            for w in d {
                acc += w;
                c.push(acc);
            }
            c
        })
        .collect();
    let totals: Vec<f64> = cum.iter().map(|c| *c.last().unwrap_or(&0.0)).collect();
    let sum: f64 = totals.iter().sum();
    let k = dense.len();
    let ideal: Vec<f64> = totals.iter().map(|t| n as f64 * t / sum).collect();
    let mut counts: Vec<usize> = ideal.iter().map(|x| (x.floor() as usize).max(3)).collect();
    let mut used: usize = counts.iter().sum();
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by(|&a, &b| (ideal[b] - ideal[b].floor()).total_cmp(&(ideal[a] - ideal[a].floor())));
    let mut idx = 0;
    while used < n {
        counts[order[idx % k]] += 1;
        used += 1;
        idx += 1;
    }
    while used > n {
        // Take back from the outline that has most above its ideal share.
        let j = (0..k).filter(|&j| counts[j] > 3).max_by(|&a, &b| {
            (counts[a] as f64 - ideal[a]).total_cmp(&(counts[b] as f64 - ideal[b]))
        });
        match j {
            Some(j) => {
                counts[j] -= 1;
                used -= 1;
            }
            None => break,
        }
    }
    let mut out = Vec::with_capacity(n);
    for (oi, o) in dense.iter().enumerate() {
        let c = &cum[oi];
        let total = totals[oi];
        let m = o.len();
        let mut seg = 0;
        for j in 0..counts[oi] {
            let target = (j as f64 + 0.5) * total / counts[oi] as f64;
            while seg + 1 < m && c[seg + 1] < target {
                seg += 1;
            }
            let t = ((target - c[seg]) / (c[seg + 1] - c[seg])).clamp(0.0, 1.0);
            let a = o[seg];
            let b = o[(seg + 1) % m];
            out.push(OnCurve {
                x: a[0] + t * (b[0] - a[0]),
                y: a[1] + t * (b[1] - a[1]),
                outline: oi,
                index: seg,
            });
        }
    }
    out
}

/// Absolute turning angle (rad) at vertex `i` of a closed polyline.
fn turning(o: &[[f64; 2]], i: usize) -> f64 {
    let m = o.len();
    let p = o[(i + m - 1) % m];
    let q = o[i];
    let r = o[(i + 1) % m];
    let (ux, uy) = (q[0] - p[0], q[1] - p[1]);
    let (vx, vy) = (r[0] - q[0], r[1] - q[1]);
    (ux * vy - uy * vx).atan2(ux * vx + uy * vy).abs()
}

/// Unit normal of the outline at an on-curve sample, pointing to the side where the shape has
/// `sign` (−1 inside, +1 outside).
fn oriented_normal(dense: &[Vec<[f64; 2]>], p: &OnCurve, sign: f64) -> (f64, f64) {
    let o = &dense[p.outline];
    let m = o.len();
    // Tangent from a few vertices either side, which smooths the polyline's kinks.
    let span = 3.min(m / 2);
    let a = o[(p.index + m - span) % m];
    let b = o[(p.index + 1 + span) % m];
    let (tx, ty) = (b[0] - a[0], b[1] - a[1]);
    let l = tx.hypot(ty).max(f64::MIN_POSITIVE);
    let (nx, ny) = (ty / l, -tx / l);
    // Probe a millimetre along the normal to learn which side it points to.
    let inside = contains(dense, p.x + 1e-3 * nx, p.y + 1e-3 * ny);
    if inside == (sign < 0.0) {
        (nx, ny)
    } else {
        (-nx, -ny)
    }
}

/// Turns an outline specification into a dense closed polyline (about [`DENSE_SPACING`]).
fn densify(o: &OutlineSpec) -> Result<Vec<[f64; 2]>, String> {
    let pts = match (&o.points, &o.ellipse) {
        (Some(_), Some(_)) => return Err("give either `points` or `ellipse`, not both".into()),
        (None, None) => return Err("give `points` (at least 3) or `ellipse`".into()),
        (None, Some(e)) => {
            if o.smooth || o.corner_radius.is_some() || o.rounding.is_some() {
                return Err(
                    "`smooth`, `rounding` and `corner_radius` apply to `points`, not to `ellipse`"
                        .into(),
                );
            }
            return ellipse_points(e);
        }
        (Some(p), None) => p,
    };
    if pts.len() < 3 {
        return Err(format!(
            "has {} point(s); a closed outline needs at least 3",
            pts.len()
        ));
    }
    for (i, p) in pts.iter().enumerate() {
        if !(p[0].is_finite() && p[1].is_finite()) {
            return Err(format!("point {i} is not finite"));
        }
    }
    let mut pts = pts.clone();
    if pts.len() > 3 && pts[0] == pts[pts.len() - 1] {
        // Tolerate an explicitly repeated closing point.
        pts.pop();
    }
    for i in 0..pts.len() {
        let j = (i + 1) % pts.len();
        if (pts[i][0] - pts[j][0]).hypot(pts[i][1] - pts[j][1]) < 1e-9 {
            return Err(format!("points {i} and {j} coincide"));
        }
    }
    if polygon_area(&pts).abs() < 1e-9 {
        return Err("encloses no area (its points are collinear)".into());
    }
    if o.rounding.is_some() && !o.smooth {
        return Err("`rounding` needs `smooth = true`".into());
    }
    let dense = match (o.smooth, o.corner_radius) {
        (true, Some(_)) => {
            return Err("give either `smooth = true` or `corner_radius`, not both".into());
        }
        (true, None) => match o.rounding {
            None => catmull_rom(&pts),
            Some(t) if t.is_finite() && t > 0.0 => catmull_rom(&rounded_controls(&pts, t)),
            Some(t) => return Err(format!("rounding = {t} m must be finite and > 0")),
        },
        (false, Some(r)) => {
            if !(r.is_finite() && r > 0.0) {
                return Err(format!("corner_radius = {r} m must be finite and > 0"));
            }
            filleted(&pts, r)
        }
        (false, None) => subdivide(&pts),
    };
    Ok(dense)
}

fn ellipse_points(e: &EllipseSpec) -> Result<Vec<[f64; 2]>, String> {
    let [a, b] = e.semi_axes;
    if !(a.is_finite() && b.is_finite() && a > 0.0 && b > 0.0) {
        return Err(format!(
            "ellipse semi_axes [{a}, {b}] m must be finite and > 0"
        ));
    }
    if !(e.centre[0].is_finite() && e.centre[1].is_finite() && e.rotation.is_finite()) {
        return Err("ellipse centre and rotation must be finite".into());
    }
    // Ramanujan's perimeter approximation sets the vertex count.
    let h = ((a - b) / (a + b)).powi(2);
    let perim = std::f64::consts::PI * (a + b) * (1.0 + 3.0 * h / (10.0 + (4.0 - 3.0 * h).sqrt()));
    let n = ((perim / DENSE_SPACING).ceil() as usize).clamp(64, 200_000);
    let (s, c) = e.rotation.sin_cos();
    Ok((0..n)
        .map(|i| {
            let t = i as f64 / n as f64 * std::f64::consts::TAU;
            let (x, y) = (a * t.cos(), b * t.sin());
            [e.centre[0] + c * x - s * y, e.centre[1] + s * x + c * y]
        })
        .collect())
}

/// Straight edges subdivided to [`DENSE_SPACING`].
fn subdivide(p: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut out = Vec::new();
    for i in 0..p.len() {
        let a = p[i];
        let b = p[(i + 1) % p.len()];
        let n = (((b[0] - a[0]).hypot(b[1] - a[1]) / DENSE_SPACING).ceil() as usize).max(1);
        for k in 0..n {
            let t = k as f64 / n as f64;
            out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
    }
    out
}

/// A polygon whose corners are replaced by circular arcs of radius `r` tangent to both edges.
/// Where the two edges are too short for the full radius (each arc may use at most half of an
/// edge), the radius shrinks at that corner.
fn filleted(p: &[[f64; 2]], r: f64) -> Vec<[f64; 2]> {
    let m = p.len();
    // Per corner: tangent points and arc.
    struct Corner {
        start: [f64; 2],
        end: [f64; 2],
        centre: [f64; 2],
        radius: f64,
        a0: f64,
        sweep: f64,
    }
    let edge_len = |i: usize| {
        let a = p[i];
        let b = p[(i + 1) % m];
        (b[0] - a[0]).hypot(b[1] - a[1])
    };
    let mut corners = Vec::with_capacity(m);
    for i in 0..m {
        let prev = p[(i + m - 1) % m];
        let q = p[i];
        let next = p[(i + 1) % m];
        let (l_in, l_out) = (edge_len((i + m - 1) % m), edge_len(i));
        let u = [(q[0] - prev[0]) / l_in, (q[1] - prev[1]) / l_in];
        let v = [(next[0] - q[0]) / l_out, (next[1] - q[1]) / l_out];
        let cross = u[0] * v[1] - u[1] * v[0];
        let turn = cross.atan2(u[0] * v[0] + u[1] * v[1]);
        if turn.abs() < 1e-9 {
            corners.push(Corner {
                start: q,
                end: q,
                centre: q,
                radius: 0.0,
                a0: 0.0,
                sweep: 0.0,
            });
            continue;
        }
        let half = (turn.abs() * 0.5).tan();
        let t = (r * half).min(0.5 * l_in).min(0.5 * l_out);
        let radius = t / half;
        let start = [q[0] - t * u[0], q[1] - t * u[1]];
        let end = [q[0] + t * v[0], q[1] + t * v[1]];
        // Centre on the turning side of the incoming edge.
        let side = turn.signum();
        let centre = [
            start[0] - side * u[1] * radius,
            start[1] + side * u[0] * radius,
        ];
        let a0 = (start[1] - centre[1]).atan2(start[0] - centre[0]);
        corners.push(Corner {
            start,
            end,
            centre,
            radius,
            a0,
            sweep: turn,
        });
    }
    let mut out = Vec::new();
    for i in 0..m {
        let c = &corners[i];
        let n_arc = ((c.radius * c.sweep.abs() / DENSE_SPACING).ceil() as usize).max(1);
        for k in 0..n_arc {
            let a = c.a0 + c.sweep * k as f64 / n_arc as f64;
            out.push([
                c.centre[0] + c.radius * a.cos(),
                c.centre[1] + c.radius * a.sin(),
            ]);
        }
        let a = c.end;
        let b = corners[(i + 1) % m].start;
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let n = ((len / DENSE_SPACING).ceil() as usize).max(1);
        for k in 0..n {
            let t = k as f64 / n as f64;
            out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
    }
    // Degenerate (zero-length) pieces can repeat a point; drop consecutive duplicates.
    out.dedup_by(|a, b| (a[0] - b[0]).hypot(a[1] - b[1]) < 1e-12);
    out
}

/// Spline control points that round the corners of a polygon; see [`OutlineSpec::rounding`].
fn rounded_controls(p: &[[f64; 2]], t: f64) -> Vec<[f64; 2]> {
    let m = p.len();
    let sharp: Vec<bool> = (0..m).map(|i| turning(p, i) > 20f64.to_radians()).collect();
    let mut out = Vec::new();
    for i in 0..m {
        let a = p[i];
        let b = p[(i + 1) % m];
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let cut = t.min(len / 3.0);
        // Parameters along edge a→b at which control points go.
        let s0 = if sharp[i] { cut } else { 0.0 };
        let s1 = if sharp[(i + 1) % m] { len - cut } else { len };
        let pieces = (((s1 - s0) / (2.0 * t)).ceil() as usize).max(1);
        for k in 0..pieces {
            let s = s0 + (s1 - s0) * k as f64 / pieces as f64;
            out.push([
                a[0] + s / len * (b[0] - a[0]),
                a[1] + s / len * (b[1] - a[1]),
            ]);
        }
        if sharp[(i + 1) % m] {
            out.push([
                a[0] + s1 / len * (b[0] - a[0]),
                a[1] + s1 / len * (b[1] - a[1]),
            ]);
        }
    }
    out.dedup_by(|x, y| (x[0] - y[0]).hypot(x[1] - y[1]) < 1e-9);
    if out.len() > 1
        && (out[0][0] - out[out.len() - 1][0]).hypot(out[0][1] - out[out.len() - 1][1]) < 1e-9
    {
        out.pop();
    }
    out
}

/// A closed centripetal Catmull-Rom spline through the points (Barry–Goldman evaluation),
/// which neither overshoots into cusps nor self-intersects within a segment.
fn catmull_rom(p: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let m = p.len();
    let mut out = Vec::new();
    let knot = |a: [f64; 2], b: [f64; 2]| ((b[0] - a[0]).hypot(b[1] - a[1])).sqrt();
    for i in 0..m {
        let p0 = p[(i + m - 1) % m];
        let p1 = p[i];
        let p2 = p[(i + 1) % m];
        let p3 = p[(i + 2) % m];
        let t0 = 0.0;
        let t1 = t0 + knot(p0, p1);
        let t2 = t1 + knot(p1, p2);
        let t3 = t2 + knot(p2, p3);
        let chord = (p2[0] - p1[0]).hypot(p2[1] - p1[1]);
        // The spline is longer than its chord; oversample, the spacing only needs to be ≤ 1 cm.
        let n = ((2.0 * chord / DENSE_SPACING).ceil() as usize).max(4);
        let lerp = |a: [f64; 2], b: [f64; 2], ta: f64, tb: f64, t: f64| {
            let w = (t - ta) / (tb - ta);
            [a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1])]
        };
        for k in 0..n {
            let t = t1 + (t2 - t1) * k as f64 / n as f64;
            let a1 = lerp(p0, p1, t0, t1, t);
            let a2 = lerp(p1, p2, t1, t2, t);
            let a3 = lerp(p2, p3, t2, t3, t);
            let b1 = lerp(a1, a2, t0, t2, t);
            let b2 = lerp(a2, a3, t1, t3, t);
            out.push(lerp(b1, b2, t1, t2, t));
        }
    }
    out
}

fn polygon_area(p: &[[f64; 2]]) -> f64 {
    let m = p.len();
    0.5 * (0..m)
        .map(|i| p[i][0] * p[(i + 1) % m][1] - p[(i + 1) % m][0] * p[i][1])
        .sum::<f64>()
}

fn closed_length(o: &[[f64; 2]]) -> f64 {
    let m = o.len();
    (0..m)
        .map(|i| (o[(i + 1) % m][0] - o[i][0]).hypot(o[(i + 1) % m][1] - o[i][1]))
        .sum()
}

fn bounds_of(outlines: &[Vec<[f64; 2]>]) -> Bounds {
    let mut b = Bounds {
        min_x: f64::INFINITY,
        min_y: f64::INFINITY,
        max_x: f64::NEG_INFINITY,
        max_y: f64::NEG_INFINITY,
    };
    for p in outlines.iter().flatten() {
        b.min_x = b.min_x.min(p[0]);
        b.min_y = b.min_y.min(p[1]);
        b.max_x = b.max_x.max(p[0]);
        b.max_y = b.max_y.max(p[1]);
    }
    b
}

/// Even-odd point-in-polygon over all outlines.
fn contains(outlines: &[Vec<[f64; 2]>], x: f64, y: f64) -> bool {
    let mut inside = false;
    for o in outlines {
        let m = o.len();
        let mut j = m - 1;
        for i in 0..m {
            let (a, b) = (o[i], o[j]);
            if (a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0] {
                inside = !inside;
            }
            j = i;
        }
    }
    inside
}

/// Distance to the nearest outline segment, negative inside.
fn signed_distance(outlines: &[Vec<[f64; 2]>], x: f64, y: f64) -> f64 {
    // The nearest segment by squared distance, with one square root at the end: the shape
    // builder calls this for every generated constraint at every refinement step over outlines
    // of thousands of 1 cm segments, and a `hypot` per segment was most of its time.
    let mut best2 = f64::INFINITY;
    for o in outlines {
        let Some(&last) = o.last() else { continue };
        // Each vertex with the next one, the closing segment (last → first) included.
        let mut a = last;
        for &b in o {
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            let (px, py) = (x - a[0], y - a[1]);
            let l2 = ex * ex + ey * ey;
            let t = if l2 > 0.0 {
                ((px * ex + py * ey) / l2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let (dx, dy) = (px - t * ex, py - t * ey);
            best2 = best2.min(dx * dx + dy * dy);
            a = b;
        }
    }
    let best = best2.sqrt();
    if contains(outlines, x, y) {
        -best
    } else {
        best
    }
}
