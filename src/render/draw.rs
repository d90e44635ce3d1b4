//! The picture of one frame: particles as anti-aliased discs splatted straight into the
//! pixel buffer (a disc of a few pixels costs a path, its transform and a rasteriser set-up
//! through tiny-skia, about a hundred times the splat), walls as grey dots, bodies as
//! tiny-skia paths, the colour bar and the time as text.

use super::colormap::{Scale, blend};
use super::run_files::Pose;
use super::text;
use crate::case::BodyShape;
use serde::Serialize;
use tiny_skia::{Paint, PathBuilder, Pixmap, Stroke, Transform};

/// A disc of radius `r` pixels centred at (`cx`, `cy`), its edge anti-aliased over one
/// pixel; a disc smaller than a pixel is drawn faded by its size.
pub fn disc(pix: &mut Pixmap, cx: f32, cy: f32, r: f32, colour: [u8; 3]) {
    let (w, h) = (pix.width() as i32, pix.height() as i32);
    let reach = r + 0.5;
    let (x0, x1) = ((cx - reach).floor() as i32, (cx + reach).ceil() as i32);
    let (y0, y1) = ((cy - reach).floor() as i32, (cy + reach).ceil() as i32);
    if x1 < 0 || y1 < 0 || x0 >= w || y0 >= h {
        return;
    }
    let fade = (2.0 * r).min(1.0);
    let data = pix.data_mut();
    for j in y0.max(0)..y1.min(h) {
        let dy = j as f32 + 0.5 - cy;
        for i in x0.max(0)..x1.min(w) {
            let dx = i as f32 + 0.5 - cx;
            let a = (reach - (dx * dx + dy * dy).sqrt()).clamp(0.0, 1.0) * fade;
            if a > 0.0 {
                blend(data, (j * w + i) as usize, colour, a);
            }
        }
    }
}

/// World (m) to pixels: `px = a + s x`, `py = b - s y` (y up in the world, down in the
/// picture).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct View {
    /// Pixel x of world x = 0.
    pub a: f64,
    /// Pixel y of world y = 0.
    pub b: f64,
    /// Pixels per metre.
    pub s: f64,
}

impl View {
    /// The view of `points` (their bounding box with a margin of 3 % and one spacing),
    /// aspect kept, centred in a `w` × `h` area.
    pub fn fit(points: impl Iterator<Item = [f32; 2]>, dx: f64, w: f64, h: f64) -> Self {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for p in points {
            for k in 0..2 {
                if p[k].is_finite() {
                    lo[k] = lo[k].min(p[k] as f64);
                    hi[k] = hi[k].max(p[k] as f64);
                }
            }
        }
        if !(lo[0] <= hi[0] && lo[1] <= hi[1]) {
            (lo, hi) = ([0.0; 2], [1.0; 2]);
        }
        let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(10.0 * dx);
        let m = 0.03 * extent + dx;
        let (bw, bh) = (hi[0] - lo[0] + 2.0 * m, hi[1] - lo[1] + 2.0 * m);
        let s = (w / bw).min(h / bh);
        let a = 0.5 * (w - bw * s) - (lo[0] - m) * s;
        let b = h - 0.5 * (h - bh * s) + (lo[1] - m) * s;
        Self { a, b, s }
    }

    /// The pixel of world point `p`.
    #[inline]
    pub fn px(&self, p: [f32; 2]) -> (f32, f32) {
        (
            (self.a + self.s * p[0] as f64) as f32,
            (self.b - self.s * p[1] as f64) as f32,
        )
    }
}

/// Sizes of the picture's parts, from its height.
#[derive(Debug, Clone, Copy)]
pub struct Layout {
    /// Text size (px).
    pub font: f32,
    /// Width of the colour bar's strip on the right (px).
    pub strip: f32,
}

const INK: [u8; 3] = [0, 0, 0];
/// The walls' dots.
pub const WALL: [u8; 3] = [150, 150, 150];
/// The bodies' outlines: black, which neither colour map reaches.
pub const OUTLINE: [u8; 3] = INK;

/// The colour bar's tick labels: five values, with as many decimals as their spacing
/// needs.
pub fn tick_labels(lo: f64, hi: f64) -> Vec<String> {
    let step = (hi - lo) / 4.0;
    (0..5)
        .map(|k| {
            let v = lo + step * k as f64;
            let v = if v.abs() < 1e-9 * step.abs() { 0.0 } else { v };
            let big = v.abs().max(lo.abs()).max(hi.abs());
            if big >= 1e6 || (step.abs() < 1e-3 && big < 1e-2) {
                format!("{v:.2e}")
            } else {
                let d = (1.0 - step.abs().log10().floor()).clamp(0.0, 6.0) as usize;
                format!("{v:.d$}")
            }
        })
        .collect()
}

impl Layout {
    /// The layout of a `w` × `h` picture whose colour bar is captioned `title` with tick
    /// labels `ticks`.
    pub fn new(h: u32, title: &str, ticks: &[String]) -> Self {
        let font = (h as f32 / 40.0).clamp(9.0, 28.0);
        let labels = ticks
            .iter()
            .map(|t| text::width(t, font))
            .fold(0.0, f32::max);
        let bar = 1.2 * font + 0.4 * font + labels;
        let strip = bar.max(text::width(title, font)) + 1.6 * font;
        Self { font, strip }
    }
}

/// Points drawn as dots of one radius (px).
#[derive(Debug, Clone, Copy)]
pub struct Dots<'a> {
    /// The points (m).
    pub points: &'a [[f32; 2]],
    /// The dots' radius (px).
    pub radius: f32,
}

/// Draws wall particles at `points` in the walls' grey.
pub fn dots(pix: &mut Pixmap, view: &View, points: &[[f32; 2]], radius: f32) {
    for &p in points {
        let (x, y) = view.px(p);
        disc(pix, x, y, radius, WALL);
    }
}

/// What stays the same in every frame: the background with the walls and the colour bar.
pub fn background(
    w: u32,
    h: u32,
    layout: Layout,
    view: &View,
    walls: Dots<'_>,
    scale: &Scale,
    title: &str,
) -> Option<Pixmap> {
    let mut pix = Pixmap::new(w, h)?;
    pix.fill(tiny_skia::Color::WHITE);
    for &p in walls.points {
        let (x, y) = view.px(p);
        disc(&mut pix, x, y, walls.radius, WALL);
    }
    colour_bar(&mut pix, layout, scale, title);
    Some(pix)
}

fn colour_bar(pix: &mut Pixmap, l: Layout, scale: &Scale, title: &str) {
    let (w, h) = (pix.width() as f32, pix.height() as f32);
    let f = l.font;
    let x0 = w - l.strip + 0.8 * f;
    let bar_w = 1.2 * f;
    let (top, bottom) = (2.6 * f, h - 1.4 * f);
    text::draw(
        pix,
        title,
        w - 0.8 * f - text::width(title, f),
        1.5 * f,
        f,
        INK,
    );
    let data_w = pix.width() as usize;
    let (xa, xb) = (x0.round() as usize, (x0 + bar_w).round() as usize);
    let data = pix.data_mut();
    for row in top.round() as usize..bottom.round() as usize {
        let t = 1.0 - (row as f32 + 0.5 - top) / (bottom - top);
        let c = scale.map.at(t);
        for col in xa..xb.min(data_w) {
            blend(data, row * data_w + col, c, 1.0);
        }
    }
    let ticks = tick_labels(scale.lo, scale.hi);
    let mut pb = PathBuilder::new();
    pb.push_rect(tiny_skia::Rect::from_xywh(x0, top, bar_w, bottom - top).unwrap());
    for (k, label) in ticks.iter().enumerate() {
        let y = bottom - (bottom - top) * k as f32 / 4.0;
        pb.move_to(x0 + bar_w, y);
        pb.line_to(x0 + bar_w + 0.3 * f, y);
        text::draw(pix, label, x0 + bar_w + 0.4 * f, y + 0.35 * f, f, INK);
    }
    if let Some(path) = pb.finish() {
        let mut paint = Paint::default();
        paint.set_color_rgba8(INK[0], INK[1], INK[2], 255);
        let stroke = Stroke {
            width: 1.0,
            ..Stroke::default()
        };
        pix.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
    }
}

/// Draws a body's outline (`shape` at `pose`) with a stroke `width` pixels wide.
pub fn body(pix: &mut Pixmap, view: &View, shape: &BodyShape, pose: Pose, dx: f64, width: f32) {
    let (s, c) = pose.angle.sin_cos();
    let mut pb = PathBuilder::new();
    for (k, q) in shape.outline(dx).iter().enumerate() {
        let p = [
            (pose.x + c * q.x - s * q.y) as f32,
            (pose.y + s * q.x + c * q.y) as f32,
        ];
        let (x, y) = view.px(p);
        if k == 0 {
            pb.move_to(x, y);
        } else {
            pb.line_to(x, y);
        }
    }
    pb.close();
    let Some(path) = pb.finish() else {
        return;
    };
    let mut paint = Paint::default();
    paint.set_color_rgba8(OUTLINE[0], OUTLINE[1], OUTLINE[2], 255);
    paint.anti_alias = true;
    let stroke = Stroke {
        width,
        ..Stroke::default()
    };
    pix.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
}

/// The colour of arrows and streamlines: a dark grey, not the bodies' black, so that an
/// outline stays apart from the flow drawn over it.
const FLOW: [u8; 3] = [30, 30, 30];

/// Strokes the world polylines `lines` in the flow's colour, `width` pixels wide, over a
/// white halo that keeps them visible on the colour maps' dark ends.
pub fn polylines<'a>(
    pix: &mut Pixmap,
    view: &View,
    lines: impl IntoIterator<Item = &'a [crate::math::Vec2]>,
    width: f32,
) {
    let mut pb = PathBuilder::new();
    for line in lines {
        for (k, q) in line.iter().enumerate() {
            let (x, y) = view.px([q.x as f32, q.y as f32]);
            if k == 0 {
                pb.move_to(x, y);
            } else {
                pb.line_to(x, y);
            }
        }
    }
    let Some(path) = pb.finish() else {
        return;
    };
    for (colour, alpha, w) in [([255, 255, 255], 150, 2.2 * width), (FLOW, 255, width)] {
        let mut paint = Paint::default();
        paint.set_color_rgba8(colour[0], colour[1], colour[2], alpha);
        paint.anti_alias = true;
        let stroke = Stroke {
            width: w,
            line_cap: tiny_skia::LineCap::Round,
            line_join: tiny_skia::LineJoin::Round,
            ..Stroke::default()
        };
        pix.stroke_path(&path, &paint, &stroke, Transform::identity(), None);
    }
}

/// Arrows from each world point `from` along its world vector `along`, heads a third of
/// their length, `width` pixels wide.
pub fn arrows(
    pix: &mut Pixmap,
    view: &View,
    arrows: &[(crate::math::Vec2, crate::math::Vec2)],
    width: f32,
) {
    let mut lines: Vec<[crate::math::Vec2; 3]> = Vec::with_capacity(2 * arrows.len());
    let (s, c) = 0.45f64.sin_cos();
    for &(from, along) in arrows {
        let tip = from + along;
        let back = -along / 3.0;
        let left = crate::math::Vec2::new(c * back.x - s * back.y, s * back.x + c * back.y);
        let right = crate::math::Vec2::new(c * back.x + s * back.y, -s * back.x + c * back.y);
        lines.push([from, tip, tip]);
        lines.push([tip + left, tip, tip + right]);
    }
    polylines(pix, view, lines.iter().map(|l| &l[..]), width);
}

/// Writes "t = 1.234 s" in the top-left corner.
pub fn time(pix: &mut Pixmap, layout: Layout, t: f64) {
    let f = layout.font;
    text::draw(pix, &format!("t = {t:.3} s"), 0.6 * f, 1.5 * f, f, INK);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_disc_covers_its_centre_and_not_beyond_its_edge() {
        let mut pix = Pixmap::new(20, 20).unwrap();
        pix.fill(tiny_skia::Color::WHITE);
        disc(&mut pix, 10.0, 10.0, 4.0, [255, 0, 0]);
        let at = |x: u32, y: u32| pix.pixel(x, y).unwrap();
        assert_eq!((at(10, 10).red(), at(10, 10).green()), (255, 0));
        assert_eq!(at(10, 15).green(), 255, "5.5 px from the centre: untouched");
        assert_eq!(at(0, 0).green(), 255);
    }

    #[test]
    fn the_view_keeps_the_aspect_and_centres() {
        let v = View::fit([[0.0, 0.0], [2.0, 1.0]].into_iter(), 0.01, 400.0, 400.0);
        let (x0, y0) = v.px([0.0, 0.0]);
        let (x1, y1) = v.px([2.0, 1.0]);
        assert!((x1 - x0 - 2.0 * (y0 - y1)).abs() < 1e-3, "aspect kept");
        assert!(((x0 + x1) / 2.0 - 200.0).abs() < 1e-3 && ((y0 + y1) / 2.0 - 200.0).abs() < 1e-3);
        assert!(x0 > 0.0 && x1 < 400.0);
    }

    #[test]
    fn tick_labels_have_the_digits_their_spacing_needs() {
        assert_eq!(
            tick_labels(0.0, 20000.0),
            ["0", "5000", "10000", "15000", "20000"]
        );
        assert_eq!(
            tick_labels(-1.0, 1.0),
            ["-1.00", "-0.50", "0.00", "0.50", "1.00"]
        );
        assert_eq!(tick_labels(0.0, 4e6)[1], "1.00e6");
    }
}
