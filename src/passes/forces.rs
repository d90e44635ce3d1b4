//! The force pass (the momentum equation, Eq. 29, where it is not fused into the rate
//! pass): the fluid pairs' [`momentum_acceleration`], the walls' and gravity.

use crate::boundary::dummy_terms::FluidPoint;
use crate::boundary::wall_acceleration::add_wall_acceleration;
use crate::equations::pair_acceleration::{ViscousPartner, momentum_acceleration};
use crate::kernel::Kernel;
use crate::math::Vec2;
use crate::neighbors::iter::{
    Block, CHUNK, Neighbours, PairScratch, RowMasks, for_each_block, for_each_block_masked,
};
use crate::particles::{Boundary, Fluid, correction};
use crate::scheme::Scheme;
use crate::scheme::forms::{ViscousForm, WallModel};
use rayon::prelude::*;

/// Second pass (when not fused into [`crate::passes::rates::rate_pass`]): acceleration
/// from the stress tensor (Eq. 29), artificial viscosity, Morris viscosity (with `V = Morris`), repulsive
/// walls (Eqs. 40–42) and gravity. `sigma` holds `σ_i/ρ_i²` of every particle (see
/// [`crate::equations::momentum::stress_over_rho2`]); `KGC` as in
/// [`crate::passes::rates::rate_pass`].
#[allow(clippy::too_many_arguments)]
pub fn force_pass<K: Kernel, V: ViscousForm, W: WallModel, const KGC: bool>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &mut Fluid,
    sigma: &[[f64; 3]],
    sigma_own: &[[f64; 3]],
    boundary: &Boundary,
    masks: Option<&[RowMasks]>,
) {
    let s2 = k.support() * k.support();
    let h = k.h();
    let Fluid {
        pos,
        vel,
        rho,
        mass,
        wall_strength,
        grad_corr,
        acc,
        tau,
        ..
    } = fluid;
    let (pos, vel, rho, mass, grad_corr, tau) = (&*pos, &*vel, &*rho, &*mass, &*grad_corr, &*tau);
    let wall_strength = &*wall_strength;
    acc.par_iter_mut()
        .enumerate()
        .for_each_init(PairScratch::new, |sc, (i, acc_i)| {
            let (xi, vi, rhoi, li, si) = (
                pos[i],
                vel[i],
                rho[i],
                correction(grad_corr, i),
                sigma_own[i],
            );
            let mut a = s.gravity;
            let PairScratch { block, a: arrays } = sc;
            let [vx, vy, rho_j, m, s0, s1, s2_j, ax, ay, ..] = arrays;
            let ranges = nb.grid.neighbour_ranges(nb.fluid, xi);
            let pairs = |b: &Block| {
                let n = b.n;
                assert!(n <= CHUNK);
                for q in 0..n {
                    let j = b.j[q] as usize;
                    (vx[q], vy[q], rho_j[q], m[q]) = (vel[j].x, vel[j].y, rho[j], mass[j]);
                    [s0[q], s1[q], s2_j[q]] = sigma[j];
                }
                // Element-wise over the block: no branch, no gather, vectorised.
                for q in 0..n {
                    let x_ij = Vec2::new(b.x[q], b.y[q]);
                    let r2 = b.r2[q];
                    let inv_r = 1.0 / r2.sqrt();
                    let r = r2 * inv_r;
                    let grad0 = x_ij * k.grad_factor(r, inv_r);
                    let grad = if KGC { li * grad0 } else { grad0 };
                    let v_ij = vi - Vec2::new(vx[q], vy[q]);
                    let s_j = [s0[q], s1[q], s2_j[q]];
                    let viscous = ViscousPartner { mass: m[q], v_ij };
                    let t = momentum_acceleration::<V>(
                        s, h, m[q], si, s_j, rhoi, rho_j[q], v_ij, viscous, x_ij, r2, grad,
                    );
                    (ax[q], ay[q]) = (t.x, t.y);
                }
                for q in 0..n {
                    a.x += ax[q];
                    a.y += ay[q];
                }
            };
            match masks {
                Some(m) => for_each_block_masked(ranges, m[i], pos, xi, block, pairs),
                None => for_each_block(ranges, pos, xi, s2, block, pairs),
            }
            let fi = FluidPoint {
                x: xi,
                v: vi,
                rho: rhoi,
                wall: wall_strength.get(i).copied().unwrap_or(0.0),
                l: li,
                sigma: si,
                tau: tau[i],
            };
            *acc_i = add_wall_acceleration::<K, V, W, KGC>(k, s, nb, boundary, &fi, a);
        });
}
