//! Heat conduction, Cleary & Monaghan (1999) (Eqs. 32–33):
//! `Q_i = Σ_j 4 m_j/(ρ_i ρ_j) · K_i K_j/(K_i + K_j) · (T_i - T_j) (x_ij·∇_iW_ij)/(r² + η²)`,
//! `η² = 0.01 h²`. `x_ij·∇_iW_ij < 0`, so heat flows from hot to cold; `dT/dt = Q/C_v`.
//! The harmonic mean of the conductivities keeps the flux continuous across a jump in `K`.

use crate::math::Vec2;

/// `K_i K_j / (K_i + K_j)` (`K/2` for a uniform conductivity; 0 if both are 0).
#[inline(always)]
pub fn harmonic_conductivity(k_i: f64, k_j: f64) -> f64 {
    if k_i + k_j > 0.0 {
        k_i * k_j / (k_i + k_j)
    } else {
        0.0
    }
}

/// One neighbour's contribution to `Q_i` (W/kg), for `k_ij` from [`harmonic_conductivity`].
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub fn conduction_term(
    m_j: f64,
    rho_i: f64,
    rho_j: f64,
    k_ij: f64,
    t_i: f64,
    t_j: f64,
    x_ij: Vec2,
    r2: f64,
    grad_w: Vec2,
    eta2: f64,
) -> f64 {
    4.0 * m_j / (rho_i * rho_j) * k_ij * (t_i - t_j) * x_ij.dot(&grad_w) / (r2 + eta2)
}
