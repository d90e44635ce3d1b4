//! XSPH (Monaghan 1989, Eq. 39): particles move with
//! `ṽ_i = v_i + ε Σ_j (m_j/ρ̄_ij) (v_j - v_i) W_ij`, `ρ̄_ij = (ρ_i + ρ_j)/2`.

use crate::math::Vec2;

/// One neighbour's contribution to `Σ_j (m_j/ρ̄_ij) (v_j - v_i) W_ij` (times ε once per particle).
#[inline(always)]
pub fn xsph_term(m_j: f64, rho_i: f64, rho_j: f64, v_ji: Vec2, w: f64) -> Vec2 {
    (2.0 * m_j / (rho_i + rho_j) * w) * v_ji
}
