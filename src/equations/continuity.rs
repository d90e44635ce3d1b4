//! Mass conservation in continuity form (Eq. 26):
//! `dρ_i/dt = ρ_i Σ_j (m_j/ρ_j) v_ij · ∇_i W_ij`.

use crate::math::{F8, Vec2};

/// One neighbour's contribution to `Σ_j (m_j/ρ_j) v_ij · ∇_i W_ij`; the sum is multiplied by
/// `ρ_i` once per particle.
#[inline(always)]
pub fn continuity_term(volume_j: f64, v_ij: Vec2, grad_w: Vec2) -> f64 {
    volume_j * v_ij.dot(&grad_w)
}

/// [`continuity_term`] in eight `f32` lanes (one fluid particle `i` per lane, the same
/// neighbour `j` in all), for the mixed-precision pair loop ([`crate::lanes`]), whose
/// gradient is uncorrected, `∇W = F x_ij` (`grad_factor` = F): `v_ij·∇W = F v_ij·x_ij`,
/// with `v_ij·x_ij` (`v_dot_x`) shared with the artificial viscosity.
#[inline(always)]
pub fn continuity_term_lanes(volume_j: F8, v_dot_x: F8, grad_factor: F8) -> F8 {
    volume_j * v_dot_x * grad_factor
}

/// Eq. 26's sum `Σ_j V_j v_ij · ∇W_ij` from the velocity gradient of the same pass,
/// `G = Σ_j V_j (v_j - v_i) ⊗ ∇W_ij` (Eq. 20, `[xx, xy, yx, yy]`), summed with the same
/// volumes and gradients: it is `-tr G`, so a pass that sums `G` needs no sum of its own
/// for the continuity equation (the same number but for rounding). Fluid neighbours only:
/// a wall's terms in `G` (ghost velocity, no-slip weight) and in Eq. 26 differ, so a pass
/// adds the walls' continuity terms of its own.
#[inline(always)]
pub fn continuity_sum_from_velocity_gradient(g: &[F8; 4]) -> F8 {
    -(g[0] + g[3])
}
