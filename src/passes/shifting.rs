//! The particle-shifting pass: the concentration gradient and the divergence of position
//! of every particle, from which [`crate::corrections::shifting`] makes its shift.

use crate::corrections::shifting::{concentration_terms, off_the_wall};
use crate::kernel::Kernel;
use crate::math::{LANES, Vec2};
use crate::neighbors::iter::{Neighbours, for_each_fluid_neighbour, for_each_wall_neighbour};
use crate::neighbors::runs::for_each_lane_neighbour;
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
    // One pair's terms of the concentration gradient and the divergence of position.
    let terms = |volume: f64, x_ij: Vec2, r: f64, inv_r: f64| {
        concentration_terms(
            volume,
            x_ij,
            x_ij * k.grad_factor(r, inv_r),
            k.w(r) * inv_w_dx,
        )
    };
    let done = |i: usize, grad_c: Vec2, div_r: f64, normal: Vec2| {
        if W::DUMMY {
            shift(i, grad_c, div_r)
        } else {
            off_the_wall(shift(i, grad_c, div_r), normal)
        }
    };
    if !nb.grid.is_periodic() {
        // Eight particles at a time, each lane with the sums of its own walk
        // ([`for_each_lane_neighbour`]): the same shifts to the bit, the candidates
        // screened for the eight at once.
        let (grid, walls) = (nb.grid, &boundary.pos[..]);
        out.par_chunks_mut(LANES).enumerate().for_each(|(c, d)| {
            let (i0, len) = (c * LANES, d.len());
            let mut grad_c = [Vec2::zeros(); LANES];
            let mut div_r = [0.0; LANES];
            let mut normal = [Vec2::zeros(); LANES];
            for_each_lane_neighbour(
                grid,
                nb.fluid,
                pos,
                i0,
                len,
                pos,
                s2,
                |l, j, x_ij, _, r, inv_r| {
                    let (g, dv) = terms(mass[j] / rho[j], x_ij, r, inv_r);
                    grad_c[l] += g;
                    div_r[l] += dv;
                },
            );
            for_each_lane_neighbour(
                grid,
                nb.boundary,
                pos,
                i0,
                len,
                walls,
                s2,
                |l, w, x_iw, _, r, inv_r| {
                    if W::DUMMY {
                        let (g, dv) = terms(boundary.mass[w] / boundary.rho[w], x_iw, r, inv_r);
                        grad_c[l] += g;
                        div_r[l] += dv;
                    } else {
                        normal[l] += boundary.normal[w] * k.w(r);
                    }
                },
            );
            for (l, d) in d.iter_mut().enumerate() {
                *d = done(i0 + l, grad_c[l], div_r[l], normal[l]);
            }
        });
        return;
    }
    out.par_iter_mut().enumerate().for_each(|(i, d)| {
        let (mut grad_c, mut div_r, mut normal) = (Vec2::zeros(), 0.0, Vec2::zeros());
        for_each_fluid_neighbour(nb, pos, i, s2, |j, x_ij, _, r, inv_r| {
            let (g, dv) = terms(mass[j] / rho[j], x_ij, r, inv_r);
            grad_c += g;
            div_r += dv;
        });
        for_each_wall_neighbour(nb, &boundary.pos, pos[i], s2, |w, x_iw, _, r, inv_r| {
            if W::DUMMY {
                let (g, dv) = terms(boundary.mass[w] / boundary.rho[w], x_iw, r, inv_r);
                grad_c += g;
                div_r += dv;
            } else {
                normal += boundary.normal[w] * k.w(r);
            }
        });
        *d = done(i, grad_c, div_r, normal);
    });
}
