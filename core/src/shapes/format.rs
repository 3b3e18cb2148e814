//! The TOML shape file: its schema, the checks of what it says, and errors that name the file.

use serde::{Deserialize, Serialize};

use super::geometry;
use crate::error::ShapeError;

/// How constraints are sampled from a shape's outlines. See the [module docs](crate::shapes).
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

/// Parses shape-file text; syntax and schema errors carry `origin` and the line and column.
pub(super) fn parse(text: &str, origin: &str) -> Result<ShapeSpec, ShapeError> {
    toml::from_str(text).map_err(|e| ShapeError::Parse {
        origin: origin.to_string(),
        message: e.to_string().trim_end().to_string(),
    })
}

/// The dense polylines of a file's outlines; errors name `origin` and the outline.
pub(super) fn dense_outlines(
    spec: &ShapeSpec,
    origin: &str,
) -> Result<Vec<Vec<[f64; 2]>>, ShapeError> {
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
    Ok(dense)
}

/// Checks a sampling table; the messages name its fields as the file spells them.
pub(super) fn validate_sampling(s: &Sampling, outlines: usize) -> Result<(), String> {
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
    if s.refine > crate::limits::MAX_REFINE {
        return Err(format!(
            "sampling.refine = {} is above the limit of {} refinement steps (each refits the \
             shape)",
            s.refine,
            crate::limits::MAX_REFINE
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

/// Checks an outline specification and turns it into a dense closed polyline (about
/// [`DENSE_SPACING`](geometry::DENSE_SPACING) between points).
pub(super) fn densify(o: &OutlineSpec) -> Result<Vec<[f64; 2]>, String> {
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
            return ellipse(e);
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
    if geometry::polygon_area(&pts).abs() < 1e-9 {
        return Err("encloses no area (its points are collinear)".into());
    }
    if o.rounding.is_some() && !o.smooth {
        return Err("`rounding` needs `smooth = true`".into());
    }
    // A spline through the points has two dense points per DENSE_SPACING of chord and at
    // least four per segment, and `rounding` adds a control point every 2·rounding: counted
    // before any is made.
    let perimeter: f64 = (0..pts.len())
        .map(|i| {
            let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
            (b[0] - a[0]).hypot(b[1] - a[1])
        })
        .sum();
    let rounding_points = o
        .rounding
        .map_or(0.0, |t| perimeter / (2.0 * t) + pts.len() as f64);
    let samples = 2.0 * perimeter / geometry::DENSE_SPACING + 4.0 * rounding_points;
    if samples.is_nan() || samples > crate::limits::MAX_OUTLINE_SAMPLES {
        return Err(format!(
            "its {perimeter:.3e} m of outline{} make {samples:.3e} points, above the limit of {:e} \
             for one outline",
            o.rounding
                .map_or(String::new(), |t| format!(" with rounding = {t:e} m")),
            crate::limits::MAX_OUTLINE_SAMPLES
        ));
    }
    let dense = match (o.smooth, o.corner_radius) {
        (true, Some(_)) => {
            return Err("give either `smooth = true` or `corner_radius`, not both".into());
        }
        (true, None) => match o.rounding {
            None => geometry::catmull_rom(&pts),
            Some(t) if t.is_finite() && t > 0.0 => {
                geometry::catmull_rom(&geometry::rounded_controls(&pts, t))
            }
            Some(t) => return Err(format!("rounding = {t} m must be finite and > 0")),
        },
        (false, Some(r)) => {
            if !(r.is_finite() && r > 0.0) {
                return Err(format!("corner_radius = {r} m must be finite and > 0"));
            }
            geometry::filleted(&pts, r)
        }
        (false, None) => geometry::subdivide(&pts),
    };
    Ok(dense)
}

fn ellipse(e: &EllipseSpec) -> Result<Vec<[f64; 2]>, String> {
    let [a, b] = e.semi_axes;
    if !(a.is_finite() && b.is_finite() && a > 0.0 && b > 0.0) {
        return Err(format!(
            "ellipse semi_axes [{a}, {b}] m must be finite and > 0"
        ));
    }
    if !(e.centre[0].is_finite() && e.centre[1].is_finite() && e.rotation.is_finite()) {
        return Err("ellipse centre and rotation must be finite".into());
    }
    Ok(geometry::ellipse(e.centre, a, b, e.rotation))
}
