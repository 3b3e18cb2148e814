//! Density across the pieces of a contour: what a robot needs to decide whether to leave its
//! piece for another, and where to go (see [`BalanceParams`]).
//!
//! The paper leaves each robot on the piece whose catchment it reaches first, so a function of
//! several pieces keeps the split the start positions made: on LUIZ the robots that start by
//! the L crowd it while U and I stay sparse. Every robot can compute the pieces and their
//! lengths from the broadcast function, and its own spacing from the neighbours it senses; with
//! the swarm size that makes the even spacing `L / N`, which a robot on a crowded piece
//! compares its own with.
//!
//! ```
//! use isoswarm_core::balance::{Pieces, spacing_on_curve};
//!
//! // Two unit circles 4 m apart (`Pieces::of` computes them from a function).
//! let circle = |cx: f64| isoswarm_core::contour::Piece {
//!     points: (0..64)
//!         .map(|k| {
//!             let a = k as f64 / 64.0 * std::f64::consts::TAU;
//!             [cx + a.cos(), a.sin()]
//!         })
//!         .collect(),
//!     closed: true,
//! };
//! let pieces = Pieces::from_contour(isoswarm_core::contour::ZeroContour::from_pieces(vec![
//!     circle(-2.0),
//!     circle(2.0),
//! ]));
//! assert_eq!(pieces.len(), 2);
//! assert!((pieces.total_length() - 2.0 * std::f64::consts::TAU).abs() < 0.01);
//! // A robot on the left circle is sent to a point of the right one.
//! let (x, _y) = pieces.destination(-3.0, 0.0, 0.3, 0.7).unwrap();
//! assert!(x > 0.9);
//! // Neighbours ahead and behind on the curve x = 0, 0.5 and 0.7 m away: spacing 0.6.
//! let on_axis = |wx: f64, _wy: f64| wx;
//! let s = spacing_on_curve(0.2, (1.0, 0.0), [(0.0, 0.5), (0.0, -0.7)].into_iter(), on_axis);
//! assert!((s - 0.6).abs() < 1e-12);
//! ```

use crate::contour::{Bounds, ZeroContour};
use crate::implicit::ImplicitFunction;

pub use crate::params::BalanceParams;

/// Grid spacing (m) of the contour a robot computes from the broadcast function: fine enough
/// for the letters' strokes, and the vertices are refined onto the zero anyway.
const RESOLUTION: f64 = 0.05;

/// How far (m) beyond the function's centres the contour is looked for: the fitted shapes'
/// outside constraints lie beyond their outlines, so their zero contour lies within.
const MARGIN: f64 = 2.0;

/// The zero contour's pieces and their lengths, as every robot computes them from the
/// broadcast function.
#[derive(Debug, Clone)]
pub struct Pieces {
    contour: ZeroContour,
    lengths: Vec<f64>,
    total: f64,
}

impl Pieces {
    /// The pieces of `f`'s zero contour within its centres' reach.
    pub fn of(f: &ImplicitFunction) -> Self {
        let (xs, ys) = (f.centres_x(), f.centres_y());
        let lo = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        let bounds = Bounds {
            min_x: lo(xs) - MARGIN,
            min_y: lo(ys) - MARGIN,
            max_x: hi(xs) + MARGIN,
            max_y: hi(ys) + MARGIN,
        };
        Self::from_contour(ZeroContour::extract(f, bounds, RESOLUTION))
    }

    /// Pieces of an already-computed contour.
    pub fn from_contour(contour: ZeroContour) -> Self {
        let lengths: Vec<f64> = contour.pieces.iter().map(|p| p.length()).collect();
        let total = lengths.iter().sum();
        Self {
            contour,
            lengths,
            total,
        }
    }

    /// Number of pieces.
    pub fn len(&self) -> usize {
        self.lengths.len()
    }

    /// Whether the contour has no piece.
    pub fn is_empty(&self) -> bool {
        self.lengths.is_empty()
    }

    /// Total length of the contour (m).
    pub fn total_length(&self) -> f64 {
        self.total
    }

    /// A point to go to from (`x`, `y`), on a piece other than the nearest one: the piece
    /// drawn with `u_piece ∈ [0, 1)` among the others, weighted by length over distance (a
    /// near piece before a far one of the same length), the point along it by `u_along`.
    /// `None` with fewer than two pieces.
    pub fn destination(&self, x: f64, y: f64, u_piece: f64, u_along: f64) -> Option<(f64, f64)> {
        if self.len() < 2 {
            return None;
        }
        let (_, own) = self.contour.distance(x, y);
        // Once per piece (each a scan of its vertices); decisions are rare, so the small
        // vector is no per-step cost.
        let weights: Vec<f64> = (0..self.len())
            .map(|j| {
                if j == own {
                    return 0.0;
                }
                let d = self.contour.pieces[j]
                    .points
                    .iter()
                    .map(|q| (q[0] - x).hypot(q[1] - y))
                    .fold(f64::INFINITY, f64::min);
                self.lengths[j] / d.max(1.0)
            })
            .collect();
        let sum: f64 = weights.iter().sum();
        if !(sum > 0.0 && sum.is_finite()) {
            return None;
        }
        let mut left = u_piece * sum;
        let mut pick = None;
        for (j, &w) in weights.iter().enumerate() {
            if w > 0.0 {
                pick = Some(j);
                if left < w {
                    break;
                }
                left -= w;
            }
        }
        let j = pick?;
        self.contour.point_at(j, u_along * self.lengths[j])
    }
}

/// A robot's spacing along the curve from the neighbours it senses: the mean of the distances
/// to the nearest neighbour on the curve ahead of it (along its tangent, from its gradient
/// `(gx, gy)`) and the nearest behind. `value_at(wx, wy)` is the function at the neighbour at
/// offset `(wx, wy)`, which the robot evaluates where it senses it (a first-order estimate
/// from its own gradient misses neighbours round a tight bend); a neighbour is on the curve
/// within `band`. Infinite when either side has none (the robot is at a gap, or alone).
pub fn spacing_on_curve(
    band: f64,
    (gx, gy): (f64, f64),
    neighbours: impl Iterator<Item = (f64, f64)>,
    value_at: impl Fn(f64, f64) -> f64,
) -> f64 {
    let (tx, ty) = (-gy, gx);
    let (mut ahead, mut behind) = (f64::INFINITY, f64::INFINITY);
    for (wx, wy) in neighbours {
        let d = wx.hypot(wy);
        let side_ahead = wx * tx + wy * ty >= 0.0;
        // Only a neighbour nearer than the best so far on its side is worth evaluating.
        if d >= if side_ahead { ahead } else { behind } || value_at(wx, wy).abs() >= band {
            continue;
        }
        if side_ahead {
            ahead = d;
        } else {
            behind = d;
        }
    }
    0.5 * (ahead + behind)
}

/// The probability that a robot at spacing `s` leaves a piece where the even spacing is
/// `even`: the fraction of its piece's robots that must go for the rest to spread at `even`
/// (`n` robots at `s` cover `n s`, which holds `n s / even`), zero within the margin.
pub fn leave_probability(p: &BalanceParams, s: f64, even: f64) -> f64 {
    if !(s.is_finite() && even > 0.0) || s >= (1.0 - p.margin) * even {
        return 0.0;
    }
    (1.0 - s / even).clamp(0.0, 1.0)
}

/// The acceleration that drives a robot from (`x`, `y`) to its destination: `acceleration`
/// towards it, easing off within a metre.
pub fn towards(acceleration: f64, (x, y): (f64, f64), (tx, ty): (f64, f64)) -> (f64, f64) {
    let (dx, dy) = (tx - x, ty - y);
    let d = dx.hypot(dy);
    if d <= 0.0 {
        return (0.0, 0.0);
    }
    let a = acceleration * d.min(1.0) / d;
    (a * dx, a * dy)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contour::Piece;

    fn circle(cx: f64, r: f64) -> Piece {
        Piece {
            points: (0..400)
                .map(|k| {
                    let a = k as f64 / 400.0 * std::f64::consts::TAU;
                    [cx + r * a.cos(), r * a.sin()]
                })
                .collect(),
            closed: true,
        }
    }

    #[test]
    fn a_destination_is_on_another_piece_drawn_by_length_over_distance() {
        // Three circles: radius 1 at x = 0 (the robot's), radius 1 at x = 4, radius 2 at x = 12.
        let p = Pieces::from_contour(ZeroContour::from_pieces(vec![
            circle(0.0, 1.0),
            circle(4.0, 1.0),
            circle(12.0, 2.0),
        ]));
        let from = (1.0, 0.0);
        let mut near = 0;
        let draws = 1000;
        for k in 0..draws {
            let u = (k as f64 + 0.5) / draws as f64;
            let (x, y) = p
                .destination(from.0, from.1, u, (u * 7.31).fract())
                .unwrap();
            let on_near = ((x - 4.0).hypot(y) - 1.0).abs() < 1e-3;
            let on_far = ((x - 12.0).hypot(y) - 2.0).abs() < 1e-3;
            assert!(on_near ^ on_far, "({x}, {y}) is on neither other circle");
            near += on_near as usize;
        }
        // Weights: 2π/2 for the near one (2 m away), 4π/9 for the far one (9 m away).
        let want = (1.0 / 2.0) / (1.0 / 2.0 + 2.0 / 9.0);
        let got = near as f64 / draws as f64;
        assert!((got - want).abs() < 0.01, "{got} against {want}");
        // One piece: nowhere to go.
        let one = Pieces::from_contour(ZeroContour::from_pieces(vec![circle(0.0, 1.0)]));
        assert_eq!(one.destination(1.0, 0.0, 0.5, 0.5), None);
    }

    #[test]
    fn points_along_a_piece_follow_its_arc_length() {
        let c = ZeroContour::from_pieces(vec![Piece {
            points: vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0]],
            closed: true,
        }]);
        assert_eq!(c.point_at(0, 0.0), Some((0.0, 0.0)));
        assert_eq!(c.point_at(0, 1.5), Some((1.5, 0.0)));
        assert_eq!(c.point_at(0, 2.5), Some((2.0, 0.5)));
        assert_eq!(c.point_at(0, 5.5), Some((0.0, 0.5)));
        assert_eq!(c.point_at(0, 99.0), Some((0.0, 0.0)));
        assert_eq!(c.point_at(1, 0.0), None);
    }

    #[test]
    fn spacing_counts_the_nearest_on_the_curve_each_side() {
        // A robot at (1, 0) on the unit circle f = |q| − 1, tangent +y.
        let f = |wx: f64, wy: f64| (1.0 + wx).hypot(wy) - 1.0;
        let g = (1.0, 0.0);
        // Neighbours on the circle 0.9 rad ahead and 1.2 rad behind (0.38 and 0.64 m in from
        // the tangent line: a first-order estimate would take both as off the curve), one off
        // it nearer still, one on it farther ahead.
        let on = |a: f64| (a.cos() - 1.0, a.sin());
        let nb = [on(1.4), on(0.9), (0.5, 0.1), on(-1.2)];
        let s = spacing_on_curve(0.2, g, nb.into_iter(), f);
        let chord = |a: f64| 2.0 * (a / 2.0f64).sin();
        let want = 0.5 * (chord(0.9) + chord(1.2));
        assert!((s - want).abs() < 1e-12, "{s} against {want}");
        // Nothing behind: at a gap.
        let s = spacing_on_curve(0.2, g, [on(0.9)].into_iter(), f);
        assert!(s.is_infinite());
    }

    #[test]
    fn the_leave_probability_brings_a_crowded_piece_to_the_even_spacing() {
        let p = BalanceParams::default();
        // 20 robots 0.5 m apart on 10 m, where 1 m is even: 10 must go, a half.
        assert!((leave_probability(&p, 0.5, 1.0) - 0.5).abs() < 1e-12);
        // Within the margin, at the even spacing, sparser, or at a gap: nobody leaves.
        assert_eq!(leave_probability(&p, 0.9, 1.0), 0.0);
        assert_eq!(leave_probability(&p, 1.0, 1.0), 0.0);
        assert_eq!(leave_probability(&p, 1.5, 1.0), 0.0);
        assert_eq!(leave_probability(&p, f64::INFINITY, 1.0), 0.0);
    }

    #[test]
    fn the_drive_towards_a_destination_eases_off_near_it() {
        let (ax, ay) = towards(1.0, (0.0, 0.0), (3.0, 4.0));
        assert!((ax - 0.6).abs() < 1e-12 && (ay - 0.8).abs() < 1e-12);
        let (ax, ay) = towards(1.0, (0.0, 0.0), (0.3, 0.4));
        assert!((ax - 0.3).abs() < 1e-12 && (ay - 0.4).abs() < 1e-12);
        assert_eq!(towards(1.0, (1.0, 1.0), (1.0, 1.0)), (0.0, 0.0));
    }
}
