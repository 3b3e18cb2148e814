//! The paper's measures of how well a swarm has formed a shape.
//!
//! - `E(q) = ½ Σ f²(q_i)` (eq. 4) and `V = k φ + ½ Σ |q̇_i|²` with `φ = Σ f²` (eq. 6–7);
//! - distance to the curve: per step the first-order estimate `|f| / |∇f|` (exact for a signed
//!   distance, and what a robot itself could compute); for phase summaries the distance to the
//!   extracted zero contour (see [`crate::contour`]);
//! - the fraction of robots within δ of the curve, and the convergence time: the time after
//!   which that fraction stays at or above 95% for the rest of the phase;
//! - spacing uniformity: the coefficient of variation of the nearest-neighbour distance among
//!   converged robots, pooled over the swarm and along each contour piece;
//! - coverage: the fraction of the curve's length within R of some robot.

use serde::{Deserialize, Serialize};

use crate::grid::UniformGrid;

/// Fraction within δ that counts as converged (the paper's figures are read at 95%).
pub const CONVERGED_FRACTION: f64 = 0.95;

/// Distance estimate `|f| / |∇f|`, infinite on a plateau.
#[inline]
pub fn distance_estimate(f: f64, grad_norm: f64) -> f64 {
    if grad_norm > 0.0 {
        f.abs() / grad_norm
    } else {
        f64::INFINITY
    }
}

/// Summary of one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct StepMetrics {
    /// Simulated time (s).
    pub t: f64,
    /// Active robots.
    pub robots: usize,
    /// `E = ½ Σ f²` (eq. 4).
    pub energy: f64,
    /// `V = k Σ f² + ½ Σ |q̇|²` (eq. 6).
    pub lyapunov: f64,
    /// Mean distance to the curve (estimate), m.
    pub mean_distance: f64,
    /// Largest distance to the curve (estimate), m.
    pub max_distance: f64,
    /// Fraction of active robots within δ of the curve.
    pub fraction_within: f64,
}

/// Computes [`StepMetrics`] from per-robot `f`, distance to the curve and true velocities.
#[allow(clippy::too_many_arguments)]
pub fn step_metrics(
    t: f64,
    k: f64,
    delta: f64,
    f: &[f64],
    distance: &[f64],
    vx: &[f64],
    vy: &[f64],
    active: &[bool],
) -> StepMetrics {
    let mut m = StepMetrics {
        t,
        ..Default::default()
    };
    let mut within = 0usize;
    let mut sum_d = 0.0;
    let mut sum_f2 = 0.0;
    let mut kin = 0.0;
    for i in 0..f.len() {
        if !active[i] {
            continue;
        }
        m.robots += 1;
        sum_f2 += f[i] * f[i];
        kin += 0.5 * (vx[i] * vx[i] + vy[i] * vy[i]);
        let d = distance[i];
        sum_d += d;
        m.max_distance = m.max_distance.max(d);
        if d <= delta {
            within += 1;
        }
    }
    m.energy = 0.5 * sum_f2;
    m.lyapunov = k * sum_f2 + kin;
    if m.robots > 0 {
        m.mean_distance = sum_d / m.robots as f64;
        m.fraction_within = within as f64 / m.robots as f64;
    }
    m
}

/// Tracks when the fraction within δ starts staying at or above [`CONVERGED_FRACTION`].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ConvergenceTracker {
    since: Option<f64>,
}

impl ConvergenceTracker {
    /// Feeds one sample (time, fraction within δ).
    pub fn observe(&mut self, t: f64, fraction_within: f64) {
        if fraction_within >= CONVERGED_FRACTION {
            self.since.get_or_insert(t);
        } else {
            self.since = None;
        }
    }

    /// The time since which the swarm has stayed converged, if it is converged now.
    pub fn converged_since(&self) -> Option<f64> {
        self.since
    }
}

/// Coefficient of variation (std / mean) of each selected robot's distance to its nearest
/// selected neighbour, looking no farther than `max_range` (robots with none are left out).
/// `None` with fewer than two such robots, or when they all sit on their neighbours (a mean
/// distance of 0).
pub fn spacing_cv(
    grid: &mut UniformGrid,
    xs: &[f64],
    ys: &[f64],
    selected: &[bool],
    max_range: f64,
) -> Option<f64> {
    let d = nearest_distances(grid, xs, ys, selected, None, max_range);
    let (mut n, mut s, mut s2) = (0usize, 0.0, 0.0);
    for &(_, d) in &d {
        n += 1;
        s += d;
        s2 += d * d;
    }
    if n < 2 {
        return None;
    }
    let mean = s / n as f64;
    if mean <= 0.0 {
        // Robots on top of each other: no scale to be relative to (never a NaN in a table).
        return None;
    }
    let var = (s2 / n as f64 - mean * mean).max(0.0);
    Some(var.sqrt() / mean)
}

/// Spacing along each contour piece: each selected robot's nearest neighbour is searched only
/// among the selected robots of its own piece (`piece[i]`), and its distance is taken relative
/// to the mean of its piece, so that pieces holding different densities (robots cannot move
/// between disconnected contours) do not count as uneven spacing. The figure is the
/// root-mean-square deviation of those ratios from 1, i.e. `sqrt(Σ n_p CV_p² / Σ n_p)` over
/// the pieces' own CVs `CV_p` (the plain [`spacing_cv`] for a single piece). Robots with no
/// neighbour of their piece within `max_range` are left out; `None` with fewer than two left.
pub fn spacing_cv_along_contour(
    grid: &mut UniformGrid,
    xs: &[f64],
    ys: &[f64],
    selected: &[bool],
    piece: &[usize],
    max_range: f64,
) -> Option<f64> {
    let d = nearest_distances(grid, xs, ys, selected, Some(piece), max_range);
    // Per piece: count, sum, sum of squares of the nearest-neighbour distances.
    let mut per: std::collections::BTreeMap<usize, (usize, f64, f64)> = Default::default();
    for &(i, d) in &d {
        let e = per.entry(piece[i]).or_default();
        e.0 += 1;
        e.1 += d;
        e.2 += d * d;
    }
    let (mut n, mut sq) = (0usize, 0.0);
    for &(k, s, s2) in per.values() {
        let mean = s / k as f64;
        if mean <= 0.0 {
            continue; // robots on top of each other: no scale to be relative to
        }
        let var = (s2 / k as f64 - mean * mean).max(0.0);
        n += k;
        sq += k as f64 * var / (mean * mean);
    }
    if n < 2 {
        return None;
    }
    Some((sq / n as f64).sqrt())
}

/// The largest empty arc along a contour piece relative to the piece's mean spacing, worst
/// piece: for each piece holding at least two of the selected robots, the robots' positions
/// along it (their nearest points, [`ZeroContour::arc_position`]) cut it into empty arcs (on
/// a closed piece one per robot, on an open one one more: its two ends), and the figure is
/// the longest arc over their mean (the piece's length over their count). 1 for robots
/// evenly spread; 5 when one arc is empty over five spacings' length, which the
/// nearest-neighbour [`spacing_cv_along_contour`] cannot see where the robots that are there
/// sit evenly. `None` when no piece holds two robots.
///
/// [`ZeroContour::arc_position`]: crate::contour::ZeroContour::arc_position
pub fn largest_gap_ratio(
    contour: &crate::contour::ZeroContour,
    xs: &[f64],
    ys: &[f64],
    selected: &[bool],
) -> Option<f64> {
    let mut along: Vec<Vec<f64>> = vec![Vec::new(); contour.pieces.len()];
    for i in 0..xs.len() {
        if selected[i]
            && let Some((p, s)) = contour.arc_position(xs[i], ys[i])
        {
            along[p].push(s);
        }
    }
    let mut worst: Option<f64> = None;
    for (piece, s) in contour.pieces.iter().zip(&mut along) {
        let length = piece.length();
        if s.len() < 2 || length <= 0.0 {
            continue;
        }
        s.sort_by(f64::total_cmp);
        let mut gaps: Vec<f64> = s.windows(2).map(|w| w[1] - w[0]).collect();
        let (first, last) = (s[0], s[s.len() - 1]);
        if piece.closed {
            gaps.push(length - last + first);
        } else {
            gaps.push(first);
            gaps.push(length - last);
        }
        let mean = length / gaps.len() as f64;
        let largest = gaps.iter().copied().fold(0.0, f64::max);
        let ratio = largest / mean;
        worst = Some(worst.map_or(ratio, |w: f64| w.max(ratio)));
    }
    worst
}

/// `(i, distance)` for each selected robot `i` with a selected neighbour (of the same
/// `piece`, when given) within `max_range`.
fn nearest_distances(
    grid: &mut UniformGrid,
    xs: &[f64],
    ys: &[f64],
    selected: &[bool],
    piece: Option<&[usize]>,
    max_range: f64,
) -> Vec<(usize, f64)> {
    grid.rebuild(max_range, xs, ys, selected);
    let mut out = Vec::new();
    for i in 0..xs.len() {
        if !selected[i] {
            continue;
        }
        let mut best = f64::INFINITY;
        grid.for_each_within(xs[i], ys[i], max_range, |j, _, _, d2| {
            if j != i && d2 < best && piece.is_none_or(|p| p[j] == p[i]) {
                best = d2;
            }
        });
        if best.is_finite() {
            out.push((i, best.sqrt()));
        }
    }
    out
}

/// Fraction of curve sample points (evenly spaced along the curve) within `range` of an
/// active robot.
pub fn coverage(
    grid: &mut UniformGrid,
    samples: &[(f64, f64)],
    xs: &[f64],
    ys: &[f64],
    active: &[bool],
    range: f64,
) -> f64 {
    if samples.is_empty() {
        return 0.0;
    }
    grid.rebuild(range, xs, ys, active);
    let covered = samples
        .iter()
        .filter(|&&(x, y)| {
            let mut hit = false;
            grid.for_each_within(x, y, range, |_, _, _, _| hit = true);
            hit
        })
        .count();
    covered as f64 / samples.len() as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn convergence_time_is_the_start_of_the_last_converged_stretch() {
        let mut c = ConvergenceTracker::default();
        for (t, f) in [(0.0, 0.1), (1.0, 0.96), (2.0, 0.9), (3.0, 0.95), (4.0, 1.0)] {
            c.observe(t, f);
        }
        assert_eq!(c.converged_since(), Some(3.0));
        c.observe(5.0, 0.5);
        assert_eq!(c.converged_since(), None);
    }

    #[test]
    fn evenly_spaced_robots_have_zero_spacing_cv() {
        let xs: Vec<f64> = (0..10).map(|i| i as f64).collect();
        let ys = vec![0.0; 10];
        let mut g = UniformGrid::new(2.0);
        let cv = spacing_cv(&mut g, &xs, &ys, &[true; 10], 2.0).unwrap();
        assert!(cv.abs() < 1e-12);
        let xs2 = [0.0, 1.0, 3.0, 4.0];
        let cv2 = spacing_cv(&mut g, &xs2, &[0.0; 4], &[true; 4], 5.0).unwrap();
        assert!(cv2.abs() < 1e-12); // every robot's nearest is 1 m away
        let xs3 = [0.0, 1.0, 1.5, 4.0];
        assert!(spacing_cv(&mut g, &xs3, &[0.0; 4], &[true; 4], 5.0).unwrap() > 0.3);
    }

    #[test]
    fn contours_spaced_evenly_at_different_spacings_are_even_along_each_contour() {
        // Two lines 10 m apart: one with robots every 0.5 m, one every 1 m.
        let mut xs: Vec<f64> = (0..8).map(|i| 0.5 * i as f64).collect();
        let mut ys = vec![0.0; 8];
        xs.extend((0..6).map(|i| i as f64));
        ys.extend([10.0; 6]);
        let piece: Vec<usize> = (0..14).map(|i| usize::from(i >= 8)).collect();
        let sel = [true; 14];
        let mut g = UniformGrid::new(2.0);
        let pooled = spacing_cv(&mut g, &xs, &ys, &sel, 2.0).unwrap();
        assert!(pooled > 0.3, "pooled {pooled}");
        let along = spacing_cv_along_contour(&mut g, &xs, &ys, &sel, &piece, 2.0).unwrap();
        assert!(along.abs() < 1e-12, "along {along}");
    }

    #[test]
    fn a_neighbour_on_another_contour_does_not_count_along_the_contour() {
        // Robots every 1 m on y = 0; two robots of another piece 0.3 m above the first two.
        let xs = [0.0, 1.0, 2.0, 3.0, 4.0, 0.0, 1.0];
        let ys = [0.0, 0.0, 0.0, 0.0, 0.0, 0.3, 0.3];
        let piece = [0, 0, 0, 0, 0, 1, 1];
        let sel = [true; 7];
        let mut g = UniformGrid::new(2.0);
        assert!(spacing_cv(&mut g, &xs, &ys, &sel, 2.0).unwrap() > 0.3);
        let along = spacing_cv_along_contour(&mut g, &xs, &ys, &sel, &piece, 2.0).unwrap();
        assert!(along.abs() < 1e-12, "along {along}");
        // Robots not selected are nobody's neighbour: robot 1 left out opens a 2 m gap.
        let mut sel2 = sel;
        sel2[1] = false;
        let uneven = spacing_cv_along_contour(&mut g, &xs, &ys, &sel2, &piece, 5.0).unwrap();
        assert!(uneven > 0.1, "{uneven}");
    }

    #[test]
    fn the_gap_figure_sees_an_empty_arc_that_nearest_neighbours_miss() {
        use crate::contour::{Piece, ZeroContour};
        // A circle of circumference 12 as a 1200-gon.
        let r = 12.0 / std::f64::consts::TAU;
        let at = |a: f64| {
            [
                r * (a * std::f64::consts::TAU / 12.0).cos(),
                r * (a * std::f64::consts::TAU / 12.0).sin(),
            ]
        };
        let circle = ZeroContour::from_pieces(vec![Piece {
            points: (0..1200).map(|k| at(k as f64 * 0.01)).collect(),
            closed: true,
        }]);
        let place = |arcs: &[f64]| -> Option<f64> {
            let (xs, ys): (Vec<f64>, Vec<f64>) = arcs.iter().map(|&a| (at(a)[0], at(a)[1])).unzip();
            largest_gap_ratio(&circle, &xs, &ys, &vec![true; arcs.len()])
        };
        // Twelve robots 1 apart: even.
        let even: Vec<f64> = (0..12).map(|k| k as f64).collect();
        assert!((place(&even).unwrap() - 1.0).abs() < 1e-3);
        // Six robots 1 apart on half the circle: the other half, 7 long, is empty. The mean
        // spacing is 2, so 3.5; every robot's nearest neighbour is still 1 away.
        let half: Vec<f64> = (0..6).map(|k| k as f64).collect();
        assert!(
            (place(&half).unwrap() - 3.5).abs() < 1e-3,
            "{:?}",
            place(&half)
        );
        assert_eq!(place(&[3.0]), None, "one robot cuts no arc");
        assert_eq!(
            largest_gap_ratio(
                &ZeroContour::from_pieces(Vec::new()),
                &[0.0],
                &[0.0],
                &[true]
            ),
            None
        );
    }

    #[test]
    fn spacing_along_contours_is_the_rms_of_each_pieces_own_cv() {
        let xs = [0.0, 1.0, 1.5, 4.0, 0.0, 2.0, 3.0];
        let ys = [0.0, 0.0, 0.0, 0.0, 9.0, 9.0, 9.0];
        let piece = [0, 0, 0, 0, 1, 1, 1];
        let mut g = UniformGrid::new(5.0);
        let cv0 = spacing_cv(&mut g, &xs[..4], &ys[..4], &[true; 4], 5.0).unwrap();
        let cv1 = spacing_cv(&mut g, &xs[4..], &ys[4..], &[true; 3], 5.0).unwrap();
        assert!(cv0 > 0.3 && cv1 > 0.3, "{cv0} {cv1}");
        let along = spacing_cv_along_contour(&mut g, &xs, &ys, &[true; 7], &piece, 5.0).unwrap();
        let expect = ((4.0 * cv0 * cv0 + 3.0 * cv1 * cv1) / 7.0).sqrt();
        assert!((along - expect).abs() < 1e-12, "{along} vs {expect}");
        // One piece alone: the plain CV.
        let one =
            spacing_cv_along_contour(&mut g, &xs[..4], &ys[..4], &[true; 4], &piece[..4], 5.0);
        assert!((one.unwrap() - cv0).abs() < 1e-12);
        // A robot alone on its piece has no neighbour there; fewer than two robots: none.
        assert_eq!(
            spacing_cv_along_contour(&mut g, &[0.0, 1.0], &[0.0; 2], &[true; 2], &[0, 1], 5.0),
            None
        );
    }

    #[test]
    fn coverage_counts_samples_near_robots() {
        let samples: Vec<(f64, f64)> = (0..100).map(|i| (i as f64 * 0.1, 0.0)).collect();
        let mut g = UniformGrid::new(1.0);
        let c = coverage(&mut g, &samples, &[0.0], &[0.0], &[true], 1.0);
        assert!((c - 0.10).abs() < 1e-12);
    }

    #[test]
    fn energy_and_lyapunov_follow_eq_4_and_6() {
        let m = step_metrics(
            0.0,
            2.0,
            0.1,
            &[1.0, -2.0],
            &[1.0, 2.0],
            &[1.0, 0.0],
            &[0.0, 2.0],
            &[true, true],
        );
        assert_eq!(m.energy, 2.5);
        assert_eq!(m.lyapunov, 2.0 * 5.0 + 0.5 * (1.0 + 4.0));
        assert_eq!(m.fraction_within, 0.0);
        assert_eq!(m.max_distance, 2.0);
    }
}
