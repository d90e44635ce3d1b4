//! The particle-shifting pass: the concentration gradient and the divergence of position
//! of every particle, from which [`crate::corrections::shifting`] makes its shift.

use crate::corrections::shifting::{concentration_terms, off_the_wall};
use crate::kernel::Kernel;
use crate::math::Vec2;
use crate::neighbors::iter::{Neighbours, for_each_fluid_neighbour, for_each_wall_neighbour};
use crate::particles::{Boundary, Fluid};
use crate::scheme::Scheme;
use crate::scheme::forms::WallModel;
use rayon::prelude::*;

/// Particle shifting (see [`crate::corrections::shifting`]): the shift of every particle,
/// `shift(i, ∇C_i, ∇·r_i)`, into `out`. Dummy particles count in the concentration, so a wall
/// does not draw the fluid towards it; near repulsive walls the shift loses its component
/// into the wall ([`off_the_wall`]). The flow's shifting and the settling phase's packing
/// differ only in `shift`.
pub fn shifting_pass<K: Kernel, W: WallModel>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &Fluid,
    boundary: &Boundary,
    out: &mut Vec<Vec2>,
    shift: impl Fn(usize, Vec2, f64) -> Vec2 + Sync,
) {
    let s2 = k.support() * k.support();
    let (pos, rho, mass) = (&fluid.pos, &fluid.rho, &fluid.mass);
    let inv_w_dx = 1.0 / k.w(s.dx);
    out.resize(fluid.len(), Vec2::zeros());
    out.par_iter_mut().enumerate().for_each(|(i, d)| {
        let (mut grad_c, mut div_r) = (Vec2::zeros(), 0.0);
        for_each_fluid_neighbour(nb, pos, i, s2, |j, x_ij, _, r, inv_r| {
            let (g, dv) = concentration_terms(
                mass[j] / rho[j],
                x_ij,
                x_ij * k.grad_factor(r, inv_r),
                k.w(r) * inv_w_dx,
            );
            grad_c += g;
            div_r += dv;
        });
        if W::DUMMY {
            for_each_wall_neighbour(nb, &boundary.pos, pos[i], s2, |w, x_iw, _, r, inv_r| {
                let vol = boundary.mass[w] / boundary.rho[w];
                let grad = x_iw * k.grad_factor(r, inv_r);
                let (g, dv) = concentration_terms(vol, x_iw, grad, k.w(r) * inv_w_dx);
                grad_c += g;
                div_r += dv;
            });
            *d = shift(i, grad_c, div_r);
        } else {
            let mut normal = Vec2::zeros();
            for_each_wall_neighbour(nb, &boundary.pos, pos[i], s2, |w, _, _, r, _| {
                normal += boundary.normal[w] * k.w(r);
            });
            *d = off_the_wall(shift(i, grad_c, div_r), normal);
        }
    });
}
