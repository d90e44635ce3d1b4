//! Reordering the particles: [`Fluid::permute`] and [`Boundary::permute`] apply a
//! permutation (new index `k` holds old particle `perm[k]`) to every field at once, in
//! parallel gathers (`gather.rs`) that reuse their scratch buffers, so that no step
//! allocates.

use super::gather::{gather, permute_field, permute_three, permute_two};
use super::{Boundary, Fluid, cheap_part};
use crate::math::{Mat2, Vec2};

impl Fluid {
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
        // The drift's `δv` is read by the evaluation after it; `ã` is rewritten by it.
        permute_field(&mut self.transport_vel, perm, &mut scratch.vecs);
        if rates == Rates::Reorder {
            permute_field(&mut self.acc, perm, &mut scratch.vecs);
            permute_field(&mut self.xsph, perm, &mut scratch.vecs);
            permute_field(&mut self.transport_acc, perm, &mut scratch.vecs);
            permute_field(&mut self.pressure, perm, scalars);
            permute_field(&mut self.drho, perm, scalars);
            permute_field(&mut self.dtemp, perm, scalars);
        }
        if rates == Rates::Reorder {
            permute_field(&mut self.tau, perm, tensors);
        }
    }

    /// The id, position, velocity, density, half-step density, mass and viscous stress
    /// reordered in one parallel loop, where [`Rates::Reorder`] takes three (each loop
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

/// Reusable buffers for [`Boundary::permute`].
#[derive(Debug, Clone, Default)]
pub(super) struct BoundaryScratch {
    vecs: Vec<Vec2>,
    scalars: Vec<f64>,
    u32s: Vec<u32>,
}

impl Boundary {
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
