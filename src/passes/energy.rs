//! The energy equation: mechanical work (Eq. 31) and Cleary–Monaghan conduction (Eq. 33).

use crate::boundary::dummy_terms::dummy_stress;
use crate::equations::energy::work_term;
use crate::equations::heat_conduction::conduction_term;
use crate::kernel::Kernel;
use crate::math::Vec2;
use crate::neighbors::iter::{Neighbours, for_each_fluid_neighbour, for_each_wall_neighbour};
use crate::particles::{Boundary, Fluid, correction};
use crate::scheme::EnergyParams;
use crate::scheme::forms::{ViscousForm, WallModel};
use rayon::prelude::*;

/// Third pass (with `[energy]`): the temperature rate `dT_i/dt = (dE_i/dt)/C_v` from the
/// mechanical work (Eq. 31) and Cleary–Monaghan conduction (Eq. 33). Dummy particles of a
/// wall with a prescribed temperature conduct heat at that temperature (adiabatic walls:
/// weight 0); they do work at the wall's velocity. `sigma` is the stress the forces used,
/// and `lagged_tau` the viscous stress of the dummy walls' no-slip shear when the forces
/// did not use the fluid's own `tau` (the last evaluation's, when it is lagged).
#[allow(clippy::too_many_arguments)]
pub fn energy_pass<K: Kernel, V: ViscousForm, W: WallModel, const KGC: bool>(
    k: K,
    e: &EnergyParams,
    nb: Neighbours<'_>,
    fluid: &mut Fluid,
    sigma: &[[f64; 3]],
    lagged_tau: Option<&[[f64; 3]]>,
    boundary: &Boundary,
) {
    let s2 = k.support() * k.support();
    let Fluid {
        pos,
        vel,
        rho,
        mass,
        grad_corr,
        temp,
        dtemp,
        tau,
        ..
    } = fluid;
    let (pos, vel, rho, mass, grad_corr, temp) = (&*pos, &*vel, &*rho, &*mass, &*grad_corr, &*temp);
    let tau = lagged_tau.unwrap_or(tau);
    dtemp.par_iter_mut().enumerate().for_each(|(i, dt_i)| {
        let (vi, rhoi, li, si, ti) = (vel[i], rho[i], correction(grad_corr, i), sigma[i], temp[i]);
        let corrected = |g: Vec2| if KGC { li * g } else { g };
        let (mut work, mut q) = (0.0, 0.0);
        for_each_fluid_neighbour(nb, pos, i, s2, |j, x_ij, r2, r, inv_r| {
            let grad0 = x_ij * k.grad_factor(r, inv_r);
            work += work_term(mass[j], si, sigma[j], vel[j] - vi, corrected(grad0));
            q += conduction_term(
                mass[j], rhoi, rho[j], e.k_pair, ti, temp[j], x_ij, r2, grad0, e.eta2,
            );
        });
        if W::DUMMY {
            for_each_wall_neighbour(nb, &boundary.pos, pos[i], s2, |w, x_iw, r2, r, inv_r| {
                let grad0 = x_iw * k.grad_factor(r, inv_r);
                let (m_w, rho_w) = (boundary.mass[w], boundary.rho[w]);
                let s_w = dummy_stress::<V>(boundary, w, tau[i]);
                work += work_term(m_w, si, s_w, boundary.vel[w] - vi, corrected(grad0));
                let m_t = m_w * boundary.thermal[w];
                let t_w = boundary.temp_ghost[w];
                q += conduction_term(m_t, rhoi, rho_w, e.k_pair, ti, t_w, x_iw, r2, grad0, e.eta2);
            });
        }
        *dt_i = (e.work * work + q) / e.cv;
    });
}
