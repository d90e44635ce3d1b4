//! The density and what follows from it at each particle: summation density (Eq. 27), and
//! the pressure from the equation of state (Eqs. 37–38), the volume `m/ρ` and `σ/ρ²`
//! (Eq. 35) that the pair passes read.

use crate::equations::eos::{Eos, tait7};
use crate::equations::momentum::stress_over_rho2;
use crate::equations::summation::summation_term;
use crate::kernel::Kernel;
use crate::neighbors::iter::{Neighbours, for_each_fluid_neighbour, for_each_wall_neighbour};
use crate::particles::Boundary;
use crate::particles::{Fluid, cheap_part};
use crate::scheme::forms::WallModel;
use rayon::prelude::*;

/// Summation density (Eq. 27), self included. On dummy walls (`W::DUMMY`) the wall's
/// particles fill the support the fluid lacks at a face, as they do in every other sum:
/// without them a particle at a face has about half its neighbours, its density reads low,
/// and its pressure draws it into the wall. Each counts with the fluid particle's own mass
/// (`ρ_i = m_i Σ_j W_ij` there, Adami, Hu & Adams 2012), so a wall lattice of another
/// spacing or density does not change the fluid's; a massless surface particle is left
/// out ([`Boundary::has_volume`]).
pub fn summation_density<K: Kernel, W: WallModel>(
    k: K,
    nb: Neighbours<'_>,
    fluid: &mut Fluid,
    boundary: &Boundary,
) {
    let s2 = k.support() * k.support();
    let (pos, mass) = (&fluid.pos, &fluid.mass);
    fluid.rho.par_iter_mut().enumerate().for_each(|(i, rho)| {
        let mut sum = summation_term(mass[i], k.w(0.0));
        for_each_fluid_neighbour(nb, pos, i, s2, |j, _, _, r, _| {
            sum += summation_term(mass[j], k.w(r))
        });
        if W::DUMMY {
            let m_i = mass[i];
            for_each_wall_neighbour(nb, &boundary.pos, pos[i], s2, |w, _, _, r, _| {
                let m = if boundary.has_volume(w) { m_i } else { 0.0 };
                sum += summation_term(m, k.w(r));
            });
        }
        *rho = sum;
    });
}

/// The pressure of every particle, from the equation of state.
pub fn update_pressure(eos: &Eos, fluid: &mut Fluid) {
    let rho = &fluid.rho;
    fluid
        .pressure
        .par_iter_mut()
        .zip(rho.par_iter())
        .with_min_len(cheap_part(rho.len()))
        .for_each(|(p, &r)| *p = eos.pressure(r));
}

/// The pressure of every particle from the equation of state, its volume `m_i/ρ_i` (once
/// per evaluation rather than once per pair) and its `σ_i/ρ_i²` from the new pressure and
/// the τ of the last evaluation (Eq. 35), in one parallel loop: what the fused passes read.
/// A scheme whose forces come after the strain pass refreshes σ with the new τ
/// ([`update_stress`]) before them.
pub fn update_pressure_volume_and_stress(
    eos: &Eos,
    fluid: &mut Fluid,
    volume: &mut Vec<f64>,
    sigma: &mut Vec<[f64; 3]>,
) {
    // The default equation of state matched here, once, so that the loop has no branch
    // and vectorises.
    match eos.tait7_constants() {
        Some((rho0, b)) => pressure_volume_and_stress(fluid, volume, sigma, |r| tait7(r, rho0, b)),
        None => pressure_volume_and_stress(fluid, volume, sigma, |r| eos.pressure(r)),
    }
}

/// [`update_pressure_volume_and_stress`] with the pressure `p_of(ρ)`: plain loops over
/// zipped slices, a part each.
fn pressure_volume_and_stress(
    fluid: &mut Fluid,
    volume: &mut Vec<f64>,
    sigma: &mut Vec<[f64; 3]>,
    p_of: impl Fn(f64) -> f64 + Sync,
) {
    let n = fluid.len();
    volume.resize(n, 0.0);
    sigma.resize(n, [0.0; 3]);
    let (m, rho, tau) = (&fluid.mass[..n], &fluid.rho[..n], &fluid.tau[..n]);
    let part = cheap_part(n);
    fluid.pressure[..n]
        .par_chunks_mut(part)
        .zip(volume.par_chunks_mut(part).zip(sigma.par_chunks_mut(part)))
        .zip(
            rho.par_chunks(part)
                .zip(m.par_chunks(part))
                .zip(tau.par_chunks(part)),
        )
        .for_each(|((p, (v, sg)), ((rho, m), tau))| {
            let outs = p.iter_mut().zip(v.iter_mut().zip(sg.iter_mut()));
            for ((p, (v, sg)), ((&r, &m), &t)) in outs.zip(rho.iter().zip(m).zip(tau)) {
                *p = p_of(r);
                *v = m / r;
                *sg = stress_over_rho2(*p, t, r);
            }
        });
}

/// Tensile instability control (Sun, Colagrossi, Marrone, Antuono & Zhang 2018): the
/// `σ_i/ρ_i²` particle `i` uses for itself in its own pair terms, with `|p_i|` for `p_i`.
/// Under tension (`p_i < 0`) the pressure term `-(p_i/ρ_i² + p_j/ρ_j²)` becomes
/// `-(p_j/ρ_j² - p_i/ρ_i²)`: a uniform tension exerts no force, so it can no longer draw
/// particles together into the pairs of the tensile instability (nor into a wall whose
/// dummy particles carry the same tension). As a neighbour, `i` keeps its signed stress
/// (`sigma`). The pair forces are then not antisymmetric where `p < 0`: momentum is
/// conserved only where the pressure is positive.
pub fn own_stress(fluid: &Fluid, sigma: &[[f64; 3]], own: &mut Vec<[f64; 3]>) {
    own.resize(sigma.len(), [0.0; 3]);
    let (p, rho) = (&fluid.pressure, &fluid.rho);
    own.par_iter_mut()
        .enumerate()
        .with_min_len(cheap_part(rho.len()))
        .for_each(|(i, o)| {
            let s = sigma[i];
            // (τ - |p|)/ρ² = (τ - p)/ρ² - (|p| - p)/ρ².
            let d = (p[i].abs() - p[i]) / (rho[i] * rho[i]);
            *o = [s[0] - d, s[1] - d, s[2]];
        });
}

/// `σ_i/ρ_i²` of every particle, from its pressure and viscous stress (Eq. 35).
pub fn update_stress(fluid: &Fluid, sigma: &mut Vec<[f64; 3]>) {
    sigma.resize(fluid.len(), [0.0; 3]);
    let (p, rho, tau) = (&fluid.pressure, &fluid.rho, &fluid.tau);
    sigma
        .par_iter_mut()
        .enumerate()
        .with_min_len(cheap_part(rho.len()))
        .for_each(|(i, sg)| *sg = stress_over_rho2(p[i], tau[i], rho[i]));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::equations::eos::EosKind;
    use crate::math::Vec2;

    /// The pressure, volume and stress loop against the pressure and stress loops and
    /// `m/ρ`: the same bits, over more than one part of a cheap loop, for Tait with γ = 7
    /// (the loop's own inline form) and the forms it leaves to [`Eos::pressure`].
    #[test]
    fn pressure_volume_and_stress_match_their_own_loops() {
        for eos in [
            Eos::new(EosKind::Tait, 1000.0, 62.6, 7.0),
            Eos::new(EosKind::Tait, 1000.0, 62.6, 7.5),
            Eos::new(EosKind::Morris, 1000.0, 62.6, 7.0),
        ] {
            pressure_volume_and_stress_match(eos);
        }
    }

    fn pressure_volume_and_stress_match(eos: Eos) {
        let mut f = Fluid::default();
        for i in 0..10_000 {
            let s = i as f64;
            let rho = 1000.0 + 10.0 * (0.07 * s).sin();
            f.push(Vec2::new(s, 0.0), Vec2::zeros(), rho, 0.5 + 1e-4 * s);
            f.tau[i] = [(0.1 * s).sin(), (0.2 * s).cos(), 1e-3 * s];
        }
        let mut g = f.clone();
        let mut sig_a = Vec::new();
        update_pressure(&eos, &mut f);
        update_stress(&f, &mut sig_a);
        let vol_a: Vec<f64> = f.mass.iter().zip(&f.rho).map(|(m, r)| m / r).collect();
        let (mut vol_b, mut sig_b) = (Vec::new(), Vec::new());
        update_pressure_volume_and_stress(&eos, &mut g, &mut vol_b, &mut sig_b);
        assert_eq!(f.pressure, g.pressure);
        assert_eq!(vol_a, vol_b);
        assert_eq!(sig_a, sig_b);
        if let Eos::Tait { .. } = eos {
            assert!(f.pressure.iter().any(|&p| p > 0.0) && f.pressure.iter().any(|&p| p < 0.0));
        }
        assert_eq!(
            sig_a[0],
            stress_over_rho2(f.pressure[0], f.tau[0], f.rho[0])
        );
    }
}
