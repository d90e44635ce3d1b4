//! The fluid's force on every boundary particle (Newton's third law for the walls' terms),
//! which the coupling sums into each body's force and torque.

use crate::boundary::dummy_terms::{FluidPoint, dummy_pair_acceleration};
use crate::kernel::Kernel;
use crate::math::Vec2;
use crate::neighbors::iter::Neighbours;
use crate::particles::{Boundary, Fluid, OwnerKind, correction};
use crate::scheme::Scheme;
use crate::scheme::forms::{ViscousForm, WallModel};
use rayon::prelude::*;

/// The fluid's force on every boundary particle, `R_k = -Σ_i m_i B_ik n_k` (Newton's third
/// law for Eqs. 40–42), gathered from the fluid neighbours of each boundary particle.
/// For dummy-particle walls the same pair term as in the force pass is used, so the
/// reaction is exact whichever wall model is chosen. `sigma` is each fluid particle's own
/// `σ_i/ρ_i²` (with tensile instability control, [`crate::passes::density::own_stress`]);
/// `lagged_tau` as in [`crate::passes::energy::energy_pass`]. With `bodies_only`, the particles of the walls (`OwnerKind::Wall`)
/// get zero: the coupling reads only the bodies' reactions (every body's, fixed, driven
/// or free), and the walls' particles are most of the boundary (the main job's tank).
#[allow(clippy::too_many_arguments)]
pub fn boundary_reactions<K: Kernel, V: ViscousForm, W: WallModel, const KGC: bool>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &Fluid,
    sigma: &[[f64; 3]],
    lagged_tau: Option<&[[f64; 3]]>,
    boundary: &Boundary,
    bodies_only: bool,
    out: &mut Vec<Vec2>,
) {
    let tau = lagged_tau.unwrap_or(&fluid.tau);
    let s2 = k.support() * k.support();
    out.resize(boundary.len(), Vec2::zeros());
    // Jobs of at most 64 particles: in cell order a body's particles are a few short
    // stretches between the walls' (which cost nothing here), and rayon's halves alone
    // left them to one thread; smaller jobs cost more in their own overhead than they
    // share (docs/performance.md).
    out.par_iter_mut()
        .enumerate()
        .with_max_len(64)
        .for_each(|(kb, r)| {
            if bodies_only && boundary.owners[boundary.owner[kb] as usize].kind != OwnerKind::Body {
                *r = Vec2::zeros();
                return;
            }
            let (xk, nk) = (boundary.pos[kb], boundary.normal[kb]);
            let mut sum = Vec2::zeros();
            for (range, shift) in nb.grid.neighbour_ranges(nb.fluid, xk) {
                for i in range {
                    // Both pair functions apply their own cut-offs, exactly as in the force
                    // pass (on dummy walls tested here first), so every pair seen there is
                    // seen here. `xi` is the image of the
                    // fluid particle nearest `k` (the force pass sees the same pair).
                    let xi = fluid.pos[i] - shift;
                    let x_ik = xi - xk;
                    // On dummy walls, the kernel's cut-off first, before the fluid particle's
                    // fields are read (the pair term is zero beyond it): most candidates are
                    // out of reach. (A repulsive particle reaches up to sqrt(4h² + dx²).)
                    if W::DUMMY && x_ik.norm_squared() >= s2 {
                        continue;
                    }
                    let a = if W::DUMMY {
                        let fi = FluidPoint {
                            x: xi,
                            v: fluid.vel[i],
                            rho: fluid.rho[i],
                            wall: 0.0,
                            l: correction(&fluid.grad_corr, i),
                            sigma: sigma[i],
                            tau: tau[i],
                        };
                        dummy_pair_acceleration::<K, V, KGC>(k, s, boundary, kb, &fi)
                    } else {
                        s.wall.acceleration(
                            x_ik,
                            nk,
                            fluid.wall_strength.get(i).copied().unwrap_or(0.0),
                            s.gravity - boundary.acc[kb],
                        )
                    };
                    sum -= fluid.mass[i] * a;
                }
            }
            *r = sum;
        });
}
