//! Particle storage, struct of arrays: one `Vec` per field, indexed by particle.
//!
//! Fluid particles are kept sorted by neighbour-grid cell (see [`crate::neighbors`]), so the
//! neighbours of a particle are a few contiguous index ranges; [`Fluid::permute`] applies a
//! new order to the state (and, unless they are about to be recomputed, to the rates) at
//! once. `id` keeps each particle's original number across reorders.

use crate::math::{Mat2, Vec2};

/// Fluid particles and their per-step rates.
#[derive(Debug, Clone, Default)]
pub struct Fluid {
    /// Original particle number (stable across reorders).
    pub id: Vec<u32>,
    /// Position (m).
    pub pos: Vec<Vec2>,
    /// Velocity at the current evaluation (m/s): full-step value between steps.
    pub vel: Vec<Vec2>,
    /// Velocity after the first half kick (scratch of the integrator).
    pub vel_half: Vec<Vec2>,
    /// Density (kg/m³): full-step value between steps.
    pub rho: Vec<f64>,
    /// Density after the first half kick (scratch of the integrator).
    pub rho_half: Vec<f64>,
    /// Mass per unit depth (kg/m); constant.
    pub mass: Vec<f64>,
    /// Pressure from the equation of state (Pa).
    pub pressure: Vec<f64>,
    /// Acceleration `dv/dt` (m/s²).
    pub acc: Vec<Vec2>,
    /// Density rate `dρ/dt` (kg/m³/s).
    pub drho: Vec<f64>,
    /// XSPH velocity correction `ṽ - v` (m/s), Eq. 39; empty when XSPH is off.
    pub xsph: Vec<Vec2>,
    /// Viscous (deviatoric) stress `τ = μ ε̇` as (xx, yy, xy) (Pa), Eq. 36.
    pub tau: Vec<[f64; 3]>,
    /// Randles–Libersky kernel-gradient correction matrix `L_i`; empty when the correction
    /// is off (read through [`correction`], which gives the identity then), which saves
    /// 64 bytes a particle with its reorder scratch.
    pub grad_corr: Vec<Mat2>,
    /// Temperature (°C or K, as the case gives it); empty without the energy equation.
    pub temp: Vec<f64>,
    /// Temperature after the first half kick (scratch of the integrator); empty without
    /// the energy equation.
    pub temp_half: Vec<f64>,
    /// Temperature rate `dT/dt = (dE/dt)/C_v` (Eqs. 31, 33); empty without the energy
    /// equation.
    pub dtemp: Vec<f64>,
}

impl Fluid {
    /// Number of particles.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// True when there are no particles.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Appends one particle at rest with the given density and mass.
    pub fn push(&mut self, pos: Vec2, vel: Vec2, rho: f64, mass: f64) {
        self.id.push(self.pos.len() as u32);
        self.pos.push(pos);
        self.vel.push(vel);
        self.vel_half.push(vel);
        self.rho.push(rho);
        self.rho_half.push(rho);
        self.mass.push(mass);
        self.pressure.push(0.0);
        self.acc.push(Vec2::zeros());
        self.drho.push(0.0);
        self.tau.push([0.0; 3]);
    }

    /// Reorders the fields so that new index `k` holds old particle `perm[k]`: the state
    /// always, the rates of the last evaluation (acceleration, density and temperature
    /// rates, XSPH correction, viscous stress, pressure) only with [`Rates::Reorder`] (the
    /// viscous stress also with [`Rates::StaleButStress`]).
    /// `scratch` is reused between calls so no step allocates; `lent` are scratch buffers
    /// of other types that their owners do not need meanwhile (36 bytes a particle not
    /// held twice).
    pub fn permute(
        &mut self,
        perm: &[u32],
        scratch: &mut PermuteScratch,
        lent: Lent<'_>,
        rates: Rates,
    ) {
        let Lent {
            u32s,
            scalars,
            tensors,
        } = lent;
        let vecs = &mut scratch.vecs;
        if rates == Rates::Reorder {
            // The state every fluid has in three parallel loops, not seven (each wakes and
            // joins the workers): as few as one scratch buffer a type allows.
            permute_three(
                perm,
                (&mut self.id, u32s),
                (&mut self.pos, vecs),
                (&mut self.rho, scalars),
            );
            permute_two(perm, (&mut self.vel, vecs), (&mut self.rho_half, scalars));
            permute_two(perm, (&mut self.vel_half, vecs), (&mut self.mass, scalars));
        } else {
            // The rates are dead until the evaluation rewrites them: their buffers are
            // scratch too, and the state goes in two parallel loops.
            self.permute_state_with_dead_rates(perm, u32s, vecs, scalars, tensors);
            permute_field(&mut self.vel_half, perm, vecs);
        }
        permute_field(&mut self.grad_corr, perm, &mut scratch.mats);
        permute_field(&mut self.temp, perm, scalars);
        permute_field(&mut self.temp_half, perm, scalars);
        if rates == Rates::Reorder {
            permute_field(&mut self.acc, perm, &mut scratch.vecs);
            permute_field(&mut self.xsph, perm, &mut scratch.vecs);
            permute_field(&mut self.pressure, perm, scalars);
            permute_field(&mut self.drho, perm, scalars);
            permute_field(&mut self.dtemp, perm, scalars);
        }
        if rates == Rates::Reorder {
            permute_field(&mut self.tau, perm, tensors);
        }
    }

    /// The id, position, velocity, density, half-step density, mass and viscous stress
    /// reordered in one parallel loop, where [`Fluid::permute`] took three (each loop
    /// costs a join of the workers, a few µs: as much as its work at 1.7 k particles). The
    /// scratch of the velocity and of the densities and mass comes from the rates that the
    /// evaluation after a [`Rates::Stale`] or [`Rates::StaleButStress`] reorder rewrites
    /// before it reads them (the acceleration, the pressure, dρ/dt), which are left
    /// holding the old state's arrays. The viscous stress is reordered in both modes: it
    /// is read first with `StaleButStress`, and costs the same as its scratch would idle.
    fn permute_state_with_dead_rates(
        &mut self,
        perm: &[u32],
        u32s: &mut Vec<u32>,
        vecs: &mut Vec<Vec2>,
        scalars: &mut Vec<f64>,
        tensors: &mut Vec<[f64; 3]>,
    ) {
        use rayon::prelude::*;
        let Fluid {
            id,
            pos,
            vel,
            rho,
            rho_half,
            mass,
            tau,
            acc,
            pressure,
            drho,
            ..
        } = self;
        if pos.is_empty() {
            return; // no particle: nothing to reorder
        }
        let n = perm.len();
        let (s_id, s_pos, s_vel) = (u32s, vecs, acc);
        let (s_rho, s_rho_half, s_mass, s_tau) = (scalars, pressure, drho, tensors);
        s_id.resize(n, 0);
        s_pos.resize(n, Vec2::zeros());
        s_vel.resize(n, Vec2::zeros());
        for s in [&mut *s_rho, &mut *s_rho_half, &mut *s_mass] {
            s.resize(n, 0.0);
        }
        s_tau.resize(n, [0.0; 3]);
        let (old_id, old_pos, old_vel) = (&*id, &*pos, &*vel);
        let (old_rho, old_rho_half, old_mass, old_tau) = (&*rho, &*rho_half, &*mass, &*tau);
        let part = cheap_part(n);
        perm.par_chunks(part)
            .zip(s_id.par_chunks_mut(part))
            .zip(s_pos.par_chunks_mut(part).zip(s_vel.par_chunks_mut(part)))
            .zip(
                s_rho
                    .par_chunks_mut(part)
                    .zip(s_rho_half.par_chunks_mut(part)),
            )
            .zip(s_mass.par_chunks_mut(part).zip(s_tau.par_chunks_mut(part)))
            .for_each(
                |((((p, o_id), (o_pos, o_vel)), (o_rho, o_rho_half)), (o_mass, o_tau))| {
                    gather(o_id, old_id, p);
                    gather(o_pos, old_pos, p);
                    gather(o_vel, old_vel, p);
                    gather(o_rho, old_rho, p);
                    gather(o_rho_half, old_rho_half, p);
                    gather(o_mass, old_mass, p);
                    gather(o_tau, old_tau, p);
                },
            );
        std::mem::swap(id, s_id);
        std::mem::swap(pos, s_pos);
        std::mem::swap(vel, s_vel);
        std::mem::swap(rho, s_rho);
        std::mem::swap(rho_half, s_rho_half);
        std::mem::swap(mass, s_mass);
        std::mem::swap(tau, s_tau);
        // The dead rates now hold the old arrays: cut to the fluid's length after a
        // removal (cutting writes nothing).
        s_vel.truncate(n);
        s_rho_half.truncate(n);
        s_mass.truncate(n);
    }

    /// Switches the XSPH correction on (zero until the first rate pass).
    pub fn enable_xsph(&mut self) {
        self.xsph = vec![Vec2::zeros(); self.len()];
    }

    /// Switches the kernel-gradient correction on (`L_i = 1` until the first refresh).
    pub fn enable_gradient_correction(&mut self) {
        self.grad_corr = vec![Mat2::identity(); self.len()];
    }

    /// Switches the energy equation on, with the initial temperature of every particle.
    pub fn set_temperature(&mut self, temp: Vec<f64>) {
        assert_eq!(temp.len(), self.len());
        self.temp_half = temp.clone();
        self.dtemp = vec![0.0; temp.len()];
        self.temp = temp;
    }

    /// Approximate bytes of memory held per fluid particle (fields above plus grid and
    /// scratch), used to refuse runs that cannot fit in memory: the fields always stored,
    /// the stress and volume scratch, the cell and permutation indices and the reorder
    /// scratch, plus the fields of the options that are on (energy: three f64; the
    /// kernel-gradient correction: its matrix and reorder scratch; XSPH: a vector).
    pub fn bytes_per_particle(energy: bool, gradient_correction: bool, xsph: bool) -> usize {
        // Fields, stress and volume buffers, the cell and permutation indices, the reorder's
        // own vector scratch (u32s, scalars and tensors are lent), and at most one of the
        // neighbour masks (12 B, two-pass schemes) and the lagged stress kept for dummy
        // walls (24 B).
        let always = (4 + 4 * 16 + 6 * 8 + 24) + (24 + 8) + (4 + 4) + 16 + 24;
        always
            + usize::from(energy) * 24
            + usize::from(gradient_correction) * 64
            + usize::from(xsph) * 16
    }
}

/// The most particles one rayon job of a cheap element-wise loop gets (a kick, a reorder,
/// the pressures, the step's scan: a few ns a particle), so that a large fluid's loops
/// still balance between the threads.
pub const CHEAP_MAX_PART: usize = 4096;

/// The fewest: waking the second worker and joining it costs a few µs, more than such a
/// loop over a few hundred particles.
const CHEAP_MIN_PART: usize = 512;

/// The part length of a cheap element-wise loop over `n` particles: `n` split evenly over
/// the threads, within [`CHEAP_MIN_PART`, `CHEAP_MAX_PART`]. A small fluid (1682 particles
/// on two threads) splits in two halves, the halves the pair passes share out: each core
/// then writes the particles it reads in the passes, which stay in its own cache. Kept on
/// one thread, the loops ran 1.5–2.5 × slower on two threads than on one, fetching the
/// other core's half. The result of an element-wise loop does not depend on its split.
pub fn cheap_part(n: usize) -> usize {
    n.div_ceil(rayon::current_num_threads())
        .clamp(CHEAP_MIN_PART, CHEAP_MAX_PART)
}

/// `L_i` of particle `i`: the identity when the kernel-gradient correction is off.
#[inline(always)]
pub fn correction(grad_corr: &[Mat2], i: usize) -> Mat2 {
    grad_corr.get(i).copied().unwrap_or_else(Mat2::identity)
}

/// Reusable buffers for [`Fluid::permute`] (the u32, scalar and tensor scratch are lent by
/// the caller: see [`Lent`]).
#[derive(Debug, Default)]
pub struct PermuteScratch {
    vecs: Vec<Vec2>,
    mats: Vec<Mat2>,
}

/// Scratch that [`Fluid::permute`] borrows from buffers whose contents are dead meanwhile:
/// the simulation lends the cell index's per-particle cells (refilled by the next sort) and
/// its per-evaluation volume and stress buffers (rebuilt by the next evaluation).
pub struct Lent<'a> {
    /// u32 scratch.
    pub u32s: &'a mut Vec<u32>,
    /// f64 scratch.
    pub scalars: &'a mut Vec<f64>,
    /// `[f64; 3]` scratch.
    pub tensors: &'a mut Vec<[f64; 3]>,
}

/// What [`Fluid::permute`] does with the rates of the last evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rates {
    /// Reorder them with the state: they are read before the next evaluation (the next
    /// step's first kick, output).
    Reorder,
    /// Leave them in the old order: the reorder is the start of an evaluation, which
    /// overwrites every one of them before reading it (saves a third of the reorder).
    Stale,
    /// As `Stale`, but reorder the viscous stress: the evaluation reads it before it
    /// overwrites it (a lagged stress, see `Scheme::lagged_stress`).
    StaleButStress,
}

/// Reorders one field; an empty field (an equation that is off) stays empty. In parallel
/// (a gather: each new slot reads its old one), so the reorder is not a serial part of
/// every step.
fn permute_field<T: Copy + Send + Sync>(field: &mut Vec<T>, perm: &[u32], scratch: &mut Vec<T>) {
    use rayon::prelude::*;
    if field.is_empty() {
        return;
    }
    // A plain gather loop a block: `par_extend` went through rayon's collect consumer,
    // ~12 instructions an element. The scratch is the field swapped out by the last call
    // of its type (or a lent buffer), so after the first step it has at least the length,
    // and `resize` writes nothing (cutting it, after a removal, writes nothing either).
    scratch.resize(perm.len(), field[0]);
    let old = &*field;
    let part = cheap_part(perm.len());
    scratch
        .par_chunks_mut(part)
        .zip(perm.par_chunks(part))
        .for_each(|(out, perm)| gather(out, old, perm));
    std::mem::swap(field, scratch);
}

/// One part of a reorder: `out[k] = old[perm[k]]`. Every reorder loop calls it, a field
/// after another within its part.
#[inline(always)]
fn gather<T: Copy>(out: &mut [T], old: &[T], perm: &[u32]) {
    for (o, &p) in out.iter_mut().zip(perm) {
        *o = old[p as usize];
    }
}

/// Three fields of the same length reordered in one parallel loop, each with a scratch of
/// its own: [`permute_field`] three times with one join of the workers. At 1682 particles
/// on two threads the state's reorder in three loops instead of seven: −3 % of the step
/// (median of 21 interleaved pairs).
fn permute_three<A: Copy + Send + Sync, B: Copy + Send + Sync, C: Copy + Send + Sync>(
    perm: &[u32],
    (a, a_scratch): (&mut Vec<A>, &mut Vec<A>),
    (b, b_scratch): (&mut Vec<B>, &mut Vec<B>),
    (c, c_scratch): (&mut Vec<C>, &mut Vec<C>),
) {
    use rayon::prelude::*;
    if a.is_empty() {
        return; // no particle: nothing to reorder
    }
    let part = cheap_part(perm.len());
    a_scratch.resize(perm.len(), a[0]);
    b_scratch.resize(perm.len(), b[0]);
    c_scratch.resize(perm.len(), c[0]);
    let (old_a, old_b, old_c) = (&*a, &*b, &*c);
    perm.par_chunks(part)
        .zip(a_scratch.par_chunks_mut(part))
        .zip(
            b_scratch
                .par_chunks_mut(part)
                .zip(c_scratch.par_chunks_mut(part)),
        )
        .for_each(|((perm, out_a), (out_b, out_c))| {
            gather(out_a, old_a, perm);
            gather(out_b, old_b, perm);
            gather(out_c, old_c, perm);
        });
    std::mem::swap(a, a_scratch);
    std::mem::swap(b, b_scratch);
    std::mem::swap(c, c_scratch);
}

/// [`permute_three`] for two fields.
fn permute_two<A: Copy + Send + Sync, B: Copy + Send + Sync>(
    perm: &[u32],
    (a, a_scratch): (&mut Vec<A>, &mut Vec<A>),
    (b, b_scratch): (&mut Vec<B>, &mut Vec<B>),
) {
    use rayon::prelude::*;
    if a.is_empty() {
        return; // no particle: nothing to reorder
    }
    let part = cheap_part(perm.len());
    a_scratch.resize(perm.len(), a[0]);
    b_scratch.resize(perm.len(), b[0]);
    let (old_a, old_b) = (&*a, &*b);
    perm.par_chunks(part)
        .zip(
            a_scratch
                .par_chunks_mut(part)
                .zip(b_scratch.par_chunks_mut(part)),
        )
        .for_each(|(perm, (out_a, out_b))| {
            gather(out_a, old_a, perm);
            gather(out_b, old_b, perm);
        });
    std::mem::swap(a, a_scratch);
    std::mem::swap(b, b_scratch);
}

/// What a boundary particle belongs to.
#[derive(Debug, Clone, PartialEq)]
pub enum OwnerKind {
    /// A fixed wall of the case (`walls.<name>`).
    Wall,
    /// A rigid body (`bodies.<name>`), moved by the coupling.
    Body,
}

/// One wall or body that owns boundary particles.
#[derive(Debug, Clone)]
pub struct Owner {
    /// The name of the wall or body in the case file.
    pub name: String,
    /// Wall or body.
    pub kind: OwnerKind,
    /// Removed when the settling phase ends (a gate).
    pub settling_only: bool,
}

impl Boundary {
    /// Appends one particle.
    #[allow(clippy::too_many_arguments)]
    pub fn push(
        &mut self,
        owner: u32,
        pos: Vec2,
        normal: Vec2,
        local: Vec2,
        local_normal: Vec2,
        rho0: f64,
        mass: f64,
    ) {
        self.acc.push(Vec2::zeros());
        self.vel_ghost.push(Vec2::zeros());
        self.no_slip.push(0.0);
        self.temp.push(0.0);
        self.surface.push(pos);
        self.temp_ghost.push(0.0);
        self.thermal.push(0.0);
        self.pressure.push(0.0);
        self.rho.push(rho0);
        self.mass.push(mass);
        self.pos.push(pos);
        self.normal.push(normal);
        self.vel.push(Vec2::zeros());
        self.owner.push(owner);
        self.local.push(local);
        self.local_normal.push(local_normal);
    }
}

/// Boundary particles of walls and bodies: either one line of repulsive particles spaced
/// `Δp = dx/2` (Monaghan & Kos 1999, the paper's model) or a few layers of dummy particles
/// spaced `dx` inside the solid (Adami et al. 2012).
///
/// A boundary particle knows its owner, its outward (fluid-side) unit normal and its velocity,
/// so the same force loop serves fixed walls and moving bodies.
#[derive(Debug, Clone, Default)]
pub struct Boundary {
    /// Position (m).
    pub pos: Vec<Vec2>,
    /// Unit normal pointing into the fluid.
    pub normal: Vec<Vec2>,
    /// Velocity of the wall material at the particle (m/s).
    pub vel: Vec<Vec2>,
    /// Index into [`Boundary::owners`].
    pub owner: Vec<u32>,
    /// Position in the owner's frame (a body's frame; the world for walls).
    pub local: Vec<Vec2>,
    /// Normal in the owner's frame.
    pub local_normal: Vec<Vec2>,
    /// Acceleration of the wall material (m/s²), for the Adami pressure extrapolation.
    pub acc: Vec<Vec2>,
    /// Extrapolated pressure (Pa), dummy-particle walls only.
    pub pressure: Vec<f64>,
    /// Density from the extrapolated pressure (kg/m³), dummy-particle walls only.
    pub rho: Vec<f64>,
    /// Mass (kg/m), dummy-particle walls only (`ρ0 dx²`).
    pub mass: Vec<f64>,
    /// The velocity a no-slip dummy particle shows the viscous terms, `2 v_w - ṽ_w`, with
    /// `ṽ_w` the fluid velocity interpolated at it (Adami et al. 2012 Eqs. 22–23).
    pub vel_ghost: Vec<Vec2>,
    /// 1 on a no-slip wall, 0 on a free-slip one: the weight of the particle in the
    /// viscous sums (data, so the pair loops do not branch on the wall condition).
    pub no_slip: Vec<f64>,
    /// Wall temperature, where the wall's temperature is prescribed: the wall's field at
    /// the particle's `surface` point.
    pub temp: Vec<f64>,
    /// The point of the wall surface nearest the particle (fixed walls; the particle's own
    /// position for bodies), where a wall temperature field is evaluated.
    pub surface: Vec<Vec2>,
    /// The temperature a heated dummy particle shows the conduction sum, `2 T_w - T̃_w`,
    /// with `T̃_w` the fluid temperature interpolated at it: the mirror of the fluid across
    /// the surface, so that the wall temperature holds at the surface itself.
    pub temp_ghost: Vec<f64>,
    /// 1 where the wall's temperature is prescribed, 0 on an adiabatic wall: the weight of
    /// the particle in the conduction sum.
    pub thermal: Vec<f64>,
    /// Walls and bodies, in case-file order.
    pub owners: Vec<Owner>,
    /// Spacing `Δp` between boundary particles (m).
    pub spacing: f64,
    /// Reused buffers of [`Boundary::permute`].
    scratch: BoundaryScratch,
}

/// Reusable buffers for [`Boundary::permute`].
#[derive(Debug, Clone, Default)]
struct BoundaryScratch {
    vecs: Vec<Vec2>,
    scalars: Vec<f64>,
    u32s: Vec<u32>,
}

impl Boundary {
    /// Number of boundary particles.
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    /// True when there are no boundary particles.
    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Keeps only the particles whose owner satisfies `keep`.
    pub fn retain_owners(&mut self, keep: impl Fn(u32) -> bool) {
        let perm: Vec<u32> = (0..self.len() as u32)
            .filter(|&k| keep(self.owner[k as usize]))
            .collect();
        self.permute(&perm);
    }

    /// Reorders every per-particle field so that new index `k` holds old particle `perm[k]`
    /// (a shorter `perm` keeps only the particles it names).
    pub fn permute(&mut self, perm: &[u32]) {
        // Scratch buffers kept between calls: with bodies this runs every step.
        let mut scratch = std::mem::take(&mut self.scratch);
        let (v, f, o) = (&mut scratch.vecs, &mut scratch.scalars, &mut scratch.u32s);
        // Eight parallel loops, not sixteen (each joins the workers, a few µs: as much as
        // its work on a few thousand particles), as one scratch buffer a type allows.
        permute_three(
            perm,
            (&mut self.pos, v),
            (&mut self.no_slip, f),
            (&mut self.owner, o),
        );
        permute_two(perm, (&mut self.normal, v), (&mut self.temp, f));
        permute_two(perm, (&mut self.vel, v), (&mut self.temp_ghost, f));
        permute_two(perm, (&mut self.local, v), (&mut self.thermal, f));
        permute_two(perm, (&mut self.local_normal, v), (&mut self.pressure, f));
        permute_two(perm, (&mut self.acc, v), (&mut self.rho, f));
        permute_two(perm, (&mut self.vel_ghost, v), (&mut self.mass, f));
        permute_field(&mut self.surface, perm, v);
        self.scratch = scratch;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The boundary's grouped reorder against one `permute_field` a field: every one of
    /// its sixteen fields, each filled with values of its own.
    #[test]
    fn boundary_reorder_matches_one_loop_a_field() {
        let n = 2500;
        let mut b = Boundary::default();
        for i in 0..n {
            let s = i as f64;
            let v = |k: f64| Vec2::new(s + k, k - s);
            b.push(
                i as u32 % 7,
                v(0.1),
                v(0.2),
                v(0.3),
                v(0.4),
                1000.0 + s,
                2.0 + s,
            );
        }
        for i in 0..n {
            let s = i as f64;
            let v = |k: f64| Vec2::new(s * k, -k);
            (b.vel[i], b.acc[i], b.vel_ghost[i], b.surface[i]) = (v(1.5), v(2.5), v(3.5), v(4.5));
            (b.no_slip[i], b.temp[i], b.temp_ghost[i]) = (s + 0.5, s + 0.6, s + 0.7);
            (b.thermal[i], b.pressure[i]) = (s + 0.8, s + 0.9);
        }
        let perm: Vec<u32> = (0..n as u32).rev().collect();
        let mut grouped = b.clone();
        grouped.permute(&perm);
        let mut one = b.clone();
        let mut v = Vec::new();
        for field in [
            &mut one.pos,
            &mut one.normal,
            &mut one.vel,
            &mut one.local,
            &mut one.local_normal,
            &mut one.acc,
            &mut one.vel_ghost,
            &mut one.surface,
        ] {
            permute_field(field, &perm, &mut v);
        }
        let mut f = Vec::new();
        for field in [
            &mut one.no_slip,
            &mut one.temp,
            &mut one.temp_ghost,
            &mut one.thermal,
            &mut one.pressure,
            &mut one.rho,
            &mut one.mass,
        ] {
            permute_field(field, &perm, &mut f);
        }
        permute_field(&mut one.owner, &perm, &mut Vec::new());
        assert_eq!((&grouped.pos, &grouped.normal), (&one.pos, &one.normal));
        assert_eq!((&grouped.vel, &grouped.local), (&one.vel, &one.local));
        assert_eq!(
            (&grouped.local_normal, &grouped.acc),
            (&one.local_normal, &one.acc)
        );
        assert_eq!(
            (&grouped.vel_ghost, &grouped.surface),
            (&one.vel_ghost, &one.surface)
        );
        assert_eq!((&grouped.no_slip, &grouped.temp), (&one.no_slip, &one.temp));
        assert_eq!(
            (&grouped.temp_ghost, &grouped.thermal),
            (&one.temp_ghost, &one.thermal)
        );
        assert_eq!((&grouped.pressure, &grouped.rho), (&one.pressure, &one.rho));
        assert_eq!((&grouped.mass, &grouped.owner), (&one.mass, &one.owner));
        assert_ne!(grouped.pos, b.pos, "the permutation moved nothing");
    }

    /// The state's merged reorder loops against one `permute_field` a field: the same
    /// fields, for a scrambled permutation over more than one part, a shorter one (a
    /// removal) and an empty fluid.
    #[test]
    fn merged_reorder_matches_one_loop_a_field() {
        let n = 3000;
        let mut f = Fluid::default();
        for i in 0..n {
            let s = i as f64;
            f.push(
                Vec2::new(s, -s),
                Vec2::new(0.5 * s, 2.0),
                1000.0 + s,
                1.0 + 1e-3 * s,
            );
            f.vel_half[i] = Vec2::new(-s, 0.25 * s);
            f.rho_half[i] = 999.0 - s;
        }
        // A scrambled permutation (an LCG shuffle), then one that keeps every other particle.
        let mut perm: Vec<u32> = (0..n as u32).collect();
        let mut x = 12345u64;
        for i in (1..n).rev() {
            x = x
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            perm.swap(i, (x >> 33) as usize % (i + 1));
        }
        let half: Vec<u32> = (0..n as u32).step_by(2).rev().collect();
        for (i, tau) in f.tau.iter_mut().enumerate() {
            let s = i as f64;
            *tau = [s, -2.0 * s, 0.5 * s];
        }
        // Each mode's merged loops (the rates' buffers as scratch, or not).
        let modes = [Rates::Stale, Rates::StaleButStress, Rates::Reorder];
        for (p, rates) in [perm, half, Vec::new()]
            .into_iter()
            .flat_map(|p| modes.map(|r| (p.clone(), r)))
        {
            let mut merged = f.clone();
            let (mut u, mut sc, mut t) = (Vec::new(), Vec::new(), Vec::new());
            let lent = Lent {
                u32s: &mut u,
                scalars: &mut sc,
                tensors: &mut t,
            };
            merged.permute(&p, &mut PermuteScratch::default(), lent, rates);
            let mut one = f.clone();
            let (mut v, mut s) = (Vec::new(), Vec::new());
            permute_field(&mut one.id, &p, &mut Vec::new());
            for field in [&mut one.pos, &mut one.vel, &mut one.vel_half] {
                permute_field(field, &p, &mut v);
            }
            for field in [&mut one.rho, &mut one.rho_half, &mut one.mass] {
                permute_field(field, &p, &mut s);
            }
            permute_field(&mut one.tau, &p, &mut Vec::new());
            assert_eq!(merged.id, one.id, "{rates:?}");
            assert_eq!(merged.id.len(), p.len());
            assert!(merged.id.iter().zip(&p).all(|(&id, &q)| id == q));
            assert_eq!((merged.pos, merged.vel), (one.pos, one.vel), "{rates:?}");
            assert_eq!(
                (merged.vel_half, merged.rho),
                (one.vel_half, one.rho),
                "{rates:?}"
            );
            assert_eq!(
                (merged.rho_half, merged.mass),
                (one.rho_half, one.mass),
                "{rates:?}"
            );
            if rates != Rates::Stale {
                assert_eq!(merged.tau, one.tau, "{rates:?}");
            }
            // Every field keeps the fluid's length, the dead rates' too.
            assert_eq!(merged.acc.len(), p.len(), "{rates:?}");
            assert_eq!(
                (merged.pressure.len(), merged.drho.len()),
                (p.len(), p.len())
            );
        }
        let mut empty = Fluid::default();
        for rates in [Rates::Stale, Rates::StaleButStress, Rates::Reorder] {
            let lent = Lent {
                u32s: &mut Vec::new(),
                scalars: &mut Vec::new(),
                tensors: &mut Vec::new(),
            };
            empty.permute(&[], &mut PermuteScratch::default(), lent, rates);
            assert!(empty.is_empty());
        }
    }
}
