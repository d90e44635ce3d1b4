//! PNG line plots: simulation against reference (the `sphfsi validate` figures), a sweep's
//! metrics, and `sphfsi plot`'s columns of a run. Drawn in memory with plotters' bitmap
//! backend and the embedded DejaVu Sans font (assets/fonts, free
//! licence), so no system font is needed.

use crate::error::RunError;
use plotters::backend::BGRXPixel;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

/// One curve.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Points `(x, y)`.
    pub points: Vec<(f64, f64)>,
    /// Drawn as markers (a reference table) rather than a line (the simulation).
    pub markers: bool,
}

/// A plot: title, axis labels and curves.
#[derive(Debug, Clone)]
pub struct Plot {
    /// File stem (`<stem>.png`).
    pub stem: String,
    /// Title.
    pub title: String,
    /// x-axis label.
    pub x_label: String,
    /// y-axis label.
    pub y_label: String,
    /// Curves.
    pub series: Vec<Series>,
}

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        let bytes: &'static [u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");
        // Registration only fails on a malformed font, which the embedded one is not.
        let _ = plotters::style::register_font("sans-serif", FontStyle::Normal, bytes);
    });
}

/// The validation and sweep figures' size (pixels).
pub const DEFAULT_SIZE: (u32, u32) = (900, 600);

/// An axis label with its units, "time (s)"; a quantity without units (a count, a ratio)
/// is its name alone.
pub fn axis_label(name: &str, units: &str) -> String {
    if units.is_empty() {
        name.to_string()
    } else {
        format!("{name} ({units})")
    }
}

/// Writes `plot` as a 900 × 600 PNG into `dir`.
pub fn write_png(dir: &Path, plot: &Plot) -> Result<(), RunError> {
    let path = dir.join(format!("{}.png", plot.stem));
    write_png_file(&path, plot, DEFAULT_SIZE)
}

/// Writes `plot` as a PNG of `size` pixels to `path`, whole or not at all (drawn in memory,
/// then written through a temporary file).
pub fn write_png_file(path: &Path, plot: &Plot, size: (u32, u32)) -> Result<(), RunError> {
    let png = png_bytes(plot, size).map_err(|e| RunError::output(path, e))?;
    super::write_atomic(path, &png)
}

/// `plot` drawn at `size` pixels and encoded as PNG.
pub fn png_bytes(plot: &Plot, size: (u32, u32)) -> Result<Vec<u8>, String> {
    let (w, h) = size;
    let mut pixels = vec![0u8; w as usize * h as usize * 4];
    draw(plot, size, &mut pixels).map_err(|e| e.to_string())?;
    // The backend wrote blue, green, red and left the fourth byte; tiny-skia takes
    // premultiplied RGBA, which for opaque pixels is plain RGBA.
    for px in pixels.chunks_exact_mut(4) {
        px.swap(0, 2);
        px[3] = 255;
    }
    let size = tiny_skia::IntSize::from_wh(w, h).ok_or("the picture has no pixels")?;
    tiny_skia::Pixmap::from_vec(pixels, size)
        .ok_or("the picture's buffer does not match its size")?
        .encode_png()
        .map_err(|e| e.to_string())
}

/// Tick labels for an axis spanning `lo..hi`: enough decimals for a tenth of the span
/// (trailing zeros dropped), and powers of ten when the values are below 1e-3 or from 1e5
/// up (a channel's velocities of 2e-5 m/s would otherwise all read 0.0).
fn tick_format(lo: f64, hi: f64) -> impl Fn(&f64) -> String {
    let big = lo.abs().max(hi.abs());
    let exponent = if big > 0.0 && !(1e-3..1e5).contains(&big) {
        big.log10().floor() as i32
    } else {
        0
    };
    let unit = 10f64.powi(exponent);
    // Ticks fall on multiples of 1, 2 or 5 times a power of ten, about ten per axis.
    let step = (hi - lo) / unit / 20.0;
    let decimals = if step > 0.0 && step.is_finite() {
        (-step.log10()).ceil().clamp(0.0, 12.0) as usize
    } else {
        3
    };
    move |v: &f64| {
        let m = v / unit;
        let text = format!("{m:.decimals$}");
        let text = if text.contains('.') {
            text.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            text
        };
        // A tick at zero may come out as -0 from rounding.
        let text = if text == "-0" { "0".to_string() } else { text };
        match (exponent, text.as_str()) {
            (0, _) | (_, "0") => text,
            (e, _) => format!("{text}e{e}"),
        }
    }
}

type DrawResult = Result<(), Box<dyn std::error::Error>>;

fn draw(plot: &Plot, (w, h): (u32, u32), pixels: &mut [u8]) -> DrawResult {
    register_font();
    let all = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p.0.is_finite() && p.1.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in all {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    // No finite point, or all at one x: a unit range around it.
    if x0.partial_cmp(&x1) != Some(std::cmp::Ordering::Less) {
        let c = if x0.is_finite() { x0 } else { 0.0 };
        (x0, x1) = (c - 1.0, c + 1.0);
    }
    if y0.partial_cmp(&y1) != Some(std::cmp::Ordering::Less) {
        let c = if y0.is_finite() { y0 } else { 0.0 };
        (y0, y1) = (c - 1.0, c + 1.0);
    }
    let pad = 0.05 * (y1 - y0);
    // Text and margins grow with the picture, from the 900 × 600 figure's sizes, and
    // shrink no further than stays readable.
    let scale = (w as f64 / 900.0).min(h as f64 / 600.0).max(0.75);
    let px = |n: f64| (n * scale).round() as u32;
    let root =
        BitMapBackend::<BGRXPixel>::with_buffer_and_format(pixels, (w, h))?.into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(&plot.title, ("sans-serif", px(22.0)))
        .margin(px(15.0))
        .x_label_area_size(px(45.0))
        .y_label_area_size(px(70.0))
        .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))?;
    let (x_tick, y_tick) = (tick_format(x0, x1), tick_format(y0 - pad, y1 + pad));
    chart
        .configure_mesh()
        .x_desc(&plot.x_label)
        .y_desc(&plot.y_label)
        .x_label_formatter(&x_tick)
        .y_label_formatter(&y_tick)
        .label_style(("sans-serif", px(15.0)))
        .draw()?;
    let colours = [BLUE, RED, GREEN, MAGENTA, CYAN, BLACK];
    let (stroke, radius) = (px(2.0), px(4.0) as i32);
    for (k, s) in plot.series.iter().enumerate() {
        let c = colours[k % colours.len()];
        let finite = |p: &&(f64, f64)| p.0.is_finite() && p.1.is_finite();
        if s.markers {
            chart
                .draw_series(
                    s.points
                        .iter()
                        .filter(finite)
                        .map(|&p| Circle::new(p, radius, c.stroke_width(stroke))),
                )?
                .label(&s.label)
                .legend(move |(x, y)| Circle::new((x + 10, y), radius, c.stroke_width(stroke)));
        } else {
            // A point without a value (a probe's point outside the water) breaks the line
            // rather than being bridged.
            let mut pieces = s
                .points
                .split(|p| !(p.0.is_finite() && p.1.is_finite()))
                .filter(|piece| !piece.is_empty());
            let first = pieces.next().unwrap_or_default();
            chart
                .draw_series(LineSeries::new(first.to_vec(), c.stroke_width(stroke)))?
                .label(&s.label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(stroke))
                });
            for piece in pieces {
                chart.draw_series(LineSeries::new(piece.to_vec(), c.stroke_width(stroke)))?;
            }
        }
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", px(15.0)))
        .draw()?;
    root.present()?;
    Ok(())
}
