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

use crate::boundary::dummy_terms::{FluidPoint, add_dummy_terms};
use crate::boundary::wall_acceleration::add_wall_acceleration;
use crate::equations::continuity::{continuity_sum_from_velocity_gradient, continuity_term};
use crate::equations::momentum::momentum_pair;
use crate::equations::strain_rate::{add_velocity_gradient_term, viscous_stress};
use crate::kernel::Kernel;
use crate::math::{F8, LANES, Mat2, V8, Vec2, inv_sqrt};
use crate::neighbors::iter::Neighbours;
use crate::neighbors::runs::{for_each_run, gather};
use crate::particles::{Boundary, Fluid};
use crate::scheme::Scheme;
use crate::scheme::forms::{ViscousForm, WallModel};
use rayon::prelude::*;

/// The fused rate pass of [`crate::passes::rates::rate_pass`] (continuity with density
/// diffusion, the velocity gradient and `τ` when `STRAIN`, the momentum equation of form
/// `V` with the lagged stress `sigma` = `σ/ρ²`, artificial viscosity, gravity, and the
/// walls of model `W`) with the fluid pair terms in `f32` lanes; the walls' terms are the
/// `f64` ones of the scalar pass. The scheme must be one [`Scheme::mixed`] allows. It is
/// always fused: it records no neighbour masks.
pub fn rate_pass_mixed<K: Kernel, V: ViscousForm, W: WallModel, const STRAIN: bool>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &mut Fluid,
    volume: &[f64],
    sigma: &[[f64; 3]],
    boundary: &Boundary,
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
        drho,
        tau,
        acc,
        ..
    } = fluid;
    let n = pos.len();
    let (pos, vel, rho, mass) = (&pos[..], &vel[..n], &rho[..n], &mass[..n]);
    let (volume, sigma) = (&volume[..n], &sigma[..n]);
    let rho0 = s.rho0;
    let s2 = F8::splat((k.support() * k.support()) as f32);
    let half = F8::splat(0.5);
    // The terms' constants in lanes, once a pass.
    let (diffusion, artificial) = (s.diffusion.lanes(), s.artificial.lanes());
    let chunk = |c: usize, d: &mut [f64], t: &mut [[f64; 3]], a: &mut [Vec2]| {
        let (i0, len) = (c * LANES, d.len());
        let vi = V8 {
            x: gather(i0, len, |i| vel[i].x as f32),
            y: gather(i0, len, |i| vel[i].y as f32),
        };
        let rhoi = gather(i0, len, |i| rho[i] as f32);
        let dri = gather(i0, len, |i| (rho[i] - rho0) as f32);
        let si: [F8; 3] = std::array::from_fn(|q| gather(i0, len, |i| sigma[i][q] as f32));
        let mut div = F8::ZERO;
        let mut diff = F8::ZERO;
        let mut g = [F8::ZERO; 4];
        let mut acc = V8::splat(0.0, 0.0);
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
                    let inv_r = reach & inv_sqrt(r2);
                    // ∇W = F x_ij, zero out of reach.
                    let f = reach & k.grad_factor_lanes(r2 * inv_r, inv_r);
                    let grad = x_ij.scale(f);
                    let volj = F8::splat(vol_j as f32);
                    let v_ij = vi - V8::splat(vj.x as f32, vj.y as f32);
                    let rhoj = F8::splat(rho_j as f32);
                    let drj = F8::splat((rho_j - rho0) as f32);
                    let v_dot_x = v_ij.dot(x_ij);
                    diff += diffusion.term(dri, drj, volj, x_ij, inv_r * inv_r, grad);
                    if STRAIN {
                        // The continuity sum is then -tr G, after the loop: one sum (and
                        // one register of the sixteen) fewer.
                        add_velocity_gradient_term(&mut g, volj, -v_ij, grad);
                    } else {
                        div += continuity_term(volj, v_ij, grad);
                    }
                    let mj = F8::splat(m_j as f32);
                    let sj = s_j.map(|v| F8::splat(v as f32));
                    let rho_mean = half * (rhoi + rhoj);
                    acc += momentum_pair(&artificial, mj, si, sj, rho_mean, v_dot_x, r2, grad);
                }
            }
        });
        if STRAIN {
            div = continuity_sum_from_velocity_gradient(&g);
        }
        let (div, diff) = (div.to_array(), diff.to_array());
        let (ax, ay) = (acc.x.to_array(), acc.y.to_array());
        let g = g.map(|v| v.to_array());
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
                    l: Mat2::identity(),
                    sigma: sigma[i],
                    // The lagged τ_i (zero without the stress tensor), read before it is
                    // replaced.
                    tau: if STRAIN { t[l] } else { [0.0; 3] },
                };
                if W::DUMMY {
                    add_dummy_terms::<K, V, STRAIN>(
                        k, s, nb, boundary, &fi, &mut div, &mut g, pairs,
                    )
                } else {
                    add_wall_acceleration::<K, V, W, false>(k, s, nb, boundary, &fi, pairs)
                }
            } else {
                pairs
            };
            d[l] = rho[i] * div + f64::from(diff[l]);
            t[l] = if STRAIN {
                viscous_stress(s.mu, &g)
            } else {
                [0.0; 3]
            };
        }
    };
    drho.par_chunks_mut(LANES)
        .zip(tau.par_chunks_mut(LANES))
        .zip(acc.par_chunks_mut(LANES))
        .enumerate()
        .for_each(|(c, ((d, t), a))| chunk(c, d, t, a));
}

#[cfg(test)]
mod tests {
    //! Each formula in `f32` lanes against the same formula in `f64`, on pairs spread over
    //! the support: to a few `f32` roundings (ε = 6·10⁻⁸) of the term's size.
    use super::*;
    use crate::boundary::Adami2012SumsLanes;
    use crate::equations::artificial_viscosity::Monaghan1992Viscosity;
    use crate::equations::density_diffusion::{DensityDiffusion, DiffusionModel};
    use crate::equations::momentum::stress_term;
    use crate::kernel::{CubicSpline, WendlandC2};

    const H: f64 = 0.013;

    /// Eight pairs: `x_ij` inside the support at varied angles, and varied velocities.
    fn pairs() -> [(Vec2, Vec2); LANES] {
        std::array::from_fn(|l| {
            let (r, a) = ((0.1 + 0.23 * l as f64) * H, 0.7 * l as f64);
            let v = Vec2::new(0.3 - 0.1 * l as f64, -0.2 + 0.05 * l as f64);
            (Vec2::new(r * a.cos(), r * a.sin()), v)
        })
    }

    fn lanes(f: impl Fn(usize) -> f64) -> F8 {
        F8::from_array(std::array::from_fn(|l| f(l) as f32))
    }

    fn close(lane: F8, exact: impl Fn(usize) -> f64, what: &str) {
        let scale = (0..LANES).map(|l| exact(l).abs()).fold(0.0, f64::max);
        assert!(scale > 0.0, "{what}: nothing compared");
        for (l, &x) in lane.to_array().iter().enumerate() {
            let err = (f64::from(x) - exact(l)).abs() / scale;
            assert!(err < 1e-6, "{what}, lane {l}: {x} against {}", exact(l));
        }
    }

    fn kernel_matches<K: Kernel>(k: K) {
        let p = pairs();
        let r = lanes(|l| p[l].0.norm());
        let inv_r = lanes(|l| 1.0 / p[l].0.norm());
        let gf = k.grad_factor_lanes(r, inv_r);
        close(
            gf,
            |l| k.grad_factor(p[l].0.norm(), 1.0 / p[l].0.norm()),
            "∇W/r",
        );
        close(k.w_lanes(r), |l| k.w(p[l].0.norm()), "W");
        // At and past the support, W is zero.
        let beyond = k.w_lanes(lanes(|l| k.support() * (1.0 + 0.1 * l as f64)));
        assert!(beyond.to_array().iter().all(|&x| x == 0.0));
    }

    #[test]
    fn inverse_square_root_is_within_two_ulp() {
        let x = F8::from_array(std::array::from_fn(|l| 1e-6 * (1.0 + 3.7 * l as f32)));
        for (y, x) in inv_sqrt(x).to_array().iter().zip(x.to_array()) {
            let exact = 1.0 / f64::from(x).sqrt();
            assert!(
                (f64::from(*y) - exact).abs() < 2.4e-7 * exact,
                "1/√{x}: {y}"
            );
        }
    }

    #[test]
    fn kernel_gradients_match() {
        kernel_matches(CubicSpline::new(H));
        kernel_matches(WendlandC2::new(H));
    }

    /// The dummy-wall sums in lanes against [`Adami2012Sums`]: the extrapolated pressure,
    /// density, no-slip velocity and mirrored temperature of eight walls, each with its own three
    /// fluid neighbours (the farther ones out of reach of some lanes), and a lane with none.
    #[test]
    fn wall_sums_match() {
        use crate::boundary::Adami2012Sums;
        use crate::equations::eos::{Eos, EosKind};
        let k = CubicSpline::new(H);
        let p = pairs();
        let (g, a_w) = (Vec2::new(0.0, -9.81), Vec2::new(0.3, 1.5));
        let v_wall = Vec2::new(0.1, -0.05);
        // Neighbour `q` of lane `l` at x_wf = the pair's x scaled by (1 + 0.6 q); lane 7
        // has none in reach.
        let x_wf =
            |l: usize, q: usize| p[l].0 * (1.0 + 0.6 * q as f64) * if l == 7 { 20.0 } else { 1.0 };
        let (pf, rhof, tf) = (
            |q: usize| 1.0e4 + 3.0e3 * q as f64,
            |q: usize| 1000.0 + 2.0 * q as f64,
            |q: usize| 20.0 + 15.0 * q as f64,
        );
        let vf = |l: usize, q: usize| p[l].1 * (1.0 - 0.3 * q as f64);
        let mut lanes_sums = Adami2012SumsLanes::default();
        let mut exact = [Adami2012Sums::default(); LANES];
        for q in 0..3 {
            let x = V8 {
                x: lanes(|l| x_wf(l, q).x),
                y: lanes(|l| x_wf(l, q).y),
            };
            let s2 = F8::splat((k.support() * k.support()) as f32);
            let w = x.dot(x).simd_lt(s2) & k.w_lanes(x.dot(x).sqrt());
            let v = V8 {
                x: lanes(|l| vf(l, q).x),
                y: lanes(|l| vf(l, q).y),
            };
            lanes_sums.add(F8::splat(pf(q) as f32), F8::splat(rhof(q) as f32), v, x, w);
            lanes_sums.add_temperature(F8::splat(tf(q) as f32), w);
            for (l, e) in exact.iter_mut().enumerate() {
                let wk = k.w(x_wf(l, q).norm());
                e.add(pf(q), rhof(q), vf(l, q).into(), x_wf(l, q).into(), wk);
                e.add_temperature(tf(q), wk);
            }
        }
        let got = lanes_sums.to_sums();
        // Each lane's state, as the extrapolation takes it from the sums.
        let eos = Eos::new(EosKind::Tait, 1000.0, 62.6, 7.0);
        let values = |s: &Adami2012Sums| {
            let (p, rho, v, t) = s.wall_state(g, &eos, a_w, v_wall, 60.0);
            [p, rho - 1000.0, v.x, v.y, t]
        };
        let what = [
            "pressure",
            "density less ρ0",
            "no-slip vx",
            "no-slip vy",
            "mirrored temperature",
        ];
        for (q, what) in what.iter().enumerate() {
            let lane = F8::from_array(std::array::from_fn(|l| values(&got[l])[q] as f32));
            close(lane, |l| values(&exact[l])[q], what);
        }
        // The lane with no neighbour in reach: the wall's own values, at ρ0.
        let state = got[7].wall_state(g, &eos, a_w, v_wall, 60.0);
        assert_eq!(state, (0.0, 1000.0, v_wall, 60.0));
    }

    #[test]
    fn pair_terms_match() {
        let k = CubicSpline::new(H);
        let p = pairs();
        let factor = |l: usize| k.grad_factor(p[l].0.norm(), 1.0 / p[l].0.norm());
        let grad = |l: usize| p[l].0 * factor(l);
        let gl = V8 {
            x: lanes(|l| grad(l).x),
            y: lanes(|l| grad(l).y),
        };
        let xl = V8 {
            x: lanes(|l| p[l].0.x),
            y: lanes(|l| p[l].0.y),
        };
        let vl = V8 {
            x: lanes(|l| p[l].1.x),
            y: lanes(|l| p[l].1.y),
        };
        let vol = 1.0e-4;
        let v_dot_x = lanes(|l| p[l].1.dot(&p[l].0));
        let c = continuity_term(F8::splat(vol as f32), vl, gl);
        close(
            c,
            |l| continuity_term(vol, p[l].1.into(), grad(l).into()),
            "continuity",
        );

        let d = DensityDiffusion::new(
            DiffusionModel::Fourtakas,
            0.1,
            H,
            62.6,
            1000.0,
            Vec2::new(0.0, -9.81),
        );
        let (rho_i, rho_j) = (|l: usize| 1000.0 + 0.01 * l as f64, 1000.5);
        let inv_r2 = |l: usize| 1.0 / p[l].0.norm_squared();
        let dl = d.lanes().term(
            lanes(|l| rho_i(l) - 1000.0),
            F8::splat(0.5),
            F8::splat(vol as f32),
            xl,
            lanes(inv_r2),
            gl,
        );
        let exact = |l: usize| {
            d.term(
                rho_i(l),
                rho_j,
                vol,
                p[l].0.into(),
                inv_r2(l),
                grad(l).into(),
            )
        };
        close(dl, exact, "density diffusion");

        let mut g = [F8::ZERO; 4];
        add_velocity_gradient_term(&mut g, F8::splat(vol as f32), vl, gl);
        for (q, gq) in g.iter().enumerate() {
            let exact = |l: usize| {
                let mut e = [0.0; 4];
                add_velocity_gradient_term(&mut e, vol, p[l].1.into(), grad(l).into());
                e[q]
            };
            close(*gq, exact, "velocity gradient");
        }

        let (m, si, sj) = (0.1, [-0.02, -0.021, 1e-6], [-0.019, -0.02, -2e-6]);
        let splat3 = |s: [f64; 3]| s.map(|x| F8::splat(x as f32));
        let st = stress_term(F8::splat(m as f32), splat3(si), splat3(sj), gl);
        let exact = |l: usize| stress_term(m, si, sj, grad(l).into());
        close(st.x, |l| exact(l).x, "stress term x");
        close(st.y, |l| exact(l).y, "stress term y");

        let av = Monaghan1992Viscosity {
            alpha: 0.1,
            beta: 0.2,
        };
        let r2 = lanes(|l| p[l].0.norm_squared());
        let av = av.resolve(H, 62.6);
        let a = av
            .lanes()
            .term(F8::splat(m as f32), F8::splat(1000.0), v_dot_x, r2, gl);
        let exact = |l: usize| {
            av.term(
                m,
                1000.0,
                p[l].1.dot(&p[l].0),
                p[l].0.norm_squared(),
                grad(l).into(),
            )
        };
        close(a.x, |l| exact(l).x, "artificial viscosity x");
        close(a.y, |l| exact(l).y, "artificial viscosity y");
    }
}
