//! Sampling wall and body outlines into boundary particles with fluid-side normals.
//!
//! Every outline is a polyline; each segment is sampled with spacing `≈ Δp` (adjusted so a
//! whole number of intervals fits), both end points included, carrying that segment's normal.
//! A shared vertex thus holds one particle per adjacent segment, each with its own normal,
//! so a corner is covered by both walls and no fluid escapes through it; where two
//! consecutive segments are collinear the duplicate is dropped.

use crate::math::Vec2;

/// Which side of a polyline the fluid is on (relative to the direction of travel).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// The fluid is to the left of the direction from one point to the next.
    #[default]
    Left,
    /// The fluid is to the right.
    Right,
    /// Fluid on both sides (a thin plate): one particle per side.
    Both,
}

/// A sampled point of an outline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    /// Position (m).
    pub pos: Vec2,
    /// Unit normal pointing into the fluid.
    pub normal: Vec2,
}

/// Samples the polyline through `points` (closed: last joins first) at spacing `spacing`.
pub fn sample_polyline(points: &[Vec2], closed: bool, side: Side, spacing: f64) -> Vec<Sample> {
    let mut out = Vec::new();
    let nseg = if closed {
        points.len()
    } else {
        points.len().saturating_sub(1)
    };
    let sides: &[f64] = match side {
        Side::Left => &[1.0],
        Side::Right => &[-1.0],
        Side::Both => &[1.0, -1.0],
    };
    for &sign in sides {
        let mut last: Option<Sample> = None;
        let first_index = out.len();
        for s in 0..nseg {
            let a = points[s];
            let b = points[(s + 1) % points.len()];
            let d = b - a;
            let len = d.norm();
            if len == 0.0 {
                continue;
            }
            let t = d / len;
            let normal = sign * Vec2::new(-t.y, t.x);
            let n = (len / spacing).round().max(1.0) as usize;
            for k in 0..=n {
                let p = Sample {
                    pos: a + d * (k as f64 / n as f64),
                    normal,
                };
                if k == 0
                    && let Some(prev) = last
                    && (prev.pos - p.pos).norm() < 1e-12
                    && prev.normal.dot(&p.normal) > 0.999
                {
                    continue;
                }
                out.push(p);
            }
            last = out.last().copied();
        }
        // A closed outline's last point duplicates its first when they are collinear.
        if closed && out.len() > first_index + 1 {
            let first = out[first_index];
            let end = *out.last().unwrap();
            if (first.pos - end.pos).norm() < 1e-12 && first.normal.dot(&end.normal) > 0.999 {
                out.pop();
            }
        }
    }
    out
}

/// The corners of a box of half extents `half`, centred at `center`, rotated by `angle`
/// (radians), counter-clockwise.
pub fn box_corners(center: Vec2, half: Vec2, angle: f64) -> Vec<Vec2> {
    let (s, c) = libm::sincos(angle);
    [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
        .iter()
        .map(|&(sx, sy)| {
            let l = Vec2::new(sx * half.x, sy * half.y);
            center + Vec2::new(c * l.x - s * l.y, s * l.x + c * l.y)
        })
        .collect()
}
