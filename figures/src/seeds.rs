//! The seed plot: the fraction of robots within δ against time since each switch, one panel
//! per phase, over many seeds.

use std::path::Path;

use plotters::element::DashedPathElement;
use plotters::prelude::*;

use crate::style::{self, FONT_NAME, INK, MAIN, THRESHOLD};
use crate::{FigureError, RgbImage, draw_err, register_font, write_file};

/// Up to this many seeds, each seed's line is drawn; above it, only the spread bands.
pub const MAX_SEED_LINES: usize = 12;

/// One phase's panel.
#[derive(Debug, Clone)]
pub struct SeedPanel {
    /// Title (the shape and its figures).
    pub title: String,
    /// The phase's length (s).
    pub length_s: f64,
    /// Per seed: (s since the switch, fraction within δ) after each controller step.
    pub series: Vec<Vec<(f64, f64)>>,
}

/// Quantile `q` of sorted `v` (linear interpolation).
fn quantile(v: &[f64], q: f64) -> f64 {
    let x = q * (v.len() - 1) as f64;
    let (i, t) = (x.floor() as usize, x - x.floor());
    if i + 1 < v.len() {
        v[i] + t * (v[i + 1] - v[i])
    } else {
        v[i]
    }
}

/// Draws the panels (those with at least two samples; no empty panel) into `png` and its SVG
/// twin: the median over the seeds, the quartiles and the full range as bands, each seed's
/// line when there are at most [`MAX_SEED_LINES`](crate::MAX_SEED_LINES), the convergence `threshold` dashed and in
/// the legend, time ticks every 10 s.
pub fn fraction_within_plot(
    panels: &[SeedPanel],
    threshold: f64,
    png: &Path,
) -> Result<(), FigureError> {
    let img = render(panels, threshold, Target::Bitmap)?.0;
    write_file(png, &img.to_png()?)?;
    let svg = render(panels, threshold, Target::Svg)?.1;
    write_file(&png.with_extension("svg"), svg.as_bytes())
}

enum Target {
    Bitmap,
    Svg,
}

fn render(
    panels: &[SeedPanel],
    threshold: f64,
    target: Target,
) -> Result<(RgbImage, String), FigureError> {
    register_font()?;
    let shown: Vec<&SeedPanel> = panels
        .iter()
        .filter(|p| p.length_s > 0.0 && p.series.iter().any(|s| s.len() >= 2))
        .collect();
    if shown.is_empty() {
        return Err(FigureError::Invalid(
            "no phase has two samples to plot".into(),
        ));
    }
    let cols = shown.len().min(3);
    let rows = shown.len().div_ceil(cols);
    let (pw, ph) = (460u32, 330u32);
    let (w, h) = (pw * cols as u32, ph * rows as u32);
    let mut svg = String::new();
    let mut data = vec![255u8; 3 * (w * h) as usize];
    match target {
        Target::Bitmap => {
            let root = BitMapBackend::with_buffer(&mut data, (w, h)).into_drawing_area();
            draw(&root, &shown, threshold, cols, (pw, ph))?;
            root.present().map_err(draw_err("the seed plot"))?;
        }
        Target::Svg => {
            let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
            draw(&root, &shown, threshold, cols, (pw, ph))?;
            root.present().map_err(draw_err("the seed plot"))?;
        }
    }
    Ok((
        RgbImage {
            width: w,
            height: h,
            data,
        },
        svg,
    ))
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, plotters::coord::Shift>,
    panels: &[&SeedPanel],
    threshold: f64,
    cols: usize,
    (pw, ph): (u32, u32),
) -> Result<(), FigureError> {
    let err = draw_err("the seed plot");
    root.fill(&WHITE).map_err(&err)?;
    let font = |pt: f64| {
        (FONT_NAME, style::font_size(pt, 1.0))
            .into_font()
            .color(&INK)
    };
    let n = panels.len();
    for (k, p) in panels.iter().enumerate() {
        let (row, col) = (k / cols, k % cols);
        // The last row's panels are centred: no empty panel.
        let in_row = if row == (n - 1) / cols {
            n - row * cols
        } else {
            cols
        };
        let x0 = col as i32 * pw as i32 + ((cols - in_row) as i32 * pw as i32) / 2;
        let y0 = row as i32 * ph as i32;
        let area = root.clone().shrink((x0, y0), (pw, ph));
        let len = p.length_s;
        let mut chart = ChartBuilder::on(&area)
            .caption(&p.title, font(style::TITLE_PT))
            .margin(10)
            .margin_right(16)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .build_cartesian_2d(0.0..len, 0.0..1.0)
            .map_err(&err)?;
        chart
            .configure_mesh()
            .light_line_style(TRANSPARENT)
            .bold_line_style(style::GRID.stroke_width(1))
            // One tick every 10 s: plotters picks the step of 1, 2 or 5 × 10ⁿ that gives at
            // most this many ticks, which is 10 s for any length over 10 s.
            .x_labels(((len / 10.0).floor() as usize + 1).max(2))
            .y_labels(6)
            .y_label_formatter(&|v| format!("{:.0}%", 100.0 * v))
            .x_label_formatter(&|v| format!("{v:.0}"))
            .label_style(font(style::TICK_PT))
            .axis_desc_style(font(style::LABEL_PT))
            .axis_style(INK.stroke_width(1))
            .x_desc("s since the switch")
            .y_desc("robots within δ")
            .draw()
            .map_err(&err)?;

        // Per step k, the seeds' fractions, sorted (all seeds share the controller period).
        let seeds: Vec<&Vec<(f64, f64)>> = p.series.iter().filter(|s| !s.is_empty()).collect();
        let steps = seeds.iter().map(|s| s.len()).min().unwrap_or(0);
        let mut qs: Vec<(f64, [f64; 5])> = Vec::with_capacity(steps);
        let mut column = Vec::with_capacity(seeds.len());
        for i in 0..steps {
            column.clear();
            column.extend(seeds.iter().map(|s| s[i].1));
            column.sort_by(f64::total_cmp);
            qs.push((
                seeds[0][i].0,
                [0.0, 0.25, 0.5, 0.75, 1.0].map(|q| quantile(&column, q)),
            ));
        }
        let band = |lo: usize, hi: usize| -> Vec<(f64, f64)> {
            qs.iter()
                .map(|(t, q)| (*t, q[hi]))
                .chain(qs.iter().rev().map(|(t, q)| (*t, q[lo])))
                .collect()
        };
        let few = seeds.len() <= MAX_SEED_LINES;
        if seeds.len() > 1 {
            chart
                .draw_series(std::iter::once(Polygon::new(
                    band(0, 4),
                    MAIN.mix(0.5 * style::BAND_ALPHA).filled(),
                )))
                .map_err(&err)?
                .label("range")
                .legend(|(x, y)| {
                    Rectangle::new(
                        [(x, y - 5), (x + 18, y + 5)],
                        MAIN.mix(0.5 * style::BAND_ALPHA).filled(),
                    )
                });
            chart
                .draw_series(std::iter::once(Polygon::new(
                    band(1, 3),
                    MAIN.mix(style::BAND_ALPHA).filled(),
                )))
                .map_err(&err)?
                .label("25–75%")
                .legend(|(x, y)| {
                    Rectangle::new(
                        [(x, y - 5), (x + 18, y + 5)],
                        MAIN.mix(style::BAND_ALPHA).filled(),
                    )
                });
        }
        if few {
            for (i, s) in seeds.iter().enumerate() {
                let drawn = chart
                    .draw_series(LineSeries::new(
                        s.iter().copied(),
                        MAIN.mix(0.45).stroke_width(1),
                    ))
                    .map_err(&err)?;
                if i == 0 {
                    drawn
                        .label(if seeds.len() == 1 {
                            "the seed"
                        } else {
                            "each seed"
                        })
                        .legend(|(x, y)| {
                            PathElement::new(
                                vec![(x, y), (x + 18, y)],
                                MAIN.mix(0.45).stroke_width(1),
                            )
                        });
                }
            }
        }
        if seeds.len() > 1 {
            chart
                .draw_series(LineSeries::new(
                    qs.iter().map(|(t, q)| (*t, q[2])),
                    MAIN.stroke_width(2),
                ))
                .map_err(&err)?
                .label("median")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], MAIN.stroke_width(2)));
        }
        chart
            .draw_series(DashedLineSeries::new(
                [(0.0, threshold), (len, threshold)],
                6,
                4,
                THRESHOLD.stroke_width(2),
            ))
            .map_err(&err)?
            .label(format!("{:.0}%: converged", 100.0 * threshold))
            .legend(|(x, y)| {
                DashedPathElement::new(vec![(x, y), (x + 18, y)], 5, 3, THRESHOLD.stroke_width(2))
            });
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.85))
            .border_style(style::GRID)
            .label_font(font(style::SMALL_PT))
            .draw()
            .map_err(&err)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn panel(seeds: usize, len: f64) -> SeedPanel {
        SeedPanel {
            title: "G".into(),
            length_s: len,
            series: (0..seeds)
                .map(|s| {
                    (0..(len * 10.0) as usize)
                        .map(|k| (k as f64 * 0.1, (k as f64 * 0.01 + s as f64 * 0.02).min(1.0)))
                        .collect()
                })
                .collect(),
        }
    }

    #[test]
    fn panels_without_samples_are_left_out() {
        let (img, _) = render(&[panel(3, 30.0), panel(3, 0.0)], 0.95, Target::Bitmap).unwrap();
        assert_eq!((img.width, img.height), (460, 330));
        let (img, svg) = render(&vec![panel(3, 30.0); 4], 0.95, Target::Svg).unwrap();
        assert!(img.data.iter().all(|&b| b == 255));
        assert!(svg.contains("95%: converged"), "the threshold has a legend");
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let texts: Vec<&str> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text().map(str::trim))
            .collect();
        // Time ticks every 10 s, to the phase's end; fractions every 20%.
        for want in ["0", "10", "20", "30", "20%", "80%", "s since the switch"] {
            assert!(texts.contains(&want), "no {want:?} in {texts:?}");
        }
        assert!(render(&[panel(3, 0.0)], 0.95, Target::Bitmap).is_err());
    }
}
