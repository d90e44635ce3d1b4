//! The correction passes of Section 2.7 that run every N steps: the Randles–Libersky
//! kernel-gradient correction matrices and the Shepard or MLS density re-initialisation.

use crate::corrections::ReinitMethod;
use crate::corrections::kernel_gradient::{correction_matrix, moment_term};
use crate::corrections::mls::MlsSums;
use crate::corrections::shepard::ShepardSums;
use crate::kernel::Kernel;
use crate::math::{Mat2, Vec2};
use crate::neighbors::iter::{Neighbours, for_each_fluid_neighbour};
use crate::particles::Fluid;
use rayon::prelude::*;

/// Refreshes the Randles–Libersky matrices `L_i` (uncorrected gradients).
///
/// Over the fluid only, on either wall model: a particle near a wall reads its support as
/// truncated there and keeps (a blend towards) the uncorrected gradient. With the dummy
/// particles in `M_i` the correction is full up to the wall, and in a tank's corner
/// block under the surge's impact it drove the paper's dam break through the floor
/// (docs/validation.md).
pub fn refresh_gradient_correction<K: Kernel>(k: K, nb: Neighbours<'_>, fluid: &mut Fluid) {
    let s2 = k.support() * k.support();
    let (pos, mass, rho) = (&fluid.pos, &fluid.mass, &fluid.rho);
    fluid
        .grad_corr
        .par_iter_mut()
        .enumerate()
        .for_each(|(i, l)| {
            let mut m = Mat2::zeros();
            for_each_fluid_neighbour(nb, pos, i, s2, |j, x_ij, _, r, inv_r| {
                let grad = x_ij * k.grad_factor(r, inv_r);
                m += moment_term(mass[j] / rho[j], -x_ij, grad);
            });
            *l = correction_matrix(&m);
        });
}

/// Shepard or MLS density re-initialisation; `out` receives the filtered densities.
pub fn reinitialise_density<K: Kernel>(
    k: K,
    nb: Neighbours<'_>,
    fluid: &Fluid,
    method: ReinitMethod,
    out: &mut Vec<f64>,
) {
    let s2 = k.support() * k.support();
    let (pos, mass, rho) = (&fluid.pos, &fluid.mass, &fluid.rho);
    let w0 = k.w(0.0);
    out.resize(fluid.len(), 0.0);
    match method {
        ReinitMethod::Shepard => out.par_iter_mut().enumerate().for_each(|(i, o)| {
            let mut s = ShepardSums::default();
            s.add(mass[i], rho[i], w0);
            for_each_fluid_neighbour(nb, pos, i, s2, |j, _, _, r, _| {
                s.add(mass[j], rho[j], k.w(r))
            });
            *o = s.density();
        }),
        ReinitMethod::Mls => out.par_iter_mut().enumerate().for_each(|(i, o)| {
            let mut s = MlsSums::default();
            s.add(mass[i], rho[i], Vec2::zeros(), w0);
            for_each_fluid_neighbour(nb, pos, i, s2, |j, x_ij, _, r, _| {
                s.add(mass[j], rho[j], x_ij, k.w(r))
            });
            *o = s.density(k.h());
        }),
    }
}
