//! The velocity of a frame on a regular grid, for arrows and streamlines: interpolated from
//! the particles by the project's moving-least-squares interpolation (the probes' and
//! validation profiles' [`crate::passes::interpolation`]), so that a node near a wall or
//! the free surface is not pulled towards the interior.
//!
//! Streamlines are evenly spaced in the manner of Jobard & Lefer (1997): seeds on a
//! regular lattice, each line traced both ways by second-order Runge–Kutta through the
//! bilinear field, and ended where it leaves the water, stalls, or comes closer than half
//! the separation to a line already drawn.

use crate::kernel::{CubicSpline, Kernel, KernelKind, WendlandC2};
use crate::math::Vec2;
use crate::neighbors::{CellGrid, CellIndex};
use crate::particles::Fluid;
use crate::passes::interpolation::interpolate;

/// The velocity on the nodes `(x0 + i step, y0 + j step)`; `None` outside the water (no
/// particle within one spacing `dx` of the node).
#[derive(Debug, Clone)]
pub struct VelocityGrid {
    x0: f64,
    y0: f64,
    step: f64,
    nx: usize,
    ny: usize,
    v: Vec<Option<Vec2>>,
}

/// A frame's particles, as the renderer reads them.
pub struct Particles<'a> {
    /// Positions (m).
    pub pos: &'a [[f32; 2]],
    /// Velocities (m/s).
    pub vel: &'a [[f32; 2]],
    /// Masses (kg per unit depth).
    pub mass: &'a [f32],
    /// Densities (kg/m³).
    pub rho: &'a [f32],
}

impl VelocityGrid {
    /// The velocity of `p` (spaced `dx`) on nodes `step` apart over the box `lo`–`hi`,
    /// with the run's kernel `kernel` of smoothing length `h`.
    pub fn new(
        p: &Particles<'_>,
        (kernel, h, dx): (KernelKind, f64, f64),
        lo: Vec2,
        hi: Vec2,
        step: f64,
    ) -> Self {
        let nx = ((hi.x - lo.x) / step).floor() as usize + 1;
        let ny = ((hi.y - lo.y) / step).floor() as usize + 1;
        let nodes: Vec<Vec2> = (0..ny)
            .flat_map(|j| (0..nx).map(move |i| lo + Vec2::new(i as f64, j as f64) * step))
            .collect();
        let v = match kernel {
            KernelKind::CubicSpline => sample(CubicSpline::new(h), dx, p, lo, hi, &nodes),
            KernelKind::WendlandC2 => sample(WendlandC2::new(h), dx, p, lo, hi, &nodes),
        };
        Self {
            x0: lo.x,
            y0: lo.y,
            step,
            nx,
            ny,
            v,
        }
    }

    /// The nodes and their velocities (`None` outside the water).
    pub fn nodes(&self) -> impl Iterator<Item = (Vec2, Option<Vec2>)> + '_ {
        self.v.iter().enumerate().map(|(k, v)| {
            let (i, j) = (k % self.nx, k / self.nx);
            (
                Vec2::new(
                    self.x0 + i as f64 * self.step,
                    self.y0 + j as f64 * self.step,
                ),
                *v,
            )
        })
    }

    /// The velocity at `p`, bilinear between the four nodes around it; `None` outside the
    /// grid or where one of them is outside the water.
    pub fn at(&self, p: Vec2) -> Option<Vec2> {
        let (fx, fy) = ((p.x - self.x0) / self.step, (p.y - self.y0) / self.step);
        if !(fx >= 0.0 && fy >= 0.0) {
            return None;
        }
        let (i, j) = (fx.floor() as usize, fy.floor() as usize);
        if i + 1 >= self.nx || j + 1 >= self.ny {
            return None;
        }
        let (s, t) = (fx - i as f64, fy - j as f64);
        let node = |a: usize, b: usize| self.v[b * self.nx + a];
        let (v00, v10, v01, v11) = (
            node(i, j)?,
            node(i + 1, j)?,
            node(i, j + 1)?,
            node(i + 1, j + 1)?,
        );
        Some((v00 * (1.0 - s) + v10 * s) * (1.0 - t) + (v01 * (1.0 - s) + v11 * s) * t)
    }

    /// The largest speed on the nodes (0 without water).
    pub fn max_speed(&self) -> f64 {
        self.v
            .iter()
            .flatten()
            .map(|v| v.norm())
            .fold(0.0, f64::max)
    }

    /// Evenly spaced streamlines, `separation` apart (m), as polylines.
    pub fn streamlines(&self, separation: f64) -> Vec<Vec<Vec2>> {
        let vmax = self.max_speed();
        if vmax <= 0.0 {
            return Vec::new();
        }
        let mut taken = Occupancy::new(self, 0.5 * separation);
        let mut lines = Vec::new();
        let seed_step = separation;
        let (w, h) = (
            (self.nx - 1) as f64 * self.step,
            (self.ny - 1) as f64 * self.step,
        );
        let (sx, sy) = ((w / seed_step) as usize, (h / seed_step) as usize);
        for j in 0..=sy {
            for i in 0..=sx {
                let seed = Vec2::new(
                    self.x0 + (i as f64 + 0.5) * seed_step,
                    self.y0 + (j as f64 + 0.5) * seed_step,
                );
                if self.at(seed).is_none() || taken.near(seed, usize::MAX) {
                    continue;
                }
                let id = lines.len();
                let mut back = self.trace(seed, -1.0, vmax, &taken, id);
                let ahead = self.trace(seed, 1.0, vmax, &taken, id);
                back.reverse();
                back.push(seed);
                back.extend(ahead);
                // A line of a few steps is a seed that stalled: not drawn.
                if back.len() < 4 {
                    continue;
                }
                for &p in &back {
                    taken.mark(p, id);
                }
                lines.push(back);
            }
        }
        lines
    }

    /// One way (`sign`) of the line from `seed`, by midpoint Runge–Kutta with steps of a
    /// quarter node spacing, ended outside the water, where the flow stalls (below 1 % of
    /// the largest speed), near another line, or after it has gone round a closed vortex.
    fn trace(&self, seed: Vec2, sign: f64, vmax: f64, taken: &Occupancy, id: usize) -> Vec<Vec2> {
        let ds = 0.25 * self.step;
        let max_points = 40 * (self.nx + self.ny);
        let mut p = seed;
        let mut out = Vec::new();
        for _ in 0..max_points {
            let Some(v) = self.at(p) else { break };
            let speed = v.norm();
            if speed < 0.01 * vmax {
                break;
            }
            let mid = p + v * (0.5 * sign * ds / speed);
            let Some(vm) = self.at(mid) else { break };
            let sm = vm.norm();
            if sm < 0.01 * vmax {
                break;
            }
            let next = p + vm * (sign * ds / sm);
            if taken.near(next, id) {
                break;
            }
            // Back at the seed: a closed line.
            if out.len() > 8 && (next - seed).norm() < ds {
                out.push(next);
                break;
            }
            out.push(next);
            p = next;
        }
        out
    }
}

/// The velocity at `nodes` of the particles `p` within `lo`–`hi` (with a support's
/// margin); `None` at a node with no particle within `dx`: a node in the water has one
/// within half a diagonal of the particles' lattice, and the fit beyond the free surface
/// or inside a wall would be an extrapolation.
fn sample<K: Kernel>(
    k: K,
    dx: f64,
    p: &Particles<'_>,
    lo: Vec2,
    hi: Vec2,
    nodes: &[Vec2],
) -> Vec<Option<Vec2>> {
    let margin = Vec2::new(k.support(), k.support());
    let grid = CellGrid::new(
        lo - 2.0 * margin,
        hi + 2.0 * margin,
        k.support(),
        [None, None],
    );
    let inside = |q: &[f32; 2]| {
        let q = Vec2::new(q[0] as f64, q[1] as f64);
        q.x >= lo.x - margin.x
            && q.x <= hi.x + margin.x
            && q.y >= lo.y - margin.y
            && q.y <= hi.y + margin.y
    };
    let keep: Vec<usize> = (0..p.pos.len()).filter(|&i| inside(&p.pos[i])).collect();
    let pos: Vec<Vec2> = keep
        .iter()
        .map(|&i| Vec2::new(p.pos[i][0] as f64, p.pos[i][1] as f64))
        .collect();
    let mut index = CellIndex::default();
    index.sort(&grid, &pos);
    let mut fluid = Fluid::default();
    for &k in index.perm() {
        let i = keep[k as usize];
        fluid.push(
            pos[k as usize],
            Vec2::new(p.vel[i][0] as f64, p.vel[i][1] as f64),
            p.rho[i] as f64,
            p.mass[i] as f64,
        );
    }
    let wet = |q: Vec2| {
        grid.neighbour_ranges(&index, q)
            .into_iter()
            .any(|(range, shift)| {
                range
                    .into_iter()
                    .any(|j| (q + shift - fluid.pos[j]).norm_squared() < dx * dx)
            })
    };
    interpolate(k, &grid, &index, &fluid, nodes)
        .into_iter()
        .zip(nodes)
        .map(|(s, &q)| s.filter(|_| wet(q)).map(|s| s.velocity))
        .collect()
}

/// Which line passes through each small cell, to keep the lines apart.
struct Occupancy {
    x0: f64,
    y0: f64,
    cell: f64,
    nx: usize,
    ny: usize,
    owner: Vec<usize>,
}

const FREE: usize = usize::MAX;

impl Occupancy {
    fn new(g: &VelocityGrid, cell: f64) -> Self {
        let nx = (((g.nx - 1) as f64 * g.step) / cell).ceil() as usize + 1;
        let ny = (((g.ny - 1) as f64 * g.step) / cell).ceil() as usize + 1;
        Self {
            x0: g.x0,
            y0: g.y0,
            cell,
            nx,
            ny,
            owner: vec![FREE; nx * ny],
        }
    }

    fn index(&self, p: Vec2) -> Option<(usize, usize)> {
        let (fx, fy) = ((p.x - self.x0) / self.cell, (p.y - self.y0) / self.cell);
        if !(fx >= 0.0 && fy >= 0.0) {
            return None;
        }
        let (i, j) = (fx as usize, fy as usize);
        (i < self.nx && j < self.ny).then_some((i, j))
    }

    fn mark(&mut self, p: Vec2, id: usize) {
        if let Some((i, j)) = self.index(p) {
            self.owner[j * self.nx + i] = id;
        }
    }

    /// Whether a line other than `id` passes through the cell of `p` or one next to it.
    fn near(&self, p: Vec2, id: usize) -> bool {
        let Some((i, j)) = self.index(p) else {
            return false;
        };
        for b in j.saturating_sub(1)..(j + 2).min(self.ny) {
            for a in i.saturating_sub(1)..(i + 2).min(self.nx) {
                let o = self.owner[b * self.nx + a];
                if o != FREE && o != id {
                    return true;
                }
            }
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Positions, velocities, masses and densities of a frame.
    type Frame = (Vec<[f32; 2]>, Vec<[f32; 2]>, Vec<f32>, Vec<f32>);

    /// A lattice of particles `dx` apart over the unit square moving in solid rotation
    /// about its centre, v = (−(y − ½), x − ½).
    fn rotation(dx: f64) -> Frame {
        let n = (1.0 / dx) as usize;
        let (mut pos, mut vel) = (Vec::new(), Vec::new());
        for j in 0..n {
            for i in 0..n {
                let (x, y) = ((i as f64 + 0.5) * dx, (j as f64 + 0.5) * dx);
                pos.push([x as f32, y as f32]);
                vel.push([-(y - 0.5) as f32, (x - 0.5) as f32]);
            }
        }
        let m = vec![(1000.0 * dx * dx) as f32; pos.len()];
        let rho = vec![1000.0f32; pos.len()];
        (pos, vel, m, rho)
    }

    #[test]
    fn a_linear_field_is_interpolated_exactly_and_streamlines_are_circles() {
        let dx = 0.02;
        let (pos, vel, mass, rho) = rotation(dx);
        let p = Particles {
            pos: &pos,
            vel: &vel,
            mass: &mass,
            rho: &rho,
        };
        let g = VelocityGrid::new(
            &p,
            (KernelKind::CubicSpline, 1.3 * dx, dx),
            Vec2::new(0.1, 0.1),
            Vec2::new(0.9, 0.9),
            0.05,
        );
        // The MLS fit is exact for a linear field (f32 storage: 1e-6 of |v|).
        for (x, v) in g.nodes() {
            let v = v.expect("inside the water");
            let exact = Vec2::new(-(x.y - 0.5), x.x - 0.5);
            assert!((v - exact).norm() < 1e-5, "{x:?}: {v:?} vs {exact:?}");
        }
        let lines = g.streamlines(0.1);
        assert!(lines.len() >= 3, "{} lines", lines.len());
        // Each line keeps its distance to the centre (RK2, a quarter-node step: the
        // radius drifts by far less than the 0.05 m spacing of the nodes).
        for l in &lines {
            let r0 = (l[0] - Vec2::new(0.5, 0.5)).norm();
            for q in l {
                let r = (q - Vec2::new(0.5, 0.5)).norm();
                assert!((r - r0).abs() < 0.01, "radius {r} from {r0}");
            }
        }
    }
}
