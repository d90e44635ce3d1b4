//! The particle-shifting pass: the concentration gradient and the divergence of position
//! of every particle, from which [`crate::corrections::shifting`] makes its shift: a pass of
//! its own in `f64` ([`shifting_pass`]), or from the sums the mixed rate pass took in its
//! `f32` lanes ([`shifting_from_sums`]).

use crate::corrections::shifting::{concentration_terms, off_the_wall};
use crate::kernel::Kernel;
use crate::math::{Vec2, Xy};
use crate::neighbors::iter::{Neighbours, for_each_fluid_neighbour, for_each_wall_neighbour};
use crate::particles::{Boundary, Fluid, cheap_part};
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
            let x_ij = Xy::from(x_ij);
            let grad = x_ij.scale(k.grad_factor(r, inv_r));
            let (g, dv) = concentration_terms(mass[j] / rho[j], x_ij, grad, k.w(r) * inv_w_dx);
            grad_c += Vec2::from(g);
            div_r += dv;
        });
        *d = with_walls::<K, W>(k, nb, boundary, pos[i], inv_w_dx, grad_c, div_r, |g, dv| {
            shift(i, g, dv)
        });
    });
}

/// A particle's concentration sums over its fluid neighbours, `∇C_i` and `∇·r_i` without
/// the walls' terms, summed in `f32` lanes by the mixed rate pass
/// ([`crate::passes::mixed`]) at the evaluation's positions; and whether a wall particle
/// is in the cell blocks of its chunk of eight (if not, the walls add nothing).
#[derive(Debug, Clone, Copy, Default)]
pub struct FluidSums {
    /// The fluid's part of `∇C_i`.
    pub grad_c: [f32; 2],
    /// The fluid's part of `∇·r_i`.
    pub div_r: f32,
    /// Whether wall particles may be within reach.
    pub walls_near: bool,
}

/// [`shifting_pass`] from the fluid sums the mixed rate pass took at the last evaluation
/// (`sums`, one per particle, in its order), with the walls' terms added in `f64` where
/// walls are near. The positions are the evaluation's (the step's last drift came before
/// it); the volumes in the sums are the evaluation's, `m_j/ρ_j` at the predicted density,
/// which differs from the kicked one by `dt/2` times the change of `Dρ/Dt` over the step;
/// and each sum carries `f32`'s rounding, about 10⁻⁷ of its largest terms. Either moves a
/// particle by that fraction of its shift, itself of order `h U dt`.
#[allow(clippy::too_many_arguments)]
pub fn shifting_from_sums<K: Kernel, W: WallModel>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &Fluid,
    boundary: &Boundary,
    sums: &[FluidSums],
    out: &mut Vec<Vec2>,
    shift: impl Fn(usize, Vec2, f64) -> Vec2 + Sync,
) {
    let pos = &fluid.pos[..];
    assert_eq!(
        sums.len(),
        pos.len(),
        "the shift needs the last evaluation's sums"
    );
    let inv_w_dx = 1.0 / k.w(s.dx);
    out.resize(fluid.len(), Vec2::zeros());
    let part = cheap_part(out.len());
    (out.par_iter_mut().zip(sums).enumerate())
        .with_min_len(part)
        .for_each(|(i, (d, f))| {
            let g = Vec2::new(f64::from(f.grad_c[0]), f64::from(f.grad_c[1]));
            let dv = f64::from(f.div_r);
            *d = if f.walls_near {
                with_walls::<K, W>(k, nb, boundary, pos[i], inv_w_dx, g, dv, |g, dv| {
                    shift(i, g, dv)
                })
            } else {
                shift(i, g, dv)
            };
        });
}

/// The shift of the fluid particle at `x` from its fluid sums `grad_c` and `div_r`, with the
/// walls' part: dummy particles add their terms to the sums; near repulsive particles the
/// shift loses its component into the wall.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn with_walls<K: Kernel, W: WallModel>(
    k: K,
    nb: Neighbours<'_>,
    boundary: &Boundary,
    x: Vec2,
    inv_w_dx: f64,
    mut grad_c: Vec2,
    mut div_r: f64,
    shift: impl FnOnce(Vec2, f64) -> Vec2,
) -> Vec2 {
    let s2 = k.support() * k.support();
    if W::DUMMY {
        for_each_wall_neighbour(nb, &boundary.pos, x, s2, |w, x_iw, _, r, inv_r| {
            let vol = boundary.mass[w] / boundary.rho[w];
            let x_iw = Xy::from(x_iw);
            let grad = x_iw.scale(k.grad_factor(r, inv_r));
            let (g, dv) = concentration_terms(vol, x_iw, grad, k.w(r) * inv_w_dx);
            grad_c += Vec2::from(g);
            div_r += dv;
        });
        shift(grad_c, div_r)
    } else {
        let mut normal = Vec2::zeros();
        for_each_wall_neighbour(nb, &boundary.pos, x, s2, |w, _, _, r, _| {
            normal += boundary.normal[w] * k.w(r);
        });
        off_the_wall(shift(grad_c, div_r), normal)
    }
}
