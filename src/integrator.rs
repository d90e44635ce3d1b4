//! Second-order time integration: kick–drift–kick leapfrog (velocity Verlet) with one rate
//! evaluation per step, density kicked like velocity.
//!
//! With rates `a_n, Dρ_n, ξ_n` (XSPH) from the previous evaluation:
//! 1. `v½ = v_n + dt/2 a_n`, `ρ½ = ρ_n + dt/2 Dρ_n`;
//! 2. `x_{n+1} = x_n + dt (v½ + ξ_n)`;
//! 3. evaluate at `x_{n+1}` with the predicted `v* = v½ + dt/2 a_n`, `ρ* = ρ½ + dt/2 Dρ_n`;
//! 4. `v_{n+1} = v½ + dt/2 a_{n+1}`, `ρ_{n+1} = ρ½ + dt/2 Dρ_{n+1}`.
//!
//! The scheme is time-reversible and symplectic for position-dependent forces (the pressure
//! and wall forces); the velocity-dependent viscous terms use the predicted velocity, which
//! keeps second order, except a lagged viscous stress
//! ([`crate::scheme::Scheme::lagged_stress`]: the last evaluation's, first order in `dt` on
//! a term the step resolves 10 to 10⁶ times over). See
//! [`crate::scheme::Scheme::time_step`] for the step limits.
//!
//! With a continuity density, though, the pressure waves couple two kicked quantities,
//! `ρ` and `v`, each kicked with a rate evaluated at the other's prediction: for a wave
//! of frequency ω that amplifies the wave by about `1 + (ω dt)⁴/4` a step, and the
//! shortest waves of the lattice grow fast near `ω dt ≈ 0.8`. The cases' artificial
//! viscosity and density diffusion damp that at the default `cfl = 0.25`; the main job
//! diverges at 0.5.
//!
//! **Staggered** (`time.integrator = "staggered"`, continuity density only): the density
//! is advanced like a position instead, with the half-step velocity at the new positions,
//! before the forces are evaluated:
//! 1. `v½ = v_n + dt/2 a_n`; `x_{n+1} = x_n + dt v½`;
//! 2. `ρ_{n+1} = ρ_n + dt Dρ(x_{n+1}, v½, ρ_n)` (a pass for `Dρ` alone, [`advance_density`]);
//! 3. evaluate the forces at `x_{n+1}` with `ρ_{n+1}` and `v* = v½ + dt/2 a_n`;
//! 4. `v_{n+1} = v½ + dt/2 a_{n+1}`.
//!
//! For the linear pressure waves this is Störmer–Verlet in (ρ, v), neutrally stable for
//! `ω dt < 2`, so the step is bounded by the flow rather than by the scheme; its cost is the
//! density pass (`tests/integrator.rs`, docs/performance.md).

use crate::diagnostics::StepScan;
use crate::math::Vec2;
use crate::particles::{Fluid, cheap_part};
use rayon::prelude::*;

/// Steps 1–3: first kick, drift, prediction. `kick_density` is false for summation density.
pub fn kick_drift_predict(fluid: &mut Fluid, dt: f64, kick_density: bool) {
    let half = 0.5 * dt;
    let Fluid {
        pos,
        vel,
        vel_half,
        rho,
        rho_half,
        acc,
        drho,
        xsph,
        ..
    } = fluid;
    let part = cheap_part(pos.len());
    // Velocity, position and density in one parallel loop.
    let states = pos
        .par_iter_mut()
        .zip(vel.par_iter_mut().zip(vel_half.par_iter_mut()))
        .zip(rho.par_iter_mut().zip(rho_half.par_iter_mut()))
        .zip(acc.par_iter().zip(drho.par_iter()))
        .with_min_len(part);
    let step = |x: &mut Vec2,
                (v, vh): (&mut Vec2, &mut Vec2),
                (r, rh): (&mut f64, &mut f64),
                (a, d): (&Vec2, &f64),
                xs: Vec2| {
        *vh = *v + half * a;
        *x += dt * (*vh + xs);
        *v = *vh + half * a;
        if kick_density {
            *rh = *r + half * d;
            *r = *rh + half * d;
        }
    };
    // The XSPH corrections are stored only when XSPH is on.
    if xsph.is_empty() {
        states.for_each(|(((x, v), r), a)| step(x, v, r, a, Vec2::zeros()));
    } else {
        states
            .zip(xsph.par_iter())
            .with_min_len(part)
            .for_each(|((((x, v), r), a), xs)| step(x, v, r, a, *xs));
    }
    // The transport velocity's push (empty when it is off): `ṽ½ = v½ + dt/2 ã`.
    transport_drift(fluid, dt);
    // Temperature (empty without the energy equation) is kicked like density.
    first_kick_scalar(&mut fluid.temp, &mut fluid.temp_half, &fluid.dtemp, half);
}

/// The drift of the transport-velocity formulation beyond `v½`
/// ([`crate::equations::transport_velocity`]): `δv = dt/2 ã`, kept for the evaluation's
/// `A` term, and `x += dt δv`.
fn transport_drift(fluid: &mut Fluid, dt: f64) {
    let half = 0.5 * dt;
    let Fluid {
        pos,
        transport_acc,
        transport_vel,
        ..
    } = fluid;
    pos.par_iter_mut()
        .zip(transport_vel.par_iter_mut().zip(transport_acc.par_iter()))
        .with_min_len(cheap_part(transport_acc.len()))
        .for_each(|(x, (dv, a))| {
            *dv = half * a;
            *x += dt * *dv;
        });
}

/// `q½ = q + half·dq`, then the prediction `q = q½ + half·dq`.
fn first_kick_scalar(q: &mut [f64], q_half: &mut [f64], dq: &[f64], half: f64) {
    q.par_iter_mut()
        .zip(q_half.par_iter_mut())
        .zip(dq.par_iter())
        .with_min_len(cheap_part(dq.len()))
        .for_each(|((r, rh), d)| {
            *rh = *r + half * d;
            *r = *rh + half * d;
        });
}

/// `q = q½ + half·dq`.
fn final_kick_scalar(q: &mut [f64], q_half: &[f64], dq: &[f64], half: f64) {
    q.par_iter_mut()
        .zip(q_half.par_iter())
        .zip(dq.par_iter())
        .with_min_len(cheap_part(dq.len()))
        .for_each(|((r, rh), d)| *r = *rh + half * d);
}

/// The staggered integrator's density update `ρ = ρ + dt Dρ`, `Dρ` from the half-step
/// velocity at the new positions (see the module's doc).
pub fn advance_density(fluid: &mut Fluid, dt: f64) {
    let Fluid { rho, drho, .. } = fluid;
    rho.par_iter_mut()
        .zip(drho.par_iter())
        .with_min_len(cheap_part(drho.len()))
        .for_each(|(r, d)| *r += dt * d);
}

/// Step 4: second kick with the new rates, velocity and density in one parallel loop, which
/// also scans each particle as it is kicked, by the thread that kicks it: the result is
/// [`StepScan::of`] the kicked fluid (its temperature included), for the caller to use when
/// nothing changes the state before the next step.
pub fn final_kick(
    fluid: &mut Fluid,
    dt: f64,
    kick_density: bool,
    min: Vec2,
    max: Vec2,
) -> StepScan {
    let half = 0.5 * dt;
    let Fluid {
        pos,
        vel,
        vel_half,
        rho,
        rho_half,
        acc,
        drho,
        ..
    } = fluid;
    let part = cheap_part(pos.len());
    let mut scan = vel
        .par_chunks_mut(part)
        .zip(rho.par_chunks_mut(part))
        .zip(pos.par_chunks(part))
        .zip(vel_half.par_chunks(part).zip(rho_half.par_chunks(part)))
        .zip(acc.par_chunks(part).zip(drho.par_chunks(part)))
        .map(|((((v, r), x), (vh, rh)), (a, d))| {
            let mut s = StepScan::default();
            let kicked =
                (v.iter_mut().zip(r.iter_mut()).zip(x)).zip(vh.iter().zip(rh).zip(a.iter().zip(d)));
            for (((v, r), x), ((vh, rh), (a, d))) in kicked {
                *v = vh + half * a;
                if kick_density {
                    *r = rh + half * d;
                }
                s.add(*x, *v, *a, *r, min, max);
            }
            s
        })
        .reduce(StepScan::default, StepScan::merge);
    final_kick_scalar(&mut fluid.temp, &fluid.temp_half, &fluid.dtemp, half);
    let temp = &fluid.temp;
    scan.bad |= temp
        .par_iter()
        .with_min_len(cheap_part(temp.len()))
        .any(|t| !t.is_finite());
    scan
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 3000 particles (more than one part of a cheap loop) in the unit square with varied
    /// half-step states and rates; `change` alters one of them.
    fn fluid(change: impl Fn(&mut Fluid)) -> Fluid {
        let mut f = Fluid::default();
        for i in 0..3000 {
            let s = i as f64;
            let x = Vec2::new((i % 50) as f64 / 50.0, (i / 50) as f64 / 60.0);
            f.push(x, Vec2::zeros(), 1000.0, 1.0);
            f.vel_half[i] = Vec2::new((0.37 * s).sin(), (0.11 * s).cos());
            f.rho_half[i] = 1000.0 + (0.07 * s).sin();
            f.acc[i] = Vec2::new((0.13 * s).cos() * 20.0, -9.81 + (0.29 * s).sin());
            f.drho[i] = 50.0 * (0.05 * s).cos();
        }
        change(&mut f);
        f
    }

    /// The kick's scan against the scan of the kicked fluid, and the kicked state against
    /// step 4 of the module's scheme (`v = v½ + dt/2 a`, `ρ = ρ½ + dt/2 Dρ`), bit for bit,
    /// for continuity and summation density, on a sound, an escaped and a bad state, with
    /// and without temperature.
    #[test]
    fn final_kick_kicks_and_scans_the_kicked_state() {
        let (min, max, dt) = (Vec2::new(0.0, 0.0), Vec2::new(1.0, 1.0), 1e-3);
        let changes: [fn(&mut Fluid); 4] = [
            |_| {},
            |f| f.pos[2999].x = 1.5,
            |f| f.acc[1234].y = f64::NAN,
            |f| {
                f.set_temperature(vec![20.0; f.len()]);
                f.dtemp[17] = f64::INFINITY;
            },
        ];
        // Bits: a NaN state is compared too.
        let bits = |f: &Fluid| -> Vec<u64> {
            let v = f.vel.iter().flat_map(|v| [v.x.to_bits(), v.y.to_bits()]);
            v.chain(f.rho.iter().chain(&f.temp).map(|r| r.to_bits()))
                .collect()
        };
        for change in changes {
            for kick_density in [true, false] {
                let mut f = fluid(change);
                let scan = final_kick(&mut f, dt, kick_density, min, max);
                let mut exact = fluid(change);
                for i in 0..exact.len() {
                    exact.vel[i] = exact.vel_half[i] + 0.5 * dt * exact.acc[i];
                    if kick_density {
                        exact.rho[i] = exact.rho_half[i] + 0.5 * dt * exact.drho[i];
                    }
                }
                for i in 0..exact.temp.len() {
                    exact.temp[i] = exact.temp_half[i] + 0.5 * dt * exact.dtemp[i];
                }
                assert_eq!(bits(&f), bits(&exact));
                assert_eq!(scan, StepScan::of(&f, min, max));
                assert!(scan.max_speed2 > 0.0);
            }
        }
        // The changed states are seen.
        let kicked = |change: fn(&mut Fluid)| final_kick(&mut fluid(change), dt, true, min, max);
        assert!(kicked(|f| f.pos[2999].x = 1.5).escaped);
        assert!(kicked(|f| f.acc[1234].y = f64::NAN).bad);
        assert!(
            kicked(|f| {
                f.set_temperature(vec![20.0; f.len()]);
                f.dtemp[17] = f64::INFINITY;
            })
            .bad
        );
        assert!(!kicked(|_| {}).bad && !kicked(|_| {}).escaped);
    }
}
