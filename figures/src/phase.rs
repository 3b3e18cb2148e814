//! The phase figure: heat map of f, zero contour, robots, axes, scale bar, colour bar,
//! caption; the same drawing on the bitmap and the SVG backend.

use std::path::Path;

use isoswarm_core::contour::{Bounds, ZeroContour};
use isoswarm_core::implicit::ImplicitFunction;
use plotters::coord::Shift;
use plotters::element::BitMapElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::colour::{ColourRange, colour_limit, diverging, nice_down};
use crate::style::{self, FONT_NAME, INK, ROBOT};
use crate::{FigureError, RgbImage, draw_err, register_font, write_file};

/// How robots are drawn, to scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RobotGlyph {
    /// A disc of this radius (m), for point masses (which have no heading).
    Disc(f64),
    /// An oriented box, length × width (m), heading along the length, its centre this far
    /// ahead of the pose along the heading (m; negative: behind the axle).
    Box(f64, f64, f64),
}

/// What a figure is framed on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Framing {
    /// The shape's zero contour and every robot, with a margin (the default).
    Swarm,
    /// The whole arena.
    Arena,
    /// This region (m), as an animation keeps one frame for all its pictures.
    Fixed(Bounds),
}

impl Framing {
    /// `swarm` or `arena`, as the command line and Python spell it.
    pub fn parse(s: &str) -> Result<Self, FigureError> {
        match s {
            "swarm" => Ok(Self::Swarm),
            "arena" => Ok(Self::Arena),
            _ => Err(FigureError::Invalid(format!(
                "frame must be 'swarm' or 'arena', got {s:?}"
            ))),
        }
    }
}

/// The region a figure shows: for [`Framing::Swarm`], the bounding box of `points` (the zero
/// contour and the robots) grown by a margin and kept inside the arena; then widened, never
/// cut, so that its height is between 0.6 and 1.4 times its width.
pub fn frame(
    points: impl IntoIterator<Item = [f64; 2]>,
    arena: Bounds,
    framing: Framing,
) -> Bounds {
    let b = match framing {
        Framing::Arena => arena,
        Framing::Fixed(b) => b,
        Framing::Swarm => {
            let mut b: Option<Bounds> = None;
            for [x, y] in points {
                if !(x.is_finite() && y.is_finite()) {
                    continue;
                }
                let (x, y) = (
                    x.clamp(arena.min_x, arena.max_x),
                    y.clamp(arena.min_y, arena.max_y),
                );
                b = Some(match b {
                    None => Bounds {
                        min_x: x,
                        min_y: y,
                        max_x: x,
                        max_y: y,
                    },
                    Some(b) => Bounds {
                        min_x: b.min_x.min(x),
                        min_y: b.min_y.min(y),
                        max_x: b.max_x.max(x),
                        max_y: b.max_y.max(y),
                    },
                });
            }
            match b {
                None => arena,
                Some(b) => {
                    let m = 0.06 * b.width().max(b.height()) + 0.5;
                    b.padded(m)
                }
            }
        }
    };
    let (cx, cy) = (0.5 * (b.min_x + b.max_x), 0.5 * (b.min_y + b.max_y));
    let (mut w, mut h) = (b.width().max(1e-3), b.height().max(1e-3));
    if h < 0.6 * w {
        h = 0.6 * w;
    } else if h > 1.4 * w {
        w = h / 1.4;
    }
    Bounds {
        min_x: cx - 0.5 * w,
        max_x: cx + 0.5 * w,
        min_y: cy - 0.5 * h,
        max_y: cy + 0.5 * h,
    }
}

/// One phase as it ended.
#[derive(Debug, Clone)]
pub struct PhaseFigure<'a> {
    /// The function shown.
    pub function: &'a ImplicitFunction,
    /// Its zero contour.
    pub contour: &'a ZeroContour,
    /// Robot poses (x m, y m, θ rad).
    pub robots: &'a [[f64; 3]],
    /// How robots are drawn.
    pub glyph: RobotGlyph,
    /// Lines of the caption under the axes.
    pub caption: Vec<String>,
    /// The arena (m).
    pub arena: Bounds,
    /// What the figure is framed on.
    pub framing: Framing,
}

/// The part of a figure that changes only with the function and the frame: the heat map
/// and its colour scale, computed once for the frames of an animation.
#[derive(Debug, Clone)]
pub struct Backdrop {
    view: Bounds,
    limit: ColourRange,
    layout: Layout,
    heat: Vec<u8>,
}

/// Pixel layout of a figure.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Layout {
    width: u32,
    height: u32,
    zoom: f64,
    left: u32,
    top: u32,
    right: u32,
    xlab: u32,
    plot_w: u32,
    plot_h: u32,
    line_h: u32,
}

impl Layout {
    fn new(view: Bounds, width: u32, caption_lines: usize) -> Result<Self, FigureError> {
        crate::check_width(width)?;
        // Laid out as a figure 7 inches wide at the style's DPI, scaled to `width`.
        let zoom = (width as f64 / (7.0 * style::DPI)).max(0.6);
        let z = |v: f64| (v * zoom).round() as u32;
        let (left, top, right, xlab) = (z(62.0), z(10.0), z(80.0), z(46.0));
        let line_h = z(20.0);
        let plot_w = width.saturating_sub(left + right).max(16);
        let plot_h = ((plot_w as f64) * view.height() / view.width())
            .round()
            .max(16.0) as u32;
        let caption = if caption_lines > 0 {
            caption_lines as u32 * line_h + z(10.0)
        } else {
            z(6.0)
        };
        Ok(Self {
            width,
            height: top + plot_h + xlab + caption,
            zoom,
            left,
            top,
            right,
            xlab,
            plot_w,
            plot_h,
            line_h,
        })
    }

    fn z(&self, v: f64) -> f64 {
        v * self.zoom
    }

    fn font(&self, pt: f64) -> f64 {
        style::font_size(pt, self.zoom)
    }
}

impl PhaseFigure<'_> {
    /// The region shown (see [`frame`]).
    pub fn view(&self) -> Bounds {
        let pts = self
            .contour
            .pieces
            .iter()
            .flat_map(|p| p.points.iter().copied())
            .chain(self.robots.iter().map(|r| [r[0], r[1]]));
        frame(pts, self.arena, self.framing)
    }

    /// The heat map for a `width`-pixel figure: computed once, reused by every picture of
    /// the same function, frame, width and caption length.
    pub fn backdrop(&self, width: u32) -> Result<Backdrop, FigureError> {
        let view = self.view();
        let layout = Layout::new(view, width, self.caption.len())?;
        let limit = colour_limit(self.function, self.contour);
        let (w, h) = (layout.plot_w as usize, layout.plot_h as usize);
        // f is smooth: sampled every other pixel (corners of 2×2 cells) and interpolated
        // bilinearly, a quarter of the evaluations for the same picture.
        let (nx, ny) = (w.div_ceil(2) + 1, h.div_ceil(2) + 1);
        let (dx, dy) = (
            2.0 * view.width() / w as f64,
            2.0 * view.height() / h as f64,
        );
        let vals = self
            .function
            .sample_grid(view.min_x, view.min_y, dx, dy, nx, ny);
        let mut heat = vec![0u8; 3 * w * h];
        for j in 0..h {
            // Image rows run top to bottom, grid rows bottom to top.
            let gy = (h as f64 - j as f64 - 0.5) / 2.0;
            let (y0, ty) = ((gy.floor() as usize).min(ny - 2), gy - gy.floor());
            for i in 0..w {
                let gx = (i as f64 + 0.5) / 2.0;
                let (x0, tx) = ((gx.floor() as usize).min(nx - 2), gx - gx.floor());
                let at = |x: usize, y: usize| vals[y * nx + x];
                let f = (1.0 - ty) * ((1.0 - tx) * at(x0, y0) + tx * at(x0 + 1, y0))
                    + ty * ((1.0 - tx) * at(x0, y0 + 1) + tx * at(x0 + 1, y0 + 1));
                heat[3 * (j * w + i)..3 * (j * w + i) + 3].copy_from_slice(&diverging(f, limit));
            }
        }
        Ok(Backdrop {
            view,
            limit,
            layout,
            heat,
        })
    }

    /// The figure as an RGB image `width` pixels wide (its height follows the frame's
    /// aspect and the caption).
    pub fn to_rgb(&self, width: u32) -> Result<RgbImage, FigureError> {
        self.to_rgb_on(&self.backdrop(width)?)
    }

    /// The figure drawn over a [`Backdrop`] made by [`Self::backdrop`] (same function and
    /// frame).
    pub fn to_rgb_on(&self, bd: &Backdrop) -> Result<RgbImage, FigureError> {
        register_font()?;
        let l = bd.layout;
        let mut data = vec![255u8; 3 * l.width as usize * l.height as usize];
        {
            let root =
                BitMapBackend::with_buffer(&mut data, (l.width, l.height)).into_drawing_area();
            self.draw(&root, bd)?;
            root.present().map_err(draw_err("the phase figure"))?;
        }
        Ok(RgbImage {
            width: l.width,
            height: l.height,
            data,
        })
    }

    /// The figure as SVG text, `width` pixels wide; the heat map is embedded as a PNG, the
    /// rest (axes, text, contour, robots) is vector.
    pub fn to_svg(&self, width: u32) -> Result<String, FigureError> {
        self.to_svg_on(&self.backdrop(width)?)
    }

    /// The SVG drawn over a [`Backdrop`] made by [`Self::backdrop`].
    pub fn to_svg_on(&self, bd: &Backdrop) -> Result<String, FigureError> {
        register_font()?;
        let l = bd.layout;
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, (l.width, l.height)).into_drawing_area();
            self.draw(&root, bd)?;
            root.present().map_err(draw_err("the phase figure"))?;
        }
        // plotters-svg 0.3.7 labels its embedded bitmaps `data:png`, a media type viewers do
        // not know; `image/png` is the registered one.
        Ok(out.replace("href=\"data:png;base64,", "href=\"data:image/png;base64,"))
    }

    /// Writes the figure as PNG to `png` and as SVG beside it (same name, `.svg`).
    pub fn save(&self, png: &Path, width: u32) -> Result<(), FigureError> {
        let bd = self.backdrop(width)?;
        let img = self.to_rgb_on(&bd)?;
        write_file(png, &img.to_png()?)?;
        write_file(&png.with_extension("svg"), self.to_svg_on(&bd)?.as_bytes())
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        bd: &Backdrop,
    ) -> Result<(), FigureError> {
        let err = draw_err("the phase figure");
        let (l, v) = (bd.layout, bd.view);
        root.fill(&WHITE).map_err(&err)?;
        let tick = (FONT_NAME, l.font(style::TICK_PT)).into_font().color(&INK);
        let label = (FONT_NAME, l.font(style::LABEL_PT)).into_font().color(&INK);
        let upper = root
            .clone()
            .shrink((0, 0), (l.width - l.right, l.top + l.plot_h + l.xlab));
        let mut chart = ChartBuilder::on(&upper)
            .margin_top(l.top)
            .margin_left(l.z(8.0) as u32)
            .x_label_area_size(l.xlab)
            .y_label_area_size(l.left - l.z(8.0) as u32)
            .build_cartesian_2d(v.min_x..v.max_x, v.min_y..v.max_y)
            .map_err(&err)?;
        let step = nice_down(v.width().max(v.height()) / 6.0);
        let decimals = if step >= 1.0 {
            0
        } else if step >= 0.1 {
            1
        } else {
            2
        };
        let fmt = move |x: &f64| {
            let s = format!("{x:.decimals$}");
            if s.trim_start_matches('-')
                .chars()
                .all(|c| c == '0' || c == '.')
            {
                "0".to_string()
            } else {
                s
            }
        };
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(8)
            .y_labels(8)
            .x_label_formatter(&fmt)
            .y_label_formatter(&fmt)
            .label_style(tick.clone())
            .axis_desc_style(label.clone())
            .axis_style(INK.stroke_width(1))
            .x_desc("x (m)")
            .y_desc("y (m)")
            .draw()
            .map_err(&err)?;
        let plot = chart.plotting_area();
        let ((px0, px1), (py0, py1)) = {
            let (xr, yr) = plot.get_pixel_range();
            ((xr.start, xr.end), (yr.start, yr.end))
        };
        let (pw, ph) = ((px1 - px0) as u32, (py1 - py0) as u32);
        // The heat map was sampled for the layout's plot size; plotters' own rounding may
        // differ by a pixel, so the map is blitted at its own size.
        let heat = BitMapElement::<_>::with_owned_buffer(
            (v.min_x, v.max_y),
            (l.plot_w, l.plot_h),
            bd.heat.clone(),
        )
        .ok_or_else(|| FigureError::Invalid("heat map size".into()))?;
        plot.draw(&heat).map_err(&err)?;

        let per_m = pw as f64 / v.width();
        let glyph_px = match self.glyph {
            RobotGlyph::Disc(r) => 2.0 * r * per_m,
            RobotGlyph::Box(len, _, _) => len * per_m,
        };
        // Under about five pixels a glyph is a speck: dots instead, and the curve on top so
        // the crowd does not hide the shape.
        let dots = glyph_px < 5.0;
        let crowd = dots || self.robots.len() > 200;
        let curve_w = l.z(2.2).max(1.5) as u32;
        let draw_curve = |halo: bool| -> Result<(), FigureError> {
            for piece in &self.contour.pieces {
                let mut pts: Vec<(f64, f64)> = piece.points.iter().map(|p| (p[0], p[1])).collect();
                if piece.closed
                    && let Some(&first) = pts.first()
                {
                    pts.push(first);
                }
                if halo {
                    plot.draw(&PathElement::new(
                        pts.clone(),
                        WHITE.mix(0.8).stroke_width(curve_w + l.z(3.0) as u32),
                    ))
                    .map_err(&err)?;
                }
                plot.draw(&PathElement::new(pts, INK.stroke_width(curve_w)))
                    .map_err(&err)?;
            }
            Ok(())
        };
        if !crowd {
            draw_curve(false)?;
        }
        let edge = INK.stroke_width(l.z(1.0).max(1.0) as u32);
        if dots {
            let r = l.z(1.6).max(1.0) as i32;
            for p in self.robots {
                plot.draw(&Circle::new((p[0], p[1]), r, INK.mix(0.55).filled()))
                    .map_err(&err)?;
            }
        } else {
            for p in self.robots {
                match self.glyph {
                    RobotGlyph::Disc(rad) => {
                        let r = (rad * per_m).round().max(2.0) as i32;
                        plot.draw(&Circle::new((p[0], p[1]), r, ROBOT.filled()))
                            .map_err(&err)?;
                        plot.draw(&Circle::new((p[0], p[1]), r, edge))
                            .map_err(&err)?;
                    }
                    RobotGlyph::Box(len, wid, off) => {
                        let (s, c) = p[2].sin_cos();
                        let at = |u: f64, w: f64| (p[0] + c * u - s * w, p[1] + s * u + c * w);
                        let (hl, hw) = (0.5 * len, 0.5 * wid);
                        let corners = vec![
                            at(off + hl, hw),
                            at(off - hl, hw),
                            at(off - hl, -hw),
                            at(off + hl, -hw),
                        ];
                        plot.draw(&Polygon::new(corners.clone(), ROBOT.filled()))
                            .map_err(&err)?;
                        let mut ring = corners;
                        ring.push(ring[0]);
                        plot.draw(&PathElement::new(ring, edge)).map_err(&err)?;
                        // The heading: a dark wedge from the box's middle to its front.
                        let wedge = vec![at(off + hl, 0.0), at(off, hw), at(off, -hw)];
                        plot.draw(&Polygon::new(wedge, INK.filled()))
                            .map_err(&err)?;
                    }
                }
            }
        }
        if crowd {
            draw_curve(true)?;
        }

        // Scale bar, lower left inside the axes.
        let bar_m = nice_down(v.width() / 5.0);
        let bar_px = (bar_m * per_m).round() as i32;
        let pad = l.z(12.0) as i32;
        let (bx, by) = (px0 + pad, py1 - pad);
        let text_h = l.font(style::SMALL_PT) as i32;
        root.draw(&Rectangle::new(
            [
                (bx - l.z(6.0) as i32, by - text_h - l.z(16.0) as i32),
                (bx + bar_px + l.z(6.0) as i32, by + l.z(5.0) as i32),
            ],
            WHITE.mix(0.85).filled(),
        ))
        .map_err(&err)?;
        root.draw(&Rectangle::new(
            [(bx, by - l.z(4.0) as i32), (bx + bar_px, by)],
            INK.filled(),
        ))
        .map_err(&err)?;
        let small = (FONT_NAME, l.font(style::SMALL_PT)).into_font().color(&INK);
        root.draw(&Text::new(
            format!("{} m", fmt_num(bar_m)),
            (bx + bar_px / 2, by - l.z(8.0) as i32),
            small.pos(Pos::new(HPos::Center, VPos::Bottom)),
        ))
        .map_err(&err)?;
        root.draw(&Rectangle::new(
            [(px0, py0), (px1, py1)],
            INK.stroke_width(1),
        ))
        .map_err(&err)?;

        // Colour bar: f from `below` (bottom) to `above` (top), 0 in the middle on the curve;
        // each half is linear in f.
        let cx0 = px1 + l.z(14.0) as i32;
        let cw = l.z(16.0).round().max(4.0) as u32;
        let mut bar = vec![0u8; 3 * cw as usize * ph as usize];
        for j in 0..ph as usize {
            let u = 1.0 - 2.0 * (j as f64 + 0.5) / ph as f64;
            let f = if u < 0.0 {
                -u * bd.limit.below
            } else {
                u * bd.limit.above
            };
            let c = diverging(f, bd.limit);
            for i in 0..cw as usize {
                bar[3 * (j * cw as usize + i)..3 * (j * cw as usize + i) + 3].copy_from_slice(&c);
            }
        }
        let bar = BitMapElement::<_>::with_owned_buffer((cx0, py0), (cw, ph), bar)
            .ok_or_else(|| FigureError::Invalid("colour bar size".into()))?;
        root.draw(&bar).map_err(&err)?;
        let cx1 = cx0 + cw as i32;
        root.draw(&Rectangle::new(
            [(cx0, py0), (cx1, py1)],
            INK.stroke_width(1),
        ))
        .map_err(&err)?;
        for k in -2..=2 {
            let f = if k < 0 {
                -bd.limit.below * k as f64 / 2.0
            } else {
                bd.limit.above * k as f64 / 2.0
            };
            let y = py0 + ((1.0 - (k as f64 + 2.0) / 4.0) * ph as f64).round() as i32;
            root.draw(&PathElement::new(
                vec![(cx1, y), (cx1 + l.z(4.0) as i32, y)],
                INK.stroke_width(1),
            ))
            .map_err(&err)?;
            root.draw(&Text::new(
                fmt_num(f),
                (cx1 + l.z(7.0) as i32, y),
                tick.clone().pos(Pos::new(HPos::Left, VPos::Center)),
            ))
            .map_err(&err)?;
        }
        // The curve's level marked across the bar.
        let y0 = (py0 + py1) / 2;
        root.draw(&PathElement::new(
            vec![(cx0, y0), (cx1, y0)],
            INK.stroke_width(curve_w),
        ))
        .map_err(&err)?;
        root.draw(&Text::new(
            "f (0 on the curve)",
            (l.width as i32 - l.z(8.0) as i32, (py0 + py1) / 2),
            label
                .clone()
                .transform(FontTransform::Rotate90)
                .pos(Pos::new(HPos::Center, VPos::Top)),
        ))
        .map_err(&err)?;

        // Caption.
        let cap = (FONT_NAME, l.font(style::SMALL_PT + 1.0))
            .into_font()
            .color(&INK);
        let y = l.top + l.plot_h + l.xlab + l.z(4.0) as u32;
        for (k, line) in self.caption.iter().enumerate() {
            root.draw(&Text::new(
                line.clone(),
                (px0, (y + k as u32 * l.line_h) as i32),
                cap.clone().pos(Pos::new(HPos::Left, VPos::Top)),
            ))
            .map_err(&err)?;
        }
        let _ = (pw, ph);
        Ok(())
    }
}

/// A number with as few decimals as it needs (up to three).
fn fmt_num(v: f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.into() }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn b(min_x: f64, min_y: f64, max_x: f64, max_y: f64) -> Bounds {
        Bounds {
            min_x,
            min_y,
            max_x,
            max_y,
        }
    }

    #[test]
    fn a_swarm_frame_holds_every_point_and_stays_in_the_arena() {
        let arena = Bounds::square(50.0);
        let f = frame([[-2.0, -1.0], [3.0, 2.0]], arena, Framing::Swarm);
        assert!(f.min_x < -2.0 && f.max_x > 3.0 && f.min_y < -1.0 && f.max_y > 2.0);
        assert!(f.width() < 10.0);
        // A robot far out is clamped to the arena's edge.
        let f = frame([[0.0, 0.0], [500.0, 0.0]], arena, Framing::Swarm);
        assert!(f.max_x < 60.0);
        assert_eq!(frame([], arena, Framing::Swarm), arena);
        assert_eq!(frame([[0.0, 0.0]], arena, Framing::Arena), arena);
    }

    #[test]
    fn frames_are_widened_to_a_readable_aspect() {
        let f = frame([], b(0.0, 0.0, 10.0, 1.0), Framing::Arena);
        assert!((f.height() / f.width() - 0.6).abs() < 1e-12);
        assert!((f.width() - 10.0).abs() < 1e-12);
        let f = frame([], b(0.0, 0.0, 1.0, 10.0), Framing::Arena);
        assert!((f.height() / f.width() - 1.4).abs() < 1e-12);
    }

    #[test]
    fn numbers_lose_only_trailing_zeros() {
        assert_eq!(fmt_num(2.5), "2.5");
        assert_eq!(fmt_num(-0.0), "0");
        assert_eq!(fmt_num(10.0), "10");
        assert_eq!(fmt_num(0.125), "0.125");
    }
}
