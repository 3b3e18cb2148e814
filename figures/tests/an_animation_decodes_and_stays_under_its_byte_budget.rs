//! An animation of phase figures: the GIF decodes, has one frame per picture pushed, keeps
//! the first frame's size, and stays under a byte budget of 0.09 bytes per pixel per frame
//! (a third of a GIF that stores each frame whole).

use isoswarm_core::contour::{Bounds, ZeroContour};
use isoswarm_core::shapes::Shape;
use isoswarm_figures::{Framing, GifWriter, PhaseFigure, RobotGlyph};

#[test]
fn an_animation_decodes_and_stays_under_its_byte_budget() {
    let shape = Shape::builtin("G").unwrap();
    let arena = Bounds::square(12.0);
    let contour = ZeroContour::extract(&shape.function, arena, 0.05);
    let view = Bounds::square(6.0);
    let frames = 30;
    let mut out = Vec::new();
    let mut gif = GifWriter::new(&mut out, 10).unwrap();
    let mut backdrop = None;
    let mut size = (0, 0);
    for k in 0..frames {
        // 55 robots closing in on a circle, turning as they go.
        let r = 5.0 - 2.0 * k as f64 / frames as f64;
        let poses: Vec<[f64; 3]> = (0..55)
            .map(|i| {
                let a = i as f64 / 55.0 * std::f64::consts::TAU;
                [r * a.cos(), r * a.sin(), a + 0.1 * k as f64]
            })
            .collect();
        let f = PhaseFigure {
            function: &shape.function,
            contour: &contour,
            robots: &poses,
            glyph: RobotGlyph::Box(0.5, 0.4, -0.05),
            caption: vec![format!("G  ·  t = {:.1} s  ·  55 robots", k as f64 * 0.4)],
            arena,
            framing: Framing::Fixed(view),
        };
        let bd = backdrop.get_or_insert_with(|| f.backdrop(480).unwrap());
        let img = f.to_rgb_on(bd).unwrap();
        size = (img.width, img.height);
        gif.push(&img).unwrap();
    }
    gif.finish().unwrap();
    let mut d = gif::DecodeOptions::new()
        .read_info(&out[..])
        .expect("the GIF decodes");
    assert_eq!((d.width() as u32, d.height() as u32), size);
    let mut n = 0;
    while let Some(f) = d.read_next_frame().unwrap() {
        assert!(f.left as u32 + f.width as u32 <= size.0);
        assert_eq!(f.delay, 10);
        n += 1;
    }
    assert_eq!(n, frames);
    let budget = 0.09 * (size.0 * size.1) as f64 * frames as f64;
    assert!(
        (out.len() as f64) < budget,
        "{} bytes for a budget of {budget:.0}",
        out.len()
    );
}
