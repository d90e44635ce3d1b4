//! Velocity gradient and viscous stress (Eqs. 35–36), from the first neighbour pass:
//! `(∂v^α/∂x^β)_i = Σ_j (m_j/ρ_j)(v_j^α - v_i^α) ∂W_ij/∂x_i^β` (Eq. 20), then
//! `ε̇^{αβ} = ∂v^α/∂x^β + ∂v^β/∂x^α - (2/3) δ^{αβ} ∇·v` (Liu & Liu 2003), `τ = μ ε̇`.

use crate::math::{Real, Xy};

/// The velocity gradient `G^{αβ} = ∂v^α/∂x^β` as `[xx, xy, yx, yy]`: plain numbers, so
/// that the sum over neighbours is four scalar additions (nalgebra's `Matrix2 +=` in a
/// pair loop does not compile to that).
pub type VelocityGradient = [f64; 4];

/// One neighbour's contribution to the velocity gradient `G^{αβ} = ∂v^α/∂x^β` (Eq. 20),
/// added to `g`.
#[inline(always)]
pub fn add_velocity_gradient_term<T: Real>(
    g: &mut [T; 4],
    volume_j: T,
    v_ji: Xy<T>,
    grad_w: Xy<T>,
) {
    let (vx, vy) = (volume_j * v_ji.x, volume_j * v_ji.y);
    g[0] = vx.mul_add(grad_w.x, g[0]);
    g[1] = vx.mul_add(grad_w.y, g[1]);
    g[2] = vy.mul_add(grad_w.x, g[2]);
    g[3] = vy.mul_add(grad_w.y, g[3]);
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
