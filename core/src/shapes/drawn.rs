//! Outlines a person draws while a run goes on (points clicked in a viewer, freehand strokes on
//! a page): checked, simplified and made into a shape file's spec, so that a drawing is fitted
//! by the same code as every shape file and can be written out and fitted again bit for bit.
//!
//! A drawing is refused, with a message naming the outline and what is wrong, when it has too
//! few or too many points, a point outside the arena, an outline narrower than a robot, or an
//! outline that crosses itself or another one. Points are kept to the millimetre, so the shape
//! file written from the spec reads back to the same numbers.

use super::format::{OutlineSpec, Sampling, ShapeSpec};
use super::geometry;
use crate::contour::Bounds;

/// Points in one drawing at most, before simplification (every outline together).
pub const MAX_DRAWN_POINTS: usize = 20_000;
/// Outlines in one drawing at most.
pub const MAX_DRAWN_OUTLINES: usize = 16;
/// How far (m) the simplified outline may stray from the drawn one: below a hand's jitter on
/// a screen showing the arena, far below δ.
pub const SIMPLIFY_TOLERANCE: f64 = 0.03;
/// Vertices an outline keeps at most after simplification (the tolerance grows until it fits).
const MAX_SIMPLIFIED: usize = 400;
/// Outline length (m) per on-curve constraint: the shipped test shapes' density (the heart has
/// 90 over 48 m).
const ON_CURVE_SPACING: f64 = 0.5;
/// On-curve constraints per outline at least, and per drawing at most.
const MIN_ON_CURVE_PER_OUTLINE: usize = 16;
const MAX_ON_CURVE: usize = 240;

/// How a drawing's points join.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    /// Polygon corners joined by straight edges (clicked points).
    Corners,
    /// A freehand stroke: simplified, then a smooth closed spline through what is left.
    Freehand,
}

/// What a drawing must fit in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrawingBounds {
    /// Every point lies in here (m).
    pub arena: Bounds,
    /// An outline is at least this wide both ways (m): a robot's diameter.
    pub robot_diameter: f64,
}

fn mm(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}

/// The shape spec of `outlines` drawn as `stroke`, named `name` with `source`, or why the
/// drawing cannot make a shape. Fit it with [`super::Shape::from_spec`].
pub fn drawn_spec(
    name: &str,
    source: &str,
    outlines: &[Vec<[f64; 2]>],
    stroke: Stroke,
    bounds: &DrawingBounds,
) -> Result<ShapeSpec, String> {
    if outlines.is_empty() {
        return Err("the drawing has no outline".into());
    }
    if outlines.len() > MAX_DRAWN_OUTLINES {
        return Err(format!(
            "a drawing of {} outlines: at most {MAX_DRAWN_OUTLINES}",
            outlines.len()
        ));
    }
    let total: usize = outlines.iter().map(Vec::len).sum();
    if total > MAX_DRAWN_POINTS {
        return Err(format!(
            "a drawing of {total} points: at most {MAX_DRAWN_POINTS} (draw more slowly, or send \
             fewer points)"
        ));
    }
    let a = &bounds.arena;
    let mut kept = Vec::with_capacity(outlines.len());
    for (k, o) in outlines.iter().enumerate() {
        let which = outline_name(k, outlines.len());
        let mut pts: Vec<[f64; 2]> = Vec::with_capacity(o.len());
        for (i, p) in o.iter().enumerate() {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(format!(
                    "{which}, point {i}: ({}, {}) is not finite",
                    p[0], p[1]
                ));
            }
            if p[0] < a.min_x || p[0] > a.max_x || p[1] < a.min_y || p[1] > a.max_y {
                return Err(format!(
                    "{which} leaves the arena ({} .. {} m by {} .. {} m) at ({:.2}, {:.2})",
                    a.min_x, a.max_x, a.min_y, a.max_y, p[0], p[1]
                ));
            }
            let q = [mm(p[0]), mm(p[1])];
            if pts.last() != Some(&q) {
                pts.push(q);
            }
        }
        while pts.len() > 1 && pts.first() == pts.last() {
            pts.pop();
        }
        if pts.len() < 3 {
            return Err(format!(
                "{which} has {} distinct point{}: an outline needs at least 3",
                pts.len(),
                if pts.len() == 1 { "" } else { "s" }
            ));
        }
        let pts = match stroke {
            Stroke::Corners => pts,
            Stroke::Freehand => simplify_closed(&pts, SIMPLIFY_TOLERANCE, MAX_SIMPLIFIED),
        };
        let b = geometry::bounds_of(std::slice::from_ref(&pts));
        let (w, h) = (b.max_x - b.min_x, b.max_y - b.min_y);
        if pts.len() < 3 || w.min(h) < bounds.robot_diameter {
            return Err(format!(
                "{which} spans {w:.2} m by {h:.2} m: an outline must be wider than a robot \
                 ({:.2} m) both ways",
                bounds.robot_diameter
            ));
        }
        if let Some((i, j)) = self_crossing(&pts) {
            return Err(format!(
                "{which} crosses itself (near ({:.2}, {:.2}) and ({:.2}, {:.2})): draw it without \
                 a loop",
                pts[i][0], pts[i][1], pts[j][0], pts[j][1]
            ));
        }
        kept.push(pts);
    }
    for i in 0..kept.len() {
        for j in 0..i {
            if let Some(p) = crossing_between(&kept[i], &kept[j]) {
                return Err(format!(
                    "outline {} crosses outline {} near ({:.2}, {:.2}): outlines of one shape may \
                     nest but not cross",
                    i + 1,
                    j + 1,
                    p[0],
                    p[1]
                ));
            }
        }
    }
    let length: f64 = kept.iter().map(|o| geometry::closed_length(o)).sum();
    let on_curve = ((length / ON_CURVE_SPACING).round() as usize).clamp(
        MIN_ON_CURVE_PER_OUTLINE * kept.len(),
        MAX_ON_CURVE.max(3 * kept.len()),
    );
    Ok(ShapeSpec {
        name: name.to_string(),
        source: source.to_string(),
        sampling: Sampling::on_curve(on_curve),
        outline: kept
            .into_iter()
            .map(|points| OutlineSpec {
                points: Some(points),
                smooth: stroke == Stroke::Freehand,
                rounding: None,
                corner_radius: None,
                ellipse: None,
            })
            .collect(),
        constraint: Vec::new(),
    })
}

fn outline_name(k: usize, n: usize) -> String {
    if n == 1 {
        "the outline".into()
    } else {
        format!("outline {}", k + 1)
    }
}

/// The shape file (TOML) of `spec`: it reads back with [`super::Shape::from_toml_str`] to the
/// same spec, and so to the same fitted function.
pub fn spec_to_toml(spec: &ShapeSpec, comment: &str) -> String {
    let mut out = String::new();
    for line in comment.lines() {
        out.push_str("# ");
        out.push_str(line);
        out.push('\n');
    }
    out.push_str(&toml::to_string(spec).expect("a shape spec is plain data"));
    out
}

/// Ramer–Douglas–Peucker on a closed polyline: the vertices that keep it within `tol` (m),
/// the tolerance doubled until at most `max` remain.
pub fn simplify_closed(p: &[[f64; 2]], tol: f64, max: usize) -> Vec<[f64; 2]> {
    if p.len() <= 3 {
        return p.to_vec();
    }
    // Split at the first vertex and the one farthest from it: two open chains.
    let far = (1..p.len())
        .max_by(|&i, &j| dist2(p[0], p[i]).total_cmp(&dist2(p[0], p[j])))
        .expect("more than three points");
    let mut tol = tol;
    loop {
        let mut keep = vec![false; p.len()];
        keep[0] = true;
        keep[far] = true;
        rdp(p, 0, far, tol, &mut keep);
        rdp_wrap(p, far, tol, &mut keep);
        let out: Vec<[f64; 2]> = p
            .iter()
            .zip(&keep)
            .filter(|(_, k)| **k)
            .map(|(q, _)| *q)
            .collect();
        if out.len() <= max {
            return out;
        }
        tol *= 2.0;
    }
}

fn dist2(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
}

/// Distance from `q` to the segment `a`–`b`.
fn segment_distance(q: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
    let l2 = ex * ex + ey * ey;
    let t = if l2 > 0.0 {
        (((q[0] - a[0]) * ex + (q[1] - a[1]) * ey) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (q[0] - a[0] - t * ex).hypot(q[1] - a[1] - t * ey)
}

/// Marks the vertices strictly between `i` and `j` that the chain needs (iteratively: a stroke
/// of thousands of points must not recurse that deep).
fn rdp(p: &[[f64; 2]], i: usize, j: usize, tol: f64, keep: &mut [bool]) {
    let mut stack = vec![(i, j)];
    while let Some((i, j)) = stack.pop() {
        if j <= i + 1 {
            continue;
        }
        let (k, d) = (i + 1..j)
            .map(|k| (k, segment_distance(p[k], p[i], p[j])))
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .expect("a vertex between");
        if d > tol {
            keep[k] = true;
            stack.push((i, k));
            stack.push((k, j));
        }
    }
}

/// [`rdp`] over the chain from `far` round to vertex 0 (the closing part of the outline).
fn rdp_wrap(p: &[[f64; 2]], far: usize, tol: f64, keep: &mut [bool]) {
    let chain: Vec<[f64; 2]> = p[far..].iter().copied().chain([p[0]]).collect();
    let mut k = vec![false; chain.len()];
    rdp(&chain, 0, chain.len() - 1, tol, &mut k);
    for (m, kept) in k.iter().enumerate() {
        if *kept {
            keep[far + m] = true;
        }
    }
}

/// Whether segments `a`–`b` and `c`–`d` cross (touching at an end counts).
fn segments_cross(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let orient = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    };
    let (d1, d2) = (orient(c, d, a), orient(c, d, b));
    let (d3, d4) = (orient(a, b, c), orient(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    let on = |p: [f64; 2], q: [f64; 2], r: [f64; 2], o: f64| {
        o == 0.0
            && r[0] >= p[0].min(q[0])
            && r[0] <= p[0].max(q[0])
            && r[1] >= p[1].min(q[1])
            && r[1] <= p[1].max(q[1])
    };
    on(c, d, a, d1) || on(c, d, b, d2) || on(a, b, c, d3) || on(a, b, d, d4)
}

/// The first pair of non-adjacent edges of a closed polygon that cross, by their start vertex.
fn self_crossing(p: &[[f64; 2]]) -> Option<(usize, usize)> {
    let m = p.len();
    for i in 0..m {
        let (a, b) = (p[i], p[(i + 1) % m]);
        for j in i + 2..m {
            // Edge m-1 closes onto vertex 0, which edge 0 starts from: adjacent.
            if i == 0 && j == m - 1 {
                continue;
            }
            if segments_cross(a, b, p[j], p[(j + 1) % m]) {
                return Some((i, j));
            }
        }
    }
    None
}

/// Where two closed polygons' edges first cross.
fn crossing_between(p: &[[f64; 2]], q: &[[f64; 2]]) -> Option<[f64; 2]> {
    let (m, n) = (p.len(), q.len());
    for i in 0..m {
        for j in 0..n {
            if segments_cross(p[i], p[(i + 1) % m], q[j], q[(j + 1) % n]) {
                return Some(p[i]);
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes::Shape;

    fn bounds() -> DrawingBounds {
        DrawingBounds {
            arena: Bounds {
                min_x: -10.0,
                min_y: -10.0,
                max_x: 10.0,
                max_y: 10.0,
            },
            robot_diameter: 0.6,
        }
    }

    fn circle(cx: f64, cy: f64, r: f64, n: usize, wobble: f64) -> Vec<[f64; 2]> {
        (0..n)
            .map(|i| {
                let t = i as f64 / n as f64 * std::f64::consts::TAU;
                let rr = r + wobble * (37.0 * t).sin();
                [cx + rr * t.cos(), cy + rr * t.sin()]
            })
            .collect()
    }

    #[test]
    fn a_freehand_circle_keeps_few_vertices_within_the_tolerance() {
        let c = circle(0.0, 0.0, 3.0, 600, 0.005);
        let s = simplify_closed(&c, SIMPLIFY_TOLERANCE, MAX_SIMPLIFIED);
        assert!(s.len() < 60 && s.len() > 8, "{} vertices", s.len());
        // Every drawn point within the tolerance of the simplified outline.
        let worst = c
            .iter()
            .map(|q| {
                (0..s.len())
                    .map(|i| segment_distance(*q, s[i], s[(i + 1) % s.len()]))
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max);
        assert!(worst <= SIMPLIFY_TOLERANCE + 1e-12, "{worst}");
    }

    #[test]
    fn a_drawn_circle_fits_within_five_centimetres_and_its_file_refits_bit_for_bit() {
        let spec = drawn_spec(
            "drawn_1",
            "drawn",
            &[circle(1.0, -2.0, 3.0, 400, 0.0)],
            Stroke::Freehand,
            &bounds(),
        )
        .unwrap();
        let shape = Shape::from_spec(&spec, "drawn").unwrap();
        let worst = circle(1.0, -2.0, 3.0, 400, 0.0)
            .iter()
            .map(|p| shape.function.value(p[0], p[1]).abs())
            .fold(0.0, f64::max);
        assert!(worst < 0.05, "|f| on the stroke up to {worst}");
        let text = spec_to_toml(&spec, "drawn in a test");
        let again = Shape::from_toml_str(&text, "drawn_1.toml").unwrap();
        assert_eq!(
            serde_json::to_string(&again.function).unwrap(),
            serde_json::to_string(&shape.function).unwrap()
        );
    }

    #[test]
    fn bad_drawings_are_refused_with_what_is_wrong() {
        let b = bounds();
        let refuse =
            |o: Vec<Vec<[f64; 2]>>, stroke| drawn_spec("d", "", &o, stroke, &b).unwrap_err();
        assert!(refuse(vec![vec![[1.0, 1.0]]], Stroke::Corners).contains("1 distinct point"));
        assert!(
            refuse(vec![circle(0.0, 0.0, 0.1, 50, 0.0)], Stroke::Freehand)
                .contains("wider than a robot")
        );
        let bow = vec![[0.0, 0.0], [3.0, 3.0], [3.0, 0.0], [0.0, 3.0]];
        assert!(refuse(vec![bow], Stroke::Corners).contains("crosses itself"));
        let many = circle(0.0, 0.0, 3.0, 1_000_000, 0.0);
        assert!(refuse(vec![many], Stroke::Freehand).contains("1000000 points"));
        assert!(refuse(vec![circle(9.0, 0.0, 3.0, 50, 0.0)], Stroke::Freehand).contains("arena"));
        let two = vec![
            circle(0.0, 0.0, 2.0, 60, 0.0),
            circle(1.5, 0.0, 2.0, 60, 0.0),
        ];
        assert!(refuse(two, Stroke::Freehand).contains("crosses outline"));
        assert!(refuse(vec![vec![[f64::NAN, 0.0]; 3]], Stroke::Corners).contains("not finite"));
    }

    #[test]
    fn nested_and_separate_outlines_make_one_shape() {
        let two = vec![
            circle(-5.0, 0.0, 2.0, 80, 0.0),
            circle(5.0, 0.0, 2.0, 80, 0.0),
        ];
        let spec = drawn_spec("two", "", &two, Stroke::Freehand, &bounds()).unwrap();
        let s = Shape::from_spec(&spec, "two").unwrap();
        assert_eq!(s.check.pieces, 2);
        let ring = vec![
            circle(0.0, 0.0, 4.0, 80, 0.0),
            circle(0.0, 0.0, 2.0, 80, 0.0),
        ];
        assert!(drawn_spec("ring", "", &ring, Stroke::Freehand, &bounds()).is_ok());
    }
}
