//! Dummy-particle walls (Adami, Hu & Adams 2012, J. Comput. Phys. 231:7057), offered beside
//! the paper's repulsive particles: a few layers of particles on the fluid lattice inside
//! the solid, whose pressure is extrapolated from the fluid every step,
//!
//! `p_w = [Σ_f p_f W_wf + (g - a_w)·Σ_f ρ_f (x_w - x_f) W_wf] / Σ_f W_wf` (Adami Eq. 27),
//!
//! and which then enter the continuity and momentum sums like fluid particles. On a no-slip
//! wall they also carry an extrapolated velocity into the viscous sums (Eqs. 22–23), and on a
//! heated wall the wall temperature into the conduction sum. The fluid
//! rests against the wall at dx/2, as on its own lattice, so there is no pressure-dependent
//! gap: buoyancy and water levels do not depend on the resolution, and the pressure pair
//! force is antisymmetric, so the force on a body is exactly the reaction of the force on
//! the fluid.

use crate::boundary::sampling::Side;
use crate::equations::eos::Eos;
use crate::math::{F8, LANES, Real, Vec2, Xy};

/// Running sums of the pressure extrapolation at one dummy particle (Adami Eq. 27, the
/// no-slip velocity of Eqs. 22–23 and the thermal mirror), in the arithmetic of a path:
/// `f64`, or eight dummy particles at once in `f32` lanes, whose sums
/// [`Adami2012Sums::to_sums`] hands to the one `f64` [`Adami2012Sums::wall_state`].
#[derive(Debug, Clone, Copy)]
pub struct Adami2012Sums<T = f64> {
    w: T,
    pw: T,
    rho_r: Xy<T>,
    vw: Xy<T>,
    tw: T,
}

impl<T: Real> Default for Adami2012Sums<T> {
    fn default() -> Self {
        let zero = T::c(0.0);
        Self {
            w: zero,
            pw: zero,
            rho_r: Xy::new(zero, zero),
            vw: Xy::new(zero, zero),
            tw: zero,
        }
    }
}

/// [`Adami2012Sums`] of eight dummy particles, one per `f32` lane.
pub type Adami2012SumsLanes = Adami2012Sums<F8>;

impl<T: Real> Adami2012Sums<T> {
    /// Adds fluid neighbour `f` at `x_wf = x_w - x_f` with kernel weight `w` (zero in the
    /// lanes out of its reach).
    #[inline(always)]
    pub fn add(&mut self, p_f: T, rho_f: T, v_f: Xy<T>, x_wf: Xy<T>, w: T) {
        self.w += w;
        self.pw = p_f.mul_add(w, self.pw);
        self.rho_r += x_wf.scale(rho_f * w);
        self.vw += v_f.scale(w);
    }

    /// Adds fluid neighbour `f`'s temperature (energy equation on).
    #[inline(always)]
    pub fn add_temperature(&mut self, t_f: T, w: T) {
        self.tw = t_f.mul_add(w, self.tw);
    }
}

impl Adami2012Sums<F8> {
    /// Each lane's sums, in `f64`.
    pub fn to_sums(&self) -> [Adami2012Sums; LANES] {
        let [w, pw, tw] = [self.w, self.pw, self.tw].map(|v| v.to_array());
        let [rx, ry, vx, vy] =
            [self.rho_r.x, self.rho_r.y, self.vw.x, self.vw.y].map(|v| v.to_array());
        std::array::from_fn(|l| Adami2012Sums {
            w: w[l].into(),
            pw: pw[l].into(),
            rho_r: Xy::new(rx[l].into(), ry[l].into()),
            vw: Xy::new(vx[l].into(), vy[l].into()),
            tw: tw[l].into(),
        })
    }
}

impl Adami2012Sums {
    /// The temperature a heated wall shows the conduction sum, `2 T_wall - T̃` (the
    /// thermal counterpart of [`Self::no_slip_velocity`]); `T_wall` without fluid
    /// neighbours.
    #[inline(always)]
    fn mirror_temperature(&self, t_wall: f64) -> f64 {
        if self.w <= 0.0 {
            return t_wall;
        }
        2.0 * t_wall - self.tw / self.w
    }

    /// The velocity a no-slip wall shows the viscous terms (Adami Eqs. 22–23),
    /// `2 v_wall - ṽ` with `ṽ = Σ_f v_f W_wf / Σ_f W_wf`, so that the velocity interpolated
    /// across the surface equals the wall's; `v_wall` without fluid neighbours.
    #[inline(always)]
    fn no_slip_velocity(&self, v_wall: Vec2) -> Vec2 {
        if self.w <= 0.0 {
            return v_wall;
        }
        2.0 * v_wall - Vec2::from(self.vw) / self.w
    }

    /// The dummy particle's state for the passes, from these sums: its pressure (for body
    /// force `g` and its acceleration `a_w`), the density `eos` gives that pressure, the
    /// velocity the no-slip wall shows the viscous terms, and the temperature a heated wall
    /// shows the conduction sum (its own `v_wall` and `t_wall` without fluid neighbours).
    #[inline(always)]
    pub fn wall_state(
        &self,
        g: Vec2,
        eos: &Eos,
        a_w: Vec2,
        v_wall: Vec2,
        t_wall: f64,
    ) -> (f64, f64, Vec2, f64) {
        let p = self.pressure(g, a_w);
        (
            p,
            eos.density(p),
            self.no_slip_velocity(v_wall),
            self.mirror_temperature(t_wall),
        )
    }

    /// The extrapolated pressure for body force `g` and wall acceleration `a_w`; zero
    /// without fluid neighbours. Negative values are clipped to zero, so that a wall never
    /// pulls the fluid at a free surface.
    #[inline(always)]
    fn pressure(&self, g: Vec2, a_w: Vec2) -> f64 {
        if self.w <= 0.0 {
            return 0.0;
        }
        ((self.pw + (g - a_w).dot(&self.rho_r.into())) / self.w).max(0.0)
    }
}

/// Whether `p` lies on the solid side of the polyline within `thickness`, and the fluid-side
/// normal there. The closest point of the polyline decides: `p` is solid when it lies behind
/// that point's normal; where the closest point is a vertex shared by two segments the two
/// normals are averaged, which classifies the corner regions of tanks and obstacles.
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
    let n_pts = points.len();
    let nseg = if closed { n_pts } else { n_pts - 1 };
    let normal = |s: usize| {
        let t = (points[(s + 1) % n_pts] - points[s]).normalize();
        sign * Vec2::new(-t.y, t.x)
    };
    // Closest segment and the parameter of the closest point on it.
    let (mut best, mut best_s, mut best_u) = (f64::INFINITY, 0, 0.0);
    for s in 0..nseg {
        let (a, b) = (points[s], points[(s + 1) % n_pts]);
        let d = b - a;
        let u = ((p - a).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
        let dist = (p - (a + u * d)).norm();
        if dist < best {
            (best, best_s, best_u) = (dist, s, u);
        }
    }
    if !(best > 0.0 && best < thickness) {
        return None;
    }
    let (a, b) = (points[best_s], points[(best_s + 1) % n_pts]);
    let q = a + best_u * (b - a);
    let mut n = normal(best_s);
    // At a shared vertex, average with the neighbouring segment's normal.
    if best_u == 1.0 && (closed || best_s + 1 < nseg) {
        n = (n + normal((best_s + 1) % nseg)).normalize();
    } else if best_u == 0.0 && (closed || best_s > 0) {
        n = (n + normal((best_s + nseg - 1) % nseg)).normalize();
    }
    ((p - q).dot(&n) < 0.0).then_some(n)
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
