//! Momentum with the full stress tensor (Eq. 29):
//! `dv_i/dt = Σ_j m_j (σ_i/ρ_i² + σ_j/ρ_j²) · ∇_i W_ij + F`, `σ = -P 1 + τ` (Eq. 35).

use super::artificial_viscosity::ArtificialViscosity;
use crate::math::{Real, Xy};

/// `σ/ρ²` of one particle as `(xx, yy, xy)`: the per-particle factor of Eq. 29.
#[inline(always)]
pub fn stress_over_rho2(pressure: f64, tau: [f64; 3], rho: f64) -> [f64; 3] {
    let inv = 1.0 / (rho * rho);
    [
        (tau[0] - pressure) * inv,
        (tau[1] - pressure) * inv,
        tau[2] * inv,
    ]
}

/// One neighbour's contribution `m_j (σ_i/ρ_i² + σ_j/ρ_j²) · ∇_i W_ij` (Eq. 29).
#[inline(always)]
pub fn stress_term<T: Real>(m_j: T, s_i: [T; 3], s_j: [T; 3], grad_w: Xy<T>) -> Xy<T> {
    let xx = s_i[0] + s_j[0];
    let yy = s_i[1] + s_j[1];
    let xy = s_i[2] + s_j[2];
    Xy {
        x: m_j * xx.mul_add(grad_w.x, xy * grad_w.y),
        y: m_j * xy.mul_add(grad_w.x, yy * grad_w.y),
    }
}

/// One neighbour's term of the momentum equation: the stress term (Eq. 29) and the
/// artificial viscosity (Eq. 30), for a neighbour of mass `m_j` and `σ_j/ρ_j²` `s_j`,
/// the pair's mean density `rho_mean`, `v_ij·x_ij` (`v_dot_x`) and `r²`. The one sum of
/// the pair term, for fluid and dummy neighbours and in both precisions (the Morris term,
/// `f64` only, is added beside it).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn momentum_pair<T: Real>(
    av: &ArtificialViscosity<T>,
    m_j: T,
    s_i: [T; 3],
    s_j: [T; 3],
    rho_mean: T,
    v_dot_x: T,
    r2: T,
    grad_w: Xy<T>,
) -> Xy<T> {
    stress_term(m_j, s_i, s_j, grad_w) + av.term(m_j, rho_mean, v_dot_x, r2, grad_w)
}
