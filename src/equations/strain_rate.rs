//! Velocity gradient and viscous stress (Eqs. 35–36), from the first neighbour pass:
//! `(∂v^α/∂x^β)_i = Σ_j (m_j/ρ_j)(v_j^α - v_i^α) ∂W_ij/∂x_i^β` (Eq. 20), then
//! `ε̇^{αβ} = ∂v^α/∂x^β + ∂v^β/∂x^α - (2/3) δ^{αβ} ∇·v` (Liu & Liu 2003), `τ = μ ε̇`.

use crate::math::{Mat2, Vec2};

/// One neighbour's contribution to the velocity gradient `G^{αβ} = ∂v^α/∂x^β`.
#[inline(always)]
pub fn velocity_gradient_term(volume_j: f64, v_ji: Vec2, grad_w: Vec2) -> Mat2 {
    volume_j * v_ji * grad_w.transpose()
}

/// Viscous stress `τ = μ ε̇` as `(xx, yy, xy)` from the velocity gradient (Eq. 36).
#[inline(always)]
pub fn viscous_stress(mu: f64, g: &Mat2) -> [f64; 3] {
    let div = g[(0, 0)] + g[(1, 1)];
    [
        mu * (2.0 * g[(0, 0)] - 2.0 / 3.0 * div),
        mu * (2.0 * g[(1, 1)] - 2.0 / 3.0 * div),
        mu * (g[(0, 1)] + g[(1, 0)]),
    ]
}
