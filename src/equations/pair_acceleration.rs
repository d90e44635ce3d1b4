//! The one `f64` momentum pair sum of a fluid particle and a neighbour, fluid or dummy:
//! Eq. 29 with the artificial viscosity, and the Morris term where the scheme takes it.

use crate::equations::momentum::momentum_pair;
use crate::equations::morris_viscosity::morris_term;
use crate::math::Vec2;
use crate::scheme::Scheme;
use crate::scheme::forms::ViscousForm;

/// What the Morris term of a pair sees of the neighbour: its mass and the relative
/// velocity (a fluid neighbour's own; a dummy particle's weighted by its wall's no-slip
/// weight and seen with its no-slip velocity).
#[derive(Debug, Clone, Copy)]
pub(crate) struct ViscousPartner {
    /// The mass in the Morris term.
    pub(crate) mass: f64,
    /// `v_i - v_j` in the Morris term.
    pub(crate) v_ij: Vec2,
}

/// The one `f64` momentum pair sum: [`momentum_pair`] (Eq. 29 and the artificial viscosity
/// with the pair's `v_ij`) and, with `V = Morris`, the Morris term of `viscous`; for a fluid
/// neighbour (of [`crate::passes::forces::force_pass`] and the fused rate pass, [`crate::passes::rates`], with
/// its own mass and `v_ij` as `viscous`) and a dummy particle
/// ([`crate::boundary::dummy_terms`]) alike.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn momentum_acceleration<V: ViscousForm>(
    s: &Scheme,
    h: f64,
    m_j: f64,
    s_i: [f64; 3],
    s_j: [f64; 3],
    rho_i: f64,
    rho_j: f64,
    v_ij: Vec2,
    viscous: ViscousPartner,
    x_ij: Vec2,
    r2: f64,
    grad: Vec2,
) -> Vec2 {
    let (rho_mean, v_dot_x) = (0.5 * (rho_i + rho_j), v_ij.dot(&x_ij));
    let pair = momentum_pair(
        &s.artificial,
        m_j,
        s_i,
        s_j,
        rho_mean,
        v_dot_x,
        r2,
        grad.into(),
    );
    let mut t: Vec2 = pair.into();
    if V::MORRIS {
        let (m, v) = (viscous.mass, viscous.v_ij);
        t += morris_term(s.mu, h, m, rho_i, rho_j, v, x_ij, r2, grad);
    }
    t
}
