//! Helpers shared by the shape tests.
#![allow(dead_code)]

use isoswarm_core::contour::{Bounds, ZeroContour};
use isoswarm_core::shapes::Shape;

/// Shipped shapes that are letters: their contour must trace the outline within 5 cm.
pub const LETTERS: &[&str] = &["G", "R", "A", "S", "P", "LUIZ"];

/// The ER1 experiment's shapes: 7 and 14 constraints, as in the paper.
pub const ER1: &[&str] = &["er1_ellipse", "er1_two_ellipses"];

/// Letters must trace their authored outline this closely (m).
pub const LETTER_TOLERANCE: f64 = 0.05;

/// The ER1 shapes keep the paper's constraint counts (6 points on each ellipse and one inside),
/// and a thin-plate spline through six points of an ellipse of axis ratio 5:3 cannot follow it
/// to 5 cm: between the points its zero contour rounds the ellipse towards a circle. This is
/// the documented tolerance for them (m); the robots' task there (converge, split) does not
/// need more.
pub const ER1_TOLERANCE: f64 = 0.16;

/// How closely shape `name`'s zero contour must trace its outline (m).
pub fn tolerance(name: &str) -> f64 {
    if ER1.contains(&name) {
        ER1_TOLERANCE
    } else {
        LETTER_TOLERANCE
    }
}

/// The arena each shipped shape must be free of spurious contours in.
pub fn arena(name: &str) -> Bounds {
    match name {
        "LUIZ" => Bounds {
            min_x: -15.0,
            min_y: -10.0,
            max_x: 15.0,
            max_y: 10.0,
        },
        n if n.starts_with("er1") => Bounds::square(6.0),
        _ => Bounds::square(12.0),
    }
}

/// Every shipped shape, loaded.
pub fn shipped() -> Vec<Shape> {
    Shape::builtin_names()
        .iter()
        .map(|n| Shape::builtin(n).expect(n))
        .collect()
}

/// The zero contour of a shape over its arena, at 3 cm.
pub fn contour(shape: &Shape) -> ZeroContour {
    ZeroContour::extract(&shape.function, arena(&shape.name), 0.03)
}

/// Every shape's outline points, densified to at most 2 cm apart.
pub fn dense_outline(shape: &Shape) -> Vec<[f64; 2]> {
    let mut out = Vec::new();
    for o in &shape.outlines {
        for i in 0..o.len() {
            let (a, b) = (o[i], o[(i + 1) % o.len()]);
            let n = ((b[0] - a[0]).hypot(b[1] - a[1]) / 0.02).ceil().max(1.0) as usize;
            for k in 0..n {
                let t = k as f64 / n as f64;
                out.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
            }
        }
    }
    out
}

/// A small deterministic generator (SplitMix64) for test points.
pub struct Rng(pub u64);

impl Rng {
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
}
