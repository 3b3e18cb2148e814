//! Constraint sampling along outlines: on-curve, offset and far-field points, and the fit.

use super::format::{ExplicitConstraint, Sampling, validate_sampling};
use super::geometry::{bounds_of, closed_length, contains, signed_distance, turning};
use crate::error::ShapeError;
use crate::implicit::{Constraint, FitReport, ImplicitFunction};

/// The constraints sampled from `dense` outlines (plus the far field and `explicit` ones) and
/// their fit; with `sampling.refine`, the placement whose contour strays least.
pub(super) fn fit(
    dense: &[Vec<[f64; 2]>],
    sampling: &Sampling,
    explicit: &[ExplicitConstraint],
    origin: &str,
) -> Result<(Vec<Constraint>, ImplicitFunction, FitReport), ShapeError> {
    let invalid = |message: String| ShapeError::Invalid {
        origin: origin.to_string(),
        message,
    };
    validate_sampling(sampling, dense.len()).map_err(invalid)?;
    let b = bounds_of(dense);
    let across = b.width().max(b.height());
    if (sampling.inside > 0 || sampling.outside > 0) && sampling.normal_offset > across {
        return Err(invalid(format!(
            "sampling.normal_offset = {} m is too large for outlines {across:.2} m across",
            sampling.normal_offset
        )));
    }
    // Offsets closer than 2 cm along the outline would be duplicates of each other.
    let length: f64 = dense.iter().map(|o| closed_length(o)).sum();
    let most = (length / 0.02).floor() as usize;
    for (field, count) in [("inside", sampling.inside), ("outside", sampling.outside)] {
        if count > most {
            return Err(invalid(format!(
                "sampling.{field} = {count} would place {field} constraints less than 2 cm \
                 apart along the {length:.2} m outline: at most {most}"
            )));
        }
    }
    // Only on-curve points would fit f = 0 everywhere: place inside and outside ones for the
    // user, a quarter of the on-curve count each.
    let placed;
    let sampling = if sampling.inside == 0
        && sampling.outside == 0
        && sampling.far_field.is_none()
        && explicit.iter().all(|c| c.value == Some(0.0))
    {
        placed = Sampling {
            inside: (sampling.on_curve / 4).max(1),
            outside: (sampling.on_curve / 4).max(1),
            ..sampling.clone()
        };
        &placed
    } else {
        sampling
    };
    let total = [
        sampling.on_curve,
        sampling.inside,
        sampling.outside,
        sampling.far_field.as_ref().map_or(0, |f| f.count),
        explicit.len(),
    ]
    .iter()
    .fold(0usize, |a, &b| a.saturating_add(b));
    crate::limits::check_constraints(
        "sampling (on_curve + inside + outside + far_field.count) with the [[constraint]] tables",
        total,
    )
    .map_err(invalid)?;
    // Fixed constraints: the far-field ring and the explicit ones.
    let mut fixed = Vec::new();
    if let Some(ff) = &sampling.far_field {
        let b = bounds_of(dense);
        let [cx, cy] = ff
            .centre
            .unwrap_or([0.5 * (b.min_x + b.max_x), 0.5 * (b.min_y + b.max_y)]);
        for i in 0..ff.count {
            let a = i as f64 / ff.count as f64 * std::f64::consts::TAU;
            let (x, y) = (cx + ff.radius * a.cos(), cy + ff.radius * a.sin());
            let sd = signed_distance(dense, x, y);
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
            None => signed_distance(dense, c.x, c.y),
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
        let on = place_on_curve(dense, sampling.on_curve, &density);
        let constraints = match offset_constraints(dense, &on, sampling, &base, iteration > 0) {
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
    Ok((constraints, function, report))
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
    density: &[Vec<f64>],
    strict: bool,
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
        // More offsets than on-curve points: their own anchors, spread the same way.
        let anchors;
        let at: &[OnCurve] = if count > on.len() {
            anchors = place_on_curve(dense, count, density);
            &anchors
        } else {
            on
        };
        for i in 0..count {
            let k = (((i as f64 + phase) * at.len() as f64 / count as f64).floor() as usize)
                .min(at.len() - 1);
            // Where the outline is too thin or too sharp for the full offset (a cusp, a tip,
            // a neck), a shorter one that fits; none fits only at the very point of a cusp,
            // and that pin is left out.
            // A refinement step keeps only placements where every offset fits in full, so
            // that a refined shape is the one its authored placement leads to.
            let found = fitting_offset(dense, &at[k], sign, sampling.normal_offset);
            if strict && found.is_none_or(|f| f.3) {
                return Err(format!("{kind} offset {i} does not fit in full"));
            }
            if let Some((x, y, sd, _)) = found {
                constraints.push(Constraint::new(x, y, sd));
            } else if count == 1 {
                return Err(format!(
                    "no {kind} constraint fits within {} m of the outline: it has no {kind}",
                    sampling.normal_offset
                ));
            }
        }
    }
    Ok(constraints)
}

/// The first of the offsets `d, 0.7 d, 0.5 d, …, d/8` along the outline's normal at `p` (to the
/// `sign` side) whose point lies at least a quarter of its offset from the outline on that
/// side, with its signed distance and whether it is shorter than `d`.
fn fitting_offset(
    dense: &[Vec<[f64; 2]>],
    p: &OnCurve,
    sign: f64,
    d: f64,
) -> Option<(f64, f64, f64, bool)> {
    let (nx, ny) = oriented_normal(dense, p, sign);
    [1.0, 0.7, 0.5, 0.35, 0.25, 0.18, 0.125]
        .iter()
        .map(|s| s * d)
        .map(|o| {
            let (x, y) = (p.x + o * nx, p.y + o * ny);
            (x, y, signed_distance(dense, x, y), o)
        })
        .find(|&(_, _, sd, o)| sd * sign >= 0.25 * o)
        .map(|(x, y, sd, o)| (x, y, sd, o < d))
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
