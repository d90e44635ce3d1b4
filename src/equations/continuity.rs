//! Mass conservation in continuity form (Eq. 26):
//! `dρ_i/dt = ρ_i Σ_j (m_j/ρ_j) v_ij · ∇_i W_ij`.

use crate::math::{Real, Xy};

/// One neighbour's contribution to `Σ_j (m_j/ρ_j) v_ij · ∇_i W_ij`; the sum is multiplied by
/// `ρ_i` once per particle.
#[inline(always)]
pub fn continuity_term<T: Real>(volume_j: T, v_ij: Xy<T>, grad_w: Xy<T>) -> T {
    volume_j * v_ij.dot(grad_w)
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
