//! Sweeps the sampling parameters of a shape file and prints, for each combination, the worst
//! first-order distance |f|/|∇f| along the authored outline: a quick way to choose how to
//! spend a constraint budget when authoring a shape.
//!
//! `cargo run --release -p isoswarm-core --example sampling_sweep -- FILE.toml TOTAL [REFINE]`
//! tries every split of TOTAL constraints (minus far-field and explicit ones) into on-curve,
//! inside and outside points, for a few normal offsets and curvature weights.

use isoswarm_core::shapes::{Shape, ShapeSpec};

/// Worst first-order distance and smallest |∇f| along the outline.
fn worst(shape: &Shape) -> (f64, f64) {
    let (mut w, mut g) = (0.0_f64, f64::INFINITY);
    for o in &shape.outlines {
        for p in o.iter().step_by(2) {
            let (v, gx, gy) = shape.function.value_gradient(p[0], p[1]);
            w = w.max(v.abs() / gx.hypot(gy).max(1e-12));
            g = g.min(gx.hypot(gy));
        }
    }
    (w, g)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let path = &args[0];
    let total: usize = args[1].parse().expect("TOTAL");
    let refine: usize = args
        .get(2)
        .map(|s| s.parse().expect("REFINE"))
        .unwrap_or(30);
    let text = std::fs::read_to_string(path).expect("read");
    let spec: ShapeSpec = toml::from_str(&text).expect("parse");
    let fixed = spec.constraint.len() + spec.sampling.far_field.as_ref().map_or(0, |f| f.count);
    let mut results = Vec::new();
    for off_total in (8..=40).step_by(4) {
        for in_share in [0.5, 0.7] {
            let inside = ((off_total as f64) * in_share).round() as usize;
            let outside = off_total - inside;
            if inside + outside > 0 && (in_share != 0.5 && off_total == 0) {
                continue;
            }
            let Some(on) = total.checked_sub(fixed + off_total) else {
                continue;
            };
            for offset in [0.7, 0.85] {
                for cw in [0.0, 0.5] {
                    let mut s = spec.clone();
                    s.sampling.on_curve = on;
                    s.sampling.inside = inside;
                    s.sampling.outside = outside;
                    s.sampling.normal_offset = offset;
                    s.sampling.curvature_weight = cw;
                    s.sampling.refine = refine;
                    if let Ok(shape) = Shape::from_spec(&s, path) {
                        let (w, g) = worst(&shape);
                        // The controller gains assume a slope near 1 on the contour.
                        if g >= 0.45 {
                            results.push((w, on, inside, outside, offset, cw, g));
                        }
                    }
                }
            }
        }
    }
    results.sort_by(|a, b| a.0.total_cmp(&b.0));
    for r in results.iter().take(8) {
        println!(
            "{path}: worst {:.1} mm  on {} in {} out {} offset {} cw {} min|grad| {:.2}",
            r.0 * 1e3,
            r.1,
            r.2,
            r.3,
            r.4,
            r.5,
            r.6
        );
    }
}
