//! Prints, for each shipped shape (or the shape files given as arguments), the measurements the
//! shape tests check: constraint count, fit condition, outline length, the worst distance from
//! the authored outline to the extracted zero contour, sign agreement with point-in-polygon,
//! spurious contour pieces over the arena, and the range of |∇f| on the contour.
//!
//! `cargo run --release -p isoswarm-core --example shape_report [NAME_OR_PATH ...]`

use std::time::Instant;

use isoswarm_core::contour::{Bounds, ZeroContour};
use isoswarm_core::shapes::Shape;

/// The arena each shipped shape must be free of spurious contours in.
fn arena(name: &str) -> Bounds {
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

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let names: Vec<String> = if args.is_empty() {
        Shape::builtin_names()
            .iter()
            .map(|s| s.to_string())
            .collect()
    } else {
        args
    };
    for n in names {
        let t0 = Instant::now();
        let shape = match Shape::load(&n) {
            Ok(s) => s,
            Err(e) => {
                println!("{n}: {e}");
                continue;
            }
        };
        let t_fit = t0.elapsed();
        let a = arena(&shape.name);
        let t1 = Instant::now();
        let c = ZeroContour::extract(&shape.function, a, 0.03);
        let t_contour = t1.elapsed();
        // Worst outline-to-contour distance, with where it is.
        let mut worst = (0.0, 0.0, 0.0);
        for o in &shape.outlines {
            for p in o {
                let (d, _) = c.distance(p[0], p[1]);
                if d > worst.0 {
                    worst = (d, p[0], p[1]);
                }
            }
        }
        // Sign agreement over the padded outline box.
        let b = shape.bounds().padded(0.5);
        let (mut agree, mut total) = (0usize, 0usize);
        let nx = 160;
        let ny = 160;
        for j in 0..ny {
            for i in 0..nx {
                let x = b.min_x + (i as f64 + 0.5) * b.width() / nx as f64;
                let y = b.min_y + (j as f64 + 0.5) * b.height() / ny as f64;
                total += 1;
                if (shape.function.value(x, y) < 0.0) == shape.contains(x, y) {
                    agree += 1;
                }
            }
        }
        // Spurious: contour points far from every outline.
        let mut spurious = 0.0_f64;
        let mut spurious_at = (0.0, 0.0);
        for (x, y, _) in c.sample_along(0.1) {
            let d = shape.signed_distance(x, y).abs();
            if d > spurious {
                spurious = d;
                spurious_at = (x, y);
            }
        }
        let (mut gmin, mut gmax) = (f64::INFINITY, 0.0_f64);
        let mut gmin_at = (0.0, 0.0);
        for (x, y, _) in c.sample_along(0.05) {
            let (_, gx, gy) = shape.function.value_gradient(x, y);
            let g = gx.hypot(gy);
            if g < gmin {
                gmin_at = (x, y);
            }
            gmin = gmin.min(g);
            gmax = gmax.max(g);
        }
        let ins = shape.constraints.iter().filter(|c| c.value < 0.0).count();
        let outs = shape.constraints.iter().filter(|c| c.value > 0.0).count();
        println!(
            "{:>16}: {:3} constraints ({} on, {ins} in, {outs} out) cond {:.2e} resid {:.1e} | \
             outline {:.1} m, bounds [{:.2},{:.2}]x[{:.2},{:.2}] | contour {} pieces {:.1} m \
             ({:.0} ms, fit {:.1} ms) | worst {:.1} mm at ({:.2},{:.2}) | sign {:.2}% | far {:.1} mm at ({:.2},{:.2}) | |grad| [{:.2} at ({:.2},{:.2}), {:.2}]",
            shape.name,
            shape.constraints.len(),
            shape.constraints.len() - ins - outs,
            shape.report.condition,
            shape.report.max_relative_residual,
            shape.outline_length(),
            shape.bounds().min_x,
            shape.bounds().max_x,
            shape.bounds().min_y,
            shape.bounds().max_y,
            c.pieces.len(),
            c.length(),
            t_contour.as_secs_f64() * 1e3,
            t_fit.as_secs_f64() * 1e3,
            worst.0 * 1e3,
            worst.1,
            worst.2,
            100.0 * agree as f64 / total as f64,
            spurious * 1e3,
            spurious_at.0,
            spurious_at.1,
            gmin,
            gmin_at.0,
            gmin_at.1,
            gmax
        );
    }
}
