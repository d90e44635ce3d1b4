//! Velocity gradient and viscous stress (Eqs. 35–36), from the first neighbour pass:
//! `(∂v^α/∂x^β)_i = Σ_j (m_j/ρ_j)(v_j^α - v_i^α) ∂W_ij/∂x_i^β` (Eq. 20), then
//! `ε̇^{αβ} = ∂v^α/∂x^β + ∂v^β/∂x^α - (2/3) δ^{αβ} ∇·v` (Liu & Liu 2003), `τ = μ ε̇`.

use crate::math::{F8, V8, Vec2};

/// The velocity gradient `G^{αβ} = ∂v^α/∂x^β` as `[xx, xy, yx, yy]`: plain numbers, so
/// that the sum over neighbours is four scalar additions (nalgebra's `Matrix2 +=` in
/// the pair loop cost a fifth of the rate pass, measured with perf).
pub type VelocityGradient = [f64; 4];

/// One neighbour's contribution to the velocity gradient `G^{αβ} = ∂v^α/∂x^β`, added to `g`.
#[inline(always)]
pub fn add_velocity_gradient_term(
    g: &mut VelocityGradient,
    volume_j: f64,
    v_ji: Vec2,
    grad_w: Vec2,
) {
    let (vx, vy) = (volume_j * v_ji.x, volume_j * v_ji.y);
    g[0] += vx * grad_w.x;
    g[1] += vx * grad_w.y;
    g[2] += vy * grad_w.x;
    g[3] += vy * grad_w.y;
}

/// Viscous stress `τ = μ ε̇` as `(xx, yy, xy)` from the velocity gradient (Eq. 36).
#[inline(always)]
pub fn viscous_stress(mu: f64, g: &VelocityGradient) -> [f64; 3] {
    let [xx, xy, yx, yy] = *g;
    let div = xx + yy;
    [
        mu * (2.0 * xx - 2.0 / 3.0 * div),
        mu * (2.0 * yy - 2.0 / 3.0 * div),
        mu * (xy + yx),
    ]
}

/// [`add_velocity_gradient_term`] in eight `f32` lanes ([`crate::lanes`]).
#[inline(always)]
pub fn add_velocity_gradient_term_lanes(g: &mut [F8; 4], volume_j: F8, v_ji: V8, grad_w: V8) {
    let (vx, vy) = (volume_j * v_ji.x, volume_j * v_ji.y);
    g[0] = vx.mul_add(grad_w.x, g[0]);
    g[1] = vx.mul_add(grad_w.y, g[1]);
    g[2] = vy.mul_add(grad_w.x, g[2]);
    g[3] = vy.mul_add(grad_w.y, g[3]);
}
