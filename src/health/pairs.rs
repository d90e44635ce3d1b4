//! Fluid particles in close pairs, from the neighbour search (at output times).

use crate::math::Vec2;
use crate::neighbors::iter::{Neighbours, for_each_fluid_neighbour};
use rayon::prelude::*;

/// The share of the fluid particles with another closer than `reach` (m), and the
/// smallest such distance (`reach` when no pair is). Particles at the very same point
/// (r = 0) are not seen (their pair has no direction: the pair loops skip it too).
pub fn close_pairs(nb: Neighbours<'_>, pos: &[Vec2], reach: f64) -> (f64, f64) {
    let reach2 = reach * reach;
    let (count, closest) = (0..pos.len())
        .into_par_iter()
        .map(|i| {
            let mut m = reach2;
            for_each_fluid_neighbour(nb, pos, i, reach2, |_, _, r2, _, _| m = m.min(r2));
            (usize::from(m < reach2), m)
        })
        .reduce(|| (0, reach2), |a, b| (a.0 + b.0, a.1.min(b.1)));
    (count as f64 / pos.len().max(1) as f64, closest.sqrt())
}
