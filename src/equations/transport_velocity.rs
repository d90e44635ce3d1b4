//! The transport-velocity formulation (Adami, Hu & Adams 2013, Eqs. 7, 10, 13), for
//! confined flows: a particle moves with the transport velocity
//!
//! `ṽ_i = v_i + (dt/2) ã_i`, `ã_i = -(p_b/m_i) Σ_j (V_i² + V_j²) ∇_iW_ij`,
//!
//! the push of a uniform background pressure `p_b`, which is zero on a regular
//! distribution and moves particles out of clumps and into voids (where the flow stretches
//! the lattice: a cavity's corners, a vortex's stagnation points). The momentum equation,
//! written along the transport velocity, gains the divergence of `A = ρ v ⊗ (ṽ - v)`:
//!
//! `(dv_i/dt)_A = (1/m_i) Σ_j (V_i² + V_j²) ½ (A_i + A_j) · ∇_iW_ij`,
//!
//! with `(A·∇W)_α = A_αβ ∂_βW`. The fluid's own pressure keeps its form (Eq. 29): the
//! background pressure acts on the particles' motion only, not on the flow. Walls' dummy
//! particles count in `ã` (with `A = 0`: they move with their wall), so the background
//! pressure holds the fluid off the faces as it holds particles off each other.
//!
//! The push is of `∇C`, the concentration's gradient, so it does not see a lattice squeezed
//! in one direction and stretched in the other (a stagnation point), and its repulsion
//! weakens inside the kernel gradient's peak: there particles pair up, and the Taylor–Green
//! vortex loses far too much energy. Monaghan's anti-clumping factor on each pair
//! (`anti_clumping = 0.2`, his value and the shifting's) keeps them apart; it is off by
//! default (the paper's push), as it moves the Re = 1000 cavity further from Ghia
//! (docs/validation.md). Not part of
//! the seed paper; off unless `[scheme.transport_velocity]` is given. A free surface has no
//! neighbours outside, so there the background pressure pulls the fluid apart: the
//! formulation is for flows without one (Adami et al. 2013, Sect. 2.4).

use crate::math::Vec2;

/// One neighbour's term of `ã_i`: `-(p_b/m_i) (V_i² + V_j²) f_ij ∇_iW_ij`, with
/// `f_ij` Monaghan's anti-clumping factor ([`crate::equations::anti_clumping`]; 1 in the
/// paper's Eq. 13).
#[inline(always)]
pub fn background_term(
    p_b_over_m_i: f64,
    vol_i: f64,
    vol_j: f64,
    clumping: f64,
    grad_w: Vec2,
) -> Vec2 {
    (-p_b_over_m_i * (vol_i * vol_i + vol_j * vol_j) * clumping) * grad_w
}

/// `A/ρ = v ⊗ δv` of one particle is held as its velocity `v` and `δv = ṽ - v`; this is
/// one neighbour's term `(1/m_i) (V_i² + V_j²) ½ (A_i + A_j) · ∇_iW_ij`, with
/// `A·∇W = ρ v (δv·∇W)`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn artificial_stress_term(
    inv_m_i: f64,
    vol_i: f64,
    vol_j: f64,
    (rho_i, v_i, dv_i): (f64, Vec2, Vec2),
    (rho_j, v_j, dv_j): (f64, Vec2, Vec2),
    grad_w: Vec2,
) -> Vec2 {
    let a_i = (rho_i * dv_i.dot(&grad_w)) * v_i;
    let a_j = (rho_j * dv_j.dot(&grad_w)) * v_j;
    (0.5 * inv_m_i * (vol_i * vol_i + vol_j * vol_j)) * (a_i + a_j)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both terms are antisymmetric in the pair for equal masses (`∇_jW_ji = -∇_iW_ij`), so
    /// they exchange momentum between particles and add none to the fluid.
    #[test]
    fn pair_terms_conserve_momentum() {
        let (m, vi, vj) = (2.0e-3, 2.1e-6, 1.9e-6);
        let g = Vec2::new(0.3, -1.7);
        let b =
            background_term(1e3 / m, vi, vj, 1.1, g) + background_term(1e3 / m, vj, vi, 1.1, -g);
        assert!(b.norm() < 1e-15 * background_term(1e3 / m, vi, vj, 1.1, g).norm());
        let si = (1001.0, Vec2::new(0.2, -0.1), Vec2::new(1e-3, 2e-3));
        let sj = (998.0, Vec2::new(-0.4, 0.3), Vec2::new(-3e-3, 1e-3));
        let a = artificial_stress_term(1.0 / m, vi, vj, si, sj, g)
            + artificial_stress_term(1.0 / m, vj, vi, sj, si, -g);
        assert!(a.norm() < 1e-15);
    }

    /// `A·∇W` is `ρ v (δv·∇W)`: with `δv` along `∇W` and `v` across it, the term is across.
    #[test]
    fn artificial_stress_contracts_its_second_index() {
        let g = Vec2::new(1.0, 0.0);
        let s = (1000.0, Vec2::new(0.0, 1.0), Vec2::new(1.0, 0.0));
        let still = (1000.0, Vec2::zeros(), Vec2::zeros());
        let t = artificial_stress_term(1.0, 1.0, 1.0, s, still, g);
        assert_eq!(t, Vec2::new(0.0, 1000.0));
    }
}
