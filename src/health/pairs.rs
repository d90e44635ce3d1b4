//! The closest pair of fluid particles, from the neighbour search (at output times).

use crate::math::Vec2;
use crate::neighbors::iter::{Neighbours, for_each_fluid_neighbour};
use rayon::prelude::*;

/// The smallest distance between two fluid particles closer than `reach` (m); `reach`
/// when no pair is. Particles at the very same point (r = 0) are not seen (their pair has
/// no direction: the pair loops skip it too).
pub fn closest_pair(nb: Neighbours<'_>, pos: &[Vec2], reach: f64) -> f64 {
    let reach2 = reach * reach;
    (0..pos.len())
        .into_par_iter()
        .map(|i| {
            let mut m = reach2;
            for_each_fluid_neighbour(nb, pos, i, reach2, |_, _, r2, _, _| m = m.min(r2));
            m
        })
        .reduce(|| reach2, f64::min)
        .sqrt()
}
