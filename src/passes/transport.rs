//! The transport-velocity pass: the background-pressure push `ã` of every particle and the
//! momentum equation's `A` term ([`crate::equations::transport_velocity`]), after the
//! forces of an evaluation.

use crate::equations::anti_clumping::anti_clumping_factor;
use crate::equations::transport_velocity::{artificial_stress_term, background_term};
use crate::kernel::Kernel;
use crate::math::Vec2;
use crate::neighbors::iter::{Neighbours, for_each_fluid_neighbour, for_each_wall_neighbour};
use crate::particles::{Boundary, Fluid};
use crate::scheme::TransportPlan;
use crate::scheme::forms::WallModel;
use rayon::prelude::*;

/// Writes `ã_i` of background pressure `p_b` (with the anti-clumping factor of lattice
/// spacing `dx`) into `fluid.transport_acc` and adds the `A`
/// term, from the drift's `δv`, to `fluid.acc`. `volume` holds `m_j/ρ_j` of every fluid
/// particle. Dummy particles count in `ã` with their own volume; repulsive boundary
/// particles are not part of the fluid's support and do not.
///
/// `CLUMP`: whether the factor is on (`R > 0`), resolved once so that the paper's push
/// (`R = 0`) evaluates no kernel value for it per pair.
pub fn transport_pass<K: Kernel, W: WallModel, const CLUMP: bool>(
    k: K,
    plan: TransportPlan,
    dx: f64,
    nb: Neighbours<'_>,
    fluid: &mut Fluid,
    volume: &[f64],
    boundary: &Boundary,
) {
    let s2 = k.support() * k.support();
    let (p_b, r_ac) = (plan.background_pressure, plan.anti_clumping);
    let inv_w_dx = 1.0 / k.w(dx);
    let clumping = |r: f64| {
        if CLUMP {
            anti_clumping_factor(r_ac, k.w(r) * inv_w_dx)
        } else {
            1.0
        }
    };
    let Fluid {
        pos,
        vel,
        rho,
        mass,
        acc,
        transport_acc,
        transport_vel,
        ..
    } = fluid;
    let (pos, vel, rho, mass, dv) = (&*pos, &*vel, &*rho, &*mass, &*transport_vel);
    transport_acc
        .par_iter_mut()
        .zip(acc.par_iter_mut())
        .enumerate()
        .for_each(|(i, (push, a))| {
            let (vol_i, inv_m) = (volume[i], 1.0 / mass[i]);
            let own = (rho[i], vel[i], dv[i]);
            let (mut b, mut stress) = (Vec2::zeros(), Vec2::zeros());
            for_each_fluid_neighbour(nb, pos, i, s2, |j, x_ij, _, r, inv_r| {
                let grad = x_ij * k.grad_factor(r, inv_r);
                let vol_j = volume[j];
                b += background_term(p_b * inv_m, vol_i, vol_j, clumping(r), grad);
                let other = (rho[j], vel[j], dv[j]);
                stress += artificial_stress_term(inv_m, vol_i, vol_j, own, other, grad);
            });
            if W::DUMMY {
                for_each_wall_neighbour(nb, &boundary.pos, pos[i], s2, |w, x_iw, _, r, inv_r| {
                    // A massless surface particle would still count `V_i²` of `V_i² + V_j²`.
                    let (vol_i, vol_w) = if boundary.has_volume(w) {
                        (vol_i, boundary.mass[w] / boundary.rho[w])
                    } else {
                        (0.0, 0.0)
                    };
                    let grad = x_iw * k.grad_factor(r, inv_r);
                    b += background_term(p_b * inv_m, vol_i, vol_w, clumping(r), grad);
                });
            }
            *push = b;
            *a += stress;
        });
}
