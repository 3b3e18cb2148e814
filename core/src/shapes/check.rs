//! What a fit will feel like to the controller: the slope of `f` along the authored outline,
//! the depth of the well within δ of it, and whether the zero contour follows the outline (no
//! piece the outline does not have, none farther than δ from it).
//!
//! A fit can interpolate every constraint to 1e-14 and still hold no robot: on-curve points and
//! a few far points at ±1 give a field so flat near the curve that the descent `−k ∇(f²)` is a
//! whisper, and a crescent's fit can grow an extra arc that robots then settle on.

use super::geometry::{bounds_of, signed_distance};
use crate::contour::ZeroContour;
use crate::implicit::ImplicitFunction;

/// Distance (m) within which the zero contour must follow the outline: the convergence band δ
/// of the shipped scenarios.
pub const DELTA: f64 = 0.2;

/// A well shallower than this (|f| at δ from the outline, over δ; 1 for a signed distance)
/// gives a descent too weak for the controller's gains, which assume |∇f| ≈ 1.
pub const MIN_WELL_DEPTH: f64 = 0.25;

/// Spacing (m) of the samples along the outline and along the contour.
const SAMPLE: f64 = 0.05;

/// What the fit measured against its outline.
#[derive(Debug, Clone, PartialEq)]
pub struct FitCheck {
    /// Smallest |∇f| along the zero contour's pieces that follow the outline (1 for a signed
    /// distance).
    pub min_gradient: f64,
    /// Median |∇f| along them.
    pub median_gradient: f64,
    /// Depth of the well within δ: |f| at δ either side along ∇f, the smaller of the two, over
    /// δ (1 for a signed distance, 0 for a flat field); its 5th percentile along those pieces.
    pub well_depth: f64,
    /// Largest distance (m) between the zero contour's pieces that follow the outline and the
    /// outline, both ways (a part of the outline with no contour near it counts too).
    pub max_deviation: f64,
    /// Connected pieces of the zero contour near the shape.
    pub pieces: usize,
    /// Pieces farther than δ from the outline over most of their length: curves the outline
    /// does not have, which robots would settle on.
    pub stray_pieces: usize,
    /// What would make the fit hold robots, one sentence each, naming the fix.
    pub warnings: Vec<String>,
}

/// Checks `f` against the dense `outlines` it was fitted to.
pub fn check(f: &ImplicitFunction, outlines: &[Vec<[f64; 2]>]) -> FitCheck {
    // The zero contour near the shape, and which of its pieces follow the outline.
    let b = bounds_of(outlines);
    let margin = (0.5 * b.width().max(b.height())).max(2.0);
    let area = b.padded(margin);
    let resolution = (area.width().max(area.height()) / 800.0).max(SAMPLE);
    let contour = ZeroContour::extract(f, area, resolution);
    let mut max_deviation: f64 = 0.0;
    let mut follows = vec![false; contour.pieces.len()];
    for (piece, keep) in contour.pieces.iter().zip(&mut follows) {
        let step = (piece.points.len() / 400).max(1);
        let mut d: Vec<f64> = piece
            .points
            .iter()
            .step_by(step)
            .map(|p| signed_distance(outlines, p[0], p[1]).abs())
            .collect();
        d.sort_by(f64::total_cmp);
        if d.get(d.len() / 2).is_some_and(|m| *m <= DELTA) {
            *keep = true;
            max_deviation = max_deviation.max(d.last().copied().unwrap_or(0.0));
        }
    }
    let stray = follows.iter().filter(|k| !**k).count();
    // The other way: every part of the outline has contour near it.
    for p in &subsample(outlines) {
        max_deviation = max_deviation.max(contour.distance(p[0], p[1]).0);
    }

    // What a robot feels along the curve: |∇f|, and |f| at ±δ along ∇f.
    let samples: Vec<(f64, f64)> = contour
        .sample_along(SAMPLE)
        .into_iter()
        .filter(|s| follows[s.2])
        .map(|s| (s.0, s.1))
        .collect();
    let n = samples.len();
    let xs: Vec<f64> = samples.iter().map(|p| p.0).collect();
    let ys: Vec<f64> = samples.iter().map(|p| p.1).collect();
    let (mut v, mut gx, mut gy) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    f.eval_batch(&xs, &ys, &mut v, &mut gx, &mut gy);
    let mut grads: Vec<f64> = (0..n).map(|i| gx[i].hypot(gy[i])).collect();
    let (mut px, mut py) = (Vec::with_capacity(2 * n), Vec::with_capacity(2 * n));
    for i in 0..n {
        let g = grads[i].max(1e-12);
        let (ux, uy) = (gx[i] / g, gy[i] / g);
        for s in [-1.0, 1.0] {
            px.push(xs[i] + s * DELTA * ux);
            py.push(ys[i] + s * DELTA * uy);
        }
    }
    let m = px.len();
    let (mut w, mut wx, mut wy) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
    f.eval_batch(&px, &py, &mut w, &mut wx, &mut wy);
    // The 5th percentile: at a cusp or a sharp tip the two sides meet within δ, and a few
    // centimetres of shallow well there hold robots as well as the rest.
    let mut depths: Vec<f64> = (0..n)
        .map(|i| w[2 * i].abs().min(w[2 * i + 1].abs()) / DELTA)
        .collect();
    depths.sort_by(f64::total_cmp);
    let well_depth = depths.get(n / 20).copied().unwrap_or(0.0);
    let min_gradient = grads.iter().copied().fold(f64::INFINITY, f64::min);
    grads.sort_by(f64::total_cmp);
    let median_gradient = grads.get(n / 2).copied().unwrap_or(0.0);
    let min_gradient = if n == 0 { 0.0 } else { min_gradient };

    let mut warnings = Vec::new();
    if well_depth < MIN_WELL_DEPTH {
        warnings.push(format!(
            "the descent is too weak to hold robots: |f| at {DELTA} m from the zero contour is \
             as little as {:.3} m (a signed distance gives {DELTA}; |grad f| on the contour \
             {min_gradient:.3} min, {median_gradient:.3} median): add inside and outside \
             constraints (sampling.inside, sampling.outside) at a normal_offset of about the \
             robots' spacing, valued at their signed distance",
            well_depth * DELTA
        ));
    }
    if max_deviation > DELTA {
        warnings.push(format!(
            "the zero contour strays up to {max_deviation:.3} m from the outline (more than \
             δ = {DELTA} m): add on-curve constraints (sampling.on_curve, sampling.refine) \
             where the outline bends most"
        ));
    }
    FitCheck {
        min_gradient,
        median_gradient,
        well_depth,
        max_deviation,
        pieces: contour.pieces.len(),
        stray_pieces: stray,
        warnings,
    }
}

/// Outline points about [`SAMPLE`] apart.
fn subsample(outlines: &[Vec<[f64; 2]>]) -> Vec<[f64; 2]> {
    let mut out = Vec::new();
    for o in outlines {
        let mut acc = SAMPLE;
        for i in 0..o.len() {
            let (a, b) = (o[i], o[(i + 1) % o.len()]);
            if acc >= SAMPLE {
                out.push(a);
                acc = 0.0;
            }
            acc += (b[0] - a[0]).hypot(b[1] - a[1]);
        }
    }
    out
}
