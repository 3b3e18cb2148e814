//! Pictures like the paper's Fig. 5: the function as a heat map, its zero contour, the robots
//! as small oriented boxes (or discs for point masses), the shape's name and metrics in the
//! corner. Drawn with tiny-skia; labels use the public-domain 8×8 bitmap font of `font8x8`,
//! so a picture needs no system fonts.

use anyhow::{Context, Result};
use font8x8::UnicodeFonts;
use isoswarm_core::contour::{Bounds, ZeroContour};
use isoswarm_core::implicit::ImplicitFunction;
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};

/// How robots are drawn.
#[derive(Debug, Clone, Copy)]
pub enum RobotGlyph {
    /// A disc of this radius (m).
    Disc(f64),
    /// An oriented box, length × width (m), heading along the length, its centre this far
    /// ahead of the pose along the heading (m; negative: behind the axle).
    Box(f64, f64, f64),
}

/// One picture's content.
pub struct Scene<'a> {
    /// The function shown.
    pub function: &'a ImplicitFunction,
    /// Its zero contour (extracted once by the caller).
    pub contour: &'a ZeroContour,
    /// Region shown.
    pub view: Bounds,
    /// Robot poses (x, y, θ).
    pub robots: &'a [[f64; 3]],
    /// Glyph for robots.
    pub glyph: RobotGlyph,
    /// Lines of text for the corner.
    pub label: Vec<String>,
}

/// Maps world coordinates (m) to pixels (y up in the world, down in the image).
struct View {
    b: Bounds,
    scale: f32,
    height: f32,
}

impl View {
    fn px(&self, x: f64, y: f64) -> (f32, f32) {
        (
            ((x - self.b.min_x) as f32) * self.scale,
            self.height - ((y - self.b.min_y) as f32) * self.scale,
        )
    }
}

/// A diverging colour map: deep blue inside (f < 0), pale at the curve, warm outside.
fn colour(f: f64) -> [u8; 3] {
    // Compress the range: |f| of a few metres saturates.
    let t = (f / 3.0).clamp(-1.0, 1.0);
    let s = t.abs().sqrt();
    let lerp = |a: f64, b: f64| (a + (b - a) * s).round() as u8;
    if t < 0.0 {
        [lerp(235.0, 30.0), lerp(240.0, 70.0), lerp(250.0, 160.0)]
    } else {
        [lerp(250.0, 180.0), lerp(240.0, 60.0), lerp(230.0, 30.0)]
    }
}

/// Draws `scene` into a new `width`-pixel-wide image (height follows the view's aspect).
pub fn draw(scene: &Scene, width: u32) -> Result<Pixmap> {
    let mut pm = background(scene.function, scene.contour, scene.view, width)?;
    overlay(&mut pm, scene.view, scene.robots, scene.glyph, &scene.label);
    Ok(pm)
}

/// The function as a heat map with its zero contour: the part of a picture that changes only
/// when the function does (an animation draws it once per function).
pub fn background(
    function: &ImplicitFunction,
    contour: &ZeroContour,
    b: Bounds,
    width: u32,
) -> Result<Pixmap> {
    let scale = width as f32 / b.width() as f32;
    let height = ((b.height() as f32) * scale).round().max(1.0) as u32;
    let mut pm = Pixmap::new(width, height).context("picture size must be positive")?;
    let view = View {
        b,
        scale,
        height: height as f32,
    };

    // Heat map: one sample per 2 pixels, batched.
    let step = 2u32;
    let (nx, ny) = (
        width.div_ceil(step) as usize,
        height.div_ceil(step) as usize,
    );
    let d = step as f64 / scale as f64;
    let vals = function.sample_grid(b.min_x + 0.5 * d, b.min_y + 0.5 * d, d, d, nx, ny);
    let data = pm.data_mut();
    for py in 0..height {
        let gy = ny - 1 - ((py / step) as usize).min(ny - 1);
        for px in 0..width {
            let gx = ((px / step) as usize).min(nx - 1);
            let c = colour(vals[gy * nx + gx]);
            let o = 4 * (py * width + px) as usize;
            data[o..o + 4].copy_from_slice(&[c[0], c[1], c[2], 255]);
        }
    }

    // Zero contour.
    let paint = solid(20, 20, 20, 255);
    let stroke = Stroke {
        width: 2.5,
        ..Stroke::default()
    };
    for piece in &contour.pieces {
        let mut pb = PathBuilder::new();
        for (k, p) in piece.points.iter().enumerate() {
            let (x, y) = view.px(p[0], p[1]);
            if k == 0 {
                pb.move_to(x, y)
            } else {
                pb.line_to(x, y)
            }
        }
        if piece.closed {
            pb.close();
        }
        if let Some(path) = pb.finish() {
            pm.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
        }
    }
    Ok(pm)
}

/// Draws the robots and the corner label over a [`background`] of the same view.
pub fn overlay(
    pm: &mut Pixmap,
    b: Bounds,
    robots: &[[f64; 3]],
    glyph: RobotGlyph,
    label: &[String],
) {
    let scale = pm.width() as f32 / b.width() as f32;
    let view = View {
        b,
        scale,
        height: pm.height() as f32,
    };
    // Robots.
    let body = solid(255, 255, 255, 255);
    let edge = solid(0, 0, 0, 255);
    let thin = Stroke {
        width: 1.2,
        ..Stroke::default()
    };
    for r in robots {
        let (cx, cy) = view.px(r[0], r[1]);
        let path = match glyph {
            RobotGlyph::Disc(rad) => {
                PathBuilder::from_circle(cx, cy, (rad as f32 * scale).max(2.0))
            }
            RobotGlyph::Box(l, w, off) => {
                let (s, c) = r[2].sin_cos();
                let (hl, hw) = (0.5 * l, 0.5 * w);
                let mut pb = PathBuilder::new();
                for (k, (u, v)) in [
                    (off + hl, hw),
                    (off - hl, hw),
                    (off - hl, -hw),
                    (off + hl, -hw),
                ]
                .into_iter()
                .enumerate()
                {
                    let (x, y) = view.px(r[0] + c * u - s * v, r[1] + s * u + c * v);
                    if k == 0 {
                        pb.move_to(x, y)
                    } else {
                        pb.line_to(x, y)
                    }
                }
                pb.close();
                pb.finish()
            }
        };
        if let Some(path) = path {
            pm.fill_path(&path, &body, FillRule::Winding, Transform::identity(), None);
            pm.stroke_path(&path, &edge, &thin, Transform::identity(), None);
        }
        if let RobotGlyph::Box(l, _, off) = glyph {
            // Heading tick from the axle centre to the front.
            let (s, c) = r[2].sin_cos();
            let (fx, fy) = view.px(r[0] + c * (off + 0.5 * l), r[1] + s * (off + 0.5 * l));
            let mut pb = PathBuilder::new();
            pb.move_to(cx, cy);
            pb.line_to(fx, fy);
            if let Some(p) = pb.finish() {
                pm.stroke_path(&p, &edge, &thin, Transform::identity(), None);
            }
        }
    }

    // Corner label on a translucent panel.
    let zoom = 2u32;
    let line_h = 10 * zoom;
    let w = label
        .iter()
        .map(|l| l.chars().count() as u32)
        .max()
        .unwrap_or(0)
        * 8
        * zoom
        + 12;
    let h = label.len() as u32 * line_h + 10;
    if let Some(rect) = Rect::from_xywh(6.0, 6.0, w as f32, h as f32) {
        pm.fill_rect(
            rect,
            &solid(255, 255, 255, 210),
            Transform::identity(),
            None,
        );
    }
    for (i, line) in label.iter().enumerate() {
        text(pm, line, 12, 11 + i as u32 * line_h, zoom);
    }
}

/// An anti-aliased solid paint.
pub fn solid(r: u8, g: u8, b: u8, a: u8) -> Paint<'static> {
    let mut p = Paint {
        anti_alias: true,
        ..Paint::default()
    };
    p.set_color(Color::from_rgba8(r, g, b, a));
    p
}

/// Writes 8×8 glyphs scaled by `zoom` at pixel (x, y), black.
pub fn text(pm: &mut Pixmap, s: &str, x: u32, y: u32, zoom: u32) {
    let (w, h) = (pm.width(), pm.height());
    let data = pm.data_mut();
    for (k, ch) in s.chars().enumerate() {
        let glyph = font8x8::BASIC_FONTS
            .get(ch)
            .or_else(|| font8x8::GREEK_FONTS.get(ch))
            .or_else(|| font8x8::LATIN_FONTS.get(ch))
            .unwrap_or([0; 8]);
        for (row, bits) in glyph.iter().enumerate() {
            for col in 0..8u32 {
                if bits & (1 << col) == 0 {
                    continue;
                }
                for dy in 0..zoom {
                    for dx in 0..zoom {
                        let px = x + (k as u32 * 8 + col) * zoom + dx;
                        let py = y + row as u32 * zoom + dy;
                        if px < w && py < h {
                            let o = 4 * (py * w + px) as usize;
                            data[o..o + 4].copy_from_slice(&[0, 0, 0, 255]);
                        }
                    }
                }
            }
        }
    }
}

/// Draws and saves a PNG.
pub fn save_png(scene: &Scene, width: u32, path: &std::path::Path) -> Result<()> {
    let pm = draw(scene, width)?;
    pm.save_png(path)
        .with_context(|| format!("cannot write {}", path.display()))
}
