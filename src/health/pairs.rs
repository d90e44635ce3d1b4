//! Fluid particles in close pairs, from the neighbour search (at output times).

use crate::math::Vec2;
use crate::neighbors::iter::{Neighbours, for_each_fluid_neighbour};
use rayon::prelude::*;

/// The neighbours a particle of the start lattice (spacing `dx`) has within `support`.
pub fn lattice_neighbours(dx: f64, support: f64) -> usize {
    let n = (support / dx).ceil() as i64;
    let s2 = (support / dx) * (support / dx);
    (-n..=n)
        .flat_map(|i| (-n..=n).map(move |j| (i, j)))
        .filter(|&(i, j)| (i, j) != (0, 0) && ((i * i + j * j) as f64) < s2)
        .count()
}

/// The share of the fluid particles in the bulk (at least `bulk` neighbours within
/// `support`) with another closer than `reach` (m), and the smallest such distance over
/// every particle (`reach` when no pair is). The pairing instability is the bulk's: a
/// particle with fewer neighbours, at a free surface or in a splash's droplets, has a cut
/// support, and a droplet of a few particles draws together under its own tension without
/// harm to the resolved flow (as a splash that leaves the domain is not a leak). Particles
/// at the very same point (r = 0) are not seen (their pair has no direction: the pair
/// loops skip it too).
pub fn close_pairs(
    nb: Neighbours<'_>,
    pos: &[Vec2],
    reach: f64,
    support: f64,
    bulk: usize,
) -> (f64, f64) {
    let (reach2, support2) = (reach * reach, support * support);
    let (count, closest) = (0..pos.len())
        .into_par_iter()
        .map(|i| {
            let (mut m, mut n) = (reach2, 0);
            for_each_fluid_neighbour(nb, pos, i, support2, |_, _, r2, _, _| {
                m = m.min(r2);
                n += 1;
            });
            (usize::from(m < reach2 && n >= bulk), m)
        })
        .reduce(|| (0, reach2), |a, b| (a.0 + b.0, a.1.min(b.1)));
    (count as f64 / pos.len().max(1) as f64, closest.sqrt())
}

#[cfg(test)]
mod tests {
    use super::lattice_neighbours;

    #[test]
    fn a_lattice_point_has_the_neighbours_within_the_support() {
        // 2h = 2.6 dx: the rings at 1, √2, 2 and √5 dx (4 + 4 + 4 + 8).
        assert_eq!(lattice_neighbours(0.1, 0.26), 20);
        // 2h = 2 dx, an open disc: the rings at 1 and √2 dx.
        assert_eq!(lattice_neighbours(1.0, 2.0), 8);
    }
}
