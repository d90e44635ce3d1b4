//! The dummy particles' state (Adami, Hu & Adams 2012, Eqs. 22–23 and 27): the pressure,
//! density, no-slip velocity and wall temperature of every dummy particle, extrapolated
//! from its fluid neighbours, in `f64` and, in mixed precision, eight dummy particles at a
//! time in `f32` lanes. Both go through the one `f64` formula of
//! [`crate::boundary::Adami2012Sums::wall_state`].

use crate::boundary::{Adami2012Sums, Adami2012SumsLanes};
use crate::kernel::Kernel;
use crate::math::{F8, LANES, V8, Vec2};
use crate::neighbors::iter::Neighbours;
use crate::neighbors::runs::for_each_run;
use crate::particles::{Boundary, Fluid};
use crate::scheme::Scheme;
use rayon::prelude::*;

/// Adami et al. (2012) Eq. 27: the pressure (and, through the EOS, the density) of every
/// dummy particle, extrapolated from its fluid neighbours, and its no-slip velocity
/// (Eqs. 22–23).
pub fn extrapolate_wall_state<K: Kernel>(
    k: K,
    s: &Scheme,
    nb: Neighbours<'_>,
    fluid: &Fluid,
    boundary: &mut Boundary,
) {
    let s2 = k.support() * k.support();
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
    let (pos, vel, acc, temp) = (&*pos, &*vel, &*acc, &*temp);
    let energy = !fluid.temp.is_empty();
    pressure
        .par_iter_mut()
        .zip(rho.par_iter_mut())
        .zip(vel_ghost.par_iter_mut())
        .zip(temp_ghost.par_iter_mut())
        .enumerate()
        .for_each(|(w, (((p, r), vg), tg))| {
            let mut sums = Adami2012Sums::default();
            for (range, shift) in nb.grid.neighbour_ranges(nb.fluid, pos[w]) {
                let xw = pos[w] + shift;
                for f in range {
                    let x_wf = xw - fluid.pos[f];
                    let d2 = x_wf.norm_squared();
                    if d2 < s2 {
                        let wk = k.w(d2.sqrt());
                        sums.add(
                            fluid.pressure[f],
                            fluid.rho[f],
                            fluid.vel[f].into(),
                            x_wf.into(),
                            wk,
                        );
                        if energy {
                            sums.add_temperature(fluid.temp[f], wk);
                        }
                    }
                }
            }
            (*p, *r, *vg, *tg) = sums.wall_state(s.gravity, &s.eos, acc[w], vel[w], temp[w]);
        });
}

/// [`extrapolate_wall_state`] with the pair sums in `f32` lanes: the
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
