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
//! and wall forces, which set the stability limit); the velocity-dependent viscous terms use
//! the predicted velocity, which keeps second order, except a lagged viscous stress
//! ([`crate::scheme::Scheme::lagged_stress`]: the last evaluation's, first order in `dt` on
//! a term the step resolves 10 to 10⁶ times over). See
//! [`crate::scheme::Scheme::time_step`] for the step limits.

use crate::math::Vec2;
use crate::particles::{CHEAP_MIN_LEN, Fluid};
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
    // Velocity, position and density in one parallel loop.
    let states = pos
        .par_iter_mut()
        .zip(vel.par_iter_mut().zip(vel_half.par_iter_mut()))
        .zip(rho.par_iter_mut().zip(rho_half.par_iter_mut()))
        .zip(acc.par_iter().zip(drho.par_iter()))
        .with_min_len(CHEAP_MIN_LEN);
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
            .with_min_len(CHEAP_MIN_LEN)
            .for_each(|((((x, v), r), a), xs)| step(x, v, r, a, *xs));
    }
    // Temperature (empty without the energy equation) is kicked like density.
    first_kick_scalar(&mut fluid.temp, &mut fluid.temp_half, &fluid.dtemp, half);
}

/// `q½ = q + half·dq`, then the prediction `q = q½ + half·dq`.
fn first_kick_scalar(q: &mut [f64], q_half: &mut [f64], dq: &[f64], half: f64) {
    q.par_iter_mut()
        .zip(q_half.par_iter_mut())
        .zip(dq.par_iter())
        .with_min_len(CHEAP_MIN_LEN)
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
        .with_min_len(CHEAP_MIN_LEN)
        .for_each(|((r, rh), d)| *r = *rh + half * d);
}

/// Step 4: second kick with the new rates; velocity and density in one parallel loop.
pub fn final_kick(fluid: &mut Fluid, dt: f64, kick_density: bool) {
    let half = 0.5 * dt;
    let Fluid {
        vel,
        vel_half,
        rho,
        rho_half,
        acc,
        drho,
        ..
    } = fluid;
    vel.par_iter_mut()
        .zip(rho.par_iter_mut())
        .zip(vel_half.par_iter().zip(rho_half.par_iter()))
        .zip(acc.par_iter().zip(drho.par_iter()))
        .with_min_len(CHEAP_MIN_LEN)
        .for_each(|(((v, r), (vh, rh)), (a, d))| {
            *v = *vh + half * a;
            if kick_density {
                *r = *rh + half * d;
            }
        });
    final_kick_scalar(&mut fluid.temp, &fluid.temp_half, &fluid.dtemp, half);
}
