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

/// `L_i = M_i⁻¹`, or the identity where `M_i` is ill-conditioned (too few neighbours).
pub fn correction_matrix(m: &Mat2) -> Mat2 {
    let det = m.determinant();
    // A full support gives M ≈ 1 (det ≈ 1), a free-surface edge det ≈ 0.5 and a corner of
    // the fluid det ≈ 0.05–0.25; a particle with one or two neighbours det → 0, where the
    // inverse would amplify noise without bound.
    if det > 0.01 {
        m.try_inverse().unwrap_or_else(Mat2::identity)
    } else {
        Mat2::identity()
    }
}
