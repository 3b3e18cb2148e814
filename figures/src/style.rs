//! One style for every plot of the project: the Rust pictures here and the Python package's
//! matplotlib plots ([`matplotlib_rc`]), so they read as one product.
//!
//! Colours are the Okabe–Ito palette (distinguishable with every common colour-vision
//! deficiency); text is DejaVu Sans, which this crate embeds and matplotlib ships as its
//! default font.

use plotters::style::RGBColor;

/// The family name the embedded font is registered under.
pub const FONT_NAME: &str = "sans-serif";
/// The font's own name, as matplotlib knows it.
pub const FONT_FAMILY: &str = "DejaVu Sans";

/// The Okabe–Ito palette in matplotlib's cycle order (`C0`, `C1`, …).
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0x00, 0x72, 0xB2), // blue
    RGBColor(0xE6, 0x9F, 0x00), // orange
    RGBColor(0x00, 0x9E, 0x73), // bluish green
    RGBColor(0xD5, 0x5E, 0x00), // vermillion
    RGBColor(0xCC, 0x79, 0xA7), // reddish purple
    RGBColor(0x56, 0xB4, 0xE9), // sky blue
    RGBColor(0xF0, 0xE4, 0x42), // yellow
    RGBColor(0x00, 0x00, 0x00), // black
];

/// Text, axes and the zero contour.
pub const INK: RGBColor = RGBColor(0x22, 0x22, 0x22);
/// Grid lines.
pub const GRID: RGBColor = RGBColor(0xDD, 0xDD, 0xDD);
/// A median or main series.
pub const MAIN: RGBColor = PALETTE[0];
/// Thresholds (the 95% line).
pub const THRESHOLD: RGBColor = PALETTE[3];
/// Robot bodies.
pub const ROBOT: RGBColor = PALETTE[6];

/// Font sizes in points at [`DPI`]: titles, axis labels, tick labels, captions and legends.
pub const TITLE_PT: f64 = 11.0;
/// Axis labels (pt).
pub const LABEL_PT: f64 = 10.0;
/// Tick labels (pt).
pub const TICK_PT: f64 = 9.0;
/// Legends and captions (pt).
pub const SMALL_PT: f64 = 9.0;
/// Pixels per inch of the raster pictures (matplotlib's `savefig.dpi`).
pub const DPI: f64 = 110.0;
/// Opacity of spread bands (quartiles); the full range uses half of it.
pub const BAND_ALPHA: f64 = 0.25;

/// The plotters font size of text `pt` points tall at [`DPI`], times `zoom`: plotters sizes
/// fonts at 1.24 times their em, so a figure at `zoom` 1 sets text as matplotlib does at
/// the same DPI.
pub fn font_size(pt: f64, zoom: f64) -> f64 {
    pt * DPI / 72.0 * 1.24 * zoom
}

fn hex(c: RGBColor) -> String {
    format!("#{:02x}{:02x}{:02x}", c.0, c.1, c.2)
}

/// The style as matplotlib `rcParams` (JSON object text), for `matplotlib.rcParams.update`.
pub fn matplotlib_rc() -> String {
    let cycle: Vec<String> = PALETTE.iter().map(|&c| hex(c)).collect();
    serde_json::json!({
        "font.family": "sans-serif",
        "font.sans-serif": [FONT_FAMILY],
        "font.size": LABEL_PT,
        "axes.titlesize": TITLE_PT,
        "axes.labelsize": LABEL_PT,
        "xtick.labelsize": TICK_PT,
        "ytick.labelsize": TICK_PT,
        "legend.fontsize": SMALL_PT,
        "figure.titlesize": TITLE_PT,
        "axes.edgecolor": hex(INK),
        "axes.labelcolor": hex(INK),
        "text.color": hex(INK),
        "xtick.color": hex(INK),
        "ytick.color": hex(INK),
        "grid.color": hex(GRID),
        "grid.alpha": 1.0,
        "axes.grid": true,
        "axes.prop_cycle": format!("cycler('color', {cycle:?})"),
        "savefig.dpi": DPI,
        "figure.dpi": DPI,
        "lines.linewidth": 1.8,
    })
    .to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_matplotlib_style_names_the_font_and_the_palette() {
        let v: serde_json::Value = serde_json::from_str(&matplotlib_rc()).unwrap();
        assert_eq!(v["font.sans-serif"][0], FONT_FAMILY);
        let cycle = v["axes.prop_cycle"].as_str().unwrap();
        assert!(cycle.starts_with("cycler('color', [\"#0072b2\""), "{cycle}");
        assert_eq!(v["savefig.dpi"], DPI);
    }
}
