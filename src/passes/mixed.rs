//! The fused rate pass in mixed precision (`scheme.precision = "mixed"`): the fluid pair
//! terms of eight particles at a time, one per `f32` lane of an AVX register, summed in
//! `f32`. Everything else (the state, the integration, the walls' terms, the rigid bodies)
//! stays `f64`.
//!
//! The eight particles are eight consecutive ones in cell order ([`crate::neighbors::runs`]):
//! they share their candidate neighbours. Each candidate `j` is read once, broadcast to the
//! lanes, and its pair terms computed for all eight at once; a lane out of reach
//! (`r ≥ 2h`, `j` itself, or another run's lane) gets `1/r = 0`, which zeroes every term of
//! it (each is proportional to `∇W`), so there is no per-lane branch and no screening
//! pass; a candidate out of every lane's reach is skipped whole.
//!
//! What `f32` costs: positions enter relative to the run's first particle (so `x_ij` keeps
//! 24 bits over a few cells), densities in the diffusion term as `ρ - ρ0` (so their
//! difference keeps its digits), and each rate has a rounding error of about 10⁻⁵ of the
//! largest pair terms it sums (the pressure terms, which cancel to `g`), orders below the
//! discretisation error the validation measures (docs/validation.md compares both
//! precisions). The normal viscous stress enters as part of `σ/ρ²`, beside the pressure,
//! so it carries the pressure's rounding: a flow whose viscous force is not far above
//! `ε P/ρ² m |∇W|` (ε = 6·10⁻⁸) should run in `double`. DualSPHysics computes in single
//! precision by default for the same reasons.
//!
//! Each chunk of eight writes only its own particles and reads its neighbours in index
//! order: the result is independent of the thread count, like every other pass.

use crate::boundary::dummy_terms::{FluidPoint, add_dummy_rates, add_dummy_terms};
use crate::boundary::wall_acceleration::{add_wall_acceleration, repulsive_divergence};
use crate::corrections::shifting::concentration_terms;
use crate::equations::continuity::{continuity_sum_from_velocity_gradient, continuity_term};
use crate::equations::momentum::momentum_pair;
use crate::equations::strain_rate::{add_velocity_gradient_term, viscous_stress};
use crate::kernel::Kernel;
use crate::math::{F8, LANES, Mat2, V8, Vec2, sqrt_and_recip};
use crate::neighbors::iter::Neighbours;
use crate::neighbors::runs::{for_each_run, gather};
use crate::particles::{Boundary, Fluid};
use crate::passes::shifting::FluidSums;
use crate::scheme::Scheme;
use crate::scheme::forms::{ViscousForm, WallModel};
use rayon::prelude::*;

/// The fused rate pass of [`crate::passes::rates::rate_pass`] (continuity with density
/// diffusion, the velocity gradient and `τ` when `STRAIN`, the momentum equation of form
/// `V` with the lagged stress `sigma` = `σ/ρ²`, artificial viscosity, gravity, and the
/// walls of model `W`) with the fluid pair terms in `f32` lanes; the walls' terms are the
/// `f64` ones of the scalar pass. The scheme must be one [`Scheme::mixed`] allows. It is
/// always fused: it records no neighbour masks. With `SHIFT` (particle shifting on) it
/// also sums each particle's concentration gradient over its fluid neighbours into `sums`
/// ([`FluidSums`]), from the same distances, volumes and kernel gradients: the shift after
/// the step then needs no neighbour pass of its own.
///
/// The staggered integrator ([`crate::integrator`]) splits the pass in two: without
/// `FORCES` it computes `dρ/dt` alone (continuity from the velocities as they are, density
/// diffusion, the walls' continuity terms) for the density update, leaving the
/// acceleration, `τ` and the sums as they were; without `DENSITY` the forces after it,
/// leaving `dρ/dt`. The leapfrog's pass has both.
#[allow(clippy::too_many_arguments)]
pub fn rate_pass_mixed<
    K: Kernel,
    V: ViscousForm,
    W: WallModel,
    const STRAIN: bool,
    const SHIFT: bool,
    const DENSITY: bool,
    const FORCES: bool,
>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &mut Fluid,
    volume: &[f64],
    sigma: &[[f64; 3]],
    sigma_own: &[[f64; 3]],
    boundary: &Boundary,
    sums: &mut Vec<FluidSums>,
) {
    // Bounded grids only: the merged ranges would leave a periodic one. The plan allows
    // the mixed pass on bounded grids alone (`Scheme::mixed_obstacle`); the passes are
    // public, so the check is kept, once a pass.
    assert!(
        s.mixed && !nb.grid.is_periodic(),
        "the mixed pass needs a bounded grid"
    );
    let Fluid {
        pos,
        vel,
        rho,
        mass,
        wall_strength,
        drho,
        tau,
        acc,
        ..
    } = fluid;
    let wall_strength = &*wall_strength;
    let n = pos.len();
    let (pos, vel, rho, mass) = (&pos[..], &vel[..n], &rho[..n], &mass[..n]);
    let (volume, sigma, sigma_own) = (&volume[..n], &sigma[..n], &sigma_own[..n]);
    let rho0 = s.rho0;
    let s2 = F8::splat((k.support() * k.support()) as f32);
    let half = F8::splat(0.5);
    // The terms' constants in lanes, once a pass.
    let (diffusion, artificial) = (s.diffusion.lanes(), s.artificial.lanes());
    let inv_w_dx = F8::splat((1.0 / k.w(s.dx)) as f32);
    // A chunk's outputs: dρ/dt, τ, the acceleration and (with `SHIFT`) the shift's sums.
    type Out<'a> = (
        &'a mut [f64],
        &'a mut [[f64; 3]],
        &'a mut [Vec2],
        &'a mut [FluidSums],
    );
    let chunk = |c: usize, (d, t, a, sums): Out<'_>| {
        let (i0, len) = (c * LANES, d.len());
        let vi = V8 {
            x: gather(i0, len, |i| vel[i].x as f32),
            y: gather(i0, len, |i| vel[i].y as f32),
        };
        let rhoi = gather(i0, len, |i| rho[i] as f32);
        let dri = gather(i0, len, |i| (rho[i] - rho0) as f32);
        let si: [F8; 3] = std::array::from_fn(|q| gather(i0, len, |i| sigma_own[i][q] as f32));
        let mut div = F8::ZERO;
        let mut diff = F8::ZERO;
        let mut g = [F8::ZERO; 4];
        let mut acc = V8::splat(0.0, 0.0);
        let (mut grad_c, mut div_r) = (V8::splat(0.0, 0.0), F8::ZERO);
        // Whether any wall particle is in the runs' merged blocks (which hold every lane's
        // 3 × 3 block): most chunks are far from the walls, and skip their wall sums
        // (which would add nothing) whole.
        let mut walls_near = false;
        for_each_run!(nb.grid, pos, i0, len, |run| {
            let (o, xi, active) = (run.origin, run.x, run.active);
            walls_near |= nb
                .grid
                .row_block_ranges(nb.boundary, run.row, run.first, run.last)
                .iter()
                .any(|r| !r.is_empty());
            for range in nb
                .grid
                .row_block_ranges(nb.fluid, run.row, run.first, run.last)
            {
                // The candidates' fields as zipped sub-slices: their bounds are checked
                // once a range, not at each candidate.
                let r = range;
                let candidates = (pos[r.clone()].iter().zip(&vel[r.clone()]))
                    .zip(rho[r.clone()].iter().zip(&mass[r.clone()]))
                    .zip(volume[r.clone()].iter().zip(&sigma[r]));
                for (((&pj, &vj), (&rho_j, &m_j)), (&vol_j, &s_j)) in candidates {
                    let xj = pj - o;
                    let x_ij = xi - V8::splat(xj.x as f32, xj.y as f32);
                    let r2 = x_ij.dot(x_ij);
                    // 1/r, and zero out of reach: every pair term below is then zero.
                    let reach = r2.simd_lt(s2) & r2.simd_gt(F8::ZERO) & active;
                    // A candidate out of every lane's reach adds exact zeros (for a finite
                    // state: a non-finite one is caught by the step's scan): skipped. About a
                    // quarter of the merged blocks' candidates are (the corners of the
                    // blocks); the branch costs less than their arithmetic.
                    if reach.none() {
                        continue;
                    }
                    let (r, inv_r) = sqrt_and_recip(r2);
                    let inv_r = reach & inv_r;
                    // ∇W = F x_ij, zero out of reach.
                    let f = reach & k.grad_factor_lanes(r, inv_r);
                    let grad = x_ij.scale(f);
                    let volj = F8::splat(vol_j as f32);
                    let v_ij = vi - V8::splat(vj.x as f32, vj.y as f32);
                    let drj = F8::splat((rho_j - rho0) as f32);
                    let v_dot_x = v_ij.dot(x_ij);
                    if DENSITY {
                        // x_ij·∇W/r² = F.
                        diff += diffusion.term(dri, drj, volj, x_ij, f, F8::ONE);
                    }
                    if !FORCES {
                        div += continuity_term(volj, f * v_dot_x);
                        continue;
                    }
                    let rhoj = F8::splat(rho_j as f32);
                    if STRAIN {
                        // The continuity sum is then -tr G, after the loop: one sum (and
                        // one register of the sixteen) fewer.
                        add_velocity_gradient_term(&mut g, volj, -v_ij, grad);
                    } else if DENSITY {
                        div += continuity_term(volj, f * v_dot_x);
                    }
                    let mj = F8::splat(m_j as f32);
                    let sj = s_j.map(|v| F8::splat(v as f32));
                    let rho_mean = half * (rhoi + rhoj);
                    acc += momentum_pair(&artificial, mj, si, sj, rho_mean, v_dot_x, r2, grad);
                    if SHIFT {
                        let w_ratio = k.w_lanes(r) * inv_w_dx;
                        let (g, dv) = concentration_terms(volj, x_ij, grad, w_ratio);
                        grad_c += g;
                        div_r += dv;
                    }
                }
            }
        });
        if STRAIN && FORCES {
            div = continuity_sum_from_velocity_gradient(&g);
        }
        let (div, diff) = (div.to_array(), diff.to_array());
        if !FORCES {
            for l in 0..len {
                let i = i0 + l;
                let mut div = f64::from(div[l]);
                if walls_near {
                    if W::DUMMY {
                        let (id, mut no_g) = (Mat2::identity(), [0.0; 4]);
                        let (xi, vi) = (pos[i], vel[i]);
                        add_dummy_rates::<K, false, false>(
                            k, nb, boundary, xi, vi, id, &mut div, &mut no_g,
                        );
                    } else if s.wall.restores_missing_support() {
                        div += repulsive_divergence(s, nb, boundary, pos[i], vel[i]);
                    }
                }
                d[l] = rho[i] * div + f64::from(diff[l]);
            }
            return;
        }
        let (ax, ay) = (acc.x.to_array(), acc.y.to_array());
        let g = g.map(|v| v.to_array());
        if SHIFT {
            let (gx, gy, dr) = (grad_c.x.to_array(), grad_c.y.to_array(), div_r.to_array());
            for (l, c) in sums.iter_mut().enumerate() {
                *c = FluidSums {
                    grad_c: [gx[l], gy[l]],
                    div_r: dr[l],
                    walls_near,
                };
            }
        }
        for l in 0..len {
            let i = i0 + l;
            let (xi, vi) = (pos[i], vel[i]);
            let mut div = f64::from(div[l]);
            let mut g = g.map(|c| f64::from(c[l]));
            let pairs = s.gravity + Vec2::new(f64::from(ax[l]), f64::from(ay[l]));
            a[l] = if walls_near {
                let fi = FluidPoint {
                    x: xi,
                    v: vi,
                    rho: rho[i],
                    wall: wall_strength.get(i).copied().unwrap_or(0.0),
                    l: Mat2::identity(),
                    sigma: sigma_own[i],
                    // The lagged τ_i (zero without the stress tensor), read before it is
                    // replaced.
                    tau: if STRAIN { t[l] } else { [0.0; 3] },
                };
                if W::DUMMY {
                    add_dummy_terms::<K, V, STRAIN>(
                        k, s, nb, boundary, &fi, &mut div, &mut g, pairs,
                    )
                } else {
                    if s.wall.restores_missing_support() {
                        div += repulsive_divergence(s, nb, boundary, xi, vi);
                    }
                    add_wall_acceleration::<K, V, W, false>(k, s, nb, boundary, &fi, pairs)
                }
            } else {
                pairs
            };
            if DENSITY {
                d[l] = rho[i] * div + f64::from(diff[l]);
            }
            t[l] = if STRAIN {
                viscous_stress(s.mu, &g)
            } else {
                [0.0; 3]
            };
        }
    };
    let outputs = drho
        .par_chunks_mut(LANES)
        .zip(tau.par_chunks_mut(LANES))
        .zip(acc.par_chunks_mut(LANES));
    if SHIFT {
        sums.resize(n, FluidSums::default());
        outputs
            .zip(sums.par_chunks_mut(LANES))
            .enumerate()
            .for_each(|(c, (((d, t), a), f))| chunk(c, (d, t, a, f)));
    } else {
        outputs
            .enumerate()
            .for_each(|(c, ((d, t), a))| chunk(c, (d, t, a, &mut [])));
    }
}
