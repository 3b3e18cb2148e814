//! The colour map of f: ColorBrewer's RdBu (diverging, colour-blind safe), blue inside the
//! shape (f < 0), near white on the curve, red outside, centred on 0 and scaled to the shape.

use isoswarm_core::contour::{Bounds, ZeroContour};
use isoswarm_core::implicit::ImplicitFunction;

/// RdBu's classes (ColorBrewer 2.0, Cynthia Brewer, Apache-2.0) from the curve's near white
/// outwards: blue inside the shape, red outside. The red side stops at a light class: far from
/// the shape f saturates, and a saturated background must not dominate the picture nor hide
/// the robots and the curve.
const INSIDE: [[u8; 3]; 4] = [
    [0xf7, 0xf7, 0xf7],
    [0xd1, 0xe5, 0xf0],
    [0x92, 0xc5, 0xde],
    [0x43, 0x93, 0xc3],
];
const OUTSIDE: [[u8; 3]; 3] = [[0xf7, 0xf7, 0xf7], [0xfd, 0xdb, 0xc7], [0xf4, 0xa5, 0x82]];

/// The range of f a colour map spans: `below` (< 0, inside the shape) to `above` (> 0), 0
/// in the middle; each side is scaled on its own, since f is shallow inside a shape and steep
/// outside it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColourRange {
    /// The value of the deepest blue (< 0).
    pub below: f64,
    /// The value of the strongest red (> 0).
    pub above: f64,
}

/// The colour of `f` (values beyond the range take the end colours; NaN is the curve's).
pub fn diverging(f: f64, range: ColourRange) -> [u8; 3] {
    let (ramp, t): (&[[u8; 3]], f64) = if !f.is_finite() {
        (&OUTSIDE, 0.0)
    } else if f < 0.0 {
        (&INSIDE, (f / range.below).clamp(0.0, 1.0))
    } else {
        (&OUTSIDE, (f / range.above).clamp(0.0, 1.0))
    };
    let x = t * (ramp.len() - 1) as f64;
    let i = (x.floor() as usize).min(ramp.len() - 2);
    let s = x - i as f64;
    let (a, b) = (ramp[i], ramp[i + 1]);
    [0, 1, 2].map(|k| (a[k] as f64 + (b[k] as f64 - a[k] as f64) * s).round() as u8)
}

/// The colour range for `function`: its most negative and most positive values over the
/// shape's own neighbourhood (its zero contour's bounding box grown by a quarter of its size
/// on every side), rounded away from 0 to 1, 2, 2.5 or 5 times a power of ten. The arena and
/// the crowd do not change it, so a shape keeps its colours at any framing and robot count.
pub fn colour_limit(function: &ImplicitFunction, contour: &ZeroContour) -> ColourRange {
    let Some(b) = contour_bounds(contour) else {
        return ColourRange {
            below: -1.0,
            above: 1.0,
        };
    };
    let m = 0.25 * b.width().max(b.height()).max(1e-3);
    let b = b.padded(m);
    let n = 48;
    let (dx, dy) = (b.width() / (n - 1) as f64, b.height() / (n - 1) as f64);
    let vals = function.sample_grid(b.min_x, b.min_y, dx, dy, n, n);
    let (lo, hi) = vals
        .iter()
        .filter(|v| v.is_finite())
        .fold((0.0f64, 0.0f64), |(lo, hi), &v| (lo.min(v), hi.max(v)));
    ColourRange {
        below: -nice_up(-lo),
        above: nice_up(hi),
    }
}

/// The bounding box of a contour's points, if it has any.
pub(crate) fn contour_bounds(contour: &ZeroContour) -> Option<Bounds> {
    let mut pts = contour.pieces.iter().flat_map(|p| p.points.iter());
    let first = pts.next()?;
    let mut b = Bounds {
        min_x: first[0],
        min_y: first[1],
        max_x: first[0],
        max_y: first[1],
    };
    for p in pts {
        b.min_x = b.min_x.min(p[0]);
        b.max_x = b.max_x.max(p[0]);
        b.min_y = b.min_y.min(p[1]);
        b.max_y = b.max_y.max(p[1]);
    }
    Some(b)
}

/// The smallest of 1, 2, 2.5, 5 times a power of ten at or above `v` (1 for none).
pub(crate) fn nice_up(v: f64) -> f64 {
    if !(v.is_finite() && v > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(v.log10().floor());
    for m in [1.0, 2.0, 2.5, 5.0, 10.0] {
        if m * p >= v * (1.0 - 1e-9) {
            return m * p;
        }
    }
    10.0 * p
}

/// The largest of 1, 2, 5 times a power of ten at or below `v`.
pub(crate) fn nice_down(v: f64) -> f64 {
    if !(v.is_finite() && v > 0.0) {
        return 1.0;
    }
    let p = 10f64.powf(v.log10().floor());
    for m in [5.0, 2.0, 1.0] {
        if m * p <= v * (1.0 + 1e-9) {
            return m * p;
        }
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_map_is_centred_on_zero_and_saturates_at_each_end() {
        let r = ColourRange {
            below: -1.0,
            above: 3.0,
        };
        assert_eq!(diverging(0.0, r), [0xf7, 0xf7, 0xf7]);
        assert_eq!(diverging(-1.0, r), INSIDE[3]);
        assert_eq!(diverging(-30.0, r), INSIDE[3]);
        assert_eq!(diverging(3.0, r), OUTSIDE[2]);
        assert_eq!(diverging(1.5, r), OUTSIDE[1]);
        assert_eq!(diverging(f64::NAN, r), [0xf7, 0xf7, 0xf7]);
        // Inside is blue, outside red.
        let (i, o) = (diverging(-0.5, r), diverging(1.0, r));
        assert!(i[2] > i[0] && o[0] > o[2]);
    }

    #[test]
    fn limits_round_up_to_one_two_or_five() {
        assert_eq!(nice_up(3.2), 5.0);
        assert_eq!(nice_up(0.011), 0.02);
        assert_eq!(nice_up(2.0), 2.0);
        assert_eq!(nice_up(2.2), 2.5);
        assert_eq!(nice_down(7.3), 5.0);
        assert_eq!(nice_down(0.3), 0.2);
    }
}
