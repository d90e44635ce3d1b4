//! The walls' acceleration of one fluid particle, for either wall model: the sum over the
//! boundary particles near it, shared by the scalar and the mixed-precision passes.

use crate::boundary::dummy_terms::{FluidPoint, dummy_pair_acceleration};
use crate::kernel::Kernel;
use crate::math::Vec2;
use crate::neighbors::iter::Neighbours;
use crate::particles::Boundary;
use crate::scheme::Scheme;
use crate::scheme::forms::{ViscousForm, WallModel};

/// `a` plus the acceleration of fluid particle `fi` due to every boundary particle near
/// it: dummy particles (`W = Dummy`) or repulsive ones (added to `a` one by one, so the
/// sum is the same wherever it is called from).
#[inline(always)]
pub(crate) fn add_wall_acceleration<K: Kernel, V: ViscousForm, W: WallModel, const KGC: bool>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    boundary: &Boundary,
    fi: &FluidPoint,
    mut a: Vec2,
) -> Vec2 {
    if !W::DUMMY {
        return add_repulsive_acceleration(s, nb, boundary, fi.x, fi.wall, a);
    }
    for (range, shift) in nb.grid.neighbour_ranges(nb.boundary, fi.x) {
        let fi = FluidPoint {
            x: fi.x + shift,
            ..*fi
        };
        for kb in range {
            a += dummy_pair_acceleration::<K, V, KGC>(k, s, boundary, kb, &fi);
        }
    }
    a
}

/// `a` plus the acceleration of a fluid particle at `x` with wall strength `strength`
/// ([`crate::passes::wall_strength`]) due to every repulsive boundary particle
/// near it, added one by one: the repulsive-wall sum of [`add_wall_acceleration`] (so of
/// the scalar and the mixed-precision passes alike).
#[inline(always)]
fn add_repulsive_acceleration(
    s: &Scheme,
    nb: Neighbours<'_>,
    boundary: &Boundary,
    x: Vec2,
    strength: f64,
    mut a: Vec2,
) -> Vec2 {
    for (range, shift) in nb.grid.neighbour_ranges(nb.boundary, x) {
        let x = x + shift;
        for kb in range {
            a += s.wall.acceleration(
                x - boundary.pos[kb],
                boundary.normal[kb],
                strength,
                s.gravity - boundary.acc[kb],
            );
        }
    }
    a
}

/// The repulsive walls' share of a fluid particle's continuity sum with the missing
/// support's pressure: the fluid that would stand beyond the wall, moving with it,
/// `-Σ_k (v_i - v_k)·χ(ψ_k) F(ξ_k) n_k`, so that a particle leaving the wall expands and
/// one pressed against it compresses, as next to fluid. Without it the density does not
/// see the wall, and the wall's push, which follows the particle's pressure, drives a
/// particle whose pressure rises into the fluid without its density falling. Zero with
/// the Monaghan–Kos force (its profile is zero).
#[inline(always)]
pub(crate) fn repulsive_divergence(
    s: &Scheme,
    nb: Neighbours<'_>,
    boundary: &Boundary,
    x: Vec2,
    v: Vec2,
) -> f64 {
    let mut div = 0.0;
    for (range, shift) in nb.grid.neighbour_ranges(nb.boundary, x) {
        let x = x + shift;
        for kb in range {
            let n = s
                .wall
                .profile_vector(x - boundary.pos[kb], boundary.normal[kb]);
            div -= (v - boundary.vel[kb]).dot(&n);
        }
    }
    div
}
