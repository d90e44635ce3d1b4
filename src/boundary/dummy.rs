//! Dummy-particle walls (Adami, Hu & Adams 2012, J. Comput. Phys. 231:7057), offered beside
//! the paper's repulsive particles: a few layers of particles on the fluid lattice inside
//! the solid, whose pressure is extrapolated from the fluid every step,
//!
//! `p_w = [Σ_f p_f W_wf + (g - a_w)·Σ_f ρ_f (x_w - x_f) W_wf] / Σ_f W_wf` (Adami Eq. 27),
//!
//! and which then enter the continuity and momentum sums like fluid particles. The fluid
//! rests against the wall at dx/2, as on its own lattice, so there is no pressure-dependent
//! gap: buoyancy and water levels do not depend on the resolution, and the pressure pair
//! force is antisymmetric, so the force on a body is exactly the reaction of the force on
//! the fluid.

use crate::boundary::sampling::Side;
use crate::math::Vec2;

/// Running sums of the pressure extrapolation at one dummy particle.
#[derive(Debug, Clone, Copy, Default)]
pub struct Adami2012Sums {
    w: f64,
    pw: f64,
    rho_r: Vec2,
}

impl Adami2012Sums {
    /// Adds fluid neighbour `f` at `x_wf = x_w - x_f`.
    #[inline(always)]
    pub fn add(&mut self, p_f: f64, rho_f: f64, x_wf: Vec2, w: f64) {
        self.w += w;
        self.pw += p_f * w;
        self.rho_r += (rho_f * w) * x_wf;
    }

    /// The extrapolated pressure for body force `g` and wall acceleration `a_w`; zero
    /// without fluid neighbours. Negative values are clipped to zero, so that a wall never
    /// pulls the fluid at a free surface.
    #[inline(always)]
    pub fn pressure(&self, g: Vec2, a_w: Vec2) -> f64 {
        if self.w <= 0.0 {
            return 0.0;
        }
        ((self.pw + (g - a_w).dot(&self.rho_r)) / self.w).max(0.0)
    }
}

/// Distance from `p` to the segment `a–b`, and the parameter of the closest point.
fn segment_distance(p: Vec2, a: Vec2, b: Vec2) -> (f64, f64) {
    let d = b - a;
    let t = ((p - a).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
    ((p - (a + t * d)).norm(), t)
}

/// Whether `p` lies on the solid side of the polyline within `thickness`, and the fluid-side
/// normal of the closest segment. At a vertex the two segments' normals are averaged, which
/// classifies the corner regions of tanks and obstacles correctly.
pub fn solid_side(
    p: Vec2,
    points: &[Vec2],
    closed: bool,
    side: Side,
    thickness: f64,
) -> Option<Vec2> {
    let sign = match side {
        Side::Left => 1.0,
        Side::Right => -1.0,
        Side::Both => return None,
    };
    let nseg = if closed {
        points.len()
    } else {
        points.len() - 1
    };
    let mut best = (f64::INFINITY, Vec2::zeros());
    for s in 0..nseg {
        let (a, b) = (points[s], points[(s + 1) % points.len()]);
        let t = (b - a).normalize();
        let n = sign * Vec2::new(-t.y, t.x);
        let (dist, u) = segment_distance(p, a, b);
        if dist < best.0 - 1e-12 {
            best = (dist, n);
        } else if (dist - best.0).abs() <= 1e-12 && (u == 0.0 || u == 1.0) {
            // Same closest vertex for two segments: average the normals.
            best.1 = (best.1 + n).normalize();
        }
    }
    let (dist, n) = best;
    // On the solid side: behind the closest segment (or vertex) with respect to its normal.
    let nearest_dir = closest_point_direction(p, points, closed);
    (dist < thickness && dist > 0.0 && nearest_dir.dot(&n) < 0.0).then_some(n)
}

/// Unit vector from the closest point of the polyline to `p`.
fn closest_point_direction(p: Vec2, points: &[Vec2], closed: bool) -> Vec2 {
    let nseg = if closed {
        points.len()
    } else {
        points.len() - 1
    };
    let mut best = (f64::INFINITY, Vec2::zeros());
    for s in 0..nseg {
        let (a, b) = (points[s], points[(s + 1) % points.len()]);
        let d = b - a;
        let t = ((p - a).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
        let q = a + t * d;
        let dist = (p - q).norm();
        if dist < best.0 {
            best = (dist, (p - q) / dist.max(1e-300));
        }
    }
    best.1
}

/// Points of the lattice `(i + ½) dx` (anchored at the origin, like the fluid blocks that
/// start at whole multiples of dx) within `thickness` behind the polyline.
pub fn sample_wall_layers(
    points: &[Vec2],
    closed: bool,
    side: Side,
    dx: f64,
    thickness: f64,
) -> Vec<(Vec2, Vec2)> {
    let (mut lo, mut hi) = (Vec2::repeat(f64::INFINITY), Vec2::repeat(f64::NEG_INFINITY));
    for p in points {
        lo = lo.inf(p);
        hi = hi.sup(p);
    }
    lo -= Vec2::repeat(thickness + dx);
    hi += Vec2::repeat(thickness + dx);
    let (i0, i1) = ((lo.x / dx).floor() as i64, (hi.x / dx).ceil() as i64);
    let (j0, j1) = ((lo.y / dx).floor() as i64, (hi.y / dx).ceil() as i64);
    let mut out = Vec::new();
    for j in j0..=j1 {
        for i in i0..=i1 {
            let p = Vec2::new((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
            if let Some(n) = solid_side(p, points, closed, side, thickness) {
                out.push((p, n));
            }
        }
    }
    out
}
