//! The fluid's force on every boundary particle (Newton's third law for the walls' terms),
//! which the coupling sums into each body's force and torque.

use crate::boundary::dummy_terms::{FluidPoint, dummy_pair_acceleration};
use crate::kernel::Kernel;
use crate::math::{F8, LANES, V8, Vec2};
use crate::neighbors::iter::Neighbours;
use crate::neighbors::runs::for_each_run;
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
    out.resize(boundary.len(), Vec2::zeros());
    let pair = |kb: usize, i: usize, xi: Vec2| {
        reaction_pair::<K, V, W, KGC>(k, s, fluid, sigma, tau, boundary, kb, i, xi)
    };
    if !nb.grid.is_periodic() {
        let pair = |kb: usize, i: usize| pair(kb, i, fluid.pos[i]);
        return reactions_in_runs::<K, W>(k, s, nb, fluid, boundary, bodies_only, out, pair);
    }
    // Across periodic seams, particle by particle. Jobs of at most 64 particles: in cell
    // order a body's particles are a few short stretches between the walls' (which cost
    // nothing here), and rayon's halves alone left them to one thread; smaller jobs cost
    // more in their own overhead than they share (docs/performance.md).
    out.par_iter_mut()
        .enumerate()
        .with_max_len(64)
        .for_each(|(kb, r)| {
            if bodies_only && boundary.owners[boundary.owner[kb] as usize].kind != OwnerKind::Body {
                *r = Vec2::zeros();
                return;
            }
            let mut sum = Vec2::zeros();
            for (range, shift) in nb.grid.neighbour_ranges(nb.fluid, boundary.pos[kb]) {
                for i in range {
                    sum -= fluid.mass[i] * pair(kb, i, fluid.pos[i] - shift);
                }
            }
            *r = sum;
        });
}

/// The acceleration of the fluid particle `i` at `xi` (its image nearest `kb` across a
/// periodic seam) from the boundary particle `kb`. Both pair functions apply their own
/// cut-offs, exactly as in the force pass (which sees the same pair), so every pair seen
/// there is seen here. Inlined into the gathers' loops: a call a pair costs more than the
/// screen saves.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn reaction_pair<K: Kernel, V: ViscousForm, W: WallModel, const KGC: bool>(
    k: K,
    s: &Scheme,
    fluid: &Fluid,
    sigma: &[[f64; 3]],
    tau: &[[f64; 3]],
    boundary: &Boundary,
    kb: usize,
    i: usize,
    xi: Vec2,
) -> Vec2 {
    let x_ik = xi - boundary.pos[kb];
    if W::DUMMY {
        // The kernel's cut-off first, before the fluid particle's fields are read (the pair
        // term is zero beyond it).
        if x_ik.norm_squared() >= k.support() * k.support() {
            return Vec2::zeros();
        }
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
            boundary.normal[kb],
            fluid.wall_strength.get(i).copied().unwrap_or(0.0),
            s.gravity - boundary.acc[kb],
        )
    }
}

/// [`boundary_reactions`] on a bounded grid: `R_k = -Σ_i m_i a(k, i)` for eight boundary
/// particles at a time, consecutive in cell order, over the fluid candidates of their runs'
/// merged cell blocks ([`crate::neighbors::runs`]). Most candidates of a boundary particle
/// are out of its reach; an `f32` distance in lanes, with a margin no rounding can cross,
/// screens each candidate for the eight at once, and the pair term of every lane the screen
/// passes is the `f64` one, `pair(k, i)` (zero out of reach). Each lane meets its own
/// neighbours in the order of its own 3 × 3 block (the merged blocks hold them row by row in
/// index order, as [`crate::neighbors::CellGrid::neighbour_ranges`] gives them), so the sums
/// are those of the particle-by-particle gather, to the bit.
#[allow(clippy::too_many_arguments)]
fn reactions_in_runs<K: Kernel, W: WallModel>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &Fluid,
    boundary: &Boundary,
    bodies_only: bool,
    out: &mut [Vec2],
    pair: impl Fn(usize, usize) -> Vec2 + Sync,
) {
    // The farthest a pair term reaches: the kernel's support on dummy walls; on repulsive
    // ones 2h normal to the wall and one boundary spacing along it.
    let reach2 = if W::DUMMY {
        k.support() * k.support()
    } else {
        s.wall.reach_squared()
    };
    let screen = F8::splat((reach2 * (1.0 + 1e-3)) as f32);
    let (pos, fpos, fmass) = (&boundary.pos[..], &fluid.pos[..], &fluid.mass[..]);
    out.par_chunks_mut(LANES).enumerate().for_each(|(c, r)| {
        let (i0, len) = (c * LANES, r.len());
        // The lanes whose reaction is wanted (with `bodies_only`, the bodies' particles).
        let wanted: [bool; LANES] = std::array::from_fn(|l| {
            l < len
                && (!bodies_only
                    || boundary.owners[boundary.owner[i0 + l] as usize].kind == OwnerKind::Body)
        });
        let mut sums = [Vec2::zeros(); LANES];
        if wanted.contains(&true) {
            let wanted_lanes =
                F8::from_array(wanted.map(|w| if w { f32::from_bits(u32::MAX) } else { 0.0 }));
            for_each_run!(nb.grid, pos, i0, len, |run| {
                let active = run.active & wanted_lanes;
                if active.any() {
                    for range in nb
                        .grid
                        .row_block_ranges(nb.fluid, run.row, run.first, run.last)
                    {
                        for (i, &pi) in range.clone().zip(&fpos[range]) {
                            let xi = pi - run.origin;
                            let x_ik = V8::splat(xi.x as f32, xi.y as f32) - run.x;
                            let mut lanes = (x_ik.dot(x_ik).simd_lt(screen) & active).to_bitmask();
                            while lanes != 0 {
                                let l = lanes.trailing_zeros() as usize;
                                lanes &= lanes - 1;
                                sums[l] -= fmass[i] * pair(i0 + l, i);
                            }
                        }
                    }
                }
            });
        }
        r.copy_from_slice(&sums[..len]);
    });
}
