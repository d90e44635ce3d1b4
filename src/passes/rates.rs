//! The rate pass: continuity with density diffusion (Eq. 26), the velocity gradient and
//! viscous stress (Eq. 36), XSPH (Eq. 39) and, fused into the same walk of the neighbours,
//! the momentum equation (Eq. 29).

use crate::boundary::dummy_terms::{FluidPoint, add_dummy_rates};
use crate::boundary::wall_acceleration::add_wall_acceleration;
use crate::boundary::wall_acceleration::repulsive_divergence;
use crate::case::DensityForm;
use crate::corrections::xsph::xsph_term;
use crate::equations::continuity::continuity_term;
use crate::equations::pair_acceleration::{ViscousPartner, momentum_acceleration};
use crate::equations::strain_rate::{add_velocity_gradient_term, viscous_stress};
use crate::kernel::Kernel;
use crate::math::Vec2;
use crate::neighbors::iter::{Neighbours, RowMasks, for_each_within_recording};
use crate::particles::{Boundary, Fluid, correction};
use crate::scheme::Scheme;
use crate::scheme::forms::{ViscousForm, WallModel};
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};

/// First pass: density rate (Eq. 26 plus density diffusion), velocity gradient and viscous
/// stress (Eq. 36, when `STRAIN`), XSPH correction (Eq. 39, when `XSPH`); `KGC` applies the
/// kernel-gradient correction `L_i` (off: the gradient is used as it is, not multiplied by
/// an identity matrix in every pair).
/// `volume` holds `m_j/ρ_j` of every particle (see
/// [`crate::passes::density::update_pressure_volume_and_stress`]).
///
/// With `FUSED` the same pass also computes the acceleration of viscous form `V`, as
/// [`crate::passes::forces::force_pass`] would, from `sigma` (`σ_j/ρ_j²` of every
/// particle, ready before the pass: see [`Scheme::fused`]); one screening and one walk of
/// the neighbours instead of two. Without, it records the neighbours in `masks` for the
/// force pass, and returns whether they all fitted (else the force pass screens again).
#[allow(clippy::too_many_arguments)]
pub fn rate_pass<
    K: Kernel,
    V: ViscousForm,
    W: WallModel,
    const KGC: bool,
    const STRAIN: bool,
    const XSPH: bool,
    const FUSED: bool,
>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &mut Fluid,
    volume: &[f64],
    sigma: &[[f64; 3]],
    sigma_own: &[[f64; 3]],
    boundary: &Boundary,
    masks: &mut Vec<RowMasks>,
) -> bool {
    let s2 = k.support() * k.support();
    let fused = FUSED;
    let continuity = s.density == DensityForm::Continuity;
    let restores = s.wall.restores_missing_support();
    // Set when a particle's hits do not fit its masks (rare; none on a bounded grid at
    // normal compression): the force pass then screens again.
    let overflow = AtomicBool::new(false);
    if !fused {
        masks.resize(fluid.len(), [0; 3]);
    }
    let Fluid {
        pos,
        vel,
        rho,
        mass,
        wall_strength,
        grad_corr,
        drho,
        xsph,
        tau,
        acc,
        ..
    } = fluid;
    let wall_strength = &*wall_strength;
    // Every per-particle slice of the pair loop has the length of `pos`: the bounds check
    // of `pos[j]` then covers the others (the compiler drops theirs).
    let n = pos.len();
    let (pos, vel, rho, mass) = (&pos[..], &vel[..n], &rho[..n], &mass[..n]);
    let (volume, grad_corr) = (&volume[..n], &*grad_corr);
    let (sigma, sigma_own) = if fused {
        (&sigma[..n], &sigma_own[..n])
    } else {
        (&[][..], &[][..])
    };
    // The rates of particle i: dρ/dt, the XSPH correction, τ and (fused) the acceleration.
    // `tau_i` is its τ from the last evaluation, read before it is overwritten.
    let rates = |i: usize, tau_i: [f64; 3], mask: &mut RowMasks| {
        let (xi, vi, rhoi, li) = (pos[i], vel[i], rho[i], correction(grad_corr, i));
        let corrected = |g: Vec2| if KGC { li * g } else { g };
        let mut div = 0.0;
        let mut diff = 0.0;
        let mut g = [0.0; 4];
        let mut xs = Vec2::zeros();
        let mut a = s.gravity;
        let si = if fused { sigma_own[i] } else { [0.0; 3] };
        // A closure per pair, not the block form of the force pass: the block form
        // takes more instructions here, as its gathers outweigh what the compiler
        // vectorises of this pass's few terms a pair.
        let ranges = nb.grid.neighbour_ranges(nb.fluid, xi);
        let fits = for_each_within_recording(
            !fused,
            ranges,
            pos,
            xi,
            s2,
            mask,
            |j, x_ij, r2, r, inv_r| {
                let grad0 = x_ij * k.grad_factor(r, inv_r);
                let grad = corrected(grad0);
                let volj = volume[j];
                let v_ij = vi - vel[j];
                div += continuity_term(volj, v_ij.dot(&grad));
                let x_dot_grad = x_ij.dot(&grad0);
                let (rho_j, x) = (rho[j], x_ij.into());
                diff += (s.diffusion).term(rhoi, rho_j, volj, x, x_dot_grad, inv_r * inv_r);
                if STRAIN {
                    add_velocity_gradient_term(&mut g, volj, (-v_ij).into(), grad.into());
                }
                if XSPH {
                    xs += xsph_term(mass[j], rhoi, rho[j], -v_ij, k.w(r));
                }
                if fused {
                    let (mj, rhoj) = (mass[j], rho[j]);
                    let viscous = ViscousPartner { mass: mj, v_ij };
                    a += momentum_acceleration::<V>(
                        s,
                        k.h(),
                        mj,
                        si,
                        sigma[j],
                        rhoi,
                        rhoj,
                        v_ij,
                        viscous,
                        x_ij,
                        r2,
                        grad,
                    );
                }
            },
        );
        if W::DUMMY {
            add_dummy_rates::<K, KGC, STRAIN>(k, nb, boundary, xi, vi, li, &mut div, &mut g);
        } else if restores {
            div += repulsive_divergence(s, nb, boundary, xi, vi);
        }
        if fused {
            let fi = FluidPoint {
                x: xi,
                v: vi,
                rho: rhoi,
                wall: wall_strength.get(i).copied().unwrap_or(0.0),
                l: li,
                sigma: si,
                // Without the stress tensor τ is zero (and not reordered).
                tau: if STRAIN { tau_i } else { [0.0; 3] },
            };
            a = add_wall_acceleration::<K, V, W, KGC>(k, s, nb, boundary, &fi, a);
        }
        let drho_i = if continuity { rhoi * div + diff } else { 0.0 };
        let tau_new = if STRAIN {
            viscous_stress(s.mu, &g)
        } else {
            [0.0; 3]
        };
        if !fits {
            overflow.store(true, Ordering::Relaxed);
        }
        (drho_i, s.xsph_epsilon * xs, tau_new, a)
    };
    // Each branch zips the fields it writes: the XSPH corrections only when XSPH is on,
    // the acceleration when fused, the masks when not.
    match (XSPH, fused) {
        (true, true) => drho
            .par_iter_mut()
            .zip(xsph.par_iter_mut())
            .zip(tau.par_iter_mut().zip(acc.par_iter_mut()))
            .enumerate()
            .for_each(|(i, ((d, x), (t, a)))| (*d, *x, *t, *a) = rates(i, *t, &mut [0; 3])),
        (false, true) => drho
            .par_iter_mut()
            .zip(tau.par_iter_mut().zip(acc.par_iter_mut()))
            .enumerate()
            .for_each(|(i, (d, (t, a)))| (*d, _, *t, *a) = rates(i, *t, &mut [0; 3])),
        (true, false) => drho
            .par_iter_mut()
            .zip(xsph.par_iter_mut())
            .zip(tau.par_iter_mut().zip(masks.par_iter_mut()))
            .enumerate()
            .for_each(|(i, ((d, x), (t, m)))| (*d, *x, *t, _) = rates(i, *t, m)),
        (false, false) => drho
            .par_iter_mut()
            .zip(tau.par_iter_mut().zip(masks.par_iter_mut()))
            .enumerate()
            .for_each(|(i, (d, (t, m)))| (*d, _, *t, _) = rates(i, *t, m)),
    }
    !overflow.into_inner()
}
