//! Energy, mechanical part (Eq. 31):
//! `dE_i/dt = ½ Σ_j m_j (σ_i/ρ_i² + σ_j/ρ_j²) : (v_ji ⊗ ∇_i W_ij) + Q_i`,
//! the pressure work and viscous dissipation; `Q_i` is the heat conduction of
//! [`super::heat_conduction`]. `σ` is symmetric, so the paper's symmetrised outer product
//! gives the same value. With `σ = -P 1` this is `½ Σ m_j (P_i/ρ_i² + P_j/ρ_j²) v_ij·∇_iW_ij`.

use crate::math::Vec2;

/// One neighbour's contribution `½ m_j (σ_i/ρ_i² + σ_j/ρ_j²) : (v_ji ⊗ ∇_i W_ij)`, with
/// `σ/ρ²` as `(xx, yy, xy)`.
#[inline(always)]
pub fn work_term(m_j: f64, s_i: [f64; 3], s_j: [f64; 3], v_ji: Vec2, grad_w: Vec2) -> f64 {
    let (xx, yy, xy) = (s_i[0] + s_j[0], s_i[1] + s_j[1], s_i[2] + s_j[2]);
    0.5 * m_j
        * (v_ji.x * (xx * grad_w.x + xy * grad_w.y) + v_ji.y * (xy * grad_w.x + yy * grad_w.y))
}
