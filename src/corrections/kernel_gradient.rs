//! Randles & Libersky (1996) kernel-gradient correction: `∇̃_iW_ij = L_i ∇_iW_ij` with
//! `L_i = M_i⁻¹`, `M_i = Σ_j (m_j/ρ_j) ∇_iW_ij ⊗ (x_j - x_i)`, so that the gradient of any linear
//! field is exact: `Σ_j V_j (f_j - f_i) L_i ∇_iW_ij = ∇f`.
//!
//! NOTE: docs/physics.md writes the outer product as `(x_j - x_i) ⊗ ∇_iW_ij`, the transpose of
//! `M_i`; the two agree only where `M_i` is symmetric (a regular lattice). The order here is
//! the one that makes the linear-field gradient exact (see `tests/kernels.rs`).

use crate::math::{Mat2, Vec2};

/// One neighbour's contribution to `M_i`.
#[inline(always)]
pub fn moment_term(volume_j: f64, x_ji: Vec2, grad_w: Vec2) -> Mat2 {
    volume_j * grad_w * x_ji.transpose()
}

/// Below this smallest eigenvalue of `M_i`'s symmetric part the gradient is left
/// uncorrected: a free-surface particle's half support gives about 0.5, a corner's less.
pub const SUPPORT_NONE: f64 = 0.6;
/// From this smallest eigenvalue up the gradient is fully corrected: an interior particle
/// of a disordered but full support has 0.9–1.1.
pub const SUPPORT_FULL: f64 = 0.9;

/// `L_i`: `M_i⁻¹` blended with the identity by the support's completeness,
/// `L = α M⁻¹ + (1 − α) I` with `α` rising linearly from 0 at [`SUPPORT_NONE`] to 1 at
/// [`SUPPORT_FULL`] of the smallest eigenvalue of `(M + Mᵀ)/2`.
///
/// Where the support is truncated (the free surface, a corner, a wall whose particles are
/// not in `M`) the inverse amplifies the gradient across the gap by 2 × or more and breaks
/// the pair symmetry of the forces, which is what blows up a dam break's free face; there
/// the uncorrected gradient, whose error is what the correction is for in the interior, is
/// kept. The blend is continuous, so a particle crossing the criterion feels no jump. A
/// symmetric part with a positive smallest eigenvalue makes `M` invertible wherever `α > 0`.
pub fn correction_matrix(m: &Mat2) -> Mat2 {
    let alpha = completeness(m);
    if alpha <= 0.0 {
        return Mat2::identity();
    }
    match m.try_inverse() {
        Some(inv) => inv * alpha + Mat2::identity() * (1.0 - alpha),
        None => Mat2::identity(),
    }
}

/// `α` of [`correction_matrix`]: 0 for a truncated support, 1 for a full one.
pub fn completeness(m: &Mat2) -> f64 {
    let (a, d) = (m[(0, 0)], m[(1, 1)]);
    let b = 0.5 * (m[(0, 1)] + m[(1, 0)]);
    let lambda_min = 0.5 * (a + d) - (0.25 * (a - d) * (a - d) + b * b).sqrt();
    ((lambda_min - SUPPORT_NONE) / (SUPPORT_FULL - SUPPORT_NONE)).clamp(0.0, 1.0)
}
