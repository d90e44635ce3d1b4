//! The fused rate pass in mixed precision (`scheme.precision = "mixed"`): the pair terms of
//! eight fluid particles at a time, one per `f32` lane of an AVX register, summed in `f32`;
//! and, on dummy walls, the extrapolation of the walls' state (pressure, density, no-slip
//! velocity, wall temperature) eight dummy particles at a time the same way
//! ([`extrapolate_wall_state_mixed`]). Everything else (the state, the integration, the
//! walls' terms in the pass, the rigid bodies) stays `f64`.
//!
//! The eight particles are eight consecutive ones in cell order, so they mostly sit in one
//! or two neighbouring cells (a chunk that spans a row's end or a gap in a sparse row is
//! split into runs of neighbouring cells) and share their candidate neighbours: the 3 × 3
//! cell blocks of a run's cells, merged row by row into three contiguous index ranges. Each
//! candidate `j` is read once, broadcast to the lanes, and its pair terms computed for all
//! eight at once; a lane out of reach (`r ≥ 2h`, `j` itself, or another run's lane) gets
//! `1/r = 0`, which zeroes every term of it (each is proportional to `∇W`), so there is no
//! per-lane branch and no screening pass; a candidate out of every lane's reach is skipped
//! whole. This trades the scalar pass's screening and 21 scalar pair terms a particle for
//! about 8 candidates a particle (in reach of a lane) in eight-wide lanes.
//!
//! What `f32` costs: positions enter relative to the run's first particle (so `x_ij` keeps
//! 24 bits over a few cells), densities in the diffusion term as `ρ - ρ0` (so their
//! difference keeps its digits), and each rate has a rounding error of about 10⁻⁵ of the
//! largest pair terms it sums (the pressure terms, which cancel to `g`), orders below the
//! discretisation error the validation measures. The dam break's validation numbers are
//! the `f64` ones to within one printed digit; the Archimedes drafts move by their spread
//! under rounding, up to 0.18 % of the height (the README lists them). The normal viscous
//! stress enters as part of `σ/ρ²`, beside the pressure, so it carries the pressure's
//! rounding: a flow whose viscous force
//! is not far above `ε P/ρ² m |∇W|` (ε = 6·10⁻⁸) should run in `double`. DualSPHysics
//! computes in single precision by default for the same reasons.
//!
//! Each chunk of eight writes only its own particles and reads its neighbours in index
//! order: the result is independent of the thread count, like every other pass.

use crate::boundary::Adami2012SumsLanes;
use crate::equations::continuity::{continuity_sum_from_velocity_gradient, continuity_term_lanes};
use crate::equations::momentum::stress_term_lanes;
use crate::equations::strain_rate::{add_velocity_gradient_term_lanes, viscous_stress};
use crate::kernel::Kernel;
use crate::math::{F8, LANES, Mat2, V8, Vec2, inv_sqrt};
use crate::neighbors::CellGrid;
use crate::particles::{Boundary, Fluid};
use crate::scheme::{FluidPoint, Neighbours, Scheme, add_dummy_terms, add_wall_acceleration, wall};
use rayon::prelude::*;

/// The eight lanes `f(i)` for the particles `i0 + l` (`l < len`; the lanes past the end of
/// the last chunk repeat its last particle, and their results are dropped).
#[inline(always)]
fn gather(i0: usize, len: usize, f: impl Fn(usize) -> f32) -> F8 {
    F8::from_array(std::array::from_fn(|l| f(i0 + l.min(len - 1))))
}

/// A run of a chunk's lanes (see `for_each_run!`).
struct Run {
    /// The run's row of cells, and its first and last column.
    row: usize,
    first: usize,
    last: usize,
    /// The run's first particle: positions relative to it keep `f32`'s 24 bits over the
    /// run's few cells, wherever the run is in the domain.
    origin: Vec2,
    /// Every lane's position relative to `origin`.
    x: V8,
    /// All bits set in the run's lanes, zero in the others.
    active: F8,
}

/// Runs `$body` with `$run` bound to each run of the chunk of the particles
/// `$i0..$i0 + $len` (the chunk's lanes) of `$pos`, which are in cell order. A run is a
/// stretch of lanes in one row of cells with at most one empty column between two of
/// them: its cells are a few neighbouring ones, which span the columns of its first and
/// last lane (one run a chunk, but at a row's end or where a sparse row leaves a gap:
/// spray, a free surface). The 3 × 3 cell blocks of a run's cells merge row by row into
/// three contiguous ranges of candidates ([`CellGrid::row_block_ranges`]). A macro, so
/// that the body is the caller's own loop: as a function taking a closure the rate pass
/// ran 4.4 % slower on one thread (median of six paired runs at 20 k; its sums reached
/// through the closure's references), and as a function returning the runs, 5.6 %.
macro_rules! for_each_run {
    ($grid:expr, $pos:expr, $i0:expr, $len:expr, |$run:ident| $body:block) => {{
        let (grid, pos, i0, len): (&CellGrid, &[Vec2], usize, usize) = ($grid, $pos, $i0, $len);
        let cells: [(usize, usize); LANES] =
            std::array::from_fn(|l| grid.coords(pos[i0 + l.min(len - 1)]));
        debug_assert!(
            cells
                .windows(2)
                .all(|w| (w[0].1, w[0].0) <= (w[1].1, w[1].0))
        );
        let mut l0 = 0;
        while l0 < LANES {
            let row = cells[l0].1;
            let l1 = (l0 + 1..LANES)
                .find(|&l| cells[l].1 != row || cells[l].0 > cells[l - 1].0 + 2)
                .unwrap_or(LANES);
            let origin = pos[i0 + l0.min(len - 1)];
            let $run = &Run {
                row,
                first: cells[l0].0,
                last: cells[l1 - 1].0,
                origin,
                x: V8 {
                    x: gather(i0, len, |i| (pos[i].x - origin.x) as f32),
                    y: gather(i0, len, |i| (pos[i].y - origin.y) as f32),
                },
                active: F8::from_array(std::array::from_fn(|l| {
                    if (l0..l1).contains(&l) {
                        f32::from_bits(u32::MAX)
                    } else {
                        0.0
                    }
                })),
            };
            $body
            l0 = l1;
        }
    }};
}

/// The fused rate pass of [`crate::scheme::rate_pass`] (continuity with density
/// diffusion, the velocity gradient and `τ` when `STRAIN`, the momentum equation of form
/// `VISC` with the lagged stress `sigma` = `σ/ρ²`, artificial viscosity, gravity, and the
/// walls of model `WALL`) with the fluid pair terms in `f32` lanes; the walls' terms are
/// the `f64` ones of the scalar pass. The scheme must be one [`Scheme::mixed`] allows.
/// It is always fused: it records no neighbour masks.
pub fn rate_pass_mixed<K: Kernel, const STRAIN: bool, const VISC: u8, const WALL: u8>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &mut Fluid,
    volume: &[f64],
    sigma: &[[f64; 3]],
    boundary: &Boundary,
) {
    // Bounded grids only: the merged ranges would leave a periodic one (a hard check,
    // once a pass, as `Scheme::mixed` is a public field).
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
    let (diffusion, artificial) = (s.diffusion.lanes(), s.artificial.lanes(k.h(), s.c0));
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
                    // ∇W = F x_ij: F alone serves the continuity and diffusion terms.
                    let f = k.grad_factor_lanes(r2 * inv_r, inv_r);
                    let grad = x_ij.scale(f);
                    let volj = F8::splat(vol_j as f32);
                    let v_ij = vi - V8::splat(vj.x as f32, vj.y as f32);
                    let rhoj = F8::splat(rho_j as f32);
                    let drj = F8::splat((rho_j - rho0) as f32);
                    let v_dot_x = v_ij.dot(x_ij);
                    diff += diffusion.term(dri, drj, volj, x_ij, f);
                    if STRAIN {
                        // The continuity sum is then -tr G, after the loop: one sum (and
                        // one register of the sixteen) fewer.
                        add_velocity_gradient_term_lanes(&mut g, volj, -v_ij, grad);
                    } else {
                        div += continuity_term_lanes(volj, v_dot_x, f);
                    }
                    let mj = F8::splat(m_j as f32);
                    let sj = s_j.map(|v| F8::splat(v as f32));
                    acc += stress_term_lanes(mj, si, sj, grad);
                    acc += artificial.term(mj, half * (rhoi + rhoj), v_dot_x, r2, grad);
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
                if WALL == wall::ADAMI {
                    add_dummy_terms::<K, STRAIN, VISC>(
                        k, s, nb, boundary, &fi, &mut div, &mut g, pairs,
                    )
                } else {
                    add_wall_acceleration::<K, VISC, WALL, false>(k, s, nb, boundary, &fi, pairs)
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

/// [`crate::scheme::extrapolate_wall_state`] with the pair sums in `f32` lanes: the
/// pressure (Adami Eq. 27), density, no-slip velocity and wall temperature of eight dummy
/// particles at a time, consecutive in cell order, summed over the fluid candidates of their
/// runs' merged cell blocks; each lane's sums then go through the `f64` formulas of
/// [`crate::boundary::Adami2012Sums`]. The same `f32` arguments as the rate pass's hold: positions relative
/// to the run's first particle, and sums of a few tens of positive terms (the weights, the
/// pressures), so each extrapolated value carries about 10⁻⁶ of its size. Bounded grids
/// only (the mixed scheme's).
pub fn extrapolate_wall_state_mixed<K: Kernel>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &Fluid,
    boundary: &mut Boundary,
) {
    assert!(
        s.mixed && !nb.grid.is_periodic(),
        "the mixed extrapolation needs a bounded grid"
    );
    if fluid.temp.is_empty() {
        extrapolate::<K, false>(k, s, nb, fluid, boundary);
    } else {
        extrapolate::<K, true>(k, s, nb, fluid, boundary);
    }
}

/// [`extrapolate_wall_state_mixed`], with the temperature sum when `ENERGY`.
fn extrapolate<K: Kernel, const ENERGY: bool>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &Fluid,
    boundary: &mut Boundary,
) {
    let Boundary {
        pos,
        vel,
        acc,
        pressure,
        rho,
        vel_ghost,
        temp,
        temp_ghost,
        ..
    } = boundary;
    let n = pos.len();
    let (pos, vel, acc, temp) = (&pos[..], &vel[..n], &acc[..n], &temp[..n]);
    let nf = fluid.len();
    let (fpos, fvel, fp, frho) = (
        &fluid.pos[..],
        &fluid.vel[..nf],
        &fluid.pressure[..nf],
        &fluid.rho[..nf],
    );
    // Read only with the energy equation (empty without it).
    let ftemp = &fluid.temp[..];
    let s2 = F8::splat((k.support() * k.support()) as f32);
    let chunk = |c: usize, p: &mut [f64], r: &mut [f64], vg: &mut [Vec2], tg: &mut [f64]| {
        let (i0, len) = (c * LANES, p.len());
        let mut sums = Adami2012SumsLanes::default();
        for_each_run!(nb.grid, pos, i0, len, |run| {
            for range in nb
                .grid
                .row_block_ranges(nb.fluid, run.row, run.first, run.last)
            {
                let r = range;
                let candidates = (fpos[r.clone()].iter().zip(&fvel[r.clone()]))
                    .zip(fp[r.clone()].iter().zip(&frho[r.clone()]))
                    .zip(r);
                for (((&pf, &vf), (&p_f, &rho_f)), f) in candidates {
                    let xf = pf - run.origin;
                    let x_wf = run.x - V8::splat(xf.x as f32, xf.y as f32);
                    let r2 = x_wf.dot(x_wf);
                    let reach = r2.simd_lt(s2) & run.active;
                    if reach.none() {
                        continue;
                    }
                    let w = reach & k.w_lanes(r2.sqrt());
                    sums.add(
                        F8::splat(p_f as f32),
                        F8::splat(rho_f as f32),
                        V8::splat(vf.x as f32, vf.y as f32),
                        x_wf,
                        w,
                    );
                    if ENERGY {
                        sums.add_temperature(F8::splat(ftemp[f] as f32), w);
                    }
                }
            }
        });
        for (l, sums) in sums.to_sums().iter().take(len).enumerate() {
            let w = i0 + l;
            (p[l], r[l], vg[l], tg[l]) =
                sums.wall_state(s.gravity, &s.eos, acc[w], vel[w], temp[w]);
        }
    };
    pressure
        .par_chunks_mut(LANES)
        .zip(rho.par_chunks_mut(LANES))
        .zip(vel_ghost.par_chunks_mut(LANES))
        .zip(temp_ghost.par_chunks_mut(LANES))
        .enumerate()
        .for_each(|(c, (((p, r), vg), tg))| chunk(c, p, r, vg, tg));
}

#[cfg(test)]
mod tests {
    //! Each lane form against its `f64` form, on pairs spread over the support: to a few
    //! `f32` roundings (ε = 6·10⁻⁸) of the term's size.
    use super::*;
    use crate::equations::artificial_viscosity::Monaghan1992Viscosity;
    use crate::equations::continuity::continuity_term;
    use crate::equations::density_diffusion::{DensityDiffusion, DiffusionModel};
    use crate::equations::momentum::stress_term;
    use crate::equations::strain_rate::add_velocity_gradient_term;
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
        // Out of reach: 1/r = 0 gives 0.
        let zero = k.grad_factor_lanes(F8::ZERO, F8::ZERO);
        assert!(zero.to_array().iter().all(|&x| x == 0.0));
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
                e.add(pf(q), rhof(q), vf(l, q), x_wf(l, q), wk);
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
        let fl = lanes(factor);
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
        let c = continuity_term_lanes(F8::splat(vol as f32), v_dot_x, fl);
        close(c, |l| continuity_term(vol, p[l].1, grad(l)), "continuity");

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
            fl,
        );
        let exact = |l: usize| d.term(rho_i(l), rho_j, vol, p[l].0, inv_r2(l), grad(l));
        close(dl, exact, "density diffusion");

        let mut g = [F8::ZERO; 4];
        add_velocity_gradient_term_lanes(&mut g, F8::splat(vol as f32), vl, gl);
        for (q, gq) in g.iter().enumerate() {
            let exact = |l: usize| {
                let mut e = [0.0; 4];
                add_velocity_gradient_term(&mut e, vol, p[l].1, grad(l));
                e[q]
            };
            close(*gq, exact, "velocity gradient");
        }

        let (m, si, sj) = (0.1, [-0.02, -0.021, 1e-6], [-0.019, -0.02, -2e-6]);
        let splat3 = |s: [f64; 3]| s.map(|x| F8::splat(x as f32));
        let st = stress_term_lanes(F8::splat(m as f32), splat3(si), splat3(sj), gl);
        close(st.x, |l| stress_term(m, si, sj, grad(l)).x, "stress term x");
        close(st.y, |l| stress_term(m, si, sj, grad(l)).y, "stress term y");

        let av = Monaghan1992Viscosity {
            alpha: 0.1,
            beta: 0.2,
        };
        let r2 = lanes(|l| p[l].0.norm_squared());
        let a = av
            .lanes(H, 62.6)
            .term(F8::splat(m as f32), F8::splat(1000.0), v_dot_x, r2, gl);
        let exact = |l: usize| {
            av.term(
                H,
                m,
                62.6,
                1000.0,
                p[l].1,
                p[l].0,
                p[l].0.norm_squared(),
                grad(l),
            )
        };
        close(a.x, |l| exact(l).x, "artificial viscosity x");
        close(a.y, |l| exact(l).y, "artificial viscosity y");
    }
}
