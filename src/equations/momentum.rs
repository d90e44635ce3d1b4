//! Momentum with the full stress tensor (Eq. 29):
//! `dv_i/dt = Σ_j m_j (σ_i/ρ_i² + σ_j/ρ_j²) · ∇_i W_ij + F`, `σ = -P 1 + τ` (Eq. 35).

use crate::math::{F8, V8, Vec2};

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

/// One neighbour's contribution `m_j (σ_i/ρ_i² + σ_j/ρ_j²) · ∇_i W_ij`.
#[inline(always)]
pub fn stress_term(m_j: f64, s_i: [f64; 3], s_j: [f64; 3], grad_w: Vec2) -> Vec2 {
    let xx = s_i[0] + s_j[0];
    let yy = s_i[1] + s_j[1];
    let xy = s_i[2] + s_j[2];
    m_j * Vec2::new(xx * grad_w.x + xy * grad_w.y, xy * grad_w.x + yy * grad_w.y)
}

/// The pressure-only form `-m_j (P_i/ρ_i² + P_j/ρ_j²) ∇_i W_ij` (σ = -P 1), used when the
/// viscous stress is not part of the scheme.
#[inline(always)]
pub fn pressure_term(m_j: f64, p_i_over_rho2: f64, p_j_over_rho2: f64, grad_w: Vec2) -> Vec2 {
    -m_j * (p_i_over_rho2 + p_j_over_rho2) * grad_w
}

/// [`stress_term`] in eight `f32` lanes ([`crate::lanes`]).
#[inline(always)]
pub fn stress_term_lanes(m_j: F8, s_i: [F8; 3], s_j: [F8; 3], grad_w: V8) -> V8 {
    let xx = s_i[0] + s_j[0];
    let yy = s_i[1] + s_j[1];
    let xy = s_i[2] + s_j[2];
    V8 {
        x: m_j * xx.mul_add(grad_w.x, xy * grad_w.y),
        y: m_j * xy.mul_add(grad_w.x, yy * grad_w.y),
    }
}
