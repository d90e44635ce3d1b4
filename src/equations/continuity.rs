//! Mass conservation in continuity form (Eq. 26):
//! `dρ_i/dt = ρ_i Σ_j (m_j/ρ_j) v_ij · ∇_i W_ij`.

use crate::math::Real;

/// One neighbour's contribution `(m_j/ρ_j) v_ij · ∇_i W_ij` to the sum, which is multiplied
/// by `ρ_i` once per particle, given `v_ij · ∇_i W_ij` (`v_dot_grad`): a pass whose
/// gradient is the uncorrected `F x_ij` gives it as `F (v_ij · x_ij)`, sharing `v_ij · x_ij`
/// with the artificial viscosity.
#[inline(always)]
pub fn continuity_term<T: Real>(volume_j: T, v_dot_grad: T) -> T {
    volume_j * v_dot_grad
}

/// Eq. 26's sum `Σ_j V_j v_ij · ∇W_ij` from the velocity gradient of the same pass,
/// `G = Σ_j V_j (v_j - v_i) ⊗ ∇W_ij` (Eq. 20, `[xx, xy, yx, yy]`), summed with the same
/// volumes and gradients: it is `-tr G`, so a pass that sums `G` needs no sum of its own
/// for the continuity equation (the same number but for rounding). Fluid neighbours only:
/// a wall's terms in `G` (ghost velocity, no-slip weight) and in Eq. 26 differ, so a pass
/// adds the walls' continuity terms of its own.
#[inline(always)]
pub fn continuity_sum_from_velocity_gradient<T: Real>(g: &[T; 4]) -> T {
    -(g[0] + g[3])
}
