//! Morris, Fox & Zhu (1997) laminar viscosity, one pass:
//! `(dv_i/dt)_visc = Σ_j m_j (μ_i + μ_j) (x_ij · ∇_i W_ij) / (ρ_i ρ_j (r² + 0.01 h²)) v_ij`.

use crate::math::Vec2;

/// One neighbour's contribution (uniform viscosity `mu`).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn morris_term(
    mu: f64,
    h: f64,
    m_j: f64,
    rho_i: f64,
    rho_j: f64,
    v_ij: Vec2,
    x_ij: Vec2,
    r2: f64,
    grad_w: Vec2,
) -> Vec2 {
    m_j * 2.0 * mu * x_ij.dot(&grad_w) / (rho_i * rho_j * (r2 + 0.01 * h * h)) * v_ij
}
