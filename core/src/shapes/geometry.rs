//! Polygon geometry of closed outlines: dense curves, point-in-polygon, signed distance.

use crate::contour::Bounds;

/// Spacing of the dense authored curve (m): fine enough that it stands for the true outline in
/// centimetre-level tests.
pub(super) const DENSE_SPACING: f64 = 0.01;

/// Absolute turning angle (rad) at vertex `i` of a closed polyline.
pub(super) fn turning(o: &[[f64; 2]], i: usize) -> f64 {
    let m = o.len();
    let p = o[(i + m - 1) % m];
    let q = o[i];
    let r = o[(i + 1) % m];
    let (ux, uy) = (q[0] - p[0], q[1] - p[1]);
    let (vx, vy) = (r[0] - q[0], r[1] - q[1]);
    (ux * vy - uy * vx).atan2(ux * vx + uy * vy).abs()
}

/// An ellipse of semi-axes `a`, `b` rotated by `rotation` about `centre`, as a closed polyline.
pub(super) fn ellipse(centre: [f64; 2], a: f64, b: f64, rotation: f64) -> Vec<[f64; 2]> {
    // Ramanujan's perimeter approximation sets the vertex count.
    let h = ((a - b) / (a + b)).powi(2);
    let perim = std::f64::consts::PI * (a + b) * (1.0 + 3.0 * h / (10.0 + (4.0 - 3.0 * h).sqrt()));
    let n = ((perim / DENSE_SPACING).ceil() as usize).clamp(64, 200_000);
    let (s, c) = rotation.sin_cos();
    (0..n)
        .map(|i| {
            let t = i as f64 / n as f64 * std::f64::consts::TAU;
            let (x, y) = (a * t.cos(), b * t.sin());
            [centre[0] + c * x - s * y, centre[1] + s * x + c * y]
        })
        .collect()
}

/// Straight edges subdivided to [`DENSE_SPACING`].
pub(super) fn subdivide(p: &[[f64; 2]]) -> Vec<[f64; 2]> {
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
pub(super) fn filleted(p: &[[f64; 2]], r: f64) -> Vec<[f64; 2]> {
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

/// Spline control points that round the corners of a polygon; see [`OutlineSpec::rounding`](super::OutlineSpec::rounding).
pub(super) fn rounded_controls(p: &[[f64; 2]], t: f64) -> Vec<[f64; 2]> {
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
pub(super) fn catmull_rom(p: &[[f64; 2]]) -> Vec<[f64; 2]> {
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

pub(super) fn polygon_area(p: &[[f64; 2]]) -> f64 {
    let m = p.len();
    0.5 * (0..m)
        .map(|i| p[i][0] * p[(i + 1) % m][1] - p[(i + 1) % m][0] * p[i][1])
        .sum::<f64>()
}

pub(super) fn closed_length(o: &[[f64; 2]]) -> f64 {
    let m = o.len();
    (0..m)
        .map(|i| (o[(i + 1) % m][0] - o[i][0]).hypot(o[(i + 1) % m][1] - o[i][1]))
        .sum()
}

pub(super) fn bounds_of(outlines: &[Vec<[f64; 2]>]) -> Bounds {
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
pub(super) fn contains(outlines: &[Vec<[f64; 2]>], x: f64, y: f64) -> bool {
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
pub(super) fn signed_distance(outlines: &[Vec<[f64; 2]>], x: f64, y: f64) -> f64 {
    // Squared distances and one square root at the end: this runs for every generated
    // constraint at every refinement step, over thousands of 1 cm segments.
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
