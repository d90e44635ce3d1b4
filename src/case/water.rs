//! Water of any shape: a block given as a polygon, or as a fill of the walls' inside up to
//! a level from a seed (flood-filled on the lattice), so that the water over a sloping beach
//! needs no staircase of rectangles. Here: the fills' bounds, the polygons' checks, and which
//! lattice points of a block hold fluid.

use super::geometry::{BodyGeometry, WallGeometry, too_close, v};
use super::locate::invalid;
use super::{BlockSpec, Case, WallSpec};
use crate::error::CaseError;
use crate::math::{Vec2, to_parry};
use parry2d_f64::math::Pose;
use parry2d_f64::shape::Segment;

/// Lattice cells a fill's search reaches beyond the walls' box: a fill that gets there has
/// leaked out between the walls.
const FILL_MARGIN: usize = 2;

impl Case {
    /// Sets each fill's box to the walls' box up to its level (the lattice then starts
    /// where a rectangle touching the walls would); refuses a fill without walls.
    pub(super) fn resolve_fills(&mut self, text: &str, o: &str) -> Result<(), CaseError> {
        let (lo, hi) = walls_box(self);
        for (i, b) in self.fluid.blocks.iter_mut().enumerate() {
            if b.fill.is_none() {
                continue;
            }
            if !(lo[0].is_finite() && hi[0].is_finite() && lo[1].is_finite()) {
                return Err(invalid(
                    text,
                    o,
                    &format!("fluid.blocks.{i}.fill"),
                    "a fill needs walls around it to hold the water; there are none",
                ));
            }
            b.min = lo;
            b.max[0] = hi[0];
        }
        Ok(())
    }

    /// Refuses a polygon block that crosses itself, a fill whose level is not above the
    /// walls' lowest point or whose seed is not below its level.
    pub(super) fn validate_water_shapes(&self, text: &str, o: &str) -> Result<(), CaseError> {
        for (i, b) in self.fluid.blocks.iter().enumerate() {
            let key = format!("fluid.blocks.{i}");
            if let Some(p) = &b.polygon {
                if p.iter().flatten().any(|c| !c.is_finite()) {
                    return Err(invalid(
                        text,
                        o,
                        &format!("{key}.polygon"),
                        "must be finite",
                    ));
                }
                if let Some((a, c)) = self_intersection(p) {
                    return Err(invalid(
                        text,
                        o,
                        &format!("{key}.polygon"),
                        format!("the polygon crosses itself: its edges {a} and {c} intersect"),
                    ));
                }
            }
            if let Some(f) = &b.fill {
                if !(f.seed.iter().all(|c| c.is_finite()) && f.level.is_finite()) {
                    return Err(invalid(text, o, &format!("{key}.fill"), "must be finite"));
                }
                if f.level <= b.min[1] {
                    return Err(invalid(
                        text,
                        o,
                        &format!("{key}.fill"),
                        format!(
                            "level = {} m is not above the walls' lowest point {} m",
                            f.level, b.min[1]
                        ),
                    ));
                }
                if f.seed[1] >= f.level {
                    return Err(invalid(
                        text,
                        o,
                        &format!("{key}.fill"),
                        format!(
                            "the seed ({}, {}) is not below the level {} m",
                            f.seed[0], f.seed[1], f.level
                        ),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// The box of the walls' points (a box wall by its corners' reach); infinite without walls.
fn walls_box(case: &Case) -> ([f64; 2], [f64; 2]) {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    let mut add = |p: [f64; 2]| {
        for a in 0..2 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    };
    for w in case.walls.values() {
        match w {
            WallSpec::Polyline { points, .. } => points.iter().for_each(|&p| add(p)),
            WallSpec::Box {
                center,
                half_extents,
                ..
            } => {
                let r = half_extents[0].hypot(half_extents[1]);
                add([center[0] - r, center[1] - r]);
                add([center[0] + r, center[1] + r]);
            }
            WallSpec::Segment { a, b, .. } => {
                add(*a);
                add(*b);
            }
        }
    }
    (lo, hi)
}

/// The first pair of edges of the closed polygon `p` that intersect, other than
/// neighbours at their shared vertex.
fn self_intersection(p: &[[f64; 2]]) -> Option<(usize, usize)> {
    let n = p.len();
    let edge = |i: usize| (v(p[i]), v(p[(i + 1) % n]));
    let cross = |a: Vec2, b: Vec2| a.x * b.y - a.y * b.x;
    let intersect = |(a, b): (Vec2, Vec2), (c, d): (Vec2, Vec2)| {
        let (r, s) = (b - a, d - c);
        let den = cross(r, s);
        if den == 0.0 {
            // Parallel: overlapping if collinear and their extents meet.
            if cross(c - a, r) != 0.0 {
                return false;
            }
            let t = |q: Vec2| (q - a).dot(&r) / r.norm_squared();
            let (t0, t1) = (t(c), t(d));
            return t0.max(t1) >= 0.0 && t0.min(t1) <= 1.0;
        }
        let t = cross(c - a, s) / den;
        let u = cross(c - a, r) / den;
        (0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u)
    };
    for i in 0..n {
        for j in i + 1..n {
            let neighbours = j == i + 1 || (i == 0 && j == n - 1);
            if !neighbours && intersect(edge(i), edge(j)) {
                return Some((i, j));
            }
        }
    }
    None
}

/// Whether `q` is inside the closed polygon `p` (even–odd rule).
fn inside_polygon(p: &[[f64; 2]], q: Vec2) -> bool {
    let n = p.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (p[i], p[(i + 1) % n]);
        if (a[1] > q.y) != (b[1] > q.y) {
            let x = a[0] + (q.y - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if q.x < x {
                inside = !inside;
            }
        }
    }
    inside
}

/// Which of a block's `nx × ny` lattice points (at `lo + (i + ½, j + ½) dx`, row by row)
/// hold fluid: all of a rectangle's, a polygon's inside, or a fill's flood from its seed
/// (which goes round the bodies: a paddle reaching into the floor keeps it from its back);
/// `None` for all. `key` names the block in errors.
#[allow(clippy::too_many_arguments)]
pub(super) fn lattice_mask(
    b: &BlockSpec,
    (walls, bodies): (&[WallGeometry], &[BodyGeometry]),
    (lo, nx, ny): (Vec2, usize, usize),
    dx: f64,
    spacing: f64,
    text: &str,
    origin: &str,
    key: &str,
) -> Result<Option<Vec<bool>>, CaseError> {
    let point = |i: usize, j: usize| lo + Vec2::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
    if let Some(p) = &b.polygon {
        let mask = (0..ny)
            .flat_map(|j| (0..nx).map(move |i| (i, j)))
            .map(|(i, j)| inside_polygon(p, point(i, j)))
            .collect();
        return Ok(Some(mask));
    }
    let Some(f) = &b.fill else {
        return Ok(None);
    };
    // The search grid: the block's lattice and a margin of cells beyond it on either side
    // and below; the top is the level.
    let m = FILL_MARGIN;
    let (gx, gy) = (nx + 2 * m, ny + m);
    let gpoint = |i: usize, j: usize| {
        lo + Vec2::new(
            (i as f64 - m as f64 + 0.5) * dx,
            (j as f64 - m as f64 + 0.5) * dx,
        )
    };
    let open = |i: usize, j: usize| {
        let p = gpoint(i, j);
        !walls.iter().any(|w| too_close(w, p, spacing))
    };
    // A step between neighbours that crosses a wall's line is no step.
    let crosses = |a: Vec2, c: Vec2| {
        let seg = Segment::new(to_parry(a), to_parry(c));
        let hits = |pose: &Pose, shape: &dyn parry2d_f64::shape::Shape| {
            parry2d_f64::query::intersection_test(&Pose::identity(), &seg, pose, shape)
                .is_ok_and(|i| i.intersecting)
        };
        walls.iter().any(|w| hits(&w.pose, &*w.shape))
            || bodies.iter().any(|b| hits(&b.pose, &*b.shape))
    };
    let seed = Vec2::new(f.seed[0], f.seed[1]);
    let si = ((seed.x - lo.x) / dx).floor() + m as f64;
    let sj = ((seed.y - lo.y) / dx).floor() + m as f64;
    let fill_key = format!("{key}.fill");
    let refuse = |msg: String| Err(invalid(text, origin, &fill_key, msg));
    if !(si >= 0.0 && sj >= 0.0 && (si as usize) < gx && (sj as usize) < gy) {
        return refuse(format!(
            "the seed ({}, {}) is outside the walls' box below the level",
            seed.x, seed.y
        ));
    }
    let (si, sj) = (si as usize, sj as usize);
    if !open(si, sj) || walls.iter().any(|w| w.solid && inside_solid(w, seed)) {
        return refuse(format!(
            "the seed ({}, {}) is inside a wall or on its line: give a point in the water",
            seed.x, seed.y
        ));
    }
    let mut filled = vec![false; gx * gy];
    let mut stack = vec![(si, sj)];
    filled[sj * gx + si] = true;
    while let Some((i, j)) = stack.pop() {
        let inside = i >= m && i < m + nx && j >= m;
        if !inside {
            let p = gpoint(i, j);
            return refuse(format!(
                "the fill leaks out of the walls below the level {} m: it reaches ({:.4}, \
                 {:.4}), beyond the walls' box",
                f.level, p.x, p.y
            ));
        }
        let here = gpoint(i, j);
        let steps = [
            (i.wrapping_sub(1), j),
            (i + 1, j),
            (i, j.wrapping_sub(1)),
            (i, j + 1),
        ];
        for (a, c) in steps {
            if a >= gx || c >= gy || filled[c * gx + a] || !open(a, c) {
                continue;
            }
            if crosses(here, gpoint(a, c)) {
                continue;
            }
            filled[c * gx + a] = true;
            stack.push((a, c));
        }
    }
    let mask = (0..ny)
        .flat_map(|j| (0..nx).map(move |i| (i, j)))
        .map(|(i, j)| filled[(j + m) * gx + i + m])
        .collect();
    Ok(Some(mask))
}

fn inside_solid(w: &WallGeometry, p: Vec2) -> bool {
    w.shape.contains_point(&w.pose, to_parry(p))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polygons_that_cross_themselves_are_found() {
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert_eq!(self_intersection(&square), None);
        let bow_tie = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
        assert!(self_intersection(&bow_tie).is_some());
        let beach = [[0.0, 0.0], [5.0, 0.0], [7.0, 0.4], [0.0, 0.4]];
        assert_eq!(self_intersection(&beach), None);
        assert!(inside_polygon(&beach, Vec2::new(6.0, 0.3)));
        assert!(!inside_polygon(&beach, Vec2::new(6.0, 0.1)));
    }
}
