//! The dummy particles' terms in a fluid particle's equations (Adami, Hu & Adams 2012): the
//! wall's stress, its momentum pair term with artificial viscosity and the Morris term, the
//! backstop against crossing the wall surface, and its share of the continuity sum and the
//! velocity gradient.

use crate::equations::continuity::continuity_term;
use crate::equations::pair_acceleration::{ViscousPartner, momentum_acceleration};
use crate::equations::strain_rate::add_velocity_gradient_term;
use crate::kernel::Kernel;
use crate::math::{Mat2, Vec2};
use crate::neighbors::iter::{Neighbours, for_each_wall_neighbour};
use crate::particles::Boundary;
use crate::scheme::Scheme;
use crate::scheme::forms::ViscousForm;

/// What a wall pair term reads of the fluid particle.
#[derive(Clone, Copy)]
pub(crate) struct FluidPoint {
    /// Position (its image nearest the wall particle, across a periodic seam).
    pub(crate) x: Vec2,
    pub(crate) v: Vec2,
    pub(crate) rho: f64,
    /// The repulsive walls' strength ([`crate::passes::wall_strength`]).
    pub(crate) wall: f64,
    /// Kernel-gradient correction.
    pub(crate) l: Mat2,
    /// `σ/ρ²`.
    pub(crate) sigma: [f64; 3],
    /// Viscous stress.
    pub(crate) tau: [f64; 3],
}

/// `σ_w/ρ_w²` of dummy particle `w` seen by a fluid particle with viscous stress `tau_i`:
/// the extrapolated pressure and, on a no-slip wall with the stress tensor, the fluid's own
/// viscous stress (the shear stress is continuous at the wall). One place, so the momentum
/// and the energy equation see the same wall stress.
#[inline(always)]
pub(crate) fn dummy_stress<V: ViscousForm>(b: &Boundary, w: usize, tau_i: [f64; 3]) -> [f64; 3] {
    let inv2 = 1.0 / (b.rho[w] * b.rho[w]);
    let sw = -b.pressure[w] * inv2;
    if V::STRESS {
        let f = b.no_slip[w] * inv2;
        [sw + f * tau_i[0], sw + f * tau_i[1], f * tau_i[2]]
    } else {
        [sw, sw, 0.0]
    }
}

/// Acceleration of fluid particle `i` due to dummy particle `w`: the momentum pair term
/// (Eq. 29 with `σ_w = -p_w 1`, plus on a no-slip wall the fluid's own viscous stress
/// (`V = StressTensor`) or the Morris term with the wall's no-slip velocity
/// (`V = Morris`)), artificial viscosity and the backstop.
#[inline(always)]
pub(crate) fn dummy_pair_acceleration<K: Kernel, V: ViscousForm, const KGC: bool>(
    k: K,
    s: &Scheme,
    b: &Boundary,
    w: usize,
    fi: &FluidPoint,
) -> Vec2 {
    let x_iw = fi.x - b.pos[w];
    let r2 = x_iw.norm_squared();
    let support = k.support();
    if r2 >= support * support || r2 == 0.0 {
        return Vec2::zeros();
    }
    let r = r2.sqrt();
    let inv_r = 1.0 / r;
    let grad0 = x_iw * k.grad_factor(r, inv_r);
    let grad = if KGC { fi.l * grad0 } else { grad0 };
    dummy_pair_terms::<K, V>(k, s, b, w, fi, x_iw, r2, r, grad)
}

/// [`dummy_pair_acceleration`] for a pair in reach, `x_iw` apart (across a periodic seam:
/// `fi.x` is not read), at distance `r` with kernel gradient `grad` (corrected, with
/// kernel-gradient correction).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn dummy_pair_terms<K: Kernel, V: ViscousForm>(
    k: K,
    s: &Scheme,
    b: &Boundary,
    w: usize,
    fi: &FluidPoint,
    x_iw: Vec2,
    r2: f64,
    r: f64,
    grad: Vec2,
) -> Vec2 {
    let (vi, rhoi, si) = (fi.v, fi.rho, fi.sigma);
    let (rho_w, m_w) = (b.rho[w], b.mass[w]);
    let v_iw = artificial_viscosity_velocity(b, w, vi - b.vel[w]);
    let s_w = dummy_stress::<V>(b, w, fi.tau);
    let viscous = ViscousPartner {
        mass: m_w * b.no_slip[w],
        v_ij: vi - b.vel_ghost[w],
    };
    let a = momentum_acceleration::<V>(
        s,
        k.h(),
        m_w,
        si,
        s_w,
        rhoi,
        rho_w,
        v_iw,
        viscous,
        x_iw,
        r2,
        grad,
    );
    add_backstop(s, m_w, x_iw, r2, r, a)
}

/// The relative velocity `v_i - v_w` the artificial viscosity sees at dummy particle `w`.
/// A no-slip wall: all of it. A free-slip wall carries no shear, so the artificial
/// viscosity, which acts on every approach of two particles, would otherwise brake a flow
/// along it as a floor friction: there the dummy particle takes the fluid particle's own
/// tangential velocity, and only the approach normal to the wall, `((v_i - v_w)·n) n`, is
/// damped. This is the free-slip ghost velocity of the ghost-particle walls (the fluid's
/// tangential velocity, the wall's normal one: Colagrossi & Landrini 2003; Marrone et al.
/// 2011), taken pair by pair; Adami, Hu & Adams (2012) omit the viscous interaction of a
/// free-slip wall likewise. The branch goes the same way for every wall particle of one
/// wall, and a fluid particle's wall neighbours are mostly of one wall.
#[inline(always)]
fn artificial_viscosity_velocity(b: &Boundary, w: usize, v_iw: Vec2) -> Vec2 {
    if b.no_slip[w] > 0.0 {
        v_iw
    } else {
        let n = b.normal[w];
        v_iw.dot(&n) * n
    }
}

/// The backstop's strength `D` over `c0²`: Monaghan (1994) takes `D` of the order of the
/// square of the largest flow speed, which is `c0/10` in a weakly compressible flow
/// (Mach 0.1), so `D = (c0/10)²`.
pub const BACKSTOP_STRENGTH: f64 = 0.01;

/// `a` plus the backstop between a fluid particle and dummy particle `w` of mass `m_w`,
/// `x_iw` apart: Monaghan (1994)'s Lennard-Jones form `D [(r0/r)⁴ - (r0/r)²] x_iw/r²`, repulsive
/// only inside `r0`. A fluid particle closer than dx/2 to a dummy particle, or than dx/4
/// to one of the massless particles on the surface itself, is crossing the wall surface,
/// which the extrapolated pressure alone does not prevent where a gap closes (a body
/// landing on a floor) or the dummy lattice is coarse (corners). Zero in normal contact,
/// where the fluid stands dx/2 off the surface.
#[inline(always)]
fn add_backstop(s: &Scheme, m_w: f64, x_iw: Vec2, r2: f64, r: f64, mut a: Vec2) -> Vec2 {
    let r0 = if m_w > 0.0 { 0.5 } else { 0.25 } * s.dx;
    if r < r0 {
        let q = r0 / r;
        a += (BACKSTOP_STRENGTH * s.c0 * s.c0 * (q.powi(4) - q * q) / r2) * x_iw;
    }
    a
}

/// The dummy particles' share of the rates of a fluid particle at `xi` with velocity `vi`
/// and kernel-gradient correction `li`: added to the continuity sum `div` (with the wall's
/// velocity) and, when `STRAIN`, to the velocity gradient `g` (with the no-slip ghost
/// velocity). The one wall loop of the rate pass and of the mixed pass
/// ([`crate::passes::mixed`]).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn add_dummy_rates<K: Kernel, const KGC: bool, const STRAIN: bool>(
    k: K,
    nb: Neighbours<'_>,
    boundary: &Boundary,
    xi: Vec2,
    vi: Vec2,
    li: Mat2,
    div: &mut f64,
    g: &mut [f64; 4],
) {
    let s2 = k.support() * k.support();
    for_each_wall_neighbour(nb, &boundary.pos, xi, s2, |w, x_iw, _, r, inv_r| {
        let grad0 = x_iw * k.grad_factor(r, inv_r);
        let grad = if KGC { li * grad0 } else { grad0 };
        add_dummy_pair_rates::<STRAIN>(boundary, w, vi, grad, div, g);
    });
}

/// Dummy particle `w`'s term of the continuity sum `div` (with the wall's velocity) and,
/// when `STRAIN`, of the velocity gradient `g` (with the no-slip ghost velocity), for a
/// fluid particle with velocity `vi` and kernel gradient `grad`.
#[inline(always)]
pub(crate) fn add_dummy_pair_rates<const STRAIN: bool>(
    boundary: &Boundary,
    w: usize,
    vi: Vec2,
    grad: Vec2,
    div: &mut f64,
    g: &mut [f64; 4],
) {
    let vol = boundary.mass[w] / boundary.rho[w];
    *div += continuity_term(vol, (vi - boundary.vel[w]).dot(&grad));
    if STRAIN {
        // A no-slip wall shears the fluid near it (free-slip: weight 0).
        let v_wi = boundary.vel_ghost[w] - vi;
        add_velocity_gradient_term(g, vol * boundary.no_slip[w], v_wi.into(), grad.into());
    }
}

/// [`add_dummy_rates`] and the dummy walls' [`add_wall_acceleration`] in one loop over
/// the dummy particles near fluid particle `fi`: one distance and one kernel gradient a
/// pair, where the two walk them apart. Returns `a` plus the walls' acceleration. Without
/// kernel-gradient correction: the wall terms of the mixed pass
/// ([`crate::passes::mixed`]).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn add_dummy_terms<K: Kernel, V: ViscousForm, const STRAIN: bool>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    boundary: &Boundary,
    fi: &FluidPoint,
    div: &mut f64,
    g: &mut [f64; 4],
    mut a: Vec2,
) -> Vec2 {
    let s2 = k.support() * k.support();
    for_each_wall_neighbour(nb, &boundary.pos, fi.x, s2, |w, x_iw, r2, r, inv_r| {
        let grad = x_iw * k.grad_factor(r, inv_r);
        add_dummy_pair_rates::<STRAIN>(boundary, w, fi.v, grad, div, g);
        a += dummy_pair_terms::<K, V>(k, s, boundary, w, fi, x_iw, r2, r, grad);
    });
    a
}
