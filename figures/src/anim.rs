//! Animated GIFs that stay small: one palette for the whole animation, and each frame after
//! the first stores only the rectangle that changed, with unchanged pixels transparent.
//!
//! The palette holds the colours every figure is drawn with (the colour map of f, greys, the
//! robots' colour and its blends, the style's palette), so that a later phase's colours are
//! there even when the first frame lacks them, and the rest learnt from the first frame.

use std::collections::HashMap;
use std::io::Write;

use color_quant::NeuQuant;
use plotters::style::RGBColor;

use crate::style::{INK, PALETTE, ROBOT};
use crate::{ColourRange, FigureError, RgbImage, diverging};

/// The palette index that marks a pixel unchanged since the previous frame.
const CLEAR: u8 = 255;

/// Writes frames of one size into an animated GIF.
pub struct GifWriter<W: Write> {
    encoder: Option<gif::Encoder<W>>,
    out: Option<W>,
    width: u16,
    height: u16,
    delay: u16,
    palette: Vec<[u8; 3]>,
    cache: HashMap<[u8; 3], u8>,
    previous: Vec<u8>,
    frames: usize,
}

impl<W: Write> GifWriter<W> {
    /// An animation playing `fps` frames a second, looping.
    pub fn new(out: W, fps: u16) -> Result<Self, FigureError> {
        if fps == 0 || fps > 100 {
            return Err(FigureError::Invalid(format!(
                "frames per second must be between 1 and 100, got {fps}"
            )));
        }
        Ok(Self {
            encoder: None,
            out: Some(out),
            width: 0,
            height: 0,
            delay: (100 / fps).max(1),
            palette: Vec::new(),
            cache: HashMap::new(),
            previous: Vec::new(),
            frames: 0,
        })
    }

    /// Frames written so far.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// Appends a frame. The first frame sets the size and the palette (255 colours learnt
    /// from it); later frames must have the same size.
    pub fn push(&mut self, img: &RgbImage) -> Result<(), FigureError> {
        let (w, h) = (img.width, img.height);
        let (Ok(w16), Ok(h16)) = (u16::try_from(w), u16::try_from(h)) else {
            return Err(FigureError::Invalid(format!(
                "an animation frame is at most 65535 pixels a side, got {w}×{h}"
            )));
        };
        if self.encoder.is_none() {
            let mut rgba = Vec::with_capacity(4 * img.data.len() / 3);
            for p in img.data.chunks_exact(3) {
                rgba.extend_from_slice(&[p[0], p[1], p[2], 255]);
            }
            let mut colours = figure_colours();
            let learnt = NeuQuant::new(10, CLEAR as usize - colours.len(), &rgba);
            colours.extend(
                learnt
                    .color_map_rgb()
                    .chunks_exact(3)
                    .map(|c| [c[0], c[1], c[2]]),
            );
            let mut palette: Vec<u8> = colours.iter().flatten().copied().collect();
            palette.resize(3 * 256, 0);
            let out = self
                .out
                .take()
                .ok_or_else(|| FigureError::Invalid("the animation's writer is gone".into()))?;
            let mut enc = gif::Encoder::new(out, w16, h16, &palette)?;
            enc.set_repeat(gif::Repeat::Infinite)?;
            self.encoder = Some(enc);
            self.palette = colours;
            self.width = w16;
            self.height = h16;
        } else if (w16, h16) != (self.width, self.height) {
            return Err(FigureError::Invalid(format!(
                "animation frames must keep one size: {}×{} then {w}×{h}",
                self.width, self.height
            )));
        }
        let (palette, cache) = (&self.palette, &mut self.cache);
        let index: Vec<u8> = img
            .data
            .chunks_exact(3)
            .map(|p| {
                let c = [p[0], p[1], p[2]];
                *cache.entry(c).or_insert_with(|| nearest(palette, c))
            })
            .collect();
        let (w, h) = (w as usize, h as usize);
        let mut frame = if self.previous.is_empty() {
            gif::Frame {
                width: self.width,
                height: self.height,
                buffer: std::borrow::Cow::Borrowed(&index[..]),
                ..gif::Frame::default()
            }
        } else {
            // The rectangle of changed pixels; inside it, unchanged pixels are transparent.
            let (mut x0, mut y0, mut x1, mut y1) = (w, h, 0, 0);
            for y in 0..h {
                for x in 0..w {
                    if index[y * w + x] != self.previous[y * w + x] {
                        x0 = x0.min(x);
                        x1 = x1.max(x + 1);
                        y0 = y0.min(y);
                        y1 = y1.max(y + 1);
                    }
                }
            }
            if x1 == 0 {
                (x0, y0, x1, y1) = (0, 0, 1, 1);
            }
            let mut buf = Vec::with_capacity((x1 - x0) * (y1 - y0));
            for y in y0..y1 {
                for x in x0..x1 {
                    let k = y * w + x;
                    buf.push(if index[k] == self.previous[k] {
                        CLEAR
                    } else {
                        index[k]
                    });
                }
            }
            gif::Frame {
                left: x0 as u16,
                top: y0 as u16,
                width: (x1 - x0) as u16,
                height: (y1 - y0) as u16,
                transparent: Some(CLEAR),
                buffer: std::borrow::Cow::Owned(buf),
                ..gif::Frame::default()
            }
        };
        frame.delay = self.delay;
        frame.dispose = gif::DisposalMethod::Keep;
        self.encoder
            .as_mut()
            .expect("created above")
            .write_frame(&frame)?;
        self.previous = index;
        self.frames += 1;
        Ok(())
    }

    /// Finishes the file and returns the writer (`None` when no frame was written).
    pub fn finish(self) -> Result<Option<W>, FigureError> {
        match self.encoder {
            Some(e) => Ok(Some(e.into_inner()?)),
            None => Ok(None),
        }
    }
}

/// The colours figures are drawn with: 128 palette entries.
fn figure_colours() -> Vec<[u8; 3]> {
    let rgb = |c: RGBColor| [c.0, c.1, c.2];
    let mix = |a: [u8; 3], b: [u8; 3], t: f64| {
        [0, 1, 2].map(|k| (a[k] as f64 + (b[k] as f64 - a[k] as f64) * t).round() as u8)
    };
    let mut v: Vec<[u8; 3]> = (0..64)
        .map(|i| {
            diverging(
                -1.0 + 2.0 * i as f64 / 63.0,
                ColourRange {
                    below: -1.0,
                    above: 1.0,
                },
            )
        })
        .collect();
    v.extend((0..32).map(|i| {
        let g = (i as f64 * 255.0 / 31.0).round() as u8;
        [g, g, g]
    }));
    v.extend((0..16).map(|i| mix(rgb(ROBOT), rgb(INK), i as f64 / 16.0)));
    v.extend((1..9).map(|i| mix(rgb(ROBOT), [255, 255, 255], i as f64 / 9.0)));
    v.extend(PALETTE.iter().map(|&c| rgb(c)));
    v
}

/// The index of the palette colour nearest `c` (squared RGB distance).
fn nearest(palette: &[[u8; 3]], c: [u8; 3]) -> u8 {
    let d = |p: &[u8; 3]| {
        (0..3)
            .map(|k| (p[k] as i32 - c[k] as i32).pow(2))
            .sum::<i32>()
    };
    palette
        .iter()
        .enumerate()
        .min_by_key(|(_, p)| d(p))
        .map_or(0, |(i, _)| i as u8)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn img(w: u32, h: u32, dot: Option<(u32, u32)>) -> RgbImage {
        let mut data = Vec::new();
        for y in 0..h {
            for x in 0..w {
                let c = if dot == Some((x, y)) {
                    [ROBOT.0, ROBOT.1, ROBOT.2]
                } else {
                    [(x * 4) as u8, (y * 4) as u8, 128]
                };
                data.extend_from_slice(&c);
            }
        }
        RgbImage {
            width: w,
            height: h,
            data,
        }
    }

    #[test]
    fn frames_decode_to_what_was_drawn() {
        let mut out = Vec::new();
        let mut g = GifWriter::new(&mut out, 10).unwrap();
        let frames = [
            img(40, 30, None),
            img(40, 30, Some((5, 7))),
            img(40, 30, Some((30, 20))),
        ];
        for f in &frames {
            g.push(f).unwrap();
        }
        assert_eq!(g.frames(), 3);
        g.finish().unwrap();
        let mut opts = gif::DecodeOptions::new();
        opts.set_color_output(gif::ColorOutput::RGBA);
        let mut d = opts.read_info(&out[..]).unwrap();
        let mut canvas = vec![0u8; 40 * 30 * 4];
        let mut n = 0;
        while let Some(f) = d.read_next_frame().unwrap() {
            // Compose as a viewer does: the frame's opaque pixels over the canvas.
            for y in 0..f.height as usize {
                for x in 0..f.width as usize {
                    let s = 4 * (y * f.width as usize + x);
                    if f.buffer[s + 3] == 0 {
                        continue;
                    }
                    let t = 4 * ((y + f.top as usize) * 40 + x + f.left as usize);
                    canvas[t..t + 4].copy_from_slice(&f.buffer[s..s + 4]);
                }
            }
            if n > 0 {
                // Only the changed rectangle is stored.
                assert!(f.width < 40);
            }
            // The dot of this frame is there, within the palette's error.
            if let Some((x, y)) = [None, Some((5, 7)), Some((30, 20))][n] {
                let t = 4 * (y as usize * 40 + x as usize);
                let want = [ROBOT.0, ROBOT.1, ROBOT.2];
                assert!(
                    (0..3).all(|k| (canvas[t + k] as i32 - want[k] as i32).abs() < 8),
                    "{:?}",
                    &canvas[t..t + 3]
                );
            }
            n += 1;
        }
        assert_eq!(n, 3);
    }

    #[test]
    fn frames_keep_one_size() {
        let mut g = GifWriter::new(Vec::new(), 10).unwrap();
        g.push(&img(20, 20, None)).unwrap();
        assert!(g.push(&img(21, 20, None)).is_err());
        assert!(GifWriter::new(Vec::new(), 0).is_err());
    }
}
