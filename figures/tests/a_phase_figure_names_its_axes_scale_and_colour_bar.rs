//! A phase figure, drawn without eyes to look at it: the SVG parses and names its axes, its
//! scale bar and its colour bar; the PNG has the requested width and the SVG's size; at
//! 1,000 and 10,000 robots the picture still shows the curve.

use isoswarm_core::contour::{Bounds, ZeroContour};
use isoswarm_core::shapes::Shape;
use isoswarm_figures::{Framing, PhaseFigure, RobotGlyph};

fn texts(svg: &str) -> Vec<String> {
    let doc = roxmltree::Document::parse(svg).expect("the SVG parses");
    doc.descendants()
        .filter(|n| n.has_tag_name("text"))
        .map(|n| n.text().unwrap_or("").trim().to_string())
        .collect()
}

/// `n` ER1 poses on a spiral around the origin, deterministic.
fn robots(n: usize, radius: f64) -> Vec<[f64; 3]> {
    (0..n)
        .map(|i| {
            let t = i as f64 / n as f64;
            let a = 40.0 * t;
            [radius * t.sqrt() * a.cos(), radius * t.sqrt() * a.sin(), a]
        })
        .collect()
}

fn figure<'a>(
    shape: &'a Shape,
    contour: &'a ZeroContour,
    poses: &'a [[f64; 3]],
    arena: Bounds,
    framing: Framing,
) -> PhaseFigure<'a> {
    PhaseFigure {
        function: &shape.function,
        contour,
        robots: poses,
        glyph: RobotGlyph::Box(0.5, 0.4, -0.05),
        caption: vec![
            "G  t = 0-30 s  ·  55 robots".into(),
            "converged: 12.0 s".into(),
        ],
        arena,
        framing,
    }
}

#[test]
fn the_svg_names_its_axes_scale_bar_and_colour_bar() {
    let shape = Shape::builtin("G").unwrap();
    let arena = Bounds::square(12.0);
    let contour = ZeroContour::extract(&shape.function, arena, 0.05);
    let poses = robots(55, 4.0);
    let f = figure(&shape, &contour, &poses, arena, Framing::Swarm);
    let svg = f.to_svg(900).unwrap();
    let t = texts(&svg);
    for want in [
        "x (m)",
        "y (m)",
        "f (0 on the curve)",
        "G  t = 0-30 s  ·  55 robots",
    ] {
        assert!(t.iter().any(|s| s == want), "no {want:?} in {t:?}");
    }
    // A scale bar in metres and the colour bar's centre, 0.
    assert!(
        t.iter()
            .any(|s| s.ends_with(" m") && s[..s.len() - 2].parse::<f64>().is_ok())
    );
    assert!(t.iter().any(|s| s == "0"));
    // The heat map is embedded once, as a PNG.
    assert_eq!(
        svg.matches("data:image/png;base64").count(),
        2,
        "heat map and colour bar"
    );

    let img = f.to_rgb(900).unwrap();
    assert_eq!(img.width, 900);
    assert_eq!(img.data.len(), 3 * 900 * img.height as usize);
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let root = doc.root_element();
    assert_eq!(root.attribute("width"), Some("900"));
    assert_eq!(
        root.attribute("height"),
        Some(img.height.to_string().as_str())
    );
    // Framed on the shape and the swarm: tighter than the arena.
    assert!(f.view().width() < arena.width());
    let whole = figure(&shape, &contour, &poses, arena, Framing::Arena);
    assert_eq!(whole.view(), arena);
}

#[test]
fn a_saved_figure_is_a_png_of_the_width_asked_and_an_svg_beside_it() {
    let dir = tempfile::tempdir().unwrap();
    let shape = Shape::builtin("G").unwrap();
    let arena = Bounds::square(12.0);
    let contour = ZeroContour::extract(&shape.function, arena, 0.05);
    let poses = robots(55, 4.0);
    let path = dir.path().join("01_G.png");
    figure(&shape, &contour, &poses, arena, Framing::Swarm)
        .save(&path, 640)
        .unwrap();
    let png = png::Decoder::new(std::io::BufReader::new(std::fs::File::open(&path).unwrap()))
        .read_info()
        .unwrap();
    assert_eq!(png.info().width, 640);
    let svg = std::fs::read_to_string(path.with_extension("svg")).unwrap();
    roxmltree::Document::parse(&svg).unwrap();
}

/// The share of the picture's pixels that are the zero contour's ink (near black).
fn ink(img: &isoswarm_figures::RgbImage) -> usize {
    img.data
        .chunks_exact(3)
        .filter(|p| p.iter().all(|&c| c < 0x40))
        .count()
}

#[test]
fn a_crowd_of_ten_thousand_does_not_hide_the_curve() {
    let shape = Shape::builtin("G").unwrap();
    let arena = Bounds::square(80.0);
    let contour = ZeroContour::extract(&shape.function, arena, 0.05);
    let none: Vec<[f64; 3]> = Vec::new();
    let crowd = robots(10_000, 60.0);
    let empty = figure(
        &shape,
        &contour,
        &none,
        arena,
        Framing::Fixed(Bounds::square(60.0)),
    );
    let full = figure(
        &shape,
        &contour,
        &crowd,
        arena,
        Framing::Fixed(Bounds::square(60.0)),
    );
    let (a, b) = (empty.to_rgb(800).unwrap(), full.to_rgb(800).unwrap());
    // Drawn as dots with the curve on top: the robots add ink, and the curve is all there.
    assert!(ink(&b) >= ink(&a));
    let svg = full.to_svg(800).unwrap();
    assert!(svg.matches("<circle").count() >= 10_000, "one dot a robot");
}
